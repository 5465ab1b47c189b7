//! The elastic world rod (F ≠ 0): initial-value map to the canonical rod (eq. 2.15–2.17), the
//! abscissa s* (eq. 2.34a inverted, DLMF 19.25.5), the rigid transform, and evaluation.
use super::displacement::Anchor;
use super::force_free::ForceFree;
use super::WorldError;
use crate::domain::{a_min, param_limit};
use crate::error::DomainError;
use crate::frame::RodFrame;
use crate::rod::Rod;
use crate::roots::RootData;
use crate::vec3::{combine, cross, dot, norm, scale, sub};
use elastica_elliptic::raw;
use elastica_polyroots::cubic_roots_with_gaps;
use elastica_real::Real;

/// The canonical rod with its frame, placed in the world.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Elastic<T> {
    /// The canonical rod and its frame (K0/K3, φE(0) = 0).
    pub(crate) frame: RodFrame<T>,
    /// μ̃ = √(K0/F).
    pub(crate) mu: T,
    /// s* (dimensionless).
    pub(crate) s_star: T,
    /// r_c(s*) (canonical, dimensionless).
    rc0: [T; 3],
    /// World images of the canonical e_i, e_j, e_k (the columns of R).
    ei: [T; 3],
    ej: [T; 3],
    ek: [T; 3],
    /// cos δ, sin δ: the turn about d3 from the canonical d1 (φE(0) = 0) to the given d1.
    cd: T,
    sd: T,
    /// K0, K3, the frame and M at σ = 0: the force-free rod from the same state
    /// ([`Elastic::force_free`]), made where it is used, for positions at |σ| ≤ σ_p and frames
    /// at |σ| ≤ σ_f ([`Elastic::near`], [`Elastic::near_frame`]).
    ff_state: FfState<T>,
    /// σ_f = μ̃ (2 ε)^(1/2): force-free frames for |σ| ≤ σ_f.
    sigma_f: T,
    /// The anchor s* of the direct displacement ([`Elastic::disp_direct`]), kept only far from
    /// the canonical axis (u2 ≥ 64 max(1, u3 − u2)), where differencing two points cancels, and
    /// for |s*| ≥ 64, where s* + σ/μ̃ would round σ/μ̃ to ulp(s*) ≥ 64 ε; elsewhere the exact
    /// path's difference is as accurate (m ≤ ½ only: [`Anchor::new`]).
    anchor: Option<Anchor<T>>,
}

/// What the force-free rod of a state is made from ([`ForceFree::new`]).
#[derive(Clone, Copy, Debug, PartialEq)]
struct FfState<T> {
    k0: T,
    k3: T,
    frame0: [[T; 3]; 3],
    moment: [T; 3],
}

/// (λ, tP, a, u0, u̇, in-plane world r⊥ and t⊥ in the basis (b1, b2)) of a state.
struct Dimless<T> {
    lambda: T,
    tp: T,
    a: T,
    u0: T,
    /// u̇ = 2 r⊥·t
    udot: T,
    /// r⊥ = m⊥ × e_k in (b1, b2): (m·b2, −m·b1)
    r_perp: (T, T),
    /// t⊥ in (b1, b2)
    t_perp: (T, T),
    /// t·e_k
    tz: T,
    /// ü = p3'(u0)/2 = 2(|t⊥|² + r⊥·(m × t)) (from the state, no cancellation of p3's terms)
    uddot: T,
    /// 2tP − λa = 2 m⊥·t⊥ − λ u0 (= σ√(−u1 u2 u3))
    q: T,
    /// |t − e_k|² = 2 − 2 t_z = 2(1 − cos θ) at the state, from the vectors (no cancellation as
    /// t → e_k; then a − 2 = u0 − |t − e_k|²)
    w2: T,
    /// λ − tP = m·(e_k − t) = (m − tP t)·(e_k − t) − tP |t − e_k|²/2, from the vectors (no
    /// cancellation as t → e_k)
    cm: T,
}

/// The roots of [`Rod::new`] with the documented clamp of a up to a_Min (module docs of
/// `world`): (a as clamped, the roots, q = 2tP − λa), for [`Rod::from_parts`].
fn canonical_roots<T: Real>(
    lambda: T,
    tp: T,
    a: T,
    u0: T,
) -> Result<(T, RootData<T>, T), WorldError> {
    match Rod::roots_of(lambda, tp, a) {
        Ok((r, q)) => Ok((a, r, q)),
        Err(DomainError::BelowMinimum { .. }) => {
            let am = a_min(lambda, tp)?;
            let scale = T::c(4.0) + u0 + lambda * lambda + tp * tp;
            let tol = T::c(64.0) * T::EPS * scale;
            if !(a >= am - tol) {
                return Err(WorldError::Domain(DomainError::BelowMinimum {
                    a_min: am.to_f64(),
                }));
            }
            // a_Min itself, then a few ulp-sized steps above it (Δ's sign at fl(a_Min) is
            // decided by rounding); at most 8 tries.
            let mut step = T::EPS * am.abs().max(T::ONE);
            let mut at = am;
            for _ in 0..8 {
                if let Ok((r, q)) = Rod::roots_of(lambda, tp, at) {
                    return Ok((at, r, q));
                }
                at = am + step;
                step = step * T::TWO;
            }
            Err(WorldError::Domain(DomainError::BelowMinimum {
                a_min: am.to_f64(),
            }))
        }
        Err(e) => Err(WorldError::Domain(e)),
    }
}

/// Whether the state's roots ([`state_roots`]) cannot change the rod built on the roots `rp`
/// of the rounded (λ, tP, a) (parameters λ² + |tP| + u0 ≤ 64 only), so that they need not be
/// solved for: the state is not far from the axis by `rp` (s* then takes the rod's roots),
/// not near a straight rod by `rp` ([`near_straight`] needs u3 ≤ max(ε^(1/4), 1/64)(u3 − u1)
/// or u3 − u1 ≤ 1/4 of `rp`), not on the axis (u0 > 16ε²), and `rp` is away from the helix
/// and homoclinic sets of [`prefer_state_roots`] by more than the two cubics' roots can
/// differ. Both cubics are p3 of the same state from coefficients rounded to a few ε of their
/// terms (of size W³, W = 2 + max(u3, −u1, u0) + λ² + |tP| + |a|), so a simple root u_i of
/// either is within Δ_i = 256 ε W³/|p3'(u_i)| of the other's, p3'(u_i) the product of u_i's
/// gaps, and the root differences within 2Δ: then u3 − u2 > ε^(1/4) u3 + 3Δ and
/// u2 − u1 > ε^(1/4)(u3 − u1) + 4Δ (Δ the largest Δ_i) keep the state's roots off both sets,
/// and u3 > 2Δ keeps its u3 > 0.
fn state_roots_unneeded<T: Real>(rp: &RootData<T>, dl: &Dimless<T>) -> bool {
    let z = T::ZERO;
    let u0 = dl.u0;
    let far = u0 >= T::c(64.0) * rp.d23.max(T::ONE);
    let small = rp.u3 > z && rp.d31 <= T::c(0.25);
    let e2 = T::c(16.0) * T::EPS * T::EPS;
    if far || small || !(rp.u3 > axis_ratio::<T>() * rp.d31) || !(u0 > e2) {
        return false;
    }
    let w = T::TWO + rp.u3.max(-rp.u1).max(u0) + dl.lambda * dl.lambda + dl.tp.abs() + dl.a.abs();
    let e = T::c(256.0) * T::EPS * (w * w * w);
    let (d21, d23, d31) = (rp.d21, rp.d23, rp.d31);
    let p1 = d21 * d31;
    let p2 = d21 * d23;
    let p3 = d23 * d31;
    if !(p1 > z && p2 > z && p3 > z) {
        return false;
    }
    let delta = (e / p1).max(e / p2).max(e / p3);
    let q4 = T::EPS.sqrt().sqrt();
    delta.is_finite()
        && rp.u3 > T::TWO * delta
        && d23 > q4 * rp.u3 + T::c(3.0) * delta
        && d21 > q4 * d31 + T::c(4.0) * delta
}

/// The roots of p3 from the state itself: p3(u0 + v) = u̇² + 2ü v + (p3''(u0)/2) v² − v³
/// (Taylor at u0, exact for a cubic), with p3(u0) = u̇² and p3'(u0) = 2ü taken from the state
/// (accurate in absolute terms: no cancellation of p3's O(1) terms) and
/// p3''(u0)/2 = 2a − λ² − 3u0 = 4 t_z − u0 − λ². The roots in v and their gaps come from
/// [`cubic_roots_with_gaps`] (double-word discriminant, gaps computed directly), so the close
/// pairs near u0 (the point near the axis, near a helix, near a homoclinic) are separated as well
/// as the state determines them, where the rounded (λ, tP, a) would lose half the digits
/// (a − a_Min and u2 are quadratic in the distance of the state from those sets).
/// A complex pair (rounding at an exact helix) is taken as the double root at its real part.
/// The straight rod (u2 = u3 = 0) where u3 ≤ 0 or subnormal, or where the state lies on the
/// axis to the rounding (|t − e_k|², u0 ≤ 16ε², so c1 and c0 are of order ε²) and the roots
/// spread by no more than the rounding of c2 (4ε of its terms): at the critical twist those
/// roots are rounding noise, an orbit of radius of order √ε whose frame, from Euler angles at
/// θ of that size, would be turned by about √ε (unit test
/// `critical_twist_aligned_to_rounding_is_the_twisted_straight_rod`).
/// `None` when the roots are not ordered u1 ≤ 0 ≤ u2 ≤ u3 beyond rounding.
fn state_roots<T: Real>(dl: &Dimless<T>) -> Option<(RootData<T>, StateGaps<T>)> {
    let z = T::ZERO;
    let c2 = dl.u0 + dl.lambda * dl.lambda - T::c(4.0) * dl.tz;
    let c1 = -T::TWO * dl.uddot;
    let c0 = -(dl.udot * dl.udot);
    let (v1, v2, v3, g21, g32) = match deflated_roots(c2, c1, c0) {
        Some(d) => d,
        None => {
            let w = cubic_roots_with_gaps(T::ONE, c2, c1, c0).ok()?;
            match (w.roots.as_slice(), w.gaps()) {
                (&[v1, v2, v3], &[g21, g32]) => (v1, v2, v3, g21, g32),
                (&[v1], _) => {
                    // complex pair: centre (−c2 − v1)/2
                    let c = (-c2 - v1) * T::HALF;
                    (v1, c, c, c - v1, z)
                }
                _ => return None,
            }
        }
    };
    let u0 = dl.u0;
    let tol = T::c(16.0) * T::EPS * (T::ONE + u0 + v3.abs() + v1.abs());
    let u3 = (u0 + v3).max(z);
    let u2a = u0 + v2;
    if !(u0 + v1 <= tol && u2a >= -tol && g21 >= z && g32 >= z) {
        return None;
    }
    let gaps = StateGaps {
        v2: v2.min(z),
        v3: v3.max(z),
        g32,
    };
    // on the axis to the rounding (|t − e_k|², u0 ≤ 16ε²: c1, c0 of order ε²) with the roots'
    // spread within the rounding of c2 (4ε of its terms): the straight rod
    let e2 = T::c(16.0) * T::EPS * T::EPS;
    let c2_err = T::c(4.0) * T::EPS * (u0 + dl.lambda * dl.lambda + T::c(4.0) * dl.tz.abs());
    let on_axis = dl.w2 <= e2 && u0 <= e2 && g21 + g32 <= c2_err;
    if !(u3 >= T::MIN_POSITIVE) || on_axis {
        // straight: u2 = u3 = 0 (u3 subnormal included, see `Elastic::new`)
        let u1 = (u0 + v1).min(z);
        return Some((
            RootData {
                u1,
                u2: z,
                u3: z,
                d21: -u1,
                d23: z,
                d31: -u1,
                v1: T::TWO * dl.tz - v3,
            },
            gaps,
        ));
    }
    let u2 = u2a.max(z).min(u3);
    let u1 = small_root(dl, u0 + v1, v1, u2, v2, u3, v3).min(z);
    Some((
        RootData {
            u1,
            u2,
            u3,
            d21: g21,
            d23: g32,
            d31: g21 + g32,
            v1: T::TWO * dl.tz - v3,
        },
        gaps,
    ))
}

/// u1 from the state's shifted cubic, u0 + v1 (absolute error ≈ ε(u0 + |v1|)), or from the
/// product of the roots u1 u2 u3 = −q² (eq. 2.28c; q = 2tP − λa from the state, [`Dimless::q`])
/// where that is the more accurate: far from the axis with |u1| ≪ u0 (nearly force-free states
/// seen from far away) u0 + v1 cancels to nothing, and in f32 it rounds u1 to 0 (fuzz finding
/// large-twist-elastic-past-sigma-p-f32-1: u1 = −3.2e-4 at u0 = 12634, ε u0 = 1.5e-3), which
/// drops the √(−u1 n_c) term of φ̇ (the in-plane speed came out λρ/2 = 8e-3 instead of 1).
/// The product form's relative error is 2δq + δu2 + δu3, with δq = ε(2|m⊥||t⊥| + |λ|u0)/|q| and
/// δu_i = ε(u0 + |v_i|)/u_i; it is taken where its absolute error is the smaller (never where
/// q, u2 or u3 vanish: the estimate is then infinite or NaN). |m⊥| and |t⊥| are bounded by their
/// 1-norms (within √2 each): no `hypot`, which f32's libm forms in f64 (a soft-float call on a
/// single-precision FPU).
fn small_root<T: Real>(dl: &Dimless<T>, u1s: T, v1: T, u2: T, v2: T, u3: T, v3: T) -> T {
    let eps = T::EPS;
    let err_s = eps * (dl.u0 + v1.abs());
    let (rx, ry) = dl.r_perp;
    let (tx, ty) = dl.t_perp;
    let err_q =
        eps * (T::TWO * (rx.abs() + ry.abs()) * (tx.abs() + ty.abs()) + dl.lambda.abs() * dl.u0);
    let q = dl.q;
    let u1p = -(q / u2) * (q / u3);
    let rel = T::TWO * err_q / q.abs()
        + eps * (dl.u0 + v2.abs()) / u2
        + eps * (dl.u0 + v3.abs()) / u3
        + T::c(4.0) * eps;
    if u1p.is_finite() && u1p.abs() * rel < err_s {
        u1p
    } else {
        u1s
    }
}

/// The roots v1 ≤ v2 ≤ v3 and gaps of v³ + c2 v² + c1 v + c0 when c0 is negligible (the state
/// next to a turning point, c0 = −u̇² → 0): v(v² + c2 v + c1) solved with the exact root 0 (the
/// solver's c0 = 0 path), that root then moved to v_s = −c0/c1 (one Newton step from 0).
/// Dropping c0 moves each root w of the quadratic by |c0/(w (w − w'))| ≤ |c0|/m², m = the
/// smaller gap of {w, 0, w'}, and v_s is off by |c0 c2|/c1² ≤ 2|c0|/m³ relative (c1 = w w',
/// c2 = −(w + w')); so with |c0| ≤ ε m³, the condition of this form, the roots move by at most
/// ε m and v_s is within 2ε. The full solve is not accurate there: a constant coefficient
/// spread far below the others (u̇² subnormal, the state on the force's axis) makes the solver's
/// balancing scale the roots to their geometric mean, where 2b³ − 9abc underflows, and a pair
/// (0, u3) can come out as a double root at its midpoint (a helix at u = u3/2 instead of the rod
/// through the axis). `None` where the condition fails (then the full solve).
fn deflated_roots<T: Real>(c2: T, c1: T, c0: T) -> Option<(T, T, T, T, T)> {
    let z = T::ZERO;
    // m ≤ max(|w|, |w'|) ≤ 2 max(|c2|, √|c1|) (Fujiwara's bound): most states skip the solve
    let bound = T::TWO * c2.abs().max(c1.abs().sqrt());
    if c0 == z || !(c0.abs() <= T::EPS * bound * bound * bound) {
        return None;
    }
    let w = cubic_roots_with_gaps(T::ONE, c2, c1, z).ok()?;
    let (&[r1, r2, r3], &[g1, g2]) = (w.roots.as_slice(), w.gaps()) else {
        return None;
    };
    let m = g1.min(g2);
    if !(m > z && c0.abs() <= T::EPS * m * m * m) {
        return None;
    }
    let vs = -c0 / c1;
    // the exact 0 among the sorted roots, moved to v_s (|v_s| ≤ ε m: the order is kept)
    if r1 == z {
        Some((vs, r2, r3, g1 - vs, g2))
    } else if r2 == z {
        Some((r1, vs, r3, g1 + vs, g2 - vs))
    } else if r3 == z {
        Some((r1, r2, vs, g1, g2 + vs))
    } else {
        None
    }
}

/// u2 − u0 = v2 ≤ 0, u3 − u0 = v3 ≥ 0 and u3 − u2 from the state's shifted cubic
/// ([`state_roots`]): accurate in absolute terms where u0 ≫ u3 − u2 (nearly force-free states),
/// where u3 − u0 from the roots of the rounded (λ, tP, a) cancels.
#[derive(Clone, Copy)]
struct StateGaps<T> {
    v2: T,
    v3: T,
    g32: T,
}

/// Whether the state's roots ([`state_roots`], passed here) are the better ones: where the
/// rounded (λ, tP, a) would fix a close pair of roots only to √ε, and the state sits next to that
/// pair (so u0 + v has no cancellation): near a helix (u3 − u2 ≤ ε^(1/4) u3, u0 between them),
/// near a homoclinic with the point at its bottom, next to the axis (u2 − u1 ≤ ε^(1/4)(u3 − u1)
/// and u0 ≤ 4(u2 − u1)). Near straight rods (u2, u3, u0 all near 0) see [`near_straight`]
/// (the state's roots with the θ ≈ 0 frame constants from the state). Elsewhere the roots from
/// (λ, tP, a) are kept: their small u2 comes from u1 u2 u3 = −(2tP − λa)² with full relative
/// accuracy, which u0 + v2 (absolute error ε u0) cannot match.
///
/// For large parameters (λ² + |tP| + u0 > 64: nearly force-free states, |m| ≫ 1) the rounded
/// (λ, tP, a) lose the small roots instead: q = 2tP − λa cancels to an absolute error ≈ 4ε|m|,
/// which ε1 = 2λq + a² − 4 (eq. 2.27) multiplies by 2|λ|, so u3 ≈ −ε1/ε2 and u3 − u2 are fixed
/// only to ≈ 8ε in absolute terms, however small they are. The state's roots u0 + v are fixed to
/// ε(u0 + |v|), and its q (from m⊥ and t⊥, [`Dimless::q`]) has full relative accuracy. So they
/// are taken where u0 + |v| is small or the pair's gap is not needed to better than u0:
/// - far from the axis, u0 ≥ 64 max(1, u3 − u2) (they keep u3 − u2 and a − u3 to ε·O(1);
///   host-tests world_ivp, "nearly force-free");
/// - next to the axis, u3 ≤ max(ε^(1/4), 1/64)(u3 − u1): the rod winds close around the force's
///   line (M nearly ∥ F; u0 ≤ u3), where the rounded (λ, tP, a) leave u3 with a relative
///   error of order 8ε/u3 (fuzz regression moment-along-force-tilted-past-sigma-p-f32-1;
///   host-tests world_ivp, "t, F, M tilted, nearly force-free").
fn prefer_state_roots<T: Real>(r: &RootData<T>, dl: &Dimless<T>) -> bool {
    let q4 = T::EPS.sqrt().sqrt();
    let u0 = dl.u0;
    if !(dl.lambda * dl.lambda + dl.tp.abs() + u0 <= T::c(64.0)) {
        let far = u0 >= T::c(64.0) * r.d23.max(T::ONE);
        return far || next_to_axis(r);
    }
    let near_helix = r.u3 > T::ZERO && r.d23 <= q4 * r.u3;
    let near_homoclinic = r.d21 <= q4 * r.d31 && u0 <= T::c(4.0) * r.d21;
    near_helix || near_homoclinic
}

/// Near a straight rod: u3 ≤ max(ε^(1/4), 1/64)(u3 − u1) by both the parameters' and the state's
/// roots, and the parameters' roots were not preferred (`prefer_state_roots` false; for
/// λ² + |tP| + u0 > 64 it takes all such states, the sleeping top spun fast of host-tests
/// world_ivp, "t, F, M aligned, nearly force-free", among them). There the small roots
/// u2 ≤ u3 of the rounded (λ, tP, a) are off by ε (a double root u2 = u3 = 0 at the straight
/// rod: the radius √u3 off by √ε), while u0 + v of the state's shifted cubic are accurate to
/// ε u3; so the rod is built on the state's roots, with the θ ≈ 0 frame constants made from the
/// state too ([`theta_zero_constants`]; the frame constants of [`Rod::with_frame`] come from
/// (λ, tP, a), whose 2 − a + u2 and λ − tP carry an absolute ε against their size u3;
/// host-tests world_ivp, "t, F, M aligned, stable").
///
/// Also near the straight rod's critical twist (|M|² = 4K0|F|, λ ≈ tP ≈ a ≈ 2), where u1 joins
/// u2 and u3 at 0 (a triple root at the straight rod) and the rule above, relative to u3 − u1,
/// does not hold: there every root and u0 are small, u3 − u1 ≤ 1/4 by both sets of roots. The
/// state's roots are then fixed to ε(u0 + |v|) ≤ ε/2 in absolute terms, where the rounded
/// (λ, tP, a) of size 2 leave a near-triple root off by far more than ε (host-tests world_ivp,
/// "t, F, M tilted, critical twist"; fuzz regression
/// near-critical-twist-tilted-continuity-f64-1).
fn near_straight<T: Real>(rp: &RootData<T>, rs: &RootData<T>, dl: &Dimless<T>) -> bool {
    // every root within 1/4 of the axis: the critical twist's near-triple root
    let small = |r: &RootData<T>| r.u3 > T::ZERO && r.d31 <= T::c(0.25);
    !prefer_state_roots(rs, dl)
        && ((rp.u3 <= axis_ratio::<T>() * rp.d31 && next_to_axis(rs)) || (small(rp) && small(rs)))
}

/// max(ε^(1/4), 1/64): the largest u3/(u3 − u1) of a rod "next to the axis" (`next_to_axis`).
fn axis_ratio<T: Real>() -> T {
    T::EPS.sqrt().sqrt().max(T::c(1.0 / 64.0))
}

/// 0 < u3 ≤ max(ε^(1/4), 1/64)(u3 − u1): the rod winds within a small radius of its axis
/// against the spread of its roots ([`prefer_state_roots`] for large parameters,
/// [`near_straight`] below them).
fn next_to_axis<T: Real>(r: &RootData<T>) -> bool {
    r.u3 > T::ZERO && r.u3 <= axis_ratio::<T>() * r.d31
}

/// Refine the small root δ⁻' of δ (δ + g1)(g2 − δ) = c4 from a direct estimate (the same two
/// fixed-point steps δ ← c4/((δ + g1)(g2 − δ)) as the frame's own refinement, ERRATA B14), only
/// where δ < (g1 ∧ g2)/4, where they contract.
fn refine_minus<T: Real>(direct: T, c4: T, g1: T, g2: T) -> T {
    let z = T::ZERO;
    let mut d = direct.max(z);
    if !(d < T::c(0.25) * g1.min(g2) && g1 > z && g2 > z) {
        return d;
    }
    for _ in 0..2 {
        let den = (d + g1) * (g2 - d);
        if den > z {
            d = c4 / den;
        }
    }
    d
}

/// The frame on the state's roots (applied wherever the rod is built on them; it matters near
/// θ = 0, a straight twisted rod perturbed, stable or not): the frame constants that [`Rod::with_frame`] makes from the rounded (λ, tP, a) — δ⁻ = 2 − a + u3,
/// δ⁻' = 2 − a + u2, λ − tP and the sign of tP − (a − u3)λ/2 for ψ(0) — are all of the size
/// θ² ≈ u3 while a and λ − tP carry an absolute rounding of ε: θ (and so the tangent and the
/// Kabsch rotation) would be off by √ε. From the state without cancellation instead:
/// 2 − a = |t − e_k|² − u0, so δ⁻ = |t − e_k|² + (u3 − u0), δ⁻' = |t − e_k|² + (u2 − u0) (then
/// refined by δ⁻'(δ⁻' + u3 − u2)(u2 − u1 − δ⁻') = 4(λ − tP)², ERRATA B14), λ − tP = m·(e_k − t),
/// tP − (a − u3)λ/2 = λδ⁻/2 − (λ − tP). They replace the frame's before its quotients are
/// fitted ([`RodFrame::fit_quotients`]: the ψ⁻ term (B5a), its per-period increment and ψ(0)
/// follow); ψ⁺ (δ⁺ ≈ 4) and the rest of the frame are kept. These are consistent
/// with the state's roots: 1 − z_θ(s*) = (δ⁻' + (u3 − u2) cn²)/2 = |t − e_k|²/2 exactly in the
/// unrefined form, so the canonical tangent at s* is the state's own.
fn theta_zero_constants<T: Real>(fr: &mut RodFrame<T>, dl: &Dimless<T>, g: &StateGaps<T>) {
    let z = T::ZERO;
    let rod = fr.rod();
    let (sing, r, lambda) = (rod.sing, rod.per.r, rod.lambda);
    let cm = dl.cm;
    let dminus = dl.w2 + g.v3;
    if sing.straight || sing.homoclinic || cm == z || !(dminus > z) {
        return;
    }
    let dmp = refine_minus(dl.w2 + g.v2, T::c(4.0) * cm * cm, r.d23, r.d21);
    fr.dminus_p = dmp;
    // ψ(0) = sign(g) π/2 with g = tP − (a − u3)λ/2, 0 where sin θ(0) = 0 (eq. 2.44, B16), g
    // in the form with the smaller terms: λδ⁻/2 − (λ − tP) (θ(0) near 0: δ⁻ and λ − tP small),
    // or (q + λu3)/2 with the state's q (θ(0) near π, where the first cancels: fuzz regression
    // moment-along-force-theta-near-pi-f32-1, f32 |m| = 83, whose frame came out turned by π
    // about e_k against its positions)
    let st0 = fr.dplus * (dmp + r.d23);
    let ld = lambda * dminus * T::HALF;
    let lu3 = lambda * r.u3;
    let g = if dl.q.abs() + lu3.abs() < T::TWO * (ld.abs() + cm.abs()) {
        (dl.q + lu3) * T::HALF
    } else {
        ld - cm
    };
    fr.psi0 = if !(st0 > z) {
        z
    } else if g < z {
        -T::FRAC_PI_2
    } else {
        T::FRAC_PI_2
    };
    fr.dminus = dminus;
    fr.lam_minus_tp = cm;
}

/// The straight rod u ≡ 0 at a = 2, tP = λ (coexisting with the homoclinic for |λ| < 2,
/// ERRATA C5): all roots 0 (only u3 = 0 is used: r(s) = (0, 0, s), frame turning about e_k).
fn straight_rod<T: Real>(lambda: T, tp: T, a: T) -> Rod<T> {
    let z = T::ZERO;
    let r = RootData {
        u1: z,
        u2: z,
        u3: z,
        d21: z,
        d23: z,
        d31: z,
        v1: a,
    };
    Rod::from_parts(lambda, tp, a, r, z)
}

/// s* from the state (module docs of `world`): sn, cn, dn of the reduced phase from u0 and u̇,
/// then F(Ψ | m) = sn R_F(cn², dn², 1) (DLMF 19.25.5). `None` when it is infinite (the
/// homoclinic at the axis, cn = dn = 0).
///
/// sn² = (u3 − u0)/(u3 − u2) and cn² = (u0 − u2)/(u3 − u2) come from the state's gaps v3, −v2,
/// u3 − u2 of its shifted cubic ([`StateGaps`]) far from the axis (u0 ≥ 64 max(1, u3 − u2)),
/// and wherever the rod is built on the state's roots (`on_state`: the gaps are then those of
/// the rod's own roots, without the rounding of u0 + v): u3 − u0 formed from the rounded u3
/// keeps only ulp(u0) of a gap that can be far smaller, and the elastic form's tangent at σ = 0
/// would miss the state's (host-tests world_ivp, "t, F, M tilted, nearly force-free").
/// Elsewhere the rod's roots.
fn s_star<T: Real>(
    rod: &Rod<T>,
    u0: T,
    udot: T,
    gaps: Option<StateGaps<T>>,
    on_state: bool,
) -> Option<T> {
    let z = T::ZERO;
    let one = T::ONE;
    let r = &rod.per.r;
    if rod.sing.straight || rod.sing.helix || !(r.d23 > z) || !(rod.per.c_psi > z) {
        return Some(z);
    }
    let (m, mc) = (rod.per.m, rod.per.mc);
    let clamp01 = |x: T| x.max(z).min(one);
    // far from the axis (u0 ≫ u3 − u2) or on the state's roots: the state's gaps, else the
    // rod's roots
    let far = u0 >= T::c(64.0) * r.d23.max(one);
    let (s2, c2) = match gaps {
        Some(g) if (far || on_state) && g.g32 > z => {
            (clamp01(g.v3 / g.g32), clamp01(-g.v2 / g.g32))
        }
        _ => (clamp01((r.u3 - u0) / r.d23), clamp01((u0 - r.u2) / r.d23)),
    };
    // p = sn cn dn = −u̇/(2 c_Ψ (u3 − u2))  (u̇ = −2 c_Ψ (u3 − u2) sn cn dn, eq. 2.34a)
    let p = -udot / (T::TWO * rod.per.c_psi * r.d23);
    let (sn, cn2) = if s2 <= c2 {
        // near s = 0 (u ≈ u3): sn from p, cn dn ≥ 1/2 there
        let cd = (c2 * (mc + m * c2)).sqrt();
        let sn = if cd > z { p / cd } else { z };
        let sn = sn.max(-one).min(one);
        (sn, one - sn * sn)
    } else {
        // near s = ±K/c_Ψ (u ≈ u2): cn² from p² = sn² cn² dn² = sn² cn² (m_c + m cn²)
        let q = p * p / s2;
        let den = mc + (mc * mc + T::c(4.0) * m * q).sqrt();
        let cn2 = if den > z {
            clamp01(T::TWO * q / den)
        } else {
            z
        };
        let sn = (one - cn2).sqrt();
        (if p < z { -sn } else { sn }, cn2)
    };
    let dn2 = mc + m * cn2;
    if !(cn2 > z || dn2 > z) {
        return None;
    }
    let f = sn * raw::carlson_rf(cn2, dn2, one);
    let s = f / rod.per.c_psi;
    if s.is_finite() {
        Some(s)
    } else {
        None
    }
}

impl<T: Real> Elastic<T> {
    /// The elastic world rod, or `None` when the force-free form applies (F = 0, μ̃ not
    /// finite, or parameters beyond [`param_limit`]).
    #[cfg(test)]
    pub(crate) fn new(
        k0: T,
        k3: T,
        frame0: [[T; 3]; 3],
        force: [T; 3],
        moment: [T; 3],
    ) -> Result<Option<Self>, WorldError> {
        Self::build(k0, k3, frame0, force, moment, Some, Option::as_mut, || {
            Ok(None)
        })
    }

    /// [`Elastic::new`] handing the rod to `elastic`, or calling `free` where the force-free
    /// form applies: the caller's value is made where the rod is (`WorldRod::from_state` builds
    /// the world rod itself there), not moved out through the layers of options and results.
    /// `inner` gives back the rod inside the caller's value (`Some` for every value `elastic`
    /// makes): the frame is fitted and the rigid transform filled in there.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn build<R>(
        k0: T,
        k3: T,
        frame0: [[T; 3]; 3],
        force: [T; 3],
        moment: [T; 3],
        elastic: impl FnOnce(Self) -> R,
        inner: impl FnOnce(&mut R) -> Option<&mut Self>,
        free: impl FnOnce() -> Result<R, WorldError>,
    ) -> Result<R, WorldError> {
        let z = T::ZERO;
        let f = norm(force);
        if !(f > z) {
            return free();
        }
        let mu = {
            let q = k0 / f;
            if q.is_finite() && q >= T::MIN_POSITIVE {
                q.sqrt()
            } else {
                k0.sqrt() / f.sqrt()
            }
        };
        let muf = {
            let q = k0 * f;
            if q.is_finite() && q >= T::MIN_POSITIVE {
                q.sqrt()
            } else {
                k0.sqrt() * f.sqrt()
            }
        };
        if !(mu.is_finite() && muf.is_finite()) {
            return free();
        }
        if !(mu >= T::MIN_POSITIVE) {
            // F so large against K0 that μ̃ underflows: σ/μ̃ is not representable.
            return Err(WorldError::Domain(DomainError::TooLarge {
                limit: param_limit::<T>().to_f64(),
            }));
        }
        let ek = scale(T::ONE / f, force);
        let ek = scale(T::ONE / norm(ek), ek);
        let b1 = crate::vec3::perpendicular(ek);
        let b2 = cross(ek, b1);
        let [_, _, t] = frame0;
        let m = scale(T::ONE / muf, moment);
        let Some(dl) = Self::dimless(m, t, ek, b1, b2) else {
            return free();
        };
        let lim = param_limit::<T>();
        if !(dl.lambda * dl.lambda <= lim && dl.tp.abs() <= lim && dl.a.abs() <= lim) {
            return free();
        }
        // for λ² + |tP| + u0 ≤ 64 the roots of the rounded (λ, tP, a) first: where the state's
        // roots cannot change the rod (`state_roots_unneeded`) they are not solved for
        let small_params = dl.lambda * dl.lambda + dl.tp.abs() + dl.u0 <= T::c(64.0);
        let canon = if small_params {
            Some(canonical_roots(dl.lambda, dl.tp, dl.a, dl.u0))
        } else {
            None
        };
        // the rod, the state's gaps and the frame's θ ≈ 0 constants from the state (if any)
        let (rod, gaps, theta0) = 'pick: {
            if let Some(Ok((a, rp, q))) = canon {
                if state_roots_unneeded(&rp, &dl) {
                    break 'pick (Rod::from_parts(dl.lambda, dl.tp, a, rp, q), None, None);
                }
            }
            let sr_full = state_roots(&dl);
            let sr = sr_full.map(|(r, _)| r);
            let gaps = sr_full.map(|(_, g)| g);
            // on the state's roots, the frame's θ ≈ 0 constants from the state too
            // (`theta_zero_constants`: consistent with those roots, and accurate near θ = 0;
            // near the unstable straight twisted rod, whose states near the homoclinic's bottom
            // take this path: host-tests world_ivp, "t, F, M aligned")
            let mut on_state = false;
            let rod = match sr {
                // the state on the axis with no transverse motion (u3 ≤ 0 or subnormal by its own
                // cubic): the straight rod through it
                Some(r) if r.u3 == z => {
                    crate::domain::check_inputs(dl.lambda, dl.tp, dl.a)?;
                    straight_rod(dl.lambda, dl.tp, dl.a)
                }
                Some(r) if prefer_state_roots(&r, &dl) => {
                    crate::domain::check_inputs(dl.lambda, dl.tp, dl.a)?;
                    on_state = true;
                    Rod::from_parts(dl.lambda, dl.tp, dl.a, r, dl.q)
                }
                _ => {
                    let canon =
                        canon.unwrap_or_else(|| canonical_roots(dl.lambda, dl.tp, dl.a, dl.u0));
                    match (canon, sr) {
                        (Ok((a, rp, q)), _) => Rod::from_parts(dl.lambda, dl.tp, a, rp, q),
                        // beyond the a_Min clamp, the state's own roots (always real) still give
                        // the rod
                        (Err(WorldError::Domain(DomainError::BelowMinimum { .. })), Some(r)) => {
                            Rod::from_parts(dl.lambda, dl.tp, dl.a, r, dl.q)
                        }
                        (Err(e), _) => return Err(e),
                    }
                }
            };
            // near a straight rod (u2, u3, u0 all near 0 against u3 − u1) the state's roots, with
            // the frame's θ ≈ 0 constants from the state too (see `near_straight`)
            let (rod, theta0) = match (sr, gaps) {
                (Some(r), Some(g)) if near_straight(&rod.per.r, &r, &dl) => {
                    (Rod::from_parts(dl.lambda, dl.tp, dl.a, r, dl.q), Some(g))
                }
                _ => (rod, if on_state { gaps } else { None }),
            };
            (rod, gaps, theta0)
        };
        Self::place(
            rod,
            &dl,
            (k0, k3),
            frame0,
            moment,
            mu,
            (b1, b2, ek),
            gaps,
            theta0,
            elastic,
            inner,
        )
    }

    /// The rigid placement of a canonical rod on the state: s*, the rotation about e_k, φE(0).
    #[allow(clippy::too_many_arguments)]
    fn place<R>(
        mut rod: Rod<T>,
        dl: &Dimless<T>,
        (k0, k3): (T, T),
        frame0: [[T; 3]; 3],
        moment: [T; 3],
        mu: T,
        basis: ([T; 3], [T; 3], [T; 3]),
        gaps: Option<StateGaps<T>>,
        theta0: Option<StateGaps<T>>,
        elastic: impl FnOnce(Self) -> R,
        inner: impl FnOnce(&mut R) -> Option<&mut Self>,
    ) -> Result<R, WorldError> {
        let z = T::ZERO;
        let (b1, b2, ek) = basis;
        let [d1, _, _] = frame0;
        let s_star = match s_star(&rod, dl.u0, dl.udot, gaps, theta0.is_some()) {
            Some(s) => s,
            None => {
                // the homoclinic would need s* = ±∞: the state is on the coexisting straight rod
                let (l, tp, a) = rod.params();
                rod = straight_rod(l, tp, a);
                z
            }
        };
        let k0k3 = k0 / k3;
        Rod::frame_inputs(k0k3, z)?;
        // the caller's value made first, with the rod's frame not yet fitted: the quotients are
        // fitted and the rigid transform filled in where they stay (one move of the frame into
        // it, none of the world rod afterwards)
        let frame = rod.frame_unfitted(k0k3, z);
        let mut res = Ok(elastic(Elastic {
            ff_state: FfState {
                k0,
                k3,
                frame0,
                moment,
            },
            anchor: None,
            sigma_f: mu * (T::TWO * T::EPS).sqrt(),
            frame,
            mu,
            s_star,
            rc0: [z; 3],
            ei: [z; 3],
            ej: [z; 3],
            ek,
            cd: T::ONE,
            sd: z,
        }));
        let Some(e) = res.as_mut().ok().and_then(inner) else {
            // not reached: `inner` gives back the rod that `elastic` was given
            return res;
        };
        let fr = &mut e.frame;
        if let Some(g) = &theta0 {
            theta_zero_constants(fr, dl, g);
        }
        fr.fit_quotients();
        let (rc0, [dc1, _, tc]) = match fr.position_frame(s_star) {
            Ok(v) => v,
            Err(err) => {
                res = Err(err.into());
                return res;
            }
        };
        // 2D Kabsch about e_k on r⊥ and t⊥ (canonical (x, y) against world (b1, b2))
        let [rx, ry, _] = rc0;
        let [tx, ty, _] = tc;
        let (wrx, wry) = dl.r_perp;
        let (wtx, wty) = dl.t_perp;
        let cr = (rx * wry - ry * wrx) + (tx * wty - ty * wtx);
        let dt = (rx * wrx + ry * wry) + (tx * wtx + ty * wty);
        // cr and dt vanish together as r⊥, t⊥ → 0 (t ∥ F ∥ M): as subnormals their quotients
        // by h keep only a few bits and ca² + sa² drifts from 1 (7e-5 in f32 at 1e-41, a frame
        // off orthonormal by 600 ε); an exact power-of-two scale brings them into range first
        let (cr, dt) = if cr.abs().max(dt.abs()) < T::MIN_POSITIVE / T::EPS {
            let big = T::ONE / (T::EPS * T::EPS);
            (cr * big, dt * big)
        } else {
            (cr, dt)
        };
        let h = cr.hypot(dt);
        let (ca, sa) = if h > z && h.is_finite() {
            (dt / h, cr / h)
        } else {
            (T::ONE, z)
        };
        let ei = crate::vec3::add(scale(ca, b1), scale(sa, b2));
        let ej = sub(scale(ca, b2), scale(sa, b1));
        // φE(0): the turn about t from the canonical d1 (turned by R) to the given d1
        let w1 = combine(dc1, ei, ej, ek);
        let w3 = combine(tc, ei, ej, ek);
        let w2 = cross(w3, w1);
        let (x, y) = (dot(d1, w1), dot(d1, w2));
        let hd = x.hypot(y);
        let (cd, sd) = if hd > z && hd.is_finite() {
            (x / hd, y / hd)
        } else {
            (T::ONE, z)
        };
        let rr = &fr.rod().per.r;
        // far from the axis, or far from the canonical origin: r_c(s*) has z ≈ s*, and
        // s* + σ/μ̃ keeps only ulp(s*) of σ/μ̃ (fuzz finding aligned-critical-twist-position-
        // jump-f32-1: f32 s* = 3.5e8, half the period of a rod within 6e-8 μ̃ of its axis, so
        // r(σ) stood still for 32 μ̃ and then jumped by 32 μ̃); the addition theorems take σ/μ̃
        // apart from s*
        if rr.u2 >= T::c(64.0) * rr.d23.max(T::ONE) || s_star.abs() >= T::c(64.0) {
            e.anchor = Anchor::new(fr.rod(), s_star);
        }
        e.rc0 = rc0;
        e.ei = ei;
        e.ej = ej;
        e.cd = cd;
        e.sd = sd;
        res
    }

    fn dimless(m: [T; 3], t: [T; 3], ek: [T; 3], b1: [T; 3], b2: [T; 3]) -> Option<Dimless<T>> {
        let lambda = dot(m, ek);
        let (mb1, mb2) = (dot(m, b1), dot(m, b2));
        let u0 = mb1 * mb1 + mb2 * mb2;
        let tz = dot(t, ek);
        let (tb1, tb2) = (dot(t, b1), dot(t, b2));
        let tp = dot(m, t);
        let a = T::TWO * tz + u0;
        // r⊥ = m⊥ × e_k = (m·b2) b1 − (m·b1) b2
        let udot = T::TWO * (mb2 * tb1 - mb1 * tb2);
        // ü = 2(|ṙ⊥|² + r⊥·r̈⊥), r̈ = m × t (eq. 2.22: r̈ = M × ṙ)
        let rp = cross(m, ek);
        let uddot = T::TWO * ((tb1 * tb1 + tb2 * tb2) + dot(rp, cross(m, t)));
        let q = T::TWO * (mb1 * tb1 + mb2 * tb2) - lambda * u0;
        // d = e_k − t: its part along t is −|d|²/2 for unit vectors, but the rounding of the
        // normalizations puts ε there, and m·d would carry |m| ε; with m = tP t + m_t (m_t ⟂ t),
        // λ − tP = m·d = −tP |d|²/2 + m_t·d has no such term (m_t·d: error ε |d| |m|)
        let ekt = sub(ek, t);
        let w2 = dot(ekt, ekt);
        let m_t = sub(m, scale(tp, t));
        let cm = dot(m_t, ekt) - tp * w2 * T::HALF;
        let all = lambda.is_finite()
            && tp.is_finite()
            && a.is_finite()
            && udot.is_finite()
            && uddot.is_finite()
            && q.is_finite();
        if !all {
            return None;
        }
        Some(Dimless {
            lambda,
            tp,
            a,
            u0,
            udot,
            r_perp: (mb2, -mb1),
            t_perp: (tb1, tb2),
            tz,
            uddot,
            q,
            w2,
            cm,
        })
    }

    pub(crate) fn params(&self) -> (T, T, T) {
        self.frame.rod().params()
    }

    /// s = s* + σ/μ̃ and the part of σ/μ̃ that the sum lost to rounding, σ/μ̃ − (s − s*)
    /// (s − s* exact by Sterbenz where |σ/μ̃| ≤ |s*|; beyond, both are of the size of σ/μ̃
    /// and the loss is its own rounding). Where no anchor applies and |s*| ≫ 1 — a state next
    /// to the homoclinic's axis, m = 1, where the canonical rod takes s* ~ 1/√ε to leave it
    /// (fuzz finding aligned-critical-twist-position-steps-f64-1: s* = −9.1e8, the positions
    /// moving in steps of ulp(s*) μ̃ = 2^-23 μ̃) — the displacement adds the loss back to first
    /// order along the tangent (the second-order term is below κ·ulp(s*)²); the loss is taken
    /// as 0 below |s*| = 64 (the anchor's threshold), where it is under 64 ε.
    fn s_split(&self, sigma: T) -> Result<(T, T), WorldError> {
        let s = self.s_of(sigma)?;
        // below |s*| = 64 the loss is under 64 ε: within the position budget, not added
        // (the positions there stay those of the plain sum)
        let lost = if self.s_star.abs() >= T::c(64.0) {
            sigma / self.mu - (s - self.s_star)
        } else {
            T::ZERO
        };
        Ok((s, lost))
    }

    /// s* + σ/μ̃
    fn s_of(&self, sigma: T) -> Result<T, WorldError> {
        let s = self.s_star + sigma / self.mu;
        if s.is_finite() {
            Ok(s)
        } else {
            Err(WorldError::Eval(crate::EvalError::NotFinite))
        }
    }

    fn rotate(&self, v: [T; 3]) -> [T; 3] {
        combine(v, self.ei, self.ej, self.ek)
    }

    /// μ̃ R (r_c(s) − r_c(s*)) with the loss of [`Elastic::s_split`] added back along the
    /// canonical unit tangent `tc` at s.
    fn disp_from(&self, sigma: T, rc: [T; 3], lost: T, tc: [T; 3]) -> [T; 3] {
        if sigma == T::ZERO {
            return [T::ZERO; 3];
        }
        let d = sub(rc, self.rc0);
        let d = if lost == T::ZERO {
            d
        } else {
            crate::vec3::add(d, scale(lost, tc))
        };
        scale(self.mu, self.rotate(d))
    }

    fn frame_from(&self, d: [[T; 3]; 3]) -> [[T; 3]; 3] {
        let [a, b, t] = d;
        let (a, b, t) = (self.rotate(a), self.rotate(b), self.rotate(t));
        // turn by δ about d3: d1 ← cos δ d1 + sin δ d2, d2 ← cos δ d2 − sin δ d1
        let d1 = crate::vec3::add(scale(self.cd, a), scale(self.sd, b));
        let d2 = sub(scale(self.cd, b), scale(self.sd, a));
        [d1, d2, t]
    }

    /// The displacement where a form more accurate than differencing r_c applies: the direct
    /// displacement from s* ([`Elastic::disp_direct`], far from the canonical axis) for
    /// |σ| > σ_d, else the force-free one. Error models: the differenced elastic form's position
    /// error is about ε μ̃ max(1, √u3) (differences of canonical points of size √u3; unit test
    /// `near_force_free_agrees`), the direct form's
    /// about ε μ̃ max(1, |σ|/μ̃), the neglect of F costs F|σ|³/(6K0) = |σ|³/(6μ̃²): the
    /// force-free form is used up to σ_p (differenced) or σ_d (direct).
    fn near(&self, sigma: T) -> Option<[T; 3]> {
        // the direct displacement has no ε μ̃ √u3 error: the force-free form only where its
        // neglect of F is below ε μ̃
        if !self.within_cbrt(sigma, Self::c_d()) {
            if let Some(d) = self.disp_direct(sigma) {
                return Some(d);
            }
        }
        if self.within_cbrt(sigma, self.c_p()) {
            self.force_free().map(|f| f.displacement(sigma))
        } else {
            None
        }
    }

    /// σ_p = μ̃ c_p^(1/3), c_p = 6 ε max(1, √u3): force-free positions for |σ| ≤ σ_p.
    fn c_p(&self) -> T {
        T::c(6.0) * T::EPS * self.frame.rod().per.r.u3.sqrt().max(T::ONE)
    }

    /// σ_d = μ̃ c_d^(1/3), c_d = 6 ε: where the direct displacement ([`Elastic::disp_direct`])
    /// applies, the force-free positions are used only for |σ| ≤ σ_d (its error is ε μ̃ there).
    fn c_d() -> T {
        T::c(6.0) * T::EPS
    }

    /// |σ| ≤ μ̃ c^(1/3) (c ≥ 6ε): first by (|σ|/μ̃)³ against 2c, which decides every σ not
    /// within a factor 2^(1/3) of the threshold without the cube root (the rounding of the
    /// cube, of the quotient and of μ̃ c^(1/3) is a few ε against that factor), then as
    /// written.
    fn within_cbrt(&self, sigma: T, c: T) -> bool {
        let x = sigma.abs() / self.mu;
        if x * x * x > T::TWO * c {
            return false;
        }
        sigma.abs() <= self.mu * c.cbrt()
    }

    /// The force-free rod from the state at σ = 0 (`None` when |M|/K0 overflows).
    fn force_free(&self) -> Option<ForceFree<T>> {
        let f = &self.ff_state;
        ForceFree::new(f.k0, f.k3, f.frame0, f.moment).ok()
    }

    /// The force-free frame where it is the more accurate one: elastic frame error about ε
    /// (the tangent's ρφ̇ and the frame's δ⁻' have cancellation-free forms, and far from the
    /// axis the rod is on the state's roots), neglect of F about F σ²/(2K0) = σ²/(2μ̃²): they
    /// cross at σ_f = μ̃ √(2ε).
    fn near_frame(&self, sigma: T) -> Option<[[T; 3]; 3]> {
        if sigma.abs() <= self.sigma_f {
            self.force_free().map(|f| f.frame(sigma))
        } else {
            None
        }
    }

    pub(crate) fn displacement(&self, sigma: T) -> Result<[T; 3], WorldError> {
        if let Some(d) = self.near(sigma) {
            return Ok(d);
        }
        self.displacement_elastic(sigma)
    }

    /// The closed-form displacement only (no near-σ switch).
    pub(crate) fn displacement_elastic(&self, sigma: T) -> Result<[T; 3], WorldError> {
        if let Some(d) = self.disp_direct(sigma) {
            return Ok(d);
        }
        let (s, lost) = self.s_split(sigma)?;
        let rod = self.frame.rod();
        if lost == T::ZERO {
            let rc = rod.position(s)?;
            return Ok(self.disp_from(sigma, rc, lost, [T::ZERO; 3]));
        }
        // the frame's d3 as the tangent, as `displacement_frame` takes it: `position` and
        // `state` then agree bit for bit (the canonical r'(s) differs from d3 by rounding)
        let (pos, [_, _, d3]) = self.frame.position_frame(s)?;
        Ok(self.disp_from(sigma, pos, lost, d3))
    }

    /// The displacement from the anchor s* by the addition theorems
    /// ([`Anchor::displacement`], anchored once at s*): no difference of two canonical points of size √u0
    /// (nearly force-free states, where the axis is far from the rod). `None` where that form
    /// does not apply; the caller then differences r_c(s* + σ/μ̃) − r_c(s*).
    fn disp_direct(&self, sigma: T) -> Option<[T; 3]> {
        if sigma == T::ZERO {
            return Some([T::ZERO; 3]);
        }
        let a = self.anchor.as_ref()?;
        let delta = sigma / self.mu;
        let d = a.displacement(self.frame.rod(), delta)?;
        Some(scale(self.mu, self.rotate(d)))
    }

    pub(crate) fn tangent(&self, sigma: T) -> Result<[T; 3], WorldError> {
        if let Some([_, _, t]) = self.near_frame(sigma) {
            return Ok(t);
        }
        // the frame's d3 (unit by construction), not the canonical r'(s): on the state's roots
        // (far from the axis, near a straight rod) r'(s) mixes those roots with the rounded
        // (λ, tP, a), and its norm is off 1 by their disagreement (module docs of `world`)
        let s = self.s_of(sigma)?;
        let [_, _, t] = self.frame.frame(s)?;
        Ok(self.rotate(t))
    }

    /// The closed-form frame only (no near-σ switch).
    #[cfg(test)]
    pub(crate) fn frame_elastic(&self, sigma: T) -> Result<[[T; 3]; 3], WorldError> {
        let s = self.s_of(sigma)?;
        Ok(self.frame_from(self.frame.frame(s)?))
    }

    pub(crate) fn frame(&self, sigma: T) -> Result<[[T; 3]; 3], WorldError> {
        if let Some(d) = self.near_frame(sigma) {
            return Ok(d);
        }
        let s = self.s_of(sigma)?;
        Ok(self.frame_from(self.frame.frame(s)?))
    }

    pub(crate) fn displacement_frame(&self, sigma: T) -> Result<([T; 3], [[T; 3]; 3]), WorldError> {
        match (self.near(sigma), self.near_frame(sigma)) {
            (Some(d), Some(f)) => return Ok((d, f)),
            (Some(d), None) => return Ok((d, self.frame(sigma)?)),
            _ => {}
        }
        let (s, lost) = self.s_split(sigma)?;
        let (pos, fd) = self.frame.position_frame(s)?;
        let d = match self.disp_direct(sigma) {
            Some(d) => d,
            // the frame's d3 is the unit tangent
            None => {
                let [_, _, d3] = fd;
                self.disp_from(sigma, pos, lost, d3)
            }
        };
        Ok((d, self.frame_from(fd)))
    }
}
