//! Roots of p3 (paper eq. 2.26–2.28) and a_Min(λ, tP) (eq. 3.8, App. D) in MPFR.
//!
//! Method (independent of the trigonometric formula 2.31 and of the kernel's cubic solver):
//! the monic q(u) = u³ + ε2 u² + ε1 u + ε0 = −p3(u) has exact coefficients at [`WP`] bits (products
//! of binary64 inputs). Its discriminant is evaluated exactly (2048 bits, division-free form), so
//! Δ = 0 (double root) and D = ε2² − 3ε1 = 0 (triple root) are exact tests; double and triple
//! roots then come from the rational formulas r = (9ε0 − ε2ε1)/(2D), s = −ε2 − 2r. Otherwise the
//! three simple roots are isolated by the critical points c± = (−ε2 ± √D)/3 and solved by
//! bracketed Newton (bisection fallback) at [`WP`] bits, then rounded to [`super::RP`] together
//! with the differences u2 − u1, u3 − u1, u3 − u2 (taken at [`WP`], so they keep full relative
//! accuracy near double roots). ε0 = 0 is factored exactly: q = u (u² + ε2 u + ε1).

use crate::mp_poly::bracketed_newton_step;
use rug::Float;
use std::cmp::Ordering;

/// Working precision of the root finders (bits).
pub const WP: u32 = 1024;
/// Precision of the exact discriminant evaluations (bits).
const XP: u32 = 4096;

/// Why a reference rod cannot be built.
#[derive(Clone, Debug, PartialEq)]
pub enum RefError {
    /// Δ(λ, tP, a) < 0 (exactly): p3 has one real root.
    NegativeDiscriminant,
    /// u3 < 0: no interval where p3 ≥ 0 inside u ≥ 0.
    NegativeU3,
    /// An input is NaN or infinite.
    NonFinite,
}

/// The three roots with their differences, all at [`super::RP`].
#[derive(Clone, Debug)]
pub struct P3Roots {
    /// u1 ≤ u2 ≤ u3.
    pub u: [Float; 3],
    /// u2 − u1 (≥ 0).
    pub d21: Float,
    /// u3 − u1 (≥ 0).
    pub d31: Float,
    /// u3 − u2 (≥ 0).
    pub d32: Float,
    /// Exact sign of the discriminant of p3.
    pub delta: Ordering,
    /// ε2, ε1, ε0 of eq. 2.27 (exact, at [`WP`]).
    pub eps: [Float; 3],
}

fn w(x: f64) -> Float {
    Float::with_val(WP, x)
}

/// ε2, ε1, ε0 of eq. 2.27 at [`WP`] bits (exact for binary64 inputs of moderate exponent range,
/// and for inputs of up to ~400 bits).
pub fn p3_coeffs(l: &Float, t: &Float, a: &Float) -> [Float; 3] {
    let (l, t, a) = (
        Float::with_val(WP, l),
        Float::with_val(WP, t),
        Float::with_val(WP, a),
    );
    let e0 = Float::with_val(WP, &l * &a) - Float::with_val(WP, 2 * &t);
    let e0 = e0.square();
    let l2 = Float::with_val(WP, l.square_ref());
    let e1 = Float::with_val(WP, 4 * &l) * &t - Float::with_val(WP, 2 * &l2) * &a
        + Float::with_val(WP, a.square_ref())
        - 4u32;
    let e2 = l2 - Float::with_val(WP, 2 * &a);
    [e2, e1, e0]
}

/// Division-free discriminant of the monic cubic u³ + b u² + c u + d, evaluated exactly (XP bits):
/// b²c² − 4c³ − 4b³d − 27d² + 18bcd.
pub fn cubic_discriminant(b: &Float, c: &Float, d: &Float) -> Float {
    let x = |v: &Float| Float::with_val(XP, v);
    let (b, c, d) = (x(b), x(c), x(d));
    let b2 = Float::with_val(XP, b.square_ref());
    let c2 = Float::with_val(XP, c.square_ref());
    let t1 = Float::with_val(XP, &b2 * &c2);
    let t2 = Float::with_val(XP, &c2 * &c) * 4u32;
    let t3 = Float::with_val(XP, &b2 * &b) * &d * 4u32;
    let t4 = Float::with_val(XP, d.square_ref()) * 27u32;
    let t5 = Float::with_val(XP, &b * &c) * &d * 18u32;
    t1 - t2 - t3 - t4 + t5
}

/// p(x) and p'(x) for coefficients highest degree first.
fn horner(c: &[Float], x: &Float, prec: u32) -> (Float, Float) {
    let mut p = Float::with_val(prec, 0);
    let mut dp = Float::with_val(prec, 0);
    for ck in c {
        dp = dp * x + &p;
        p = p * x + ck;
    }
    (p, dp)
}

/// Root of a polynomial in [lo, hi] where it changes sign: Newton with bisection fallback.
fn solve_bracket(c: &[Float], lo: &Float, hi: &Float, prec: u32) -> Float {
    let mut lo = Float::with_val(prec, lo);
    let mut hi = Float::with_val(prec, hi);
    let flo = horner(c, &lo, prec).0;
    if flo.is_zero() {
        return lo;
    }
    let fhi = horner(c, &hi, prec).0;
    if fhi.is_zero() {
        return hi;
    }
    let neg_lo = flo.is_sign_negative();
    let tol = Float::with_val(prec, 1) >> (prec as i32 - 6);
    let mut x = Float::with_val(prec, &lo + &hi) / 2u32;
    for _ in 0..(4 * prec + 200) {
        let (fx, dfx) = horner(c, &x, prec);
        if fx.is_zero() {
            return x;
        }
        let xn = bracketed_newton_step(&x, &fx, &dfx, &mut lo, &mut hi, neg_lo, prec);
        let step = Float::with_val(prec, &xn - &x).abs();
        let scale = Float::with_val(prec, xn.abs_ref()).max(&Float::with_val(prec, 1e-300));
        let width = Float::with_val(prec, &hi - &lo);
        x = xn;
        if step <= Float::with_val(prec, &tol * &scale)
            || width <= Float::with_val(prec, &tol * &scale)
        {
            // one more Newton step for full precision
            let (fx, dfx) = horner(c, &x, prec);
            if !dfx.is_zero() {
                let xn = Float::with_val(prec, &x - Float::with_val(prec, &fx / &dfx));
                if xn >= lo && xn <= hi {
                    return xn;
                }
            }
            return x;
        }
    }
    x
}

fn cauchy_bound(c: &[Float], prec: u32) -> Float {
    let mut m = Float::with_val(prec, 0);
    if let Some((lead, rest)) = c.split_first() {
        for ck in rest {
            let r = Float::with_val(prec, ck / lead).abs();
            if r > m {
                m = r;
            }
        }
    }
    m + 1u32
}

/// Roots of the monic q(u) = u³ + ε2 u² + ε1 u + ε0 at [`WP`], ascending, if all are real.
fn monic_cubic_roots(e: &[Float; 3]) -> Result<([Float; 3], Ordering), RefError> {
    let [b, c, d] = e;
    let delta = cubic_discriminant(b, c, d);
    let dsign = delta.cmp0().ok_or(RefError::NonFinite)?;
    if dsign == Ordering::Less {
        return Err(RefError::NegativeDiscriminant);
    }
    let zero = Float::with_val(WP, 0);
    if d.is_zero() {
        // q = u (u² + b u + c); disc of the quadratic = b² − 4c ≥ 0 because Δ = c²(b² − 4c).
        let disc = Float::with_val(WP, b.square_ref()) - Float::with_val(WP, 4 * c);
        if disc.is_sign_negative() && !disc.is_zero() {
            return Err(RefError::NegativeDiscriminant);
        }
        let sq = disc.sqrt();
        let (r1, r2) = if b.is_zero() && c.is_zero() {
            (zero.clone(), zero.clone())
        } else {
            // q1 = −(b + sign(b)√disc)/2, roots q1 and c/q1.
            let q1 = if b.is_sign_negative() {
                Float::with_val(WP, &sq - b) / 2u32
            } else {
                -(Float::with_val(WP, b + &sq) / 2u32)
            };
            if q1.is_zero() {
                (zero.clone(), zero.clone())
            } else {
                let q2 = Float::with_val(WP, c / &q1);
                (q1, q2)
            }
        };
        let mut v = [zero, r1, r2];
        v.sort_by(|x, y| x.partial_cmp(y).unwrap_or(Ordering::Equal));
        return Ok((v, dsign));
    }
    let dd = Float::with_val(
        XP,
        Float::with_val(XP, b.square_ref()) - Float::with_val(XP, 3 * c),
    );
    if dsign == Ordering::Equal {
        if dd.is_zero() {
            let r = -Float::with_val(WP, b / 3u32);
            return Ok(([r.clone(), r.clone(), r], dsign));
        }
        let num = Float::with_val(XP, 9 * d) - Float::with_val(XP, b * c);
        let r = Float::with_val(WP, num / Float::with_val(XP, 2 * &dd));
        let s = -Float::with_val(WP, b + Float::with_val(WP, 2 * &r));
        let v = if s < r {
            [s, r.clone(), r]
        } else {
            [r.clone(), r, s]
        };
        return Ok((v, dsign));
    }
    // Three simple roots, isolated by the critical points of q.
    let sd = Float::with_val(WP, &dd).sqrt();
    let cm = -Float::with_val(WP, b + &sd) / 3u32;
    let cp = Float::with_val(WP, &sd - b) / 3u32;
    let coeffs = [Float::with_val(WP, 1), b.clone(), c.clone(), d.clone()];
    let bd = cauchy_bound(&coeffs, WP);
    let nbd = -bd.clone();
    let u1 = solve_bracket(&coeffs, &nbd, &cm, WP);
    let u2 = solve_bracket(&coeffs, &cm, &cp, WP);
    let u3 = solve_bracket(&coeffs, &cp, &bd, WP);
    Ok(([u1, u2, u3], dsign))
}

/// The roots u1 ≤ u2 ≤ u3 of p3 for binary64 (λ, tP, a), with the domain test of eq. 3.2
/// (Δ ≥ 0 exactly, u3 ≥ 0).
pub fn p3_roots(lambda: f64, tp: f64, a: f64) -> Result<P3Roots, RefError> {
    p3_roots_mp(&w(lambda), &w(tp), &w(a))
}

/// [`p3_roots`] for inputs given in MPFR (at most ~400 significant bits, so ε stays exact).
pub fn p3_roots_mp(lambda: &Float, tp: &Float, a: &Float) -> Result<P3Roots, RefError> {
    if !(lambda.is_finite() && tp.is_finite() && a.is_finite()) {
        return Err(RefError::NonFinite);
    }
    let eps = p3_coeffs(lambda, tp, a);
    let (u, delta) = monic_cubic_roots(&eps)?;
    let [u1, u2, u3] = u;
    if u3.is_sign_negative() && !u3.is_zero() {
        return Err(RefError::NegativeU3);
    }
    let p = super::RP;
    let d21 = Float::with_val(p, &u2 - &u1);
    let d31 = Float::with_val(p, &u3 - &u1);
    let d32 = Float::with_val(p, &u3 - &u2);
    Ok(P3Roots {
        u: [
            Float::with_val(p, &u1),
            Float::with_val(p, &u2),
            Float::with_val(p, &u3),
        ],
        d21,
        d31,
        d32,
        delta,
        eps,
    })
}

/// Coefficients (highest first, leading 1) of Δ(a)/16 = a⁴ + μ3 a³ + μ2 a² + μ1 a + μ0 (eq. D2),
/// exact at [`WP`].
pub fn delta_quartic(lambda: f64, tp: f64) -> [Float; 5] {
    let (l, t) = (w(lambda), w(tp));
    let pw = |x: &Float, k: u32| {
        let mut r = Float::with_val(WP, 1);
        for _ in 0..k {
            r *= x;
        }
        r
    };
    let l2 = pw(&l, 2);
    let l3 = pw(&l, 3);
    let l4 = pw(&l, 4);
    let l5 = pw(&l, 5);
    let l6 = pw(&l, 6);
    let t2 = pw(&t, 2);
    let t3 = pw(&t, 3);
    let t4 = pw(&t, 4);
    let m = |x: &Float, y: &Float| Float::with_val(WP, x * y);
    let mu3 = Float::with_val(WP, 3 * &l2) - &t2;
    let mu2 = Float::with_val(WP, -8) - m(&l, &t) * 20u32 - m(&l2, &t2) * 2u32
        + Float::with_val(WP, 3 * &l4);
    let mu1 = Float::with_val(WP, 36 * &t2) + m(&l, &t3) * 18u32 + Float::with_val(WP, 20 * &l2)
        - m(&l3, &t) * 22u32
        - m(&l4, &t2)
        + &l6;
    let mu0 = Float::with_val(WP, 16) - Float::with_val(WP, 27 * &t4) - m(&l, &t) * 48u32
        + m(&l2, &t2) * 30u32
        + m(&l3, &t3) * 2u32
        + &l4
        - m(&l5, &t) * 2u32;
    [Float::with_val(WP, 1), mu3, mu2, mu1, mu0]
}

/// Derivative coefficients (highest first).
fn derivative(c: &[Float]) -> Vec<Float> {
    let n = c.len().saturating_sub(1);
    c.iter()
        .take(n)
        .enumerate()
        .map(|(i, ck)| Float::with_val(WP, ck * ((n - i) as u32)))
        .collect()
}

/// Distinct real roots (ascending) of a real polynomial (coefficients highest first, leading
/// coefficient nonzero): recursively from the critical points; a critical point where |p| is
/// below 2^(64−WP) of the magnitude of its terms is a multiple root.
pub fn real_roots_distinct(c: &[Float]) -> Vec<Float> {
    let deg = c.len().saturating_sub(1);
    match deg {
        0 => vec![],
        1 => match c {
            [a1, a0] => vec![-Float::with_val(WP, a0 / a1)],
            _ => vec![],
        },
        _ => {
            let crit = real_roots_distinct(&derivative(c));
            let bd = cauchy_bound(c, WP);
            let mut pts = vec![-bd.clone()];
            pts.extend(crit.iter().cloned());
            pts.push(bd);
            let absc: Vec<Float> = c.iter().map(|x| Float::with_val(WP, x.abs_ref())).collect();
            let is_root = |x: &Float| {
                let (p, _) = horner(c, x, WP);
                let (mag, _) = horner(&absc, &Float::with_val(WP, x.abs_ref()), WP);
                let tol = mag >> (WP as i32 - 64);
                Float::with_val(WP, p.abs_ref()) <= tol
            };
            let mut out: Vec<Float> = Vec::new();
            let flags: Vec<bool> = pts
                .iter()
                .enumerate()
                .map(|(i, x)| i != 0 && i != pts.len() - 1 && is_root(x))
                .collect();
            for i in 0..pts.len() {
                if flags.get(i).copied().unwrap_or(false) {
                    out.push(pts[i].clone());
                }
                if i + 1 < pts.len() {
                    let (lo, hi) = (&pts[i], &pts[i + 1]);
                    if flags[i] || flags[i + 1] {
                        continue;
                    }
                    let flo = horner(c, lo, WP).0;
                    let fhi = horner(c, hi, WP).0;
                    if flo.is_sign_negative() != fhi.is_sign_negative() {
                        out.push(solve_bracket(c, lo, hi, WP));
                    }
                }
            }
            out
        }
    }
}

/// A random rod's (λ, tP, a): λ, tP uniform in [−`half_width`, `half_width`], a = a_Min(λ, tP)
/// (rounded to f64) + uniform in `above` (the draws in this order).
pub fn random_params(
    rng: &mut crate::rng::Rng,
    half_width: f64,
    above: (f64, f64),
) -> (f64, f64, f64) {
    let l = rng.uniform(-half_width, half_width);
    let t = rng.uniform(-half_width, half_width);
    let a = a_min(l, t).to_f64() + rng.uniform(above.0, above.1);
    (l, t, a)
}

/// a_Min(λ, tP) of eq. 3.8 at [`crate::PREC`]: the largest real root a4 of Δ(a) (eq. D1), except
/// for tP = λ ∈ [−2, 2], where a = 2 is a double root of Δ and a_Min = a2 is the larger root of
/// Δ(a) / (16 (a − 2)²) (exact deflation).
pub fn a_min(lambda: f64, tp: f64) -> Float {
    let q = delta_quartic(lambda, tp);
    if tp == lambda && lambda.abs() <= 2.0 {
        // Synthetic division by (a − 2) twice (exact: 2 is a double root for tP = λ).
        let div = |c: &[Float]| -> Vec<Float> {
            let mut out = Vec::with_capacity(c.len() - 1);
            let mut acc = Float::with_val(WP, 0);
            for ck in c.iter().take(c.len() - 1) {
                acc = acc * 2u32 + ck;
                out.push(acc.clone());
            }
            out
        };
        let q1 = div(&q);
        let q2 = div(&q1);
        let r = real_roots_distinct(&q2);
        return r
            .last()
            .map(|x| Float::with_val(crate::PREC, x))
            .unwrap_or_else(|| Float::with_val(crate::PREC, 2));
    }
    let r = real_roots_distinct(&q);
    r.last()
        .map(|x| Float::with_val(crate::PREC, x))
        .unwrap_or_else(|| Float::with_val(crate::PREC, f64::NAN))
}
