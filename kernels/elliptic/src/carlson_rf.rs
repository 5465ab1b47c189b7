//! Carlson's symmetric integral of the first kind R_F (DLMF 19.16.1), by duplication
//! (DLMF 19.26.18) on 4^n-scaled arguments with double-word spread steps and the series of
//! DLMF 19.36.1 extended to degree 13 / 11.
use crate::carlson_common::{
    big, div_small_dw, roots_lambda_dw, rsqrt_mul1p, rsqrt_parts, scale_exp_flush, small,
};
use crate::carlson_series::{rf_t11, rf_t13};
use crate::compensated::{div_sqrt, ln_dw};
use crate::ellip_k::k_mc;
use crate::{Error, Result};
use elastica_real::{Dd, Real};

/// Carlson's R_F(x, y, z) = ½ ∫₀^∞ dt / √((t+x)(t+y)(t+z)) (DLMF 19.16.1).
///
/// Domain: x, y, z ≥ 0, finite. Symmetric in its arguments, homogeneous:
/// R_F(λx, λy, λz) = λ^(−1/2) R_F(x, y, z). Special values: R_F(x, x, x) = x^(−1/2),
/// R_F(0, 1, 1) = π/2, R_F(x, y, y) = R_C(x, y). Two (or three) zero arguments are the pole of
/// the integral at t = 0: R_F(0, 0, z) = +∞, returned as a value (the C library's convention
/// for poles, like log(0) = −∞).
///
/// Method: arguments outside [2^-300, 2^300] (`f64`; [2^-56, 2^56] in `f32`) are scaled by an
/// exact power of 4; two arguments below ε³ × the largest take the logarithmic limit
/// ln(4√z/(√x + √y))/√z (relative error O(y/z) < ε³, the logarithms split into exact e·ln 2
/// parts). One zero argument, R_F(0, y, z) with y ≤ z, is the complete integral
/// K(m)/√z with m_c = y/z (DLMF 19.25.1 by homogeneity): K from the pieces of
/// [`crate::ellip_k_mc`] and the quotient by √z compensated, no duplication. Otherwise
/// duplication on X_n = 4^n x_n (X ← X + Λ, DLMF 19.26.18 times 4^n: no
/// multiplication on the loop-carried chain) until 4^-n Q max|A₀ − x_j| < A_n with
/// Q = `T::RF_Q` = 12.5 (`f64`) / 3.57 (`f32`), where the series of degree
/// `T::RF_SERIES_DEGREE` = 13 / 11 truncates below ε/16;
/// the mean is carried as a double word. R_F is invariant under a step, so every step's
/// rounding reaches the result with weight up to 1/2: while one argument exceeds twice the
/// sum of the others (the spread phase, up to log₂ log₄ of the spread steps) the largest is
/// carried as a double word, and below 2^10 × the smallest every square root, Λ and argument
/// (error-free products). Worst case measured over arguments spanning the exponent range (unit
/// test `carlson_extremes_and_iteration_caps`): well below the cap `T::CARLSON_ITERS` (48 / 26).
///
/// Accuracy: the `carlson_rf` rows of `docs/accuracy.md` (host-tests `elliptic_carlson`,
/// against MPFR quadrature: uniform, wide 1e-300..1e300, one zero, near-equal, x, y, y over
/// 1e-33..1e31 and one argument up to 1e31 above two close ones; budget 2 ulp).
///
/// Errors: [`Error::NotFinite`] for NaN or infinite arguments, [`Error::Domain`] for a
/// negative argument.
///
/// ```
/// use elastica_elliptic::carlson_rf;
/// let v = carlson_rf(1.0f64, 2.0, 0.0).unwrap();
/// assert!((v - 1.3110287771461).abs() < 1e-13);
/// assert!((carlson_rf(0.0f64, 1.0, 1.0).unwrap() - core::f64::consts::FRAC_PI_2).abs() < 1e-15);
/// // the pole at two zero arguments is a value
/// assert_eq!(carlson_rf(0.0f64, 0.0, 2.0), Ok(f64::INFINITY));
/// ```
pub fn carlson_rf<T: Real>(x: T, y: T, z: T) -> Result<T> {
    if !(x.is_finite() && y.is_finite() && z.is_finite()) {
        return Err(Error::NotFinite);
    }
    if x < T::ZERO || y < T::ZERO || z < T::ZERO {
        return Err(Error::Domain);
    }
    let zeros = (x == T::ZERO) as u8 + (y == T::ZERO) as u8 + (z == T::ZERO) as u8;
    if zeros > 1 {
        // ∫ dt/(t √(t + z)) diverges at t = 0: the pole R_F(0, 0, z) = +∞, a value
        return Ok(T::infinity());
    }
    Ok(rf(x, y, z))
}

/// R_F without validation. Precondition: x, y, z ≥ 0 finite, at most one zero (two zeros give
/// +∞ or a meaningless finite value, never a panic).
///
/// Method and accuracy as [`carlson_rf`] (its `docs/accuracy.md` rows; this is the same kernel
/// without the argument checks, `elastica_elliptic::raw::carlson_rf`).
///
/// ```
/// use elastica_elliptic::raw::carlson_rf;
/// assert_eq!(carlson_rf(1.0f64, 2.0, 0.0), elastica_elliptic::carlson_rf(1.0f64, 2.0, 0.0).unwrap());
/// ```
#[inline]
pub fn rf<T: Real>(x: T, y: T, z: T) -> T {
    rf_n(x, y, z).0
}

/// R_F and the number of duplication steps taken.
#[inline]
pub(crate) fn rf_n<T: Real>(x: T, y: T, z: T) -> (T, u32) {
    let hi = big(big(x, y), z);
    let sm = small(small(x, y), z);
    let mid = big(small(x, y), small(big(x, y), z));
    if mid <= hi * (T::EPS * T::EPS * T::EPS) {
        return (rf_two_small(sm, mid, hi), 0);
    }
    // at most one zero: the smallest nonzero argument
    let lo = if sm > T::ZERO { sm } else { mid };
    let j = scale_exp_flush(lo, hi, 1, 1);
    if sm == T::ZERO && j == 0 {
        // one zero: the complete integral R_F(0, y, z) = K(m)/√z with m_c = y/z ∈ (ε³, 1]
        // (DLMF 19.25.1 by homogeneity), no duplication
        return (div_sqrt(k_mc(mid / hi), hi), 0);
    }
    if j == 0 {
        rf_core(x, y, z)
    } else {
        let (r, n) = rf_core(x.scalbn(2 * j), y.scalbn(2 * j), z.scalbn(2 * j));
        // R_F(x) = 2^j R_F(4^j x)
        (r.scalbn(j), n)
    }
}

/// R_F(x, y, z) for x ≤ y ≤ ε³ z: ln(4√z/(√x + √y))/√z with relative error O(y/z) < ε³
/// (the logarithmic limit, DLMF 19.27(ii); checked against MPFR). Needed where no power-of-4
/// scaling can hold both y and z in range (e.g. R_F(0, 2^-1074, 2^1000)). The logarithm as
/// ½ ln z − ln(√x + √y) + ln 4 with each ln split into e·ln 2 (exact high part) and the ln of
/// the mantissa, and 1/√z compensated, so that only the final rounding and a fraction of an
/// ulp of the logarithms remain (the plain quotient ln(…)/√z rounds three times more).
#[cold]
fn rf_two_small<T: Real>(x: T, y: T, z: T) -> T {
    let d = x.sqrt() + y.sqrt();
    let (zh, zlo) = ln_dw(z);
    let (dh, dlo) = ln_dw(d);
    // ½ e_z ln2_hi − e_d ln2_hi is exact (integers times the short ln2_hi)
    let hi = T::HALF * zh - dh;
    let lo = T::HALF * zlo - dlo + T::TWO * T::LN_2;
    // 1/√z = 2^-k/√(z 4^-k), the scaled argument in [1/2, 2) (its square stays finite)
    let k = z.frexp().1.div_euclid(2);
    let (r, c) = rsqrt_parts(z.scalbn(-2 * k));
    let l = hi + lo;
    let (p, pe) = r.two_prod(l);
    (p + (pe + r * ((hi - l) + lo) + p * c)).scalbn(-k)
}

/// The duplication of [`rf`] on arguments inside the unscaled window ([`scale_exp`] = 0).
///
/// The iteration runs on X_n = 4^n x_n (DLMF 19.26.18 multiplied through by 4^n:
/// X_{n+1} = X_n + Λ_n, Λ_n = √X_n√Y_n + √Y_n√Z_n + √Z_n√X_n = 4^n λ_n), which rounds exactly
/// like x_n but saves the multiplications by 1/4 on the loop-carried chain; the stopping test
/// 4^-n Q max|A₀ − x_j| < A_n becomes Ā_n > Q max|A₀ − x_j| for the scaled mean Ā_n, and
/// R_F = 2^n Ā_n^(−1/2) (1 + series). The mean is carried as a double word (A ← A + Λ with the
/// Λ that moves the arguments: the mean of the arguments without the roundings of their
/// updates, which then enter only through the Z_j with weight O(Z)).
///
/// Spread steps: while the bound on the spread, max|A₀ − x_j|, exceeds Ā_n (one argument
/// larger than twice the sum of the others, e.g. R_F(x, y, y) with x ≫ y), R_F is invariant
/// under the step, so the rounding of every step reaches the result with weight up to 1/2,
/// and such steps run up to log₂ log₄ of the spread times: there the arguments, their square
/// roots and Λ are double words (error-free products); the `carlson_rf` rows `wide` and
/// `peer:rf(1e-300,1,1e300)` of `docs/accuracy.md` exercise it.
#[inline(always)]
fn rf_core<T: Real>(x: T, y: T, z: T) -> (T, u32) {
    let (s1, e1) = x.two_sum(y);
    let (s2, e2) = s1.two_sum(z);
    let Dd {
        hi: mut a,
        lo: mut al,
    } = div_small_dw(s2, e1 + e2, 3);
    // descending order, which duplication keeps (x' − y' = (x − y)/4)
    let (p, q) = (big(x, y), small(x, y));
    let (x0, r) = (big(p, z), small(p, z));
    let (x1, x2) = (big(q, r), small(q, r));
    let s0 = big(x0 - a, a - x2);
    let stop = T::RF_Q * s0;
    let mut fac = T::ONE;
    let mut n = 0;
    let (mut x0h, mut x1h, mut x2h) = (x0, x1, x2);
    let (mut x0l, mut x1l, mut x2l) = (T::ZERO, T::ZERO, T::ZERO);
    // one argument far above the others: only its rounding (weight ≈ 1/2) matters
    while n < T::CARLSON_ITERS && a < s0 && x0h > spread_far::<T>() * x2h {
        let (u, v, w) = (x0h.sqrt(), x1h.sqrt(), x2h.sqrt());
        let lam = u * (v + w) + v * w;
        let (h, e) = x0h.two_sum(lam);
        (x0h, x0l) = (h, x0l + e);
        x1h = x1h + lam;
        x2h = x2h + lam;
        let (h, e) = a.two_sum(lam);
        (a, al) = (h, al + e);
        fac = fac + fac;
        n += 1;
    }
    while n < T::CARLSON_ITERS && a < s0 {
        let (_, Dd { hi: lh, lo: ll }) = roots_lambda_dw(
            Dd { hi: x0h, lo: x0l },
            Dd { hi: x1h, lo: x1l },
            Dd { hi: x2h, lo: x2l },
        );
        let (h, e) = x0h.two_sum(lh);
        (x0h, x0l) = (h, x0l + (e + ll));
        let (h, e) = x1h.two_sum(lh);
        (x1h, x1l) = (h, x1l + (e + ll));
        let (h, e) = x2h.two_sum(lh);
        (x2h, x2l) = (h, x2l + (e + ll));
        let (h, e) = a.two_sum(lh);
        (a, al) = (h, al + (e + ll));
        fac = fac + fac;
        n += 1;
    }
    // the low words into the arguments once (the plain steps' square roots would otherwise miss
    // them, and their Λ enters two arguments with weight up to 1/3 each after the spread phase)
    let (mut x0h, mut x1h, mut x2h) = (x0h + x0l, x1h + x1l, x2h + x2l);
    while n < T::CARLSON_ITERS && a <= stop {
        let (u, v, w) = (x0h.sqrt(), x1h.sqrt(), x2h.sqrt());
        let lam = u * (v + w) + v * w;
        x0h = x0h + lam;
        x1h = x1h + lam;
        x2h = x2h + lam;
        let (h, e) = a.two_sum(lam);
        (a, al) = (h, al + e);
        fac = fac + fac;
        n += 1;
    }
    let _ = x2h;
    let inv = T::ONE / a;
    let xx = ((a - x0h) + al) * inv;
    let yy = ((a - x1h) + al) * inv;
    let zz = -(xx + yy);
    let e2 = xx * yy - zz * zz;
    let e3 = xx * yy * zz;
    let t = series_f_t(e2, e3) - T::HALF * al * inv;
    (fac * rsqrt_mul1p(a, t), n)
}

/// Ratio of the largest to the smallest argument above which a spread step carries only the
/// largest argument in double word: 2^10. There the other two enter the result with weight
/// about 1/(2 ln(largest/smallest)) ≤ 0.07, so their roundings and Λ's do not matter, while
/// the largest one's (weight ≈ 1/2) would accumulate over the steps; below it every argument
/// and Λ are double words (x ≫ y ≈ z sets of host-tests `elliptic_carlson`).
#[inline(always)]
fn spread_far<T: Real>() -> T {
    T::c(1024.0)
}

/// The R_F series about the mean minus its constant term 1 (so the caller adds 1 last):
/// degree 13 in `f64`, 11 in `f32` ([`crate::carlson_series`]).
#[inline(always)]
pub(crate) fn series_f_t<T: Real>(e2: T, e3: T) -> T {
    match T::RF_SERIES_DEGREE {
        13 => rf_t13(e2, e3),
        _ => rf_t11(e2, e3),
    }
}
