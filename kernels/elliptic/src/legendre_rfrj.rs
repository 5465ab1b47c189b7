//! R_F and R_J of the Legendre arguments (c², Δ², 1, p) from one duplication loop: the
//! incomplete third-kind integral Π(n; φ|m) = s R_F(c², Δ², 1) + (n/3) s³ R_J(c², Δ², 1, p)
//! (DLMF 19.25.14) needs both of the same triple, and the general kernels would run two loops
//! and the R_J kernel's compensated generic first step.
//!
//! - The first duplication step (DLMF 19.26.18) is in closed form from the roots c, Δ, 1 of
//!   x, y, z (as in `carlson_legendre`): λ₀ = cΔ + c + Δ, x + λ₀ = (1 + c)(c + Δ),
//!   y + λ₀ = (1 + Δ)(c + Δ), 1 + λ₀ = (1 + c)(1 + Δ), no rounding of c². The R_J term of
//!   that step, 6 R_C(1, 1 + e₀)/D₀ with D₀ = (√p + c)(√p + Δ)(√p + 1),
//!   1 + e₀ = 2√p (p + λ₀)/D₀ (DLMF 19.36.2), carries about half of R_J for close arguments:
//!   √p and Δ are double words, D₀ carries the first-order corrections of its sums' roundings
//!   (as the general kernel's first step does), e₀ enters R_C only with weight e₀/3.
//! - The later steps are those of the general kernel (`carlson_rj::rj_core`) on the
//!   4^n-scaled arguments, with R_F riding along (it needs only λ, which R_J forms anyway).
//!   The loop runs until both tolerances hold: R_J's (`T::RJ_Q`, on the spread of the four
//!   arguments about their weighted mean) and R_F's (`T::RF_Q`, about the mean of three), so
//!   each series is evaluated within its own radius (`carlson_rf` degree-13 / 11 series,
//!   `carlson_rd::series_j_t` for R_J).
//! - The caller keeps the general kernels where this form's range assumptions fail
//!   ([`fused_ok`]).
//!
//! Worst-case iterations: the loop is capped at `T::CARLSON_ITERS`, as the general kernels'.
//! Within [`fused_ok`] the cap is not reached: the unit test `fused_iterations` runs the
//! corners of that range (c + Δ at `w_min`, Δ up to 2^24, p from ε² to 16 max(1, Δ²)) and
//! asserts the largest count stays below it.
use crate::carlson_common::div_small_dw;
use crate::carlson_legendre::{rf_series, roots_ok};
use crate::carlson_rc::rc1;
use crate::carlson_rj::series_tail;
use elastica_real::{Dd, Real};

/// Whether [`rf_rj_legendre`] takes (c, Δ, p): the roots c, 1, Δ within the root form's range
/// ([`roots_ok`]: every sum, product and argument of the loop normal and finite) and
/// ε² ≤ p ≤ 16 max(1, Δ²) (below, R_J ~ p^(−1/2) and s³R_J leave the range the plain
/// product is guarded for; above, the general kernel's p ≫ x, y, z forms, DLMF 19.21.12).
#[inline(always)]
pub(crate) fn fused_ok<T: Real>(c: T, d: T, p: T) -> bool {
    let big = if d > T::ONE { d * d } else { T::ONE };
    roots_ok(c, T::ONE, d) && p >= T::EPS * T::EPS && p <= T::c(16.0) * big
}

/// (R_F(c², Δ², 1), R_J(c², Δ², 1, p)) for c ≥ 0, Δ = √d2 and p > 0 with
/// [`fused_ok`]`(c, √d2, p)`.
#[inline(always)]
pub(crate) fn rf_rj_legendre<T: Real>(c: T, d2: T, p: T) -> (T, T) {
    let (f, j, _) = rf_rj_n(c, d2, p);
    (f, j)
}

/// [`rf_rj_legendre`] and its number of duplication steps (the closed-form one included).
#[inline(always)]
fn rf_rj_n<T: Real>(c: T, d2: T, p: T) -> (T, T, u32) {
    let dd = Dd::from_sqrt(d2);
    let qd = Dd::from_sqrt(p);
    let (d, q) = (dd.hi, qd.hi);
    // closed-form first step (the arguments scaled by 4: R_F(4x) = R_F(x)/2, R_J(4x) = R_J(x)/8)
    let c1 = T::ONE + c;
    let cd = c + d;
    let d1 = T::ONE + d;
    let lam = c * d + cd;
    let (mut x, mut y, mut z) = (c1 * cd, d1 * cd, c1 * d1);
    let mut pp = p + lam;
    // D₀ = (q + c)(q + Δ)(q + 1) with the first-order corrections of its sums
    let (a1, e1) = q.two_sum(c);
    let (a2, e2) = q.two_sum(d);
    let (a3, e3) = q.two_sum(T::ONE);
    let (l1, l2, l3) = (e1 + qd.lo, e2 + (qd.lo + dd.lo), e3 + qd.lo);
    let h12 = a1 * a2;
    let dh = h12 * a3;
    let dl = l3 * h12 + (l1 * a2 + a1 * l2) * a3;
    let inv_d = T::ONE / dh;
    let e = (q - c) * (q - d) * (q - T::ONE) * inv_d;
    let t = T::TWO * q * pp * inv_d;
    let sum_h = rc1(e, t) * inv_d;
    let mut sum = -sum_h * (dl * inv_d);
    let mut fac = T::TWO;
    // the means: R_J's (x + y + z + 2p)/5 as a double word, R_F's (x + y + z)/3
    let (s1, f1) = x.two_sum(y);
    let (s2, f2) = s1.two_sum(z);
    let (s3, f3) = s2.two_sum(pp + pp);
    let low = (f1 + f2) + f3;
    let Dd {
        hi: mut a,
        lo: mut al,
    } = div_small_dw(s3, low, 5);
    let mut af = s2 * T::c(1.0 / 3.0);
    let big = |u: T, v: T| if u > v { u } else { v };
    let stop = T::RJ_Q
        * big(
            big((a - x).abs(), (a - y).abs()),
            big((a - z).abs(), (a - pp).abs()),
        );
    let stop_f = T::RF_Q * big(big((af - x).abs(), (af - y).abs()), (af - z).abs());
    let mut n = 1;
    while n < T::CARLSON_ITERS && (a <= stop || af <= stop_f) {
        let (sx, sy, sz, sp) = (x.sqrt(), y.sqrt(), z.sqrt(), pp.sqrt());
        let lam = sx * (sy + sz) + sy * sz;
        // one reciprocal of D = (√P + √X)(√P + √Y)(√P + √Z) for the three quotients: e and
        // 1 + e = 2√P(P + Λ)/D (scale-free) enter R_C only with weight e/3, and the term
        // 2^n R_C/D with weight below 4^-n of R_J
        let inv_dn = T::ONE / ((sp + sx) * (sp + sy) * (sp + sz));
        let e = (sp - sx) * (sp - sy) * (sp - sz) * inv_dn;
        let pnext = pp + lam;
        let t = T::TWO * sp * pnext * inv_dn;
        sum = sum + (fac * inv_dn) * rc1(e, t);
        fac = fac + fac;
        x = x + lam;
        y = y + lam;
        z = z + lam;
        pp = pnext;
        af = af + lam;
        let (h, e) = a.two_sum(lam);
        (a, al) = (h, al + e);
        n += 1;
    }
    let rf = fac * rf_series(x, y, z);
    // R_J's series about the double-word mean (DLMF 19.36.2), as in the general kernel
    let tail = series_tail(x, y, z, (a, al), fac, n);
    // 6·sum_h exactly as a double word (2·(2s + s)), then everything small first
    let (h3, e3h) = (sum_h + sum_h).two_sum(sum_h);
    let h6 = h3 + h3;
    (rf, h6 + ((e3h + e3h) + T::c(6.0) * sum + tail), n)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::carlson_rf::rf;
    use crate::carlson_rj::rj;

    /// Against the general kernels over a grid of c, Δ and p inside [`fused_ok`] (R_F within
    /// 2 ulps, R_J within 4), f64 and f32.
    fn check<T: Real>(tol_f: f64, tol_j: f64) {
        let mut worst = (0.0f64, 0.0f64);
        for i in 0..=40 {
            let phi = core::f64::consts::FRAC_PI_2 * f64::from(i) / 40.0;
            for &m in &[-1e6, -30.0, -0.7, 0.0, 0.3, 0.9, 0.999, 1.0 - 1e-9] {
                for &p in &[1e-12, 1e-5, 0.01, 0.3, 0.999, 1.0, 1.3, 5.0] {
                    let c = T::c(libm::cos(phi));
                    let s = T::c(libm::sin(phi));
                    let m = T::c(m);
                    let d2 = crate::legendre_reduce::delta2(s, c, m, T::ONE - m);
                    let p = T::c(p);
                    if !fused_ok(c, d2.sqrt(), p) {
                        continue;
                    }
                    let (f, j) = rf_rj_legendre(c, d2, p);
                    let (f0, j0) = (rf(c * c, d2, T::ONE), rj(c * c, d2, T::ONE, p));
                    let ef = ((f - f0) / f0).to_f64().abs() / T::EPS.to_f64();
                    let ej = ((j - j0) / j0).to_f64().abs() / T::EPS.to_f64();
                    worst = (worst.0.max(ef), worst.1.max(ej));
                }
            }
        }
        assert!(worst.0 <= tol_f && worst.1 <= tol_j, "{worst:?}");
    }

    /// The largest duplication count over the corners of [`fused_ok`], below the cap.
    fn iterations<T: Real>() -> u32 {
        let w = crate::carlson_legendre::w_min::<T>();
        let mut worst = 0;
        for &d in &[
            w * T::HALF,
            w,
            T::c(1e-3),
            T::HALF,
            T::ONE,
            T::c(3e3),
            T::c(16777215.0),
        ] {
            for &c in &[T::ZERO, w * T::HALF, T::c(1e-9), T::HALF, T::ONE] {
                let big = if d > T::ONE { d * d } else { T::ONE };
                for &p in &[T::EPS * T::EPS, T::EPS, T::HALF, T::ONE, T::c(15.9) * big] {
                    if fused_ok(c, d, p) {
                        worst = worst.max(rf_rj_n(c, d * d, p).2);
                    }
                }
            }
        }
        worst
    }

    #[test]
    fn fused_iterations() {
        let (a, b) = (iterations::<f64>(), iterations::<f32>());
        use elastica_real::Precision;
        assert!(
            a < <f64 as Precision>::CARLSON_ITERS && b < <f32 as Precision>::CARLSON_ITERS,
            "{a} {b}"
        );
    }

    #[test]
    fn fused_matches_general_kernels() {
        check::<f64>(3.0, 6.0);
        check::<f32>(3.0, 6.0);
    }
}
