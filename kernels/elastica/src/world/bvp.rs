//! Rods between two poses: boundary-value problems solved on the closed-form initial-value
//! map ([`WorldRod::from_state`] then [`WorldRod::state`] at the length L).
//!
//! # Problems
//!
//! - **Clamped–clamped** ([`WorldRod::clamped`]): base pose (position r0, tangent t0, d1) and
//!   tip pose (r1, t1, d1 at the tip) given; unknown the internal force F and moment M0 at the
//!   base (6). Residual (6, dimensionless): (r(L) − r1)/L and the rotation vector ω with
//!   D(L) = exp([ω]×) D1 (frames as rows d1, d2, d3; `geom::rotation_vector`: θ = atan2 of the
//!   skew part's axial vector and (tr Q − 1)/2, no arccos).
//! - **Clamped–pinned** ([`WorldRod::pinned`]): base pose and tip position r1, the tip free to
//!   turn, so the tip moment vanishes: M(L) = M0 + F × (r(L) − r0) = 0 (eq. 2.9b–2.10). At a
//!   solution r(L) = r1, so M0 = F × (r0 − r1) exactly; the unknowns are F (3) and the residual
//!   (r(L) − r1)/L (3). The tip moment is then F × (r(L) − r1), of the order of the position
//!   residual: both are reported in [`BvpSolution::residual`].
//!
//! Units: as [`WorldRod`] (world frame, N, N·m, m). The unknowns are scaled to the rod,
//! x = (F L²/K0, M0 L/K0), so that the Jacobian is O(1) for ordinary rods.
//!
//! # Method
//!
//! Newton's method on the residual, globalized by a trust region, with the Jacobian
//! J = ∂r/∂x made of three columns in closed form and three by differences:
//!
//! - **Exact directions.** The symmetries of the Kirchhoff equations give three Jacobi fields
//!   with the base pose held, in closed form at no rod construction: the scaling
//!   r ↦ c r(σ/c), the turn of the whole rod about the base tangent (sections turned back
//!   about their tangents), and the shift of the base along the rod undone by a rigid motion
//!   (`solve`, `Problem::exact_pairs`). A direction is used where it stands out of the terms
//!   it is formed from by 1e3 and its image's rounding is below √ε of it (on a circle the
//!   shift direction and its image both vanish: only rounding would be left).
//! - **Difference columns** along the orthonormal complement of those directions: forward
//!   differences with step h = √(64 ε) max(1, |x|∞) in f64 (the residual's rounding is
//!   ≤ 64 ε, so 64 ε/h + h |r''|/2 is minimal near that h for |r''| = O(1) in scaled units:
//!   about 1e-7 relative), central differences with h = ε^(1/3) max(1, |x|∞) in f32 (its
//!   forward-difference error, ≈ 3e-3, is above the weak singular values of nearly straight
//!   rods, where the f32 solve then stalls). A clamped Jacobian costs 3 rods (f64) or 6 (f32).
//! - **Broyden's** rank-one secant update after every step (accepted or not; no rod
//!   construction) keeps J current while the iteration converges fast. After an accepted
//!   step the secant and the three exact directions at the new point are imposed together
//!   (the exact directions taken ⟂ the step), so that neither undoes the other. A fresh
//!   difference Jacobian is taken when a step with an updated J is rejected (the radius then
//!   kept: the model is blamed, not the radius) or when |r| falls by less than 4 in a step
//!   inside the trust region (the secant model is then outside its superlinear range; a step
//!   cut at the region's edge is slow because of the radius).
//! - **Steps.** The Newton step J δ = −r by Householder QR (J's conditioning, not JᵀJ's). Two
//!   globalizations: Powell's *dogleg* in a trust region Δ (the full Newton step whenever it
//!   fits, else the dogleg path to the Cauchy point; Δ halved after a poor step, doubled after
//!   a good one, a quarter of the step after a rejection) for the starts from no guess, and
//!   *damped* Levenberg–Marquardt steps ([J; √μ I] δ = [−r; 0], μ from 1e-10 max_j |J e_j|²,
//!   so that only directions with singular values below 1e-5 of the largest are damped at
//!   first (κ(J) reaches 1e5 on ordinary targets: a larger start slowed warm starts by several
//!   iterations), ÷10 after a good step, ×4 after a rejection, capped at Δ) for warm starts and
//!   continuation steps, which then stay near their start where J is nearly singular (the
//!   axial force of a nearly straight rod hardly moves its tip: the dogleg's full step there
//!   can jump to another point of that family). The first radius Δ is 2 max(1, |x|), and
//!   ½ max(1, |x|) from a warm start or a guess of loads (a longer first move is no local
//!   correction there, and each rejection costs a difference Jacobian).
//!
//! The iteration stops at the metric ≤ `tol` (default max(ε^(3/4), 256 ε): 1.8e-12 in f64,
//! 3.0e-5 in f32).
//!
//! Degenerate parametrizations are not special cases here: the residual is the world rod's
//! tip, continuous through F = 0 (the force-free helix, and its neighbourhood where the
//! elastic form takes over), F ∥ t ∥ M (straight rods) and M ∥ F, which [`WorldRod`] evaluates
//! on each side (module docs of `world`). Where J is singular (a straight rod: its length
//! cannot change to first order; a symmetric family) the damping keeps the step finite.
//!
//! **Warm start** ([`Guess::Warm`]): the previous solution's loads and its Jacobian (no
//! difference Jacobian at all while Broyden's updates keep converging): the control-loop case.
//! **From no guess** ([`Guess::None`]), clamped, three attempts in turn:
//! 1. the small-deflection rod: the loads of the linear (Euler–Bernoulli) cantilever with the
//!    target's lateral offset and tip rotation (`Problem::start_linear`), dogleg steps;
//! 2. the circular force-free rod (M0 = K0 κ (t0 × n̂), F = 0) whose chord
//!    |r(L) − r0| = 2 sin(κL/2)/κ equals |r1 − r0|, bent towards the target (n̂ ⟂ t0 in the
//!    plane of t0 and r1 − r0), or the straight rod when |r1 − r0| = L, then continuation in
//!    the tip pose from that rod's tip pose to the target (positions on the segment, rotations
//!    on the geodesic exp(s ω01)), adaptive steps (first 1/4, doubled after an easy step,
//!    halved after a failure), a secant predictor for the loads, intermediate poses solved to
//!    √tol;
//! 3. the same continuation from the small-deflection rod's own tip pose.
//!
//! Clamped–pinned: the linear cantilever under a lateral tip force (F L²/K0 = 3 δ⊥/L, at most
//! 3) directly, then continuation from that cantilever's own tip. The path functions
//! ([`WorldRod::clamped_path`]) follow a caller's path, each pose warm-started from the last. A
//! guess whose direct solve fails is continued from its own tip pose likewise.
//!
//! **Stability** (Jacobi's test, as used for Kirchhoff rods by Manning, Rogers & Maddocks,
//! Proc. R. Soc. A 454 (1998), and Bretl & McCarthy, IJRR 33 (2014)): the equilibrium is stable
//! when there is no conjugate point on (0, L], i.e. det ∂(pose(σ))/∂(F, M0) ≠ 0 for σ ∈ (0, L].
//! See `stability` for the sampling, and for the straight and rotationally symmetric
//! configurations, where that determinant vanishes identically or at L by symmetry.
//!
//! # Budgets (fixed worst case)
//!
//! At most `max_iterations` (default 100) Newton iterations per solve over all attempts, each
//! one rod for the trial point and at most one difference Jacobian (≤ 2n rods: central in f32,
//! n − (exact directions) forward in f64); continuation at most `max_steps` (default 48) pose
//! steps of at most 16 iterations each, each step ≤ 2 rods for its predictor; the stability
//! test 12 rods and 7 · N + 12 states (N ≤ 64 samples).
// The submodules' unit tests index, unwrap and loop over ranges; the library build (without
// cfg(test)) still holds all of their non-test code to the workspace lints.
#![cfg_attr(
    test,
    allow(
        clippy::indexing_slicing,
        clippy::unwrap_used,
        clippy::needless_range_loop
    )
)]
use super::{unit_frame, Stiffness, WorldError, WorldRod};
use crate::vec3::{finite, norm, sub};
use elastica_real::Real;

mod geom;
mod linalg;
mod solve;
mod stability;

use linalg::M6;

/// A pose: position (m), unit tangent and section direction d1 (⟂ tangent), world frame.
/// Validated as [`WorldRod::from_state`] validates its state (within √ε of unit and ⟂).
///
/// ```
/// let p = elastica::Pose { position: [0.0f64; 3], tangent: [0.0, 0.0, 1.0], d1: [1.0, 0.0, 0.0] };
/// assert_eq!(p.tangent[2], 1.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose<T> {
    /// Position (m).
    pub position: [T; 3],
    /// Unit tangent d3.
    pub tangent: [T; 3],
    /// Section direction d1 ⟂ tangent (d2 = tangent × d1).
    pub d1: [T; 3],
}

/// Internal force F (N) and moment M (N·m) at one end, world frame (the convention of
/// [`WorldRod`]: M' = F × t, so F·t > 0 is tension).
///
/// ```
/// let l = elastica::Loads { force: [0.0f64, 0.0, -1.0], moment: [0.0; 3] };
/// assert!(l.force[2] < 0.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Loads<T> {
    /// Internal force F (N).
    pub force: [T; 3],
    /// Internal moment M (N·m).
    pub moment: [T; 3],
}

/// Where the solver starts.
///
/// ```
/// use elastica::{Guess, Loads};
/// let g: Guess<'_, f64> = Guess::Loads(Loads { force: [0.0; 3], moment: [0.0, 0.5, 0.0] });
/// assert!(matches!(g, Guess::Loads(_)));
/// ```
#[derive(Clone, Copy, Debug)]
pub enum Guess<'a, T> {
    /// No guess: continuation from the circular (or straight) force-free rod.
    None,
    /// Base loads to start from (the pinned problem uses only the force).
    Loads(Loads<T>),
    /// A previous solution of the same rod (loads and Jacobian reused: the control loop).
    Warm(&'a BvpSolution<T>),
}

/// Solver settings. `Default`: tol = max(ε^(3/4), 256 ε), 100 iterations, 48 continuation
/// steps, stability tested.
///
/// ```
/// let o = elastica::BvpOptions::<f64>::default();
/// assert!(o.tol < 1e-11 && o.stability);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BvpOptions<T> {
    /// Convergence: max(|r(L) − r1|/L, |ω|) ≤ tol (pinned: |r(L) − r1|/L ≤ tol, and so the
    /// tip moment |M(L)| L/K0 ≤ tol · |F| L²/K0).
    pub tol: T,
    /// Newton iterations per solve (all attempts and continuation steps together).
    pub max_iterations: u32,
    /// Continuation steps (attempted pose steps, failed ones included).
    pub max_steps: u32,
    /// Run the conjugate-point test ([`BvpSolution::stable`] is `None` otherwise).
    pub stability: bool,
}

impl<T: Real> Default for BvpOptions<T> {
    fn default() -> Self {
        let e = T::EPS;
        BvpOptions {
            tol: (e * e * e).sqrt().sqrt().max(T::c(256.0) * e),
            max_iterations: 100,
            max_steps: 48,
            stability: true,
        }
    }
}

/// Which boundary-value problem a solution belongs to.
///
/// ```
/// assert_ne!(elastica::BvpKind::Clamped, elastica::BvpKind::Pinned);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BvpKind {
    /// Base and tip poses given.
    Clamped,
    /// Base pose and tip position given, zero tip moment.
    Pinned,
}

/// A solved boundary-value problem: the rod, its loads at both ends, how well the target is
/// met, and whether the equilibrium is stable.
///
/// ```
/// use elastica::{BvpSolution, Guess, Pose, Stiffness, WorldRod};
/// let k = Stiffness { k0: 1.0f64, k3: 1.0 };
/// let base = Pose { position: [0.0; 3], tangent: [0.0, 0.0, 1.0], d1: [1.0, 0.0, 0.0] };
/// let s: BvpSolution<f64> = WorldRod::pinned(k, 1.0, base, [0.3, 0.0, 0.8], Guess::None)?;
/// // pinned: the tip moment is part of the residual, ≤ tol · max(1, |F| L²/K0)
/// assert!(s.residual < 1e-10 && s.tip.moment.iter().all(|m| m.abs() < 1e-10));
/// # Ok::<(), elastica::BvpError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BvpSolution<T> {
    /// The rod, as built from the base state (evaluate it anywhere on [0, L]).
    pub rod: WorldRod<T>,
    /// Internal force and moment at the base.
    pub base: Loads<T>,
    /// Internal force and moment at the tip (σ = L).
    pub tip: Loads<T>,
    /// max(|r(L) − r1|/L, |ω|) for clamped ends; max(|r(L) − r1|/L, |M(L)| L/K0) pinned.
    pub residual: T,
    /// Newton iterations (all attempts and continuation steps).
    pub iterations: u32,
    /// Rods constructed (trial points and difference Jacobians; not the stability test).
    pub evaluations: u32,
    /// No conjugate point on (0, L] (`None`: not tested, [`BvpOptions::stability`] off).
    pub stable: Option<bool>,
    /// The problem solved.
    pub kind: BvpKind,
    /// The length L.
    pub length: T,
    /// ∂r/∂x at the solution in scaled units (Broyden-updated), reused by warm starts.
    jac: M6<T>,
    /// K0 and L the scaling of `jac` belongs to.
    scale: (T, T),
    /// Stiffness, base position and base frame of the problem solved (a warm start of the
    /// same rod and base reuses `rod`).
    origin: (Stiffness<T>, [T; 3], [[T; 3]; 3]),
}

/// A solved clamped–clamped problem.
pub type Clamped<T> = BvpSolution<T>;
/// A solved clamped–pinned problem.
pub type Pinned<T> = BvpSolution<T>;

/// Why a boundary-value problem has no (trustworthy) answer.
///
/// ```
/// use elastica::{BvpError, Guess, Pose, Stiffness, WorldRod};
/// let k = Stiffness { k0: 1.0f64, k3: 1.0 };
/// let base = Pose { position: [0.0; 3], tangent: [0.0, 0.0, 1.0], d1: [1.0, 0.0, 0.0] };
/// let e = WorldRod::pinned(k, 1.0, base, [0.0, 0.0, 1.5], Guess::None).unwrap_err();
/// assert!(matches!(e, BvpError::Unreachable { .. }));
/// // a subnormal K0: loads of the rod's scale (K0/L) would be subnormal too
/// let tiny = Stiffness { k0: 4.5e-309f64, k3: 1.0 };
/// let e = WorldRod::pinned(tiny, 1.0, base, [0.0, 0.3, 0.9], Guess::None).unwrap_err();
/// assert_eq!(e, BvpError::Scale);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BvpError {
    /// An input is NaN or infinite.
    NotFinite,
    /// The length is not > 0.
    NonPositiveLength,
    /// The stiffnesses or a pose were refused (as by [`WorldRod::from_state`]).
    World(WorldError),
    /// K0, K3, or the load scales K0/L (moment) and K0/L² (force) are not normal numbers of the
    /// precision (below `T::MIN_POSITIVE`, i.e. subnormal, or above `T::MAX`): loads of the
    /// rod's own scale would lose precision to underflow (a subnormal carries fewer than the
    /// precision's digits) or overflow, and 1/K0, 1/K3, which the Jacobian uses, overflow
    /// for a subnormal K0 or K3. Rescale the units (e.g. mm and mN instead of m and N).
    Scale,
    /// |r1 − r0| > L (or = L off the base tangent's line): no inextensible rod reaches it.
    Unreachable {
        /// |r1 − r0| (m).
        distance: f64,
        /// L (m).
        length: f64,
    },
    /// The iteration budget ran out (or the residual stopped decreasing) above `tol`.
    NoConvergence {
        /// The smallest residual reached (as [`BvpSolution::residual`]).
        residual: f64,
        /// Iterations spent.
        iterations: u32,
    },
}

impl core::fmt::Display for BvpError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            BvpError::NotFinite => f.write_str("an input is NaN or infinite"),
            BvpError::NonPositiveLength => f.write_str("the length must be > 0"),
            BvpError::Scale => f.write_str(
                "K0, K3, K0/L or K0/L^2 is not a normal number of the precision (rescale the units)",
            ),
            BvpError::World(e) => write!(f, "invalid rod or pose: {e}"),
            BvpError::Unreachable { distance, length } => write!(
                f,
                "unreachable target: |tip - base| = {distance:e} m > length {length:e} m"
            ),
            BvpError::NoConvergence {
                residual,
                iterations,
            } => write!(
                f,
                "did not converge: best residual {residual:e} after {iterations} iterations"
            ),
        }
    }
}

impl core::error::Error for BvpError {}

impl From<WorldError> for BvpError {
    fn from(e: WorldError) -> Self {
        BvpError::World(e)
    }
}

/// Validated inputs shared by both problems.
fn validate<T: Real>(
    stiffness: Stiffness<T>,
    length: T,
    base: &Pose<T>,
) -> Result<[[T; 3]; 3], BvpError> {
    let ok = stiffness.k0.is_finite()
        && stiffness.k3.is_finite()
        && length.is_finite()
        && finite(base.position)
        && finite(base.tangent)
        && finite(base.d1);
    if !ok {
        return Err(BvpError::NotFinite);
    }
    if !(stiffness.k0 > T::ZERO && stiffness.k3 > T::ZERO) {
        return Err(BvpError::World(WorldError::NonPositiveStiffness));
    }
    if !(length > T::ZERO) {
        return Err(BvpError::NonPositiveLength);
    }
    // the scales as `solve::Problem::new` forms them (K0/L, then /L)
    let msc = stiffness.k0 / length;
    let normal = |v: T| v >= T::MIN_POSITIVE && v <= T::MAX;
    if !(normal(stiffness.k0) && normal(stiffness.k3) && normal(msc) && normal(msc / length)) {
        return Err(BvpError::Scale);
    }
    Ok(unit_frame(base.tangent, Some(base.d1))?)
}

/// A guess's loads are inputs too: non-finite ones are `NotFinite` before any other check.
/// The validated problem (base frame `frame0`) towards `target`: the guess checked, the
/// target's position within reach, then solved.
fn solve_to<T: Real>(
    stiffness: Stiffness<T>,
    length: T,
    base: Pose<T>,
    frame0: [[T; 3]; 3],
    target: solve::Target<T>,
    guess: Guess<'_, T>,
    opts: &BvpOptions<T>,
) -> Result<BvpSolution<T>, BvpError> {
    guess_finite(&guess)?;
    reachable(base.position, target.position(), length)?;
    solve::Problem::new(stiffness, length, base.position, frame0, target).solve(guess, opts)
}

/// Continuation along a path (the `*_path` functions): `out[i]` gets `solve(tips[i])`, each
/// warm-started from the one before (the first from `guess`); on an error the entries from
/// the failing tip on are `None`.
fn path<T: Real, P: Copy>(
    tips: &[P],
    guess: Guess<'_, T>,
    out: &mut [Option<BvpSolution<T>>],
    mut solve: impl FnMut(P, Guess<'_, T>) -> Result<BvpSolution<T>, BvpError>,
) -> Result<(), BvpError> {
    out.iter_mut().for_each(|o| *o = None);
    let mut prev: Option<BvpSolution<T>> = None;
    for (tip, slot) in tips.iter().zip(out.iter_mut()) {
        let g = match &prev {
            Some(p) => Guess::Warm(p),
            None => guess,
        };
        let s = solve(*tip, g)?;
        *slot = Some(s);
        prev = Some(s);
    }
    Ok(())
}

fn guess_finite<T: Real>(guess: &Guess<'_, T>) -> Result<(), BvpError> {
    match guess {
        Guess::Loads(l) if !(finite(l.force) && finite(l.moment)) => Err(BvpError::NotFinite),
        _ => Ok(()),
    }
}

/// |r1 − r0| ≤ L, else `Unreachable`.
fn reachable<T: Real>(r0: [T; 3], r1: [T; 3], length: T) -> Result<(), BvpError> {
    let d = norm(sub(r1, r0));
    if !(d <= length) {
        return Err(BvpError::Unreachable {
            distance: d.to_f64(),
            length: length.to_f64(),
        });
    }
    Ok(())
}

impl<T: Real> WorldRod<T> {
    /// Clamped–clamped boundary-value problem: the rod of `length` L (m) with `stiffness`
    /// whose base has the pose `base` and whose tip (σ = L) has the pose `tip`, with the
    /// default [`BvpOptions`]. Method, budgets and accuracy: module docs above (trust-region Newton
    /// on the closed-form initial-value map, unknowns the base loads).
    ///
    /// # Errors
    ///
    /// - `NotFinite`: an input is NaN or infinite.
    /// - `World(NonPositiveStiffness)`, `NonPositiveLength`: K0, K3 or L is not > 0.
    /// - `Scale`: K0, K3, K0/L or K0/L² is subnormal or overflows (below `T::MIN_POSITIVE`,
    ///   2.2e-308 in f64, 1.2e-38 in f32, or above `T::MAX`): the loads of the rod's scale would
    ///   not carry the precision's digits.
    /// - `World(..)`: a tangent or d1 refused as by [`WorldRod::from_state`]; also a solution
    ///   whose rod does not evaluate at both ends (σ = 0 and L; never returned as `Ok`).
    /// - `Unreachable`: |r1 − r0| > L.
    /// - `NoConvergence`: with the best residual.
    ///
    /// ```
    /// use elastica::{Guess, Pose, Stiffness, WorldRod};
    /// let k = Stiffness { k0: 1.0f64, k3: 0.8 };
    /// let base = Pose { position: [0.0; 3], tangent: [0.0, 0.0, 1.0], d1: [1.0, 0.0, 0.0] };
    /// // the tip half a metre up and 0.4 m aside, turned a quarter turn about y
    /// let tip = Pose { position: [0.4, 0.0, 0.5], tangent: [1.0, 0.0, 0.0], d1: [0.0, 0.0, -1.0] };
    /// let s = WorldRod::clamped(k, 1.0, base, tip, Guess::None)?;
    /// let end = s.rod.state(1.0)?;
    /// assert!((end.position[0] - 0.4).abs() < 1e-10 && (end.frame[2][0] - 1.0).abs() < 1e-10);
    /// // the control loop: the tip moved by 1 % of L, warm start from the last solution
    /// let tip2 = Pose { position: [0.41, 0.0, 0.5], ..tip };
    /// let s2 = WorldRod::clamped(k, 1.0, base, tip2, Guess::Warm(&s))?;
    /// assert!(s2.residual < 1e-11 && s2.evaluations < s.evaluations);
    /// # Ok::<(), Box<dyn core::error::Error>>(())
    /// ```
    pub fn clamped(
        stiffness: Stiffness<T>,
        length: T,
        base: Pose<T>,
        tip: Pose<T>,
        guess: Guess<'_, T>,
    ) -> Result<Clamped<T>, BvpError> {
        Self::clamped_with(stiffness, length, base, tip, guess, &BvpOptions::default())
    }

    /// [`WorldRod::clamped`] with explicit [`BvpOptions`].
    ///
    /// ```
    /// use elastica::{BvpOptions, Guess, Pose, Stiffness, WorldRod};
    /// let k = Stiffness { k0: 1.0f32, k3: 1.0 };
    /// let base = Pose { position: [0.0; 3], tangent: [1.0, 0.0, 0.0], d1: [0.0, 1.0, 0.0] };
    /// let tip = Pose { position: [0.9, 0.2, 0.0], tangent: [0.8, 0.6, 0.0], d1: [-0.6, 0.8, 0.0] };
    /// let o = BvpOptions { stability: false, ..BvpOptions::default() };
    /// let s = WorldRod::clamped_with(k, 1.0, base, tip, Guess::None, &o)?;
    /// assert!(s.residual < 1e-4 && s.stable.is_none());
    /// # Ok::<(), elastica::BvpError>(())
    /// ```
    pub fn clamped_with(
        stiffness: Stiffness<T>,
        length: T,
        base: Pose<T>,
        tip: Pose<T>,
        guess: Guess<'_, T>,
        opts: &BvpOptions<T>,
    ) -> Result<Clamped<T>, BvpError> {
        let frame0 = validate(stiffness, length, &base)?;
        if !(finite(tip.position) && finite(tip.tangent) && finite(tip.d1)) {
            return Err(BvpError::NotFinite);
        }
        let frame1 = unit_frame(tip.tangent, Some(tip.d1))?;
        let target = solve::Target::Clamped {
            position: tip.position,
            frame: frame1,
        };
        solve_to(stiffness, length, base, frame0, target, guess, opts)
    }

    /// Clamped–pinned boundary-value problem: base pose `base`, tip (σ = L) at
    /// `tip_position`, free to turn (tip moment zero), default [`BvpOptions`]. The unknowns
    /// are the base force F; M0 = F × (r0 − r1) (module docs).
    ///
    /// # Errors
    ///
    /// As [`WorldRod::clamped`] (the tip's tangent and d1 are not inputs here): `NotFinite`,
    /// `NonPositiveLength`, `Scale` (K0, K3, K0/L or K0/L² not a normal number), `World(..)`,
    /// `Unreachable`, `NoConvergence`.
    ///
    /// ```
    /// use elastica::{Guess, Pose, Stiffness, WorldRod};
    /// let k = Stiffness { k0: 2.0f64, k3: 1.0 };
    /// let base = Pose { position: [0.0; 3], tangent: [0.0, 0.0, 1.0], d1: [1.0, 0.0, 0.0] };
    /// let s = WorldRod::pinned(k, 1.0, base, [0.5, 0.2, 0.6], Guess::None)?;
    /// let p = s.rod.position(1.0)?;
    /// assert!((p[0] - 0.5).abs() < 1e-10 && (p[1] - 0.2).abs() < 1e-10);
    /// assert_eq!(s.stable, Some(true));
    /// # Ok::<(), Box<dyn core::error::Error>>(())
    /// ```
    pub fn pinned(
        stiffness: Stiffness<T>,
        length: T,
        base: Pose<T>,
        tip_position: [T; 3],
        guess: Guess<'_, T>,
    ) -> Result<Pinned<T>, BvpError> {
        Self::pinned_with(
            stiffness,
            length,
            base,
            tip_position,
            guess,
            &BvpOptions::default(),
        )
    }

    /// [`WorldRod::pinned`] with explicit [`BvpOptions`].
    ///
    /// ```
    /// use elastica::{BvpOptions, Guess, Pose, Stiffness, WorldRod};
    /// let k = Stiffness { k0: 1.0f64, k3: 1.0 };
    /// let base = Pose { position: [0.0; 3], tangent: [0.0, 0.0, 1.0], d1: [1.0, 0.0, 0.0] };
    /// let o = BvpOptions { tol: 1e-8, ..BvpOptions::default() };
    /// let s = WorldRod::pinned_with(k, 1.0, base, [0.0, 0.3, 0.9], Guess::None, &o)?;
    /// assert!(s.residual <= 1e-8);
    /// # Ok::<(), elastica::BvpError>(())
    /// ```
    pub fn pinned_with(
        stiffness: Stiffness<T>,
        length: T,
        base: Pose<T>,
        tip_position: [T; 3],
        guess: Guess<'_, T>,
        opts: &BvpOptions<T>,
    ) -> Result<Pinned<T>, BvpError> {
        let frame0 = validate(stiffness, length, &base)?;
        if !finite(tip_position) {
            return Err(BvpError::NotFinite);
        }
        let target = solve::Target::Pinned {
            position: tip_position,
        };
        solve_to(stiffness, length, base, frame0, target, guess, opts)
    }

    /// Continuation along a caller's path of tip poses (clamped–clamped): `out[i]` gets the
    /// solution for `tips[i]`, each warm-started from the one before (the first from `guess`);
    /// where a pose is too far from the last for a direct solve, the step is subdivided (the
    /// module docs' continuation). Writes min(tips.len(), out.len()) entries. On an error the
    /// entries from the failing pose on are `None` and the error is returned.
    ///
    /// ```
    /// use elastica::{BvpOptions, Guess, Pose, Stiffness, WorldRod};
    /// let k = Stiffness { k0: 1.0f64, k3: 1.0 };
    /// let base = Pose { position: [0.0; 3], tangent: [0.0, 0.0, 1.0], d1: [1.0, 0.0, 0.0] };
    /// let tips: [Pose<f64>; 5] = core::array::from_fn(|i| {
    ///     let x = 0.1 * i as f64;
    ///     Pose { position: [x, 0.0, 0.8], tangent: [0.0, 0.0, 1.0], d1: [1.0, 0.0, 0.0] }
    /// });
    /// let mut out = [None; 5];
    /// let o = BvpOptions { stability: false, ..BvpOptions::default() };
    /// WorldRod::clamped_path(k, 1.0, base, &tips, Guess::None, &o, &mut out)?;
    /// assert!(out.iter().all(|s| s.is_some_and(|s| s.residual < 1e-11)));
    /// # Ok::<(), elastica::BvpError>(())
    /// ```
    pub fn clamped_path(
        stiffness: Stiffness<T>,
        length: T,
        base: Pose<T>,
        tips: &[Pose<T>],
        guess: Guess<'_, T>,
        opts: &BvpOptions<T>,
        out: &mut [Option<Clamped<T>>],
    ) -> Result<(), BvpError> {
        path(tips, guess, out, |tip, g| {
            Self::clamped_with(stiffness, length, base, tip, g, opts)
        })
    }

    /// Continuation along a path of tip positions (clamped–pinned), as
    /// [`WorldRod::clamped_path`].
    ///
    /// ```
    /// use elastica::{BvpOptions, Guess, Pose, Stiffness, WorldRod};
    /// let k = Stiffness { k0: 1.0f64, k3: 1.0 };
    /// let base = Pose { position: [0.0; 3], tangent: [0.0, 0.0, 1.0], d1: [1.0, 0.0, 0.0] };
    /// let tips = [[0.1, 0.0, 0.9], [0.2, 0.0, 0.85], [0.3, 0.1, 0.8]];
    /// let mut out = [None; 3];
    /// WorldRod::pinned_path(k, 1.0, base, &tips, Guess::None, &BvpOptions::default(), &mut out)?;
    /// assert!(out[2].is_some_and(|s| s.residual < 1e-11));
    /// # Ok::<(), elastica::BvpError>(())
    /// ```
    pub fn pinned_path(
        stiffness: Stiffness<T>,
        length: T,
        base: Pose<T>,
        tips: &[[T; 3]],
        guess: Guess<'_, T>,
        opts: &BvpOptions<T>,
        out: &mut [Option<Pinned<T>>],
    ) -> Result<(), BvpError> {
        path(tips, guess, out, |tip, g| {
            Self::pinned_with(stiffness, length, base, tip, g, opts)
        })
    }
}
