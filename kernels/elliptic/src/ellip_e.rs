//! Complete elliptic integral of the second kind E(m) (DLMF 19.2.8).
use crate::agm::e_small;
use crate::compensated::{half_pi_plus, mul_sqrt, sqrt_plus_div};
use crate::complete_tables::{e_log, e_neg_piece, e_piece, GRID, MC_LOG};
use crate::{complete_entry, Result};
use elastica_real::Real;

/// Complete elliptic integral of the second kind E(m) = ∫₀^{π/2} √(1 − m sin²θ) dθ.
///
/// Domain: m ≤ 1 (m = −∞ gives +∞). E(0) = π/2, E(1) = 1, E(m) = √(1−m) E(−m/(1−m))
/// (DLMF 19.7.5). Near m = 1 use [`ellip_e_mc`].
///
/// Method (Fukushima, Celest. Mech. Dyn. Astron. 105, 2009: piecewise polynomials): for
/// |m| < 2^-27 (`f64`) / 2^-13 (`f32`) E = π/2 − (π/8) m with π/2 compensated; for
/// 0 ≤ m < 58/64 the polynomial in t = m − c of the piece holding ⌊64 m⌋ (23 pieces, degree
/// 8–9 in `f64`, 3–4 in `f32`), for −1 ≤ m < 0 the piece holding ⌊−64 m⌋ (7 pieces, degree
/// 8–9 / 3–4), near-minimax fits generated in MPFR by `host-tests/src/bin/gen_complete_tables.rs`;
/// for m_c ≤ 6/64 the logarithmic form E = 1 + m_c (S(m_c) + L R(m_c)), L = −ln m_c
/// (A&S 17.3.36), its first terms alone for m_c < 2^-18 (`f64`) / 2^-10 (`f32`); for m < −1
/// the imaginary-modulus transformation (DLMF 19.7.5) with a compensated √m_c, and for
/// m_c > 64/6 E = √m_c + (S + L R)/√m_c directly.
///
/// Accuracy: budget 2 ulp against MPFR (host-tests `elliptic_complete`); the measured figures
/// are the `ellip_e` rows of `docs/accuracy.md`. Speed: the `E(m)` rows of
/// `docs/report.md` (`cargo run --release -- report`, against the `ellip` crate).
///
/// Errors: [`crate::Error::NotFinite`] for NaN and +∞; [`crate::Error::Domain`] for m > 1.
///
/// ```
/// use elastica_elliptic::ellip_e;
/// assert!((ellip_e(0.5f64).unwrap() - 1.3506438810476755).abs() < 1e-15);
/// assert_eq!(ellip_e(1.0f64).unwrap(), 1.0);
/// ```
pub fn ellip_e<T: Real>(m: T) -> Result<T> {
    complete_entry::of_m(m, T::infinity(), e_m_mc)
}

/// E from the complementary parameter m_c = 1 − m given directly (exact near m = 1).
///
/// Domain: m_c ≥ 0 (m_c = +∞ gives +∞). E(m_c = 0) = 1. Method as [`ellip_e`], without the
/// rounding of 1 − m; accuracy: the `ellip_e_mc` rows of `docs/accuracy.md`.
///
/// Errors: [`crate::Error::NotFinite`] for NaN; [`crate::Error::Domain`] for m_c < 0.
///
/// ```
/// use elastica_elliptic::ellip_e_mc;
/// let e = ellip_e_mc(1e-20f64).unwrap();
/// assert!((e - 1.0).abs() < 1e-18);
/// ```
pub fn ellip_e_mc<T: Real>(mc: T) -> Result<T> {
    complete_entry::of_mc(mc, T::infinity(), |mc| e_m_mc(T::ONE - mc, mc))
}

/// E for finite m ≤ 1 with m_c = 1 − m (both given; each path uses the exact one of the two;
/// no validation).
#[inline]
pub(crate) fn e_m_mc<T: Real>(m: T, mc: T) -> T {
    if mc <= T::c(MC_LOG) {
        if mc == T::ZERO {
            return T::ONE;
        }
        return e_log_form(mc);
    }
    if m.abs() < T::KE_SMALL_M {
        // E = (π/2)(1 − m/4 − 3m²/64 − …): the m² term is below ε/16 relative
        return half_pi_plus(-m * T::c(core::f64::consts::FRAC_PI_8));
    }
    if m >= T::ZERO {
        // 0 ≤ m < 58/64: the polynomial of the piece ⌊64 m⌋ (exact index and argument); the
        // index 58 can only come from m = fl(1 − m_c) rounded up to 58/64
        return e_piece((m * T::c(GRID)).to_i32_sat(), m, mc).unwrap_or_else(|| e_log_form(mc));
    }
    if m >= -T::ONE {
        // −1 ≤ m < 0 (m exact: from m_c ∈ (1, 2], m = 1 − m_c is exact by Sterbenz): the
        // polynomial of the negative-side piece ⌊−64 m⌋ (index 64 only at m = −1)
        return e_neg_piece((-m * T::c(GRID)).to_i32_sat(), m).unwrap_or_else(|| e_negative(m, mc));
    }
    e_negative(m, mc)
}

/// A&S 17.3.36 for 0 < m_c ≤ 6/64: E = 1 + m_c (S(m_c) + L R(m_c)), L = −ln m_c.
#[inline]
fn e_log_form<T: Real>(mc: T) -> T {
    let kc2 = T::KC_SMALL * T::KC_SMALL;
    if mc < kc2 {
        // m_c < 2^-18 (f64) / 2^-10 (f32): the first terms of A&S 17.3.36 are exact to ε/8
        // and cheaper than the polynomials
        return e_small(mc, T::c(4.0).ln() - T::HALF * mc.ln());
    }
    let l = -mc.ln();
    let (s, r) = e_log(mc);
    T::ONE + mc * (s + l * r)
}

/// E for m < 0 (m_c > 1).
#[inline(never)]
fn e_negative<T: Real>(m: T, mc: T) -> T {
    if mc > T::c(1.0 / MC_LOG) {
        // DLMF 19.7.5: E(m) = √m_c E(m'), m_c' = 1/m_c ≤ 6/64, with the logarithmic form
        // E(m') = 1 + m_c' (S + L R), L = ln m_c: E(m) = √m_c + (S + L R)/√m_c
        let (s, r) = e_log(T::ONE / mc);
        return sqrt_plus_div(s + mc.ln() * r, mc);
    }
    // DLMF 19.7.5: E(m) = √m_c E(m'), m' = −m/m_c, m_c' = 1/m_c (also the fallback of
    // −1 ≤ m < 0, unreachable: m' ∈ (0, 1/2] there)
    mul_sqrt(e_m_mc(-m / mc, T::ONE / mc), mc)
}
