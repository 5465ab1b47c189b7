//! The argument checks and limits that the complete integrals K and E share, in their m and
//! m_c forms: NaN (and m = +∞) are [`Error::NotFinite`], m > 1 (m_c < 0) is [`Error::Domain`],
//! and m = −∞ (m_c = +∞) is the limit value, K → 0 and E → +∞.
use crate::{Error, Result};
use elastica_real::Real;

/// A complete integral of m from its kernel `f(m, 1 − m)`, with the checks of the module docs;
/// `at_infinity` is its limit as m → −∞.
#[inline(always)]
pub(crate) fn of_m<T: Real>(m: T, at_infinity: T, f: impl FnOnce(T, T) -> T) -> Result<T> {
    if m.is_nan() || m == T::infinity() {
        return Err(Error::NotFinite);
    }
    if m > T::ONE {
        return Err(Error::Domain);
    }
    if m == T::neg_infinity() {
        return Ok(at_infinity);
    }
    Ok(f(m, T::ONE - m))
}

/// A complete integral of the complementary parameter m_c = 1 − m from its kernel `f(m_c)`,
/// with the checks of the module docs; `at_infinity` is its limit as m_c → +∞.
#[inline(always)]
pub(crate) fn of_mc<T: Real>(mc: T, at_infinity: T, f: impl FnOnce(T) -> T) -> Result<T> {
    if mc.is_nan() {
        return Err(Error::NotFinite);
    }
    if mc < T::ZERO {
        return Err(Error::Domain);
    }
    if mc == T::infinity() {
        return Ok(at_infinity);
    }
    Ok(f(mc))
}
