//! sin φ and cos φ for |φ| ≤ π/2, the amplitude of the fast path of F(φ|m) and E(φ|m)
//! (no reduction by π needed).
use elastica_real::Real;

/// π/2 − fl(π/2) in this precision (the low part of a two-term π/2).
#[inline(always)]
fn pio2_lo<T: Real>() -> T {
    if T::MANTISSA_DIGITS > 24 {
        T::c(6.123233995736766e-17)
    } else {
        T::c(-4.371139000186243e-8)
    }
}

/// (sin φ, cos φ) for |φ| ≤ fl(π/2). Beyond π/4 the distance d = π/2 − |φ| as the exact
/// double word (fl(π/2) − |φ|) + (π/2 − fl(π/2)) (the first difference is exact by Sterbenz),
/// then sin φ = cos d, cos φ = sin d to first order in the low word: the reduction libm
/// would do, without its general `rem_pio2` path, and with cos φ keeping its relative
/// accuracy as φ → π/2. Written with selects, so that libm always takes its |x| ≤ π/4 path
/// and the caller's loop sees no unpredictable branch. cos φ is negative when
/// fl(π/2) > π/2 (`f32`) and φ = fl(π/2): the caller then reduces by π.
#[inline(always)]
pub(crate) fn sincos_half_pi<T: Real>(phi: T) -> (T, T) {
    let a = phi.abs();
    let far = a > T::FRAC_PI_4;
    let (dh, dl) = (T::FRAC_PI_2 - a).two_sum(pio2_lo::<T>());
    let (d, e) = if far { (dh, dl) } else { (a, T::ZERO) };
    let (sd, cd) = d.sin_cos();
    let (s, c) = if far {
        (cd - sd * e, sd + cd * e)
    } else {
        (sd, cd)
    };
    (if phi < T::ZERO { -s } else { s }, c)
}
