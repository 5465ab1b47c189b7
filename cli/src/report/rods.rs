//! Report rows for the rod kernels (positions only, sample with tangent, sample with
//! everything, uniform grid, construction) and their peers: a naive composition of the
//! paper's eq. 2.34 that calls the `ellip` crate per term, and integrating the equilibrium ODE
//! r'' = M × r', M = e_k × r + λ e_k (eq. 2.22) with the `ode_solvers` crate (Dopri5 = RK45,
//! Dop853, fixed-step Rk4) to a matching accuracy (≤ 1e-10 absolute) from the reference state
//! at s = 0.
//!
//! Error of a position: |r − r_ref| / (eps · max(1, |s|, √u3)) as in host-tests/tests/rod_common
//! (issue 4's budget scale); of a tangent: |t − t_ref| / (eps · max(1, |s|)); a sample's error
//! is the larger of the two.
use std::hint::black_box;

use elastica::{FrameWant, Rod, RodFrame, Want};
use elastica_elliptic::jacobi_am;
use elastica_real::Real;
use ode_solvers::{Dop853, Dopri5, Rk4, System, Vector6};

use super::vectors::{diff, prec_name, Ref, Stats, Table};
use super::{rejected_note, Ctx, Row};

/// One reference point on a rod.
struct Pt<T> {
    rod: usize,
    s: T,
    /// Position error scale max(1, |s|, √u3).
    scale: f64,
    r: [Ref; 3],
    t: [Ref; 3],
}

fn vec_err(x: [f64; 3], r: &[Ref; 3]) -> f64 {
    x.iter()
        .zip(r.iter())
        .map(|(x, r)| diff(*x, *r).powi(2))
        .sum::<f64>()
        .sqrt()
}

/// Rows of a rod file: the rods (built once) and the points.
struct RodSet<T> {
    params: Vec<(T, T, T)>,
    rods: Vec<Option<Rod<T>>>,
    pts: Vec<Pt<T>>,
    /// Grid files: (rod, h, number of points).
    grid: Vec<(usize, T, usize)>,
}

fn load<T: Real>(ctx: &Ctx, file: &str) -> Result<RodSet<T>, String> {
    let t = Table::load(&ctx.vectors, file)?;
    let (l, tp, a, u3) = (
        t.f64s("lambda")?,
        t.f64s("tp")?,
        t.f64s("a")?,
        t.f64s("u3")?,
    );
    let is_grid = file.starts_with("rodgrid");
    let s: Vec<f64> = if is_grid {
        let (h, k) = (t.f64s("h")?, t.f64s("k")?);
        h.iter().zip(k).map(|(h, k)| h * k).collect()
    } else {
        t.f64s("s")?
    };
    let hs = if is_grid { t.f64s("h")? } else { vec![] };
    let refs: Vec<Vec<Ref>> = ["x", "y", "z", "tx", "ty", "tz"]
        .iter()
        .map(|c| t.refs(c))
        .collect::<Result<_, _>>()?;
    let mut set = RodSet {
        params: vec![],
        rods: vec![],
        pts: vec![],
        grid: vec![],
    };
    for i in 0..t.len() {
        let g = |v: &Vec<f64>| v.get(i).copied().unwrap_or(f64::NAN);
        let p = (T::c(g(&l)), T::c(g(&tp)), T::c(g(&a)));
        let h = T::c(hs.get(i).copied().unwrap_or(0.0));
        let new_rod = set.params.last() != Some(&p)
            || (is_grid && set.grid.last().is_some_and(|&(_, gh, _)| gh != h));
        if new_rod {
            set.params.push(p);
            set.rods.push(Rod::new(p.0, p.1, p.2).ok());
            if is_grid {
                set.grid.push((set.rods.len() - 1, h, 0));
            }
        }
        if let Some(gl) = set.grid.last_mut() {
            gl.2 += 1;
        }
        let r = |j: usize| {
            refs.get(j).and_then(|v| v.get(i)).copied().unwrap_or(Ref {
                hi: f64::NAN,
                lo: 0.0,
            })
        };
        let si = g(&s);
        set.pts.push(Pt {
            rod: set.rods.len() - 1,
            s: T::c(si),
            scale: 1f64.max(si.abs()).max(g(&u3).max(0.0).sqrt()),
            r: [r(0), r(1), r(2)],
            t: [r(3), r(4), r(5)],
        });
    }
    Ok(set)
}

fn f64s<T: Real>(x: [T; 3]) -> [f64; 3] {
    x.map(|v| v.to_f64())
}

/// Measure a per-point rod kernel on the rod file at precision T.
fn per_point<T: Real>(
    ctx: &Ctx,
    rows: &mut Vec<Row>,
    set: &RodSet<T>,
    label: &'static str,
    want: Option<Want>,
) {
    let eps = T::EPS.to_f64();
    let mut errs = Vec::new();
    let mut rej = 0;
    // Points paired with their rods, for the timed loop.
    let work: Vec<(&Rod<T>, &Pt<T>)> = set
        .pts
        .iter()
        .filter_map(|p| set.rods.get(p.rod).and_then(|r| r.as_ref()).map(|r| (r, p)))
        .collect();
    rej += set.pts.len() - work.len();
    for (rod, p) in &work {
        match want {
            None => match rod.position(p.s) {
                Ok(x) => errs.push(vec_err(f64s(x), &p.r) / (eps * p.scale)),
                Err(_) => rej += 1,
            },
            Some(w) => match rod.sample(p.s, w) {
                Ok(smp) => {
                    let ep = vec_err(f64s(smp.position), &p.r) / (eps * p.scale);
                    let st = 1f64.max(p.s.to_f64().abs());
                    let et = smp
                        .tangent
                        .map(|t| vec_err(f64s(t), &p.t) / (eps * st))
                        .unwrap_or(f64::INFINITY);
                    errs.push(ep.max(et));
                }
                Err(_) => rej += 1,
            },
        }
    }
    let timing = match want {
        None => ctx.time::<T>(work.len(), || {
            for (rod, p) in &work {
                let _ = black_box(black_box(*rod).position(black_box(p.s)));
            }
        }),
        Some(w) => ctx.time::<T>(work.len(), || {
            for (rod, p) in &work {
                let _ = black_box(black_box(*rod).sample(black_box(p.s), w));
            }
        }),
    };
    let unit = if want.is_some() {
        "eps·scale (pos, tangent)"
    } else {
        "eps·max(1,|s|,√u3)"
    };
    rows.push(
        Row::ours(label, prec_name::<T>(), timing)
            .with_err(Stats::of(&errs), unit)
            .with_note(rejected_note(rej, set.pts.len())),
    );
}

/// Rod construction from (λ, tP, a) (time only; its accuracy shows in the position rows).
fn construction<T: Real>(ctx: &Ctx, rows: &mut Vec<Row>, set: &RodSet<T>) {
    let timing = ctx.time::<T>(set.params.len(), || {
        for &(l, t, a) in &set.params {
            let _ = black_box(Rod::new(black_box(l), black_box(t), black_box(a)));
        }
    });
    rows.push(Row::ours("rod construction", prec_name::<T>(), timing));
}

/// Uniform grid s = k·h via `positions_grid`, time per point.
fn grid<T: Real>(ctx: &Ctx, rows: &mut Vec<Row>, set: &RodSet<T>) {
    let eps = T::EPS.to_f64();
    let nmax = set.grid.iter().map(|g| g.2).max().unwrap_or(0);
    let mut out = vec![[T::ZERO; 3]; nmax];
    let mut errs = Vec::new();
    let mut rej = 0;
    let mut first = 0usize;
    let mut work = Vec::new();
    for &(ri, h, n) in &set.grid {
        let pts = set.pts.get(first..first + n).unwrap_or(&[]);
        first += n;
        let Some(Some(rod)) = set.rods.get(ri) else {
            rej += n;
            continue;
        };
        let buf = out.get_mut(..n).unwrap_or(&mut []);
        if rod.positions_grid(T::ZERO, h, buf).is_err() {
            rej += n;
            continue;
        }
        for (x, p) in buf.iter().zip(pts) {
            errs.push(vec_err(f64s(*x), &p.r) / (eps * p.scale));
        }
        work.push((rod, h, n));
    }
    let calls: usize = work.iter().map(|w| w.2).sum();
    let timing = ctx.time::<T>(calls, || {
        for &(rod, h, n) in &work {
            let buf = out.get_mut(..n).unwrap_or(&mut []);
            let _ = black_box(rod.positions_grid(T::ZERO, black_box(h), buf));
            black_box(&buf);
        }
    });
    rows.push(
        Row::ours("rod grid (per point)", prec_name::<T>(), timing)
            .with_err(Stats::of(&errs), "eps·max(1,|s|,√u3)")
            .with_note(rejected_note(rej, set.pts.len())),
    );
}

// ---------------------------------------------------------------------------------------------
// Peers (f64).

/// Naive composition of eq. 2.34 with the `ellip` crate: Ψ = am(c_Ψ s | m) (this workspace's
/// Jacobi, since `ellip` has none), u = u3 − (u3 − u2) sin²Ψ, φ = λs/2 + (2tP − λa)/(2c_Ψ u3)
/// Π(n; Ψ | m) (+ φ_cor of eq. 2.35 with the Π term dropped when n = 1, ERRATA B12),
/// z = (a − u1)s/2 − 2c_Ψ E(Ψ | m), with the kernel's roots u1 ≤ u2 ≤ u3.
fn naive(rod: &Rod<f64>, s: f64) -> Option<[f64; 3]> {
    let c = rod.constants();
    let (l, t, a) = (c.lambda, c.tp, c.a);
    let cpsi = 0.5 * (c.u3 - c.u1).sqrt();
    let psi = jacobi_am(cpsi * s, c.m).ok()?;
    let sn = psi.sin();
    let u = c.u3 - (c.u3 - c.u2) * sn * sn;
    let phi = if c.n == 1.0 {
        let sp = c.s_per?;
        l * s / 2.0 + ((s / sp - 0.5).floor() + 1.0) * std::f64::consts::PI
    } else {
        let pi = ::ellip::ellippiinc(psi, c.n, c.m).ok()?;
        l * s / 2.0 + (2.0 * t - l * a) / (2.0 * cpsi * c.u3) * pi
    };
    let e = ::ellip::ellipeinc(psi, c.m).ok()?;
    let z = 0.5 * (a - c.u1) * s - 2.0 * cpsi * e;
    let rho = u.max(0.0).sqrt();
    Some([rho * phi.cos(), rho * phi.sin(), z])
}

fn naive_row(ctx: &Ctx, rows: &mut Vec<Row>, set: &RodSet<f64>) {
    let eps = f64::EPSILON;
    let work: Vec<(&Rod<f64>, &Pt<f64>)> = set
        .pts
        .iter()
        .filter_map(|p| set.rods.get(p.rod).and_then(|r| r.as_ref()).map(|r| (r, p)))
        .collect();
    let mut errs = Vec::new();
    let mut rej = set.pts.len() - work.len();
    for (rod, p) in &work {
        match naive(rod, p.s) {
            Some(x) => {
                let e = vec_err(x, &p.r) / (eps * p.scale);
                if std::env::var_os("ELASTICA_REPORT_DEBUG").is_some()
                    && e.partial_cmp(&1e3) != Some(std::cmp::Ordering::Less)
                {
                    eprintln!(
                        "  naive: error {e:e} at {:?} s={}: got {x:?}",
                        rod.params(),
                        p.s
                    );
                }
                errs.push(e)
            }
            None => rej += 1,
        }
    }
    let timing = ctx.time::<f64>(work.len(), || {
        for (rod, p) in &work {
            black_box(naive(black_box(rod), black_box(p.s)));
        }
    });
    rows.push(
        Row::new(
            "rod position",
            "f64",
            "naive eq. 2.34 with ellip",
            false,
            timing,
        )
        .with_err(Stats::of(&errs), "eps·max(1,|s|,√u3)")
        .with_note(rejected_note(rej, set.pts.len())),
    );
}

/// The rod's equilibrium ODE r'' = M × r', M = e_k × r + λ e_k = (−y, x, λ) (eq. 2.22), as the
/// first-order system y = (r, r') of the `ode_solvers` crate.
struct Equilibrium {
    lambda: f64,
}

type State = Vector6<f64>;

impl System<f64, State> for Equilibrium {
    fn system(&self, _s: f64, y: &State, dy: &mut State) {
        let (x, yy, tx, ty, tz) = (y[0], y[1], y[3], y[4], y[5]);
        let m = [-yy, x, self.lambda];
        dy[0] = tx;
        dy[1] = ty;
        dy[2] = tz;
        dy[3] = m[1] * tz - m[2] * ty;
        dy[4] = m[2] * tx - m[0] * tz;
        dy[5] = m[0] * ty - m[1] * tx;
    }
}

/// One integration problem: λ, the state at s = 0 and the grid s = k h (k ≥ 1) with references.
struct Ivp<'a> {
    lambda: f64,
    y0: State,
    h: f64,
    /// Grid points after s = 0.
    n: usize,
    pts: &'a [Pt<f64>],
}

fn ivps(set: &RodSet<f64>) -> Vec<Ivp<'_>> {
    let mut v = Vec::new();
    let mut first = 0usize;
    for &(ri, h, n) in &set.grid {
        let pts = set.pts.get(first..first + n).unwrap_or(&[]);
        first += n;
        let (Some(p0), Some(&(l, _, _))) = (pts.first(), set.params.get(ri)) else {
            continue;
        };
        let st = |r: &Ref| r.hi + r.lo;
        let y0 = State::new(
            st(&p0.r[0]),
            st(&p0.r[1]),
            st(&p0.r[2]),
            st(&p0.t[0]),
            st(&p0.t[1]),
            st(&p0.t[2]),
        );
        v.push(Ivp {
            lambda: l,
            y0,
            h,
            n: n.saturating_sub(1),
            pts,
        });
    }
    v
}

/// An `ode_solvers` method and its accuracy setting.
#[derive(Clone, Copy, Debug)]
enum Method {
    /// Dormand–Prince 5(4), adaptive, dense output of order 4 at the grid points.
    Dopri5(f64),
    /// Dormand–Prince 8(5,3), adaptive, dense output of order 7 at the grid points.
    Dop853(f64),
    /// Classical RK4 with this many equal steps per grid interval.
    Rk4(usize),
}

/// Integrate `p` from s = 0 with `m`: the state at every grid point after s = 0 (dense output
/// at dx = h for the adaptive methods; every `sub`-th step of RK4), and the accepted steps.
fn integrate(m: Method, p: &Ivp<'_>) -> (Vec<State>, u32) {
    let sys = Equilibrium { lambda: p.lambda };
    let s_end = p.h * p.n as f64;
    // Dense output: x_out[k] = k h (accumulated), k = 0..=n. The adaptive methods integrate
    // half a grid step past the last point: ode_solvers 0.6.2's output at x_end itself is off
    // when the grid step is longer than the solver's steps (the test
    // `ode_solvers_last_output_is_off`), so every grid point is an interior interpolation.
    // RK4: every step, the k·sub-th is k h.
    let past = s_end + 0.5 * p.h;
    let (ys, stride, steps) = match m {
        Method::Dopri5(tol) => {
            let mut s = Dopri5::new(sys, 0.0, past, p.h, p.y0, tol, tol);
            let st = s.integrate().map(|st| st.accepted_steps).unwrap_or(0);
            (s.y_out().clone(), 1, st)
        }
        Method::Dop853(tol) => {
            let mut s = Dop853::new(sys, 0.0, past, p.h, p.y0, tol, tol);
            let st = s.integrate().map(|st| st.accepted_steps).unwrap_or(0);
            (s.y_out().clone(), 1, st)
        }
        Method::Rk4(sub) => {
            let mut s = Rk4::new(sys, 0.0, p.y0, s_end, p.h / sub as f64);
            let st = s.integrate().map(|st| st.accepted_steps).unwrap_or(0);
            (s.y_out().clone(), sub, st)
        }
    };
    let out = (1..=p.n)
        .map(|k| {
            ys.get(k * stride)
                .copied()
                .unwrap_or(State::repeat(f64::NAN))
        })
        .collect();
    (out, steps)
}

/// Max absolute error and the scaled errors of an integrator's outputs.
fn ode_errors(ivp: &Ivp<'_>, xs: &[State]) -> (f64, Vec<f64>) {
    let mut abs_max = 0f64;
    let mut errs = Vec::new();
    for (x, p) in xs.iter().zip(ivp.pts.iter().skip(1)) {
        let e = vec_err([x[0], x[1], x[2]], &p.r);
        abs_max = abs_max.max(if e.is_nan() { f64::INFINITY } else { e });
        errs.push(e / (f64::EPSILON * p.scale));
    }
    (abs_max, errs)
}

/// Target absolute accuracy of the ODE peers (the goal "faster than RK45 at ≤ 1e-10").
pub const ODE_TARGET: f64 = 1e-10;

/// Run `m` on every problem: max absolute error, scaled errors, accepted steps.
fn ode_run(m: Method, problems: &[Ivp<'_>]) -> (f64, Vec<f64>, u64) {
    let mut worst = 0f64;
    let mut errs = Vec::new();
    let mut steps = 0u64;
    for p in problems {
        let (xs, st) = integrate(m, p);
        let (a, e) = ode_errors(p, &xs);
        worst = worst.max(a);
        errs.extend(e);
        steps += u64::from(st);
    }
    (worst, errs, steps)
}

/// The ODE peers of the grid row (f64): `ode_solvers`' Dopri5 ("RK45"), Dop853 and Rk4 at the
/// loosest setting (tolerance rtol = atol = 1e-10, 1e-11, …; RK4 steps per grid interval 1, 2,
/// 4, …) whose largest absolute position error over every rod reaches [`ODE_TARGET`], from the
/// reference state at s = 0; the note gives the setting, the steps and the error reached.
fn ode_rows(ctx: &Ctx, rows: &mut Vec<Row>, set: &RodSet<f64>) {
    let problems = ivps(set);
    let calls: usize = problems.iter().map(|p| p.n).sum();
    let tols = || (10..=16).map(|k| 10f64.powi(-k));
    let peers: [(&'static str, Vec<Method>); 3] = [
        (
            "RK45 Dormand–Prince (ode_solvers Dopri5)",
            tols().map(Method::Dopri5).collect(),
        ),
        (
            "Dop853 Dormand–Prince 8(5,3) (ode_solvers)",
            tols().map(Method::Dop853).collect(),
        ),
        (
            "RK4 fixed step (ode_solvers Rk4)",
            (0..=12).map(|k| Method::Rk4(1 << k)).collect(),
        ),
    ];
    for (imp, settings) in peers {
        let mut chosen = None;
        for m in settings {
            let (worst, errs, steps) = ode_run(m, &problems);
            chosen = Some((m, errs, steps, worst));
            if worst <= ODE_TARGET {
                break;
            }
        }
        let Some((m, errs, steps, worst)) = chosen else {
            continue;
        };
        let timing = ctx.time::<f64>(calls, || {
            for p in &problems {
                black_box(integrate(m, black_box(p)));
            }
        });
        let setting = match m {
            Method::Dopri5(t) | Method::Dop853(t) => format!("tol {t:.0e}, {steps} steps"),
            Method::Rk4(sub) => format!("{sub} steps/point, every step kept by the crate"),
        };
        let reached = if worst <= ODE_TARGET {
            ""
        } else {
            " (target 1e-10 not reached)"
        };
        rows.push(
            Row::new("rod grid (per point)", "f64", imp, false, timing)
                .with_err(Stats::of(&errs), "eps·max(1,|s|,√u3)")
                .with_note(format!("{setting}, max abs err {worst:.1e}{reached}")),
        );
    }
}

/// Frame reference points: rod, K0/K3, s, scales, position and frame rows d1, d2, d3.
struct FramePt<T> {
    rod: usize,
    s: T,
    scale: f64,
    r: [Ref; 3],
    d: [[Ref; 3]; 3],
}

/// The frame rows (issue 5): `RodFrame::sample` with the orientation only and with everything
/// (ζ, Frenet frame, loads). Error: the larger of the position error (eps·max(1,|s|,√u3)) and
/// the largest frame-entry error / (eps·max(1,|s|)) (issue 5's budget scale).
fn frame_rows<T: Real>(ctx: &Ctx, rows: &mut Vec<Row>) -> Result<(), String> {
    let p = prec_name::<T>();
    let t = Table::load(&ctx.vectors, &format!("frame_{p}"))?;
    let (l, tp, a, kk, s, u3) = (
        t.f64s("lambda")?,
        t.f64s("tp")?,
        t.f64s("a")?,
        t.f64s("k0k3")?,
        t.f64s("s")?,
        t.f64s("u3")?,
    );
    let names = [
        "x", "y", "z", "d11", "d12", "d13", "d21", "d22", "d23", "d31", "d32", "d33",
    ];
    let refs: Vec<Vec<Ref>> = names.iter().map(|c| t.refs(c)).collect::<Result<_, _>>()?;
    let mut keys: Vec<(f64, f64, f64, f64)> = Vec::new();
    let mut frames: Vec<Option<RodFrame<T>>> = Vec::new();
    let mut pts = Vec::new();
    for i in 0..t.len() {
        let g = |v: &Vec<f64>| v.get(i).copied().unwrap_or(f64::NAN);
        let key = (g(&l), g(&tp), g(&a), g(&kk));
        if keys.last() != Some(&key) {
            keys.push(key);
            frames.push(
                Rod::new(T::c(key.0), T::c(key.1), T::c(key.2))
                    .ok()
                    .and_then(|r| r.with_frame(T::c(key.3), T::ZERO).ok()),
            );
        }
        let r = |j: usize| {
            refs.get(j).and_then(|v| v.get(i)).copied().unwrap_or(Ref {
                hi: f64::NAN,
                lo: 0.0,
            })
        };
        let si = g(&s);
        pts.push(FramePt {
            rod: frames.len() - 1,
            s: T::c(si),
            scale: 1f64.max(si.abs()).max(g(&u3).max(0.0).sqrt()),
            r: [r(0), r(1), r(2)],
            d: [[r(3), r(4), r(5)], [r(6), r(7), r(8)], [r(9), r(10), r(11)]],
        });
    }
    let eps = T::EPS.to_f64();
    let work: Vec<(&RodFrame<T>, &FramePt<T>)> = pts
        .iter()
        .filter_map(|p| frames.get(p.rod).and_then(|f| f.as_ref()).map(|f| (f, p)))
        .collect();
    // "rod frame (orientation)": position and section frame d1 d2 d3 (RodFrame::position_frame,
    // the theta quotients ξ, A, B from one basis); "rod frame all": RodFrame::sample with
    // FrameWant::ALL (Euler angles, ζ, Frenet frame, loads as well)
    for (label, want) in [
        ("rod frame (orientation)", None),
        ("rod frame all", Some(FrameWant::ALL)),
    ] {
        let eval = |fr: &RodFrame<T>, s: T| -> Option<([T; 3], [[T; 3]; 3])> {
            match want {
                None => fr.position_frame(s).ok(),
                Some(w) => fr.sample(s, w).ok().map(|x| (x.position, x.orientation.d)),
            }
        };
        let mut errs = Vec::new();
        let mut rej = pts.len() - work.len();
        for (fr, p) in &work {
            match eval(fr, p.s) {
                Some((pos, d)) => {
                    let ep = vec_err(f64s(pos), &p.r) / (eps * p.scale);
                    let sf = 1f64.max(p.s.to_f64().abs());
                    let ed = d
                        .iter()
                        .zip(p.d.iter())
                        .flat_map(|(row, rr)| {
                            row.iter()
                                .zip(rr.iter())
                                .map(|(x, r)| diff(Real::to_f64(*x), *r).abs())
                        })
                        .fold(0.0, f64::max)
                        / (eps * sf);
                    errs.push(ep.max(ed));
                }
                None => rej += 1,
            }
        }
        let timing = ctx.time::<T>(work.len(), || {
            for (fr, p) in &work {
                let _ = black_box(eval(black_box(*fr), black_box(p.s)));
            }
        });
        rows.push(
            Row::ours(label, p, timing)
                .with_err(Stats::of(&errs), "eps·scale (pos, frame)")
                .with_note(rejected_note(rej, pts.len())),
        );
    }
    Ok(())
}

fn rods_t<T: Real>(ctx: &Ctx, rows: &mut Vec<Row>, kernel: &str) -> Result<(), String> {
    let p = prec_name::<T>();
    match kernel {
        "frame" => frame_rows::<T>(ctx, rows)?,
        "grid" => {
            let g = load::<T>(ctx, &format!("rodgrid_{p}"))?;
            grid(ctx, rows, &g);
        }
        _ => {
            let set = load::<T>(ctx, &format!("rod_{p}"))?;
            match kernel {
                "construct" => construction(ctx, rows, &set),
                "position" => per_point(ctx, rows, &set, "rod position", None),
                "tangent" => per_point(ctx, rows, &set, "rod sample +tangent", Some(Want::TANGENT)),
                _ => per_point(ctx, rows, &set, "rod sample all", Some(Want::ALL)),
            }
        }
    }
    Ok(())
}

/// All rod rows: f32 and f64 per kernel, peers after the f64 row of their kernel.
pub fn rods(ctx: &Ctx, rows: &mut Vec<Row>) -> Result<(), String> {
    for k in ["construct", "position", "tangent", "all", "frame", "grid"] {
        rods_t::<f32>(ctx, rows, k)?;
        rods_t::<f64>(ctx, rows, k)?;
        if k == "position" {
            let set = load::<f64>(ctx, "rod_f64")?;
            naive_row(ctx, rows, &set);
        }
        if k == "grid" {
            let set = load::<f64>(ctx, "rodgrid_f64")?;
            ode_rows(ctx, rows, &set);
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The largest distance of the states `ys` at s = `s0` + k h from the unit circle
    /// r = (cos s, sin s, 0) (λ = 1: eq. 2.22 gives r'' = −r in the plane).
    fn circle_error(ys: &[State], h: f64, first: usize) -> f64 {
        ys.iter()
            .zip(first..)
            .map(|(y, k)| {
                let s = h * k as f64;
                (y[0] - s.cos())
                    .abs()
                    .max((y[1] - s.sin()).abs())
                    .max(y[2].abs())
            })
            .fold(0.0, f64::max)
    }

    fn circle(h: f64, n: usize) -> Ivp<'static> {
        Ivp {
            lambda: 1.0,
            y0: State::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0),
            h,
            n,
            pts: &[],
        }
    }

    /// Every method lands on the closed form at every grid point, the last included, also
    /// with grid steps longer than the solver's steps.
    #[test]
    fn ode_peers_land_on_the_grid() {
        for (h, n) in [(0.1, 300), (0.7, 13), (1.1, 29)] {
            let p = circle(h, n);
            for m in [
                Method::Dopri5(1e-12),
                Method::Dop853(1e-12),
                Method::Rk4(256),
            ] {
                let (ys, steps) = integrate(m, &p);
                assert_eq!(ys.len(), n, "{m:?}");
                assert!(steps > 0, "{m:?}");
                let e = circle_error(&ys, h, 1);
                assert!(e < 1e-9, "{m:?} h {h} n {n}: error {e:e}");
            }
        }
    }

    /// Why `integrate` goes half a grid step past the last point: ode_solvers 0.6.2's dense
    /// output at x_end itself is off when the grid step is longer than the solver's steps
    /// (interior points are right). If this fails after an update, the detour may go.
    #[test]
    fn ode_solvers_last_output_is_off() {
        let (h, n) = (0.7, 13);
        let p = circle(h, n);
        let mut d = Dop853::new(
            Equilibrium { lambda: 1.0 },
            0.0,
            h * n as f64,
            h,
            p.y0,
            1e-13,
            1e-13,
        );
        assert!(d.integrate().is_ok());
        let ys = d.y_out();
        assert_eq!(ys.len(), n + 1);
        let interior = circle_error(ys.get(..n).unwrap_or(&[]), h, 0);
        let last = circle_error(ys.get(n..).unwrap_or(&[]), h, n);
        assert!(interior < 1e-11, "{interior:e}");
        assert!(last > 1e-6, "{last:e}");
    }
}
