//! Incomplete elliptic integral of the second kind E(φ|m) (DLMF 19.2.5), in Carlson form
//! without cancellation.
use crate::carlson_legendre::{rf_rd3_legendre, rf_rd3_roots, rf_rd3_roots_unit, roots_ok, w_min};
use crate::carlson_rd::rd;
use crate::carlson_rf::rf;
use crate::ellip_e::e_m_mc;
use crate::legendre_reduce::{
    big_m_args, by_complement, by_parameter, delta2, reduce, reduce_dw, tiny_r,
};
use crate::Result;
use elastica_real::{sin_cos_half_pi, Dd, Real};

/// Incomplete elliptic integral of the second kind E(φ|m) = ∫₀^φ √(1 − m sin²θ) dθ.
///
/// Domain: every finite φ with m ≤ 1; for m > 1, |φ| ≤ arcsin(1/√m) (m sin²φ ≤ 1), outside it
/// [`crate::Error::Domain`]. E(0|m) = 0, E(φ|0) = φ, E(φ|1) = sin r + 2k for φ = kπ + r,
/// E(−φ|m) = −E(φ|m), E(kπ|m) = 2kE(m) (up to the rounding of φ itself).
///
/// Method: for |m| ≤ 2^-28 (`f64`) / 2^-14 (`f32`) the first-order form
/// E = φ − (m/4)(φ − sin φ cos φ) (the rest, at most (m²/8)|φ|, below ε/16 of E). Otherwise
/// φ = kπ + r, |r| ≤ π/2 (two-term π), a small sin r takes s (1 + m_c s²/6), and with
/// s = sin r, c = cos r, Δ² = 1 − m s² formed without cancellation:
/// - m ≤ 0: E = s R_F(c², Δ², 1) + (|m|/3) s³ R_D(c², Δ², 1) (DLMF 19.25.9), both terms ≥ 0,
///   from one loop started in closed form from the roots c, Δ, 1 (by homogeneity the
///   imaginary-modulus transformation DLMF 19.7.5, without rounding c/Δ);
/// - 0 < m ≤ 1: E = m_c s R_F(c², Δ², 1) + (m m_c/3) s³ R_D(c², 1, Δ²) + m s c/Δ
///   (DLMF 19.25.10), all terms ≥ 0, so E stays accurate as m → 1, φ → π/2; R_F and R_D from
///   one duplication loop (`carlson_legendre`, first step in closed form);
/// - m > 1: the reciprocal-modulus transformation (DLMF 19.7.4)
///   E(φ|m) = √m (E(β|1/m) − (1 − 1/m) F(β|1/m)), sin β = √m sin φ, in Carlson form DLMF
///   19.25.11: E = s ((m − 1) s² R_D(Δ², 1, c²)/3 + Δ/c), both terms ≥ 0, no k = √m or 1/m
///   formed; sin φ and cos φ as double words, R_D's head as a double word. E is well
///   conditioned at m sin²φ = 1 (dE/dφ = Δ → 0).
///
/// For k ≠ 0 (m ≤ 1), E = 2kE(m) + E(r) when r and k have the same sign; otherwise
/// E = sign k ((2|k| − 1) E(m) + H) with H = E(m) − |E(r)| = ∫_|r|^(π/2) Δ dθ in Carlson form
/// with terms ≥ 0. Near m = 1 and r = ±π/2 (0 < m < 1) the same H converges at least two
/// duplication steps sooner than the direct form where √m_c (1 + |s|) ≥ 4 (c + Δ) Δ (the
/// direct roots c, Δ, 1 spread like 1/(c + Δ)); there E(r) = sign r (E(m) − H) (for r of
/// k's sign, E = sign k ((2|k| + 1) E(m) − H)), taken only for H ≤ E(m)/8 (weights ≤ 8/7 and
/// 1/7 on the errors of E(m) and H). Near m = 1 use [`ellip_einc_mc`].
///
/// Accuracy: the `ellip_einc` and `ellip_einc_mc` rows of `docs/accuracy.md` (host-tests
/// `elliptic_legendre`, the sets of [`crate::ellip_f()`]; budget 4 ulp).
///
/// Errors: [`crate::Error::NotFinite`] for NaN or infinite φ or m; [`crate::Error::Domain`]
/// for m > 1 with m sin²φ > 1 or |φ| > π/2.
///
/// ```
/// use elastica_elliptic::ellip_einc;
/// assert!((ellip_einc(1.0f64, 0.5).unwrap() - 0.92732988362444007).abs() < 1e-15);
/// let e = elastica_elliptic::ellip_e(0.3f64).unwrap();
/// assert!((ellip_einc(3.0 * core::f64::consts::PI, 0.3).unwrap() - 6.0 * e).abs() < 1e-14);
/// assert!((ellip_einc(0.5f64, 2.0).unwrap() - 0.456992352075574).abs() < 1e-15);
/// ```
pub fn ellip_einc<T: Real>(phi: T, m: T) -> Result<T> {
    by_parameter(phi, m, einc_big_m, einc_m_mc)
}

/// E(φ|m) from the complementary parameter m_c = 1 − m (exact near m = 1, and for m > 1 as
/// m_c < 0, where the domain is cos²φ + m_c sin²φ ≥ 0). Method as [`ellip_einc`].
///
/// Errors: [`crate::Error::NotFinite`] for NaN or infinite input; [`crate::Error::Domain`]
/// outside the real domain of m_c < 0.
///
/// Accuracy: as [`ellip_einc`], without the rounding of 1 − m (`ellip_einc` rows of
/// `docs/accuracy.md`).
///
/// ```
/// use elastica_elliptic::ellip_einc_mc;
/// let e = ellip_einc_mc(1.5f64, 1e-30).unwrap();
/// assert!((e - libm::sin(1.5)).abs() < 1e-15);
/// assert!((ellip_einc_mc(0.5f64, -1.0).unwrap() - 0.456992352075574).abs() < 1e-15);
/// ```
pub fn ellip_einc_mc<T: Real>(phi: T, mc: T) -> Result<T> {
    by_complement(phi, mc, einc_big_m, einc_m_mc)
}

/// E(φ|m) for m > 1 (m_c = 1 − m < 0 as an exact double word), |φ| ≤ arcsin(1/√m), else
/// [`crate::Error::Domain`]: by the reciprocal-modulus transformation (DLMF 19.7.4),
/// E(φ|m) = √m (E(β|1/m) − (1 − 1/m) F(β|1/m)), sin β = √m sin φ, which in Carlson form is
/// DLMF 19.25.11 with k'² = m_c: E = (|m_c|/3) s³ R_D(Δ², 1, c²) + s Δ/c, both terms ≥ 0 (no
/// k, no 1/m formed). R_D from the root form of the Legendre loop (roots Δ, 1, c, the
/// distinguished one c ≥ √(1 − 1/m) > 0); Δ from [`delta2_big_m`]. E is well conditioned at
/// the edge m sin²φ = 1 (dE/dφ = Δ → 0).
#[inline]
fn einc_big_m<T: Real>(phi: T, mc: Dd<T>) -> Result<T> {
    let (s, c, d2) = big_m_args(phi, mc).ok_or(crate::Error::Domain)?;
    let m1 = -mc.t();
    if tiny_r(s * s, T::ONE - mc.hi) {
        return Ok(s + s * (s * s * (-m1) * T::c(1.0 / 6.0)));
    }
    // sin φ, cos φ as double words: (m − 1) s² and the outer factor s then carry no rounding
    // of sin φ (each would enter E with weight up to 1)
    let r = reduce_dw(phi);
    let Dd { hi: sh, lo: sl } = r.s;
    let Dd { hi: ch, lo: cl } = r.c;
    let (s2h, s2e) = sh.two_prod(sh);
    let s2l = s2e + T::TWO * sh * sl;
    // (m − 1) s² = c² − Δ² ≤ 1, as (m − 1)·s² with m − 1 exact (no huge or tiny factor)
    let t = m1 * s2h + m1 * s2l;
    let (c2h, c2e) = ch.two_prod(ch);
    let c2l = c2e + T::TWO * ch * cl;
    // Δ/c = √(Δ²/c²): one quotient and one square root
    let q = d2 / c2h;
    let b = (q - q * (c2l / c2h)).sqrt();
    let d = d2.sqrt();
    let rd3 = if roots_ok(d, T::ONE, c) {
        rf_rd3_roots(d, T::ONE, c, T::RD_TAIL_Q).1
    } else {
        rd(d2, T::ONE, c * c) / T::THREE
    };
    let v = t * rd3 + b;
    Ok(sh * v + sl * v)
}

/// E(φ|m) with m_c = 1 − m, no validation.
#[inline]
pub(crate) fn einc_m_mc<T: Real>(phi: T, m: T, mc: T) -> T {
    if m.abs() <= T::FE_TINY_M {
        // E = φ − (m/4)(φ − sin φ cos φ) + O(m²φ) (binomial series, termwise; see `tiny_m`)
        let (s, c) = phi.sin_cos();
        return phi - m * T::c(0.25) * (phi - s * c);
    }
    einc_general(phi, m, mc)
}

/// The Carlson path of [`einc_m_mc`] (every m, used for |m| > `T::FE_TINY_M`).
#[inline]
pub(crate) fn einc_general<T: Real>(phi: T, m: T, mc: T) -> T {
    if phi.abs() <= T::FRAC_PI_2 {
        let (s, c) = sin_cos_half_pi(phi);
        if c >= T::ZERO {
            if let Some((e, h)) = corner(s, c, m, mc) {
                // E(r) = sign(r) (E(m) − H)
                return (e - h).copysign(s);
            }
            return einc_red(s, c, m, mc);
        }
    }
    let red = reduce(phi);
    if red.k * red.s >= T::ZERO {
        if let Some((e, h)) = corner(red.s, red.c, m, mc) {
            // r of k's sign (or r = 0): E = sign(k) ((2|k| + 1) E(m) − H)
            let v = (T::TWO * red.k.abs() + T::ONE) * e - h;
            return if red.k > T::ZERO { v } else { -v };
        }
    }
    // (with |E(r)| ≈ |sin r| ≪ E(m) the sum 2kE(m) + E(r) does not cancel)
    if red.k * red.s < T::ZERO && mc > T::ZERO && !tiny_r(red.s * red.s, m) {
        // r of the sign opposite to k: 2kE(m) + E(r) would cancel. With
        // |E(r)| = E(m) − H, H = ∫_|r|^(π/2) Δ dθ = √m_c E(π/2 − |r| | −m/m_c) in Carlson form
        // (by homogeneity, all terms ≥ 0): for m ≥ 0
        // H = m_c c R_F(m_c s², Δ², m_c) + (m m_c/3) c³ R_D(m_c s², Δ², m_c); for m < 0
        // H = c R_F(m_c s², Δ², m_c) + (|m|/3) c³ R_D(m_c s², m_c, Δ²) + |m| |s| c/Δ;
        // then E = sign(k) ((2|k| − 1) E(m) + H).
        let (s, c) = (red.s, red.c);
        let d2 = delta2(s, c, m, mc);
        let x = mc * (s * s);
        let c3 = c * c * c;
        // the roots √m_c |s|, √m_c, Δ: one loop for R_F and R_D from the closed-form step
        let sm = mc.sqrt();
        let (u, d) = (sm * s.abs(), d2.sqrt());
        let h = if roots_ok(u, sm, d) {
            if m >= T::ZERO {
                let (f, rd3) = rf_rd3_roots(u, d, sm, T::RD_TAIL_Q);
                mc * c * f + m * mc * c3 * rd3
            } else {
                let (f, rd3) = rf_rd3_roots(u, sm, d, T::RD_TAIL_Q);
                c * f - m * c3 * rd3 - m * s.abs() * c / d
            }
        } else if m >= T::ZERO {
            mc * c * rf(x, d2, mc) + m * mc / T::THREE * c3 * rd(x, d2, mc)
        } else {
            c * rf(x, d2, mc) - m / T::THREE * c3 * rd(x, mc, d2) - m * s.abs() * c / d2.sqrt()
        };
        let v = (T::TWO * red.k.abs() - T::ONE) * e_m_mc(m, mc) + h;
        return if red.k > T::ZERO { v } else { -v };
    }
    let er = einc_red(red.s, red.c, m, mc);
    if red.k == T::ZERO {
        er
    } else {
        T::TWO * red.k * e_m_mc(m, mc) + er
    }
}

/// (E(m), H) with H = E(m) − |E(r|m)| = ∫_|r|^(π/2) Δ dθ =
/// m_c c R_F(m_c s², Δ², m_c) + (m m_c/3) c³ R_D(m_c s², Δ², m_c) (the complementary
/// amplitude, as in the opposite-sign branch of [`einc_general`]), for 0 < m < 1 where that
/// form converges at least two duplication steps sooner than the direct one: near m = 1 and
/// r = ±π/2 the direct roots c, Δ, 1 spread like 1/(c + Δ), the complementary roots
/// √m_c |s|, √m_c, Δ like Δ/(√m_c (1 + |s|)), and the test is √m_c (1 + |s|) ≥ 4 (c + Δ) Δ
/// in squares. The difference E(m) − H is taken only for H ≤ E(m)/8 (errors amplified by at
/// most 8/7 and 1/7); otherwise `None` (the direct form).
#[inline(always)]
fn corner<T: Real>(s: T, c: T, m: T, mc: T) -> Option<(T, T)> {
    let d2 = mc + m * (c * c);
    let d = d2.sqrt();
    let (u, sm) = crate::legendre_reduce::corner_roots(s, c, d2, d, m, mc)?;
    let (f, rd3) = rf_rd3_roots(u, d, sm, T::RD_TAIL_Q);
    let h = mc * c * f + m * mc * (c * c * c) * rd3;
    let e = e_m_mc(m, mc);
    if h * T::c(8.0) <= e {
        Some((e, h))
    } else {
        None
    }
}

/// E(r|m) for the reduced amplitude (sin r, cos r ≥ 0).
#[inline(always)]
pub(crate) fn einc_red<T: Real>(s: T, c: T, m: T, mc: T) -> T {
    if tiny_r(s * s, m) {
        // E(r) = s R_F − (m/3) s³ R_D = s (1 + m_c s²/6 + O(s⁴ (1 + |m|)²)) (see `tiny_r`)
        return s + s * (s * s * mc * T::c(1.0 / 6.0));
    }
    let c2 = c * c;
    let d2 = delta2(s, c, m, mc);
    let s3 = s * s * s;
    let d = d2.sqrt();
    if m > T::ZERO && mc > T::ZERO {
        // fast path: one duplication loop for R_F and R_D, first step in closed form
        if c + d >= w_min::<T>() {
            let (f, rd3) = rf_rd3_legendre(c, d);
            return mc * s * f + m * mc * s3 * rd3 + m * s * c / d;
        }
    } else if m < T::ZERO && roots_ok(c, d, T::ONE) {
        // m < 0: the same loop from the roots c, Δ, 1 (Δ > 1), R_D's distinguished argument 1
        // (homogeneity: the imaginary-modulus transformation DLMF 19.7.5 without rounding
        // c/Δ, 1/Δ); E = s (R_F + t R_D(c², Δ², 1)/3) with t = |m| s² = Δ² − 1 (the same
        // rounded t as in Δ², one rounding fewer than via s³), both terms ≥ 0
        let (f, rd3) = rf_rd3_roots_unit(c, d, T::RD_TAIL_Q);
        let t = -m * (s * s);
        return s * (f + t * rd3);
    }
    if m <= T::ZERO {
        s * rf(c2, d2, T::ONE) - m / T::THREE * s3 * rd(c2, d2, T::ONE)
    } else if mc == T::ZERO {
        s
    } else {
        mc * s * rf(c2, d2, T::ONE)
            + m * mc / T::THREE * s3 * rd(c2, T::ONE, d2)
            + m * s * c / d2.sqrt()
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::legendre_reduce::tiny_checks;

    /// The opposite-sign branch against the reflection E(kπ − ψ) = 2kE − E(ψ) on the direct
    /// path, for m < 0, 0, > 0 and → 1, and negation symmetry.
    #[test]
    fn opposite_sign_reduction_branch() {
        for &m in &[-50.0f64, -0.3, 0.0, 0.4, 0.9, 1.0 - 1e-9] {
            let e = crate::ellip_e(m).unwrap();
            for i in 1..40 {
                let psi = core::f64::consts::FRAC_PI_2 * i as f64 / 40.0;
                for kk in 1..4 {
                    let phi = kk as f64 * core::f64::consts::PI - psi;
                    let v = ellip_einc(phi, m).unwrap();
                    let want = 2.0 * kk as f64 * e - ellip_einc(psi, m).unwrap();
                    assert!(
                        (v - want).abs() <= 8e-16 * want.abs(),
                        "E({phi}|{m}) = {v}, want {want}"
                    );
                    assert_eq!(ellip_einc(-phi, m).unwrap(), -v);
                }
            }
        }
    }

    /// The first-order form for |m| ≤ `T::FE_TINY_M` against the Carlson path.
    #[test]
    fn tiny_m_form_matches_carlson_path() {
        tiny_checks::tiny_m::<f64>("E", einc_m_mc, einc_general);
        tiny_checks::tiny_m::<f32>("E", einc_m_mc, einc_general);
    }

    /// The two-term tiny-r form against the Carlson forms at and below its threshold.
    #[test]
    fn tiny_r_form_matches_carlson() {
        fn carlson<T: Real>(s: T, c: T, m: T, mc: T) -> T {
            let d2 = delta2(s, c, m, mc);
            s * rf(c * c, d2, T::ONE) - m / T::THREE * s * s * s * rd(c * c, d2, T::ONE)
        }
        tiny_checks::tiny_r::<f64>(einc_red, carlson);
        tiny_checks::tiny_r::<f32>(einc_red, carlson);
    }

    /// The complementary-amplitude form near m = 1, φ = π/2 (`corner`) against the direct
    /// form on both sides of its seams (the spread test and G ≤ K/8), within 3 ulps, and its
    /// use confirmed at some of the points.
    #[test]
    fn corner_form_matches_direct() {
        tiny_checks::corner_matches_direct("E", einc_red, einc_general, |s, c, m, mc| {
            corner(s, c, m, mc).is_some()
        });
    }
}
