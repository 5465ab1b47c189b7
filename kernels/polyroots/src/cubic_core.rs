//! The cubic solver shared by [`crate::cubic_roots`], [`crate::cubic_roots_with_gaps`] and
//! [`crate::cubic_roots_dd`].
//!
//! Method (for a x³ + b x² + c x + d after exact power-of-two balancing, a > 0, d ≠ 0):
//! 1. Δ0 = b² − 3ac, Δ1 = 2b³ − 9abc + 27a²d and the discriminant
//!    D = b²c² − 4ac³ − 4b³d − 27a²d² + 18abcd (division-free), each first in working
//!    precision and recomputed in double-word arithmetic when it cancels (or always, in the
//!    precise mode and for double-word coefficients). |D| at the double-word rounding floor is
//!    an exact zero: an exactly representable double root is reported as a double root.
//! 2. D < 0: one real root by Cardano's formula in the cancellation-free form
//!    C = ∛((Δ1 + sign(Δ1)·3a√(−3D))/2), x = −(b + C + Δ0/C)/(3a), then Newton.
//! 3. D ≥ 0: the trigonometric form with the angle from atan2, not arccos:
//!    φ = atan2(3a√(3D), −Δ1) ∈ [0, π]. The two root differences are
//!    x2 − x1 = R√3 sin(φ/3) and x3 − x2 = R√3 sin((π − φ)/3), R = 2√Δ0/(3a), and π − φ is
//!    itself atan2(3a√(3D), Δ1): both small differences come out with a small *relative* error
//!    (no arccos near ±1, no subtraction of nearly equal roots).
//!    The root away from the closer pair is polished by compensated Newton; the closer pair is
//!    its midpoint m (from Vieta: s = x_i + x_j as −b/a − x_iso or (c/a − x_i x_j)/x_iso, and
//!    x_i x_j = −d/(a x_iso)) ± half the accurate difference, and is polished by Newton only
//!    when it is well separated.

use crate::eft::Dd;
use crate::exact::exact_discriminant;
use crate::polish::newton;
use crate::quadratic::quad_core;
use crate::scale::normalized;
use crate::{Error, Result};
use elastica_real::Real;

/// Roots (ascending, `len` valid), the differences `[x2 − x1, x3 − x2]` (valid for indices
/// below `len − 1`).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Cubic<T> {
    pub roots: [T; 3],
    pub len: usize,
    pub gaps: [T; 2],
}

/// Sort three values ascending with a fixed network.
#[inline]
fn sort3<T: Real>(v: [T; 3]) -> [T; 3] {
    let [a, b, c] = v;
    let (a, b) = if b < a { (b, a) } else { (a, b) };
    let (b, c) = if c < b { (c, b) } else { (b, c) };
    let (a, b) = if b < a { (b, a) } else { (a, b) };
    [a, b, c]
}

fn finite<T: Real, const N: usize>(c: &[Dd<T>; N]) -> bool {
    c.iter().all(|x| x.hi.is_finite() && x.lo.is_finite())
}

/// Δ0, Δ1, D and the sums of the magnitudes of their terms, in double-word arithmetic.
#[inline]
fn invariants_dd<T: Real>(a: Dd<T>, b: Dd<T>, c: Dd<T>, d: Dd<T>) -> [(Dd<T>, T); 3] {
    let b2 = b.mul(b);
    let ac = a.mul(c);
    let ac3 = ac.mul_t(T::THREE);
    let d0 = b2.sub_accurate(ac3);
    let s0 = b2.abs_t() + ac3.abs_t();
    let b3 = b2.mul(b);
    let abc = ac.mul(b);
    let ad = a.mul(d);
    let a2d = ad.mul(a);
    let t1 = b3.scalbn(1);
    let t2 = abc.mul_t(T::c(9.0));
    let t3 = a2d.mul_t(T::c(27.0));
    let d1 = t1.sub_accurate(t2).add_accurate(t3);
    let s1 = t1.abs_t() + t2.abs_t() + t3.abs_t();
    let disc = discriminant_terms_dd(a, b, c, d);
    [(d0, s0), (d1, s1), disc]
}

/// D = b²c² − 4ac³ − 4b³d − 27a²d² + 18abcd in double-word arithmetic, with Σ|terms|.
#[inline]
pub(crate) fn discriminant_terms_dd<T: Real>(a: Dd<T>, b: Dd<T>, c: Dd<T>, d: Dd<T>) -> (Dd<T>, T) {
    let bc = b.mul(c);
    let ac = a.mul(c);
    let bd = b.mul(d);
    let ad = a.mul(d);
    let t1 = bc.mul(bc);
    let t2 = ac.mul(c.mul(c)).scalbn(2);
    let t3 = b.mul(b).mul(bd).scalbn(2);
    let t4 = ad.mul(ad).mul_t(T::c(27.0));
    let t5 = ac.mul(bd).mul_t(T::c(18.0));
    let disc = t1
        .sub_accurate(t2)
        .sub_accurate(t3)
        .sub_accurate(t4)
        .add_accurate(t5);
    let sum = t1.abs_t() + t2.abs_t() + t3.abs_t() + t4.abs_t() + t5.abs_t();
    (disc, sum)
}

/// The same in working precision (fast path).
#[inline]
fn discriminant_terms<T: Real>(a: T, b: T, c: T, d: T) -> (T, T) {
    let bc = b * c;
    let ac = a * c;
    let bd = b * d;
    let ad = a * d;
    let t1 = bc * bc;
    let t2 = T::c(4.0) * ac * (c * c);
    let t3 = T::c(4.0) * (b * b) * bd;
    let t4 = T::c(27.0) * ad * ad;
    let t5 = T::c(18.0) * ac * bd;
    (
        t1 - t2 - t3 - t4 + t5,
        t1.abs() + t2.abs() + t3.abs() + t4.abs() + t5.abs(),
    )
}

/// Solve; `precise` forces double-word invariants (accurate differences).
#[inline(always)]
pub(crate) fn cubic_core<T: Real>(coef: [Dd<T>; 4], precise: bool) -> Result<Cubic<T>> {
    cubic_core_mode(coef, precise, true, true)
}

/// `exact_sign`: at the double-word floor, take the discriminant's sign from exact arithmetic
/// (true) or call it zero (false: used for the quartic's resolvent, where the cluster centre is
/// the better initial guess).
#[inline(always)]
pub(crate) fn cubic_core_mode<T: Real>(
    coef: [Dd<T>; 4],
    precise: bool,
    exact_sign: bool,
    polish: bool,
) -> Result<Cubic<T>> {
    if !finite(&coef) {
        return Err(Error::NotFinite);
    }
    let [c3, c2, c1, c0] = coef;
    if c3.hi == T::ZERO {
        let q = quad_core([c2, c1, c0])?;
        let [r0, r1] = q.roots;
        return Ok(Cubic {
            roots: [r0, r1, T::ZERO],
            len: q.len,
            gaps: [q.gap, T::ZERO],
        });
    }
    if c0.hi == T::ZERO {
        // x·(c3 x² + c2 x + c1): the root 0 is exact; merge it with the quadratic's.
        let q = quad_core([c3, c2, c1])?;
        let [r0, r1] = q.roots;
        let v = match q.len {
            2 => {
                if T::ZERO <= r0 {
                    ([T::ZERO, r0, r1], [r0, q.gap])
                } else if T::ZERO <= r1 {
                    ([r0, T::ZERO, r1], [-r0, r1])
                } else {
                    ([r0, r1, T::ZERO], [q.gap, -r1])
                }
            }
            1 => {
                if r0 < T::ZERO {
                    ([r0, T::ZERO, T::ZERO], [-r0, T::ZERO])
                } else {
                    ([T::ZERO, r0, T::ZERO], [r0, T::ZERO])
                }
            }
            _ => ([T::ZERO; 3], [T::ZERO; 2]),
        };
        return Ok(Cubic {
            roots: v.0,
            len: q.len + 1,
            gaps: v.1,
        });
    }
    let (cs, s) = normalized(coef);
    let out = solve_balanced(&cs, precise, exact_sign, polish);
    Ok(unscale(out, s))
}

/// Undo x = 2^s y; drop roots that overflow (they are not representable).
#[inline(always)]
fn unscale<T: Real>(mut out: Cubic<T>, s: i32) -> Cubic<T> {
    if s == 0 {
        return out;
    }
    for r in out.roots.iter_mut() {
        *r = r.scalbn(s);
    }
    for g in out.gaps.iter_mut() {
        *g = g.scalbn(s);
    }
    let finite_all = out.roots.iter().take(out.len).all(|r| r.is_finite());
    if !finite_all {
        let mut v = [T::ZERO; 3];
        let mut n = 0usize;
        for r in out.roots.iter().take(out.len) {
            if r.is_finite() {
                if let Some(slot) = v.get_mut(n) {
                    *slot = *r;
                }
                n += 1;
            }
        }
        let [a, b, c] = v;
        out = Cubic {
            roots: v,
            len: n,
            gaps: [b - a, c - b],
        };
    }
    out
}

/// Cubic with a > 0, d ≠ 0 and balanced coefficients.
#[inline(always)]
fn solve_balanced<T: Real>(
    cs: &[Dd<T>; 4],
    precise: bool,
    exact_sign: bool,
    polish: bool,
) -> Cubic<T> {
    let [a, b, c, d] = *cs;
    let has_lo = cs.iter().any(|x| x.lo != T::ZERO);
    let (ah, bh, ch, dh) = (a.hi, b.hi, c.hi, d.hi);
    // Step 1: invariants in working precision; double-word where the result depends on it:
    // the sign of D is uncertain, three roots cluster (Δ0 cancels), or (below) a close pair is
    // to be formed from √D without Newton polishing.
    let (dq, sq) = discriminant_terms(ah, bh, ch, dh);
    let b2 = bh * bh;
    let ac3 = T::THREE * ah * ch;
    let d0f = b2 - ac3;
    let noise = T::c(64.0) * T::EPS;
    let need_dd = precise
        || has_lo
        || dq.abs() <= sq * noise
        || d0f.abs() < (b2 + ac3.abs()) * T::c(1.0 / 64.0);
    let mut pass_dd = need_dd;
    for _pass in 0..2 {
        let (d0, d1, disc) = invariants(cs, pass_dd, has_lo || !exact_sign, d0f);
        if let Some(out) = finish(cs, d0, d1, disc, pass_dd, polish) {
            return out;
        }
        pass_dd = true;
    }
    // Unreachable in practice (the double-word pass always finishes); a safe answer anyway.
    let (d0, d1, disc) = invariants(cs, true, true, d0f);
    finish(cs, d0, d1, disc, true, polish).unwrap_or(Cubic {
        roots: [T::ZERO; 3],
        len: 0,
        gaps: [T::ZERO; 2],
    })
}

/// Δ0, Δ1, D in working precision (`dd = false`) or double-word; at the double-word floor the
/// sign of D comes from exact arithmetic unless `no_exact`.
#[inline(always)]
fn invariants<T: Real>(cs: &[Dd<T>; 4], dd: bool, no_exact: bool, d0f: T) -> (T, T, Dd<T>) {
    let [a, b, c, d] = *cs;
    let (ah, bh, ch, dh) = (a.hi, b.hi, c.hi, d.hi);
    let (mut d0, d1, mut disc);
    if dd {
        let [(x0, _), (x1, _), (xd, sd)] = invariants_dd(a, b, c, d);
        d0 = x0.t();
        d1 = x1.t();
        disc = xd;
        // Where D is small against its terms (|D| ≤ 64·eps·Σ) the double-word value has a
        // relative error up to eps²·Σ/|D|, too coarse for the pair's difference √D, and at the
        // double-word floor even its sign (one or three real roots) is undecided: for plain
        // float coefficients take D from exact expansion arithmetic there. Otherwise (double-
        // word coefficients, or the quartic's resolvent) a value at the floor counts as zero.
        if xd.hi.abs() <= T::c(64.0) * T::EPS * sd {
            let ex = if no_exact {
                None
            } else {
                exact_discriminant(ah, bh, ch, dh)
            };
            match ex {
                Some(v) => disc = Dd::new(v),
                None => {
                    if xd.hi.abs() <= T::c(32.0) * T::EPS * T::EPS * sd {
                        disc = Dd::new(T::ZERO);
                    }
                }
            }
        }
    } else {
        d0 = d0f;
        d1 = (T::TWO * bh * bh - T::c(9.0) * ah * ch) * bh + T::c(27.0) * ah * ah * dh;
        disc = Dd::new(discriminant_terms(ah, bh, ch, dh).0);
    }
    if d0 < T::ZERO && disc.hi >= T::ZERO {
        d0 = T::ZERO;
    }
    (d0, d1, disc)
}

/// Roots from the invariants; `None` asks for a double-word pass (a close pair met with
/// working-precision invariants).
#[inline(always)]
fn finish<T: Real>(
    cs: &[Dd<T>; 4],
    d0: T,
    d1: T,
    disc: Dd<T>,
    is_dd: bool,
    polish: bool,
) -> Option<Cubic<T>> {
    let [a, b, c, d] = *cs;
    let at = a.t();
    let bt = b.t();
    let ct = c.t();
    let dt = d.t();
    let a3 = T::THREE * at;

    if disc.hi < T::ZERO {
        // Step 2: one real root (Cardano, cancellation-free choice of the cube root's sign).
        let sqd = a3 * disc.neg().mul_t(T::THREE).sqrt_t();
        let w = (d1 + sqd.copysign(d1)) * T::HALF;
        let cc = w.cbrt();
        let x0 = if cc == T::ZERO {
            -bt / a3
        } else {
            -(bt + cc + d0 / cc) / a3
        };
        let x = if polish { newton(cs, x0, T::MAX) } else { x0 };
        return Some(Cubic {
            roots: [x, T::ZERO, T::ZERO],
            len: 1,
            gaps: [T::ZERO; 2],
        });
    }

    // Step 3: three real roots.
    let r = T::TWO * d0.sqrt() / a3;
    let y = a3 * disc.mul_t(T::THREE).sqrt_t();
    let center = -bt / a3;
    let h3 = T::c(0.866_025_403_784_438_6); // √3/2
    let sqrt3 = T::c(1.732_050_807_568_877_2);
    let half = T::HALF;
    let onehalf = T::c(1.5);
    // pair_low: the closer pair is (x1, x2) and x3 is isolated.
    let pair_low = d1 <= T::ZERO;
    let ang = if pair_low { y.atan2(-d1) } else { y.atan2(d1) } / T::THREE;
    let (sn, cn) = ang.sin_cos();
    let (t, g_pair, g_far) = if pair_low {
        (
            [
                r * (-half * cn - h3 * sn),
                r * (-half * cn + h3 * sn),
                r * cn,
            ],
            r * sqrt3 * sn,
            r * (onehalf * cn - h3 * sn),
        )
    } else {
        (
            [
                -r * cn,
                r * (half * cn - h3 * sn),
                r * (half * cn + h3 * sn),
            ],
            r * sqrt3 * sn,
            r * (onehalf * cn - h3 * sn),
        )
    };
    let [t1, t2, t3] = t;
    let x_init = [center + t1, center + t2, center + t3];
    let [xi1, xi2, xi3] = x_init;
    if g_far == T::ZERO {
        // Triple root.
        return Some(Cubic {
            roots: [center; 3],
            len: 3,
            gaps: [T::ZERO; 2],
        });
    }
    if !polish {
        // Unpolished closed form (the quartic's resolvent: only a starting point is needed).
        return Some(Cubic {
            roots: x_init,
            len: 3,
            gaps: [T::ZERO; 2],
        });
    }
    if !is_dd {
        // A close pair is formed from √D without polishing: it needs double-word invariants.
        let mid = if pair_low { xi1 + xi2 } else { xi2 + xi3 } * T::HALF;
        if g_pair * T::c(16.0) < mid.abs() {
            return None;
        }
    }
    let iso0 = if pair_low { xi3 } else { xi1 };
    let iso = newton(cs, iso0, g_far * T::c(0.25));
    if iso == T::ZERO {
        return Some(Cubic {
            roots: sort3(x_init),
            len: 3,
            gaps: [
                if_pair_low(pair_low, g_pair, g_far),
                if_pair_low(pair_low, g_far, g_pair),
            ],
        });
    }
    // Pair from Vieta with the polished isolated root.
    let prod = -dt / (at * iso);
    let sa = -bt / at - iso;
    let ssum = if sa.abs() >= iso.abs() {
        sa
    } else {
        (ct / at - prod) / iso
    };
    let m = ssum * half;
    let hg = g_pair * half;
    let (mut lo, mut hi) = (m - hg, m + hg);
    if g_pair * T::c(16.0) >= m.abs() {
        let rad = g_pair * T::c(0.25);
        lo = newton(cs, lo, rad);
        hi = newton(cs, hi, rad);
    }
    let roots = if pair_low {
        [lo, hi, iso]
    } else {
        [iso, lo, hi]
    };
    Some(Cubic {
        roots: sort3(roots),
        len: 3,
        gaps: [
            if_pair_low(pair_low, g_pair, g_far),
            if_pair_low(pair_low, g_far, g_pair),
        ],
    })
}

/// `a` where the close pair is the low one, else `b` (the gaps in root order).
#[inline]
fn if_pair_low<T>(pair_low: bool, a: T, b: T) -> T {
    if pair_low {
        a
    } else {
        b
    }
}
