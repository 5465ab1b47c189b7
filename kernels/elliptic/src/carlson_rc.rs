//! Carlson's degenerate integral R_C (DLMF 19.2.17): for y > 0 from tabulated polynomial pieces
//! of its closed forms (DLMF 19.2.18–19.2.19) times one compensated reciprocal root; the Cauchy
//! principal value for y < 0 (DLMF 19.2.20) from its logarithm in double-word arithmetic.
use crate::carlson_common::rsqrt_parts;
use crate::compensated::frexp_sqrt2;
use crate::{Error, Result};
use elastica_real::{Dd, Format, Real};

/// Carlson's R_C(x, y) = ½ ∫₀^∞ dt / (√(t+x) (t+y)) (DLMF 19.2.17); Cauchy principal value for
/// y < 0.
///
/// Domain: x ≥ 0, y finite. R_C(x, x) = x^(−1/2); R_C(λx, λy) = λ^(−1/2) R_C(x, y);
/// R_C(0, y) = π/(2√y) for y > 0 and 0 for y < 0; R_C(x, y) = R_F(x, y, y). The pole y = 0 (the
/// integrand ~ 1/(t √x) at t = 0) is +∞, returned as a value (the C library's convention,
/// like log(0) = −∞).
///
/// Method (no iteration). For y > 0, R_C = F · z^(−1/2) with F a double word from tables of
/// polynomial pieces (near-minimax fits to the closed forms on 64ths of their variable) and z
/// an exact argument:
/// - x/2 ≤ y ≤ 2x: F = φ(e) = atan(√e)/√e (artanh for e < 0), e = (y − x)/x (y − x exact),
///   z = x (DLMF 19.2.18–19.2.19: R_C(x, y) = x^(−1/2) R_C(1, 1 + e));
/// - y > 2x (x = 0 included): F = arccos(s)/√(1 − s²), s = √(x/y), z = y (DLMF 19.2.18);
///   π/2 − s below x/y = 2^−60 (`f64`) / 2^−32 (`f32`);
/// - y < x/2: F = ln(1 + √(1 − r)) − ½ ln r, r = y/x, z = x − y as a double word (DLMF
///   19.2.19, artanh q = ln(1 + q) − ½ ln(1 − q²)); ln r from its exponent and a table of
///   −½ ln m on the mantissa m ∈ [1/2, 1), the rounding of r removed by its exact residual
///   (for r > 2^−21, where it weighs more than 1/16 ulp); ln(1 + √(1 − r)) = ln 2 − r/4
///   below r = 2^−27 (`f64`) / 2^−13 (`f32`).
///
/// The argument of F reaches it with a weight below 0.4 (|v F'(v)/F| ≤ 0.31 for e, 0.28 for s,
/// 0.24 for r), the pieces' truncation is below 2^−58 (`f64`) / 2^−29 (`f32`), and z^(−1/2)
/// comes from fl(√z), its exact residual and one quotient, so that the quotient and the final
/// addition are the only roundings of weight 1 (≤ 1 ulp, plus ≤ 0.42 ulp from F's argument: s
/// carries up to 1.5 roundings).
/// Arguments with y or x outside 2^(±300) (`f64`) / 2^(±56) (`f32`) are scaled by an exact
/// power of 4, or, for ratios beyond ε^∓2, take the limits (π/2 − √(x/y))/√y and
/// (ln 2 + ½ ln(x/y))/√x (its coefficient a double word). For y < 0 the principal value
/// R_C(x, y) = artanh(√(x/(x−y)))/√(x−y) = ½ ln(1 + w)/√(x−y), w = 2√x(√x + √(x−y))/(−y)
/// (DLMF 19.2.20), with w, ln(1 + w) (a reduction to f ∈ [1/√2, √2) and the artanh series)
/// and (x − y)^(−1/2) as double words, so that the final addition is the one rounding of
/// weight 1; for −y ≤ ε²x the limit (ln 2 + ½ ln(x/−y))/√x, for x ≤ ε²(−y) the limit √x/(−y).
///
/// Accuracy: the `carlson_rc` rows of `docs/accuracy.md` (host-tests `elliptic_carlson`,
/// against the MPFR closed form; budget 2 ulp, principal values included).
///
/// Errors: [`Error::NotFinite`] for NaN or infinite arguments; [`Error::Domain`] for x < 0.
///
/// ```
/// use elastica_elliptic::carlson_rc;
/// assert!((carlson_rc(0.0f64, 0.25).unwrap() - core::f64::consts::PI).abs() < 1e-15);
/// assert!((carlson_rc(2.25f64, 2.0).unwrap() - core::f64::consts::LN_2).abs() < 1e-15);
/// assert!((carlson_rc(0.25f64, -2.0).unwrap() - core::f64::consts::LN_2 / 3.0).abs() < 1e-15);
/// assert_eq!(carlson_rc(1.0f64, 0.0), Ok(f64::INFINITY));
/// ```
pub fn carlson_rc<T: Real>(x: T, y: T) -> Result<T> {
    if x >= T::ZERO && in_window(x, y) {
        // the common case first: finite, in the domain, y > 0 (NaN fails every comparison)
        return Ok(rc_pos_in(x, y));
    }
    if !(x.is_finite() && y.is_finite()) {
        return Err(Error::NotFinite);
    }
    if x < T::ZERO {
        return Err(Error::Domain);
    }
    if y == T::ZERO {
        // ∫ dt/(t √(t + x)) diverges at t = 0: the pole R_C(x, 0) = +∞, a value
        return Ok(T::infinity());
    }
    Ok(rc(x, y))
}

/// R_C without validation. Precondition: x ≥ 0, y ≠ 0, both finite (y = 0 gives +∞).
///
/// Method and accuracy as [`carlson_rc`] (its `docs/accuracy.md` rows; this is the same kernel
/// without the argument checks, `elastica_elliptic::raw::carlson_rc`).
///
/// ```
/// use elastica_elliptic::raw::carlson_rc;
/// assert_eq!(carlson_rc(1.0f64, 2.0), elastica_elliptic::carlson_rc(1.0f64, 2.0).unwrap());
/// ```
#[inline]
pub fn rc<T: Real>(x: T, y: T) -> T {
    if y > T::ZERO {
        rc_pos(x, y)
    } else if y < T::ZERO {
        rc_neg(x, y)
    } else {
        T::infinity()
    }
}

/// The principal value R_C(x, y), y < 0 (DLMF 19.2.20), out of line so that the common path
/// y > 0 carries none of its registers.
#[inline(never)]
fn rc_neg<T: Real>(x: T, y: T) -> T {
    // DLMF 19.2.20: R_C(x, y) = √(x/(x−y)) R_C(x−y, −y)
    if x == T::ZERO {
        return T::ZERO;
    }
    if -y <= x * (T::EPS * T::EPS) {
        // −y ≪ x: the limit of R_C(x, |y|) (artanh q = ½ ln(4x/−y) + O(−y/x))
        return rc_log_limit(x, -y);
    }
    if let Some(v) = rc_neg_dw(x, y) {
        return v;
    }
    let xm = x - y;
    x.sqrt() / xm.sqrt() * rc_pos(xm, -y)
}

/// The principal value R_C(x, y), x > 0 > y, with the roundings of its pieces removed:
/// R_C(x, y) = (x − y)^(−1/2) artanh(√(x/(x − y))) = ½ ln(1 + w) / √(x − y) with
/// w = 2√x (√x + √(x − y)) / (−y) (DLMF 19.2.20; (√x + √(x−y))² = −y (1 + w)).
/// x − y, the square roots, w, ln(1 + w) ([`ln_1p_dw`]) and (x − y)^(−1/2) are formed as
/// double words, so the only rounding of weight 1 that reaches the result is the final
/// addition (the plain form √(x/(x−y))·R_C(x−y, −y) adds the roundings of the quotient and its
/// root). The arguments are first scaled by an exact power of 4 that puts −y or x near 1
/// (R_C(4^j x, 4^j y) = 2^−j R_C(x, y));
/// `None` where that leaves x or −y outside [2^(−emax/2), 2^(emax/2)] (the caller's plain
/// form then applies). For x ≤ ε²·(−y) the limit √x/(−y) (relative error below ε²).
#[inline]
fn rc_neg_dw<T: Real>(x: T, y: T) -> Option<T> {
    let ny = -y;
    if x <= ny * (T::EPS * T::EPS) {
        // x ≪ −y: artanh(s)/√(x−y) = √x/(x−y)·(1 + O(x/−y)) with x/−y ≤ ε²
        return Some(x.sqrt() / ny);
    }
    let e = x.max(ny).frexp().1;
    let j = e.div_euclid(2);
    let (xs, ys) = if j == 0 {
        (x, ny)
    } else {
        (x.scalbn(-2 * j), ny.scalbn(-2 * j))
    };
    let lim = T::MAX.frexp().1 / 2; // 64 or 512
    if xs.min(ys) < T::ONE.scalbn(-lim) {
        return None;
    }
    let (xm, xe) = xs.two_sum(ys);
    let Dd { hi: sxh, lo: sxl } = Dd::from_sqrt(xs);
    let Dd { hi: smh, lo: sml0 } = Dd::from_sqrt(xm);
    let sml = sml0 + xe / (smh + smh);
    // σ = √x + √(x−y), π = √x·σ as double words
    let (sh, se) = sxh.two_sum(smh);
    let sl = se + sxl + sml;
    let (ph, pe) = sxh.two_prod(sh);
    let pl = pe + (sxh * sl + sxl * sh);
    // w = 2π/(−y) = wh + wl
    let (p2h, p2l) = (ph + ph, pl + pl);
    let wh = p2h / ys;
    let (q, qe) = wh.two_prod(ys);
    let wl = (((p2h - q) - qe) + p2l) / ys;
    // ln(1 + w) as a double word, (x − y)^(−1/2) = r (1 + c − xe/(2 xm))
    let (lh, ll) = ln_1p_dw(wh, wl);
    let (r, c) = rsqrt_parts(xm);
    let (h, hl) = r.two_prod(lh);
    let v = T::HALF * (h + (hl + (r * ll + h * (c - xe / (xm + xm)))));
    let v = if j == 0 { v } else { v.scalbn(-j) };
    if v.is_finite() {
        Some(v)
    } else {
        None
    }
}

/// ln(1 + a_h + a_l) as a double word (h, l), for a_h ≥ 0 finite and |a_l| ≤ ulp(a_h):
/// 1 + a = S + t (S = fl(1 + a_h), t its exact remainder plus a_l), S = f·2^e with
/// f ∈ [1/√2, √2), and ln(1 + a) = e·ln 2 + 2 artanh(u) + ln(1 + t/S), u = (f − 1)/(f + 1)
/// (f − 1 exact, |u| ≤ 0.172) as a double word; 2 artanh(u) = 2u + 2u³ Σ_{k<11} u^(2k)/(2k+3)
/// (truncation below 2^−57 relative), ln(1 + δ) = δ − δ²/2 (|δ| ≤ ε). Every term but the
/// exact e·ln2_hi and 2u_h weighs below 1/50 of the result, so h + l is ln(1 + a) to a few
/// units of ε² relative (a rounded `ln_1p` plus one addition would cost up to 1.5 ulp).
#[inline]
fn ln_1p_dw<T: Real>(ah: T, al: T) -> (T, T) {
    let (s, se) = T::ONE.two_sum(ah);
    let t = se + al;
    let (f, e) = frexp_sqrt2(s);
    // u = n/(f + 1) with n = f − 1 exact (Sterbenz), as uh + ul
    let n = f - T::ONE;
    let (dh, dl) = f.two_sum(T::ONE);
    let uh = n / dh;
    let (p, pe) = uh.two_prod(dh);
    let ul = (((n - p) - pe) - uh * dl) / dh;
    let u2 = uh * uh;
    // Σ_{k=0}^{10} u^(2k)/(2k+3) by Horner, written out: each coefficient a literal folded at
    // compile time (a loop over k computed 1/(2k+3) in f64 and converted it at run time where
    // the loop is not unrolled, soft-float f64 on a Cortex-M4F)
    let c = |k: f64| T::c(1.0 / (2.0 * k + 3.0));
    let q = c(10.0);
    let q = c(9.0) + u2 * q;
    let q = c(8.0) + u2 * q;
    let q = c(7.0) + u2 * q;
    let q = c(6.0) + u2 * q;
    let q = c(5.0) + u2 * q;
    let q = c(4.0) + u2 * q;
    let q = c(3.0) + u2 * q;
    let q = c(2.0) + u2 * q;
    let q = c(1.0) + u2 * q;
    let q = c(0.0) + u2 * q;
    let tail = uh * u2 * q;
    // ln(1 + δ), δ = t/S
    let d = t / s;
    let d = d - T::HALF * d * d;
    let ef = T::from_i32(e);
    let (h0, h0e) = (ef * T::LN_2_HI).two_sum(uh + uh);
    let lo = h0e + (((ul + ul) + (tail + tail)) + (ef * T::LN_2_LO + d));
    let h = h0 + lo;
    (h, lo - (h - h0))
}

/// R_C(x, y) for y > 0, x ≥ 0: [`rc_pos_in`] where y lies in the window where its error-free
/// products stay exact and finite and x below its upper edge (then y/x ≥ 2^−600 / 2^−112 is
/// normal; x ≪ y, x = 0 included, is its y > 2x branch); the rest in [`rc_pos_edge`].
#[inline]
fn rc_pos<T: Real>(x: T, y: T) -> T {
    if in_window(x, y) {
        return rc_pos_in(x, y);
    }
    rc_pos_edge(x, y)
}

/// y in [`rc_pos_in`]'s window and x ≤ its upper edge (false for NaN), given x ≥ 0.
#[inline(always)]
fn in_window<T: Real>(x: T, y: T) -> bool {
    y >= T::CARLSON_LO_SAFE && y <= T::CARLSON_HI_SAFE && x <= T::CARLSON_HI_SAFE
}

/// R_C(x, y), y > 0, outside [`rc_pos`]'s window. Ratios beyond ε^−2 take the limits (relative
/// error below ε²): x ≪ y: (π/2 − √(x/y))/√y; y ≪ x: (ln 2 + ½ ln(x/y))/√x
/// ([`rc_log_limit`], its coefficient a double word). Otherwise the arguments are scaled by an
/// exact power of 4 into the window (R_C(4^j x, 4^j y) = 2^−j R_C(x, y)).
#[cold]
#[inline(never)]
fn rc_pos_edge<T: Real>(x: T, y: T) -> T {
    let tiny = T::EPS * T::EPS;
    if x <= y * tiny {
        // also x = 0: R_C(0, y) = π/(2√y)
        let (p0, p1) = dw_const::<T>(HALF_PI_DW);
        let v = (x / y).sqrt();
        return mul_rsqrt_scaled((p0, p1 - v), y);
    }
    if y <= x * tiny {
        return rc_log_limit(x, y);
    }
    let hi = if x > y { x } else { y };
    let j = hi.frexp().1.div_euclid(2);
    rc_pos_in(x.scalbn(-2 * j), y.scalbn(-2 * j)).scalbn(-j)
}

/// The limit R_C(x, ±y) = (ln 2 + ½ ln(x/y))·x^(−1/2) for 0 < y ≤ ε²·x (relative error
/// below ε²; the principal value R_C(x, −y) has the same limit): with x = f_x·2^(e_x),
/// y = f_y·2^(e_y), f ∈ [1/√2, √2), the coefficient is
/// ½(e_x − e_y + 2)·ln 2 + ½(ln f_x − ln f_y), its first term a double word (k·ln2_hi by an
/// error-free product, plus k·ln2_lo), so that neither the difference of the two logarithms nor
/// ln 2 is rounded at the coefficient's scale; the second is below ln 2 in magnitude beside a
/// coefficient above 16. Then one compensated reciprocal root ([`mul_rsqrt_scaled`]): the
/// final addition is the one rounding of weight 1.
#[inline]
fn rc_log_limit<T: Real>(x: T, y: T) -> T {
    let (fx, ex) = frexp_sqrt2(x);
    let (fy, ey) = frexp_sqrt2(y);
    let k = T::from_i32(ex - ey + 2);
    let (ph, pl) = k.two_prod(T::LN_2_HI);
    let lo = pl + (k * T::LN_2_LO + (fx.ln() - fy.ln()));
    let h = ph + lo;
    let a = (T::HALF * h, T::HALF * (lo - (h - ph)));
    mul_rsqrt_scaled(a, x)
}

/// a·z^(−1/2) for a double word a and any finite z > 0 ([`mul_rsqrt_dw`] after an exact
/// scaling of z by a power of 4 into [1/2, 2)).
#[inline]
fn mul_rsqrt_scaled<T: Real>(a: (T, T), z: T) -> T {
    let k = z.frexp().1.div_euclid(2);
    mul_rsqrt_dw(a, z.scalbn(-2 * k), T::ZERO).scalbn(-k)
}

/// π/2 as an `f64` pair (hi, lo) (MPFR).
const HALF_PI_DW: (f64, f64) = (core::f64::consts::FRAC_PI_2, 6.123233995736766e-17);

/// An `f64` pair (hi, lo) as a double word of `T` (for `f32`: hi rounded, lo the remainder).
#[inline(always)]
fn dw_const<T: Real>(c: (f64, f64)) -> (T, T) {
    let h = T::c(c.0);
    (h, T::c((c.0 - h.to_f64()) + c.1))
}

/// a·(h + l)^(−1/2) for a double word a and a double word h + l > 0, the roundings of the
/// square root and the reciprocal removed ([`rsqrt_parts`]): the only significant rounding is
/// the final one.
#[inline(always)]
fn mul_rsqrt_dw<T: Real>(a: (T, T), h: T, l: T) -> T {
    let (r, c) = rsqrt_parts(h);
    let (p, pe) = r.two_prod(a.0);
    p + (pe + (r * a.1 + p * (c - l / (h + h))))
}

/// R_C(x, y) for y > 0, x ≥ 0 inside the window of [`rc_pos`] (y in [2^−300, 2^300] / [2^−56,
/// 2^56] for `f64` / `f32`, x ≤ the upper edge), as F · z^(−1/2) with z an exact argument (or
/// exact double word), F a double word from tables of polynomial pieces whose argument's
/// rounding reaches F with a weight below 0.4, and z^(−1/2) from fl(√z) and its exact residual
/// ([`mul_rsqrt_dw2`]):
/// - x/2 ≤ y ≤ 2x: F = φ(e) = atan(√e)/√e (atanh for e < 0), e = (y − x)/x ∈ [−1/2, 1]
///   (y − x exact), z = x (DLMF 19.2.18–19.2.19 with R_C(x, y) = x^(−1/2) R_C(1, 1 + e));
/// - y > 2x: F = G(s) = arccos(s)/√(1 − s²), s = √(x/y) ∈ [0, 2^(−1/2)), z = y (DLMF 19.2.18);
///   G = π/2 − s for x/y < 2^−60 / 2^−32 (the next term below 2^−8 ulp);
/// - y < x/2: F = M(r) − ½ ln r, M(r) = ln(1 + √(1 − r)), r = y/x (its rounding removed from
///   the logarithm by the exact residual y − r·x where it weighs more than 1/16 ulp), z = x − y
///   as a double word (DLMF 19.2.19: artanh(q) = ln(1 + q) − ½ ln(1 − q²), q² = 1 − r);
///   −½ ln r = −½ k ln 2 − ½ ln m from r's exponent k and a table on its mantissa m;
///   M = ln 2 − r/4 for r < 2^−27 / 2^−13 (the next term below 2^−8 ulp).
///
/// The pieces are near-minimax polynomials in their own scaled variable u ∈ [−½, ½] on 64ths
/// of each variable (−½ ln m on 128ths in `f64`; Chebyshev fits at 60 digits,
/// `carlson_rc_tables.rs`; truncation below 2^−58 (`f64`) / 2^−29 (`f32`) relative to F); their
/// constant terms are double words, the rest is evaluated in working precision (it weighs
/// ≤ 1/128 · max |F'|/F).
#[inline]
fn rc_pos_in<T: Real>(x: T, y: T) -> T {
    // the tables of this precision (a constant: the other branch is not compiled in)
    let wide = T::FORMAT == Format::Binary64;
    if y <= x + x && y + y >= x {
        let e = (y - x) / x;
        let f = if wide {
            piece(&RC_A64, e, -0.5, RC_A64_W, 0.0)
        } else {
            piece(&RC_A32, e, -0.5, RC_A32_W, 0.0)
        };
        return mul_rsqrt_dw2(f, x, None);
    }
    if y > x {
        let t = x / y;
        if t < T::c(if wide {
            8.673617379884035e-19
        } else {
            2.3283064365386963e-10
        }) {
            // x/y < 2^−60 (`f64`) / 2^−32 (`f32`), x = 0 included: G(s) = π/2 − s + (π/4) s²
            // − …, the s² term below 2^−8 ulp; R_C(0, y) = (π/2)·y^(−1/2). Renormalized (s
            // reaches 2^−16 in `f32`) so that the quotient rounds at G's scale
            let (p0, p1) = dw_const::<T>(HALF_PI_DW);
            let lo = p1 - t.sqrt();
            let fh = p0 + lo;
            return mul_rsqrt_dw2((fh, lo - (fh - p0)), y, None);
        }
        let s = t.sqrt();
        let f = if wide {
            piece(&RC_B64, s, 0.0, RC_B64_W, 0.5)
        } else {
            piece(&RC_B32, s, 0.0, RC_B32_W, 0.5)
        };
        return mul_rsqrt_dw2(f, y, None);
    }
    // 1/(2y) first (independent of r): −½ ln(y/x) = −½ ln r − ρ/(2y) to first order, with the
    // exact residual ρ = y − r x (y − p exact)
    let r = y / x;
    // the correction −ρ/(2y) of ln r (|ρ/y| ≤ 2^−p) only for r > 2^−21: below, F > 7.9
    // (ulp(F) ≥ 2^(3−p)) and the correction weighs less than 1/16 ulp
    let corr = if r > T::c(4.76837158203125e-7) {
        let h2y = T::HALF / y;
        let (p, pe) = r.two_prod_in(x);
        ((y - p) - pe) * h2y
    } else {
        T::ZERO
    };
    // −½ ln r = −½ k ln 2 − ½ ln m, r = m·2^k, m ∈ [1/2, 1) (k ≤ −1: every term ≥ 0)
    let (kf, (lh, ll)) = if wide {
        half_neg_ln(&RC_L64, r)
    } else {
        half_neg_ln(&RC_L32, r)
    };
    let (mh, ml) = if r < T::c(if wide {
        7.450580596923828e-9
    } else {
        1.220703125e-4
    }) {
        // r < 2^−27 (`f64`) / 2^−13 (`f32`): M(r) = ln 2 − r/4 − 3r²/32 − …, where F > 9.7 / 4.8
        // and the r² term weighs below 2^−8 ulp; ln2_hi lies on the grid of the exact sum
        (T::LN_2_HI, T::LN_2_LO - T::c(0.25) * r)
    } else if wide {
        piece_raw(&RC_C64, r, 0.0, RC_C64_W, 0.5)
    } else {
        piece_raw(&RC_C32, r, 0.0, RC_C32_W, 0.5)
    };
    // F = ½kf·ln2_hi + mh + lh + the low words: the three high words lie on the grid
    // 2^−44 (`f64`) / 2^−18 (`f32`) below 2^8 / 2^6 (the tables' constant terms by
    // construction, ½kf·ln2_hi as a multiple of 2^−33 / 2^−18 for |k| ≤ 600 / 112), so their
    // sum is exact; renormalized so that the quotient by √(x − y) rounds at F's scale
    let hk = T::HALF * kf;
    let s = hk * T::LN_2_HI + (mh + lh);
    let lo = (ml + ll) + (hk * T::LN_2_LO - corr);
    let fh = s + lo;
    let fe = lo - (fh - s);
    // x − y as a double word (x > 2y: the fast two-sum is exact)
    let dh = x - y;
    let dl = (x - dh) - y;
    mul_rsqrt_dw2((fh, fe), dh, Some(dl))
}

/// (−k, (h, l)) with r = m·2^k, m ∈ [1/2, 1), and h + l = −½ ln m from the table `tab` of
/// pieces on [1/2, 1) (N rows, a power of two: the row is read from the log2 N bits of m below
/// its leading one, the piece's variable u from the rest, exactly). Precondition: r normal and
/// positive (in [`rc_pos_in`]'s window r ≥ 2^−600 / 2^−112); otherwise a meaningless value,
/// never a panic.
#[inline(always)]
fn half_neg_ln<T: Real, C: Coef, const K: usize, const N: usize>(
    tab: &[[C; K]; N],
    r: T,
) -> (T, (T, T)) {
    let (mant, ex, _) = r.integer_decode();
    // r = mant·2^ex, mant ∈ [2^(p−1), 2^p): m = mant·2^(−p), k = ex + p
    let shift = T::MANTISSA_DIGITS - 1 - N.trailing_zeros();
    let Some(row) = tab.get(((mant >> shift) as usize) & (N - 1)) else {
        return (T::ZERO, (T::ZERO, T::ZERO));
    };
    // u = (m − centre of the row)·2N = (low bits − half a row)·2^(1−p)·N, exact
    let half = 1u64 << (shift - 1);
    let low = (mant & ((half << 1) - 1)) as i64 - half as i64;
    let d = T::from(low).unwrap_or(T::ZERO) * (T::EPS * T::c(N as f64));
    let k = i32::from(ex) + T::MANTISSA_DIGITS as i32;
    (T::from_i32(-k), poly_row(row, d))
}
/// A table coefficient: `f64` (the f64 tables, read by [`Real::c`]: exact, they serve f64 only)
/// or `f32` (the f32 tables, read by [`Real::from_f32`]: exact, no run-time conversion).
trait Coef: Copy + Default {
    fn get<T: Real>(self) -> T;
}

impl Coef for f64 {
    #[inline(always)]
    fn get<T: Real>(self) -> T {
        T::c(self)
    }
}

impl Coef for f32 {
    #[inline(always)]
    fn get<T: Real>(self) -> T {
        T::from_f32(self)
    }
}

/// F(v) as a double word from the table `tab` of pieces of width 1/w: row i holds
/// (c0_hi, c0_lo, c1, …) of F(c + u/w) ≈ c0_hi + c0_lo + Σ c_k u^k, centre
/// c = lo + (i − o)/w, |u| ≤ ½; renormalized (|tail| ≤ |c0|/32), so that the quotient by √z
/// rounds at F's own scale.
#[inline(always)]
fn piece<T: Real, C: Coef, const K: usize, const N: usize>(
    tab: &[[C; K]; N],
    v: T,
    lo: f64,
    w: f64,
    o: f64,
) -> (T, T) {
    let (h, t) = piece_raw(tab, v, lo, w, o);
    let fh = h + t;
    (fh, t - (fh - h))
}

/// [`piece`] before the renormalization: (c0_hi, c0_lo + c1 u + c2 u² + …).
#[inline(always)]
fn piece_raw<T: Real, C: Coef, const K: usize, const N: usize>(
    tab: &[[C; K]; N],
    v: T,
    lo: f64,
    w: f64,
    o: f64,
) -> (T, T) {
    // in units of a piece: t = v·w (exact), the row n = round(t + o) − lo·w (by the shift of
    // 1.5·2^(p−1): no conversion on the way to u; lo·w an integer), u = t − (n − o) ∈ [−½, ½]
    // (exact for |t| ≥ ¼, otherwise rounded by ε/8 of a piece at most); the caller's domain
    // keeps the row within the table (a row beyond would give (0, 0)). o = 0 for A (its e is
    // 0 or above 2^−p); o = ½ for B and C keeps u away from 0 for s, r → 0 (the powers of a
    // tiny u would be subnormal)
    let t = v * T::c(w);
    let (n, c) = if o != 0.0 {
        let n = ((t + T::c(o)) + T::RINT_SHIFT) - T::RINT_SHIFT;
        (n, n - T::c(o))
    } else {
        let n = (t + T::RINT_SHIFT) - T::RINT_SHIFT;
        (n, n)
    };
    let u = t - c;
    let i = n.to_i32_sat().wrapping_sub((lo * w) as i32);
    let Some(row) = tab.get(i as usize) else {
        return (T::ZERO, T::ZERO);
    };
    poly_row(row, u)
}

/// One row (c0_hi, c0_lo, c1, …) at u: (c0_hi, c0_lo + c1 u + c2 u² + …).
#[inline(always)]
fn poly_row<T: Real, C: Coef, const K: usize>(row: &[C; K], d: T) -> (T, T) {
    // Estrin's scheme on c0_lo + c1 u + c2 u² + … (short dependency chains; these terms weigh
    // ≤ 1/128·|F'|/F, so their evaluation order does not matter at this precision); an
    // unpaired last term is carried to the next level as it is
    let mut b = [T::ZERO; 16];
    let mut m = 0;
    let mut k = 1;
    while k < K && m < 16 {
        let lo: T = row.get(k).copied().unwrap_or_default().get();
        let v = if k + 1 < K {
            let hi: T = row.get(k + 1).copied().unwrap_or_default().get();
            lo + hi * d
        } else {
            lo
        };
        if let Some(slot) = b.get_mut(m) {
            *slot = v;
        }
        m += 1;
        k += 2;
    }
    let mut p = d * d;
    let mut level = 0;
    while m > 1 && level < 4 {
        let mut j = 0;
        while 2 * j < m {
            let lo = b.get(2 * j).copied().unwrap_or(T::ZERO);
            let v = if 2 * j + 1 < m {
                lo + b.get(2 * j + 1).copied().unwrap_or(T::ZERO) * p
            } else {
                lo
            };
            if let Some(slot) = b.get_mut(j) {
                *slot = v;
            }
            j += 1;
        }
        m = m.div_ceil(2);
        if m > 1 {
            p = p * p;
        }
        level += 1;
    }
    // the constant term's high word: exact in its table's precision, which is T's
    let h: T = row.first().copied().unwrap_or_default().get();
    (h, b.first().copied().unwrap_or(T::ZERO))
}

/// (a_h + a_l)·(h + l)^(−1/2) for a renormalized double word a and h + l > 0 (l = `None` for an
/// exact argument h, otherwise |l| ≪ h): with s = fl(√h) and its exact residual
/// ρ = h + l − s², (h + l)^(−1/2) = s^(−1)(1 − ρ/(2s²)) to second order, so the result is
/// q + (a_l·s − ½ q ρ)/h with q = fl(a_h/s). The rounding of q and the final addition are the
/// only ones that weigh 1 (≤ 1 ulp together).
#[inline(always)]
fn mul_rsqrt_dw2<T: Real>(a: (T, T), h: T, l: Option<T>) -> T {
    let s = h.sqrt();
    // ρ = h − s² from Veltkamp's halves of s: h − s_h² is exact (Sterbenz), 2 s_h s_l and
    // s_h² exact products; ρ is needed to a few bits only (it weighs ε)
    let (sh, sl) = s.split();
    let rho = ((h - sh * sh) - (sh + sh) * sl) - sl * sl;
    // (an exact argument adds no zero: x + 0 is not folded)
    let rho = if let Some(l) = l { rho + l } else { rho };
    // the factors of the correction first, so that only q·g, a subtraction and the final
    // addition follow the quotient
    let ih = T::ONE / h;
    let g = T::HALF * rho * ih;
    let w = s * ih;
    let q = a.0 / s;
    q + (a.1 * w - q * g)
}

include!("carlson_rc_tables.rs");

/// R_C(1, 1+e) = Σ (−e)^k / (2k+1) for |e| ≤ 0.0081 (`f64`, truncation < ε/8) or 0.04 (`f32`).
#[inline(always)]
pub(crate) fn rc1_series<T: Real>(e: T) -> T {
    T::ONE + rc1_series_m1(e)
}

/// [`rc1_series`] minus its constant term 1 (unrounded by the 1).
#[inline(always)]
pub(crate) fn rc1_series_m1<T: Real>(e: T) -> T {
    let c = |k: f64| T::c(1.0 / (2.0 * k + 1.0));
    // −e/3 + e²/5 − e³/7 + e⁴/9 − e⁵/11 + e⁶/13 − e⁷/15 + e⁸/17
    let p = c(7.0) - e * c(8.0);
    let p = c(6.0) - e * p;
    let p = c(5.0) - e * p;
    let p = c(4.0) - e * p;
    let p = c(3.0) - e * p;
    let p = c(2.0) - e * p;
    let p = c(1.0) - e * p;
    -(e * p)
}

/// R_C(1, t) with t = 1 + e > 0, given both e and t accurately (used inside R_J, where
/// t = 2√p(p+λ)/d is formed without cancellation even when e ≈ −1).
#[inline(always)]
pub(crate) fn rc1<T: Real>(e: T, t: T) -> T {
    let lim = T::RC_SMALL_E * T::RC_SMALL_E;
    if e.abs() <= lim {
        rc1_series(e)
    } else if e > T::ZERO {
        let s = e.sqrt();
        s.atan() / s
    } else {
        // atanh(s)/s with s = √−e: atanh(s) = ½ log1p(2s/(1−s)), 1 − s = t/(1+s)
        let s = (-e).sqrt();
        T::HALF * (T::TWO * s * (T::ONE + s) / t).ln_1p() / s
    }
}
