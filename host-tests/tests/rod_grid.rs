//! Issue 8: `Rod::positions_grid` (the addition-theorem sampler of kernels/elastica/src/grid.rs)
//! against the MPFR reference rods and against the kernel's own per-point path, f64 and f32.
//! Long grids (≥ 10 periods, ≥ 1000 points) on generic rods, 2D elastica, near-singular rods
//! (n → 1, m → 1, u2 → u3), grids far out (10³ periods) and coarse steps (the exact fallback).
//!
//! Budget: the one of `Rod::position` (issue 4), |Δr| ≤ 32 eps · max(1, |s|, √u3) at every grid
//! point s_k = fl(s0 + k·h) (the arc length the kernel's exact path evaluates; the reference is
//! evaluated at that exact value of T).
//!
//! Run: `cargo test -p host-tests --test rod_grid -- --nocapture --test-threads 2`
//! (prints `ACCURACY|rod grid|…` lines, and the worst error by the index since the last anchor).

mod rod_common;

use elastica_real::Real;
use host_tests::mp_rod::{RefRod, RP};
use host_tests::rng::Rng;
use host_tests::stats::report;
use rod_common::*;
use rug::Float;

/// One grid on one rod: (s0, h, number of points) in units of the period (or of 1 where the
/// period is infinite).
struct Grid {
    s0: f64,
    h: f64,
    n: usize,
}

#[derive(Default)]
struct GridResult {
    vs_ref: Vec<f64>,
    vs_exact: Vec<f64>,
    /// worst error vs the reference by index k (for the drift between anchors)
    by_k: Vec<f64>,
    worst: String,
    worst_e: f64,
    worst_x: String,
    worst_xe: f64,
    rods: usize,
    /// grids where the addition-theorem path ran (some point differs from the exact path)
    grid_path: usize,
    grids: usize,
    eval_errors: Vec<String>,
}

fn err_scaled<T: Real>(want: &[Float; 3], got: &[T; 3], scale: f64) -> f64 {
    let mut d2 = Float::with_val(RP, 0);
    for i in 0..3 {
        let d = Float::with_val(RP, &want[i] - got[i].to_f64());
        d2 += d.square();
    }
    d2.sqrt().to_f64() / (T::EPS.to_f64() * scale)
}

fn run<T: Real>(
    set: &str,
    cases: &[Case],
    with_ref: bool,
    mut grids: impl FnMut(Option<f64>) -> Vec<Grid>,
) -> GridResult {
    let mut res = GridResult::default();
    for c in cases {
        let (l, t, a) = (rt::<T>(c.l), rt::<T>(c.t), rt::<T>(c.a));
        let Ok(rod) = elastica::Rod::<T>::new(T::c(l), T::c(t), T::c(a)) else {
            continue;
        };
        let rref = if with_ref {
            match RefRod::new(l, t, a) {
                Ok(r) => Some(r),
                Err(_) => continue,
            }
        } else {
            None
        };
        res.rods += 1;
        let k = rod.constants();
        let sq3 = k.u3.to_f64().max(0.0).sqrt();
        let unit = k.s_per.map(|p| p.to_f64());
        for g in grids(unit) {
            let u = unit.unwrap_or(1.0);
            let (s0, h) = (T::c(g.s0 * u), T::c(g.h * u));
            let mut out = vec![[T::ZERO; 3]; g.n];
            if let Err(e) = rod.positions_grid(s0, h, &mut out) {
                res.eval_errors
                    .push(format!("({l:e},{t:e},{a:e}) s0={s0:?}: {e}"));
                continue;
            }
            // the grid's arc lengths as the exact path computes them
            let ss: Vec<T> = (0..g.n).map(|i| s0 + T::c(i as f64) * h).collect();
            let refs = rref.as_ref().map(|r| {
                r.eval_many(
                    &ss.iter()
                        .map(|s| Float::with_val(RP, Real::to_f64(*s)))
                        .collect::<Vec<_>>(),
                )
            });
            res.grids += 1;
            let mut differs = false;
            if res.by_k.len() < g.n {
                res.by_k.resize(g.n, 0.0);
            }
            for (i, (s, p)) in ss.iter().zip(out.iter()).enumerate() {
                let scale = 1f64.max(Real::to_f64(*s).abs()).max(sq3);
                let exact = rod.position(*s).unwrap();
                let mut d2 = 0.0f64;
                for j in 0..3 {
                    let d = p[j].to_f64() - exact[j].to_f64();
                    d2 += d * d;
                }
                let ex = d2.sqrt() / (T::EPS.to_f64() * scale);
                differs |= d2 != 0.0;
                res.vs_exact.push(ex);
                if ex > res.worst_xe {
                    res.worst_xe = ex;
                    res.worst_x = format!(
                        "({l:e},{t:e},{a:e}) s0={:e} h={:e} k={i} diff={ex:.3}",
                        Real::to_f64(s0),
                        Real::to_f64(h)
                    );
                }
                if let Some(refs) = &refs {
                    let e = err_scaled(&refs[i].r, p, scale);
                    res.vs_ref.push(e);
                    res.by_k[i] = res.by_k[i].max(e);
                    if e > res.worst_e {
                        res.worst_e = e;
                        res.worst = format!(
                            "({l:e},{t:e},{a:e}) s0={:e} h={:e} k={i} err={e:.3}",
                            s0.to_f64(),
                            h.to_f64()
                        );
                    }
                }
            }
            res.grid_path += usize::from(differs);
        }
    }
    let prec = prec_name::<T>();
    println!(
        "{set} {prec}: addition-theorem path on {} of {} grids",
        res.grid_path, res.grids
    );
    let unit = "eps*max(1,|s|,sqrt(u3))";
    if with_ref {
        let st = report("rod grid", prec, set, unit, &res.vs_ref);
        println!("{set} {prec} vs reference: {st} rods={}", res.rods);
        println!("  worst: {}", res.worst);
        let mut line = String::from("  worst by k:");
        let mut k0 = 0;
        let mut w = 1;
        while k0 < res.by_k.len() {
            let k1 = (k0 + w).min(res.by_k.len());
            let m = res.by_k[k0..k1].iter().cloned().fold(0.0, f64::max);
            line += &format!(" [{k0},{k1}):{m:.2}");
            k0 = k1;
            w *= 2;
        }
        println!("{line}");
    }
    let st = report("rod grid vs exact path", prec, set, unit, &res.vs_exact);
    println!("{set} {prec} vs per-point path: {st} rods={}", res.rods);
    println!("  worst: {}", res.worst_x);
    for m in res.eval_errors.iter().take(8) {
        println!("  EVAL ERROR: {m}");
    }
    res
}

fn check(name: &str, r: &GridResult, with_ref: bool) {
    assert!(r.rods > 0, "{name}: empty set");
    assert!(r.eval_errors.is_empty(), "{name}: {:?}", r.eval_errors);
    let mx = |v: &[f64]| v.iter().cloned().fold(0.0, f64::max);
    if with_ref {
        assert!(!r.vs_ref.is_empty());
        assert!(
            mx(&r.vs_ref) <= BUDGET,
            "{name}: max error vs reference {:.2} > {BUDGET} (worst {})",
            mx(&r.vs_ref),
            r.worst
        );
    }
    assert!(
        mx(&r.vs_exact) <= BUDGET,
        "{name}: max difference to the per-point path {:.2} > {BUDGET}",
        mx(&r.vs_exact)
    );
}

/// Long grids: 10+ periods at 12 … 120 points per period, s0 within ±3 periods.
fn long_grids(rng: &mut Rng, count: usize) -> impl FnMut(Option<f64>) -> Vec<Grid> + '_ {
    move |per| {
        (0..count)
            .map(|_| {
                let ppp = rng.uniform(12.0, 120.0).round();
                let n = (10.0 * ppp) as usize + 1;
                let n = n.max(1000);
                match per {
                    Some(_) => Grid {
                        s0: rng.uniform(-3.0, 3.0),
                        h: 1.0 / ppp * if rng.unit() < 0.3 { -1.0 } else { 1.0 },
                        n,
                    },
                    None => Grid {
                        s0: rng.uniform(-20.0, 20.0),
                        h: 0.05,
                        n,
                    },
                }
            })
            .collect()
    }
}

fn generic<T: Real>() {
    // (set, grid seed, rod seed, rods, against the reference, grids per rod): then many more
    // rods against the per-point path only (cheap)
    for (set, grid_seed, rod_seed, rods, with_ref, grids) in [
        ("generic", 808, 81, 10, true, 1),
        ("generic (vs exact)", 809, 82, 40, false, 2),
    ] {
        let mut rng = Rng::new(grid_seed);
        let cases = generic_cases(rod_seed, rods);
        let r = run::<T>(set, &cases, with_ref, long_grids(&mut rng, grids));
        check(set, &r, with_ref);
    }
}

/// Near-singular rods: n → 1 (u2 → 0), m → 1 (u1 → u2), u2 → u3, and the 2D elastica; against
/// the reference on a subset, against the per-point path on all of them (whose own accuracy
/// there is `rod_singular`'s).
fn near_singular<T: Real>() {
    let every = |v: Vec<Case>, k: usize| -> Vec<Case> { v.into_iter().step_by(k).collect() };
    let sets: [(&str, Vec<Case>, usize); 4] = [
        ("n->1", n1_cases(), 12),
        ("m->1", m1_cases(), 20),
        ("u2->u3", helix_cases(), 30),
        ("2D", planar_cases(), 4),
    ];
    let mut rng = Rng::new(810);
    for (name, cases, k) in sets {
        let r = run::<T>(name, &every(cases, k), true, long_grids(&mut rng, 1));
        check(name, &r, true);
    }
    let mut cases = n1_cases();
    cases.extend(m1_cases());
    cases.extend(helix_cases());
    cases.extend(u3zero_cases());
    cases.extend(circle_cases());
    cases.extend(planar_cases());
    let cases = every(cases, 2);
    let mut rng = Rng::new(811);
    let r = run::<T>(
        "singular (vs exact)",
        &cases,
        false,
        long_grids(&mut rng, 1),
    );
    check("singular (vs exact)", &r, false);
}
/// n near 1 where the φ turn per half period stays below 3 (the atan2 form, increments
/// beyond π/2 per step): tP = aλ/2 ± ε, ε = 1e-1 … 1e-4, and the bench's rod (n_c = 4e-4).
fn n_near_1<T: Real>() {
    let mut cases = vec![case("n near 1", 0.3, 0.2, 1.5)];
    for &(l, a) in &[
        (0.75, -1.25),
        (1.0, 1.0),
        (-2.5, 0.5),
        (0.375, 1.875),
        (1.5, 0.25),
    ] {
        let t0 = a * l / 2.0;
        for e in host_tests::rng::log_space(1e-1, 1e-4, 4) {
            cases.push(case("n near 1", l, t0 + e, a));
            cases.push(case("n near 1", l, t0 - e, a));
        }
    }
    let mut rng = Rng::new(812);
    let r = run::<T>("n near 1", &cases, true, |per| {
        let mut g = long_grids(&mut rng, 1)(per);
        g.push(Grid {
            s0: -0.3,
            h: 1.0 / 25.6,
            n: 300,
        });
        g
    });
    check("n near 1", &r, true);
    assert!(
        r.grid_path > 0,
        "n near 1: the addition-theorem path never ran"
    );
}

/// Far out (s0 ≈ 10³ periods) and coarse steps (h ≥ s_per/8: the exact fallback).
fn far_and_coarse<T: Real>() {
    let cases = large_s_cases();
    let r = run::<T>("far out", &cases, true, |per| match per {
        Some(_) => vec![Grid {
            s0: 1000.3,
            h: 1.0 / 64.0,
            n: 1000,
        }],
        None => vec![Grid {
            s0: 500.0,
            h: 0.05,
            n: 1000,
        }],
    });
    check("far out", &r, true);
    let r = run::<T>("coarse step", &cases, true, |_| {
        vec![
            Grid {
                s0: -1.0,
                h: 0.2,
                n: 60,
            },
            Grid {
                s0: 0.4,
                h: 1.0 / 7.9,
                n: 100,
            },
        ]
    });
    check("coarse step", &r, true);
}

host_tests::both_precisions!(generic, n_near_1, near_singular, far_and_coarse);
