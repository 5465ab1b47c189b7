//! Compensated scalar helpers shared by the integrals: π/2 + d, ln x as a double word, and
//! products and quotients with √x whose rounding is compensated from its exact residual
//! ([`Dd::from_sqrt`]). Used by K, E (the DLMF 19.7.5 transformations, the logarithmic forms)
//! and by the logarithmic limits of R_C and R_F.
use elastica_real::{Dd, Real};

/// π/2 + d for |d| ≪ 1 with the rounding of π/2 in T compensated (the result is π/2 + d
/// correctly rounded but for the final addition; fl(π/2) alone is 0.28 ulp off in `f64`).
#[inline(always)]
pub(crate) fn half_pi_plus<T: Real>(d: T) -> T {
    T::FRAC_PI_2 + (T::FRAC_PI_2_LO + d)
}

/// x = f·2^e with f ∈ [1/√2, √2) for finite x > 0 (exact: frexp's mantissa, doubled below
/// 1/√2), the reduction of the logarithms here and in `carlson_rc` (|ln f| ≤ ½ ln 2).
#[inline(always)]
pub(crate) fn frexp_sqrt2<T: Real>(x: T) -> (T, i32) {
    let (f, e) = x.frexp();
    if f < T::c(core::f64::consts::FRAC_1_SQRT_2) {
        (f + f, e - 1)
    } else {
        (f, e)
    }
}

/// ln x for finite x > 0 as (hi, lo): hi = e·ln2_hi exact (ln2_hi with trailing zeros, fdlibm's
/// split), lo = e·ln2_lo + ln f with x = f·2^e, f ∈ [1/√2, √2) (|ln f| ≤ 0.35, so the rounding
/// of ln is ~2^-p of lo, not of ln x).
#[inline]
pub(crate) fn ln_dw<T: Real>(x: T) -> (T, T) {
    let (f, e) = frexp_sqrt2(x);
    let ef = T::from_i32(e);
    (ef * T::LN_2_HI, ef * T::LN_2_LO + f.ln())
}

/// b · √x with the rounding of √x compensated (for the DLMF 19.7.5 transformations).
#[inline]
pub(crate) fn mul_sqrt<T: Real>(b: T, x: T) -> T {
    let Dd { hi: r, lo: rl } = Dd::from_sqrt(x);
    let (p, e) = b.two_prod(r);
    p + (e + b * rl)
}

/// √x + b/√x with the rounding of √x compensated (b small beside x).
#[inline]
pub(crate) fn sqrt_plus_div<T: Real>(b: T, x: T) -> T {
    let Dd { hi: r, lo: rl } = Dd::from_sqrt(x);
    r + (rl + b / r)
}

/// (b + b_lo) / √x with the roundings of √x and of the quotient compensated (b_lo ≪ b).
#[inline]
pub(crate) fn div_sqrt_dw<T: Real>(b: T, b_lo: T, x: T) -> T {
    let Dd { hi: r, lo: rl } = Dd::from_sqrt(x);
    let q = b / r;
    let (p, e) = q.two_prod(r);
    q + ((((b - p) - e) + b_lo) - q * rl) / r
}

/// b / √x with the roundings of √x and of the quotient compensated.
#[inline]
pub(crate) fn div_sqrt<T: Real>(b: T, x: T) -> T {
    let Dd { hi: r, lo: rl } = Dd::from_sqrt(x);
    let q = b / r;
    let (p, e) = q.two_prod(r);
    q + (((b - p) - e) - q * rl) / r
}
