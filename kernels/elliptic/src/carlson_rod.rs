//! Carlson's R_D and R_J on the rod's arguments (c², Δ², 1), c = |cn|, Δ = dn, from one
//! duplication loop: the z-, φ- and frame terms of a rod point (kernels/elastica `eval.rs`,
//! `frame.rs`), R_D(cn², dn², 1) beside R_J(cn², dn², 1, p) with p = n_c + n cn² (or two R_J
//! with the frame's characteristics).
//!
//! What the fused kernel saves over [`crate::raw::carlson_rd`] + [`crate::raw::carlson_rj`]:
//! - The first duplication step (DLMF 19.26.18) in closed form, as in `carlson_legendre`:
//!   the square roots of (c², Δ², 1) are c, Δ, 1, so λ₀ = cΔ + c + Δ and the new arguments
//!   factor without cancellation, x₁ = (1 + c)(c + Δ)/4, y₁ = (1 + Δ)(c + Δ)/4,
//!   z₁ = (1 + c)(1 + Δ)/4. Only √p is taken (double word), and c² is never rounded.
//! - The first terms in closed form: R_D's is 3/(√z₀ (z₀ + λ₀)) = 3/((1 + c)(1 + Δ)) (a
//!   double-word reciprocal of exact sums); R_J's is 6 R_C(1, 1 + e₀)/d₀ with
//!   d₀ = (√p + c)(√p + Δ)(√p + 1) and e₀ = (√p − c)(√p − Δ)(√p − 1)/d₀,
//!   1 + e₀ = 2√p (p + λ₀)/d₀ (DLMF 19.36.2 in the ratio form of [`crate::carlson_rj`]), with
//!   d₀ as a double word from exact sums.
//! - One loop for every integral: per step four square roots (five with two p), one λ, the
//!   R_D sum term 4^-m/(√z_m (z_m + λ_m)) and the R_J sum terms 6·4^-m R_C(1, 1 + e_m)/d_m
//!   with one reciprocal 1/d_m per p (e_m, 1 + e_m and the term all multiply by it). It runs
//!   until each integral's own stopping test holds (4^-n Q max|A − x_j| < A_n for its mean A,
//!   Q = `rj_q`, as in the general kernels), then each integral takes its series tail about its
//!   own mean (DLMF 19.36.2 to degree 11 in `f64`, 9 in `f32`). The tail weighs 4^-(n+1) of
//!   the result after n loop steps, so for n ≥ 1 it is formed plainly (no double-word mean, no
//!   compensated A^(−3/2)); −20 % instructions for R_D + R_J at +0.0 ulp measured.
//! - Where the arguments are spread (min(x, y) < z/4: c + Δ → 0, i.e. m → 1 with cn → 0) the
//!   steps run in double word (λ from `lambda_dw`, R_D's term a double-word reciprocal): there
//!   the plain loop loses up to 4 ulp in R_D, as do the general kernels (3.35 ulp measured on
//!   the rod's m → 1 set). Generic rod points never take these steps.
//!
//! Functions: [`rd_rj_rod`] (position: z and φ terms), [`rj2_rod`] (frame: ψ⁺ and ψ⁻),
//! [`rd_rod`], [`rj_rod`] (one term), [`rd_rjn_rod`] (any number of R_J beside an optional R_D).
//! Instructions per call on the generic bench rod (callgrind, `benches/src/bin/
//! callgrind_carlson_rod.rs`): `f64` 1248 for R_D + R_J against 1891 for `carlson_rd` +
//! `carlson_rj` (0.66×), 1568 for two R_J against 2115 (0.74×); `f32` 1118 / 1605 (0.70×),
//! 1344 / 1759 (0.76×).
//!
//! Domain of the fast path: 0 ≤ c, Δ ≤ 1 (any order: the integrals are symmetric in their
//! first arguments; the rod has c ≤ Δ), c + Δ ≥ 2^-60, and 2^-120 ≤ p ≤ 2^20 (the rod's
//! p = 1 − ν sn² lies in (0, 2]). Outside it (m = 1 − O(2^-120) with cn → 0, NaN, p ≤ 0 or
//! huge) the functions return the general kernels' values on (fl(c²), fl(Δ²), 1), so they are
//! total, never panic and never loop beyond a fixed count. The loop is capped at
//! `T::CARLSON_ITERS` (48 / 26); its worst case over the fast-path domain (unit test
//! `rod_worst_iterations`): 7 duplications after the closed-form step in `f64`, 6 in `f32` for
//! p ≤ 2 (c + Δ = 2^-60); 17 / 16 at p = 2^20, where duplication converges only linearly.
//!
//! Accuracy (host-tests `elliptic_carlson_rod`, against MPFR at the exact c², Δ²): see
//! [`rd_rj_rod`].
use crate::carlson_common::{div_small_dw, lambda_dw, recip_prod_dw, rsqrt3_mul1p, sqrt_dw};
use crate::carlson_rc::rc1;
use crate::carlson_rd::{rj_q, series_j_t};
use elastica_real::Real;

/// Smallest c + Δ of the fast path: 2^-60 (below it the general kernels' limit forms).
#[inline(always)]
fn w_min<T: Real>() -> T {
    T::c(8.673617379884035e-19)
}

/// Whether (c, Δ, p) lie in the fast path's domain (NaN: no).
#[inline(always)]
fn fast_ok<T: Real>(c: T, d: T, p: T) -> bool {
    let p_min = T::c(7.52316384526264e-37); // 2^-120
    let p_max = T::c(1048576.0); // 2^20
    c >= T::ZERO
        && d >= T::ZERO
        && c <= T::ONE
        && d <= T::ONE
        && c + d >= w_min::<T>()
        && p >= p_min
        && p <= p_max
}

/// (R_D(c², Δ², 1), R_J(c², Δ², 1, p)) from one duplication loop (see the module docs).
///
/// Domain: c, Δ ≥ 0 with c² + Δ² > 0 and p > 0, finite (the rod: c = |cn|, Δ = dn,
/// p = n_c + n cn²). The fast path covers 0 ≤ c, Δ ≤ 1, c + Δ ≥ 2^-60, p ∈ [2^-120, 2^20];
/// elsewhere the result is that of `raw::carlson_rd(c², Δ², 1)` and
/// `raw::carlson_rj(c², Δ², 1, p)`.
///
/// Accuracy (host-tests `elliptic_carlson_rod`, against MPFR at the exact c², Δ², 7 sets:
/// generic, m → 1, cn → 0, m = 1, p → 0, p up to 2^20, p ≈ c², Δ², 1): R_D max 1.37 ulp `f64`,
/// 1.47 `f32`; R_J max 3.28 / 2.58 for p ≤ 2 (the rod's range; worst at m = 1) and 3.78 /
/// 3.99 at p up to 2^20 (as the general kernel there: 3.81 / 3.99). Budgets 3 and 4. The
/// general kernels on (fl(c²), fl(Δ²), 1), today's rod path, measure R_D 3.35 / 3.01 on the
/// same sets (m → 1), where the plain duplication loses up to 4 ulp (see the spread steps in
/// the source).
///
/// ```
/// use elastica_elliptic::raw::{carlson_rd, carlson_rd_rj_rod, carlson_rj};
/// let (c, d, p) = (0.6f64, 0.8, 0.7);
/// let (rd, rj) = carlson_rd_rj_rod(c, d, p);
/// assert!((rd - carlson_rd(c * c, d * d, 1.0)).abs() < 1e-14 * rd);
/// assert!((rj - carlson_rj(c * c, d * d, 1.0, p)).abs() < 1e-14 * rj);
/// ```
#[inline]
pub fn rd_rj_rod<T: Real>(c: T, d: T, p: T) -> (T, T) {
    if SMALL || !fast_ok(c, d, p) {
        return general_rd_rj(c, d, p);
    }
    let (rd, [rj]) = fused::<T, true, 1>(c, d, [p]);
    (rd, rj)
}

/// (R_J(c², Δ², 1, p₁), R_J(c², Δ², 1, p₂)) from one duplication loop (the frame's ψ⁺ and
/// ψ⁻ terms). Domain and fast path as [`rd_rj_rod`] (both p in [2^-120, 2^20]).
/// Accuracy (host-tests `elliptic_carlson_rod`): as the R_J of [`rd_rj_rod`] (max 3.28 ulp
/// `f64`, 2.58 `f32` for p ≤ 2; 3.78 / 3.99 up to 2^20; budget 4).
#[inline]
pub fn rj2_rod<T: Real>(c: T, d: T, p1: T, p2: T) -> (T, T) {
    if SMALL || !(fast_ok(c, d, p1) && fast_ok(c, d, p2)) {
        return general_rj2(c, d, p1, p2);
    }
    let (_, [r1, r2]) = fused::<T, false, 2>(c, d, [p1, p2]);
    (r1, r2)
}

/// R_D(c², Δ², 1) alone (the rod's z term where its φ term vanishes, k_φ = 0). Domain and
/// fast path as [`rd_rj_rod`] without p. Accuracy: as the R_D of [`rd_rj_rod`].
#[inline]
pub fn rd_rod<T: Real>(c: T, d: T) -> T {
    if SMALL || !fast_ok(c, d, T::ONE) {
        return general_rd(c, d);
    }
    fused::<T, true, 0>(c, d, []).0
}

/// R_J(c², Δ², 1, p) alone (the frame's ζ term, a frame term beside no other). Domain and
/// fast path as [`rd_rj_rod`]. Accuracy: as the R_J of [`rd_rj_rod`].
#[inline]
pub fn rj_rod<T: Real>(c: T, d: T, p: T) -> T {
    if SMALL || !fast_ok(c, d, p) {
        return general_rj(c, d, p);
    }
    let (_, [r]) = fused::<T, false, 1>(c, d, [p]);
    r
}

/// The general form: R_D(c², Δ², 1) if `RD` (else 0) and R_J(c², Δ², 1, p_k) for each of the
/// `N` values p_k, from one loop (e.g. a frame sample's position and its ψ⁺, ψ⁻ and ζ terms:
/// `RD = true, N = 4`). Domain and fast path as [`rd_rj_rod`] (every p_k in it, else the
/// general kernels for all). Accuracy: as [`rd_rj_rod`] (the same code; host-tests measure
/// N = 0, 1, 2).
#[inline]
pub fn rd_rjn_rod<T: Real, const RD: bool, const N: usize>(c: T, d: T, ps: [T; N]) -> (T, [T; N]) {
    if SMALL || !(fast_ok(c, d, T::ONE) && ps.iter().all(|&p| fast_ok(c, d, p))) {
        let rd = if RD { general_rd(c, d) } else { T::ZERO };
        return (rd, ps.map(|p| general_rj(c, d, p)));
    }
    fused::<T, RD, N>(c, d, ps)
}

/// The `small` feature (code size, docs/firmware.md): the rod entry points are the general
/// kernels on (c², Δ², 1), as before the fused loop; each (RD, N) instantiation of the fused
/// loop is 3.8–6.9 KiB of `.text` on thumbv7em at opt "s" (15.4 KiB for the three of a
/// positions-only f32 rod, `bash scripts/firmware.sh symbols rod-pos-f32 small`), while the
/// general kernels are linked anyway as its fallback.
const SMALL: bool = cfg!(feature = "small");

#[cfg_attr(not(feature = "small"), cold)]
#[inline(never)]
fn general_rd<T: Real>(c: T, d: T) -> T {
    crate::carlson_rd::rd(c * c, d * d, T::ONE)
}

#[cfg_attr(not(feature = "small"), cold)]
#[inline(never)]
fn general_rd_rj<T: Real>(c: T, d: T, p: T) -> (T, T) {
    let (x, y) = (c * c, d * d);
    (
        crate::carlson_rd::rd(x, y, T::ONE),
        crate::carlson_rj::rj(x, y, T::ONE, p),
    )
}

#[cfg_attr(not(feature = "small"), cold)]
#[inline(never)]
fn general_rj<T: Real>(c: T, d: T, p: T) -> T {
    crate::carlson_rj::rj(c * c, d * d, T::ONE, p)
}

#[cfg_attr(not(feature = "small"), cold)]
#[inline(never)]
fn general_rj2<T: Real>(c: T, d: T, p1: T, p2: T) -> (T, T) {
    let (x, y) = (c * c, d * d);
    (
        crate::carlson_rj::rj(x, y, T::ONE, p1),
        crate::carlson_rj::rj(x, y, T::ONE, p2),
    )
}

/// One R_J's state through the loop: its p_m, mean A_m and stopping bound q_m, the first term
/// 6 R_C(1, 1 + e₀)/d₀ / 6 as (head, head_l) and the later terms' sum.
#[derive(Clone, Copy)]
struct JState<T> {
    p: T,
    a: T,
    q: T,
    head: T,
    head_l: T,
    sum: T,
}

/// max |a − v| over `vs` (plain compare-selects: the arguments are finite).
#[inline(always)]
fn spread<T: Real>(a: T, vs: [T; 4]) -> T {
    let mut m = T::ZERO;
    for v in vs {
        let e = (a - v).abs();
        if e > m {
            m = e;
        }
    }
    m
}

/// The fused duplication: R_D(c², Δ², 1) if `RD` (else 0) and R_J(c², Δ², 1, p_k) for each
/// of the `NJ` values p_k. Preconditions: the fast-path domain ([`fast_ok`]).
///
/// Not inlined: one copy per (RD, NJ) in an image, shared by every caller (the rod's z/φ
/// terms, FastRod's samples, the frame's ψ± terms). Inlined into each call site it made the
/// positions-only f32 rod image 15.9 KiB larger (`cyl_at` alone 0x3e1c bytes at opt "s",
/// `bash scripts/firmware.sh symbols rod-pos-f32 small`), for a call's worth of speed.
#[inline(never)]
fn fused<T: Real, const RD: bool, const NJ: usize>(c: T, d: T, ps: [T; NJ]) -> (T, [T; NJ]) {
    let quarter = T::c(0.25);
    let fifth = T::c(0.2);
    let qf = rj_q::<T>();
    // --- closed-form first step: √x₀ = c, √y₀ = Δ, √z₀ = 1 ---
    let (u, ul) = T::ONE.two_sum(c); // 1 + c
    let (v, vl) = T::ONE.two_sum(d); // 1 + Δ
    let (w, wl) = c.two_sum(d); // c + Δ
    let (cd, cdl) = c.two_prod(d);
    // λ₀ = cΔ + (c + Δ) as a double word (it enters p₁ and 1 + e₀)
    let (lam, lam_e) = cd.two_sum(w);
    let lam_l = lam_e + (cdl + wl);
    // x₁, y₁, z₁ with the first-order corrections of the sums
    let x = (u * w + (ul * w + u * wl)) * quarter;
    let y = (v * w + (vl * w + v * wl)) * quarter;
    let z = (u * v + (ul * v + u * vl)) * quarter;
    // R_D's first term / 3: 1/(√z₀ (z₀ + λ₀)) = 1/((1 + c)(1 + Δ)), double word
    let (hd, hdl) = if RD {
        recip_prod_dw((u, ul), (v, vl))
    } else {
        (T::ZERO, T::ZERO)
    };
    let mut js = ps.map(|p| {
        // d₀ = (√p + c)(√p + Δ)(√p + 1) = dh + dl, dl from the sums' low words
        let (sp, spl) = sqrt_dw(p);
        let add = |t: T| {
            let (h, l) = sp.two_sum(t);
            (h, l + spl)
        };
        let (a1, a2, a3) = (add(c), add(d), add(T::ONE));
        let h12 = a1.0 * a2.0;
        let dh = h12 * a3.0;
        let dl = a3.1 * h12 + (a1.1 * a2.0 + a1.0 * a2.1) * a3.0;
        let qd = T::ONE / dh;
        // e₀ and 1 + e₀ enter R_C only with weight e/3: qd suffices
        let e = (sp - c) * (sp - d) * (sp - T::ONE) * qd;
        let pl = (p + lam) + lam_l;
        let t = T::TWO * sp * pl * qd;
        let th = rc1(e, t) * qd;
        let p1 = pl * quarter;
        let a = (x + y + z + p1 + p1) * fifth;
        JState {
            p: p1,
            a,
            q: qf * spread(a, [x, y, z, p1]),
            head: th,
            head_l: -th * (dl * qd),
            sum: T::ZERO,
        }
    });
    let (mut x, mut y, mut z) = (x, y, z);
    let mut ad = (x + y + T::THREE * z) * fifth;
    let mut qdd = if RD {
        qf * spread(ad, [x, y, z, z])
    } else {
        T::ZERO
    };
    // R_D's later terms, summed with compensation (for c + Δ → 0 they grow like 2^m)
    let mut sum_d = T::ZERO;
    let mut sum_dc = T::ZERO;
    let mut fac = quarter;
    let mut n = 0;
    // Spread arguments (min(x, y) < z/4: c + Δ small, m → 1 and cn → 0): there every step's
    // term weighs O(1) (they grow like 2^m until the arguments meet) and the rounding of each
    // λ_m reaches the result with weight O(1); plain steps measured 4.0 ulp for R_D (m = 1,
    // c = Δ = sech w). These steps carry x, y, z as double words with λ from double-word square
    // roots and error-free products (`lambda_dw`), and R_D's term as a double-word
    // reciprocal: 2.1 ulp. Once min(x, y) ≥ z/4 the spread only shrinks: plain steps follow.
    if x.min(y) < quarter * z && n < T::CARLSON_ITERS {
        let dw = |a: T, al: T, b: T, bl: T| {
            let (h, e) = a.two_prod(b);
            (h * quarter, (e + (al * b + a * bl)) * quarter)
        };
        let (mut xx, mut yy, mut zz) = (dw(u, ul, w, wl), dw(v, vl, w, wl), dw(u, ul, v, vl));
        while n < T::CARLSON_ITERS
            && xx.0.min(yy.0) < quarter * zz.0
            && (qdd >= ad || js.iter().any(|j| j.q >= j.a))
        {
            let (dx, dy, dz) = (sqrt_dw2(xx), sqrt_dw2(yy), sqrt_dw2(zz));
            let (lh, ll) = lambda_dw(dx, dy, dz);
            if RD {
                let (wh, we) = zz.0.two_sum(lh);
                let (t, tl) = recip_prod_dw(dz, (wh, we + (ll + zz.1)));
                let (s, e) = sum_d.two_sum(fac * t);
                sum_d = s;
                sum_dc = sum_dc + (e + fac * tl);
            }
            let (sx, sy, sz) = (dx.0, dy.0, dz.0);
            for j in js.iter_mut() {
                let sp = j.p.sqrt();
                let dd = (sp + sx) * (sp + sy) * (sp + sz);
                let qd = T::ONE / dd;
                let e = (sp - sx) * (sp - sy) * (sp - sz) * qd;
                let pl = (j.p + lh) + ll;
                let t = T::TWO * sp * pl * qd;
                j.sum = j.sum + fac * rc1(e, t) * qd;
                j.p = pl * quarter;
                j.a = (j.a + lh) * quarter;
                j.q = j.q * quarter;
            }
            let up = |a: (T, T)| {
                let (h, e) = a.0.two_sum(lh);
                (h * quarter, (e + (a.1 + ll)) * quarter)
            };
            xx = up(xx);
            yy = up(yy);
            zz = up(zz);
            fac = fac * quarter;
            ad = (ad + lh) * quarter;
            qdd = qdd * quarter;
            n += 1;
        }
        x = xx.0 + xx.1;
        y = yy.0 + yy.1;
        z = zz.0 + zz.1;
    }
    while n < T::CARLSON_ITERS && (qdd >= ad || js.iter().any(|j| j.q >= j.a)) {
        let (sx, sy, sz) = (x.sqrt(), y.sqrt(), z.sqrt());
        let lam = sx * (sy + sz) + sy * sz;
        if RD {
            let (s, e) = sum_d.two_sum(fac / (sz * (z + lam)));
            sum_d = s;
            sum_dc = sum_dc + e;
        }
        for j in js.iter_mut() {
            let sp = j.p.sqrt();
            let dd = (sp + sx) * (sp + sy) * (sp + sz);
            let qd = T::ONE / dd;
            let e = (sp - sx) * (sp - sy) * (sp - sz) * qd;
            let t = T::TWO * sp * (j.p + lam) * qd;
            j.sum = j.sum + fac * rc1(e, t) * qd;
            j.p = (j.p + lam) * quarter;
            j.a = (j.a + lam) * quarter;
            j.q = j.q * quarter;
        }
        fac = fac * quarter;
        x = (x + lam) * quarter;
        y = (y + lam) * quarter;
        z = (z + lam) * quarter;
        ad = (ad + lam) * quarter;
        qdd = qdd * quarter;
        n += 1;
    }
    let rd = if RD {
        // R_D = 3(hd + hdl) + 3 Σ + 4^-n R_D(x_n, y_n, z_n); 3·hd exactly as a double word
        // (the sum Σ dominates for c + Δ → 0: add it to hd exactly first)
        let (hi, lo) = hd.two_sum(sum_d);
        let tail = if n == 0 {
            rd_tail::<T, true>(x, y, z)
        } else {
            rd_tail::<T, false>(x, y, z)
        };
        let lo = lo + ((hdl + sum_dc) + fac * tail * T::c(1.0 / 3.0));
        let (h3, e3) = (hi + hi).two_sum(hi);
        h3 + (e3 + T::THREE * lo)
    } else {
        T::ZERO
    };
    let out = js.map(|j| {
        // R_J = 6(head + head_l) + 6 Σ + 4^-n R_J(x_n, y_n, z_n, p_n); 6·head as a double word
        let (hi, lo) = j.head.two_sum(j.sum);
        let tail = if n == 0 {
            rj_tail::<T, true>(x, y, z, j.p)
        } else {
            rj_tail::<T, false>(x, y, z, j.p)
        };
        let lo = lo + (j.head_l + fac * tail * T::c(1.0 / 6.0));
        let (h3, e3) = (hi + hi).two_sum(hi);
        (h3 + h3) + ((e3 + e3) + T::c(6.0) * lo)
    });
    (rd, out)
}

/// √(h + l) as a double word for a double word (h, l), h > 0 normal: s = fl(√h) and the
/// first-order low part ((h − s²) + l)/(2s) (as `carlson_common::sqrt_dw`, with l).
#[inline(always)]
fn sqrt_dw2<T: Real>(a: (T, T)) -> (T, T) {
    let s = a.0.sqrt();
    let (ss, se) = s.two_prod(s);
    (s, (((a.0 - ss) - se) + a.1) / (s + s))
}

/// R_D(x, y, z) by its series about the mean A = (x + y + 3z)/5, for arguments within the
/// R_D/R_J tolerance (as the tail of `carlson_rd`). With `DW` the mean is a double word and
/// A^(−3/2) is formed with its roundings removed (`rsqrt3_mul1p`), as in the general kernel,
/// where the tail is most of the result; without, plainly as (1/A)·√(1/A): the fused loop's
/// tail weighs 4^-(n+1) of the result, ≤ 1/16 once the loop has run (n ≥ 1), so its roundings
/// (≈ 2 ulp of the tail) reach the result as ≤ 0.13 ulp, and the plain form saves about 70
/// instructions per tail (callgrind, `f64`).
#[inline(always)]
fn rd_tail<T: Real, const DW: bool>(x: T, y: T, z: T) -> T {
    let (a, al) = if DW {
        let (s1, e1) = x.two_sum(y);
        let (z3, ez) = (z + z).two_sum(z);
        let (s2, e2) = s1.two_sum(z3);
        div_small_dw(s2, (e1 + ez) + e2, 5)
    } else {
        ((x + y + T::THREE * z) * T::c(0.2), T::ZERO)
    };
    let inv = T::ONE / a;
    let xx = ((a - x) + al) * inv;
    let yy = ((a - y) + al) * inv;
    let zz = -(xx + yy) / T::THREE;
    let xy = xx * yy;
    let z2 = zz * zz;
    let e2 = xy - T::c(6.0) * z2;
    let e3 = (T::THREE * xy - T::c(8.0) * z2) * zz;
    let e4 = T::THREE * (xy - z2) * z2;
    let e5 = xy * z2 * zz;
    let t = series_j_t(e2, e3, e4, e5);
    if DW {
        rsqrt3_mul1p(a, t - T::c(1.5) * al * inv)
    } else {
        let r = inv * inv.sqrt();
        r + r * t
    }
}

/// R_J(x, y, z, p) by its series about the mean A = (x + y + z + 2p)/5, for arguments within
/// the R_J tolerance (as the tail of `carlson_rj`); `DW` as in [`rd_tail`].
#[inline(always)]
fn rj_tail<T: Real, const DW: bool>(x: T, y: T, z: T, p: T) -> T {
    let (a, al) = if DW {
        let (s1, e1) = x.two_sum(y);
        let (s2, e2) = s1.two_sum(z);
        let (s3, e3) = s2.two_sum(p + p);
        div_small_dw(s3, (e1 + e2) + e3, 5)
    } else {
        ((x + y + z + (p + p)) * T::c(0.2), T::ZERO)
    };
    let inv = T::ONE / a;
    let xx = ((a - x) + al) * inv;
    let yy = ((a - y) + al) * inv;
    let zz = ((a - z) + al) * inv;
    let pp = -(xx + yy + zz) * T::HALF;
    let xyz = xx * yy * zz;
    let p2 = pp * pp;
    let e2 = xx * yy + xx * zz + yy * zz - T::THREE * p2;
    let e3 = xyz + T::TWO * e2 * pp + T::c(4.0) * p2 * pp;
    let e4 = (T::TWO * xyz + e2 * pp + T::THREE * p2 * pp) * pp;
    let e5 = xyz * p2;
    let t = series_j_t(e2, e3, e4, e5);
    if DW {
        rsqrt3_mul1p(a, t - T::c(1.5) * al * inv)
    } else {
        let r = inv * inv.sqrt();
        r + r * t
    }
}

/// Number of duplications of the fast path after the closed-form step (unit test).
#[cfg(test)]
pub(crate) fn rod_iterations<T: Real>(c: T, d: T, p: T) -> u32 {
    // the loop of `fused` re-run with its stopping tests only
    let quarter = T::c(0.25);
    let qf = rj_q::<T>();
    let lam0 = c * d + c + d;
    let mut x = (T::ONE + c) * (c + d) * quarter;
    let mut y = (T::ONE + d) * (c + d) * quarter;
    let mut z = (T::ONE + c) * (T::ONE + d) * quarter;
    let mut p = (p + lam0) * quarter;
    let mut aj = (x + y + z + p + p) * T::c(0.2);
    let mut qj = qf * spread(aj, [x, y, z, p]);
    let mut ad = (x + y + T::THREE * z) * T::c(0.2);
    let mut qd = qf * spread(ad, [x, y, z, z]);
    let mut n = 0;
    while n < T::CARLSON_ITERS && (qd >= ad || qj >= aj) {
        let (sx, sy, sz) = (x.sqrt(), y.sqrt(), z.sqrt());
        let lam = sx * (sy + sz) + sy * sz;
        x = (x + lam) * quarter;
        y = (y + lam) * quarter;
        z = (z + lam) * quarter;
        p = (p + lam) * quarter;
        aj = (aj + lam) * quarter;
        ad = (ad + lam) * quarter;
        qj = qj * quarter;
        qd = qd * quarter;
        n += 1;
    }
    n
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Worst-case duplication count over c, Δ on log grids down to c + Δ = 2^-60 and p on a
    /// log grid over [2^-120, p_hi].
    fn worst<T: Real>(p_hi: f64) -> u32 {
        let mut worst = 0;
        let mut c = T::ONE;
        while c > w_min::<T>() * T::c(0.25) {
            let mut d = T::ONE;
            while d >= c * T::c(0.5) {
                if c + d >= w_min::<T>() {
                    let mut p = T::c(p_hi);
                    while p >= T::c(7.52316384526264e-37) {
                        worst = worst.max(rod_iterations(c, d, p));
                        p = p * T::c(0.3);
                    }
                }
                d = d * T::c(0.6);
            }
            c = c * T::c(0.6);
        }
        worst
    }

    #[test]
    fn rod_worst_iterations() {
        let w = [
            worst::<f64>(2.0),
            worst::<f32>(2.0),
            worst::<f64>(1048576.0),
            worst::<f32>(1048576.0),
        ];
        assert_eq!(w, [7, 6, 17, 16]);
        assert!(w[2] < f64::CARLSON_ITERS && w[3] < f32::CARLSON_ITERS);
    }

    /// The fused kernel against the general kernels (host-tests compare both with MPFR; this
    /// is a quick consistency check over the rod's arguments).
    #[test]
    fn rod_fused_matches_general_kernels() {
        for i in 0..=40 {
            let phi = core::f64::consts::FRAC_PI_2 * i as f64 / 40.0;
            for m in [0.0, 1e-9, 0.3, 0.5, 0.9, 0.999, 1.0 - 1e-12, 1.0] {
                for nu in [-1.0, -0.3, 0.0, 0.2, 0.7, 0.999, 1.0 - 1e-9] {
                    let (s, c) = libm::sincos(phi);
                    let d2 = (1.0 - m) + m * c * c;
                    let d = libm::sqrt(d2);
                    let p = 1.0 - nu * s * s;
                    if c + d == 0.0 || p <= 0.0 {
                        continue;
                    }
                    let (c2, d2) = (c * c, d * d);
                    let rd0 = crate::carlson_rd::rd(c2, d2, 1.0);
                    let rj0 = crate::carlson_rj::rj(c2, d2, 1.0, p);
                    let (rd, rj) = rd_rj_rod(c, d, p);
                    assert!((rd - rd0).abs() <= 4e-15 * rd0, "R_D {phi} {m}: {rd} {rd0}");
                    assert!(
                        (rj - rj0).abs() <= 4e-15 * rj0,
                        "R_J {phi} {m} {nu}: {rj} {rj0}"
                    );
                    let p2 = 0.5 * p + 0.25;
                    let rj20 = crate::carlson_rj::rj(c2, d2, 1.0, p2);
                    let (a, b) = rj2_rod(c, d, p, p2);
                    assert!((a - rj0).abs() <= 4e-15 * rj0, "R_J(1) {phi} {m} {nu}");
                    assert!((b - rj20).abs() <= 4e-15 * rj20, "R_J(2) {phi} {m} {nu}");
                    assert_eq!(rj_rod(c, d, p), rj2_rod(c, d, p, p).0);
                    let (rd3, [a3, b3, c3]) = rd_rjn_rod::<f64, true, 3>(c, d, [p, p2, 1.0]);
                    let rj30 = crate::carlson_rj::rj(c2, d2, 1.0, 1.0);
                    assert!((rd3 - rd0).abs() <= 4e-15 * rd0, "R_D(3) {phi} {m}");
                    assert!((a3 - rj0).abs() <= 4e-15 * rj0, "R_J(3) {phi} {m} {nu}");
                    assert!((b3 - rj20).abs() <= 4e-15 * rj20, "R_J(3) {phi} {m} {nu}");
                    assert!((c3 - rj30).abs() <= 4e-15 * rj30, "R_J(3) {phi} {m} {nu}");
                }
            }
        }
    }

    /// Outside the fast path the general kernels' values (no NaN from the fast path's
    /// formulas, no panic).
    #[test]
    fn rod_fallback() {
        let (c, d) = (0.0f64, 1e-20);
        let (rd, rj) = rd_rj_rod(c, d, 0.5);
        assert_eq!(rd, crate::carlson_rd::rd(0.0, 1e-40, 1.0));
        assert_eq!(rj, crate::carlson_rj::rj(0.0, 1e-40, 1.0, 0.5));
        let (rd, rj) = rd_rj_rod(0.5f32, 0.7, -0.5);
        assert_eq!(rj, crate::carlson_rj::rj(0.25, 0.7 * 0.7, 1.0, -0.5));
        assert!(rd.is_finite());
        assert!(rd_rj_rod(f64::NAN, 0.5, 0.5).0.is_nan());
    }
}
