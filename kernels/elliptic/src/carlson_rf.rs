//! Carlson's symmetric integral of the first kind R_F (DLMF 19.16.1), by duplication
//! (DLMF 19.26.18) with the degree-7 series of DLMF 19.36.1 (Carlson 1995, eq. 2.2–2.4 with
//! the 7th-order terms of Carlson & FitzSimons 2000 / DLMF).
use crate::carlson_common::{div_small_dw, range3, rsqrt_mul1p, scale_exp};
use crate::carlson_series::{rf_t11, rf_t13};
use crate::{Error, Result};
use elastica_real::Real;

/// Stopping factor Q = 1/r_max of the duplication: stop when `4^-n · Q · max|A₀ − x| < A_n`,
/// i.e. when every |1 − x_j/A_n| ≤ r_max, where the truncation error of the series
/// ([`series_f_t`]) is below ε/16: r_max = 0.08 for degree 13 (`f64`), 0.28 for degree 11
/// (`f32`) (measured over the simplex of (X, Y, Z) with X + Y + Z = 0; the degree-7 series
/// of DLMF 19.36.1 would need 0.012 / 0.148, i.e. (3ε)^(1/8), 1–2 more duplications).
#[inline(always)]
pub(crate) fn rf_q<T: Real>() -> T {
    if T::MANTISSA_DIGITS > 24 {
        T::c(12.5)
    } else {
        T::c(3.5714285714285716)
    }
}

/// Carlson's R_F(x, y, z) = ½ ∫₀^∞ dt / √((t+x)(t+y)(t+z)) (DLMF 19.16.1).
///
/// Domain: x, y, z ≥ 0, finite, at most one of them zero. Symmetric in its arguments,
/// homogeneous: R_F(λx, λy, λz) = λ^(−1/2) R_F(x, y, z). Special values: R_F(x, x, x) = x^(−1/2),
/// R_F(0, 1, 1) = π/2, R_F(x, y, y) = R_C(x, y).
///
/// Method: arguments are scaled by an exact power of 4 when they leave [2^-40, 2^40]; then
/// duplication `x ← (x + λ)/4`, `λ = √x√y + √y√z + √z√x` until `4^-n (3ε)^(-1/8) max|A₀ − x|`
/// is below the running mean A_n, then the degree-7 series of DLMF 19.36.1.
/// Two arguments below ε³ × the largest take the logarithmic limit form (no iteration).
/// Worst case measured over arguments spanning the whole exponent range (unit test
/// `carlson_extremes_and_iteration_caps`): 8 duplications in `f64`, 6 in `f32`; 4 / 2 when the
/// arguments lie within a factor 16 of each other. The cap is `T::CARLSON_ITERS` (48 / 26).
///
/// Accuracy (host-tests `elliptic_carlson`, against MPFR quadrature): max 1.69 ulp `f64`
/// (P99 ≤ 1.30), 1.82 ulp `f32`, over uniform, wide (1e-300..1e300), one-zero and near-equal
/// sets; see also the README table.
///
/// Errors: [`Error::NotFinite`] for NaN or infinite arguments, [`Error::Domain`] for a negative
/// argument or two zero arguments.
///
/// ```
/// use elastica_elliptic::carlson_rf;
/// let v = carlson_rf(1.0f64, 2.0, 0.0).unwrap();
/// assert!((v - 1.3110287771461).abs() < 1e-13);
/// assert!((carlson_rf(0.0f64, 1.0, 1.0).unwrap() - core::f64::consts::FRAC_PI_2).abs() < 1e-15);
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
        return Err(Error::Domain);
    }
    Ok(rf(x, y, z))
}

/// R_F without validation. Precondition: x, y, z ≥ 0 finite, at most one zero (two zeros give
/// +∞ or a meaningless finite value, never a panic).
#[inline]
pub fn rf<T: Real>(x: T, y: T, z: T) -> T {
    rf_n(x, y, z).0
}

/// R_F and the number of duplication steps taken.
#[inline]
pub(crate) fn rf_n<T: Real>(x: T, y: T, z: T) -> (T, u32) {
    let (lo, hi) = range3(x, y, z);
    let small = x.min(y).min(z);
    let mid = x.min(y).max(x.max(y).min(z));
    if mid <= hi * (T::EPS * T::EPS * T::EPS) {
        return (rf_two_small(small, mid, hi), 0);
    }
    let j = scale_exp(lo, hi, 1, 1);
    if j == 0 {
        rf_core(x, y, z)
    } else {
        let (r, n) = rf_core(x.scalbn(2 * j), y.scalbn(2 * j), z.scalbn(2 * j));
        // R_F(x) = 2^j R_F(4^j x)
        (r.scalbn(j), n)
    }
}

/// R_F(x, y, z) for x ≤ y ≤ ε³ z: ln(4√z/(√x + √y))/√z with relative error O(y/z) < ε³
/// (DLMF 19.27.?, the logarithmic limit; checked against MPFR). Needed where no power-of-4
/// scaling can hold both y and z in range (e.g. R_F(0, 2^-1074, 2^1000)).
#[cold]
fn rf_two_small<T: Real>(x: T, y: T, z: T) -> T {
    let sz = z.sqrt();
    let d = x.sqrt() + y.sqrt();
    let r = sz / d;
    let l = if r.is_finite() {
        r.ln()
    } else {
        sz.ln() - d.ln()
    };
    (l + T::c(4.0).ln()) / sz
}

#[inline(always)]
fn rf_core<T: Real>(mut x: T, mut y: T, mut z: T) -> (T, u32) {
    // the mean A as a double word (a, al), exact to O(ε²) from the exact inputs, and carried
    // through the steps exactly as A ← (A + λ)/4 with the λ that moves x, y, z: it is the mean
    // of the arguments without the roundings of x + λ, y + λ, z + λ (these then enter only
    // through the Z_j, with weight O(Z)). Measured: near_equal (x ≈ y ≪ z)
    // 2.21 → 1.21 ulp (f64) for +10 % instructions (+6 % f32).
    let (s1, e1) = x.two_sum(y);
    let (s2, e2) = s1.two_sum(z);
    let (mut a, mut al) = div_small_dw(s2, e1 + e2, 3);
    let mut q = rf_q::<T>() * (a - x).abs().max((a - y).abs()).max((a - z).abs());
    let mut n = 0;
    while n < T::CARLSON_ITERS && q >= a {
        let (sx, sy, sz) = (x.sqrt(), y.sqrt(), z.sqrt());
        let lam = sx * (sy + sz) + sy * sz;
        let quarter = T::c(0.25);
        x = (x + lam) * quarter;
        y = (y + lam) * quarter;
        z = (z + lam) * quarter;
        let (ah, ae) = a.two_sum(lam);
        al = (al + ae) * quarter;
        a = ah * quarter;
        q = q * quarter;
        n += 1;
    }
    let inv = T::ONE / a;
    let xx = ((a - x) + al) * inv;
    let yy = ((a - y) + al) * inv;
    let zz = -(xx + yy);
    let e2 = xx * yy - zz * zz;
    let e3 = xx * yy * zz;
    let t = series_f_t(e2, e3) - T::HALF * al * inv;
    (rsqrt_mul1p(a, t), n)
}

/// The R_F series about the mean minus its constant term 1 (so the caller adds 1 last):
/// degree 13 in `f64`, 11 in `f32` ([`crate::carlson_series`]).
#[inline(always)]
pub(crate) fn series_f_t<T: Real>(e2: T, e3: T) -> T {
    if T::MANTISSA_DIGITS > 24 {
        rf_t13(e2, e3)
    } else {
        rf_t11(e2, e3)
    }
}
