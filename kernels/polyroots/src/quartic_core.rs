//! The quartic solver shared by [`crate::quartic_roots`] and [`crate::quartic_roots_complex`].
//!
//! 1. Degenerate cases: c4 = 0 (cubic), c0 = 0 (the root 0 times a cubic).
//! 2. Exact power-of-two balancing of coefficients and variable, sign so that c4 > 0, monic form.
//! 3. Factorization into two quadratics ([`crate::factor`]: LDLᵀ/resolvent and a split candidate,
//!    Newton-refined on the coefficient equations to the smallest backward error).
//! 4. Each quadratic by the cancellation-free formula with a double-word discriminant.
//! 5. Real roots polished by Newton on the (unrounded, balanced) quartic with compensated Horner
//!    residuals, inside a trust region of a quarter of the distance to the nearest other root.
//! 6. Multiplicity: a cluster of m roots (real or complex, within 16·eps^(1/m) of the roots'
//!    scale) is tested for an m-fold real root at the root x* of p^(m−1) (found by Newton with
//!    compensated residuals): if p, …, p^(m−2) all vanish at x* to the double-word rounding
//!    floor, the cluster is replaced by x* repeated m times. An exactly representable multiple
//!    root of exact coefficients is therefore reported with its multiplicity.
//! 7. Acceptance: every real root must have |p(x)| ≤ 6·eps·Σ|cᵢ||x|ⁱ (compensated Horner, or
//!    plain Horner where its error bound already suffices; a correctly rounded simple root has
//!    at most 2 eps), and, when two roots lie within 2^-3 of each other, the coefficients rebuilt
//!    from all roots (real and complex) must lie within 16·eps of the products of the roots'
//!    magnitudes (this sees missing or spurious real roots in a cluster, where |p| is small
//!    everywhere).
//!    Otherwise up to four alternatives are solved and the one with the smallest backward
//!    error on both measures kept: an extreme root isolated by the Newton polygon
//!    (coefficients spread so far that the resolvent's terms lose all digits) is split off and
//!    the cubic left by stable deflation solved (a close pair decided real or complex by the
//!    sign of p·p'' at the root of p' between its members, as for the factored roots); the even part c4x⁴ + c2x² + c0 is solved as a
//!    quadratic in x² (odd terms negligible at the roots, where the factorization's relative
//!    measure of its tiny α's fails); the two pairs of a dominant c2 come from c4x² + c3x + c2
//!    and c2x² + c1x + c0 without refinement; a cluster wider than step 6's threshold, where the factor
//!    refinement stalls (its Jacobian, the resultant of the two factors, nearly vanishes), is
//!    solved after the Taylor shift to the centroid −c3/(4c4).

use crate::cubic_core::cubic_core;
use crate::eft::{comp_horner, comp_horner_dd, Dd};
use crate::factor::factor;
use crate::polish::newton;
use crate::quadratic::quad_core;
use crate::scale::normalized;
use crate::{Error, Result};
use elastica_real::Real;

/// Roots of a quartic: `nr` real roots ascending, `nc` complex pairs `(re, im > 0)`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Quartic<T> {
    pub real: [T; 4],
    pub nr: usize,
    pub cplx: [(T, T); 2],
    pub nc: usize,
}

impl<T: Real> Quartic<T> {
    fn empty() -> Self {
        Quartic {
            real: [T::ZERO; 4],
            nr: 0,
            cplx: [(T::ZERO, T::ZERO); 2],
            nc: 0,
        }
    }
    fn push_real(&mut self, x: T) {
        if let Some(s) = self.real.get_mut(self.nr) {
            *s = x;
            self.nr += 1;
        }
    }
    fn push_cplx(&mut self, re: T, im: T) {
        if let Some(s) = self.cplx.get_mut(self.nc) {
            *s = (re, im.abs());
            self.nc += 1;
        }
    }
    fn sort(&mut self) {
        // insertion sort on at most 4 values, bounded loops, no indexing
        let n = self.nr;
        let mut v = self.real;
        for _ in 0..4 {
            let mut changed = false;
            for j in 0..3usize {
                if j + 1 >= n {
                    break;
                }
                if let (Some(&x), Some(&y)) = (v.get(j), v.get(j + 1)) {
                    if y < x {
                        if let Some(s) = v.get_mut(j) {
                            *s = y;
                        }
                        if let Some(s) = v.get_mut(j + 1) {
                            *s = x;
                        }
                        changed = true;
                    }
                }
            }
            if !changed {
                break;
            }
        }
        self.real = v;
    }
}

fn finite<T: Real, const N: usize>(c: &[Dd<T>; N]) -> bool {
    c.iter().all(|x| x.hi.is_finite() && x.lo.is_finite())
}

/// A cubic's real roots plus, when it has one real root, its complex pair by deflation.
fn cubic_with_pair<T: Real>(c: [Dd<T>; 4], out: &mut Quartic<T>) -> Result<()> {
    let r = cubic_core(c, false)?;
    for x in r.roots.iter().take(r.len) {
        out.push_real(*x);
    }
    if r.len == 1 && c[0].hi != T::ZERO {
        // Synthetic division by (x − x1): q = c3 x² + (c2 + c3 x1) x + (c1 + (c2 + c3 x1) x1).
        let [c3, c2, c1, c0] = c;
        let x1 = r.roots[0];
        let (a, b, k) = (c3.t(), c2.t(), c1.t());
        let q1 = b + a * x1;
        // constant term: −c0/x1 when that avoids cancellation.
        let q0 = if x1 != T::ZERO {
            -(c0.t()) / x1
        } else {
            k + q1 * x1
        };
        if let Ok(q) = quad_core([Dd::new(a), Dd::new(q1), Dd::new(q0)]) {
            match (q.complex, q.roots) {
                (Some((re, im)), _) => out.push_cplx(re, im),
                // The cubic's discriminant (double-word, exact sign) says complex, the deflated
                // quadratic's rounded coefficients say real: a near-double pair whose
                // imaginary part is below the deflation's resolution. It stays a pair (the
                // cubic has one real root), re ± i·gap/2, as close to the exact pair as the
                // quadratic's own roots (both within √ of the discriminant's rounding).
                (None, [x1, x2]) if q.len == 2 => {
                    out.push_cplx((x1 + x2) * T::HALF, q.gap * T::HALF)
                }
                _ => {}
            }
        }
    }
    Ok(())
}

/// Solve c4 x⁴ + … + c0 (coefficients as double-words, highest first).
pub(crate) fn quartic_core<T: Real>(coef: [Dd<T>; 5]) -> Result<Quartic<T>> {
    quartic_inner(coef, true)
}

/// `clusters`: allow the shift to a cluster centre (only at the outer level: depth ≤ 1).
fn quartic_inner<T: Real>(coef: [Dd<T>; 5], clusters: bool) -> Result<Quartic<T>> {
    if !finite(&coef) {
        return Err(Error::NotFinite);
    }
    let [c4, c3, c2, c1, c0] = coef;
    let mut out = Quartic::empty();
    if c4.hi == T::ZERO {
        cubic_with_pair([c3, c2, c1, c0], &mut out)?;
        out.sort();
        return Ok(out);
    }
    if c0.hi == T::ZERO {
        out.push_real(T::ZERO);
        cubic_with_pair([c4, c3, c2, c1], &mut out)?;
        out.sort();
        return Ok(out);
    }
    let (cs, s) = normalized(coef);
    let mut q = solve_balanced(&cs, clusters);
    // Undo x = 2^s y.
    if s != 0 {
        for r in q.real.iter_mut() {
            *r = r.scalbn(s);
        }
        for z in q.cplx.iter_mut() {
            *z = (z.0.scalbn(s), z.1.scalbn(s));
        }
    }
    let mut fin = Quartic::empty();
    for r in q.real.iter().take(q.nr) {
        if r.is_finite() {
            fin.push_real(*r);
        }
    }
    for z in q.cplx.iter().take(q.nc) {
        if z.0.is_finite() && z.1.is_finite() {
            fin.push_cplx(z.0, z.1);
        }
    }
    fin.sort();
    Ok(fin)
}

/// Up to four complex roots as (re, im) with conjugates listed both.
type Zs<T> = [(T, T); 4];

/// Largest relative backward error of the real roots of `q`: max |p(x)|/(eps·Σ|cᵢ||x|ⁱ) with
/// p(x) by compensated Horner (∞ for a non-finite ratio). With `filter`, a root whose plain
/// Horner residual p̂ already shows |p(x)| ≤ ACCEPT_EPS·eps·Σ counts as |p̂|/(eps·Σ) +
/// PLAIN_MARGIN_EPS without the compensated evaluation: |p̂ − p| ≤ γ₈·Σ = 4 eps·Σ (Higham,
/// Accuracy and Stability, §5.1, degree 4) plus ½ eps·Σ for the coefficients' low words.
fn worst_backward<T: Real>(cs: &[Dd<T>; 5], q: &Quartic<T>, filter: bool) -> T {
    let mut w = T::ZERO;
    let margin = T::c(PLAIN_MARGIN_EPS);
    for x in q.real.iter().take(q.nr) {
        let ax = x.abs();
        let (mut s, mut ph) = (T::ZERO, T::ZERO);
        for ci in cs.iter() {
            s = s * ax + ci.hi.abs();
            ph = ph * *x + ci.hi;
        }
        let es = T::EPS * s;
        let plain = ph.abs() / es + margin;
        let r = if filter && plain <= T::c(ACCEPT_EPS) {
            plain
        } else {
            comp_horner(cs, *x).0.abs() / es
        };
        w = w.max(if r.is_nan() { T::infinity() } else { r });
    }
    w
}

/// Componentwise backward error of the whole root set, in eps: ĉ = c4·Π(x − rⱼ)·Π(x² − 2aₖx +
/// aₖ² + bₖ²) against c, each |ĉᵢ − cᵢ| relative to the same product of the roots' magnitudes
/// (the scale of ĉᵢ's rounding). It sees missing or spurious real roots, which the per-root
/// residual does not (inside a cluster |p| is small everywhere). ∞ for fewer than four roots or
/// a non-finite value.
fn set_backward<T: Real>(cs: &[Dd<T>; 5], q: &Quartic<T>) -> T {
    if q.nr + 2 * q.nc != 4 {
        return T::infinity();
    }
    let [c4, _, _, _, _] = *cs;
    let lead = c4.t();
    // coefficients highest degree first, p (signed) and a (with the roots' magnitudes)
    let mut p = [lead, T::ZERO, T::ZERO, T::ZERO, T::ZERO];
    let mut a = [lead.abs(), T::ZERO, T::ZERO, T::ZERO, T::ZERO];
    let mut deg = 0usize;
    // multiply by (x + u1) [linear] or (x² + u1 x + u0) [quadratic], in place, highest first
    let mut mul = |u1: T, u0: T, quad: bool, v1: T, v0: T| {
        let k = if quad { 2 } else { 1 };
        let mut np = [T::ZERO; 5];
        let mut na = [T::ZERO; 5];
        for i in 0..=deg.min(4) {
            let (Some(&pi), Some(&ai)) = (p.get(i), a.get(i)) else {
                continue;
            };
            // coefficient of x^(deg−i): times x^k, times u1 x^(k−1), times u0 (quadratic)
            let terms = [(i, T::ONE, T::ONE), (i + 1, u1, v1), (i + 2, u0, v0)];
            for (j, (idx, f, g)) in terms.iter().enumerate() {
                if j > k {
                    break;
                }
                if let (Some(x), Some(y)) = (np.get_mut(*idx), na.get_mut(*idx)) {
                    *x = *x + pi * *f;
                    *y = *y + ai * *g;
                }
            }
        }
        p = np;
        a = na;
        deg += k;
    };
    for r in q.real.iter().take(q.nr) {
        mul(-*r, T::ZERO, false, r.abs(), T::ZERO);
    }
    for z in q.cplx.iter().take(q.nc) {
        let m = z.0 * z.0 + z.1 * z.1;
        mul(-(z.0 + z.0), m, true, (z.0 + z.0).abs(), m);
    }
    let mut e = T::ZERO;
    for ((pi, ai), ci) in p.iter().zip(a.iter()).zip(cs.iter()) {
        let d = (*pi - ci.t()).abs() / (T::EPS * ai.max(ci.hi.abs()));
        e = e.max(if d.is_nan() { T::infinity() } else { d });
    }
    e
}

/// Whether two of the roots (real or complex) lie within `CLOSE_ROOTS` of their magnitudes,
/// where the per-root residual cannot tell a root from a spurious one and the set's backward
/// error decides.
fn has_close_roots<T: Real>(q: &Quartic<T>) -> bool {
    let tau = T::c(CLOSE_ROOTS);
    let near = |a: (T, T), b: (T, T)| {
        (a.0 - b.0).abs() + (a.1 - b.1).abs()
            <= tau * (a.0.abs() + a.1.abs() + b.0.abs() + b.1.abs())
    };
    let (nr, nc) = (q.nr.min(4), q.nc.min(2));
    // Real roots are sorted: for two of one sign the relative distance grows with the gap, so
    // neighbours suffice (of opposite signs they are never within 2^-3).
    for w in q.real.windows(2).take(nr.saturating_sub(1)) {
        if let [a, b] = *w {
            if near((a, T::ZERO), (b, T::ZERO)) {
                return true;
            }
        }
    }
    for (k, z) in q.cplx.iter().enumerate().take(nc) {
        if near(*z, (z.0, -z.1)) {
            return true;
        }
        for r in q.real.iter().take(nr) {
            if near(*z, (*r, T::ZERO)) {
                return true;
            }
        }
        if let Some(w) = q.cplx.get(k + 1).filter(|_| k + 1 < nc) {
            if near(*z, *w) || near(*z, (w.0, -w.1)) {
                return true;
            }
        }
    }
    false
}

fn solve_balanced<T: Real>(cs: &[Dd<T>; 5], clusters: bool) -> Quartic<T> {
    let q = solve_factored(cs, clusters);
    // Accepted: every real root within ACCEPT_EPS·eps·Σ|cᵢ||x|ⁱ (a correctly rounded simple root
    // has at most (d/2)·eps = 2 eps) and the root set within SET_ACCEPT_EPS componentwise.
    let w = worst_backward(cs, &q, true);
    let near = has_close_roots(&q);
    let sb = if near || q.nr + 2 * q.nc != 4 {
        set_backward(cs, &q)
    } else {
        T::ZERO
    };
    if w <= T::c(ACCEPT_EPS) && sb <= T::c(SET_ACCEPT_EPS) {
        return q;
    }
    // one figure of merit: the per-root residual, the set's error on the same scale
    let score = |w: T, sb: T| -> T { w.max(sb * T::c(ACCEPT_EPS / SET_ACCEPT_EPS)) };
    let mut best = (q, score(w, sb));
    let mut best_w = w;
    let accept = T::c(ACCEPT_EPS);
    // An alternative replaces the best only if its score is smaller and its worst real root
    // stays acceptable (or improves): a near-multiple pair's set error (√eps conditioning of the
    // computed pair) must not buy a real root with a larger residual.
    let mut consider = |alt: Option<Quartic<T>>, best: &mut (Quartic<T>, T)| {
        if let Some(a) = alt {
            let wa = worst_backward(cs, &a, false);
            let sa = score(wa, set_backward(cs, &a));
            if sa < best.1 && (wa <= accept || wa < best_w) {
                *best = (a, sa);
                best_w = wa;
            }
        }
    };
    consider(split_isolated(cs), &mut best);
    if best.1 > T::c(ACCEPT_EPS) {
        consider(even_part(cs), &mut best);
    }
    if best.1 > T::c(ACCEPT_EPS) {
        consider(middle_split(cs), &mut best);
    }
    if clusters && best.1 > T::c(ACCEPT_EPS) {
        let [c4, c3, _, _, _] = *cs;
        let x0 = -(c3.t() / c4.t()) * T::c(0.25);
        consider(shifted(cs, x0), &mut best);
    }
    best.0
}

/// Relative distance of two roots below which the root set's backward error is checked: 2^-3
/// (the four-fold clusters of `host-tests/tests/polyroots.rs` split by up to (2^-6)^(1/4) ≈ 0.35
/// relative, their closest pair by far less).
const CLOSE_ROOTS: f64 = 0.125;
/// Relative backward error per real root (in eps) below which the factored roots are accepted:
/// 6, above the floor of a correctly rounded root ((d/2)·eps = 2 eps) by the plain-Horner
/// filter's margin, below the 2d = 8 eps of Wilkinson's bound that the fuzz property asserts.
const ACCEPT_EPS: f64 = 6.0;
/// The plain-Horner filter's error bound in eps·Σ|cᵢ||x|ⁱ: γ₈ = 4 (degree 4) plus ½ for the
/// coefficients' low words, rounded up.
const PLAIN_MARGIN_EPS: f64 = 4.5;
/// Componentwise backward error of the root set (in eps, [`set_backward`]) below which the
/// factored roots are accepted: the rebuilt coefficients carry up to 2d − 1 = 7 roundings of
/// their own, twice that for the roots' errors.
const SET_ACCEPT_EPS: f64 = 16.0;
/// Separation (ratio of root magnitudes by the Newton polygon) below which an extreme root is
/// split off: 2^-10.
const ISOLATED: f64 = 9.765_625e-4;

/// An extreme root far from the other three (the Newton polygon of |cᵢ| has a vertex at c3 or
/// c1 with a slope change of at least 1/`ISOLATED`): that root by Newton on p from −c3/c4
/// (−c0/c1), the cubic left by deflation (from the low end for the large root, from the high end
/// for the small one: both stable); its close pairs decided real or complex on p itself (the
/// deflated coefficients' rounding cannot decide a near-double pair) and its real roots polished
/// on p ([`resolve_and_polish`]).
fn split_isolated<T: Real>(cs: &[Dd<T>; 5]) -> Option<Quartic<T>> {
    let [c4, c3, c2, c1, c0] = cs.map(|c| c.t());
    let k = T::c(ISOLATED);
    let sep = |lead: T, next: T, rest: [T; 3]| -> bool {
        if next == T::ZERO {
            return false;
        }
        let r = k * (next / lead).abs();
        let [a, b, c] = rest.map(|x| (x / next).abs());
        a <= r && b <= r * r && c <= r * r * r
    };
    let mut out = Quartic::empty();
    let (x1, cubic) = if sep(c4, c3, [c2, c1, c0]) {
        let g = -c3 / c4;
        let x = newton(cs, g, g.abs() * T::HALF);
        let q0 = -c0 / x;
        let e1 = c1 - q0;
        let q1 = -e1 / x;
        let e2 = c2 - q1;
        let q2 = -e2 / x;
        (x, [c3 - q2, e2, e1, c0])
    } else if sep(c0, c1, [c2, c3, c4]) {
        let g = -c0 / c1;
        let x = newton(cs, g, g.abs() * T::HALF);
        let r2 = c3 + x * c4;
        let r1 = c2 + x * r2;
        (x, [c4, r2, r1, c1 + x * r1])
    } else {
        return None;
    };
    if !x1.is_finite() {
        return None;
    }
    cubic_with_pair(cubic.map(Dd::new), &mut out).ok()?;
    out.push_real(x1);
    Some(resolve_and_polish(cs, out))
}

/// The real/complex decision of [`resolve_pairs`] for close pairs of `q` (the deflated cubic's
/// rounded coefficients cannot decide a near-double pair), then the simultaneous polish of the
/// real roots ([`aberth`]); sorted.
fn resolve_and_polish<T: Real>(cs: &[Dd<T>; 5], q: Quartic<T>) -> Quartic<T> {
    let mut zs: Zs<T> = [(T::ZERO, T::ZERO); 4];
    let mut real = [false; 4];
    let mut nz = 0usize;
    for x in q.real.iter().take(q.nr) {
        push_z(&mut zs, &mut real, &mut nz, (*x, T::ZERO), true);
    }
    for z in q.cplx.iter().take(q.nc) {
        push_z(&mut zs, &mut real, &mut nz, (z.0, z.1), false);
        push_z(&mut zs, &mut real, &mut nz, (z.0, -z.1), false);
    }
    let mut fixed = [false; 4];
    resolve_pairs(cs, &mut zs, &mut real, &mut fixed, nz);
    aberth(cs, &mut zs, &real, &fixed, nz);
    from_zs(&zs, &real, nz)
}

/// Each real root of `q` polished by Newton on p inside a quarter of its distance to the other
/// roots; sorted.
fn polish_reals<T: Real>(cs: &[Dd<T>; 5], q: Quartic<T>) -> Quartic<T> {
    let mut pol = q;
    for (k, x) in pol.real.iter_mut().enumerate().take(q.nr) {
        let mut d = T::infinity();
        for (j, y) in q.real.iter().enumerate().take(q.nr) {
            if j != k {
                d = d.min((*x - *y).abs());
            }
        }
        for z in q.cplx.iter().take(q.nc) {
            d = d.min((*x - z.0).abs() + z.1);
        }
        *x = newton(cs, *x, d * T::c(0.25));
    }
    pol.sort();
    pol
}

/// The roots of c4 x² + c3 x + c2 (the large pair) and of c2 x² + c1 x + c0 (the small pair),
/// real ones polished on p: the split at a dominant middle coefficient (the Newton polygon has a
/// vertex at c2 with the two pairs far apart), solved without the factor refinement, which can
/// lose a close small pair next to a huge one.
fn middle_split<T: Real>(cs: &[Dd<T>; 5]) -> Option<Quartic<T>> {
    let [c4, c3, c2, c1, c0] = *cs;
    let mut out = Quartic::empty();
    for q in [quad_core([c4, c3, c2]).ok()?, quad_core([c2, c1, c0]).ok()?] {
        if let Some((re, im)) = q.complex {
            out.push_cplx(re, im);
        } else {
            for r in q.roots.iter().take(q.len) {
                out.push_real(*r);
            }
        }
    }
    Some(polish_reals(cs, out))
}

/// The roots of the even part c4 x⁴ + c2 x² + c0 (the quadratic in x², then ±√ of its roots,
/// complex ones by the principal square root), real ones polished on p: the answer when the odd
/// terms are negligible at the roots, where the resolvent's relative measures of the tiny α's
/// fail.
fn even_part<T: Real>(cs: &[Dd<T>; 5]) -> Option<Quartic<T>> {
    let [c4, _, c2, _, c0] = *cs;
    let q = quad_core([c4, c2, c0]).ok()?;
    let mut out = Quartic::empty();
    if let Some((re, im)) = q.complex {
        // √(re + i·im) = u + i·v, u = √((|y| + re)/2) (or v first when re < 0), v = im/(2u)
        let m = re.hypot(im);
        let (u, v) = if re >= T::ZERO {
            let u = ((m + re) * T::HALF).sqrt();
            (u, im / (u + u))
        } else {
            let v = ((m - re) * T::HALF).sqrt();
            (im / (v + v), v)
        };
        out.push_cplx(u, v);
        out.push_cplx(-u, v);
    } else {
        for y in q.roots.iter().take(q.len) {
            let r = y.abs().sqrt();
            if *y >= T::ZERO {
                out.push_real(-r);
                out.push_real(r);
            } else {
                out.push_cplx(T::ZERO, r);
            }
        }
    }
    Some(polish_reals(cs, out))
}

fn solve_factored<T: Real>(cs: &[Dd<T>; 5], clusters: bool) -> Quartic<T> {
    let [c4, c3, c2, c1, c0] = *cs;
    let a4 = c4.t();
    let m = [c3.t() / a4, c2.t() / a4, c1.t() / a4, c0.t() / a4];
    let (f, _) = factor(&m);
    let [a1, b1, a2, b2] = f;
    let mut zs: Zs<T> = [(T::ZERO, T::ZERO); 4];
    let mut real_mask = [false; 4];
    let mut nz = 0usize;
    for (al, be) in [(a1, b1), (a2, b2)] {
        match quad_monic(al, be) {
            Monic::Real(x1, x2) => {
                push_z(&mut zs, &mut real_mask, &mut nz, (x1, T::ZERO), true);
                push_z(&mut zs, &mut real_mask, &mut nz, (x2, T::ZERO), true);
            }
            Monic::Complex(re, im) => {
                push_z(&mut zs, &mut real_mask, &mut nz, (re, im), false);
                push_z(&mut zs, &mut real_mask, &mut nz, (re, -im), false);
            }
        }
    }
    // Multiplicity of exact multiple roots (clusters of 4, 3, 2).
    let mut fixed = [false; 4];
    if let Some(x0) = multiple_roots(cs, &mut zs, &mut real_mask, &mut fixed, nz) {
        if clusters {
            if let Some(q) = shifted(cs, x0) {
                return q;
            }
        }
    }
    // Close pairs (two real roots or a complex pair near the axis): decide real or complex.
    resolve_pairs(cs, &mut zs, &mut real_mask, &mut fixed, nz);
    // Polish the real roots that are not fixed multiple roots, all at once.
    aberth(cs, &mut zs, &real_mask, &fixed, nz);
    from_zs(&zs, &real_mask, nz)
}

/// For each close pair (spread below a quarter of the distance to the other roots): x* = the
/// root of p' between them (Newton, compensated residuals), then the sign of p(x*)·p''(x*)
/// decides exactly whether the pair is real (< 0) or complex (> 0), and |p(x*)| at the
/// double-word floor makes it a double root. The pair becomes x* ± √(−2p/p'') (real) or
/// x* ± i√(2p/p'') (complex); real ones are then polished with the others.
fn resolve_pairs<T: Real>(
    cs: &[Dd<T>; 5],
    zs: &mut Zs<T>,
    real: &mut [bool; 4],
    fixed: &mut [bool; 4],
    nz: usize,
) {
    let quarter = T::c(0.25);
    let rel = T::c(64.0) * T::EPS.sqrt();
    for i in 0..nz.min(4) {
        for j in (i + 1)..nz.min(4) {
            let (Some(&zi), Some(&zj)) = (zs.get(i), zs.get(j)) else {
                continue;
            };
            if fixed.get(i).copied().unwrap_or(true) || fixed.get(j).copied().unwrap_or(true) {
                continue;
            }
            let ri = real.get(i).copied().unwrap_or(false);
            let rj = real.get(j).copied().unwrap_or(false);
            // a real pair, or a conjugate pair (same re, opposite im)
            let conj = !ri && !rj && zi.0 == zj.0 && zi.1 == -zj.1;
            if !(conj || ri && rj) {
                continue;
            }
            let spread = (zi.0 - zj.0).abs() + (zi.1 - zj.1).abs();
            let mid = (zi.0 + zj.0) * T::HALF;
            let mut dother = T::infinity();
            for (k, w) in zs.iter().enumerate().take(nz) {
                if k != i && k != j {
                    dother = dother.min((w.0 - mid).abs() + w.1.abs());
                }
            }
            if spread.is_nan() || spread >= quarter * dother {
                continue;
            }
            // The factor's discriminant decides the nature reliably unless the pair is within
            // about √(4eps)·|x| (its backward error is ≤ 4 eps): only such pairs need the exact
            // decision. 64√eps: f64 ≈ 1e-6, f32 ≈ 0.02 relative.
            if spread > rel * (mid.abs() + spread) {
                continue;
            }
            let (d1, d2, _) = derivs(cs);
            let x = if spread > T::ZERO {
                newton(&d1, mid, spread)
            } else {
                mid
            };
            let (pv, _) = comp_horner(cs, x);
            let (p2, _) = comp_horner(&d2, x);
            let (a, b) = if vanishes(cs, x) {
                // double root
                if let Some(f) = fixed.get_mut(i) {
                    *f = true;
                }
                if let Some(f) = fixed.get_mut(j) {
                    *f = true;
                }
                ((x, T::ZERO), (x, T::ZERO))
            } else if p2 == T::ZERO {
                continue;
            } else {
                let h2 = -(pv + pv) / p2;
                let h = h2.abs().sqrt();
                if h2 > T::ZERO {
                    ((x - h, T::ZERO), (x + h, T::ZERO))
                } else {
                    ((x, h), (x, -h))
                }
            };
            let is_real = b.1 == T::ZERO;
            let was_real = ri && rj;
            let double = a.0 == b.0 && a.1 == T::ZERO;
            if !is_real && !was_real && !double && zi.1 != T::ZERO {
                // A complex pair that stays complex: the factor's values are the accurate ones
                // (the local quadratic model only decides the nature). A real pair takes the
                // model's x* ± h, accurate for a close pair, and is polished below; so does a
                // pair the factor gave with im = 0 (a deflated quadratic's exact double root,
                // `cubic_with_pair`), which would otherwise be dropped as neither real nor
                // complex (fuzz finding quartic-isolated-double-pair-f64-1: the pair −1 ±
                // 7.5e-9i of −4x⁴ − 4.2e42x³ + 12x² + 1.26e43x + 8.4e42 lost, the middle
                // split's −2/3 taken instead, backward error 3e14 eps)
                continue;
            }
            if let Some(z) = zs.get_mut(i) {
                *z = a;
            }
            if let Some(z) = zs.get_mut(j) {
                *z = b;
            }
            if let Some(r) = real.get_mut(i) {
                *r = is_real;
            }
            if let Some(r) = real.get_mut(j) {
                *r = is_real;
            }
        }
    }
}

/// Aberth–Ehrlich simultaneous polish of the real roots (complex pairs and fixed multiple roots
/// act as fixed repellers): x ← x − N/(1 − N·Σⱼ 1/(x − zⱼ)), N = p(x)/p'(x), with p by
/// compensated Horner. Unlike independent Newton iterations, clustered roots cannot converge to
/// the same root. A step is accepted only while it shrinks; at most `T::NEWTON_ITERS` sweeps.
fn aberth<T: Real>(
    cs: &[Dd<T>; 5],
    zs: &mut Zs<T>,
    real: &[bool; 4],
    fixed: &[bool; 4],
    nz: usize,
) {
    let mut prev = [T::infinity(); 4];
    let mut last = [(T::ZERO, T::infinity()); 4]; // (x before the step, |p| there)
    let mut active = [false; 4];
    for (k, a) in active.iter_mut().enumerate().take(nz) {
        *a = real.get(k).copied().unwrap_or(false) && !fixed.get(k).copied().unwrap_or(true);
    }
    for _ in 0..T::NEWTON_ITERS {
        let mut any = false;
        for k in 0..nz.min(4) {
            if !active.get(k).copied().unwrap_or(false) {
                continue;
            }
            let x = match zs.get(k) {
                Some(z) => z.0,
                None => continue,
            };
            let (p, dp) = comp_horner(cs, x);
            if let Some(&(xl, pl)) = last.get(k) {
                if pl.is_finite() && (p.is_nan() || p.abs() >= pl) {
                    // The last step did not lower |p|: undo it and stop this root.
                    if let Some(z) = zs.get_mut(k) {
                        z.0 = xl;
                    }
                    if let Some(a) = active.get_mut(k) {
                        *a = false;
                    }
                    continue;
                }
            }
            if p == T::ZERO || dp == T::ZERO {
                if let Some(a) = active.get_mut(k) {
                    *a = false;
                }
                continue;
            }
            let n = p / dp;
            // Σ over the other roots: real 1/(x − r); pair (re ± i·im) gives 2(x − re)/((x − re)² + im²),
            // each listed pair member contributing half of that.
            let mut sum = T::ZERO;
            for (j, w) in zs.iter().enumerate().take(nz) {
                if j == k {
                    continue;
                }
                let dx = x - w.0;
                let den = dx * dx + w.1 * w.1;
                if den > T::ZERO {
                    sum = sum + dx / den;
                }
            }
            let den = T::ONE - n * sum;
            let step = if den != T::ZERO && den.is_finite() {
                n / den
            } else {
                n
            };
            let a = step.abs();
            let pk = prev.get(k).copied().unwrap_or(T::ZERO);
            if a.is_nan() || a >= pk {
                if let Some(f) = active.get_mut(k) {
                    *f = false;
                }
                continue;
            }
            if let Some(z) = zs.get_mut(k) {
                z.0 = x - step;
            }
            if let Some(l) = last.get_mut(k) {
                *l = (x, p.abs());
            }
            if let Some(pv) = prev.get_mut(k) {
                *pv = a;
            }
            if a <= T::c(4.0) * T::EPS * (x - step).abs() {
                if let Some(f) = active.get_mut(k) {
                    *f = false;
                }
            } else {
                any = true;
            }
        }
        if !any {
            break;
        }
    }
}

/// Roots of a monic quadratic factor.
enum Monic<T> {
    Real(T, T),
    Complex(T, T),
}

/// x² + α x + β with the discriminant α² − 4β from an exact product (no cancellation error
/// beyond one rounding of the difference), the cancellation-free pair q, β/q.
#[inline]
fn quad_monic<T: Real>(al: T, be: T) -> Monic<T> {
    let (p, e) = al.two_prod(al);
    if !(p.is_finite() && e.is_finite()) {
        // α² overflows: the general (balancing) quadratic.
        return match quad_core([Dd::new(T::ONE), Dd::new(al), Dd::new(be)]) {
            Ok(q) => match (q.complex, q.roots) {
                (Some((re, im)), _) => Monic::Complex(re, im),
                (None, [x1, x2]) if q.len == 2 => Monic::Real(x1, x2),
                (None, [x1, _]) => Monic::Real(x1, x1),
            },
            Err(_) => Monic::Real(T::ZERO, T::ZERO),
        };
    }
    let disc = (p - T::c(4.0) * be) + e;
    let h = -al * T::HALF;
    if disc < T::ZERO {
        return Monic::Complex(h, (-disc).sqrt() * T::HALF);
    }
    let q = -(al + disc.sqrt().copysign(al)) * T::HALF;
    if q == T::ZERO {
        return Monic::Real(h, h);
    }
    Monic::Real(q, be / q)
}

fn push_z<T: Real>(zs: &mut Zs<T>, mask: &mut [bool; 4], n: &mut usize, z: (T, T), real: bool) {
    if let (Some(s), Some(m)) = (zs.get_mut(*n), mask.get_mut(*n)) {
        *s = z;
        *m = real;
        *n += 1;
    }
}

/// The roots `zs` (real where `real`; a complex pair from its member with im > 0) as a sorted
/// [`Quartic`].
#[inline(always)]
fn from_zs<T: Real>(zs: &Zs<T>, real: &[bool; 4], nz: usize) -> Quartic<T> {
    let mut out = Quartic::empty();
    for (k, z) in zs.iter().enumerate().take(nz) {
        if real.get(k).copied().unwrap_or(false) {
            out.push_real(z.0);
        } else if z.1 > T::ZERO {
            out.push_cplx(z.0, z.1);
        }
    }
    out.sort();
    out
}

/// Derivative coefficients (double-word) of a degree-4 polynomial.
type Derivs<T> = ([Dd<T>; 4], [Dd<T>; 3], [Dd<T>; 2]);

fn derivs<T: Real>(c: &[Dd<T>; 5]) -> Derivs<T> {
    let [c4, c3, c2, c1, _] = *c;
    let four = T::c(4.0);
    let two = |x: Dd<T>| Dd {
        hi: x.hi * T::TWO,
        lo: x.lo * T::TWO,
    };
    let d1 = [
        Dd {
            hi: c4.hi * four,
            lo: c4.lo * four,
        },
        c3.mul_t(T::THREE),
        two(c2),
        c1,
    ];
    let d2 = [c4.mul_t(T::c(12.0)), c3.mul_t(T::c(6.0)), two(c2)];
    let d3 = [c4.mul_t(T::c(24.0)), c3.mul_t(T::c(6.0))];
    (d1, d2, d3)
}

/// |p(x)| at the compensated-evaluation floor: 32·eps²·Σ|cᵢ||x|ⁱ (plus one ulp of slack for
/// the derivative's own rounding).
fn vanishes<T: Real, const N: usize>(c: &[Dd<T>; N], x: T) -> bool {
    let (v, _) = comp_horner(c, x);
    let ax = x.abs();
    let mut s = T::ZERO;
    for ci in c.iter() {
        s = s * ax + ci.hi.abs();
    }
    v.abs() <= T::c(32.0) * T::EPS * T::EPS * s
}

/// Newton on p^(k) (given as `d`) from `x0` inside `radius`, then the multiplicity test.
fn test_multiple<T: Real>(cs: &[Dd<T>; 5], m: usize, x0: T, radius: T) -> Option<T> {
    let (d1, d2, d3) = derivs(cs);
    let x = match m {
        4 => {
            // p''' is linear: x* = −6c3/(24c4) = −c3/(4c4), a double-word quotient.
            let [c4, c3, _, _, _] = *cs;
            -(c3.t() / c4.t()) * T::c(0.25)
        }
        3 => newton(&d2, x0, radius),
        _ => newton(&d1, x0, radius),
    };
    if !x.is_finite() || (x - x0).abs() > radius {
        return None;
    }
    let ok = match m {
        4 => vanishes(cs, x) && vanishes(&d1, x) && vanishes(&d2, x) && vanishes(&d3, x),
        3 => vanishes(cs, x) && vanishes(&d1, x) && vanishes(&d2, x),
        _ => vanishes(cs, x) && vanishes(&d1, x),
    };
    if ok {
        Some(x)
    } else {
        None
    }
}

fn multiple_roots<T: Real>(
    cs: &[Dd<T>; 5],
    zs: &mut Zs<T>,
    mask: &mut [bool; 4],
    fixed: &mut [bool; 4],
    nz: usize,
) -> Option<T> {
    if nz < 2 {
        return None;
    }
    let mut scale = T::ZERO;
    for z in zs.iter().take(nz) {
        scale = scale.max(z.0.abs() + z.1.abs());
    }
    if scale == T::ZERO {
        return None;
    }
    let mut inexact: Option<T> = None;
    // Order indices by real part (fixed network on 4).
    let mut idx = [0usize, 1, 2, 3];
    for _ in 0..4 {
        for j in 0..3usize {
            let (Some(&i0), Some(&i1)) = (idx.get(j), idx.get(j + 1)) else {
                continue;
            };
            let key = |i: usize| {
                if i < nz {
                    zs.get(i).map(|z| z.0).unwrap_or(T::infinity())
                } else {
                    T::infinity()
                }
            };
            if key(i1) < key(i0) {
                if let Some(s) = idx.get_mut(j) {
                    *s = i1;
                }
                if let Some(s) = idx.get_mut(j + 1) {
                    *s = i0;
                }
            }
        }
    }
    // 16·eps^(1/m) rounded up to a power of two (no libm call; the table of `Precision`)
    let tau = |m: usize| -> T {
        if m == 4 {
            T::CLUSTER_TAU4
        } else {
            T::CLUSTER_TAU3
        }
    };
    for m in [4usize, 3] {
        if m > nz {
            continue;
        }
        let mut start = 0usize;
        while start + m <= nz {
            let win = idx.get(start..start + m).unwrap_or(&[]);
            if win.iter().any(|&i| fixed.get(i).copied().unwrap_or(true)) {
                start += 1;
                continue;
            }
            let mut lo_re = T::infinity();
            let mut hi_re = T::neg_infinity();
            let mut max_im = T::ZERO;
            let mut sum = T::ZERO;
            for &i in win {
                if let Some(z) = zs.get(i) {
                    lo_re = lo_re.min(z.0);
                    hi_re = hi_re.max(z.0);
                    max_im = max_im.max(z.1.abs());
                    sum = sum + z.0;
                }
            }
            let mag = lo_re.abs().max(hi_re.abs()) + max_im;
            let t = tau(m) * mag;
            if hi_re - lo_re + max_im > t {
                start += 1;
                continue;
            }
            let center = sum / T::from_i32(m as i32);
            if let Some(x) = test_multiple(cs, m, center, t) {
                for &i in win {
                    if let Some(z) = zs.get_mut(i) {
                        *z = (x, T::ZERO);
                    }
                    if let Some(f) = fixed.get_mut(i) {
                        *f = true;
                    }
                    if let Some(r) = mask.get_mut(i) {
                        *r = true;
                    }
                }
                start += m;
            } else {
                // Not an exact multiple root: shift to the cluster's centre, where the
                // factorization's backward error (a few eps) cannot separate the roots.
                if inexact.is_none() {
                    inexact = cluster_centre(cs, m, center, t);
                }
                start += 1;
            }
        }
    }
    inexact
}

/// The root of p^(m−1) near `x0` (centre of an m-cluster).
fn cluster_centre<T: Real>(cs: &[Dd<T>; 5], m: usize, x0: T, radius: T) -> Option<T> {
    let (_, d2, _) = derivs(cs);
    let x = match m {
        4 => {
            let [c4, c3, _, _, _] = *cs;
            -(c3.t() / c4.t()) * T::c(0.25)
        }
        _ => newton(&d2, x0, radius),
    };
    if x.is_finite() {
        Some(x)
    } else {
        None
    }
}

/// Solve p(x0 + y) = Σ p^(k)(x0)/k! y^k, whose Taylor coefficients (by compensated Horner) are
/// accurate, so the cluster around x0 is resolved as well as the exact coefficients allow.
fn shifted<T: Real>(cs: &[Dd<T>; 5], x0: T) -> Option<Quartic<T>> {
    let (d1, d2, d3) = derivs(cs);
    let q0 = comp_horner_dd(cs, x0);
    let q1 = comp_horner_dd(&d1, x0);
    let q2 = comp_horner_dd(&d2, x0).scalbn(-1);
    // p'''/6 = 4c4·x0 + c3 (exact-ish in double-word)
    let [c4, c3, _, _, _] = *cs;
    let q3 = c4.scalbn(2).mul(Dd::new(x0)).add_accurate(c3);
    let _ = d3;
    let q = quartic_inner([c4, q3, q2, q1, q0], false).ok()?;
    // Back to x; then polish on the original polynomial (x0 + y cancels for roots far from
    // the cluster on the other side of 0).
    let mut zs: Zs<T> = [(T::ZERO, T::ZERO); 4];
    let mut real = [false; 4];
    let mut nz = 0usize;
    for y in q.real.iter().take(q.nr) {
        push_z(&mut zs, &mut real, &mut nz, (x0 + *y, T::ZERO), true);
    }
    for z in q.cplx.iter().take(q.nc) {
        push_z(&mut zs, &mut real, &mut nz, (x0 + z.0, z.1), false);
        push_z(&mut zs, &mut real, &mut nz, (x0 + z.0, -z.1), false);
    }
    aberth(cs, &mut zs, &real, &[false; 4], nz);
    Some(from_zs(&zs, &real, nz))
}
