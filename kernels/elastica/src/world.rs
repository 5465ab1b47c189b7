//! Rods in the world: from the mechanical state at one point of a rod — position, section
//! frame, internal force F and moment M, stiffnesses K0 (bending) and K3 (twisting), all in the
//! user's world frame and physical units — to the whole equilibrium shape, and back (the state,
//! loads included, at any arc length σ).
//!
//! # The initial-value map (paper Sec. II A–C, eq. 2.9–2.22, ERRATA B2, B19, B20)
//!
//! With F = |F| > 0, e_k = F/F, the unit length μ̃ = √(K0/F) (eq. 2.21) and the dimensionless
//! moment m = M/(μ̃F) = M/√(K0 F):
//!
//! - λ = m·e_k (eq. 2.15), tP = m·t (eq. 2.16), a = 2 e_k·t + |m⊥|² (eq. 2.17),
//!   m⊥ = m − (m·e_k) e_k.
//! - Canonical position off the axis: M = e_k × r + λ e_k (eq. 2.22) gives r⊥ = m⊥ × e_k, so
//!   u0 = ρ² = |m⊥|², and the state is the canonical rod's at the abscissa s* where u(s*) = u0
//!   with the sign of u̇ = 2 r⊥·t, turned about e_k.
//! - s*: with u = u2 + (u3 − u2) cn²(c_Ψ s | m) (eq. 2.34a), sn² = (u3 − u0)/(u3 − u2),
//!   cn² = (u0 − u2)/(u3 − u2) and p = sn cn dn = −u̇/(2c_Ψ(u3 − u2)), the smaller of sn, cn is
//!   taken from p (well conditioned at the turning points); then s* = sn R_F(cn², dn², 1)/c_Ψ
//!   (DLMF 19.25.5), |s*| ≤ K/c_Ψ. Helices and straight rods: s* = 0.
//! - Rotation R about e_k: the 2D rotation aligning the canonical r⊥(s*), t⊥(s*) with the world
//!   ones (2D Kabsch, angle = atan2(Σ cross, Σ dot)), 0 where both vanish.
//! - Translation: r(σ) = r0 + μ̃ R (r_c(s* + σ/μ̃) − r_c(s*)), so r(0) = r0 exactly.
//! - Frame: the canonical frame at s* with φE(0) = 0, turned by R, then about t by the angle δ
//!   from its d1 to the given d1 (φE(0) = δ, eq. 2.3). The tangent is its d3 (unit by
//!   construction): on the state's roots the canonical r'(s) mixes those roots with the rounded
//!   (λ, tP, a) and misses |t| = 1 by their disagreement.
//! - Loads: F is constant; M(σ) = M0 + F × (r(σ) − r0) (eq. 2.9b–2.10).
//!
//! At the singular places:
//! - Near a helix (u3 − u2 ≤ ε^(1/4) u3), near a homoclinic with the point at its bottom and
//!   near a straight rod (u3 ≤ max(ε^(1/4), 1/64)(u3 − u1)) the rounded (λ, tP, a) fix the close
//!   pair of roots only to √ε; there the roots come from the state, p3(u0 + v) = u̇² + 2ü v +
//!   (4t_z − u0 − λ²) v² − v³ with ü = 2(|t⊥|² + r⊥·(m × t)) (the exact Taylor form of the
//!   cubic), and near θ = 0 the frame constants too, with d = e_k − t: δ⁻ = |d|² + (u3 − u0),
//!   δ⁻' = |d|² + (u2 − u0) (ERRATA B14), λ − tP = (m − tP t)·d − tP|d|²/2.
//! - Where the state's cubic has a negligible constant term, −u̇² with u̇² ≤ ε m³ (m its other
//!   roots' smaller gap; the state at a turning point, or on the force's axis with u̇²
//!   subnormal), it is solved with the exact root 0, moved to −u̇²/p3'(u0) by one Newton step.
//! - A computed a a few ulps below a_Min (helices, straight rods) is clamped to a_Min when
//!   a ≥ a_Min − 64 ε (4 + u0 + λ² + tP²); below that `Domain(BelowMinimum)`.
//! - At a = 2, tP = λ, |λ| < 2 the straight rod coexists with the homoclinic (ERRATA C5): a
//!   state on the axis with t = e_k is the straight rod.
//! - Far from the canonical axis (u2 ≥ 64 max(1, u3 − u2): large |m|) positions are not
//!   differenced: the displacement from s* comes from the addition theorems on the theta
//!   representation (module `displacement`), φ̇(0) from (tP − λ(a − u3)/2)/u3 (eq. 2.25b at
//!   u = u3).
//!
//! # Force-free rods
//!
//! When F = 0, or μ̃ is not finite, or the dimensionless parameters exceed
//! [`crate::param_limit`], the force-free solution is used. With F = 0 the moment is constant
//! (eq. 2.8b) and t' = (M × t)/K0: t precesses about M̂ at ω = |M|/K0. With c = M̂·t0,
//! t⊥ = t0 − c M̂:
//!
//! - t(σ) = c M̂ + t⊥ cos ωσ + (M̂ × t⊥) sin ωσ,
//! - r(σ) = r0 + c σ M̂ + t⊥ S1(σ) + (M̂ × t⊥) S2(σ), S1 = σ sinc(ωσ),
//!   S2 = σ sin(ωσ/2) sinc(ωσ/2) (no cancellation): a helix of radius |t⊥|/ω and pitch 2πc/ω,
//! - d_i(σ) = R_M̂(ωσ) R_t0(βσ) d_i(0), β = (M·t)(1/K3 − 1/K0): the Darboux vector
//!   Ω = M/K0 + β t (ERRATA B20).
//!
//! Near σ = 0 an elastic rod uses the force-free form where it is the more accurate: positions
//! for |σ| ≤ μ̃ (6ε max(1, √u3))^(1/3) (μ̃ (6ε)^(1/3) with the direct displacement), frames for
//! |σ| ≤ μ̃ (2ε)^(1/2): the closed form's rounding (ε μ̃ √u3, ε) against the neglect of F
//! (|σ|³/(6μ̃²), σ²/(2μ̃²)). The loads of a force-free rod are the given F and M.
//!
//! # Tolerances
//!
//! TOL = √ε of T: |t0| < TOL is `ZeroTangent`, ||t0| − 1| > TOL `NonUnitTangent`, otherwise t0
//! is normalized; d1 must satisfy ||d1| − 1| ≤ TOL and |d1·t| ≤ TOL (`NonOrthonormalFrame`) and
//! is then projected ⟂ t and normalized. Without a d1, the world axis least aligned with t0
//! (the first on ties), projected ⟂ t0 and normalized, is d1; d2 = t0 × d1.
//!
//! Accuracy: docs/accuracy.md, rows "world position", "world frame", "world moment",
//! "world lambda", "world tP", "world a" (against an MPFR integration of the world-frame
//! Kirchhoff equations, host-tests `world_ivp`; budget 64 ε μ̃ max(1, |σ|/μ̃)).
//!
//! ```
//! use elastica::{Stiffness, WorldRod};
//! let k = Stiffness { k0: 2.0f64, k3: 1.5 };
//! // base at the origin, tangent along z, a tip force with a lateral part, a bending moment
//! let rod = WorldRod::from_state(k, [0.0; 3], [0.0, 0.0, 1.0], None,
//!                                [0.5, 0.0, -1.0], [0.0, 0.3, 0.1])?;
//! let s0 = rod.state(0.0)?;
//! assert!((s0.frame[2][2] - 1.0).abs() < 1e-14 && s0.moment == [0.0, 0.3, 0.1]);
//! let tip = rod.position(1.0)?;
//! assert!(tip[2] > 0.5 && tip[2] < 1.0);
//! # Ok::<(), elastica::WorldError>(())
//! ```
use crate::error::{DomainError, EvalError};
use crate::frame::FrameError;
use elastica_real::Real;

pub(crate) mod bvp;
mod displacement;
mod force_free;
mod ivp;
#[cfg(test)]
mod tests;
use crate::vec3 as vec;

use force_free::ForceFree;
use ivp::Elastic;
use vec::{cross, dot, finite, norm, scale, sub};

/// Bending K0 and twisting K3 rigidity (N·m²), both finite and > 0.
///
/// ```
/// let k = elastica::Stiffness { k0: 1.0f32, k3: 0.8 };
/// assert!(k.k0 > k.k3);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stiffness<T> {
    /// Bending rigidity K0 = K1 = K2 (N·m²).
    pub k0: T,
    /// Twisting rigidity K3 (N·m²).
    pub k3: T,
}

/// The mechanical state at one point, world frame, physical units.
///
/// ```
/// use elastica::{Stiffness, WorldRod};
/// let k = Stiffness { k0: 1.0f64, k3: 1.0 };
/// let r = WorldRod::from_state(k, [1.0, 2.0, 3.0], [1.0, 0.0, 0.0], Some([0.0, 1.0, 0.0]),
///                              [0.0, 0.0, 2.0], [0.1, 0.0, 0.0]).unwrap();
/// let s = r.state(0.0).unwrap();
/// assert_eq!(s.position, [1.0, 2.0, 3.0]);
/// assert_eq!(s.force, [0.0, 0.0, 2.0]);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WorldState<T> {
    /// Position of the centre line (m).
    pub position: [T; 3],
    /// Rows d1, d2, d3 of the section frame (d3 = unit tangent).
    pub frame: [[T; 3]; 3],
    /// Internal force F (N), constant along the rod.
    pub force: [T; 3],
    /// Internal moment M (N·m) at this point.
    pub moment: [T; 3],
}

/// Why [`WorldRod::from_state`] refused a state, or an evaluation failed.
///
/// ```
/// use elastica::{Stiffness, WorldError, WorldRod};
/// let k = Stiffness { k0: 1.0f64, k3: 1.0 };
/// let e = WorldRod::from_state(k, [0.0; 3], [0.0, 0.0, 2.0], None, [0.0; 3], [0.0; 3]);
/// assert_eq!(e.err(), Some(WorldError::NonUnitTangent));
/// ```
///
/// `PartialEq` only (not `Eq`): [`DomainError`] carries an `f64` (a_Min).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum WorldError {
    /// An input (or σ) is NaN or infinite, or a derived quantity (|M|/K0, the world point at σ)
    /// overflows.
    NotFinite,
    /// k0 ≤ 0 or k3 ≤ 0.
    NonPositiveStiffness,
    /// |t0| below TOL = √ε (no direction).
    ZeroTangent,
    /// ||t0| − 1| > TOL (within TOL the tangent is normalized).
    NonUnitTangent,
    /// d1 not unit or not ⟂ t0 within TOL.
    NonOrthonormalFrame,
    /// The canonical rod could not be built (the state's (λ, tP, a) outside the domain beyond
    /// the documented clamp, or too large for the precision).
    Domain(DomainError),
    /// The frame could not be built (K0/K3 overflows).
    Frame(FrameError),
    /// Evaluation failed (the canonical abscissa s* + σ/μ̃ is not finite).
    Eval(EvalError),
}

impl core::fmt::Display for WorldError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            WorldError::NotFinite => f.write_str("an input is NaN or infinite (or overflows)"),
            WorldError::NonPositiveStiffness => f.write_str("k0 and k3 must be > 0"),
            WorldError::ZeroTangent => f.write_str("the tangent has (nearly) zero length"),
            WorldError::NonUnitTangent => {
                f.write_str("the tangent is not a unit vector (beyond sqrt(eps))")
            }
            WorldError::NonOrthonormalFrame => f.write_str(
                "d1 is not a unit vector perpendicular to the tangent (beyond sqrt(eps))",
            ),
            WorldError::Domain(e) => write!(f, "canonical rod: {e}"),
            WorldError::Frame(e) => write!(f, "frame: {e}"),
            WorldError::Eval(e) => write!(f, "evaluation: {e}"),
        }
    }
}

impl core::error::Error for WorldError {}

impl From<DomainError> for WorldError {
    fn from(e: DomainError) -> Self {
        WorldError::Domain(e)
    }
}

impl From<FrameError> for WorldError {
    fn from(e: FrameError) -> Self {
        WorldError::Frame(e)
    }
}

impl From<EvalError> for WorldError {
    fn from(e: EvalError) -> Self {
        WorldError::Eval(e)
    }
}

/// The two shapes a world rod can take.
#[derive(Clone, Copy, Debug, PartialEq)]
// no alloc: the elastic variant (a whole RodFrame) is stored inline by design
#[allow(clippy::large_enum_variant)]
enum Shape<T> {
    Elastic(Elastic<T>),
    ForceFree(ForceFree<T>),
}

/// A rod placed in the world: built from the state at one point (initial-value problem),
/// evaluated at arc length σ (metres) from that point, in world coordinates and physical units.
///
/// See the module docs above ([`crate::WorldRod::from_state`]) for the formulas. Accuracy: the
/// canonical rod's scaled by μ̃, plus the rounding of the map itself (a few ε of |m| in λ, tP,
/// a); at σ = 0 the inputs come back to rounding (position exactly). docs/accuracy.md, rows
/// "world …" (against the world-frame Kirchhoff ODE, host-tests `world_ivp`).
///
/// ```
/// use elastica::{Stiffness, WorldRod};
/// let k = Stiffness { k0: 1.0f32, k3: 1.0 };
/// let r = WorldRod::from_state(k, [0.0; 3], [0.0, 1.0, 0.0], None, [0.0, 0.0, 1.0],
///                              [0.2, 0.0, 0.3]).unwrap();
/// assert!(r.unit_length() == Some(1.0) && r.params().is_some());
/// let t = r.tangent(2.0).unwrap();
/// assert!(((t[0] * t[0] + t[1] * t[1] + t[2] * t[2]).sqrt() - 1.0).abs() < 1e-5);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WorldRod<T> {
    shape: Shape<T>,
    r0: [T; 3],
    force: [T; 3],
    moment: [T; 3],
}

/// TOL = √ε of T.
fn tol<T: Real>() -> T {
    T::EPS.sqrt()
}

/// Validated, normalized tangent and d1 (see the module docs for the tolerances).
fn unit_frame<T: Real>(tangent: [T; 3], d1: Option<[T; 3]>) -> Result<[[T; 3]; 3], WorldError> {
    let tl = tol::<T>();
    let n = norm(tangent);
    if !(n >= tl) {
        return Err(WorldError::ZeroTangent);
    }
    if !((n - T::ONE).abs() <= tl) {
        return Err(WorldError::NonUnitTangent);
    }
    let t = scale(T::ONE / n, tangent);
    let d1 = match d1 {
        Some(d) => {
            let dn = norm(d);
            if !((dn - T::ONE).abs() <= tl && dot(d, t).abs() <= tl) {
                return Err(WorldError::NonOrthonormalFrame);
            }
            let p = sub(d, scale(dot(d, t), t));
            let pn = norm(p);
            if !(pn > T::ZERO) {
                return Err(WorldError::NonOrthonormalFrame);
            }
            scale(T::ONE / pn, p)
        }
        None => vec::perpendicular(t),
    };
    Ok([d1, cross(t, d1), t])
}

impl<T: Real> WorldRod<T> {
    /// Initial-value constructor: the rod whose state at one point is `position` r0 (m),
    /// unit `tangent` t0, section direction `d1` (⟂ t0; `None`: the deterministic choice of the
    /// module docs), internal `force` F (N) and `moment` M (N·m), with `stiffness` K0, K3.
    ///
    /// Formula: λ = m·e_k, tP = m·t, a = 2e_k·t + |m⊥|² with m = M/√(K0F) (eq. 2.15–2.17), the
    /// abscissa s* = sn R_F(cn², dn², 1)/c_Ψ where u = |m⊥|² and sign(u̇) = sign(t·(m⊥ × e_k)),
    /// the rotation about e_k by 2D Kabsch on r⊥, t⊥, the translation fixing r0, and φE(0) from
    /// d1; the force-free helix when F = 0 or the scaling overflows (module docs).
    ///
    /// Domain: finite inputs; k0, k3 > 0; |t0| within TOL = √ε of 1; d1 unit and ⟂ t0 within TOL.
    /// Errors: `NotFinite`, `NonPositiveStiffness`, `ZeroTangent`, `NonUnitTangent`,
    /// `NonOrthonormalFrame`, `Domain(..)` (beyond the documented a_Min clamp), `Frame(..)`.
    ///
    /// Cost: one root solve and the rod precompute (a second solve, of the state's own cubic,
    /// only near the helix, homoclinic, axis and straight sets and for large parameters, where
    /// its roots may be the ones built on), the frame constants and its two Cayley–Klein
    /// quotients (ζ's are never made), one R_F for s*, one canonical evaluation (position and
    /// frame at s*). The force-free rod used next to σ = 0 is made only where σ asks for it.
    ///
    /// ```
    /// use elastica::{Stiffness, WorldRod};
    /// let k = Stiffness { k0: 1.0f64, k3: 2.0 };
    /// // no force: a helix about the moment (here a circle of radius K0/|M| = 2 in the xy-plane)
    /// let r = WorldRod::from_state(k, [0.0; 3], [1.0, 0.0, 0.0], None, [0.0; 3],
    ///                              [0.0, 0.0, 0.5]).unwrap();
    /// assert!(r.params().is_none());
    /// let p = r.position(core::f64::consts::PI * 2.0).unwrap(); // half a turn
    /// assert!(p[0].abs() < 1e-15 && (p[1] - 4.0).abs() < 1e-15);
    /// ```
    pub fn from_state(
        stiffness: Stiffness<T>,
        position: [T; 3],
        tangent: [T; 3],
        d1: Option<[T; 3]>,
        force: [T; 3],
        moment: [T; 3],
    ) -> Result<Self, WorldError> {
        let Stiffness { k0, k3 } = stiffness;
        let d1_ok = d1.is_none_or(finite);
        if !(k0.is_finite()
            && k3.is_finite()
            && finite(position)
            && finite(tangent)
            && d1_ok
            && finite(force)
            && finite(moment))
        {
            return Err(WorldError::NotFinite);
        }
        if !(k0 > T::ZERO && k3 > T::ZERO) {
            return Err(WorldError::NonPositiveStiffness);
        }
        let frame0 = unit_frame(tangent, d1)?;
        Elastic::build(
            k0,
            k3,
            frame0,
            force,
            moment,
            |e| WorldRod {
                shape: Shape::Elastic(e),
                r0: position,
                force,
                moment,
            },
            |w| match &mut w.shape {
                Shape::Elastic(e) => Some(e),
                Shape::ForceFree(_) => None,
            },
            || {
                Ok(WorldRod {
                    shape: Shape::ForceFree(ForceFree::new(k0, k3, frame0, moment)?),
                    r0: position,
                    force,
                    moment,
                })
            },
        )
    }

    /// (λ, tP, a) of the canonical rod (eq. 2.15–2.17; a after the documented a_Min clamp);
    /// `None` for a force-free rod.
    ///
    /// ```
    /// use elastica::{Stiffness, WorldRod};
    /// let k = Stiffness { k0: 4.0f64, k3: 4.0 };
    /// // F = 1 N, K0 = 4: μ̃ = 2 m, m = M/2; t ⟂ F: a = |m⊥|² = 0.25
    /// let r = WorldRod::from_state(k, [0.0; 3], [1.0, 0.0, 0.0], None, [0.0, 0.0, 1.0],
    ///                              [0.0, 1.0, 0.6]).unwrap();
    /// let (l, tp, a) = r.params().unwrap();
    /// assert!((l - 0.3).abs() < 1e-15 && tp == 0.0 && (a - 0.25).abs() < 1e-15);
    /// ```
    pub fn params(&self) -> Option<(T, T, T)> {
        match &self.shape {
            Shape::Elastic(e) => Some(e.params()),
            Shape::ForceFree(_) => None,
        }
    }

    /// μ̃ = √(K0/|F|) (eq. 2.21, metres); `None` for a force-free rod.
    ///
    /// ```
    /// use elastica::{Stiffness, WorldRod};
    /// let k = Stiffness { k0: 8.0f64, k3: 8.0 };
    /// let r = WorldRod::from_state(k, [0.0; 3], [0.0, 0.0, 1.0], None, [0.0, 2.0, 0.0],
    ///                              [0.0; 3]).unwrap();
    /// assert_eq!(r.unit_length(), Some(2.0));
    /// ```
    pub fn unit_length(&self) -> Option<T> {
        match &self.shape {
            Shape::Elastic(e) => Some(e.mu),
            Shape::ForceFree(_) => None,
        }
    }

    /// Dimensionless canonical abscissa s* of the given point, |s*| ≤ K(m)/c_Ψ (half a period;
    /// 0 for helices and straight rods); `None` for a force-free rod.
    ///
    /// ```
    /// use elastica::{Rod, Stiffness, WorldRod};
    /// let k = Stiffness { k0: 1.0f64, k3: 1.0 };
    /// let r = WorldRod::from_state(k, [0.0; 3], [0.0, 0.6, 0.8], None, [0.0, 0.0, 1.0],
    ///                              [0.5, 0.0, 0.2]).unwrap();
    /// let (l, tp, a) = r.params().unwrap();
    /// let s = r.s_offset().unwrap();
    /// // the canonical rod at s* is at the distance |m⊥| = 0.5 from its axis
    /// let u = Rod::new(l, tp, a).unwrap().cylindrical(s).unwrap().u;
    /// assert!((u - 0.25).abs() < 1e-14);
    /// ```
    pub fn s_offset(&self) -> Option<T> {
        match &self.shape {
            Shape::Elastic(e) => Some(e.s_star),
            Shape::ForceFree(_) => None,
        }
    }

    fn check_sigma(sigma: T) -> Result<(), WorldError> {
        if sigma.is_finite() {
            Ok(())
        } else {
            Err(WorldError::NotFinite)
        }
    }

    /// r(σ) − r0 (world, metres).
    fn displacement(&self, sigma: T) -> Result<[T; 3], WorldError> {
        Self::check_sigma(sigma)?;
        match &self.shape {
            Shape::Elastic(e) => e.displacement(sigma),
            Shape::ForceFree(f) => Ok(f.displacement(sigma)),
        }
    }

    fn finite_or<V>(v: V, ok: bool) -> Result<V, WorldError> {
        if ok {
            Ok(v)
        } else {
            Err(WorldError::NotFinite)
        }
    }

    /// World position r(σ) (m) at arc length σ (m) from the given point (σ may be negative):
    /// r0 + μ̃ R (r_c(s* + σ/μ̃) − r_c(s*)), or the force-free helix. r(0) = r0 exactly.
    ///
    /// Errors: `NotFinite` for NaN/infinite σ or an overflowing result.
    ///
    /// ```
    /// use elastica::{Stiffness, WorldRod};
    /// let k = Stiffness { k0: 1.0f64, k3: 1.0 };
    /// // straight rod in tension along its tangent (F ∥ t, M = 0): a straight line
    /// let r = WorldRod::from_state(k, [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], None,
    ///                              [0.0, 3.0, 0.0], [0.0; 3]).unwrap();
    /// let p = r.position(2.5).unwrap();
    /// assert!((p[0] - 1.0).abs() < 1e-15 && (p[1] - 2.5).abs() < 1e-15 && p[2].abs() < 1e-15);
    /// ```
    pub fn position(&self, sigma: T) -> Result<[T; 3], WorldError> {
        let d = self.displacement(sigma)?;
        let p = vec::add(self.r0, d);
        Self::finite_or(p, finite(p))
    }

    /// Unit tangent d3 at σ: the frame's d3, R d3_c(s* + σ/μ̃) with d3_c from the canonical
    /// frame's normalised Cayley–Klein quaternion (eq. 2.3; the same row as [`WorldRod::frame`]),
    /// or t(σ) of the force-free helix. Not the canonical r'(s) = (ξ′, (a − u)/2): where the rod
    /// is placed on the state's roots of p3, those and the rounded (λ, tP, a) agree only to an
    /// absolute ε in u, and r'(s) then misses |t| = 1 by that ε over the in-plane part's size;
    /// the quaternion form is unit by construction.
    ///
    /// ```
    /// use elastica::{Stiffness, WorldRod};
    /// let k = Stiffness { k0: 1.0f64, k3: 1.0 };
    /// let r = WorldRod::from_state(k, [0.0; 3], [0.0, 0.0, 1.0], None, [0.0; 3],
    ///                              [0.0, 0.0, 0.7]).unwrap(); // twist only: straight
    /// assert_eq!(r.tangent(10.0).unwrap(), [0.0, 0.0, 1.0]);
    /// ```
    pub fn tangent(&self, sigma: T) -> Result<[T; 3], WorldError> {
        Self::check_sigma(sigma)?;
        match &self.shape {
            Shape::Elastic(e) => e.tangent(sigma),
            Shape::ForceFree(f) => Ok(f.tangent(sigma)),
        }
    }

    /// Section frame rows d1, d2, d3 at σ (d3 = unit tangent).
    ///
    /// ```
    /// use elastica::{Stiffness, WorldRod};
    /// let k = Stiffness { k0: 1.0f64, k3: 0.5 };
    /// let r = WorldRod::from_state(k, [0.0; 3], [0.0, 0.0, 1.0], Some([1.0, 0.0, 0.0]),
    ///                              [0.0; 3], [0.0, 0.0, 0.5]).unwrap();
    /// // pure twist M·t = 0.5 N m with K3 = 0.5: d1 turns about t at M·t/K3 = 1 rad/m
    /// let [d1, _, _] = r.frame(1.0).unwrap();
    /// assert!((d1[0] - 1f64.cos()).abs() < 1e-15 && (d1[1] - 1f64.sin()).abs() < 1e-15);
    /// ```
    pub fn frame(&self, sigma: T) -> Result<[[T; 3]; 3], WorldError> {
        Self::check_sigma(sigma)?;
        match &self.shape {
            Shape::Elastic(e) => e.frame(sigma),
            Shape::ForceFree(f) => Ok(f.frame(sigma)),
        }
    }

    /// Full state at σ: position, frame, force (constant) and moment
    /// M(σ) = M0 + F × (r(σ) − r0) (eq. 2.9b–2.10): the loads anywhere along the rod.
    ///
    /// ```
    /// use elastica::{Stiffness, WorldRod};
    /// let k = Stiffness { k0: 1.0f64, k3: 1.0 };
    /// let m0 = [0.1, -0.2, 0.05];
    /// let r = WorldRod::from_state(k, [0.0; 3], [0.0, 0.0, 1.0], None, [0.3, 0.0, -1.0], m0)
    ///     .unwrap();
    /// assert_eq!(r.state(0.0).unwrap().moment, m0);
    /// let s = r.state(0.7).unwrap();
    /// // the moment's component along F is constant (λ F μ̃, eq. 2.15)
    /// let f = s.force;
    /// let along = |m: [f64; 3]| m[0] * f[0] + m[1] * f[1] + m[2] * f[2];
    /// assert!((along(s.moment) - along(m0)).abs() < 1e-15);
    /// ```
    pub fn state(&self, sigma: T) -> Result<WorldState<T>, WorldError> {
        Self::check_sigma(sigma)?;
        let (d, frame) = match &self.shape {
            Shape::Elastic(e) => e.displacement_frame(sigma)?,
            Shape::ForceFree(f) => (f.displacement(sigma), f.frame(sigma)),
        };
        let position = vec::add(self.r0, d);
        let moment = vec::add(self.moment, cross(self.force, d));
        let [a, b, c] = frame;
        let ok = finite(position) && finite(moment) && finite(a) && finite(b) && finite(c);
        Self::finite_or(
            WorldState {
                position,
                frame,
                force: self.force,
                moment,
            },
            ok,
        )
    }
}
