//! Carlson's symmetric integral of the third kind R_J (DLMF 19.16.2), by duplication with the
//! series of DLMF 19.36.2 extended to degree 11 / 9 (`carlson_series`, `T::RJ_SERIES_DEGREE`);
//! Cauchy principal value for p < 0 by Carlson 1995 eq. 2.22 (DLMF 19.20.14).
use crate::carlson_common::{div_small_dw, lambda_dw, rsqrt3_mul1p};
use crate::carlson_common::{nz_min, range3, scale_exp, scale_exp_flush};
use crate::carlson_rc::{rc, rc1};
use crate::carlson_rd::series_j_t;
use crate::carlson_rf::rf;
use crate::{Error, Result};
use elastica_real::{Dd, Real};

/// Carlson's R_J(x, y, z, p) = (3/2) ∫₀^∞ dt / ((t+p) √((t+x)(t+y)(t+z))) (DLMF 19.16.2);
/// Cauchy principal value for p < 0.
///
/// Domain: x, y, z ≥ 0, p finite, all finite. Symmetric in x, y, z; R_J(λ·) = λ^(−3/2) R_J(·);
/// R_J(x, y, z, z) = R_D(x, y, z); R_J(x, x, x, x) = x^(−3/2). The poles are values (the C
/// library's convention, like log(0) = −∞): R_J(x, y, z, 0) = +∞ (the integrand ~ 1/(t √(xyz))
/// or stronger at t = 0), and with two zeros among x, y, z the integrand ~ 1/(p t) there:
/// +∞ for p > 0, −∞ for p < 0.
///
/// Method: exact power-of-4 scaling outside [2^-300, 2^300] (`f64`; [2^-56, 2^56] in `f32`),
/// the limiting forms where two of the four are below ε³ × the others (x, y ≪ z, p:
/// (3/p)(R_F − R_C(z, p)); s, p ≪ u, v: 3 R_C(s, p)/√(uv)) and, for spreads wider than any
/// scaling holds (beyond 2^1650 / 2^175), the limit of the group below the widest gap between
/// sorted neighbours (`rj_wide`). For p > 16 max(x, y, z) DLMF 19.21.12 with the pivot
/// c = max: (p − c) R_J(p) + (q − c) R_J(q) = 3 R_F − 3 R_C(ab/c, pq/c), q = c + (c−a)(c−b)/(p−c)
/// next to c (no cancellation: R_C ≈ π/(2√p)), which replaces the duplication's linear
/// p-phase (log₄(p/max) extra steps); beyond p > 2^60 max (`f64`; 2^28 in `f32`) the limit
/// (3/p)(R_F − π/(2√p)). Otherwise duplication on X_n = 4^n x_n with the DLMF 19.36.2 sum
/// 6 Σ 2^m R_C(1, 1 + e_m)/D_m, D = Π(√P + √X_i), e = Π(√P − √X_i)/D, 1 + e = 2√P(P + Λ)/D
/// (ratios: no overflow, no cancellation when p ≪ x, y, z), the first term with first-order
/// corrections of its roots' and sums' roundings, stopping at 4^-n Q max|A₀ − x| < A_n
/// (Q = `T::RJ_Q` = 22.7 / 5.9, series of degree `T::RJ_SERIES_DEGREE` = 11 / 9), the tail compensated where it carries most of
/// R_J. For p < 0 (sorted x ≤ y ≤ z, q = −p) Carlson's transformation (DLMF 19.20.14) with
/// p' = (z(x+y+q) − xy)/(z+q) > 0: (z+q) R_J(p) = (p'−z) R_J(p') − 3R_F + 3√(xyz/(xy+p'q))
/// R_C(xy+p'q, p'q), its terms formed from ratios where their products would leave the
/// exponent range. The duplication cap is `T::CARLSON_ITERS` (48 / 26).
///
/// Accuracy: the `carlson_rj` rows of `docs/accuracy.md` (host-tests `elliptic_carlson`,
/// `elliptic_extremes`, against MPFR quadrature; budget 4 ulp for p > 0, 32 for principal
/// values, which next to a zero of R_J are limited by the cancellation of DLMF 19.20.14's
/// terms, ≤ 1.2 ulp of their scale: the `SHORTFALL` entries there).
///
/// Errors: [`Error::NotFinite`] for NaN or infinite arguments; [`Error::Domain`] for a negative
/// x, y or z.
///
/// ```
/// use elastica_elliptic::carlson_rj;
/// assert!((carlson_rj(0.0f64, 1.0, 2.0, 3.0).unwrap() - 0.77688623778582).abs() < 1e-13);
/// assert!((carlson_rj(2.0f64, 3.0, 4.0, 5.0).unwrap() - 0.14297579667157).abs() < 1e-13);
/// // principal value
/// assert!((carlson_rj(2.0f64, 3.0, 4.0, -0.5).unwrap() - 0.24723819703052).abs() < 1e-13);
/// // poles
/// assert_eq!(carlson_rj(1.0f64, 2.0, 3.0, 0.0), Ok(f64::INFINITY));
/// assert_eq!(carlson_rj(0.0f64, 0.0, 3.0, -1.0), Ok(f64::NEG_INFINITY));
/// ```
pub fn carlson_rj<T: Real>(x: T, y: T, z: T, p: T) -> Result<T> {
    if !(x.is_finite() && y.is_finite() && z.is_finite() && p.is_finite()) {
        return Err(Error::NotFinite);
    }
    if x < T::ZERO || y < T::ZERO || z < T::ZERO {
        return Err(Error::Domain);
    }
    let zeros = (x == T::ZERO) as u8 + (y == T::ZERO) as u8 + (z == T::ZERO) as u8;
    if p == T::ZERO || zeros > 1 {
        // the integrand ~ 1/(p t) or 1/t² (or t^(-3/2)/p) at t = 0, of the sign of p: the
        // poles R_J(x, y, z, 0) = +∞ and, with two zeros among x, y, z, ±∞ (sign of p)
        return Ok(if p < T::ZERO {
            T::neg_infinity()
        } else {
            T::infinity()
        });
    }
    Ok(rj(x, y, z, p))
}

/// R_J without validation. Precondition: x, y, z ≥ 0 (at most one zero), p ≠ 0, all finite
/// (p = 0 gives +∞).
///
/// Method and accuracy as [`carlson_rj`] (its `docs/accuracy.md` rows; this is the same kernel
/// without the argument checks, `elastica_elliptic::raw::carlson_rj`).
///
/// ```
/// use elastica_elliptic::raw::carlson_rj;
/// assert_eq!(carlson_rj(2.0f64, 3.0, 4.0, 5.0), elastica_elliptic::carlson_rj(2.0f64, 3.0, 4.0, 5.0).unwrap());
/// ```
#[inline]
pub fn rj<T: Real>(x: T, y: T, z: T, p: T) -> T {
    if p > T::ZERO {
        rj_pos(x, y, z, p)
    } else if p < T::ZERO {
        rj_pv(x, y, z, p)
    } else {
        T::infinity()
    }
}

/// Principal value, Carlson 1995 eq. (2.22).
#[cold]
fn rj_pv<T: Real>(x: T, y: T, z: T, p: T) -> T {
    // the transformation forms products of two arguments: keep them in range by an exact
    // power-of-4 scaling (R_J is homogeneous of degree −3/2)
    let (lo, hi) = range3(x, y, z);
    let (l, h) = (nz_min(lo, -p), hi.max(-p));
    let j = scale_exp(l, h, 1, 2);
    if spread(l, h) > T::RJ_PV_WIDE_SPREAD {
        // no scaling holds every argument (it would flush the smallest to zero): the
        // transformation below is formed from ratios and stays finite unscaled, with R_F and
        // R_J(p' > 0) in their wide-spread forms. Only z + q must stay finite: where it
        // overflows, a scaling by 1/4 (exact unless an argument is subnormal, which then
        // loses at most two bits)
        if (hi - p).is_finite() {
            return rj_pv_best(x, y, z, p);
        }
        // a subnormal that the 1/4 flushes is kept at the smallest subnormal: a second zero
        // would be the pole R_J(0, 0, z, p) = −∞ (f32 R_J(3e-45, 0, 2.6e38, −2.5e38) came out
        // NaN), while the value is finite (its ln(1/x) growth; it underflows here anyway)
        let keep = |v: T| {
            let w = v.scalbn(-2);
            if v != T::ZERO && w == T::ZERO {
                T::MIN_POSITIVE * T::EPS
            } else {
                w
            }
        };
        let (x, y, z, p) = (keep(x), keep(y), keep(z), p.scalbn(-2));
        return rj_pv_best(x, y, z, p).scalbn(-3);
    }
    if j != 0 {
        let (xs, ys, zs, ps) = (
            x.scalbn(2 * j),
            y.scalbn(2 * j),
            z.scalbn(2 * j),
            p.scalbn(2 * j),
        );
        let v = rj_pv_best(xs, ys, zs, ps);
        // the scaling keeps the smallest argument normal; where the spread is too wide for
        // that and the cap at once (the scaling that may flush it differs), the scaled value
        // may leave the normal range instead (f32 R_J(2.8e-45, 6.4e19, 7.5e20, −0.032): 2.7e-41
        // after the scaling, 145 ulp): then the unscaled ratio forms, as beyond the wide spread
        if v.abs() < T::MIN_POSITIVE && j != scale_exp_flush(l, h, 1, 2) && (hi - p).is_finite() {
            return rj_pv_best(x, y, z, p);
        }
        return v.scalbn(3 * j);
    }
    rj_pv_best(x, y, z, p)
}

/// The principal value by DLMF 19.20.14 ([`rj_pv_core`]), or, where its terms cancel and one
/// duplication step is the more accurate, by that step ([`rj_pv_step`]).
#[inline]
fn rj_pv_best<T: Real>(x: T, y: T, z: T, p: T) -> T {
    let (v, scale) = rj_pv_core(x, y, z, p);
    // each of the transformation's terms carries a few ulps of its own size (R_J 4, R_F and
    // the R_C term 2, their weights 1–2): an error of about 4ε·scale
    if scale <= T::TWO * v.abs() {
        return v;
    }
    match rj_pv_step(x, y, z, p) {
        Some((d, err)) if err < T::c(4.0) * scale => d,
        _ => v,
    }
}

/// One duplication step (DLMF 19.26.9 with the R_C form of Carlson 1995 eq. 2.39–2.40), which
/// holds for the principal value: with λ = √x√y + √x√z + √y√z,
/// R_J(x, y, z, p) = 3 R_C(α, β) + ¼ R_J(x₁, y₁, z₁, p₁), α = s², s = p Σ√x + Π√x,
/// β = p(p + λ)², and the arguments t₁ = (t + λ)/4. Where p + λ > 0 the remaining R_J has
/// p₁ > 0, and the principal value's R_C term is 3 atanh(s/h)/h with h² = α − β = |d|²,
/// d = s + i√(−p)(p + λ) the product Π(√p + √x) at √p = i√(−p) (DLMF 19.2.20 and 19.2.19 with
/// the sign of s, checked against mpmath's principal values on both signs). Where s > 0 both
/// terms are ≥ 0 and do not cancel, unlike the transformation's, which cancel by 65 at
/// R_J(11603544, 31.33, 290.07, −93.75) = 2.86e−8; where s < 0 they cancel, which the
/// estimate counts.
///
/// s and w = λ − q (q = −p) cancel there too (s by 100, as Π√x ≈ qΣ√x), and the R_C term is
/// proportional to s where |s| ≪ h: both are formed in double word from the double-word
/// square roots (error ≈ 4u²(qΣ√x + Π√x), u²(λ + q)), then rounded. The error estimate, in
/// units of ε: 6 ulps of each term (R_J 4, the atanh term 3, the arguments' roundings), plus
/// the double-word residue of s with its weight ∂A/∂s = 3/h² − A s/h². `None` where
/// p + λ ≤ 0 or a term is not finite.
#[inline(never)]
#[cold]
fn rj_pv_step<T: Real>(x: T, y: T, z: T, p: T) -> Option<(T, T)> {
    let q = -p;
    let (dx, dy, dz) = (Dd::from_sqrt(x), Dd::from_sqrt(y), Dd::from_sqrt(z));
    let lam = lambda_dw(dx, dy, dz);
    let w = lam.add_t(-q).t();
    if w <= T::ZERO || w.is_nan() {
        return None;
    }
    let sig = dx.add(dy).add(dz);
    let pr = dx.mul(dy).mul(dz);
    let s = pr.sub_accurate(sig.mul_t(q)).t();
    let b = q.sqrt() * w;
    let h = s.hypot(b);
    if !(h > T::ZERO && h.is_finite()) {
        return None;
    }
    let cb = b / h;
    let a = (T::THREE * atanh_c(s.abs() / h, cb * cb) / h).copysign(s);
    let four = T::c(4.0);
    let lt = lam.t();
    let bb = rj_pos((x + lt) / four, (y + lt) / four, (z + lt) / four, w / four) / four;
    let v = a + bb;
    let ds = four * T::EPS * (q * sig.hi + pr.hi);
    let err = T::c(6.0) * (a.abs() + bb) + ds * (T::THREE / (h * h) + a * s / (h * h));
    if v.is_finite() && err.is_finite() {
        Some((v, err))
    } else {
        None
    }
}

/// DLMF 19.20.14: the value and the sum of its terms' magnitudes (both divided by z + q).
#[inline]
fn rj_pv_core<T: Real>(x: T, y: T, z: T, p: T) -> (T, T) {
    // sort x ≤ y ≤ z (z largest makes p' > 0 and, measured against MPFR, leaves no
    // cancellation between the terms unless the principal value itself is near a zero)
    let (x, y) = if x > y { (y, x) } else { (x, y) };
    let (y, z) = if y > z { (z, y) } else { (y, z) };
    let (x, y) = if x > y { (y, x) } else { (x, y) };
    let q = -p;
    let zq = z + q;
    // Every quantity below is formed from ratios of arguments and divided by z + q term by
    // term, never from products of two arguments: with arguments spanning 1e-300..1e300 the
    // products (xy, p'q, z·q) and the sum (z+q)·R_J leave the exponent range although the
    // result does not (this gave −∞, NaN and −0 before).
    let rzx = (z - x) / zq;
    // p' = (z(x+y+q) − xy)/(z+q) = (q + x)·z/(z+q) + y(z−x)/(z+q), all terms ≥ 0 (for
    // q < z; for q ≥ z, where z/(z+q) may underflow, p' = z − (z−x)(z−y)/(z+q) with the
    // subtracted part at most z/2)
    // the product form (one rounding fewer) wherever the products stay finite: an error in
    // p' enters with the weight of the terms, not of their sum
    let ppp = (z * q + z * x + y * (z - x)) / zq;
    let pp = if ppp.is_finite() && ppp >= T::MIN_POSITIVE {
        ppp
    } else if q < z {
        (q + x) * (z / zq) + y * rzx
    } else {
        z - rzx * (z - y)
    };
    // (p' − z)/(z + q) = −((z−x)/(z+q))·((z−y)/(z+q)) ∈ [−1, 0]
    let cv = -rzx * ((z - y) / zq);
    let rjp = if cv == T::ZERO {
        T::ZERO
    } else {
        rj_pos(x, y, z, pp)
    };
    // 3√(xyz/a) R_C(a, p'q)/(z + q) = 3 (√z/(z+q)) atanh(√(xy/a))/√a, a = xy + p'q
    let (gs, g, in_range) = pv_rc_term(x, y, pp, q);
    let f = rf_wide(x, y, z);
    // the sum first and one division (fewer roundings where the terms cancel), unless a
    // term overflows before the division
    let a = -((z - x) / zq) * (z - y);
    let (t1, t2) = (a * rjp, T::THREE * f);
    let t3 = T::THREE * gs * z.sqrt() * g;
    let num = (t1 - t2) + t3;
    if num.is_finite() && a.is_finite() && in_range {
        return (num / zq, (t1.abs() + t2 + t3.abs()) / zq);
    }
    let v = if cv == T::ZERO { T::ZERO } else { cv * rjp };
    let t2 = T::THREE * (f / zq);
    let t3 = if in_range {
        (gs * g) * (T::THREE * (z.sqrt() / zq))
    } else {
        // the ratio forms (products out of range): the weight √z/(z+q) folded in before the
        // divisions by √p'√q (which alone may overflow where the term does not)
        T::THREE * pv_rc_term_w(x, y, pp, q, z.sqrt() / zq)
    };
    ((v - t2) + t3, v.abs() + t2 + t3.abs())
}

/// w·√(xy/a) R_C(a, p'q) (see [`pv_rc_term`]) in its ratio forms, with the weight w applied
/// before the divisions, for arguments whose products leave the exponent range.
#[inline(never)]
#[cold]
fn pv_rc_term_w<T: Real>(x: T, y: T, pp: T, q: T, w: T) -> T {
    if x == T::ZERO || y == T::ZERO {
        return T::ZERO;
    }
    let (sp, sq) = (pp.sqrt(), q.sqrt());
    let (rx, ry) = (x.sqrt() / sp, y.sqrt() / sq);
    let uv = rx * ry;
    if uv > w_big::<T>() {
        let l = T::HALF * T::c(4.0).ln() + (rx.ln() + ry.ln());
        return ((l * w) / x.sqrt()) / y.sqrt();
    }
    let w1 = T::ONE + uv * uv;
    let r = w1.sqrt();
    ((atanh_c(uv / r, T::ONE / w1) * w) / sp) / (sq * r)
}

/// (f, g, in range) with f·g = √(xy/a) R_C(a, p'q) = atanh(s)/√a, a = xy + p'q, s = √(xy/a) (DLMF 19.2.19:
/// R_C(a, b) = atanh(√((a−b)/a))/√(a−b) for a > b), from the products where they stay in
/// range and from ratios of the arguments otherwise (no overflow, no underflow to 0).
#[inline]
fn pv_rc_term<T: Real>(x: T, y: T, pp: T, q: T) -> (T, T, bool) {
    if x == T::ZERO || y == T::ZERO {
        return (T::ONE, T::ZERO, true);
    }
    let xy = x * y;
    let b = pp * q;
    let a = xy + b;
    let c = b / a;
    if xy >= T::MIN_POSITIVE && b >= T::MIN_POSITIVE && c >= T::MIN_POSITIVE && a.is_finite() {
        return ((xy / a).sqrt(), rc(a, b), true);
    }
    let (sp, sq) = (pp.sqrt(), q.sqrt());
    let uv = (x.sqrt() / sp) * (y.sqrt() / sq);
    // w = (uv)² = xy/(p'q) beyond 2^60: atanh(s) = ½ ln(4(1+w)) and a = xy(1 + 1/w) to
    // within ε; w itself may overflow there
    if uv > w_big::<T>() {
        let l = T::HALF * T::c(4.0).ln() + ((x.sqrt() / sp).ln() + (y.sqrt() / sq).ln());
        return (T::ONE, l / (x.sqrt() * y.sqrt()), false);
    }
    let w1 = T::ONE + uv * uv;
    let r = w1.sqrt();
    (T::ONE, atanh_c(uv / r, T::ONE / w1) / (sp * sq * r), false)
}

/// atanh(s) for 0 ≤ s < 1 given also c = 1 − s² accurately: ½ ln1p(2s(1+s)/c) near 1
/// (no cancellation in 1 − s).
#[inline(always)]
fn atanh_c<T: Real>(s: T, c: T) -> T {
    if s < T::HALF {
        s.atanh()
    } else {
        let r = T::TWO * s * (T::ONE + s) / c;
        if r.is_finite() {
            T::HALF * r.ln_1p()
        } else {
            T::HALF * ((T::TWO * s * (T::ONE + s)).ln() - c.ln())
        }
    }
}

/// √w above which the large-w form of [`pv_rc_term`] applies: 2^30 (w > 2^60).
#[inline(always)]
fn w_big<T: Real>() -> T {
    T::c(1073741824.0)
}

/// R_J for p > 0, and the duplication count.
#[inline]
pub(crate) fn rj_pos<T: Real>(x: T, y: T, z: T, p: T) -> T {
    rj_pos_n(x, y, z, p).0
}

#[inline]
pub(crate) fn rj_pos_n<T: Real>(x: T, y: T, z: T, p: T) -> (T, u32) {
    let hi = x.max(y).max(z);
    if p > hi * T::RJ_P_BIG {
        // p ≫ x, y, z: duplication would converge only linearly (p_n/4 per step while the
        // others stay put). R_J = (3/p)(R_F(x,y,z) − π/(2√p)) (1 + O((x+y+z)/p)), and
        // (x+y+z)/p < 3·2^-60 (f64) / 3·2^-28 (f32) here, below ε/4.
        let (f, n) = crate::carlson_rf::rf_n(x, y, z);
        return (T::THREE * ((f - T::FRAC_PI_2 / p.sqrt()) / p), n);
    }
    if p > hi * p_far::<T>() {
        return (rj_big_p(x, y, z, p), 0);
    }
    rj_pos_near(x, y, z, p)
}

/// R_J (p > 0) for p ≤ [`p_far`] · max(x, y, z): the duplication, after the scaling or the
/// wide-spread limits where the arguments leave the unscaled window.
#[inline]
fn rj_pos_near<T: Real>(x: T, y: T, z: T, p: T) -> (T, u32) {
    let (lo, hi) = range3(x, y, z);
    let (l, h) = (nz_min(lo, p), hi.max(p));
    let outside = !(h <= T::CARLSON_HI_SAFE && l >= T::CARLSON_LO_SAFE);
    if outside && spread(l, h) > T::RJ_WIDE_SPREAD {
        return (rj_wide(x, y, z, p), 0);
    }
    rj_fit(x, y, z, p, scale_exp(l, h, 2, 3))
}

/// p/max(x, y, z) above which [`rj_big_p`] replaces the duplication, whose p-phase converges
/// only linearly (p_n/4 per step while the others stay put: log₄ of the ratio extra steps,
/// each adding the roundings of p's update with weight up to 1; 8 ulp at p/max = 1e13).
#[inline(always)]
fn p_far<T: Real>() -> T {
    T::c(16.0)
}

/// R_J(x, y, z, p) for p ≫ c = max(x, y, z) (a ≤ b ≤ c the sorted x, y, z) by DLMF 19.21.12
/// with the pivot c: (p − c) R_J(p) + (q − c) R_J(q) = 3 R_F(x, y, z) − 3 R_C(ab/c, pq/c),
/// (p − c)(q − c) = (a − c)(b − c), so q = c + (c − a)(c − b)/(p − c) ∈ [c, c + c²/(p − c)]
/// is next to c and R_J(q) needs no long p-phase. The terms do not cancel: R_C ≈ π/(2√p) is
/// √(c/p) of R_F, and (q − c) R_J(q) = O(c/p) of it.
#[cold]
#[inline(never)]
fn rj_big_p<T: Real>(x: T, y: T, z: T, p: T) -> T {
    let (a, b, c) = sort3(x, y, z);
    let pc = p - c;
    let dq = ((c - a) / pc) * (c - b);
    let q = c + dq;
    let f = crate::carlson_rf::rf(a, b, c);
    // p q/c overflows for p next to the largest finite value (q/c ≥ 1): R_C(x, y) =
    // R_C(x/4, y/4)/2 (DLMF 19.2.18, exact powers of 2; x/4 may lose a subnormal bit, where
    // R_C ≈ π/(2√y) does not depend on it)
    let pq = p * (q / c);
    let r = if pq.is_finite() {
        rc(a * (b / c), pq)
    } else {
        rc(a * (b / c) * T::c(0.25), (p * T::c(0.25)) * (q / c)) * T::HALF
    };
    let j = rj_pos_near(a, b, c, q).0;
    // subnormal arguments: dq may underflow to 0 while R_J(q) ~ c^(−3/2) overflows; the
    // product (of order c/p of the rest) is then dropped rather than made NaN by 0·∞, and R_J
    // itself overflows to +∞ with 3R_F/(p − c)
    let t = dq * j;
    let t = if t.is_nan() { T::ZERO } else { t };
    ((T::THREE * f - T::THREE * r) - t) / pc
}

/// R_J for p > 0 whose arguments fit the exponent range after the power-of-4 scaling `4^j`
/// (`j` from [`scale_exp`]; 0: no scaling).
#[inline]
fn rj_fit<T: Real>(x: T, y: T, z: T, p: T, j: i32) -> (T, u32) {
    if j == 0 {
        rj_core(x, y, z, p)
    } else if let Some(r) = rj_limit(x, y, z, p) {
        (r, 0)
    } else {
        let (r, n) = rj_core(
            x.scalbn(2 * j),
            y.scalbn(2 * j),
            z.scalbn(2 * j),
            p.scalbn(2 * j),
        );
        (r.scalbn(3 * j), n)
    }
}

/// Binary orders between the smallest nonzero value `lo` and the largest `hi`.
#[inline(always)]
fn spread<T: Real>(lo: T, hi: T) -> i32 {
    hi.frexp().1 - lo.frexp().1
}

/// x, y, z in ascending order.
#[inline(always)]
fn sort3<T: Real>(x: T, y: T, z: T) -> (T, T, T) {
    let (a, b) = if x > y { (y, x) } else { (x, y) };
    let (b, c) = if b > z { (z, b) } else { (b, z) };
    let (a, b) = if a > b { (b, a) } else { (a, b) };
    (a, b, c)
}

/// R_J (p > 0) for arguments spread wider than any scaling holds (`T::RJ_WIDE_SPREAD`: from
/// subnormal to near overflow). Sorted, the four values then have a gap of at least a third
/// of the spread (≥ 2^633 in `f64`, 2^73 in `f32`) between two neighbours; the group S below
/// it enters only through its limit, and each form below has a relative error of
/// O(√(max S / min of the rest)) or less, far below ε (checked against MPFR in
/// host-tests/tests/elliptic_extremes.rs). With a ≤ b ≤ c the sorted x, y, z (a zero always
/// counts to S):
/// - S = {a}: R_J(0, b, c, p);
/// - S = {a, b}: (3/p)(R_F(a, b, c) − R_C(c, p)) with R_F = ln(4√c/(√a + √b))/√c;
/// - S = {a, b, c}: (3/p)(R_F(a, b, c) − π/(2√p));
/// - S = {p}: DLMF 19.20.14 with the pivot c at p → 0: p' = a + b(c − a)/c and
///   R_J = [(p' − c) R_J(a, b, c, p') − 3R_F(a, b, c)]/c + (3/2) ln(4ab/(p p'))/√(abc)
///   (R_C(ab, p p') in its logarithmic limit, ln p taken from the unscaled p);
/// - S = {p, a}: 3 R_C(a, p)/√(bc);
/// - S = {p, a, b}: c → ∞, √c R_J → (3/2)∫₀^∞ dt/((t+p)√((t+a)(t+b))) =
///   3 R_C(U², V²), U = √(ab) + p, V = √p (√a + √b).
#[cold]
#[inline(never)]
fn rj_wide<T: Real>(x: T, y: T, z: T, p: T) -> T {
    let (a, b, c) = sort3(x, y, z);
    let ex = |v: T| if v == T::ZERO { 0 } else { v.frexp().1 };
    let (ea, eb, ec, ep) = (ex(a), ex(b), ex(c), ex(p));
    // p's rank among the sorted four, and their exponents in ascending order
    let rank = usize::from(a < p) + usize::from(b < p) + usize::from(c < p);
    let [s0, s1, s2, s3] = match rank {
        0 => [ep, ea, eb, ec],
        1 => [ea, ep, eb, ec],
        2 => [ea, eb, ep, ec],
        _ => [ea, eb, ec, ep],
    };
    // the widest gap between neighbours (a zero a sits below every gap)
    let g0 = if a == T::ZERO { i32::MIN } else { s1 - s0 };
    let (g1, g2) = (s2 - s1, s3 - s2);
    let k = if g0 >= g1 && g0 >= g2 {
        1
    } else if g1 >= g2 {
        2
    } else {
        3
    };
    let p_in = rank < k;
    match (k, p_in) {
        (1, false) => {
            let (lo, hi) = range3(T::ZERO, b, c);
            rj_fit(T::ZERO, b, c, p, scale_exp(nz_min(lo, p), hi.max(p), 2, 3)).0
        }
        (2, false) => {
            if p <= c * (T::EPS * T::EPS) {
                // R_F − R_C(c, p) → ln(2√p/(√a+√b))/√c (see `rj_limit`)
                let (sp, d) = (p.sqrt(), a.sqrt() + b.sqrt());
                let r = sp / d;
                let l = if r.is_finite() && r > T::ZERO {
                    r.ln()
                } else {
                    sp.ln() - d.ln()
                };
                return T::THREE * (((l + T::LN_2) / p) / c.sqrt());
            }
            let sc = c.sqrt();
            let f = (T::LN_2 + T::LN_2 + T::HALF * c.ln() - (a.sqrt() + b.sqrt()).ln()) / sc;
            T::THREE * ((f - rc(c, p)) / p)
        }
        (_, false) => T::THREE * ((rf(a, b, c) - T::FRAC_PI_2 / p.sqrt()) / p),
        (1, true) => {
            // a > 0 here. Centre a..c on 1 (exact powers of 4; their spread fits), keep ln p.
            let j = -((ea + ec) / 4);
            let (a, b, c) = (a.scalbn(2 * j), b.scalbn(2 * j), c.scalbn(2 * j));
            let lnp = p.ln() + T::from_i32(2 * j) * T::LN_2;
            let q = a + b * ((c - a) / c);
            let (lo, hi) = range3(a, b, c);
            let rjq = rj_fit(a, b, c, q, scale_exp(nz_min(lo, q), hi.max(q), 2, 3)).0;
            let t1 = -(((c - a) / c) * ((c - b) / c)) * rjq - T::THREE * (rf(a, b, c) / c);
            let l = (T::LN_2 + T::LN_2) + a.ln() + b.ln() - lnp - q.ln();
            let t3 = ((T::c(1.5) * l / a.sqrt()) / b.sqrt()) / c.sqrt();
            (t3 + t1).scalbn(3 * j)
        }
        (2, true) => ((T::THREE * rc(a, p)) / b.sqrt()) / c.sqrt(),
        (_, true) => {
            // centre the nonzero values of {a, b, p} on 1
            let elo = if a == T::ZERO { eb.min(ep) } else { ea.min(ep) };
            let ehi = eb.max(ep);
            let j = -((elo + ehi) / 4);
            let (a, b, p) = (a.scalbn(2 * j), b.scalbn(2 * j), p.scalbn(2 * j));
            let sp = p.sqrt();
            let u = a.sqrt() * b.sqrt() + p;
            let v = sp * (a.sqrt() + b.sqrt());
            ((T::THREE * rc_sq(u, v)) / c.sqrt()).scalbn(2 * j)
        }
    }
}

/// R_F(x, y, z) also for arguments spread wider than any power-of-4 scaling holds (sorted
/// a ≤ b ≤ c, widest gap between neighbours ≥ 2^633 in `f64`): below the gap only a:
/// R_F(0, b, c) (relative error O(√(a/b))); a and b: ln(4√c/(√a + √b))/√c (O(b/c), DLMF
/// 19.27 limit). Otherwise [`rf`].
#[inline]
fn rf_wide<T: Real>(x: T, y: T, z: T) -> T {
    let (a, b, c) = sort3(x, y, z);
    if c <= T::c(1099511627776.0) && nz_min(a, b) >= T::c(9.094947017729282e-13) {
        return rf(a, b, c);
    }
    if spread(nz_min(a, b), c) <= T::RJ_WIDE_SPREAD {
        return rf(a, b, c);
    }
    // the widest gap: between a and b (a ≠ 0) or between b and c
    let gab = if a == T::ZERO { i32::MIN } else { spread(a, b) };
    if gab > spread(b, c) {
        rf(T::ZERO, b, c)
    } else {
        let sc = c.sqrt();
        (T::LN_2 + T::LN_2 + T::HALF * c.ln() - (a.sqrt() + b.sqrt()).ln()) / sc
    }
}

/// R_C(u², v²) for u ≥ 0, v > 0 without forming the squares where they would leave the
/// exponent range: the limits ln(2u/v)/u for v < τu and (π/2 − u/v)/v for u < τv (relative
/// error ≤ τ²/2, τ = 2^-28 in `f64`, 2^-13 in `f32`), else R_C of the squares after an exact
/// power-of-2 scaling of u and v (R_C(λ²x, λ²y) = R_C(x, y)/λ, DLMF 19.2.18–19).
#[inline]
pub(crate) fn rc_sq<T: Real>(u: T, v: T) -> T {
    if u == T::ZERO {
        return T::FRAC_PI_2 / v;
    }
    let tau = T::RC_SQ_TAU;
    if v < u * tau {
        let r = u / v;
        let l = if r.is_finite() {
            (T::TWO * r).ln()
        } else {
            T::LN_2 + u.ln() - v.ln()
        };
        return l / u;
    }
    if u < v * tau {
        return (T::FRAC_PI_2 - u / v) / v;
    }
    let e = u.max(v).frexp().1;
    let (us, vs) = (u.scalbn(-e), v.scalbn(-e));
    rc(us * us, vs * vs).scalbn(-e)
}

/// Two of the four arguments below ε³ × the others (no power-of-4 scaling holds all of them
/// in range there, and duplication would need hundreds of steps): the limiting forms, from
/// 1/(t+p) = 1/p − t/(p(t+p)) and √((t+x)(t+y)) → t (DLMF 19.20, relative error
/// O(√(small/large)) < ε^1.5):
/// x, y ≪ z, p (the two smaller of x, y, z): R_J = (3/p)(R_F(x, y, z) − R_C(z, p));
/// s, p ≪ u, v (s one of x, y, z): R_J = 3 R_C(s, p)/√(uv).
#[cold]
#[inline(never)]
fn rj_limit<T: Real>(x: T, y: T, z: T, p: T) -> Option<T> {
    let tiny = T::EPS * T::EPS * T::EPS;
    let (a, b) = if x > y { (y, x) } else { (x, y) };
    let (b, c) = if b > z { (z, b) } else { (b, z) };
    let (a, b) = if a > b { (b, a) } else { (a, b) };
    if b <= c.min(p) * tiny {
        if p <= c * (T::EPS * T::EPS) {
            // also p ≪ z: R_F − R_C(z, p) → ln(2√p/(√x + √y))/√z (the two logarithms
            // ln(4√z/(√x+√y)) and ln(2√z/√p) cancel in part: take their difference exactly)
            let (sp, d) = (p.sqrt(), a.sqrt() + b.sqrt());
            let r = sp / d;
            let l = if r.is_finite() {
                r.ln()
            } else {
                sp.ln() - d.ln()
            };
            return Some(T::THREE * (((l + T::LN_2) / p) / c.sqrt()));
        }
        let f = crate::carlson_rf::rf(x, y, z);
        return Some(T::THREE * ((f - rc(c, p)) / p));
    }
    if a.max(p) <= b * tiny {
        return Some(((T::THREE * rc(a, p)) / b.sqrt()) / c.sqrt());
    }
    None
}

/// The duplication of R_J (p > 0) on arguments inside the unscaled window, on X_n = 4^n x_n
/// (see `carlson_rf::rf_core`): R_J = 6 Σ_m 2^m R_C(1, 1 + e_m)/D_m + 2^n Ā_n^(−3/2)(1 + series)
/// with D = (√P + √X)(√P + √Y)(√P + √Z), e = Π(√P − √X_i)/D, 1 + e = 2√P (P + Λ)/D (DLMF
/// 19.36.2, scale-free ratios: no overflow, no cancellation for p ≪ x, y, z). The first term
/// (about half of R_J for close arguments) takes the first-order corrections of its square
/// roots' and sums' roundings (λ as a double word); the tail is compensated where it carries
/// most of R_J (n ≤ 1).
/// The tail 2^n R_J(x_n, y_n, z_n, p_n)/4^n of a 4^n-scaled duplication after n steps:
/// `fac` = 2^n, the series about the double-word mean A_n = a + al = (x + y + z + 2p)/5
/// (DLMF 19.36.2 in the scale-free ratios X = (A_n − x)/A_n, Y, Z, and P = −(X + Y + Z)/2 from
/// the mean), compensated (`rsqrt3_mul1p`) where it carries most of R_J (n ≤ 1). Shared by [`rj_core`] and the Legendre triple's joint loop (`legendre_rfrj`).
#[inline(always)]
pub(crate) fn series_tail<T: Real>(x: T, y: T, z: T, mean: (T, T), fac: T, n: u32) -> T {
    let (a, al) = mean;
    let inv = T::ONE / a;
    let xx = ((a - x) + al) * inv;
    let yy = ((a - y) + al) * inv;
    let zz = ((a - z) + al) * inv;
    let pp = -(xx + yy + zz) * T::HALF;
    let xyz = xx * yy * zz;
    let p2 = pp * pp;
    let e2 = xx * yy + xx * zz + yy * zz - T::THREE * p2;
    let e3 = xyz + T::TWO * e2 * pp + T::c(4.0) * p2 * pp;
    let e4 = (T::TWO * xyz + e2 * pp + T::THREE * p2 * pp) * pp;
    let e5 = xyz * p2;
    let t = series_j_t(e2, e3, e4, e5) - T::c(1.5) * al * inv;
    if n <= 1 {
        fac * rsqrt3_mul1p(a, t)
    } else {
        fac * ((T::ONE + t) / (a * a.sqrt()))
    }
}

#[inline(always)]
fn rj_core<T: Real>(x: T, y: T, z: T, p: T) -> (T, u32) {
    let (s1, e1) = x.two_sum(y);
    let (s2, e2) = s1.two_sum(z);
    let (s3, e3) = s2.two_sum(p + p);
    let Dd {
        hi: mut a,
        lo: mut al,
    } = div_small_dw(s3, (e1 + e2) + e3, 5);
    let s0 = (a - x)
        .abs()
        .max((a - y).abs())
        .max((a - z).abs())
        .max((a - p).abs());
    let stop = T::RJ_Q * s0;
    let (mut x, mut y, mut z, mut p) = (x, y, z, p);
    let mut sum_h = T::ZERO;
    let mut sum = T::ZERO;
    let mut fac = T::ONE;
    let mut n = 0;
    if a <= stop {
        let (dx, dy, dz, dp) = (
            Dd::from_sqrt(x),
            Dd::from_sqrt(y),
            Dd::from_sqrt(z),
            Dd::from_sqrt(p),
        );
        let Dd { hi: lam, lo: laml } = lambda_dw(dx, dy, dz);
        let (sx, sy, sz, sp) = (dx.hi, dy.hi, dz.hi, dp.hi);
        // d = (√p + √x)(√p + √y)(√p + √z) ≈ dh + dl, dl from the sums' low words
        let add = |u: Dd<T>| {
            let (h, l) = sp.two_sum(u.hi);
            (h, l + (dp.lo + u.lo))
        };
        let (a1, a2, a3) = (add(dx), add(dy), add(dz));
        let h12 = a1.0 * a2.0;
        let dh = h12 * a3.0;
        let dl = a3.1 * h12 + (a1.1 * a2.0 + a1.0 * a2.1) * a3.0;
        // rc/(dh + dl) = rc·qd (1 − dl/dh); e and t enter rc only with weight e/3, so they may
        // use qd instead of a division
        let qd = T::ONE / dh;
        let e = (sp - sx) * (sp - sy) * (sp - sz) * qd;
        let t = T::TWO * sp * ((p + lam) + laml) * qd;
        let th = rc1(e, t) * qd;
        sum_h = th;
        sum = -th * (dl * qd);
        fac = T::TWO;
        x = (x + lam) + laml;
        y = (y + lam) + laml;
        z = (z + lam) + laml;
        p = (p + lam) + laml;
        let (h, e) = a.two_sum(lam);
        (a, al) = (h, al + (e + laml));
        n = 1;
    }
    while n < T::CARLSON_ITERS && a <= stop {
        let (sx, sy, sz, sp) = (x.sqrt(), y.sqrt(), z.sqrt(), p.sqrt());
        let lam = sx * (sy + sz) + sy * sz;
        let d = (sp + sx) * (sp + sy) * (sp + sz);
        // e = Π(√P − √X_i)/D, 1 + e = 2√P(P + Λ)/D
        let qd = fac / d;
        let e = (sp - sx) * (sp - sy) * (sp - sz) / d;
        let pl = p + lam;
        let t = T::TWO * sp * pl / d;
        sum = sum + qd * rc1(e, t);
        fac = fac + fac;
        x = x + lam;
        y = y + lam;
        z = z + lam;
        p = pl;
        let (h, e) = a.two_sum(lam);
        (a, al) = (h, al + e);
        n += 1;
    }
    let tail = series_tail(x, y, z, (a, al), fac, n);
    if n == 0 {
        return (tail, 0);
    }
    // 6·sum_h exactly as a double word (2·(2s + s)), then everything small first
    let (h3, e3h) = (sum_h + sum_h).two_sum(sum_h);
    let h6 = h3 + h3;
    if !h6.is_finite() {
        return (T::c(6.0) * sum_h + T::c(6.0) * sum + tail, n);
    }
    (h6 + ((e3h + e3h) + T::c(6.0) * sum + tail), n)
}

/// a·s³·R_J(x, y, z, p) (p < 0: principal value), also where R_J or s³ alone would
/// under- or overflow while the product does not (the third-kind terms of Π at |n|, |m| up
/// to the largest finite values, e.g. (m/n)·R_J(c², Δ², 1, 1 − (m/n) s²) with Δ² ≈ 1e262 and
/// R_J ≈ 1e-326). Arguments within range: the plain product (a·s³)·R_J. Else the arguments
/// are centred on 1 by an exact power of 4, R_J(4^j ·) = 8^-j R_J(·) (DLMF 19.20.x
/// homogeneity), and the product is formed from the mantissas of a, s, R_J with one exact
/// final scaling (so it rounds once, to a subnormal or infinity only if the true value does).
#[inline]
pub(crate) fn rj_mul_s3<T: Real>(a: T, s: T, x: T, y: T, z: T, p: T) -> T {
    let r = rj(x, y, z, p);
    let s3 = s * s * s;
    let margin = T::RJ_MUL_MARGIN;
    let lim = T::MIN_POSITIVE * margin;
    if r.is_finite() && r.abs() >= lim && r.abs() <= T::MAX / margin && s3.abs() >= lim {
        return a * s3 * r;
    }
    rj_mul_s3_scaled(a, s, x, y, z, p)
}

#[cold]
#[inline(never)]
fn rj_mul_s3_scaled<T: Real>(a: T, s: T, x: T, y: T, z: T, p: T) -> T {
    if a == T::ZERO || s == T::ZERO {
        return T::ZERO;
    }
    let (lo, hi) = range3(x, y, z);
    let (lo, hi) = (nz_min(lo, p.abs()), hi.max(p.abs()));
    let j = -((lo.frexp().1 + hi.frexp().1) / 4);
    let r = rj(
        x.scalbn(2 * j),
        y.scalbn(2 * j),
        z.scalbn(2 * j),
        p.scalbn(2 * j),
    );
    let (ma, ea) = a.frexp();
    let (ms, es) = s.frexp();
    let (mr, er) = r.frexp();
    (ma * ms * ms * ms * mr).scalbn(ea + 3 * es + er + 3 * j)
}
