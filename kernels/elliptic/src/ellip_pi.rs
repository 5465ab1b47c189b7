//! Complete elliptic integral of the third kind Π(n|m) (DLMF 19.2.8), via
//! Π = K + (n/3) R_J(0, m_c, 1, 1 − n) (DLMF 19.25.2) and cancellation-free rewrites.
use crate::carlson_rj::{rj, rj_mul_s3};
use crate::ellip_k::k_mc;
use crate::{Error, Result};
use elastica_real::Real;

/// Complete elliptic integral of the third kind
/// Π(n|m) = ∫₀^{π/2} dθ / ((1 − n sin²θ) √(1 − m sin²θ)); Cauchy principal value for n > 1.
///
/// Domain: finite n, m ≤ 1 (for m > 1 the value is complex). Π(0|m) = K(m), Π(m|m) = E(m)/m_c
/// (the diagonal), Π(n|0) = π/(2√(1−n)) for n < 1 and 0 for n > 1; Π(n|1) = +∞ (n < 1),
/// −∞ (n > 1). The pole n = 1 (the integrand's double pole at π/2) is +∞, returned as a value
/// (the C library's convention, like log(0) = −∞). Near n = 1 or m = 1 use [`ellip_pi_c`].
///
/// Method (one R_J, no cancellation):
/// - n < 1 (except below): Π = K + (n/3) R_J(0, m_c, 1, n_c) (DLMF 19.25.2);
/// - n < −1/2: Π = K/(1−n) − n m_c/(3(1−n)²) R_J(0, m_c, 1, m_c/(1−n)), the
///   complete case of the N = (m−n)/(1−n) transformation (DLMF 19.7.10 / Byrd & Friedman
///   117.02), both terms positive for every m (the direct form cancels like √|n| as n → −∞);
/// - |n|, |m| up to the largest finite values: products formed from quotients, and the
///   coefficient·R_J product through exact power-of-4 scaling (R_J alone may underflow);
/// - n > 1: Π(n|m) = K − Π(m/n|m) (DLMF 19.6.5) = −(ν/3) R_J(0, m_c, 1, 1 − ν), ν = m/n.
///
/// Accuracy: the `ellip_pi` and `ellip_pi_c` rows of `docs/accuracy.md` (host-tests
/// `elliptic_complete`, `elliptic_extremes`; budget 4 ulp, principal values 32).
///
/// Errors: [`Error::NotFinite`] for NaN or infinite n or m; [`Error::Domain`] for m > 1.
///
/// ```
/// use elastica_elliptic::{ellip_pi, ellip_e};
/// assert!((ellip_pi(0.3f64, 0.5).unwrap() - 2.2503768219439467).abs() < 1e-14);
/// // diagonal: Π(m|m) = E(m)/(1−m)
/// let e = ellip_e(0.7f64).unwrap();
/// assert!((ellip_pi(0.7f64, 0.7).unwrap() - e / 0.3).abs() < 1e-14);
/// assert_eq!(ellip_pi(1.0f64, 0.5), Ok(f64::INFINITY));
/// ```
pub fn ellip_pi<T: Real>(n: T, m: T) -> Result<T> {
    if !(n.is_finite() && m.is_finite()) {
        return Err(Error::NotFinite);
    }
    if m > T::ONE {
        return Err(Error::Domain);
    }
    Ok(pi_c(n, T::ONE - n, m, T::ONE - m))
}

/// Π(n|m) from n with n_c = 1 − n and m_c = 1 − m given directly (exact near n = 1, m = 1).
///
/// Domain: finite n, n_c, m_c ≥ 0; n + n_c = 1 (n_c is used
/// wherever 1 − n would cancel). n_c = 0 is the pole +∞.
///
/// Errors: [`Error::NotFinite`] for NaN or infinite input; [`Error::Domain`] for m_c < 0 or
/// for a pair that is not complementary, |n + n_c − 1| > 8ε max(1, |n|, |n_c|) (n and n_c
/// from independent roundings pass; a pair that mixes two characteristics does not).
///
/// Accuracy: the `ellip_pi_c` rows of `docs/accuracy.md` (host-tests `elliptic_complete`;
/// budgets as [`ellip_pi`]).
///
/// ```
/// use elastica_elliptic::ellip_pi_c;
/// assert!(ellip_pi_c(2.0f64, 0.5, 0.5).is_err()); // 2 + 0.5 ≠ 1
/// // n = 1 − 1e-20: Π ≈ … grows like 1/√n_c
/// let p = ellip_pi_c(1.0f64, 1e-20, 0.5).unwrap();
/// assert!(p > 1e10 && p.is_finite());
/// ```
pub fn ellip_pi_c<T: Real>(n: T, nc: T, mc: T) -> Result<T> {
    if !(n.is_finite() && nc.is_finite() && mc.is_finite()) {
        return Err(Error::NotFinite);
    }
    if mc < T::ZERO || !complementary(n, nc) {
        return Err(Error::Domain);
    }
    Ok(pi_c(n, nc, T::ONE - mc, mc))
}

/// Whether n_c is 1 − n to within the rounding of independently computed inputs:
/// |n + n_c − 1| ≤ 8ε max(1, |n|, |n_c|), with n + n_c as an exact double word. A pair
/// further apart has no meaning (the kernels use n_c where 1 − n would cancel and n
/// elsewhere, so an inconsistent pair could mix two different characteristics).
#[inline]
pub(crate) fn complementary<T: Real>(n: T, nc: T) -> bool {
    let (h, l) = n.two_sum(nc);
    let off = (h - T::ONE) + l;
    let scale = T::ONE.max(n.abs()).max(nc.abs());
    off.abs() <= T::c(8.0) * T::EPS * scale
}

/// Complete Π with all four of n, n_c, m, m_c (no validation; n_c = 0 gives +∞).
#[inline]
pub(crate) fn pi_c<T: Real>(n: T, nc: T, m: T, mc: T) -> T {
    if nc == T::ZERO {
        // n = 1: ∫ dθ/(cos²θ Δ) has a double pole at π/2: +∞, a value
        return T::infinity();
    }
    if mc == T::ZERO {
        return if nc > T::ZERO {
            T::infinity()
        } else {
            T::neg_infinity()
        };
    }
    if nc < T::ZERO {
        // n > 1: −(ν/3) R_J(0, m_c, 1, 1 − ν), 1 − ν = (n − m)/n = (m_c − n_c)/n
        if m == T::ZERO {
            return T::ZERO;
        }
        let nu = m / n;
        // (m_c − n_c)/n = n/n − m/n; as two quotients where m_c − n_c would overflow
        let d = mc - nc;
        let q = if d.is_finite() {
            d / n
        } else {
            mc / n - nc / n
        };
        return rj_mul_s3(-nu / T::THREE, T::ONE, T::ZERO, mc, T::ONE, q);
    }
    if n < -T::HALF {
        // N-transformation, complete case (DLMF 19.7.10 at φ = π/2, all terms positive for
        // any m); the factor −n m_c/(1−n)² as (−n/(1−n))(m_c/(1−n)), no product overflows
        let omn = nc; // 1 − n > 0
        let big_nc = mc / omn;
        let rn = -n / omn;
        let (y, z) = if mc < T::ONE {
            (mc, T::ONE)
        } else {
            (T::ONE, mc)
        };
        if n < m && big_nc * T::c(8.0) < y {
            return pi_ntrans_pivot(n, m, mc, omn, rn, big_nc, y, z);
        }
        return k_mc(mc) / omn
            + rj_mul_s3(
                (-n / omn) * big_nc / T::THREE,
                T::ONE,
                T::ZERO,
                mc,
                T::ONE,
                big_nc,
            );
    }
    if n == T::ZERO {
        return k_mc(mc);
    }
    if nc <= T::HALF {
        if let Some(v) = pi_near1(nc, mc) {
            return v;
        }
    }
    k_mc(mc) + rj_mul_s3(n / T::THREE, T::ONE, T::ZERO, mc, T::ONE, nc)
}

/// Π = K + (n/3) R_J(0, m_c, 1, n_c) for 1/2 ≤ n < 1 with n = 1 − n_c taken from n_c (exact
/// there; a caller's n rounded from 1 − n_c is not used): (n/3) R_J = R_J/3 − n_c R_J/3 with
/// R_J/3 rounded once and its rounding error carried to the final sum, so that the R_J term,
/// which dominates as n_c → 0, is rounded once beyond R_J itself (`n/3` and the product
/// `(n/3) R_J` would be two more roundings of weight 1). `None` where R_J is not in the range
/// of a plain product (then [`rj_mul_s3`] scales it).
#[inline]
fn pi_near1<T: Real>(nc: T, mc: T) -> Option<T> {
    let r = rj(T::ZERO, mc, T::ONE, nc);
    let lim = T::MIN_POSITIVE * T::c(2.305843009213694e18); // 2^61 above the smallest normal
    if !(r.is_finite() && r >= lim) {
        return None;
    }
    let q = r / T::THREE;
    let (p, pe) = q.two_prod(T::THREE);
    let e = ((r - p) - pe) / T::THREE;
    Some(q + ((e - q * nc) + k_mc(mc)))
}

/// Π(n|m) for n < min(m, −1/2) with p = m_c/(1−n) < min(m_c, 1)/8: the N-transformed
/// K/(1−n) + (−n/(1−n))(p/3) R_J(0, m_c, 1, p) with R_J(0, y, z, p) itself transformed about
/// its largest argument z = max(m_c, 1) (DLMF 19.20.14 with x = 0, p' = z(y − p)/(z − p)):
/// (z − p) R_J(0, y, z, p) = (p' − z) R_J(0, y, z, p') − 3K + 3π√z/(2√(p p')).
/// The last part becomes the closed-form (π/2)√(−n/((1−n)(m−n))) (the classical term of the
/// complete N-transformation), which carries all but O(√(p/y)) of Π; K enters as
/// K (z − m_c)/((1−n)(z − p)) (the two K parts cancel exactly when m ≤ 0), and the rest is
/// a small negative R_J correction. R_J with p ≪ y, z converges slowly under duplication and
/// collects the roundings of its many steps; in this form they enter only the small
/// correction.
#[inline]
#[allow(clippy::too_many_arguments)]
fn pi_ntrans_pivot<T: Real>(n: T, m: T, mc: T, omn: T, rn: T, p: T, y: T, z: T) -> T {
    let zp = z - p;
    let pp = z * ((y - p) / zp);
    let kpart = (k_mc(mc) / omn) * ((z - mc) / zp);
    let corr = rj_mul_s3(
        -(rn * p / T::THREE) * (z / zp) * ((z - y) / zp),
        T::ONE,
        T::ZERO,
        y,
        z,
        pp,
    );
    let g = T::FRAC_PI_2 * (rn.sqrt() / (m - n).sqrt());
    g + (kpart + corr)
}
