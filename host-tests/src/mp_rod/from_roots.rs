//! Reference rods given by their roots (u1, u2, u3), as `elastica::Rod::from_roots` takes them.
//!
//! The roots are exact binary64 values; the parameters follow from eq. 2.28 read backwards, in
//! MPFR: with S1 = u1 + u2 + u3, S2 = u1u2 + u1u3 + u2u3, P = −u1u2u3 (exact at [`WP`] bits) and
//! q' = λa − 2tP = ±√P, λ solves the quartic λ⁴ + 2S1λ² − 8q'λ + S1² − 4S2 − 16 = 0, and
//! a = (S1 + λ²)/2, tP = (λa − q')/2. The real roots of both quartics (q' = +√P and, when P > 0,
//! −√P) are isolated at [`WP`] bits by [`super::roots::real_roots_distinct`] (critical points and
//! bracketed Newton, not the kernel's bisection), sorted by their exact values in ascending λ;
//! the index into that list is the branch. The trajectory is then the quadrature reference of
//! [`super::closed`] with the given roots kept exact.

use super::closed::RefRod;
use super::roots::{real_roots_distinct, P3Roots, RefError, WP};
use rug::Float;
use std::cmp::Ordering;

/// One branch: (λ, tP, a) and q' = λa − 2tP, at [`super::RP`] bits.
#[derive(Clone, Debug)]
pub struct RootsBranch {
    /// λ.
    pub lambda: Float,
    /// tP.
    pub tp: Float,
    /// a.
    pub a: Float,
    /// q' = λa − 2tP = ±√P.
    pub qp: Float,
}

/// Every (λ, tP, a) with the roots (u1, u2, u3), ascending in λ (exact comparison).
/// Err(NonFinite) for non-finite input; an empty list when no rod has these roots. Requires
/// u1 ≤ 0 ≤ u2 ≤ u3 (not checked beyond what the formulas need).
pub fn roots_branches(u1: f64, u2: f64, u3: f64) -> Result<Vec<RootsBranch>, RefError> {
    if !(u1.is_finite() && u2.is_finite() && u3.is_finite()) {
        return Err(RefError::NonFinite);
    }
    let w = |x: f64| Float::with_val(WP, x);
    let (x1, x2, x3) = (w(u1), w(u2), w(u3));
    let s1 = Float::with_val(WP, &x1 + &x2) + &x3;
    let s2 = Float::with_val(WP, &x1 * &x2)
        + Float::with_val(WP, &x1 * &x3)
        + Float::with_val(WP, &x2 * &x3);
    let p = -(Float::with_val(WP, &x1 * &x2) * &x3);
    let sq = Float::with_val(WP, p.sqrt_ref());
    let c0 = Float::with_val(WP, s1.square_ref()) - Float::with_val(WP, 4 * &s2) - 16u32;
    let c2 = Float::with_val(WP, 2 * &s1);
    let mut out: Vec<RootsBranch> = Vec::new();
    for sign in [1i32, -1] {
        if sign < 0 && sq.is_zero() {
            break;
        }
        let qp = Float::with_val(WP, &sq * sign);
        let c1 = Float::with_val(WP, &qp * -8i32);
        let coeffs = [w(1.0), w(0.0), c2.clone(), c1, c0.clone()];
        for l in real_roots_distinct(&coeffs) {
            let a = (Float::with_val(WP, &s1 + Float::with_val(WP, l.square_ref()))) / 2u32;
            let tp = (Float::with_val(WP, &l * &a) - &qp) / 2u32;
            let r = |x: &Float| Float::with_val(super::RP, x);
            out.push(RootsBranch {
                lambda: r(&l),
                tp: r(&tp),
                a: r(&a),
                qp: r(&qp),
            });
        }
    }
    out.sort_by(|x, y| x.lambda.partial_cmp(&y.lambda).unwrap_or(Ordering::Equal));
    Ok(out)
}

impl RefRod {
    /// The reference rod on branch `branch` of the roots (u1, u2, u3) (see [`roots_branches`]),
    /// with the roots and their differences exact. `None` when there is no such branch.
    pub fn from_roots(u1: f64, u2: f64, u3: f64, branch: usize) -> Option<RefRod> {
        let b = roots_branches(u1, u2, u3).ok()?.into_iter().nth(branch)?;
        let rp = super::RP;
        let x = |v: f64| Float::with_val(rp, v);
        let d =
            |a: f64, b: f64| Float::with_val(rp, Float::with_val(WP, a) - Float::with_val(WP, b));
        let (d21, d31, d32) = (d(u2, u1), d(u3, u1), d(u3, u2));
        let distinct = !(d21.is_zero() || d32.is_zero());
        let eps = {
            let w = |v: f64| Float::with_val(WP, v);
            let s1 = Float::with_val(WP, w(u1) + w(u2)) + w(u3);
            let s2 = Float::with_val(WP, w(u1) * w(u2))
                + Float::with_val(WP, w(u1) * w(u3))
                + Float::with_val(WP, w(u2) * w(u3));
            let p = Float::with_val(WP, w(u1) * w(u2)) * w(u3);
            [-s1, s2, -p]
        };
        let roots = P3Roots {
            u: [x(u1), x(u2), x(u3)],
            d21,
            d31,
            d32,
            delta: if distinct {
                Ordering::Greater
            } else {
                Ordering::Equal
            },
            eps,
        };
        Some(RefRod::from_parts(b.lambda, b.tp, b.a, roots))
    }
}
