//! Carlson's symmetric integral of the second kind R_D (DLMF 19.16.5), by duplication on
//! 4^n-scaled arguments with the series of DLMF 19.36.2 (R_D(x, y, z) = R_J(x, y, z, z))
//! extended to degree 11 / 9.
use crate::carlson_common::{
    big, div_small_dw, nz_min, range3, roots_lambda_dw, rsqrt3_mul1p, scale_exp_flush,
};
use crate::carlson_series::{rj_t11, rj_t9};
use crate::{Error, Result};
use elastica_real::{Dd, Real};

/// Carlson's R_D(x, y, z) = (3/2) ∫₀^∞ dt / ((t+z) √((t+x)(t+y)(t+z))) (DLMF 19.16.5).
///
/// Domain: x, y, z ≥ 0, all finite. Symmetric in x and y; R_D(λx, λy, λz) = λ^(−3/2) R_D(x, y, z);
/// R_D(x, x, x) = x^(−3/2); DLMF 19.21.7: R_D(x,y,z) + R_D(y,z,x) + R_D(z,x,y) = 3/√(xyz).
/// The poles z = 0 and x = y = 0 (the integrand ~ t^(−3/2) or 1/t at t = 0) are +∞, returned as
/// a value (the C library's convention, like log(0) = −∞).
///
/// Method: exact power-of-4 scaling outside [2^-300, 2^300] (`f64`; [2^-56, 2^56] in `f32`),
/// with the limiting forms where two arguments are below ε³ × the third
/// (x, y ≪ z: (3/z)(R_F(x, y, z) − 1/√z); s, z ≪ l: 3/(√l √z (√s + √z))) or z ≤ ε² min(x, y)
/// (3/√(xyz)), relative error O(√(small/large)). Otherwise duplication on X_n = 4^n x_n:
/// R_D = 3 Σ_m 2^m/(√Z_m Z_(m+1)) + 2^n Ā_n^(−3/2)(1 + series), stopping at
/// 4^-n Q max|A₀ − x_j| < A_n with Q = `T::RJ_Q` = 22.7 (`f64`) / 5.9 (`f32`), where the series
/// of degree `T::RJ_SERIES_DEGREE` = 11 / 9 truncates below ε/16. The first term 1/(w(u + w)(v + w)) (u, v, w the square roots),
/// 3/4 of R_D for close arguments, is a double word (exact sums, error-free products, the
/// roots' and the reciprocal's residuals); the later terms are summed with compensation; for
/// z ≫ x, y (where z's rounding reaches R_D with weight 3/2 in every step) z is a double word
/// while z > 2^10 max(x, y) and every root, λ and argument between 8× and 2^10×; the tail is
/// compensated where it carries most of R_D (at most one step). The cap is `T::CARLSON_ITERS`
/// (48 / 26; the worst case measured in unit test `carlson_extremes_and_iteration_caps` is far
/// below it).
///
/// Accuracy: the `carlson_rd` rows of `docs/accuracy.md` (host-tests `elliptic_carlson`,
/// against MPFR quadrature; budget 3 ulp).
///
/// Errors: [`Error::NotFinite`] for NaN or infinite arguments; [`Error::Domain`] for a negative
/// argument.
///
/// ```
/// use elastica_elliptic::carlson_rd;
/// assert!((carlson_rd(0.0f64, 2.0, 1.0).unwrap() - 1.7972103521034).abs() < 1e-12);
/// assert!((carlson_rd(2.0f64, 3.0, 4.0).unwrap() - 0.16510527294261).abs() < 1e-13);
/// assert_eq!(carlson_rd(1.0f64, 2.0, 0.0), Ok(f64::INFINITY));
/// ```
pub fn carlson_rd<T: Real>(x: T, y: T, z: T) -> Result<T> {
    if !(x.is_finite() && y.is_finite() && z.is_finite()) {
        return Err(Error::NotFinite);
    }
    if x < T::ZERO || y < T::ZERO || z < T::ZERO {
        return Err(Error::Domain);
    }
    if z == T::ZERO || (x == T::ZERO && y == T::ZERO) {
        // the integrand ~ t^(-3/2) or 1/t at t = 0: the poles R_D(x, y, 0) = R_D(0, 0, z) = +∞
        return Ok(T::infinity());
    }
    Ok(rd(x, y, z))
}

/// R_D without validation. Precondition: x, y ≥ 0 (not both zero), z > 0, all finite.
///
/// Method and accuracy as [`carlson_rd`] (its `docs/accuracy.md` rows; this is the same kernel
/// without the argument checks, `elastica_elliptic::raw::carlson_rd`).
///
/// ```
/// use elastica_elliptic::raw::carlson_rd;
/// assert_eq!(carlson_rd(2.0f64, 3.0, 4.0), elastica_elliptic::carlson_rd(2.0f64, 3.0, 4.0).unwrap());
/// ```
#[inline]
pub fn rd<T: Real>(x: T, y: T, z: T) -> T {
    rd_n(x, y, z).0
}

/// R_D and the number of duplication steps.
#[inline]
pub(crate) fn rd_n<T: Real>(x: T, y: T, z: T) -> (T, u32) {
    let (lo, hi) = range3(x, y, z);
    let small = nz_min(lo, z);
    // the limiting forms wherever the arguments leave the safe range, also where the scaling
    // comes out 0 (the largest argument at the scaling's cap, so that it cannot grow the small
    // ones into range: R_D(6.7e-313, 1.4e193, 5e-324) went to the duplication unscaled, NaN)
    if !(hi <= T::CARLSON_HI_SAFE && small >= T::CARLSON_LO_SAFE) {
        if let Some(r) = rd_limit(x, y, z) {
            return (r, 0);
        }
    }
    let j = scale_exp_flush(small, hi, 2, 3);
    if j == 0 {
        rd_core(x, y, z)
    } else {
        let (r, n) = rd_core(x.scalbn(2 * j), y.scalbn(2 * j), z.scalbn(2 * j));
        // R_D(x) = 8^j R_D(4^j x)
        (r.scalbn(3 * j), n)
    }
}

/// Two arguments below ε³ × the third (where no power-of-4 scaling holds all three in range
/// and duplication would need hundreds of steps): the limiting forms, relative error
/// O(√(small/large)) < ε^1.5 (DLMF 19.20 limits, from the integral):
/// x, y ≪ z: R_D = (3/z)(R_F(x, y, z) − 1/√z) (R_F by its logarithmic limit);
/// s, z ≪ l (s the smaller of x, y, l the larger): R_D = 3/(√l √z (√s + √z));
/// z ≪ x, y (z ≤ ε² min(x, y)): R_D = 3/√(x y z).
#[cold]
#[inline(never)]
fn rd_limit<T: Real>(x: T, y: T, z: T) -> Option<T> {
    let tiny = T::EPS * T::EPS * T::EPS;
    if x.max(y) <= z * tiny {
        let f = crate::carlson_rf::rf(x, y, z);
        return Some(T::THREE * ((f - T::ONE / z.sqrt()) / z));
    }
    let (s, l) = if x < y { (x, y) } else { (y, x) };
    if s.max(z) <= l * tiny {
        let sz = z.sqrt();
        return Some(((T::THREE / l.sqrt()) / sz) / (s.sqrt() + sz));
    }
    if z <= s * (T::EPS * T::EPS) {
        // z ≪ x, y: the integral is carried by t ≈ z, R_D = 3/√(x y z) (1 + O(√(z/s)))
        return Some(((T::THREE / s.sqrt()) / l.sqrt()) / z.sqrt());
    }
    None
}

/// The first duplication term of R_D, 1/(√z (z + λ₀)) = 1/(w (u + w)(v + w)) for the roots
/// u, v, w of x, y, z (z + λ₀ = (u + w)(v + w)), as a double word (h, h c): the sums exact,
/// the products error-free, the reciprocal's residual, and the roundings of the three square
/// roots (exact residuals) removed to first order. It carries 3/4 of R_D for close arguments,
/// where its plain evaluation would add five roundings.
#[inline(always)]
fn rd_head<T: Real>(x: T, y: T, z: T, u: T, v: T, w: T) -> (T, T) {
    let (a, ae) = u.two_sum(w);
    let (b, be) = v.two_sum(w);
    let (p, pe) = w.two_prod_in(a);
    let (q, qe) = p.two_prod_in(b);
    let t = T::ONE / q;
    let (r, re) = t.two_prod_in(q);
    let rho = (T::ONE - r) - re;
    // relative errors of the roots from their exact residuals: δ = (x − u²)/(2x)
    let rel = |s: T, arg: T| {
        let (ss, se) = s.two_prod_in(s);
        let d = ((arg - ss) - se) / (arg + arg);
        if arg > T::ZERO {
            d
        } else {
            T::ZERO
        }
    };
    let (du, dv, dw) = (rel(u, x), rel(v, y), rel(w, z));
    // 1/a = t w b, 1/b = t p, 1/p = t b
    let ca = (ae + (u * du + w * dw)) * (t * w * b);
    let cb = (be + (v * dv + w * dw)) * (t * p);
    let c = rho - (pe * (t * b) + qe * t) - ca - cb - dw;
    (t, t * c)
}

/// Ratio above which a spread step carries only z in double word: z > 2^10 max(x, y) (there
/// x and y weigh ≤ 0.07 in the result, and λ ≪ z); between 8 max(x, y) and that, every root,
/// λ and argument of the step are double words; below, plain steps (the `z_extreme` rows of
/// `carlson_rd` in `docs/accuracy.md`).
#[inline(always)]
fn z_far<T: Real>() -> T {
    T::c(1024.0)
}

/// The duplication of [`rd`] on arguments inside the unscaled window, on X_n = 4^n x_n (see
/// `carlson_rf::rf_core`): R_D = 3 Σ_m 2^m/(√Z_m Z_(m+1)) + 2^n Ā_n^(−3/2) (1 + series), with
/// the first term as a double word ([`rd_head`]), the later ones summed with compensation
/// (for z ≫ x, y they grow like 2^m), and spread steps for z ≫ x, y in double word (z alone,
/// then everything; [`z_far`]): z's rounding reaches the result with weight 3/2 in every such
/// step. The tail 2^n Ā^(−3/2)(1 + series) is compensated where it carries most of R_D (n ≤ 1).
#[inline(always)]
fn rd_core<T: Real>(x: T, y: T, z: T) -> (T, u32) {
    let (s1, e1) = x.two_sum(y);
    let (z3, ez) = (z + z).two_sum(z);
    let (s2, e2) = s1.two_sum(z3);
    let Dd {
        hi: mut a,
        lo: mut al,
    } = div_small_dw(s2, (e1 + ez) + e2, 5);
    let s0 = big(big((a - x).abs(), (a - y).abs()), (a - z).abs());
    let stop = T::RJ_Q * s0;
    let (mut xh, mut yh, mut zh) = (x, y, z);
    let (mut xl, mut yl, mut zl) = (T::ZERO, T::ZERO, T::ZERO);
    let (mut hh, mut hl) = (T::ZERO, T::ZERO);
    let (mut sum, mut sumc) = (T::ZERO, T::ZERO);
    let mut fac = T::ONE;
    let mut n = 0;
    if a <= stop {
        let (u, v, w) = (x.sqrt(), y.sqrt(), z.sqrt());
        (hh, hl) = rd_head(x, y, z, u, v, w);
        let lam = u * (v + w) + v * w;
        xh = xh + lam;
        yh = yh + lam;
        zh = zh + lam;
        let (h, e) = a.two_sum(lam);
        (a, al) = (h, al + e);
        fac = T::TWO;
        n = 1;
    }
    let spread = |zh: T, xh: T, yh: T, k: T| zh > k * big(xh, yh);
    while n < T::CARLSON_ITERS && a <= stop && spread(zh, xh, yh, T::c(8.0)) {
        let (lh, ll, w0, w1) = if spread(zh, xh, yh, z_far::<T>()) {
            // z alone as a double word (√(z + zl) to first order)
            let (u, v, w) = (xh.sqrt(), yh.sqrt(), zh.sqrt());
            (u * (v + w) + v * w, T::ZERO, w, w * (zl / (zh + zh)))
        } else {
            let ([_, _, w], Dd { hi: lh, lo: ll }) = roots_lambda_dw(
                Dd { hi: xh, lo: xl },
                Dd { hi: yh, lo: yl },
                Dd { hi: zh, lo: zl },
            );
            (lh, ll, w.hi, w.lo)
        };
        let (zn, ze) = zh.two_sum(lh);
        let znl = zl + (ze + ll);
        // 2^m/(√Z (Z + Λ)) with both factors as double words
        let t = fac / (w0 * zn);
        let t = t - t * (w1 / w0 + znl / zn);
        let (sh, se) = sum.two_sum(t);
        (sum, sumc) = (sh, sumc + se);
        let (h, e) = xh.two_sum(lh);
        (xh, xl) = (h, xl + (e + ll));
        let (h, e) = yh.two_sum(lh);
        (yh, yl) = (h, yl + (e + ll));
        (zh, zl) = (zn, znl);
        let (h, e) = a.two_sum(lh);
        (a, al) = (h, al + (e + ll));
        fac = fac + fac;
        n += 1;
    }
    let (mut xh, mut yh, mut zh) = (xh + xl, yh + yl, zh + zl);
    while n < T::CARLSON_ITERS && a <= stop {
        let (u, v, w) = (xh.sqrt(), yh.sqrt(), zh.sqrt());
        let lam = u * (v + w) + v * w;
        let zn = zh + lam;
        let (sh, se) = sum.two_sum(fac / (w * zn));
        (sum, sumc) = (sh, sumc + se);
        xh = xh + lam;
        yh = yh + lam;
        zh = zn;
        let (h, e) = a.two_sum(lam);
        (a, al) = (h, al + e);
        fac = fac + fac;
        n += 1;
    }
    let inv = T::ONE / a;
    let xx = ((a - xh) + al) * inv;
    let yy = ((a - yh) + al) * inv;
    let zz = -(xx + yy) / T::THREE;
    let xy = xx * yy;
    let z2 = zz * zz;
    let e2 = xy - T::c(6.0) * z2;
    let e3 = (T::THREE * xy - T::c(8.0) * z2) * zz;
    let e4 = T::THREE * (xy - z2) * z2;
    let e5 = xy * z2 * zz;
    let t = series_j_t(e2, e3, e4, e5) - T::c(1.5) * al * inv;
    let tail = if n <= 1 {
        fac * rsqrt3_mul1p(a, t)
    } else {
        fac * ((T::ONE + t) / (a * a.sqrt()))
    };
    if n == 0 {
        return (tail, 0);
    }
    // 3·head exactly as a double word (2h + h), then everything small first
    let (h3, e3h) = (hh + hh).two_sum(hh);
    (h3 + (e3h + T::THREE * (hl + (sum + sumc)) + tail), n)
}

/// The R_J series about the mean minus its constant term 1 (DLMF 19.36.2 extended): degree
/// 11 in `f64`, 9 in `f32` ([`crate::carlson_series`]).
#[inline(always)]
pub(crate) fn series_j_t<T: Real>(e2: T, e3: T, e4: T, e5: T) -> T {
    match T::RJ_SERIES_DEGREE {
        11 => rj_t11(e2, e3, e4, e5),
        _ => rj_t9(e2, e3, e4, e5),
    }
}
