//! Complete elliptic integral of the first kind K(m) (DLMF 19.2.8): piecewise polynomials
//! (Fukushima 2009) for −1 ≤ m < 1, the imaginary-modulus transformation for m < −1.
use crate::compensated::{div_sqrt, div_sqrt_dw, half_pi_plus, ln_dw};
use crate::complete_tables::{k_log, k_neg_piece, k_piece, GRID, MC_LOG};
use crate::{complete_entry, Result};
use elastica_real::Real;

/// Complete elliptic integral of the first kind K(m) = ∫₀^{π/2} dθ / √(1 − m sin²θ).
///
/// Domain: m ≤ 1 (m = −∞ gives 0). K(0) = π/2, K(1) = +∞ (a value, not an error),
/// K(m) = K(−m/(1−m)) / √(1−m) (DLMF 19.7.5). Near m = 1 use [`ellip_k_mc`].
///
/// Method (Fukushima, Celest. Mech. Dyn. Astron. 105, 2009: piecewise polynomials): for
/// |m| < 2^-27 (`f64`) / 2^-13 (`f32`) K = π/2 + (π/8) m with π/2 compensated; for
/// 0 ≤ m < 58/64 the polynomial in t = m − c of the piece holding ⌊64 m⌋ (23 pieces, degree
/// 8–10 in `f64`, 4–5 in `f32`), for −1 ≤ m < 0 the piece holding ⌊−64 m⌋ (7 pieces, degree
/// 9–10 / 4), near-minimax fits generated in MPFR by `host-tests/src/bin/gen_complete_tables.rs`;
/// for m_c ≤ 6/64 the logarithmic form K = P(m_c) + L (1/2 + Q(m_c)), L = −ln m_c
/// (A&S 17.3.34, P and Q fitted the same way); for m < −1 the imaginary-modulus transformation
/// K(m) = K(m')/√m_c, m_c' = 1/m_c (DLMF 19.7.5) through the pieces of m_c' or its logarithmic
/// form (L = ln m_c, both K(m') and L as double words), with a compensated 1/√m_c.
/// No loops: a fixed count of operations per branch.
///
/// Accuracy: budget 2 ulp against MPFR (host-tests `elliptic_complete`); the measured figures
/// are the `ellip_k` rows of `docs/accuracy.md`. Through the pieces of m_c' (m_c ≤ 64/6) the
/// error of K(m') (≤ 1 ulp) is scaled by the ratio of the ulps of K(m') and K(m) (up to 2),
/// hence the larger figures there; beyond, K(m') is carried as a double word. Speed: the
/// `K(m)` rows of `docs/report.md` (`cargo run --release -- report`, against the `ellip`
/// crate).
///
/// Errors: [`crate::Error::NotFinite`] for NaN and +∞; [`crate::Error::Domain`] for m > 1.
///
/// ```
/// use elastica_elliptic::ellip_k;
/// assert!((ellip_k(0.5f64).unwrap() - 1.8540746773013719).abs() < 1e-15);
/// assert_eq!(ellip_k(1.0f64).unwrap(), f64::INFINITY);
/// ```
pub fn ellip_k<T: Real>(m: T) -> Result<T> {
    complete_entry::of_m(m, T::ZERO, k_m_mc)
}

/// K from the complementary parameter m_c = 1 − m given directly (exact near m = 1).
///
/// Domain: m_c ≥ 0 (m_c = +∞ gives 0). K(m_c = 0) = +∞. Method as [`ellip_k`], without the
/// rounding of 1 − m; accuracy: the `ellip_k_mc` rows of `docs/accuracy.md`.
///
/// Errors: [`crate::Error::NotFinite`] for NaN; [`crate::Error::Domain`] for m_c < 0.
///
/// ```
/// use elastica_elliptic::ellip_k_mc;
/// // m = 1 − 1e-20, not representable as m
/// let k = ellip_k_mc(1e-20f64).unwrap();
/// assert!((k - 24.412145291060347).abs() < 1e-13);
/// ```
pub fn ellip_k_mc<T: Real>(mc: T) -> Result<T> {
    complete_entry::of_mc(mc, T::ZERO, k_mc)
}

/// K(m_c) for finite m_c ≥ 0 (no validation).
#[inline]
pub(crate) fn k_mc<T: Real>(mc: T) -> T {
    k_m_mc(T::ONE - mc, mc)
}

/// K for finite m ≤ 1 with m_c = 1 − m, both given (each path uses the exact one of the two).
#[inline]
pub(crate) fn k_m_mc<T: Real>(m: T, mc: T) -> T {
    if mc <= T::c(MC_LOG) {
        if mc == T::ZERO {
            return T::infinity();
        }
        return k_log_form(mc);
    }
    if m.abs() < T::KE_SMALL_M {
        // K = (π/2)(1 + m/4 + 9m²/64 + …): the m² term is below ε/16 relative
        return half_pi_plus(m * T::c(core::f64::consts::FRAC_PI_8));
    }
    if m >= T::ZERO {
        // 0 ≤ m < 58/64: the polynomial of the piece ⌊64 m⌋ (exact index and argument); the
        // index 58 can only come from m = fl(1 − m_c) rounded up to 58/64
        return k_piece((m * T::c(GRID)).to_i32_sat(), m, mc).unwrap_or_else(|| k_log_form(mc));
    }
    if m >= -T::ONE {
        // −1 ≤ m < 0 (m exact: from m_c ∈ (1, 2], m = 1 − m_c is exact by Sterbenz): the
        // polynomial of the negative-side piece ⌊−64 m⌋ (index 64 only at m = −1)
        return k_neg_piece((-m * T::c(GRID)).to_i32_sat(), m).unwrap_or_else(|| k_negative(mc));
    }
    k_negative(mc)
}

/// A&S 17.3.34 for 0 < m_c ≤ 6/64: K = P(m_c) + L (1/2 + Q(m_c)), L = −ln m_c (the L/2 term
/// added last).
#[inline]
fn k_log_form<T: Real>(mc: T) -> T {
    let l = -mc.ln();
    let (p, q) = k_log(mc);
    (p + l * q) + l * T::HALF
}

/// K for m < −1 (m_c > 2) by the imaginary-modulus transformation DLMF 19.7.5:
/// K(m) = K(m')/√m_c with m_c' = 1/m_c < 1/2, m' = 1 − m_c' ∈ (1/2, 1): the pieces of m_c'
/// (t from m_c', exact by Sterbenz) for m_c' > 6/64, else the logarithmic form with
/// L = −ln m_c' = ln m_c taken from m_c itself. The rounding of m_c' = fl(1/m_c) moves K(m')
/// by at most 0.23 of its relative error (|m_c' ∂ln K/∂m_c'| ≤ 0.23 on m_c' ≤ 1/2).
#[inline(never)]
fn k_negative<T: Real>(mc: T) -> T {
    let x = T::ONE / mc;
    if x <= T::c(MC_LOG) {
        // K(m') = L/2 + P + L Q as a double word: L = ln m_c = e ln2_hi + (e ln2_lo + ln f)
        // (m_c = f 2^e, f ∈ [1/√2, √2); e ln2_hi exact), so that neither the rounding of ln
        // nor that of K(m') reaches the quotient
        let (lh, ll) = ln_dw(mc);
        let (p, q) = k_log(x);
        let (kh, kl) = (lh * T::HALF).two_sum((ll * T::HALF + p) + (lh + ll) * q);
        return div_sqrt_dw(kh, kl, mc);
    }
    let mp = T::ONE - x;
    div_sqrt(
        k_piece((mp * T::c(GRID)).to_i32_sat(), mp, x).unwrap_or_else(|| k_log_form(x)),
        mc,
    )
}
