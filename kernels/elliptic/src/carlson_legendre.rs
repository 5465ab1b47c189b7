//! Carlson's R_F and R_D on the Legendre arguments (cos²φ, Δ², 1), Δ² = 1 − m sin²φ,
//! 0 ≤ m ≤ 1: the fast path of F(φ|m) and E(φ|m).
//!
//! Three savings over the general kernels ([`crate::carlson_rf`], [`crate::carlson_rd`]):
//! - The first duplication step (DLMF 19.26.18) is done in closed form: the square roots of
//!   the arguments are c = cos φ, Δ and 1, so λ₀ = cΔ + c + Δ and the new arguments factor
//!   without cancellation, c² + λ₀ = (1 + c)(c + Δ), Δ² + λ₀ = (1 + Δ)(c + Δ),
//!   1 + λ₀ = (1 + c)(1 + Δ) (this is the half-argument transformation of sn cn dn,
//!   Fukushima 2010). One square root (Δ) instead of three, and no rounding of c².
//! - E(φ|m) needs R_F and R_D of the same triple: one duplication loop serves both
//!   (R_D adds its sum: R_D(x, y, z) = 3/(√z (z + λ)) + R_D(x′, y′, z′)/4 with
//!   x′ = (x + λ)/4 …, the duplication of R_D as in DLMF 19.26.18; R_D(1, 1, 1) = 1 checks it).
//! - The series (DLMF 19.36.1–2, to the higher degrees of `carlson_series`) are
//!   expanded about A′ = 1/r with r = fl(1/A) for the rounded mean A: the Z_j = 1 − x_j r
//!   need no square root (it runs beside the series: ρ = fl(√r), A′^(−1/2) = ρ to 0.5 ulp),
//!   and the mean of the Z_j is O(ε) instead of 0, entering through the exact first-order
//!   term (E₁/6 for R_F, 3E₁/10 for R_D). No compensated reciprocal square root (a Dekker
//!   correction of ρ costs more than the fraction of an ulp it removes). E's R_D tail is
//!   expanded about the same point (R_F's mean), so both tails share r, ρ and the Z_j.
//!
//! The same first step holds for any three roots u, v, w ≥ 0 of the arguments (u², v², w²):
//! u² + λ₀ = (u + v)(u + w) and cyclically ([`rf_roots`], [`rf_rd3_roots`]). F(φ|m) and
//! E(φ|m) use it for m < 0 (roots c, 1, Δ with Δ > 1: by homogeneity the imaginary-modulus
//! transformation DLMF 19.7.5 without rounding c/Δ) and for the complementary amplitude of
//! the period reduction (roots √m_c |sin r|, √m_c, Δ), within [`roots_ok`]
//! ([`rf_rd3_roots_unit`] for the distinguished root 1, with R_D's first term as a double word).
//!
//! Arguments stay in (0, 4] on the Legendre triple, so no power-of-4 scaling is needed (the
//! root form keeps them in [2^-108, 2^50] by [`roots_ok`]). Worst case of the loop (after
//! the closed-form step), at the smallest c + Δ the callers let through ([`w_min`]): 6
//! duplications for F and 7 for E in `f64`, 6 and 6 in `f32` (unit test
//! `legendre_fast_path_iterations`); on the bench set (φ < π/2, m < 0.999) 0.8 / 1.1 on
//! average in `f64`, 0.3 / 0.5 in `f32`.
use crate::carlson_common::recip_prod_dw;
use crate::carlson_rf::series_f_t;
use crate::carlson_series::{rdz_t7, rdz_t9, rf_t11, rf_t9};
use elastica_real::{Dd, Real};

/// Smallest c + Δ (= cos φ + √(1 − m sin²φ)) the fast path accepts: 2^-60 (normal in `f32`
/// and `f64`). Below it (m = 1 − O(2^-120) and φ within O(2^-60) of π/2) the callers use the
/// general kernels with their logarithmic limit forms.
#[inline(always)]
pub(crate) fn w_min<T: Real>() -> T {
    T::c(8.673617379884035e-19)
}

/// The arguments after the closed-form first step, scaled by 4 (R_F(4x) = R_F(x)/2,
/// R_D(4x) = R_D(x)/8): (x, y, z) = ((1 + c)(c + Δ), (1 + c)(1 + Δ), (1 + Δ)(c + Δ)), with z
/// the one that descends from Δ² (the distinguished argument of R_D(c², 1, Δ²)).
#[inline(always)]
fn first_step<T: Real>(c: T, d: T) -> (T, T, T) {
    first_step_roots(c, T::ONE, d)
}

/// The closed-form first step for any three roots u, v, w ≥ 0 (the arguments u², v², w²):
/// λ₀ = uv + vw + wu and u² + λ₀ = (u + v)(u + w), v² + λ₀ = (u + v)(v + w),
/// w² + λ₀ = (u + w)(v + w), returned in that order (so the third descends from w²), without
/// cancellation. With (u, v, w) = (c, 1, Δ) this is [`first_step`] operation for operation.
#[inline(always)]
fn first_step_roots<T: Real>(u: T, v: T, w: T) -> (T, T, T) {
    let uv = u + v;
    let uw = u + w;
    let vw = v + w;
    (uv * uw, uv * vw, uw * vw)
}

/// Whether the root form ([`rf_roots`], [`rf_rd3_roots`]) takes the roots u, v, w ≥ 0: the
/// largest M within [2^-24, 2^24] (every argument, sum and result of the loop and the series
/// then stays normal and finite in `f32` and `f64`) and the two others summing to at least
/// [`w_min`]·M (the scale-free form of the Legendre condition c + Δ ≥ w_min with M = 1, which
/// bounds the duplications: unit test `root_form_iterations`). Elsewhere the callers use the
/// general kernels with their scaling and limit forms.
#[inline(always)]
pub(crate) fn roots_ok<T: Real>(u: T, v: T, w: T) -> bool {
    let big = |a: T, b: T| if a > b { a } else { b };
    let small = |a: T, b: T| if a < b { a } else { b };
    let m = big(big(u, v), w);
    let two = small(small(u + v, u + w), v + w);
    m <= T::c(16777216.0) && m >= T::c(5.960464477539063e-8) && two >= w_min::<T>() * m
}

/// R_F(u², v², w²) from the roots u, v, w ≥ 0 with [`roots_ok`]: the closed-form first step
/// ([`first_step_roots`]), the duplication loop and the series of [`rf_legendre`].
/// Symmetric in u, v, w. Used for F(φ|m) with m < 0 (roots c, Δ, 1 with Δ > 1: the
/// imaginary-modulus transformation DLMF 19.7.5 is this homogeneity of R_F) and for the
/// complementary amplitude of the period reduction (roots √m_c |s|, √m_c, Δ).
#[inline(always)]
pub(crate) fn rf_roots<T: Real>(u: T, v: T, w: T) -> T {
    let (x, y, z) = first_step_roots(u, v, w);
    let (x, y, z, _, fac, _) = duplicate::<T, false>(x, y, z, T::RF_Q);
    (fac + fac) * rf_series(x, y, z)
}

/// (R_F(u², v², w²), R_D(u², v², w²)/3) from the roots u, v, w ≥ 0 with [`roots_ok`] and
/// w > 0 (w² the distinguished argument of R_D), from one duplication loop run to the
/// tolerance 1/`qf` (`T::RJ_Q` or `T::RD_TAIL_Q`): the head
/// R_D = 3/(w (w² + λ₀)) + R_D(x₁, y₁, z₁)/4 with w² + λ₀ = (u + w)(v + w), as in
/// [`rf_rd3_legendre`] (which is this with (c, 1, Δ) and `T::RJ_Q`).
#[inline(always)]
pub(crate) fn rf_rd3_roots<T: Real>(u: T, v: T, w: T, qf: T) -> (T, T) {
    let (x, y, z) = first_step_roots(u, v, w);
    // the head 1/(w (u + w)(v + w)), often most of R_D/3, as a double word: exact sums, w(u + w)
    // error-free, the reciprocal of the product by `recip_prod_dw` (the plain quotient's
    // roundings reached E(φ|m), m > 1, with weight ≈ 1: 4.1 ulp at m → 1+)
    let (a, ae) = u.two_sum(w);
    let (b, be) = v.two_sum(w);
    let (p, pe) = w.two_prod(a);
    let Dd { hi: hh, lo: hl } = recip_prod_dw(
        Dd {
            hi: p,
            lo: pe + w * ae,
        },
        Dd { hi: b, lo: be },
    );
    let (x, y, z, sum, fac, _) = duplicate::<T, true>(x, y, z, qf);
    let (f, d3) = rf_rd3_series(x, y, z);
    let dtail = sum + fac * d3;
    ((fac + fac) * f, hh + (hl + T::TWO * dtail))
}

/// [`rf_rd3_roots`] with the distinguished root w = 1 (E(φ|m) for m < 0, where R_D carries
/// most of E): the head 1/((u + 1)(v + 1)), 3/4 or more of R_D/3 when the arguments are
/// close, as a double word (exact sums, the reciprocal of their product by
/// `recip_prod_dw`; the `neg_m` rows of `ellip_einc` in `docs/accuracy.md`).
#[inline(always)]
pub(crate) fn rf_rd3_roots_unit<T: Real>(u: T, v: T, qf: T) -> (T, T) {
    let (x, y, z) = first_step_roots(u, v, T::ONE);
    let (a, ae) = u.two_sum(T::ONE);
    let (b, be) = v.two_sum(T::ONE);
    let Dd { hi: hh, lo: hl } = recip_prod_dw(Dd { hi: a, lo: ae }, Dd { hi: b, lo: be });
    let (x, y, z, sum, fac, _) = duplicate::<T, true>(x, y, z, qf);
    let (f, d3) = rf_rd3_series(x, y, z);
    let dtail = sum + fac * d3;
    ((fac + fac) * f, hh + (hl + T::TWO * dtail))
}

/// R_F(c², Δ², 1) for 0 ≤ c ≤ Δ ≤ 1, c + Δ ≥ [`w_min`] (c = cos φ, Δ = √(1 − m sin²φ),
/// 0 ≤ m ≤ 1), given c and Δ.
#[inline(always)]
pub(crate) fn rf_legendre<T: Real>(c: T, d: T) -> T {
    let (x, y, z) = first_step(c, d);
    let (x, y, z, _, fac, _) = duplicate::<T, false>(x, y, z, T::RF_Q);
    // R_F(c², Δ², 1) = 2 R_F(x, y, z) (the factor 4 of the first step), R_F(x) = 2^n R_F(X_n)
    (fac + fac) * rf_series(x, y, z)
}

/// (R_F(c², 1, Δ²), R_D(c², 1, Δ²)/3) for 0 ≤ c ≤ Δ ≤ 1, c + Δ ≥ [`w_min`], Δ > 0, from
/// one duplication loop (DLMF 19.26.18; R_D by its sum form). The loop runs to the R_D
/// tolerance (`T::RJ_Q`), where lower-degree series suffice for both tails.
#[inline(always)]
pub(crate) fn rf_rd3_legendre<T: Real>(c: T, d: T) -> (T, T) {
    let (x, y, z) = first_step(c, d);
    // R_D(c², 1, Δ²) = 3/(√z₀ (z₀ + λ₀)) + R_D(x₁, y₁, z₁)/4 with √z₀ = Δ,
    // z₀ + λ₀ = (1 + Δ)(c + Δ) = z (unscaled), and R_D(x₁…) = 8 R_D(x, y, z)
    let head = T::ONE / (d * z);
    let (x, y, z, sum, fac, _) = duplicate::<T, true>(x, y, z, T::RJ_Q);
    let (f, d3) = rf_rd3_series(x, y, z);
    // R_D(x, y, z)/3 = Σ_k 2^k/(√Z_k (Z_k + Λ_k)) + 2^n R_D(X_n, Y_n, Z_n)/3 (X_k = 4^k x_k)
    let dtail = sum + fac * d3;
    ((fac + fac) * f, head + T::TWO * dtail)
}

/// Duplication (DLMF 19.26.18) of (x, y, z) until every |1 − x_j/A_n| ≤ 1/`qf` (the bound
/// 4^-n · qf · max|A₀ − x_j| < A_n), capped at `T::CARLSON_ITERS`, on the 4^n-scaled
/// arguments X_n = 4^n x_n (X ← X + Λ, Λ = √X√Y + √Y√Z + √Z√X: no multiplication by 1/4 on
/// the loop-carried chain; the test becomes Ā_n > qf max|A₀ − x_j|). With `RD`, also the R_D
/// sum Σ 2^k/(√Z_k (Z_k + Λ_k)) (= Σ 4^-k/(√z_k (z_k + λ_k))). Returns (X_n, Y_n, Z_n, sum,
/// 2^n, n): R_F(x₀…) = 2^n R_F(X_n…), 4^-n R_D(x_n…) = 2^n R_D(X_n…).
#[inline(always)]
fn duplicate<T: Real, const RD: bool>(mut x: T, mut y: T, mut z: T, qf: T) -> (T, T, T, T, T, u32) {
    let third = T::c(1.0 / 3.0);
    let mut a = (x + y + z) * third;
    // plain compare-select maxima (the arguments are finite; `max` would add NaN handling)
    let big = |u: T, v: T| if u > v { u } else { v };
    let stop = qf * big(big((a - x).abs(), (a - y).abs()), (a - z).abs());
    let mut sum = T::ZERO;
    let mut fac = T::ONE;
    let mut n = 0;
    while n < T::CARLSON_ITERS && a <= stop {
        let (sx, sy, sz) = (x.sqrt(), y.sqrt(), z.sqrt());
        let lam = sx * (sy + sz) + sy * sz;
        let zn = z + lam;
        if RD {
            sum = sum + fac / (sz * zn);
        }
        fac = fac + fac;
        x = x + lam;
        y = y + lam;
        z = zn;
        a = a + lam;
        n += 1;
    }
    (x, y, z, sum, fac, n)
}

/// The expansion point of the R_F and R_D series: r = fl(1/A) for the rounded mean
/// A = (x + y + z)/3, √r, the Z_j = 1 − x_j r (X, Y, Z for x, y, z), E₁ = X + Y + Z,
/// XY, E₂ = XY − Z² and E₃ = XYZ.
struct SeriesPoint<T> {
    r2: T,
    rho: T,
    zz: T,
    xy: T,
    e1: T,
    e2: T,
    e3: T,
}

impl<T: Real> SeriesPoint<T> {
    #[inline(always)]
    fn new(x: T, y: T, z: T) -> Self {
        let a = (x + y + z) * T::c(1.0 / 3.0);
        let r2 = T::ONE / a;
        let rho = r2.sqrt();
        let xx = T::ONE - x * r2;
        let yy = T::ONE - y * r2;
        let zz = T::ONE - z * r2;
        let e1 = (xx + yy) + zz;
        let xy = xx * yy;
        let e2 = xy - zz * zz;
        let e3 = xy * zz;
        SeriesPoint {
            r2,
            rho,
            zz,
            xy,
            e1,
            e2,
            e3,
        }
    }
}

/// R_F(x, y, z) by its series about A′ = 1/r, r = fl(1/A) (A the rounded mean), for
/// arguments within the series' radius: R_F = √r (1 + E₁/6 + T(E₂, E₃)), Z_j = 1 − x_j r.
/// Degree 13 (`f64`) / 11 (`f32`), truncation < 4e-18 / 3e-9 at the R_F tolerance.
#[inline(always)]
pub(crate) fn rf_series<T: Real>(x: T, y: T, z: T) -> T {
    let SeriesPoint {
        rho, e1, e2, e3, ..
    } = SeriesPoint::new(x, y, z);
    let t = series_f_t(e2, e3) + e1 * T::c(1.0 / 6.0);
    rho + rho * t
}

/// (R_F(x, y, z), R_D(x, y, z)/3) by their series about the same point A′ = 1/r,
/// r = fl(1/A), A ≈ (x + y + z)/3, sharing r, √r and the Z_j = 1 − x_j r: R_F as in
/// [`rf_series`] (degree 11 / 9 after the R_D tolerance: truncation < 5e-19 / 3e-10),
/// R_D = r√r (1 + 3E₁/10 + S(Z, P)) with Z = 1 − z r, P = XY (`carlson_series::rdz_t9`,
/// `rdz_t7`; E₁ = X + Y + Z = O(ε)).
/// Used only for the tail of the duplication, whose R_D part weighs at most 0.9 % of
/// E(φ|m) in `f64` and 3.4 % in `f32` (maximum of 2·4^-n m m_c s³ R_D(x_n…)/(3E) over a
/// 400 × 400 grid of φ, m): at |Z_j| ≤ 0.044 / 0.17 (the R_D tolerance)
/// degree 9 (`f64`) / 7 (`f32`), where the truncation times that weight stays below
/// 1e-16 / 1e-8 (0.4 / 0.08 ulp) at the worst grid point and far below elsewhere.
#[inline(always)]
fn rf_rd3_series<T: Real>(x: T, y: T, z: T) -> (T, T) {
    let p = SeriesPoint::new(x, y, z);
    let (r2, rho, zz, xy, e1, e2, e3) = (p.r2, p.rho, p.zz, p.xy, p.e1, p.e2, p.e3);
    let (tf, td) = match T::RF_RD3_SERIES_DEGREE {
        11 => (rf_t11(e2, e3), rdz_t9(zz, xy)),
        _ => (rf_t9(e2, e3), rdz_t7(zz, xy)),
    };
    let tf = tf + e1 * T::c(1.0 / 6.0);
    let td = td + e1 * T::c(0.3);
    let r3 = r2 * rho * T::c(1.0 / 3.0);
    (rho + rho * tf, r3 + r3 * td)
}

/// Number of duplications of the root form (R_D at the `T::RD_TAIL_Q` tolerance), for the
/// unit test of the worst case.
#[cfg(test)]
pub(crate) fn roots_iterations<T: Real>(u: T, v: T, w: T, rd: bool) -> u32 {
    let (x, y, z) = first_step_roots(u, v, w);
    if rd {
        duplicate::<T, true>(x, y, z, T::RD_TAIL_Q).5
    } else {
        duplicate::<T, false>(x, y, z, T::RF_Q).5
    }
}

/// Number of duplications of the fast path (for the unit test of the worst case).
#[cfg(test)]
pub(crate) fn legendre_iterations<T: Real>(c: T, d: T, rd: bool) -> u32 {
    let (x, y, z) = first_step(c, d);
    if rd {
        duplicate::<T, true>(x, y, z, T::RJ_Q).5
    } else {
        duplicate::<T, false>(x, y, z, T::RF_Q).5
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use elastica_real::Precision;

    /// Worst-case duplication count of the fast path over c, Δ on log grids down to the
    /// smallest c + Δ it accepts ([`w_min`]), for both loops and precisions: the documented
    /// figures, far below the cap `T::CARLSON_ITERS`.
    fn worst<T: Real>(rd: bool) -> u32 {
        let mut worst = 0;
        let mut c = T::ONE;
        while c > w_min::<T>() * T::c(0.25) {
            let mut d = T::ONE;
            while d >= c {
                if c + d >= w_min::<T>() {
                    worst = worst.max(legendre_iterations(c, d, rd));
                }
                d = d * T::c(0.7);
            }
            c = c * T::c(0.7);
        }
        worst
    }

    #[test]
    fn legendre_fast_path_iterations() {
        let w = [
            worst::<f64>(false),
            worst::<f64>(true),
            worst::<f32>(false),
            worst::<f32>(true),
        ];
        assert_eq!(w, [6, 7, 6, 6]);
        assert!(w[1] < f64::CARLSON_ITERS && w[3] < f32::CARLSON_ITERS);
    }

    /// The fast path against the general kernels (the accuracy tests in host-tests compare
    /// both with MPFR; this is a quick consistency check).
    #[test]
    fn legendre_fast_path_matches_general_kernels() {
        for i in 0..=40 {
            let phi = core::f64::consts::FRAC_PI_2 * i as f64 / 40.0;
            for m in [0.0, 1e-9, 0.3, 0.5, 0.9, 0.999, 1.0 - 1e-12] {
                let (s, c) = libm::sincos(phi);
                let d2 = (1.0 - m) + m * c * c;
                let d = libm::sqrt(d2);
                let f = rf_legendre(c, d);
                let g = crate::carlson_rf::rf(c * c, d2, 1.0);
                assert!((f - g).abs() <= 8e-16 * g, "R_F {phi} {m}: {f} {g}");
                if d > 0.0 && s > 0.0 {
                    let (f2, rd3) = rf_rd3_legendre(c, d);
                    let g2 = crate::carlson_rd::rd(c * c, 1.0, d2) / 3.0;
                    assert!((f2 - g).abs() <= 8e-16 * g, "R_F(E) {phi} {m}: {f2} {g}");
                    assert!((rd3 - g2).abs() <= 2e-15 * g2, "R_D {phi} {m}: {rd3} {g2}");
                }
            }
        }
    }

    /// Worst-case duplication count of the root form over every (u, v, 1) on log grids down
    /// to the smallest pair sum [`roots_ok`] accepts (the largest root scaled to 1; the
    /// distinguished argument of R_D in each of the three places), and the root form against
    /// the general kernels at scales 2^-20 … 2^20.
    #[test]
    fn root_form_iterations() {
        fn worst<T: Real>(rd: bool) -> u32 {
            let mut worst = 0;
            let mut u = T::ONE;
            while u > w_min::<T>() * T::c(0.25) {
                let mut v = T::ONE;
                while v > w_min::<T>() * T::c(0.25) {
                    for (a, b, c) in [(u, v, T::ONE), (u, T::ONE, v), (T::ONE, u, v)] {
                        if roots_ok(a, b, c) {
                            worst = worst.max(roots_iterations(a, b, c, rd));
                        }
                    }
                    v = v * T::c(0.7);
                }
                u = u * T::c(0.7);
            }
            worst
        }
        // (f64, f32) × (plain, with the tail)
        let f64s = [false, true].map(worst::<f64>);
        let f32s = [false, true].map(worst::<f32>);
        assert_eq!((f64s, f32s), ([6, 7], [6, 6]));
    }

    #[test]
    fn root_form_matches_general_kernels() {
        for scale in [9.5367431640625e-7, 1.0, 1048576.0] {
            for &(u, v, w) in &[
                (0.3f64, 1.0, 2.5),
                (0.0, 1.0, 10.0),
                (1e-9, 0.5, 1.0),
                (0.7, 0.7, 0.7),
                (1e-12, 1e-10, 1.0),
                (2.0, 0.01, 0.5),
            ] {
                let (u, v, w) = (u * scale, v * scale, w * scale);
                assert!(roots_ok(u, v, w));
                let g = crate::carlson_rf::rf(u * u, v * v, w * w);
                let f = rf_roots(u, v, w);
                assert!((f - g).abs() <= 8e-16 * g, "R_F {u} {v} {w}: {f} {g}");
                let (f2, rd3) = rf_rd3_roots(u, v, w, <f64 as Precision>::RD_TAIL_Q);
                let g2 = crate::carlson_rd::rd(u * u, v * v, w * w) / 3.0;
                assert!((f2 - g).abs() <= 8e-16 * g, "R_F(E) {u} {v} {w}: {f2} {g}");
                assert!(
                    (rd3 - g2).abs() <= 2e-15 * g2,
                    "R_D {u} {v} {w}: {rd3} {g2}"
                );
            }
        }
        assert!(!roots_ok(1e-30f64, 1e-30, 1.0));
        assert!(!roots_ok(0.5f64, 1.0, 3e7));
    }
}
