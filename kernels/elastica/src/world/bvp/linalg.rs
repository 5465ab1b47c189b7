//! Fixed-size dense linear algebra for the boundary-value solver: vectors of at most 6 and
//! matrices of at most 6 × 6 (the leading `n` × `n` block is used, the rest stays zero), with
//! bounds-checked access only (`get`, `get_mut`: no panic path) and fixed loop counts.
use elastica_real::Real;

/// A vector of up to six unknowns or residuals.
pub(crate) type V6<T> = [T; 6];
/// A 6 × 6 matrix, rows first.
pub(crate) type M6<T> = [[T; 6]; 6];

/// Entry i of v (0 outside).
#[inline]
pub(crate) fn vg<T: Real>(v: &[T], i: usize) -> T {
    v.get(i).copied().unwrap_or(T::ZERO)
}

/// Set entry i of v (ignored outside).
#[inline]
pub(crate) fn vs<T: Real>(v: &mut [T], i: usize, x: T) {
    if let Some(e) = v.get_mut(i) {
        *e = x;
    }
}

/// Entry (i, j) of a matrix (0 outside).
#[inline]
pub(crate) fn mg<T: Real, const C: usize>(m: &[[T; C]], i: usize, j: usize) -> T {
    m.get(i).and_then(|r| r.get(j)).copied().unwrap_or(T::ZERO)
}

/// Set entry (i, j) of a matrix (ignored outside).
#[inline]
pub(crate) fn ms<T: Real, const C: usize>(m: &mut [[T; C]], i: usize, j: usize, x: T) {
    if let Some(e) = m.get_mut(i).and_then(|r| r.get_mut(j)) {
        *e = x;
    }
}

/// Swap rows i and j of a matrix (ignored outside). `<[T]>::swap` carries a bounds check that
/// survives where it is not inlined (opt-level "z"); here the check and the copy share one body.
#[inline]
pub(crate) fn swap_rows<T: Copy, const C: usize>(m: &mut [[T; C]], i: usize, j: usize) {
    let (lo, hi) = if i < j { (i, j) } else { (j, i) };
    if lo == hi {
        return;
    }
    if let Some((a, b)) = m.split_at_mut_checked(hi) {
        if let (Some(x), Some(y)) = (a.get_mut(lo), b.first_mut()) {
            core::mem::swap(x, y);
        }
    }
}

/// Partial pivoting: the row p ≥ k of the largest |a[p][k]| (among rows k..n) and that value.
fn pivot_row<T: Real, const C: usize>(a: &[[T; C]], k: usize, n: usize) -> (usize, T) {
    let mut p = k;
    let mut best = mg(a, k, k).abs();
    for i in (k + 1)..n {
        let v = mg(a, i, k).abs();
        if v > best {
            best = v;
            p = i;
        }
    }
    (p, best)
}

/// |v|² (no overflow concern at the sizes used: scaled residuals and steps).
pub(crate) fn norm2<T: Real>(v: &V6<T>) -> T {
    v.iter().fold(T::ZERO, |a, &x| a + x * x)
}

/// J v (n × n block).
pub(crate) fn mat_vec<T: Real>(j: &M6<T>, v: &V6<T>) -> V6<T> {
    let mut out = [T::ZERO; 6];
    for (o, row) in out.iter_mut().zip(j.iter()) {
        *o = row
            .iter()
            .zip(v.iter())
            .fold(T::ZERO, |a, (&x, &y)| a + x * y);
    }
    out
}

/// max_j Σ_i J_ij² (the largest diagonal entry of JᵀJ).
pub(crate) fn max_col2<T: Real>(j: &M6<T>) -> T {
    let mut best = T::ZERO;
    for c in 0..6 {
        let s = j.iter().fold(T::ZERO, |a, row| {
            let x = vg(row, c);
            a + x * x
        });
        best = best.max(s);
    }
    best
}

/// Takes out of q its components along the orthonormal directions `us` and out of b the same
/// combinations of their images `cs` (b stays the image of q under a linear map taking each
/// u_k to c_k): one Gram–Schmidt step of a direction and its image.
pub(crate) fn project_out_pair<T: Real>(q: &mut V6<T>, b: &mut V6<T>, us: &[V6<T>], cs: &[V6<T>]) {
    for (u, cu) in us.iter().zip(cs.iter()) {
        let p = q
            .iter()
            .zip(u.iter())
            .fold(T::ZERO, |a, (&x, &y)| a + x * y);
        for ((qe, be), (&ue, &ce)) in q.iter_mut().zip(b.iter_mut()).zip(u.iter().zip(cu.iter())) {
            *qe = *qe - p * ue;
            *be = *be - p * ce;
        }
    }
}

/// J ← J + Σ_k (c_k − J u_k) u_kᵀ over orthonormal u_k: J then maps every u_k to c_k and is
/// unchanged on their orthogonal complement.
pub(crate) fn impose_images<T: Real>(j: &mut M6<T>, us: &[V6<T>], cs: &[V6<T>]) {
    for (u, cu) in us.iter().zip(cs.iter()) {
        let ju = mat_vec(j, u);
        for ((row, &ci), &jui) in j.iter_mut().zip(cu.iter()).zip(ju.iter()) {
            let c = ci - jui;
            for (e, &ue) in row.iter_mut().zip(u.iter()) {
                *e = *e + c * ue;
            }
        }
    }
}

/// Broyden's rank-one update J ← J + (Δr − J δ) δᵀ / (δᵀδ) (the "good" update: the model
/// then reproduces the last secant exactly).
pub(crate) fn broyden<T: Real>(j: &mut M6<T>, delta: &V6<T>, dr: &V6<T>) {
    let dd = norm2(delta);
    if !(dd > T::ZERO) || !dd.is_finite() {
        return;
    }
    let jd = mat_vec(j, delta);
    for ((row, &d), &jdi) in j.iter_mut().zip(dr.iter()).zip(jd.iter()) {
        let c = (d - jdi) / dd;
        for (e, &x) in row.iter_mut().zip(delta.iter()) {
            *e = *e + c * x;
        }
    }
}

/// The Levenberg–Marquardt step: the least-squares solution of [J; √μ I] δ = [−r; 0] (n
/// unknowns) by Householder QR of the stacked 2n × n matrix, so the conditioning is that of J
/// itself (not JᵀJ). With μ = 0 this is Newton's step J δ = −r. `None` when R is singular to
/// working precision (|R_kk| ≤ 64 ε max |R_jj|).
pub(crate) fn lm_step<T: Real>(j: &M6<T>, r: &V6<T>, n: usize, mu: T) -> Option<V6<T>> {
    let n = n.min(6);
    // the stacked matrix by columns, 12 rows whatever n (rows ≥ 2n stay zero): each
    // reflection then runs over whole fixed-length columns, with its vector zero above row k
    // (the sums and updates are those over rows k..2n: the extra terms are exact zeros)
    let mut cols = [[T::ZERO; 12]; 6];
    let mut b = [T::ZERO; 12];
    let sq = mu.max(T::ZERO).sqrt();
    for (c, col) in cols.iter_mut().enumerate().take(n) {
        for (e, row) in col.iter_mut().zip(j.iter()).take(n) {
            *e = vg(row, c);
        }
        vs(col, n + c, sq);
    }
    for (e, &ri) in b.iter_mut().zip(r.iter()).take(n) {
        *e = -ri;
    }
    let dot = |x: &[T; 12], y: &[T; 12]| {
        x.iter()
            .zip(y.iter())
            .fold(T::ZERO, |a, (&p, &q)| a + p * q)
    };
    let axpy = |y: &mut [T; 12], f: T, x: &[T; 12]| {
        for (e, &xi) in y.iter_mut().zip(x.iter()) {
            *e = *e - f * xi;
        }
    };
    let mut diag = [T::ZERO; 6];
    for k in 0..n {
        let (left, right) = cols.split_at_mut(k + 1);
        let (Some(colk), Some(dk)) = (left.last_mut(), diag.get_mut(k)) else {
            break;
        };
        // Householder vector for column k: its rows k..2n, zero above
        let mut v = [T::ZERO; 12];
        for (i, (e, &a)) in v.iter_mut().zip(colk.iter()).enumerate() {
            if i >= k {
                *e = a;
            }
        }
        let nrm = dot(&v, &v).sqrt();
        if !(nrm > T::ZERO) {
            *dk = T::ZERO;
            continue;
        }
        let a0 = vg(&v, k);
        let alpha = if a0 > T::ZERO { -nrm } else { nrm };
        // v = a[k..m, k] − alpha e_k, vᵀv = 2 nrm (nrm + |akk|)
        vs(&mut v, k, a0 - alpha);
        vs(colk, k, a0 - alpha);
        let vtv = T::TWO * nrm * (nrm + a0.abs());
        *dk = alpha;
        if !(vtv > T::ZERO) {
            continue;
        }
        for col in right.iter_mut().take(n.saturating_sub(k + 1)) {
            let f = T::TWO * dot(&v, col) / vtv;
            axpy(col, f, &v);
        }
        let f = T::TWO * dot(&v, &b) / vtv;
        axpy(&mut b, f, &v);
    }
    let dmax = diag.iter().fold(T::ZERO, |x, &d| x.max(d.abs()));
    let tiny = T::c(64.0) * T::EPS * dmax;
    let mut x = [T::ZERO; 6];
    for k in (0..n).rev() {
        let rkk = vg(&diag, k);
        if !(rkk.abs() > tiny) {
            return None;
        }
        let mut s = vg(&b, k);
        for (c, col) in cols.iter().enumerate().take(n).skip(k + 1) {
            s = s - vg(col, k) * vg(&x, c);
        }
        vs(&mut x, k, s / rkk);
    }
    if x.iter().all(|v| v.is_finite()) {
        Some(x)
    } else {
        None
    }
}

/// Jᵀ v (n × n block).
pub(crate) fn mat_t_vec<T: Real>(j: &M6<T>, v: &V6<T>) -> V6<T> {
    let mut out = [T::ZERO; 6];
    for (row, &vi) in j.iter().zip(v.iter()) {
        for (o, &a) in out.iter_mut().zip(row.iter()) {
            *o = *o + a * vi;
        }
    }
    out
}

/// Powell's dogleg step for min |r + J δ| within |δ| ≤ Δ: the Newton step J δ = −r when it
/// exists and fits, else the point where the path from the Cauchy point −α g (g = Jᵀ r,
/// α = |g|²/|J g|²) to the Newton step leaves the ball, or the steepest-descent step of
/// length Δ when even the Cauchy point lies outside. Where J is singular to working precision
/// (no Newton step) the Levenberg–Marquardt step with μ = |g|/Δ (then |δ| ≤ |g|/μ = Δ) is
/// enlarged towards Δ by up to three rescalings of μ. Zero when g = 0.
pub(crate) fn dogleg<T: Real>(j: &M6<T>, r: &V6<T>, n: usize, delta: T) -> V6<T> {
    let g = mat_t_vec(j, r);
    let gn = norm2(&g).sqrt();
    let zero = [T::ZERO; 6];
    if !(gn > T::ZERO) || !(delta > T::ZERO) {
        return match lm_step(j, r, n, T::ZERO) {
            Some(d) if norm2(&d).sqrt() <= delta => d,
            _ => zero,
        };
    }
    let newton = lm_step(j, r, n, T::ZERO);
    if let Some(dn) = newton {
        let nn = norm2(&dn).sqrt();
        if nn <= delta {
            return dn;
        }
        let jg = mat_vec(j, &g);
        let jgn = norm2(&jg);
        let alpha = if jgn > T::ZERO {
            gn * gn / jgn
        } else {
            T::ZERO
        };
        let dc: V6<T> = g.map(|v| -alpha * v);
        let cn = alpha * gn;
        if cn >= delta || !(jgn > T::ZERO) {
            return g.map(|v| -(delta / gn) * v);
        }
        // |dc + τ p| = Δ, p = dn − dc, τ ∈ [0, 1]
        let p: V6<T> = core::array::from_fn(|i| vg(&dn, i) - vg(&dc, i));
        let a = norm2(&p);
        let b = dc
            .iter()
            .zip(p.iter())
            .fold(T::ZERO, |s, (&x, &y)| s + x * y);
        let cc = cn * cn - delta * delta;
        let disc = (b * b - a * cc).max(T::ZERO).sqrt();
        // the root with τ ≥ 0 without cancellation: τ = −cc/(b + disc) when b ≥ 0
        let tau = if b >= T::ZERO {
            let den = b + disc;
            if den > T::ZERO {
                -cc / den
            } else {
                T::ZERO
            }
        } else if a > T::ZERO {
            (disc - b) / a
        } else {
            T::ZERO
        };
        let tau = tau.max(T::ZERO).min(T::ONE);
        return core::array::from_fn(|i| vg(&dc, i) + tau * vg(&p, i));
    }
    let mut mu = gn / delta;
    let mut best = zero;
    for _ in 0..4 {
        let Some(d) = lm_step(j, r, n, mu) else {
            break;
        };
        let dn = norm2(&d).sqrt();
        if dn <= delta {
            best = d;
        }
        if !(dn > T::ZERO) || dn >= T::HALF * delta {
            break;
        }
        mu = mu * (dn / delta);
    }
    best
}

/// det of the leading n × n block by Gaussian elimination with partial pivoting, and the
/// Hadamard ratio |det| / Π_i |row_i| ∈ [0, 1] (scale-free: 1 for orthogonal rows, 0 when
/// singular).
pub(crate) fn det<T: Real>(m: &M6<T>, n: usize) -> (T, T) {
    let n = n.min(6);
    let mut a = *m;
    let mut hadamard = T::ONE;
    for i in 0..n {
        let s = (0..n).fold(T::ZERO, |acc, c| {
            let x = mg(&a, i, c);
            acc + x * x
        });
        hadamard = hadamard * s.sqrt();
    }
    let mut d = T::ONE;
    for k in 0..n {
        let (p, best) = pivot_row(&a, k, n);
        if !(best > T::ZERO) {
            return (T::ZERO, T::ZERO);
        }
        if p != k {
            swap_rows(&mut a, p, k);
            d = -d;
        }
        let piv = mg(&a, k, k);
        d = d * piv;
        for i in (k + 1)..n {
            let f = mg(&a, i, k) / piv;
            for c in k..n {
                let x = mg(&a, i, c) - f * mg(&a, k, c);
                ms(&mut a, i, c, x);
            }
        }
    }
    let ratio = if hadamard > T::ZERO {
        (d.abs() / hadamard).min(T::ONE)
    } else {
        T::ZERO
    };
    (d, ratio)
}

/// The conditioning ratio 1/(‖A‖_F ‖A⁻¹‖_F) of the leading n × n block (Gauss–Jordan with
/// partial pivoting; 0 when a pivot vanishes). With ‖A‖₂ ≤ ‖A‖_F ≤ √n ‖A‖₂ (and so for A⁻¹) it
/// lies in [σ_min/(n σ_max), σ_min/σ_max]: the relative distance of A to the singular matrices,
/// which a perturbation of relative size below it cannot close (unlike the Hadamard ratio of
/// [`det`], which is also small for regular matrices with unequal singular values).
pub(crate) fn inv_ratio<T: Real>(m: &M6<T>, n: usize) -> T {
    let n = n.min(6);
    let mut a = *m;
    let mut inv = [[T::ZERO; 6]; 6];
    let mut fro = T::ZERO;
    for i in 0..n {
        ms(&mut inv, i, i, T::ONE);
        for c in 0..n {
            let x = mg(&a, i, c);
            fro = fro + x * x;
        }
    }
    for k in 0..n {
        let (p, best) = pivot_row(&a, k, n);
        if !(best > T::ZERO) {
            return T::ZERO;
        }
        swap_rows(&mut a, p, k);
        swap_rows(&mut inv, p, k);
        let piv = T::ONE / mg(&a, k, k);
        for c in 0..n {
            let x = mg(&a, k, c) * piv;
            ms(&mut a, k, c, x);
            let y = mg(&inv, k, c) * piv;
            ms(&mut inv, k, c, y);
        }
        for i in 0..n {
            if i == k {
                continue;
            }
            let f = mg(&a, i, k);
            for c in 0..n {
                let x = mg(&a, i, c) - f * mg(&a, k, c);
                ms(&mut a, i, c, x);
                let y = mg(&inv, i, c) - f * mg(&inv, k, c);
                ms(&mut inv, i, c, y);
            }
        }
    }
    let mut fi = T::ZERO;
    for row in inv.iter().take(n) {
        for &x in row.iter().take(n) {
            fi = fi + x * x;
        }
    }
    let r = T::ONE / (fro * fi).sqrt();
    if r.is_finite() {
        r
    } else {
        T::ZERO
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn newton_and_lm_steps() {
        let mut j = [[0.0f64; 6]; 6];
        for i in 0..6 {
            for c in 0..6 {
                j[i][c] = if i == c {
                    3.0
                } else {
                    1.0 / (1.0 + (i + 2 * c) as f64)
                };
            }
        }
        let r = [1.0, -2.0, 0.5, 0.25, -1.0, 2.0];
        let d = lm_step(&j, &r, 6, 0.0).unwrap();
        let jd = mat_vec(&j, &d);
        for i in 0..6 {
            assert!((jd[i] + r[i]).abs() < 1e-14, "{i}");
        }
        // with μ > 0 the step is shorter and solves (JᵀJ + μ I) δ = −Jᵀ r
        let mu = 0.7;
        let dl = lm_step(&j, &r, 6, mu).unwrap();
        assert!(norm2(&dl) < norm2(&d));
        let jdl = mat_vec(&j, &dl);
        for c in 0..6 {
            let mut g = mu * dl[c];
            for i in 0..6 {
                g += j[i][c] * (jdl[i] + r[i]);
            }
            assert!(g.abs() < 1e-13, "{c} {g}");
        }
        // 3 × 3 block only
        let d3 = lm_step(&j, &r, 3, 0.0).unwrap();
        assert_eq!(d3[3..], [0.0; 3]);
        // a singular block
        let mut s = j;
        s[2] = s[1];
        assert!(lm_step(&s, &r, 6, 0.0).is_none());
        assert!(lm_step(&s, &r, 6, 1e-3).is_some());
        let (dt, h) = det(&s, 6);
        assert!(dt.abs() < 1e-12 && h < 1e-12);
        let (dt, h) = det(&j, 6);
        assert!(dt > 0.0 && h > 0.5 && h <= 1.0);
        // the conditioning ratio: 1/(‖A‖_F ‖A⁻¹‖_F), 1/n for the identity, ≈ 0 when singular,
        // and within [1e-3/6, 1e-3] for diag(1, 1e-3, 1e-3, 1, 1, 1), 1e-3 from the singular
        // matrices in relative 2-norm, whose Hadamard ratio is 1 (it measures the rows' angles)
        let mut id = [[0.0f64; 6]; 6];
        for i in 0..6 {
            id[i][i] = 1.0;
        }
        assert!((inv_ratio(&id, 6) - 1.0 / 6.0).abs() < 1e-15);
        assert!(inv_ratio(&s, 6) < 1e-12);
        let mut dg = id;
        dg[1][1] = 1e-3;
        dg[2][2] = 1e-3;
        assert!((det(&dg, 6).1 - 1.0).abs() < 1e-15);
        let r = inv_ratio(&dg, 6);
        assert!(r > 1e-3 / 6.0 && r < 1e-3, "{r}");
        let mut sw = j;
        sw.swap(0, 1);
        assert!((det(&sw, 6).0 + dt).abs() < 1e-12 * dt);
    }

    #[test]
    fn broyden_reproduces_secant() {
        let mut j = [[0.0f64; 6]; 6];
        for i in 0..6 {
            j[i][i] = 1.0;
        }
        let d = [0.1, 0.0, -0.2, 0.0, 0.3, 0.0];
        let dr = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        broyden(&mut j, &d, &dr);
        let jd = mat_vec(&j, &d);
        for i in 0..6 {
            assert!((jd[i] - dr[i]).abs() < 1e-14);
        }
    }
}
