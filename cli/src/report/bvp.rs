//! Report rows for the boundary-value problems (f64): time per clamped–clamped and
//! clamped–pinned solve of `WorldRod::clamped` / `WorldRod::pinned`, warm-started (the tip
//! moved by 1 % of L from the last solution, `Guess::Warm`) and cold (`Guess::None`), beside a
//! shooting peer: the Kirchhoff equations integrated by `ode_solvers`' Dop853 from the base,
//! with a Levenberg–Marquardt Newton on the scaled base loads and a forward-difference Jacobian.
//!
//! # The set
//! Clamped: 16 rods drawn as host-tests' `world_bvp` draws its random round trips (fixed seed):
//! K0 ∈ [1e-2, 10] N·m² (log-uniform), K3 = K0 / U[0.5, 2], L ∈ [0.1, 3] m (log-uniform),
//! random base pose, |F| L²/K0 ∈ [0.1, 10] and |M0| L/K0 ∈ [0.1, 3] (log-uniform, random
//! directions): the clamped target is the closed-form tip pose of that base state. Pinned: 16
//! tip states with zero moment and |F| L²/K0 ∈ [0.1, 8], integrated back to the base (as
//! `world_bvp` draws them). The warm targets move the tip position by 0.01 L perpendicular to
//! the chord (so a rod near full extension is not pushed into buckling or out of reach), the
//! tip frame unchanged; the warm start is the solution at the unmoved target.
//!
//! # Errors
//! Every solution's base loads are evaluated by the closed-form initial-value map
//! (`WorldRod::from_state`, then `state(L)`, itself within 64 ε of MPFR in host-tests): clamped
//! error max(|r(L) − r1|/L, |ω|) (ω the rotation vector from the target frame to D(L)); pinned
//! max(|r(L) − r1|/L, |M(L)| L/K0 / max(1, |F| L²/K0)). In the table in units of ε (2.2e-16);
//! the note gives the largest absolute value. Solves that fail (a typed error, or the peer's
//! iteration budget) are counted in the note and left out of the error statistics.
//!
//! # Matching tolerances
//! The kernel runs with its default tolerance (max(ε^(3/4), 256 ε) = 1.8e-12 on its residual)
//! and the stability test off (the peer has none; the test is an extra conjugate-point scan).
//! The peer's Newton stops at a residual of 1e-11 on its own integration; its ODE tolerance
//! (rtol = atol) is the loosest of 1e-8, 1e-9, … 1e-14 at which every warm solve that converges
//! reproduces the target to ≤ [`BVP_TARGET`] = 1e-10 (the round-trip budget) against
//! the closed form, and as many converge as at 1e-14: its accuracy is at most the kernel's, so
//! the speed ratio is a lower bound. Both are timed on the cases that both solve.
use std::hint::black_box;

use elastica::{BvpError, BvpOptions, Guess, Loads, Pose, Stiffness, WorldRod};
use nalgebra::{DMatrix, DVector};
use ode_solvers::dop_shared::OutputType;
use ode_solvers::{Dop853, SVector, System};

use super::vectors::Stats;
use super::{Ctx, Row};

/// The peer must reproduce the target to this (per unit length, radians).
pub const BVP_TARGET: f64 = 1e-10;
/// The peer's Newton stops at this residual (its own integration).
const PEER_NEWTON_TOL: f64 = 1e-11;
/// The peer's iteration budget (Levenberg–Marquardt steps, each one Jacobian).
const PEER_MAX_ITER: usize = 50;

type V3 = [f64; 3];

fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn scale(s: f64, a: V3) -> V3 {
    a.map(|x| s * x)
}
fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn norm(a: V3) -> f64 {
    dot(a, a).sqrt()
}
fn unit(a: V3) -> V3 {
    scale(1.0 / norm(a), a)
}

/// Rotation vector ω of the rotation taking the frame `target` (rows d1, d2, d3) to `d`:
/// sin θ â = ½ Σ target_i × d_i, cos θ = (Σ target_i · d_i − 1)/2, θ by atan2.
fn rotation_error(d: &[V3; 3], target: &[V3; 3]) -> V3 {
    let mut w = [0.0; 3];
    let mut tr = 0.0;
    for (a, b) in target.iter().zip(d) {
        w = add(w, scale(0.5, cross(*a, *b)));
        tr += dot(*a, *b);
    }
    let s = norm(w);
    if s == 0.0 {
        return [0.0; 3];
    }
    let theta = s.atan2(0.5 * (tr - 1.0));
    scale(theta / s, w)
}

/// Deterministic xorshift64 (fixed seed): the set is the same in every run.
struct Rng(u64);

impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn uniform(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.unit()
    }
    fn log_uniform(&mut self, a: f64, b: f64) -> f64 {
        (self.uniform(a.ln(), b.ln())).exp()
    }
    fn direction(&mut self) -> V3 {
        loop {
            let v = [
                self.uniform(-1.0, 1.0),
                self.uniform(-1.0, 1.0),
                self.uniform(-1.0, 1.0),
            ];
            let n = norm(v);
            if n > 0.1 && n <= 1.0 {
                return scale(1.0 / n, v);
            }
        }
    }
}

/// One problem of a set (module docs).
#[derive(Clone, Copy, Debug)]
struct Case {
    k: Stiffness<f64>,
    len: f64,
    base: Pose<f64>,
    /// The generating base loads (a solution for `tip`).
    loads: Loads<f64>,
    /// The target (pinned: its position).
    tip: Pose<f64>,
    /// The warm target: the tip position moved by 0.01 L.
    warm: Pose<f64>,
}

impl Case {
    fn frame0(&self) -> [V3; 3] {
        frame_of(&self.base)
    }
}

fn frame_of(p: &Pose<f64>) -> [V3; 3] {
    [p.d1, cross(p.tangent, p.d1), p.tangent]
}

/// A random pose: position in [−1, 1]³, random tangent and d1.
fn random_pose(rng: &mut Rng) -> Pose<f64> {
    let t = rng.direction();
    let v = rng.direction();
    Pose {
        position: [
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
        ],
        tangent: t,
        d1: unit(sub(v, scale(dot(v, t), t))),
    }
}

fn pose_of(st: &elastica::WorldState<f64>) -> Pose<f64> {
    Pose {
        position: st.position,
        tangent: st.frame[2],
        d1: st.frame[0],
    }
}

/// The verification set of `kind` (module docs); draws whose closed form fails are skipped.
/// Clamped: a random base state integrated to σ = L. Pinned: a random tip state with zero
/// moment (|F| L²/K0 ∈ [0.1, 8]) integrated back to σ = −L, as host-tests' `world_bvp` draws
/// them, so that the generating loads solve the pinned problem.
fn cases(kind: Kind) -> Vec<Case> {
    let mut rng = Rng(match kind {
        Kind::Clamped => 0x15b0_7a11_c0ff_ee15,
        Kind::Pinned => 0x9e37_79b9_7f4a_7c15,
    });
    let mut out = Vec::new();
    while out.len() < 16 {
        let k0 = rng.log_uniform(1e-2, 10.0);
        let k = Stiffness {
            k0,
            k3: k0 / rng.uniform(0.5, 2.0),
        };
        let len = rng.log_uniform(0.1, 3.0);
        let start = random_pose(&mut rng);
        let (fmax, mmax) = match kind {
            Kind::Clamped => (10.0, 3.0),
            Kind::Pinned => (8.0, 0.0),
        };
        let force = scale(
            rng.log_uniform(0.1, fmax) * k0 / (len * len),
            rng.direction(),
        );
        let moment = match kind {
            Kind::Clamped => scale(rng.log_uniform(0.1, mmax) * k0 / len, rng.direction()),
            Kind::Pinned => [0.0; 3],
        };
        let dir = rng.direction();
        let Ok(rod) = WorldRod::from_state(
            k,
            start.position,
            start.tangent,
            Some(start.d1),
            force,
            moment,
        ) else {
            continue;
        };
        let sigma = match kind {
            Kind::Clamped => len,
            Kind::Pinned => -len,
        };
        let Ok(st) = rod.state(sigma) else {
            continue;
        };
        let (base, loads, tip) = match kind {
            Kind::Clamped => (start, Loads { force, moment }, pose_of(&st)),
            Kind::Pinned => (
                pose_of(&st),
                Loads {
                    force,
                    moment: st.moment,
                },
                start,
            ),
        };
        // the move is perpendicular to the chord: the distance to the base stays (to 5e-5 L),
        // so a rod near full extension is not pushed into buckling or past its reach
        let chord = unit(sub(tip.position, base.position));
        let step = unit(sub(dir, scale(dot(dir, chord), chord)));
        let warm = Pose {
            position: add(tip.position, scale(0.01 * len, step)),
            ..tip
        };
        out.push(Case {
            k,
            len,
            base,
            loads,
            tip,
            warm,
        });
    }
    out
}

/// Clamped–clamped or clamped–pinned.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Clamped,
    Pinned,
}

/// The closed-form check of base loads against a target (module docs): dimensionless error.
fn tip_error(kind: Kind, c: &Case, target: &Pose<f64>, l: &Loads<f64>) -> f64 {
    let tip = WorldRod::from_state(
        c.k,
        c.base.position,
        c.base.tangent,
        Some(c.base.d1),
        l.force,
        l.moment,
    )
    .and_then(|r| r.state(c.len));
    let Ok(st) = tip else {
        return f64::INFINITY;
    };
    let dp = norm(sub(st.position, target.position)) / c.len;
    let other = match kind {
        Kind::Clamped => norm(rotation_error(&st.frame, &frame_of(target))),
        Kind::Pinned => {
            let fs = norm(l.force) * c.len * c.len / c.k.k0;
            norm(st.moment) * c.len / c.k.k0 / fs.max(1.0)
        }
    };
    let e = dp.max(other);
    if e.is_nan() {
        f64::INFINITY
    } else {
        e
    }
}

// ---------------------------------------------------------------------------------------------
// The shooting peer.

/// State (r, d1, d2, d3, M) of the Kirchhoff rod, world frame.
type KState = SVector<f64, 15>;

/// The Kirchhoff equations with a constant force F (no distributed load): r' = d3,
/// d_i' = u × d_i with the Darboux vector u = (M·d1/K0) d1 + (M·d2/K0) d2 + (M·d3/K3) d3, and
/// M' = F × d3 (the convention of `WorldRod`: M(σ) = M0 + F × (r(σ) − r0)).
struct Kirchhoff {
    k0: f64,
    k3: f64,
    force: V3,
}

fn v3(y: &KState, i: usize) -> V3 {
    [y[i], y[i + 1], y[i + 2]]
}

impl System<f64, KState> for Kirchhoff {
    fn system(&self, _s: f64, y: &KState, dy: &mut KState) {
        let (d1, d2, d3, m) = (v3(y, 3), v3(y, 6), v3(y, 9), v3(y, 12));
        let u = add(
            add(
                scale(dot(m, d1) / self.k0, d1),
                scale(dot(m, d2) / self.k0, d2),
            ),
            scale(dot(m, d3) / self.k3, d3),
        );
        let parts = [
            d3,
            cross(u, d1),
            cross(u, d2),
            cross(u, d3),
            cross(self.force, d3),
        ];
        for (j, p) in parts.iter().enumerate() {
            for (i, x) in p.iter().enumerate() {
                dy[3 * j + i] = *x;
            }
        }
    }
}

/// Tip position and frame of base loads by Dop853 at tolerance `tol` (rtol = atol).
fn shoot(c: &Case, l: &Loads<f64>, tol: f64) -> Option<(V3, [V3; 3])> {
    let [d1, d2, d3] = c.frame0();
    let mut y0 = KState::zeros();
    for (j, p) in [c.base.position, d1, d2, d3, l.moment].iter().enumerate() {
        for (i, x) in p.iter().enumerate() {
            y0[3 * j + i] = *x;
        }
    }
    let sys = Kirchhoff {
        k0: c.k.k0,
        k3: c.k.k3,
        force: l.force,
    };
    // Sparse output (every accepted step; the last one is clipped to land on L): the dense
    // output's value at x_end is not reliable in ode_solvers 0.6.2 (see rods.rs).
    let mut s = Dop853::new(sys, 0.0, c.len, c.len, y0, tol, tol);
    s.set_output(OutputType::Sparse);
    s.integrate().ok()?;
    let y = s.y_out().last()?;
    Some((v3(y, 0), [v3(y, 3), v3(y, 6), v3(y, 9)]))
}

/// The peer's problem: the unknowns x (scaled: F L²/K0, M0 L/K0; pinned only F, with
/// M0 = F × (r0 − r1)) and the residual, as `WorldRod::clamped` / `pinned` define them.
struct Shooting<'a> {
    kind: Kind,
    case: &'a Case,
    target: Pose<f64>,
    tol: f64,
}

impl Shooting<'_> {
    fn n(&self) -> usize {
        match self.kind {
            Kind::Clamped => 6,
            Kind::Pinned => 3,
        }
    }

    fn loads(&self, x: &DVector<f64>) -> Loads<f64> {
        let c = self.case;
        let (fs, ms) = (c.k.k0 / (c.len * c.len), c.k.k0 / c.len);
        let force = [x[0] * fs, x[1] * fs, x[2] * fs];
        let moment = match self.kind {
            Kind::Clamped => [x[3] * ms, x[4] * ms, x[5] * ms],
            Kind::Pinned => cross(force, sub(c.base.position, self.target.position)),
        };
        Loads { force, moment }
    }

    fn unknowns(&self, l: &Loads<f64>) -> DVector<f64> {
        let c = self.case;
        let (fs, ms) = (c.k.k0 / (c.len * c.len), c.k.k0 / c.len);
        let v = [
            l.force[0] / fs,
            l.force[1] / fs,
            l.force[2] / fs,
            l.moment[0] / ms,
            l.moment[1] / ms,
            l.moment[2] / ms,
        ];
        DVector::from_iterator(self.n(), v.into_iter().take(self.n()))
    }

    fn residual(&self, x: &DVector<f64>) -> Option<DVector<f64>> {
        let (r, d) = shoot(self.case, &self.loads(x), self.tol)?;
        let dp = scale(1.0 / self.case.len, sub(r, self.target.position));
        let v = match self.kind {
            Kind::Clamped => {
                let w = rotation_error(&d, &frame_of(&self.target));
                vec![dp[0], dp[1], dp[2], w[0], w[1], w[2]]
            }
            Kind::Pinned => dp.to_vec(),
        };
        let v = DVector::from_vec(v);
        v.iter().all(|x| x.is_finite()).then_some(v)
    }

    /// Levenberg–Marquardt from `x`: each iteration a forward-difference Jacobian (step
    /// √tol · max(1, |x_j|): the integration's error over the step), then the damped normal
    /// equations (JᵀJ + μ diag(JᵀJ)) δ = −Jᵀ r, μ divided by 3 after a decrease of ‖r‖ and
    /// multiplied by 4 (up to 8 times) otherwise. The loads when ‖r‖∞ ≤ 1e-11.
    fn solve(&self, start: &Loads<f64>) -> Option<Loads<f64>> {
        let n = self.n();
        let mut x = self.unknowns(start);
        let mut r = self.residual(&x)?;
        let mut mu = 1e-6;
        let h0 = self.tol.max(f64::EPSILON).sqrt();
        for _ in 0..PEER_MAX_ITER {
            if r.amax() <= PEER_NEWTON_TOL {
                return Some(self.loads(&x));
            }
            let mut jac = DMatrix::zeros(r.len(), n);
            for j in 0..n {
                let h = h0 * x[j].abs().max(1.0);
                let mut xp = x.clone();
                xp[j] += h;
                let rp = self.residual(&xp)?;
                jac.set_column(j, &((rp - &r) / h));
            }
            let jtj = jac.transpose() * &jac;
            let g = jac.transpose() * &r;
            let r2 = r.norm_squared();
            let mut improved = false;
            for _ in 0..8 {
                let mut a = jtj.clone();
                for i in 0..n {
                    a[(i, i)] += mu * jtj[(i, i)].max(1e-12);
                }
                let Some(delta) = a.cholesky().map(|ch| ch.solve(&(-&g))) else {
                    mu *= 4.0;
                    continue;
                };
                let xt = &x + &delta;
                if let Some(rt) = self.residual(&xt) {
                    if rt.norm_squared() < r2 {
                        x = xt;
                        r = rt;
                        mu = (mu / 3.0).max(1e-12);
                        improved = true;
                        break;
                    }
                }
                mu *= 4.0;
            }
            if !improved {
                return None;
            }
        }
        (r.amax() <= PEER_NEWTON_TOL).then(|| self.loads(&x))
    }
}

/// The peer's cold start: the circular force-free rod through the target's distance, bent
/// towards it (clamped, as the kernel's continuation starts); the small-deflection cantilever
/// F = 3 K0 d⊥ / L³ (pinned).
fn peer_cold_guess(kind: Kind, c: &Case, target: &Pose<f64>) -> Loads<f64> {
    let t0 = c.base.tangent;
    let d = sub(target.position, c.base.position);
    let perp = sub(d, scale(dot(d, t0), t0));
    let nhat = if norm(perp) > 1e-12 * c.len {
        unit(perp)
    } else {
        c.base.d1
    };
    match kind {
        Kind::Clamped => {
            // sin θ / θ = chord / L, θ = κ L / 2 ∈ [0, π), by bisection
            let ratio = (norm(d) / c.len).min(1.0);
            let (mut lo, mut hi) = (0.0f64, std::f64::consts::PI);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                let f = if mid == 0.0 { 1.0 } else { mid.sin() / mid };
                if f > ratio {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            // κ = 2θ/L, θ = (lo + hi)/2
            let kappa = (lo + hi) / c.len;
            Loads {
                force: [0.0; 3],
                moment: scale(c.k.k0 * kappa, cross(t0, nhat)),
            }
        }
        Kind::Pinned => Loads {
            force: scale(3.0 * c.k.k0 / c.len.powi(3), perp),
            moment: [0.0; 3],
        },
    }
}

// ---------------------------------------------------------------------------------------------
// The rows.

/// One timed problem: the solve to time, and its solution's loads (None: failed).
type Solve<'a> = Box<dyn Fn() -> Option<Loads<f64>> + 'a>;

/// One implementation's work on a set: (case, target, solve) per case.
type Work<'a> = Vec<(&'a Case, Pose<f64>, Solve<'a>)>;

/// The closed-form error of every solve (None: failed).
fn errors(kind: Kind, work: &Work<'_>) -> Vec<Option<f64>> {
    work.iter()
        .map(|(c, target, solve)| solve().map(|l| tip_error(kind, c, target, &l)))
        .collect()
}

/// The row of one implementation: errors of its converged solves, time per solve over the
/// cases `timed` (the ones both implementations solve).
fn row(
    ctx: &Ctx,
    kernel: &'static str,
    imp: &'static str,
    ours: bool,
    work: &Work<'_>,
    errs: &[Option<f64>],
    timed: &[usize],
    setting: &str,
) -> Row {
    let ok: Vec<f64> = errs.iter().flatten().copied().collect();
    let worst = ok.iter().copied().fold(0.0, f64::max);
    let scaled: Vec<f64> = ok.iter().map(|e| e / f64::EPSILON).collect();
    let failed = errs.len() - ok.len();
    let cases: Vec<&Solve<'_>> = timed
        .iter()
        .filter_map(|&i| work.get(i))
        .map(|w| &w.2)
        .collect();
    let timing = ctx.time::<f64>(cases.len(), || {
        for solve in &cases {
            black_box(solve());
        }
    });
    let fail = if failed == 0 {
        String::new()
    } else {
        format!(", {failed}/{} did not converge", errs.len())
    };
    Row::new(kernel, "f64", imp, ours, timing)
        .with_err(Stats::of(&scaled), "ε (tip: |Δr|/L, rad)")
        .with_note(format!(
            "{setting}max tip error {worst:.1e}{fail}; timed on the {} of {} both solve",
            cases.len(),
            errs.len()
        ))
}

/// Implementation name of the peer rows.
pub const PEER: &str = "shooting Dop853 + Newton (ode_solvers)";

/// The four rows of each implementation: (kernel, problem, warm start).
const ROWS: [(&str, Kind, bool); 4] = [
    ("bvp clamped warm", Kind::Clamped, true),
    ("bvp clamped cold", Kind::Clamped, false),
    ("bvp pinned warm", Kind::Pinned, true),
    ("bvp pinned cold", Kind::Pinned, false),
];

/// The kernel's solve of `c` towards `target` from `guess`.
fn ours(
    kind: Kind,
    c: &Case,
    target: Pose<f64>,
    guess: Guess<'_, f64>,
    opts: &BvpOptions<f64>,
) -> Result<elastica::BvpSolution<f64>, BvpError> {
    match kind {
        Kind::Clamped => WorldRod::clamped_with(c.k, c.len, c.base, target, guess, opts),
        Kind::Pinned => WorldRod::pinned_with(c.k, c.len, c.base, target.position, guess, opts),
    }
}

/// The peer's solve of `c` towards `target` from the loads `start`.
fn peer(
    kind: Kind,
    c: &Case,
    target: Pose<f64>,
    start: &Loads<f64>,
    tol: f64,
) -> Option<Loads<f64>> {
    Shooting {
        kind,
        case: c,
        target,
        tol,
    }
    .solve(start)
}

/// All BVP rows: ours and the peer's, per kernel.
pub fn bvp(ctx: &Ctx, rows: &mut Vec<Row>) -> Result<(), String> {
    let sets = [cases(Kind::Clamped), cases(Kind::Pinned)];
    let set = |kind: Kind| match kind {
        Kind::Clamped => &sets[0],
        Kind::Pinned => &sets[1],
    };
    let opts = BvpOptions {
        stability: false,
        ..BvpOptions::default()
    };
    // The solutions the warm starts come from (untimed), from the generating loads; the
    // peer's warm starts are the same loads.
    let prev: Vec<Vec<Option<elastica::BvpSolution<f64>>>> = [Kind::Clamped, Kind::Pinned]
        .iter()
        .map(|&kind| {
            set(kind)
                .iter()
                .map(|c| ours(kind, c, c.tip, Guess::Loads(c.loads), &opts).ok())
                .collect()
        })
        .collect();
    let prev_of = |kind: Kind| match kind {
        Kind::Clamped => &prev[0],
        Kind::Pinned => &prev[1],
    };
    // The peer's ODE tolerance from the warm solves (module docs): the loosest at which every
    // warm solve that converges is within BVP_TARGET and as many converge as at 1e-14.
    let warm_run = |t: f64| -> (usize, bool) {
        let mut n = 0;
        let mut within = true;
        for kind in [Kind::Clamped, Kind::Pinned] {
            for c in set(kind) {
                if let Some(l) = peer(kind, c, c.warm, &c.loads, t) {
                    n += 1;
                    within &= tip_error(kind, c, &c.warm, &l) <= BVP_TARGET;
                }
            }
        }
        (n, within)
    };
    let tightest = 1e-14;
    let (n_best, _) = warm_run(tightest);
    let tol = (8..14)
        .map(|k| 10f64.powi(-k))
        .find(|&t| {
            let (n, within) = warm_run(t);
            within && n >= n_best
        })
        .unwrap_or(tightest);
    for (kernel, kind, warm) in ROWS {
        let mut mine: Work<'_> = Vec::new();
        let mut theirs: Work<'_> = Vec::new();
        for (c, p) in set(kind).iter().zip(prev_of(kind)) {
            let target = if warm { c.warm } else { c.tip };
            let solve: Solve<'_> = match (warm, p) {
                (true, Some(p)) => Box::new(move || {
                    ours(kind, c, target, Guess::Warm(p), &opts)
                        .ok()
                        .map(|s| s.base)
                }),
                (true, None) => Box::new(|| None),
                (false, _) => Box::new(move || {
                    ours(kind, c, target, Guess::None, &opts)
                        .ok()
                        .map(|s| s.base)
                }),
            };
            mine.push((c, target, solve));
            let start = if warm {
                c.loads
            } else {
                peer_cold_guess(kind, c, &target)
            };
            theirs.push((
                c,
                target,
                Box::new(move || peer(kind, c, target, &start, tol)),
            ));
        }
        let (e_mine, e_theirs) = (errors(kind, &mine), errors(kind, &theirs));
        let both: Vec<usize> = (0..mine.len())
            .filter(|&i| {
                e_mine.get(i).is_some_and(Option::is_some)
                    && e_theirs.get(i).is_some_and(Option::is_some)
            })
            .collect();
        let timed = if both.is_empty() {
            (0..mine.len()).collect()
        } else {
            both
        };
        let setting = format!("tol {:.1e}, stability test off, ", opts.tol);
        rows.push(row(
            ctx, kernel, "elastica", true, &mine, &e_mine, &timed, &setting,
        ));
        let setting = format!("ODE tol {tol:.0e}, Newton to 1e-11, ");
        rows.push(row(
            ctx, kernel, PEER, false, &theirs, &e_theirs, &timed, &setting,
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The peer's integration agrees with the closed form, and its Newton recovers the loads
    /// of a warm target; the set is reachable and deterministic.
    #[test]
    fn peer_matches_closed_form() {
        let set = cases(Kind::Clamped);
        assert_eq!(set.len(), 16);
        for c in set.iter().take(4) {
            let (r, d) = shoot(c, &c.loads, 1e-13).unwrap_or(([f64::NAN; 3], [[f64::NAN; 3]; 3]));
            let dp = norm(sub(r, c.tip.position)) / c.len;
            let dw = norm(rotation_error(&d, &frame_of(&c.tip)));
            assert!(dp < 1e-9 && dw < 1e-9, "{dp:e} {dw:e} {c:?}");
            assert!(norm(sub(c.warm.position, c.base.position)) < c.len);
            let s = Shooting {
                kind: Kind::Clamped,
                case: c,
                target: c.warm,
                tol: 1e-13,
            };
            let l = s.solve(&c.loads);
            assert!(
                l.is_some_and(|l| tip_error(Kind::Clamped, c, &c.warm, &l) < 1e-9),
                "{c:?}"
            );
        }
        assert_eq!(cases(Kind::Clamped)[3].len, set[3].len);
        // pinned: the generating loads solve the pinned problem (zero tip moment)
        for c in cases(Kind::Pinned).iter().take(4) {
            assert!(
                tip_error(Kind::Pinned, c, &c.tip, &c.loads) < 1e-12,
                "{c:?}"
            );
        }
    }

    #[test]
    fn rotation_error_is_the_rotation_vector() {
        let id = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        let a = 2.5f64; // past π/2: the arcsin form would fail here
        let rz = [
            [a.cos(), a.sin(), 0.0],
            [-a.sin(), a.cos(), 0.0],
            [0.0, 0.0, 1.0],
        ];
        let w = rotation_error(&rz, &id);
        assert!(
            (w[2].abs() - a).abs() < 1e-14 && w[0] == 0.0 && w[1] == 0.0,
            "{w:?}"
        );
        assert_eq!(rotation_error(&id, &id), [0.0; 3]);
    }
}
