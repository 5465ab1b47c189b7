//! Incomplete elliptic integral of the first kind F(φ|m) (DLMF 19.2.4), via
//! F = sin φ R_F(cos²φ, 1 − m sin²φ, 1) (DLMF 19.25.5).
use crate::carlson_legendre::{rf_legendre, rf_roots, roots_ok, w_min};
use crate::carlson_rf::rf;
use crate::ellip_k::k_mc;
use crate::legendre_reduce::{
    big_m_args, by_complement, by_parameter, corner_roots, delta2, reduce, tiny_r,
};
use crate::{Error, Result};
use elastica_real::{sin_cos_half_pi, Dd, Real};

/// Incomplete elliptic integral of the first kind F(φ|m) = ∫₀^φ dθ / √(1 − m sin²θ).
///
/// Domain: every finite φ with m ≤ 1 (negative m too); for m > 1 the real integral exists for
/// |φ| ≤ arcsin(1/√m) (m sin²φ ≤ 1, the path not crossing m sin²θ = 1), outside it
/// [`Error::Domain`]. F(0|m) = 0, F(φ|0) = φ, F(φ|1) = atanh(sin φ) for |φ| < π/2 (±∞ beyond),
/// F(−φ|m) = −F(φ|m), F(φ + kπ|m) = F(φ|m) + 2kK(m) (m ≤ 1), F(arcsin(1/√m)|m) = K(1/m)/√m.
///
/// Method: for |m| ≤ 2^-28 (`f64`) / 2^-14 (`f32`) the first-order form
/// F = φ + (m/4)(φ − sin φ cos φ) (the rest, at most (3m²/8)|φ|, below ε/16 of F), one
/// `sin_cos`. Otherwise φ = kπ + r (|r| ≤ π/2, two-term π; sin r, cos r by
/// [`elastica_real::sin_cos_half_pi`]) and F(r|m) = sin r ·
/// R_F(cos²r, Δ², 1) (DLMF 19.25.5) with Δ² = m_c + m cos²r (0 ≤ m ≤ 1) or 1 + |m| sin²r
/// (m < 0), no cancellation; a small s = sin r (s² (1 + |m|) ≤ 2^-30 / 2^-14) takes
/// s (1 + (1 + m) s²/6). R_F is the Legendre fast path (`carlson_legendre`): the first
/// duplication step in closed form from the roots c, Δ, 1 (DLMF 19.26.18), which for m < 0 is
/// by homogeneity the imaginary-modulus transformation (DLMF 19.7.5) without rounding c/Δ.
/// For k ≠ 0, F = 2kK + F(r) when r and k have the same sign; otherwise
/// F = sign k ((2|k| − 1) K + G) with G = K − |F(r)| = cos r · R_F(m_c sin²r, m_c, Δ²) (the
/// complementary amplitude), both terms ≥ 0. Near m = 1 and r = ±π/2 (0 < m < 1), where the
/// direct roots c, Δ, 1 spread like 1/(c + Δ) and the duplication needs a step per factor 2,
/// the same G converges at least two steps sooner where √m_c (1 + |s|) ≥ 4 (c + Δ) Δ; there
/// F(r) = sign r (K − G) (for r of k's sign, F = sign k ((2|k| + 1) K − G)), taken only for
/// G ≤ K/8, so that K's and G's errors enter with weights ≤ 8/7 and 1/7. For m > 1 the reciprocal-modulus transformation
/// (DLMF 19.7.4) F(φ|m) = F(β|1/m)/√m, sin β = √m sin φ, is in Carlson form a permutation of
/// R_F's arguments, s R_F(Δ², c², 1): neither k = √m nor 1/m is formed, and Δ² = 1 − m sin²φ,
/// on which F depends like 1/Δ at the edge (dF/dφ = 1/Δ), comes from a double-double sin²φ.
/// Near m = 1 use [`ellip_f_mc`].
///
/// Accuracy: the `ellip_f` and `ellip_f_mc` rows of `docs/accuracy.md` (host-tests
/// `elliptic_legendre`, against MPFR: uniform, m → 1, φ → (2k+1)π/2, φ = kπ, tiny m, large φ,
/// m < 0, peers' jumps, and for m > 1 uniform, m → 1+, m sin²φ → 1−, m up to 1e300; budget
/// 4 ulp).
///
/// Errors: [`Error::NotFinite`] for NaN or infinite φ or m; [`Error::Domain`] for m > 1 with
/// m sin²φ > 1 or |φ| > π/2.
///
/// ```
/// use elastica_elliptic::ellip_f;
/// let f = ellip_f(1.0f64, 0.5).unwrap();
/// assert!((f - 1.0832167728451688).abs() < 1e-15);
/// // every real φ: F(φ + π) = F(φ) + 2K
/// let k = elastica_elliptic::ellip_k(0.5f64).unwrap();
/// assert!((ellip_f(1.0 + core::f64::consts::PI, 0.5).unwrap() - (f + 2.0 * k)).abs() < 1e-14);
/// // m > 1 (reciprocal modulus) inside m sin²φ ≤ 1
/// assert!((ellip_f(0.5f64, 2.0).unwrap() - 0.5513588790796798).abs() < 1e-15);
/// assert!(ellip_f(1.0f64, 2.0).is_err());
/// ```
pub fn ellip_f<T: Real>(phi: T, m: T) -> Result<T> {
    by_parameter(phi, m, f_big_m, f_m_mc)
}

/// F(φ|m) from the complementary parameter m_c = 1 − m (exact near m = 1, and for m > 1 as
/// m_c < 0).
///
/// Domain: finite φ, finite m_c; for m_c < 0 (m > 1) |φ| ≤ arcsin(1/√(1 − m_c)), i.e.
/// cos²φ + m_c sin²φ ≥ 0. Method as [`ellip_f`], with Δ² = m_c + (1 − m_c) cos²φ from the exact
/// m_c.
///
/// Errors: [`Error::NotFinite`] for NaN or infinite input; [`Error::Domain`] outside the real
/// domain of m_c < 0.
///
/// Accuracy: as [`ellip_f`], without the rounding of 1 − m (`ellip_f` rows of `docs/accuracy.md`).
///
/// ```
/// use elastica_elliptic::ellip_f_mc;
/// // m = 1 − 1e-30: F(1.5|m) ≈ atanh(sin 1.5)
/// let f = ellip_f_mc(1.5f64, 1e-30).unwrap();
/// assert!((f - libm::atanh(libm::sin(1.5))).abs() < 1e-14);
/// // m = 1 + 1e-30 (m_c < 0): the same limit
/// let g = ellip_f_mc(1.5f64, -1e-30).unwrap();
/// assert!((g - f).abs() < 1e-14);
/// ```
pub fn ellip_f_mc<T: Real>(phi: T, mc: T) -> Result<T> {
    by_complement(phi, mc, f_big_m, f_m_mc)
}

/// F(φ|m) for m > 1 (m_c = 1 − m < 0 as an exact double word): the reciprocal-modulus domain
/// |φ| ≤ arcsin(1/√m), [`Error::Domain`] beyond. F(φ|m) = F(β|1/m)/√m with sin β = √m sin φ
/// (DLMF 19.7.4) is, in Carlson form, s R_F(Δ², c², 1) = s R_F(c², Δ², 1) — the transformation
/// is a permutation of R_F's arguments, so neither k = √m nor 1/m is formed; Δ² = 1 − m s² ≤ c²
/// comes from [`delta2_big_m`] (accurate as m sin²φ → 1), and R_F from the Legendre fast path
/// (its first step in closed form from the roots Δ, c, 1).
#[inline]
pub(crate) fn f_big_m<T: Real>(phi: T, mc: Dd<T>) -> Result<T> {
    let (s, c, d2) = big_m_args(phi, mc).ok_or(Error::Domain)?;
    Ok(f_red_d2(s, c, d2, T::ONE - mc.hi))
}

/// F(φ|m) with m_c = 1 − m, no validation.
#[inline]
pub(crate) fn f_m_mc<T: Real>(phi: T, m: T, mc: T) -> T {
    if m.abs() <= T::FE_TINY_M {
        // F = φ + (m/4)(φ − sin φ cos φ) + O(m²φ) (binomial series, termwise): the rest
        // (3m²/8) ∫ sin⁴ ≤ (3m²/8)|φ| is below ε/16 of |F| for |m| ≤ `T::FE_TINY_M`; for small
        // φ the cancelling φ − sc enters only with the weight m/4
        let (s, c) = phi.sin_cos();
        return phi + m * T::c(0.25) * (phi - s * c);
    }
    f_general(phi, m, mc)
}

/// The Carlson path of [`f_m_mc`] (every m, used for |m| > `T::FE_TINY_M`).
#[inline]
pub(crate) fn f_general<T: Real>(phi: T, m: T, mc: T) -> T {
    if phi.abs() <= T::FRAC_PI_2 {
        let (s, c) = sin_cos_half_pi(phi);
        if c >= T::ZERO {
            let d2 = delta2(s, c, m, mc);
            let d = d2.sqrt();
            if let Some((k, g)) = corner(s, c, d2, d, m, mc) {
                // F(r) = sign(r) (K − G)
                return (k - g).copysign(s);
            }
            return f_red_sd(s, c, d2, d, m);
        }
    }
    let red = reduce(phi);
    if red.k * red.s >= T::ZERO {
        let d2 = delta2(red.s, red.c, m, mc);
        if let Some((k, g)) = corner(red.s, red.c, d2, d2.sqrt(), m, mc) {
            // r of k's sign (or r = 0): F = sign(k) ((2|k| + 1) K − G)
            let v = (T::TWO * red.k.abs() + T::ONE) * k - g;
            return if red.k > T::ZERO { v } else { -v };
        }
    }
    // (with |F(r)| ≈ |sin r| ≪ K the sum 2kK + F(r) does not cancel: no complementary form)
    if red.k * red.s < T::ZERO && mc > T::ZERO && !tiny_r(red.s * red.s, m) {
        // r of the sign opposite to k: 2kK + F(r) would cancel (up to a factor 2, e.g.
        // φ just beyond π/2). With |F(r)| = K − G, G = ∫_|r|^(π/2) dθ/Δ = c R_F(m_c s², m_c, Δ²)
        // (the complementary amplitude, sn(K − u) = cn u/dn u, by homogeneity), both terms
        // of F = sign(k) ((2|k| − 1) K + G) are ≥ 0.
        let (s, c) = (red.s, red.c);
        let d2 = delta2(s, c, m, mc);
        // the roots √m_c |s|, √m_c, Δ of the three arguments: the closed-form first step
        let sm = mc.sqrt();
        let (u, d) = (sm * s.abs(), d2.sqrt());
        let g = if roots_ok(u, sm, d) {
            c * rf_roots(u, sm, d)
        } else {
            c * rf(mc * (s * s), mc, d2)
        };
        let v = (T::TWO * red.k.abs() - T::ONE) * k_mc(mc) + g;
        return if red.k > T::ZERO { v } else { -v };
    }
    let fr = f_red(red.s, red.c, m, mc);
    if red.k == T::ZERO {
        fr
    } else {
        T::TWO * red.k * k_mc(mc) + fr
    }
}

/// (K(m), G) with G = K − |F(r|m)| = cos r · R_F(m_c sin²r, m_c, Δ²) (the complementary
/// amplitude, as in the opposite-sign branch of [`f_general`]), for 0 < m < 1 where that form
/// converges at least two duplication steps sooner than the direct one and does not cancel;
/// `None` elsewhere. Near m = 1 and r = ±π/2 the direct roots c, Δ, 1 spread like
/// 1/(c + Δ) (a step per factor 2) while the complementary roots √m_c |s|, √m_c, Δ spread
/// like Δ/(√m_c (1 + |s|)): the test is √m_c (1 + |s|) ≥ 4 (c + Δ) Δ, in squares (no square
/// root spent where it fails). The difference K − G is taken only for G ≤ K/8, where it
/// amplifies the errors of K and G by at most 8/7 and 1/7 (under one ulp added to the
/// direct form's budget); otherwise `None` (the direct form).
#[inline(always)]
fn corner<T: Real>(s: T, c: T, d2: T, d: T, m: T, mc: T) -> Option<(T, T)> {
    let (u, sm) = corner_roots(s, c, d2, d, m, mc)?;
    let g = c * rf_roots(u, sm, d);
    let k = k_mc(mc);
    if g * T::c(8.0) <= k {
        Some((k, g))
    } else {
        None
    }
}

/// F(r|m) for the reduced amplitude given by (sin r, cos r ≥ 0).
#[inline(always)]
pub(crate) fn f_red<T: Real>(s: T, c: T, m: T, mc: T) -> T {
    f_red_d2(s, c, delta2(s, c, m, mc), m)
}

/// F(r|m) from (sin r, cos r ≥ 0) and Δ² = 1 − m sin²r (every m; m > 1 with Δ² ≤ c²).
#[inline(always)]
pub(crate) fn f_red_d2<T: Real>(s: T, c: T, d2: T, m: T) -> T {
    f_red_sd(s, c, d2, d2.sqrt(), m)
}

/// [`f_red_d2`] with Δ = √Δ² given.
#[inline(always)]
fn f_red_sd<T: Real>(s: T, c: T, d2: T, d: T, m: T) -> T {
    let s2 = s * s;
    if tiny_r(s2, m) {
        // F(r) = s R_F(1 − s², 1 − m s², 1) = s (1 + (1 + m) s²/6 + O(s⁴ (1 + |m|)²))
        return s + s * (s2 * (T::ONE + m) * T::c(1.0 / 6.0));
    }
    if m >= T::ZERO {
        // fast path: Δ² = m_c + m c² ∈ [c², 1], first duplication step in closed form
        if c + d >= w_min::<T>() {
            return s * rf_legendre(c, d);
        }
    } else if roots_ok(c, T::ONE, d) {
        // m < 0: Δ² = 1 + |m| s² > 1, the same closed-form step from the roots c, 1, Δ (by
        // homogeneity this is the imaginary-modulus transformation DLMF 19.7.5 to
        // m' = −m/m_c ∈ (0, 1), R_F(c², Δ², 1) = R_F(c²/Δ², 1/Δ², 1)/Δ, without rounding c/Δ)
        return s * rf_roots(c, T::ONE, d);
    }
    s * rf(c * c, d2, T::ONE)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::legendre_reduce::tiny_checks;

    /// The opposite-sign branch (r and k of different signs, e.g. φ just beyond π/2) against
    /// the reflection F(kπ − ψ) = 2kK − F(ψ) evaluated on the direct path, for m < 0, 0, > 0,
    /// → 1, and against negation symmetry.
    #[test]
    fn opposite_sign_reduction_branch() {
        for &m in &[-50.0f64, -0.3, 0.0, 0.4, 0.9, 1.0 - 1e-9] {
            let k = ellip_k_val(m);
            for i in 1..40 {
                let psi = core::f64::consts::FRAC_PI_2 * i as f64 / 40.0;
                for kk in 1..4 {
                    let phi = kk as f64 * core::f64::consts::PI - psi;
                    let f = ellip_f(phi, m).unwrap();
                    let want = 2.0 * kk as f64 * k - ellip_f(psi, m).unwrap();
                    assert!(
                        (f - want).abs() <= 8e-16 * want.abs(),
                        "F({phi}|{m}) = {f}, want {want}"
                    );
                    assert_eq!(ellip_f(-phi, m).unwrap(), -f);
                }
            }
        }
    }

    fn ellip_k_val(m: f64) -> f64 {
        crate::ellip_k(m).unwrap()
    }

    /// The first-order form for |m| ≤ `T::FE_TINY_M` against the Carlson path.
    #[test]
    fn tiny_m_form_matches_carlson_path() {
        tiny_checks::tiny_m::<f64>("F", f_m_mc, f_general);
        tiny_checks::tiny_m::<f32>("F", f_m_mc, f_general);
    }

    /// The two-term tiny-r form against the Carlson forms at and below its threshold.
    #[test]
    fn tiny_r_form_matches_carlson() {
        fn carlson<T: Real>(s: T, c: T, m: T, mc: T) -> T {
            s * rf(c * c, delta2(s, c, m, mc), T::ONE)
        }
        tiny_checks::tiny_r::<f64>(f_red, carlson);
        tiny_checks::tiny_r::<f32>(f_red, carlson);
    }

    /// The complementary-amplitude form near m = 1, φ = π/2 (`corner`) against the direct
    /// form on both sides of its seams (the spread test and G ≤ K/8), within 3 ulps, and its
    /// use confirmed at some of the points.
    #[test]
    fn corner_form_matches_direct() {
        tiny_checks::corner_matches_direct("F", f_red, f_general, |s, c, m, mc| {
            let d2 = crate::legendre_reduce::delta2(s, c, m, mc);
            corner(s, c, d2, d2.sqrt(), m, mc).is_some()
        });
    }
}
