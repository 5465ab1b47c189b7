//! Properties of the boundary-value solvers (`WorldRod::clamped_with`, `WorldRod::pinned_with`)
//! on random pose pairs: targets generated from random base loads (reachable, solvable), random
//! tip poses (often unreachable), tips on the reachable sphere's edge (|r1 − r0| = L(1 − 2^-k)),
//! near-straight and force-free generating loads, and one input replaced by an arbitrary bit
//! pattern; cold starts, load guesses and warm starts from a first solution.
//!
//! Checked, in f64 and f32 (each rounding the f64 inputs): no panic; a NaN or infinite input
//! gives `NotFinite`; |r1 − r0| > L gives `Unreachable` (when the tolerance 64 ε L cannot decide
//! it, any outcome is accepted); a solution is finite, its claimed residual is ≤ the tolerance,
//! and the residual measured here in f64 from the returned rod (`rod.state(L)` against the
//! target, the tip rotation angle from the frames by atan2, the pinned tip moment) is ≤ the
//! claimed one plus 64 ε (the metric's rounding in T): the solver never reports a better
//! residual than it has; its base loads read back from the rod (its base state evaluates);
//! `NoConvergence` carries a residual that is not ≤ the tolerance (a converged solve is never
//! reported as a failure); `Scale` exactly where K0, K3, K0/L or K0/L² is not a normal number of
//! the precision (computed in f64; either outcome within 8 ε of the bounds).
//! Convergence itself is not required (the cold start's coverage is host-tests world_bvp's).

use crate::edge::Edge;
use crate::vec3::{add, cross, dir, dot, norm, perp, scale, sub, unit};
use arbitrary::Arbitrary;
use elastica::{BvpError, BvpOptions, BvpSolution, Guess, Loads, Pose, Stiffness, WorldRod};
use elastica_real::Real;

/// How the target is made.
#[derive(Arbitrary, Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// The tip of a rod with random base loads (|F| L²/K0, |M| L/K0 as 2^(e/16)).
    Generated,
    /// The same with F ∥ M ∥ t0 perturbed by 2^-k (nearly straight).
    NearlyStraight,
    /// The same with F = 0 (a helix).
    ForceFree,
    /// A random tip pose in a box of half-width 2L (mostly unreachable).
    RandomPose,
    /// A tip at distance L (1 − 2^-k) from the base in a random direction.
    Edge,
    /// A generated case with one input replaced by an arbitrary bit pattern.
    Raw,
}

/// How the solver is started.
#[derive(Arbitrary, Debug, Clone, Copy, PartialEq, Eq)]
pub enum Start {
    /// `Guess::None`.
    Cold,
    /// `Guess::Loads` with the generating loads (zero when the target is not generated).
    Loads,
    /// A cold solve, then a warm start to the target moved by `nudge`.
    Warm,
}

/// A boundary-value case chosen by the fuzzer.
#[derive(Arbitrary, Debug, Clone, Copy)]
pub struct BvpCase {
    /// The kind of target.
    pub kind: Kind,
    /// The start.
    pub start: Start,
    /// Clamped (false) or pinned (true).
    pub pinned: bool,
    /// Run the stability test.
    pub stability: bool,
    /// Directions: base tangent (2 angles), d1 angle, force (2), moment (2), tip tangent (2),
    /// tip d1 angle.
    pub dirs: [u32; 10],
    /// K0, K3 as 2^(e/16); L as 2^(e/32); |F| L²/K0 and |M| L/K0 as 2^(e/16).
    pub mags: [i8; 5],
    /// k of 2^-k (mod 64) for the nearly straight and edge kinds.
    pub k: u8,
    /// Tip position for `RandomPose`: three values in [−2, 2) L.
    pub pos: [u32; 3],
    /// Warm start: the target moved by this fraction (in [−1/8, 1/8)) of L along x.
    pub nudge: u32,
    /// For the `Raw` kind: which input (mod 24) and its value.
    pub raw: (u8, Edge),
}

/// The problem in f64: stiffness, length, base pose, tip pose, generating loads (if any).
struct Problem {
    k: [f64; 2],
    len: f64,
    base: [[f64; 3]; 3],
    tip: [[f64; 3]; 3],
    loads: Option<([f64; 3], [f64; 3])>,
}

fn problem(c: &BvpCase) -> Problem {
    let [bt1, bt2, ba, f1, f2, m1, m2, tt1, tt2, ta] = c.dirs;
    let e = |i: usize, d: f64| (f64::from(c.mags[i]) / d).exp2();
    let (k0, k3, len) = (e(0, 16.0), e(1, 16.0), e(2, 32.0));
    let t0 = dir(bt1, bt2);
    let d10 = perp(t0, ba);
    let r0 = [0.5 * unit(ba) - 0.25, 0.3, -0.6];
    let fm = e(3, 16.0) * k0 / (len * len);
    let mm = e(4, 16.0) * k0 / len;
    let eps = (-f64::from(c.k % 64)).exp2();
    let (f, m) = match c.kind {
        Kind::NearlyStraight => (
            scale(-fm, add(t0, scale(eps, dir(f1, f2)))),
            scale(mm, add(t0, scale(eps, dir(m1, m2)))),
        ),
        Kind::ForceFree => ([0.0; 3], scale(mm, dir(m1, m2))),
        _ => (scale(fm, dir(f1, f2)), scale(mm, dir(m1, m2))),
    };
    let generated = || -> Option<[[f64; 3]; 3]> {
        // pinned: any tip position of a rod is a reachable target (its solution is another rod,
        // with zero tip moment)
        let k = Stiffness { k0, k3 };
        let rod = WorldRod::from_state(k, r0, t0, Some(d10), f, m).ok()?;
        let st = rod.state(len).ok()?;
        Some([st.position, st.frame[2], st.frame[0]])
    };
    let tip_t = dir(tt1, tt2);
    let tip_d1 = perp(tip_t, ta);
    let (tip, loads) = match c.kind {
        Kind::RandomPose => {
            let p = c.pos.map(|u| len * (4.0 * unit(u) - 2.0));
            ([add(r0, p), tip_t, tip_d1], None)
        }
        Kind::Edge => {
            let d = scale(len * (1.0 - eps), tip_t);
            ([add(r0, d), tip_t, tip_d1], None)
        }
        _ => match generated() {
            Some(t) => (t, Some((f, m))),
            None => ([add(r0, scale(0.5 * len, t0)), t0, d10], None),
        },
    };
    Problem {
        k: [k0, k3],
        len,
        base: [r0, t0, d10],
        tip,
        loads,
    }
}

/// The inputs as a flat list (for the `Raw` replacement): K0, K3, L, base (9), tip (9), guess
/// force (3) = 24.
fn flat(p: &Problem, guess: [f64; 3]) -> [f64; 24] {
    let mut v = [0.0; 24];
    v[0] = p.k[0];
    v[1] = p.k[1];
    v[2] = p.len;
    for i in 0..3 {
        for j in 0..3 {
            v[3 + 3 * i + j] = p.base[i][j];
            v[12 + 3 * i + j] = p.tip[i][j];
        }
        v[21 + i] = guess[i];
    }
    v
}

fn to<T: Real>(a: [f64; 3]) -> [T; 3] {
    a.map(T::c)
}

fn to64<T: Real>(a: [T; 3]) -> [f64; 3] {
    a.map(|x| x.to_f64())
}

/// Gram–Schmidt frame rows (d1, d2, t) of a pose, in f64.
fn frame(t: [f64; 3], d1: [f64; 3]) -> [[f64; 3]; 3] {
    let t = scale(1.0 / norm(t), t);
    let d = sub(d1, scale(dot(d1, t), t));
    let d = scale(1.0 / norm(d), d);
    [d, cross(t, d), t]
}

/// The rotation angle between two frames (rows), by atan2 of the skew part's axial vector and
/// (tr Q − 1)/2, Q = A Bᵀ.
fn angle(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> f64 {
    let mut q = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            q[i][j] = (0..3).map(|k| a[k][i] * b[k][j]).sum();
        }
    }
    let w = [q[2][1] - q[1][2], q[0][2] - q[2][0], q[1][0] - q[0][1]];
    let tr = q[0][0] + q[1][1] + q[2][2];
    (0.5 * norm(w)).atan2(0.5 * (tr - 1.0))
}

/// One solve in precision T with its checks.
fn solve<T: Real>(c: &BvpCase, p: &Problem, name: &str) -> Result<(), String> {
    let guess_f = p.loads.map(|l| l.0).unwrap_or([0.0; 3]);
    let mut v = flat(p, guess_f);
    if c.kind == Kind::Raw {
        let i = usize::from(c.raw.0 % 24);
        v[i] = c.raw.1.value();
    }
    let vt: Vec<T> = v.iter().map(|&x| T::c(x)).collect();
    // only the values the solve is given count: a pinned tip has no tangent or d1 (15..21),
    // and the guessed force (21..24) is passed only with `Start::Loads`
    let finite = vt.iter().enumerate().all(|(i, x)| {
        let used = !(c.pinned && (15..21).contains(&i)) && (i < 21 || c.start == Start::Loads);
        !used || x.is_finite()
    });
    let g = |i: usize| [vt[i], vt[i + 1], vt[i + 2]];
    let k = Stiffness {
        k0: vt[0],
        k3: vt[1],
    };
    let len = vt[2];
    let base = Pose {
        position: g(3),
        tangent: g(6),
        d1: g(9),
    };
    let tip = Pose {
        position: g(12),
        tangent: g(15),
        d1: g(18),
    };
    let opts: BvpOptions<T> = BvpOptions {
        stability: c.stability,
        ..BvpOptions::default()
    };
    let tol = opts.tol.to_f64();
    let eps = T::EPS.to_f64();
    let guess_m = p.loads.map(|l| l.1).unwrap_or([0.0; 3]);
    let loads_guess = Loads {
        force: g(21),
        moment: to::<T>(guess_m),
    };
    let run = |tip: Pose<T>, guess: Guess<'_, T>| {
        if c.pinned {
            WorldRod::pinned_with(k, len, base, tip.position, guess, &opts)
        } else {
            WorldRod::clamped_with(k, len, base, tip, guess, &opts)
        }
    };
    let first = match c.start {
        Start::Cold | Start::Warm => run(tip, Guess::None),
        Start::Loads => run(tip, Guess::Loads(loads_guess)),
    };
    let (result, target) = match (c.start, &first) {
        (Start::Warm, Ok(s)) => {
            let d = T::c(unit(c.nudge) / 4.0 - 0.125) * len;
            let mut moved = tip;
            moved.position[0] = moved.position[0] + d;
            (run(moved, Guess::Warm(s)), moved)
        }
        _ => (first, tip),
    };
    let ctx = |what: &str| format!("{name} {c:?}: {what}");
    if !finite {
        return match result {
            Err(BvpError::NotFinite) => Ok(()),
            other => Err(ctx(&format!("non-finite input gave {other:?}"))),
        };
    }
    // the scales K0, K3, K0/L, K0/L² in f64 from the T inputs: `Scale` exactly where one is
    // not a normal number of T (within 8 ε of MIN_POSITIVE or MAX either outcome)
    let (k0_64, k3_64, len64) = (k.k0.to_f64(), k.k3.to_f64(), len.to_f64());
    let (lo, hi) = (T::MIN_POSITIVE.to_f64(), T::MAX.to_f64());
    let scales = [k0_64, k3_64, k0_64 / len64, k0_64 / len64 / len64];
    let positive = k0_64 > 0.0 && k3_64 > 0.0 && len64 > 0.0;
    let off_scale = positive && scales.iter().any(|&v| !(lo..=hi).contains(&v));
    let scale_decided = scales
        .iter()
        .all(|&v| [lo, hi].iter().all(|&b| (v - b).abs() > 8.0 * eps * b));
    match (&result, off_scale, scale_decided) {
        (Err(BvpError::Scale), false, true) => {
            return Err(ctx(&format!("Scale for normal scales {scales:?}")))
        }
        (Err(BvpError::Scale), ..) => return Ok(()),
        (other, true, true) => {
            return Err(ctx(&format!(
                "scales {scales:?} out of range gave {other:?}, not Scale"
            )))
        }
        _ => {}
    }
    // reachability in f64 from the T inputs
    let (r0, r1, l64) = (to64(base.position), to64(target.position), len.to_f64());
    let dist = norm(sub(r1, r0));
    // beyond L or not, decided only outside the band |dist − L| ≤ 64 ε max(L, dist) where the
    // roundings of the two sides can put the kernel's own test either way; the side is the sign
    // of dist − L itself (a threshold of L (1 + 64 ε) for the side disagreed with the band by a
    // rounding at its edge: fuzz finding pinned-edge-of-reach-band-f64-1, dist − L = 64.0 ε L)
    let unreachable = dist > l64;
    let decided = (dist - l64).abs() > 64.0 * eps * l64.max(dist);
    match result {
        Ok(s) => {
            if unreachable && decided {
                return Err(ctx(&format!(
                    "solved an unreachable target |r1 − r0| = {dist} > L"
                )));
            }
            check_solution(&s, k, len, base, target, c.pinned, tol, eps).map_err(|m| ctx(&m))
        }
        Err(BvpError::Unreachable { .. }) => {
            if !unreachable && decided && l64 > 0.0 {
                Err(ctx(&format!(
                    "Unreachable for |r1 − r0| = {dist} < L = {l64}"
                )))
            } else {
                Ok(())
            }
        }
        Err(BvpError::NoConvergence { residual, .. }) => {
            if residual <= tol {
                Err(ctx(&format!(
                    "NoConvergence with residual {residual} ≤ tol {tol}"
                )))
            } else {
                Ok(())
            }
        }
        Err(BvpError::NotFinite) => Err(ctx("NotFinite on finite input")),
        Err(BvpError::Scale) => Ok(()),
        Err(BvpError::NonPositiveLength | BvpError::World(_)) => Ok(()),
    }
}

/// A returned solution: finite, converged, and its residual as claimed.
#[allow(clippy::too_many_arguments)]
fn check_solution<T: Real>(
    s: &BvpSolution<T>,
    k: Stiffness<T>,
    len: T,
    base: Pose<T>,
    tip: Pose<T>,
    pinned: bool,
    tol: f64,
    eps: f64,
) -> Result<(), String> {
    let vals = [s.base.force, s.base.moment, s.tip.force, s.tip.moment];
    if !vals.iter().all(|v| v.iter().all(|x| x.is_finite())) {
        return Err(format!("non-finite loads {vals:?}"));
    }
    let claimed = s.residual.to_f64();
    let l = len.to_f64();
    let k0 = k.k0.to_f64();
    // pinned: the tip-moment part is allowed up to tol · max(1, |F| L²/K0) (BvpOptions::tol)
    // (norm by hypot: with K0 near 1e-231 (raw inputs) the forces' squares underflow)
    let fl = norm(to64(s.base.force)) * (l / k0) * l;
    let allowed = if pinned { tol * fl.max(1.0) } else { tol };
    if !(claimed <= allowed) {
        return Err(format!("Ok with residual {claimed} > allowed {allowed}"));
    }
    let st = s
        .rod
        .state(len)
        .map_err(|e| format!("the solution's rod has no tip state: {e:?}"))?;
    let dp = norm(sub(to64(st.position), to64(tip.position))) / l;
    let measured = if pinned {
        dp.max(norm(to64(st.moment)) * (l / k0))
    } else {
        let fr = st.frame.map(to64);
        let target = frame(to64(tip.tangent), to64(tip.d1));
        dp.max(angle(&fr, &target))
    };
    // the metric's rounding in T, relative to the rod's scale (position |r(L) − r0| ≤ L)
    let slack =
        64.0 * eps * (1.0 + claimed + (norm(to64(base.position)) + norm(to64(tip.position))) / l);
    if !(measured <= claimed + slack) {
        return Err(format!(
            "claimed residual {claimed:e} < measured {measured:e} (slack {slack:e})"
        ));
    }
    // the base loads read back from the rod
    let b = s
        .rod
        .state(T::ZERO)
        .map_err(|e| format!("no base state: {e:?}"))?;
    let fdev = norm(sub(to64(b.force), to64(s.base.force)));
    let mdev = norm(sub(to64(b.moment), to64(s.base.moment)));
    let fsc = norm(to64(s.base.force)).max(k0 / (l * l));
    let msc = norm(to64(s.base.moment)).max(k0 / l);
    if !(fdev <= 64.0 * eps * fsc && mdev <= 64.0 * eps * msc) {
        return Err(format!(
            "base loads do not read back: ΔF {fdev:e}, ΔM {mdev:e}"
        ));
    }
    Ok(())
}

/// The property: f64 and f32 solves (see the module docs).
pub fn check(c: &BvpCase) -> Result<(), String> {
    let p = problem(c);
    solve::<f64>(c, &p, "f64")?;
    solve::<f32>(c, &p, "f32")
}
