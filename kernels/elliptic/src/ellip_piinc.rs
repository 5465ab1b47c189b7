//! Incomplete elliptic integral of the third kind Π(n; φ|m) (DLMF 19.2.7), in Carlson form
//! (DLMF 19.25.14) with cancellation-free rewrites for n < 0 and the principal value for
//! n sin²φ > 1.
use crate::carlson_rc::rc;
use crate::carlson_rj::rj_mul_s3;
use crate::ellip_f::f_red_d2;
use crate::ellip_pi::pi_c;
use crate::legendre_reduce::{big_m_args, delta2, reduce, reduce_dw, tiny_r};
use crate::legendre_rfrj::{fused_ok, rf_rj_legendre};
use crate::{Error, Result};
use elastica_real::{sin_cos_half_pi, Dd, Real};

/// Incomplete elliptic integral of the third kind
/// Π(n; φ|m) = ∫₀^φ dθ / ((1 − n sin²θ) √(1 − m sin²θ)); Cauchy principal value where
/// n sin²θ = 1 is crossed (n > 1).
///
/// Domain: every finite φ and n with m ≤ 1; for m > 1, |φ| ≤ arcsin(1/√m) (m sin²φ ≤ 1), outside
/// it [`Error::Domain`]. Π(0; φ|m) = F(φ|m), Π(n; −φ|m) = −Π(n; φ|m),
/// Π(n; φ + kπ|m) = Π(n; φ|m) + 2kΠ(n|m). The poles are values (the C library's convention,
/// like log(0) = −∞): ±∞ (sign of φ) at n sin²φ = 1 exactly, and for n = 1 with |φ| > π/2 (the
/// integrand's double pole at π/2, no principal value).
///
/// Range: beyond the first half-period the 2kΠ(n|m) term is formed as a product, so where the
/// principal value Π(n|m) (of order |n|^(−3/2) for |n| ≫ 1) is subnormal, its absolute
/// rounding (2^-149 in `f32`, reached near |n| ≈ 2^84) is multiplied by 2|k|.
///
/// Method: reduce φ = kπ + r (two-term π; libm's exact reduction for |k| ≥ 2^(p−2));
/// s = sin r, c = cos r, Δ² = 1 − m s² formed
/// without cancellation (for m > 1 from a double-double sin²φ: the reciprocal-modulus
/// transformation DLMF 19.7.4, Π(n; φ|m) = Π(n/m; β|1/m)/√m, leaves the Carlson form
/// unchanged, so k = √m is never formed), and
/// - default: Π = s R_F(c², Δ², 1) + (n/3) s³ R_J(c², Δ², 1, p) with p = n_c + n c² (0 ≤ n ≤ 1),
///   1 + |n| s² (−1/2 ≤ n < 0), and for n > 1 (n s² < 1) p = 1 − n s² from the smaller of
///   s and c with an exact double-word square and one FMA (DLMF 19.25.14);
/// - n < −1/2: the N = (m−n)/(1−n) transformation (DLMF 19.7.10), written as
///   Π = F/(1−n) − n m_c/(3(1−n)²) s³ R_J(c², Δ², 1, (Δ² − n c²)/(1−n)) + g atan(g (m−n) s c/Δ),
///   g = √(−n/((m−n)(1−n))) (atanh for m < n) (the default form cancels like √|n|);
/// - n sin²r > 1 (principal value): Π = s R_C(c²Δ², (1 − n s²)(1 − ν s²)) −
///   (ν/3) s³ R_J(c², Δ², 1, 1 − ν s²) with ν = m/n (DLMF 19.7.9 in Carlson form).
///
/// In the default and N-transformed forms, R_F and R_J of the same Legendre triple come from
/// one duplication loop (`legendre_rfrj`): its first step in closed form from the roots
/// c, Δ, 1 (DLMF 19.26.18, as F's fast path), R_J's term of that step with √p and Δ as double
/// words, then the general R_J kernel's steps with R_F riding along, until both series
/// tolerances hold. Where its range does not hold (a tiny s with s³ near underflow, roots
/// beyond [2^-24, 2^24], p below ε² or above 16 max(1, Δ²)), and for the principal value,
/// the R_F term is F's fast path (`ellip_f`) and R_J the general kernel, whose
/// coefficient·s³·R_J products go through exact power-of-4 scaling, so |n|, |m| up to the
/// largest finite values stay finite.
///
/// Accuracy: the `ellip_piinc` and `ellip_piinc_c` rows of `docs/accuracy.md` (host-tests
/// `elliptic_legendre`, `elliptic_extremes`; budget 8 ulp for n < 1, 32 for principal values,
/// which next to a zero of Π are limited by the cancellation of their two terms: the
/// `SHORTFALL` entries there).
///
/// Errors: [`Error::NotFinite`] for NaN or infinite input; [`Error::Domain`] for m > 1 with
/// m sin²φ > 1 or |φ| > π/2.
///
/// ```
/// use elastica_elliptic::ellip_piinc;
/// let p = ellip_piinc(0.3f64, 1.0, 0.5).unwrap();
/// assert!((p - 1.1923254369345582).abs() < 1e-14);
/// // n = 0 is F
/// let f = elastica_elliptic::ellip_f(1.0f64, 0.5).unwrap();
/// assert_eq!(ellip_piinc(0.0f64, 1.0, 0.5).unwrap(), f);
/// // m > 1 inside m sin²φ ≤ 1
/// assert!((ellip_piinc(0.3f64, 0.5, 2.0).unwrap() - 0.5661618749997827).abs() < 1e-15);
/// // the pole n = 1 beyond π/2
/// assert_eq!(ellip_piinc(1.0f64, 2.0, 0.5), Ok(f64::INFINITY));
/// ```
pub fn ellip_piinc<T: Real>(n: T, phi: T, m: T) -> Result<T> {
    if !(n.is_finite() && phi.is_finite() && m.is_finite()) {
        return Err(Error::NotFinite);
    }
    // m_c = 1 − m as an exact double word (its low part matters only for m > 1)
    let (h, l) = m.two_sum(-T::ONE);
    piinc_c(n, T::ONE - n, phi, m, Dd { hi: -h, lo: -l })
}

/// Π(n; φ|m) with n_c = 1 − n and m_c = 1 − m given directly (exact near n = 1 and m = 1;
/// m_c < 0 is m > 1, with the domain cos²φ + m_c sin²φ ≥ 0). The caller guarantees
/// n + n_c = 1. Method as [`ellip_piinc`].
///
/// Errors: [`Error::NotFinite`] for NaN or infinite input; [`Error::Domain`] outside the real
/// domain of m_c < 0, or for n, n_c that are not complementary (as in
/// [`crate::ellip_pi_c`]).
///
/// Accuracy: as [`ellip_piinc`] (`ellip_piinc` rows of `docs/accuracy.md`), without the
/// roundings of 1 − n and 1 − m.
///
/// ```
/// use elastica_elliptic::ellip_piinc_c;
/// assert!(ellip_piinc_c(2.0f64, 0.5, 1.0, 0.5).is_err()); // 2 + 0.5 ≠ 1
/// let a = ellip_piinc_c(0.3f64, 0.7, 1.0, 0.5).unwrap();
/// assert!((a - 1.1923254369345582).abs() < 1e-14);
/// ```
pub fn ellip_piinc_c<T: Real>(n: T, nc: T, phi: T, mc: T) -> Result<T> {
    if !(n.is_finite() && nc.is_finite() && phi.is_finite() && mc.is_finite()) {
        return Err(Error::NotFinite);
    }
    if !crate::ellip_pi::complementary(n, nc) {
        return Err(Error::Domain);
    }
    piinc_c(n, nc, phi, T::ONE - mc, Dd::new(mc))
}

/// Π(n; φ|m) with m_c = mcd.hi + mcd.lo (the low part matters only for m > 1).
#[inline]
fn piinc_c<T: Real>(n: T, nc: T, phi: T, m: T, mcd: Dd<T>) -> Result<T> {
    // Π(n; ±0|m) = ±0 for every n and m (an empty interval): the transformations below form
    // quotients of n and m that overflow for |n|, |m| near the largest finite values, where
    // 0·∞ gave NaN (f32 Π(−2.6e38; −0 | 2.6e38))
    if phi == T::ZERO {
        return Ok(phi);
    }
    let mc = mcd.hi;
    // n > 1: sin r, cos r as double words (1 − n sin²φ cancels near the pole)
    let (k, s, sl, c, cl) = if nc < T::ZERO {
        let r = reduce_dw(phi);
        (r.k, r.s.hi, r.s.lo, r.c.hi, r.c.lo)
    } else {
        // |φ| ≤ π/2 with cos φ ≥ 0 is `reduce`'s own first case, taken here without the call
        let direct = if phi.abs() <= T::FRAC_PI_2 {
            let (s, c) = sin_cos_half_pi(phi);
            if c >= T::ZERO {
                Some((s, c))
            } else {
                None
            }
        } else {
            None
        };
        match direct {
            Some((s, c)) => (T::ZERO, s, T::ZERO, c, T::ZERO),
            None => {
                let r = reduce(phi);
                (r.k, r.s, T::ZERO, r.c, T::ZERO)
            }
        }
    };
    if mc < T::ZERO {
        // m > 1: the reciprocal-modulus domain |φ| ≤ arcsin(1/√m) (DLMF 19.7.4: the Carlson
        // form is unchanged, Δ² = 1 − m s² ≤ c² comes accurately from `delta2_big_m`)
        let (_, _, d2) = big_m_args(phi, mcd).ok_or(Error::Domain)?;
        return Ok(piinc_red(s, sl, c, cl, d2, n, nc, m, mc));
    }
    let pr = piinc_red(s, sl, c, cl, delta2(s, c, m, mc), n, nc, m, mc);
    if k == T::ZERO {
        return Ok(pr);
    }
    if nc == T::ZERO {
        // n = 1, |φ| > π/2: ∫ dθ/(cos²θ Δ) passes the double pole at π/2: +∞ (a value)
        return Ok(T::infinity().copysign(phi));
    }
    if mc == T::ZERO {
        // m = 1, |φ| > π/2: the integrand is 1/((1 − n sin²θ)|cos θ|) ~ 1/((1 − n)|cos θ|) at
        // π/2 (K(1) = ∞): ±∞ with the sign of (1 − n)φ, a value. The sum below would form
        // 2kΠ(n|1) + Π(n; r|1) = ∞ − ∞ (NaN) where the reduced r is near ∓π/2 (fuzz finding
        // f64 Π(1.000122; −5.06e14 | 1))
        let inf = T::infinity().copysign(phi);
        return Ok(if nc > T::ZERO { inf } else { -inf });
    }
    Ok(T::TWO * k * pi_c(n, nc, m, mc) + pr)
}

/// Π(n; r|m) for the reduced amplitude (sin r, cos r ≥ 0, with the low parts sl, cl of
/// their double words where known, else 0), no validation.
#[inline]
#[allow(clippy::too_many_arguments)]
pub(crate) fn piinc_red<T: Real>(s: T, sl: T, c: T, cl: T, d2: T, n: T, nc: T, m: T, mc: T) -> T {
    let c2 = c * c;
    if n == T::ZERO {
        return f_red_d2(s, c, d2, m);
    }
    let s2 = s * s;
    let p = if nc < T::ZERO {
        // n > 1
        let p = one_minus_n_s2(n, nc, s, sl, c, cl);
        if p == T::ZERO {
            return T::infinity().copysign(s);
        }
        if p < T::ZERO {
            // principal value, DLMF 19.7.9 in Carlson form
            let nu = m / n;
            let q = if m >= T::ZERO {
                (n - m * s2) / n
            } else {
                T::ONE - nu * s2
            };
            let x = c2 * d2;
            let y = p * q;
            let rct = if y.is_finite() && -y >= T::MIN_POSITIVE && x >= T::MIN_POSITIVE {
                rc(x, y)
            } else {
                // |n|, |m| near overflow: R_C(U², −V²) = asinh(U/V)/√(U² + V²) with
                // U = c Δ, V = √(−p) √q (DLMF 19.2.20 with 19.2.19), no squares formed
                rc_neg_sq(c * d2.sqrt(), (-p).sqrt() * q.sqrt())
            };
            return s * rct - rj_mul_s3(nu / T::THREE, s, c2, d2, T::ONE, q);
        }
        p
    } else if n < -T::HALF {
        return piinc_ntrans(s, c, c2, d2, n, nc, m, mc);
    } else if n >= T::ZERO {
        nc + n * c2
    } else {
        T::ONE - n * s2
    };
    if let Some((f, s3, j)) = f_and_rj(s, c, d2, m, p) {
        return f + (n / T::THREE) * s3 * j;
    }
    // the R_F part by F's fast path (closed-form first duplication step from the roots)
    f_red_d2(s, c, d2, m) + rj_mul_s3(n / T::THREE, s, c2, d2, T::ONE, p)
}

/// (F(r|m) = s R_F(c², Δ², 1), s³, R_J(c², Δ², 1, p)) from one duplication loop
/// (`legendre_rfrj`), where its range holds, s is not in F's two-term range (`tiny_r`) and
/// s³ is normal with the margin of `rj_mul_s3` (R_J is within [ε, ε^(−1)] there, so the
/// coefficient·s³·R_J products of the callers are plain); `None` elsewhere (the general
/// kernels with their scaled products).
#[inline(always)]
fn f_and_rj<T: Real>(s: T, c: T, d2: T, m: T, p: T) -> Option<(T, T, T)> {
    let s2 = s * s;
    let s3 = s * s2;
    if tiny_r(s2, m) || s3.abs() < T::MIN_POSITIVE * T::RJ_MUL_MARGIN || !fused_ok(c, d2.sqrt(), p)
    {
        return None;
    }
    let (f, j) = rf_rj_legendre(c, d2, p);
    Some((s * f, s3, j))
}

/// 1 − n sin²φ for n > 1 from the smaller of sin φ and cos φ, with the square as an exact
/// double word (`two_prod`) and one fused multiply-add: n_c + n cos²φ where cos φ < |sin φ|
/// (the rounding of cos then enters with the weight n cos²φ ≈ n − 1 instead of n sin²φ ≈ 1,
/// a gain near n = 1), else 1 − n sin²φ. No rounding of the square cancels near the pole,
/// and with the double-word sin, cos of [`reduce_dw`] (low parts sl, cl) neither does the
/// rounding of sin φ itself (n_c = 1 − n is exact where the cos form is taken: n ≤ 2 there
/// near the pole).
#[inline]
fn one_minus_n_s2<T: Real>(n: T, nc: T, s: T, sl: T, c: T, cl: T) -> T {
    // the low-word terms as n·l + (n·x)·(2 x_l): 2 x x_l alone underflows where x is tiny
    // (f32 Π(2^90; 2^-45 | m): x x_l = 9e-56 flushed, 1 − n sin²φ = 2.7e-28 came out 0 and the
    // value +∞)
    if c < s.abs() {
        let (h, l) = c.two_prod(c);
        n.mul_add(h, nc) + (n * l + (n * c) * (T::TWO * cl))
    } else {
        let (h, l) = s.two_prod(s);
        (-n).mul_add(h, T::ONE) - (n * l + (n * s) * (T::TWO * sl))
    }
}

/// Π(n; r|m) for n < −1/2 by the N = (m − n)/(1 − n) transformation (DLMF 19.7.10 / Byrd &
/// Friedman 117.02) in Carlson form, every term ≥ 0 (the default form cancels like √|n|):
/// Π = F/(1−n) + (−n/(1−n))(m_c/(1−n))/3 · s³ R_J(c², Δ², 1, (Δ² − n c²)/(1−n)) + T₃, with
/// T₃ = (−n/(1−n)) X · atan(w)/w for m > n (w² = (−n/(1−n))(m−n) X², X = s c/Δ) and
/// atanh(w)/w for m < n (w² = (−n/(1−n))(n−m) X², where 1 − w² = p(1 + ((n−m)/(1−n)) s²)/Δ²
/// with p = 1 − n s², formed without cancellation); 1 at m = n. Every product is formed from
/// quotients by 1 − n, so |n| and |m| up to the largest finite values stay finite.
#[inline]
#[allow(clippy::too_many_arguments)]
fn piinc_ntrans<T: Real>(s: T, c: T, c2: T, d2: T, n: T, nc: T, m: T, mc: T) -> T {
    let omn = nc; // 1 − n > 3/2
    let rn = -n / omn; // ∈ (1/3, 1)
    let big_nc = mc / omn;
    let pp = d2 / omn + rn * c2;
    let (f, t2) = match f_and_rj(s, c, d2, m, pp) {
        Some((f, s3, j)) => (f, (rn * big_nc / T::THREE) * s3 * j),
        None => (
            f_red_d2(s, c, d2, m),
            rj_mul_s3(rn * big_nc / T::THREE, s, c2, d2, T::ONE, pp),
        ),
    };
    let x = s * c / d2.sqrt();
    let mmn = m - n;
    let kw = (rn * mmn.abs()).sqrt();
    let w = kw * x.abs();
    if !w.is_finite() && mmn > T::ZERO {
        // Δ → 0 (m > 1 at m sin²φ = 1, where Δ² may round to 0) or w beyond the range: X·atan(w)/w
        // = sgn(X) atan(w)/√((−n/(1−n))(m−n)) with atan(∞) = π/2; X·0 gave NaN (f32
        // Π(−2; −1.14e-13 | 7.7e25))
        return f / omn + t2 + rn * (T::FRAC_PI_2 / kw).copysign(x);
    }
    let ratio = if w == T::ZERO {
        T::ONE
    } else if mmn > T::ZERO {
        w.atan() / w
    } else if w < T::HALF {
        w.atanh() / w
    } else {
        // atanh(w) = ½ ln1p(2w(1+w)/(1 − w²)), 1 − w² = (p/Δ²)(1 + ((n−m)/(1−n)) s²)
        let p = T::ONE - n * (s * s);
        let omw2 = (p / d2) * (T::ONE + (-mmn / omn) * (s * s));
        T::HALF * (T::TWO * w * (T::ONE + w) / omw2).ln_1p() / w
    };
    f / omn + t2 + rn * x * ratio
}

/// R_C(u², −v²) (principal value) = asinh(u/v)/√(u² + v²) for u ≥ 0, v > 0 (DLMF 19.2.20
/// with 19.2.19), without forming u² or v²; asinh(u/v) = ln 2 + ln u − ln v where u/v
/// overflows.
#[inline]
fn rc_neg_sq<T: Real>(u: T, v: T) -> T {
    let r = u / v;
    let a = if r.is_finite() {
        r.asinh()
    } else {
        T::LN_2 + u.ln() - v.ln()
    };
    a / u.hypot(v)
}
