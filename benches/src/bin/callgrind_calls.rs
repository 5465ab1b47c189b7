//! Fixed kernel calls for noise-free instruction counts under `valgrind --tool=callgrind`
//! (issue 8, "Benches and noise-free counts"). Driven by `scripts/callgrind.sh`, which writes
//! `docs/callgrind.md` and checks `docs/callgrind-baseline.tsv`.
//!
//! ```text
//! callgrind_calls list           # every case name, one a line (f32/NAME and f64/NAME)
//! callgrind_calls f64/ellip_k    # run one case; prints `calls=N` (N kernel calls measured)
//! callgrind_calls rod_info       # λ, tP, a, m, n, s_per of the rod of the per-point cases
//! ```
//!
//! Method. Each case builds its inputs (the same deterministic point sets as the criterion
//! benches, `benches::elliptic`, 256 points; rods: 256 arcs over ±10 periods, as `rod.rs`),
//! evaluates every point once as a warm-up, then calls [`measured`] once, which evaluates
//! every point once more. `measured` is `#[inline(never)]` and the script runs callgrind with
//! `--toggle-collect='callgrind_calls::measured*' --collect-atstart=no`, so the counted
//! instructions are exactly those executed inside `measured` (its callees included): N kernel
//! calls, their inputs loaded through `black_box`, their results stored through `black_box`.
//! Instructions per call = Ir / N. Callgrind counts are exact and, for a given binary and
//! input, identical from run to run (no sampling, no timer); the loop overhead (a load, a
//! store, an increment and a branch, a handful of instructions) is shown by the `empty` case.
//!
//! With `CALLGRIND_CALLS_TIME=P` the case runs natively P times and prints the fastest pass in
//! ns (`ns_per_pass=…`, before `calls=N`): the wall-clock companion of the counts, used by the
//! script for the time column of the rod-point breakdown (timing is noisy; counts are not).
//!
use std::hint::black_box;

use benches::{cast, elliptic as sets, SplitMix64, N_POINTS};
use elastica::{a_min, BvpOptions, FrameWant, Guess, Loads, Rod, Want, WorldRod};
use elastica_elliptic as ee;
use elastica_elliptic::JacobiParam;
use elastica_polyroots::{cubic_roots, quartic_roots};
use elastica_real::Real;

/// Every case, without its precision prefix (`f32/` or `f64/`).
const CASES: [&str; 45] = [
    "empty",
    "sin_cos",
    "ellip_k",
    "ellip_e",
    "ellip_f",
    "ellip_einc",
    "ellip_pi",
    "ellip_piinc",
    "carlson_rf",
    "carlson_rd",
    "carlson_rj",
    "carlson_rc",
    "carlson_rf_heldout_uniform",
    "carlson_rf_heldout_hard",
    "carlson_rd_heldout_uniform",
    "carlson_rd_heldout_hard",
    "carlson_rj_heldout_uniform",
    "carlson_rj_heldout_hard",
    "carlson_rc_heldout_uniform",
    "carlson_rc_heldout_hard",
    "ellip_f_heldout_uniform",
    "ellip_f_heldout_hard",
    "ellip_einc_heldout_uniform",
    "ellip_einc_heldout_hard",
    "ellip_piinc_heldout_uniform",
    "ellip_piinc_heldout_hard",
    "jacobi_sncndn",
    "jacobi_param_new",
    "jacobi_param_sncndn",
    "cubic_roots",
    "quartic_roots",
    "rod_new",
    "rod_position",
    "rod_sample_position",
    "rod_sample_tangent",
    "rod_sample_all",
    "rod_with_frame",
    "frame_orientation",
    "frame_frame",
    "frame_position_frame",
    "frame_sample_all",
    "positions_grid_point",
    "rod_phase",
    "world_tip",
    "bvp_clamped_warm",
];

/// The counted region: `f` on every point once, inputs and results through `black_box`.
/// Never inlined, so callgrind's `--toggle-collect` sees its entry and exit.
#[inline(never)]
fn measured<P: Copy, R>(pts: &[P], f: &mut impl FnMut(P) -> R) {
    for &p in pts {
        black_box(f(black_box(p)));
    }
}

/// Warm up (every point once, not counted), then the counted pass. Returns the call count.
///
/// With `CALLGRIND_CALLS_TIME=P` in the environment (a timing run, not under valgrind), the
/// pass is repeated P times instead and the fastest pass is printed as `ns_per_pass=…`.
fn run<P: Copy, R>(pts: &[P], mut f: impl FnMut(P) -> R) -> usize {
    for &p in pts {
        black_box(f(black_box(p)));
    }
    let passes: u32 = std::env::var("CALLGRIND_CALLS_TIME")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(0);
    if passes == 0 {
        measured(pts, &mut f);
    } else {
        let mut best = f64::INFINITY;
        for _ in 0..passes {
            let t = std::time::Instant::now();
            measured(pts, &mut f);
            best = best.min(t.elapsed().as_secs_f64());
        }
        println!("ns_per_pass={:.1}", best * 1e9);
    }
    pts.len()
}

/// The rod of the per-point cases: a generic 3D rod (m ≈ 0.80, n ≈ 0.82).
const ROD: (f64, f64, f64) = (0.3, 0.7, 2.5);

/// 16 generic rods for the construction cases: λ, tP uniform in [−1, 1), a = a_min(λ, tP) plus
/// a log-uniform margin in [0.05, 3) (inside the domain, away from its boundary).
fn rod_params<T: Real>() -> Vec<[T; 3]> {
    let mut g = SplitMix64::new(0x0c0d);
    let mut v = Vec::new();
    while v.len() < 16 {
        let l = g.uniform(-1.0, 1.0);
        let t = g.uniform(-1.0, 1.0);
        let margin = g.log_uniform(0.05, 3.0);
        if let Ok(am) = a_min(l, t) {
            let p = [T::c(l), T::c(t), T::c(am + margin)];
            if Rod::new(p[0], p[1], p[2]).is_ok() {
                v.push(p);
            }
        }
    }
    v
}

/// 256 arc lengths spread over ±10 periods (the golden-ratio sequence of the rod benches).
fn arcs<T: Real>(rod: &Rod<T>) -> Vec<T> {
    let s_per = rod.constants().s_per.map_or(f64::INFINITY, |p| p.to_f64());
    let span = if s_per.is_finite() {
        10.0 * s_per
    } else {
        50.0
    };
    (0..N_POINTS)
        .map(|i| T::c(-span + 2.0 * span * ((i as f64 * 0.618_033_988_75) % 1.0)))
        .collect()
}

/// The `random` polynomial set of `benches/benches/polyroots.rs` (same seeds), as arrays.
fn poly_set<const K: usize>(seed: u64) -> Vec<[f64; K]> {
    benches::polyroots::random_set(K - 1, seed)
        .iter()
        .map(|c| core::array::from_fn(|i| c.get(i).copied().unwrap_or(0.0)))
        .collect()
}

/// Run the case `name` in precision `T`. Returns the number of calls counted, or `None` for an
/// unknown name.
fn case<T: Real>(name: &str) -> Option<usize> {
    let n = N_POINTS;
    let rod = Rod::<T>::new(T::c(ROD.0), T::c(ROD.1), T::c(ROD.2)).ok()?;
    let s = arcs(&rod);
    Some(match name {
        "empty" => run(&cast::<T, 1>(&sets::m(n)), |[m]| m),
        "sin_cos" => run(&cast::<T, 2>(&sets::u_m(n)), |[u, _]| u.sin_cos()),
        "ellip_k" => run(&cast::<T, 1>(&sets::m(n)), |[m]| ee::ellip_k(m)),
        "ellip_e" => run(&cast::<T, 1>(&sets::m(n)), |[m]| ee::ellip_e(m)),
        "ellip_f" => run(&cast::<T, 2>(&sets::phi_m(n)), |[p, m]| ee::ellip_f(p, m)),
        "ellip_einc" => run(&cast::<T, 2>(&sets::phi_m(n)), |[p, m]| {
            ee::ellip_einc(p, m)
        }),
        "ellip_pi" => run(&cast::<T, 2>(&sets::n_m(n)), |[c, m]| ee::ellip_pi(c, m)),
        "ellip_piinc" => run(&cast::<T, 3>(&sets::n_phi_m(n)), |[c, p, m]| {
            ee::ellip_piinc(c, p, m)
        }),
        "carlson_rf" => run(&cast::<T, 3>(&sets::xyz(n)), |[x, y, z]| {
            ee::carlson_rf(x, y, z)
        }),
        "carlson_rd" => run(&cast::<T, 3>(&sets::xyz(n)), |[x, y, z]| {
            ee::carlson_rd(x, y, z)
        }),
        "carlson_rj" => run(&cast::<T, 4>(&sets::xyzp(n)), |[x, y, z, p]| {
            ee::carlson_rj(x, y, z, p)
        }),
        "carlson_rc" => run(&cast::<T, 2>(&sets::xy(n)), |[x, y]| ee::carlson_rc(x, y)),
        // the held-out sets of the interleaved bench `elliptic_heldout` (uniform and hard)
        _ if name.contains("_heldout_") => {
            let (kernel, set) = name.split_once("_heldout_")?;
            let prec = if T::MANTISSA_DIGITS == 24 {
                "f32"
            } else {
                "f64"
            };
            let file = |f: &str| format!("heldout_{f}");
            match kernel {
                "carlson_rf" => run(
                    &cast::<T, 3>(&benches::heldout_set(&file("elliprf"), prec, set)),
                    |[x, y, z]| ee::carlson_rf(x, y, z),
                ),
                "carlson_rd" => run(
                    &cast::<T, 3>(&benches::heldout_set(&file("elliprd"), prec, set)),
                    |[x, y, z]| ee::carlson_rd(x, y, z),
                ),
                "carlson_rj" => run(
                    &cast::<T, 4>(&benches::heldout_set(&file("elliprj"), prec, set)),
                    |[x, y, z, p]| ee::carlson_rj(x, y, z, p),
                ),
                "carlson_rc" => run(
                    &cast::<T, 2>(&benches::heldout_set(&file("elliprc"), prec, set)),
                    |[x, y]| ee::carlson_rc(x, y),
                ),
                "ellip_f" => run(
                    &cast::<T, 2>(&benches::heldout_set(&file("ellipf"), prec, set)),
                    |[p, m]| ee::ellip_f(p, m),
                ),
                "ellip_einc" => run(
                    &cast::<T, 2>(&benches::heldout_set(&file("ellipeinc"), prec, set)),
                    |[p, m]| ee::ellip_einc(p, m),
                ),
                "ellip_piinc" => run(
                    &cast::<T, 3>(&benches::heldout_set(&file("ellippiinc"), prec, set)),
                    |[n, p, m]| ee::ellip_piinc(n, p, m),
                ),
                _ => return None,
            }
        }
        "jacobi_sncndn" => run(&cast::<T, 2>(&sets::u_m(n)), |[u, m]| {
            ee::jacobi_sncndn(u, m)
        }),
        "jacobi_param_new" => run(&cast::<T, 1>(&sets::m(n)), |[m]| JacobiParam::from_m(m)),
        "jacobi_param_sncndn" => {
            // m = 0.7 (hyperbolic series), u uniform in [−K, K] as the rod passes it (the
            // `jacobi_param/PREC/m0.7` set of the criterion bench).
            let jp = JacobiParam::<T>::new(T::c(0.3)).ok()?;
            let k = jp.quarter_period().to_f64();
            let mut g = SplitMix64::new(0x5eed ^ 0.7f64.to_bits());
            let us: Vec<T> = (0..n).map(|_| T::c(g.uniform(-k, k))).collect();
            run(&us, |u| jp.sncndn(u))
        }
        "cubic_roots" => run(&cast::<T, 4>(&poly_set::<4>(31)), |[a, b, c, d]| {
            cubic_roots(a, b, c, d)
        }),
        "quartic_roots" => run(&cast::<T, 5>(&poly_set::<5>(41)), |[a, b, c, d, e]| {
            quartic_roots(a, b, c, d, e)
        }),
        "rod_new" => run(&rod_params::<T>(), |[l, t, a]| Rod::new(l, t, a)),
        "rod_position" => run(&s, |x| rod.position(x)),
        "rod_sample_position" => run(&s, |x| rod.sample(x, Want::POSITION)),
        "rod_sample_tangent" => run(&s, |x| rod.sample(x, Want::TANGENT)),
        "rod_sample_all" => run(&s, |x| rod.sample(x, Want::ALL)),
        "rod_with_frame" => {
            let rods: Vec<Rod<T>> = rod_params::<T>()
                .into_iter()
                .filter_map(|[l, t, a]| Rod::new(l, t, a).ok())
                .collect();
            run(&rods.iter().collect::<Vec<_>>(), |r| {
                r.with_frame(T::ONE, T::ZERO)
            })
        }
        "frame_orientation" => {
            let fr = rod.with_frame(T::ONE, T::ZERO).ok()?;
            run(&s, |x| fr.orientation(x))
        }
        "frame_sample_all" => {
            let fr = rod.with_frame(T::ONE, T::ZERO).ok()?;
            run(&s, |x| fr.sample(x, FrameWant::ALL))
        }
        "frame_frame" => {
            let fr = rod.with_frame(T::ONE, T::ZERO).ok()?;
            run(&s, |x| fr.frame(x))
        }
        "frame_position_frame" => {
            let fr = rod.with_frame(T::ONE, T::ZERO).ok()?;
            run(&s, |x| fr.position_frame(x))
        }
        "positions_grid_point" => {
            // One positions_grid call of 256 points, counted per point.
            let mut out = vec![[T::ZERO; 3]; n];
            let h = grid_step(&rod);
            let s0 = *s.first()?;
            run(&[s0], |x| rod.positions_grid(x, h, &mut out).ok());
            n
        }
        "rod_phase" => run(&s, |x| rod.phase(x)),
        // The boundary-value solver's tip map: WorldRod::from_state, then state(L), on the
        // base states of the bvp bench's targets.
        "world_tip" => {
            let states: Vec<_> = benches::bvp_cases::<T>().into_iter().map(|c| c.0).collect();
            run(&states, |(k, l, f, m)| {
                let base = benches::bvp_base::<T>();
                WorldRod::from_state(k, base.position, base.tangent, Some(base.d1), f, m)
                    .and_then(|r| r.state(l))
            })
        }
        // One warm-started clamped solve per target (the tip moved by 1 % of L along x from
        // the solution at the rod's own tip pose; stability test off), counted per solve.
        "bvp_clamped_warm" => {
            let opts = BvpOptions {
                stability: false,
                ..BvpOptions::default()
            };
            let base = benches::bvp_base::<T>();
            let solved: Vec<_> = benches::bvp_cases::<T>()
                .into_iter()
                .filter_map(|((k, l, f, m), tip)| {
                    let first = WorldRod::clamped_with(
                        k,
                        l,
                        base,
                        tip,
                        Guess::Loads(Loads {
                            force: f,
                            moment: m,
                        }),
                        &opts,
                    )
                    .ok()?;
                    let mut moved = tip;
                    moved.position[0] = moved.position[0] + T::c(0.01) * l;
                    Some((k, l, moved, first))
                })
                .collect();
            let refs: Vec<_> = solved.iter().collect();
            run(&refs, |(k, l, moved, first)| {
                WorldRod::clamped_with(*k, *l, base, *moved, Guess::Warm(first), &opts)
                    .map(|s| s.residual)
            })
        }
        _ => return None,
    })
}

/// The grid step of the rod benches: s_per/25.6 (0.4 on an infinite period).
fn grid_step<T: Real>(rod: &Rod<T>) -> T {
    let s_per = rod.constants().s_per.map_or(f64::INFINITY, |p| p.to_f64());
    T::c(if s_per.is_finite() { s_per / 25.6 } else { 0.4 })
}

fn main() {
    let arg = std::env::args().nth(1).unwrap_or_default();
    if arg == "rod_info" {
        // The constants of the per-point rod, for the text of docs/callgrind.md.
        if let Ok(rod) = Rod::<f64>::new(ROD.0, ROD.1, ROD.2) {
            let c = rod.constants();
            println!(
                "lambda={} tp={} a={} m={:.4} n={:.4} s_per={:.4}",
                ROD.0,
                ROD.1,
                ROD.2,
                c.m,
                c.n,
                c.s_per.unwrap_or(f64::INFINITY)
            );
        }
        return;
    }
    if arg == "list" {
        for prec in ["f32", "f64"] {
            for c in CASES {
                println!("{prec}/{c}");
            }
        }
        return;
    }
    let calls = match arg.split_once('/') {
        Some(("f32", name)) => case::<f32>(name),
        Some(("f64", name)) => case::<f64>(name),
        _ => None,
    };
    let known = arg
        .split_once('/')
        .is_some_and(|(p, n)| (p == "f32" || p == "f64") && CASES.contains(&n));
    match calls {
        Some(n) => println!("calls={n}"),
        None if known => {
            eprintln!("case {arg:?} could not build its inputs (a kernel returned an error)");
            std::process::exit(1);
        }
        None => {
            eprintln!("usage: callgrind_calls list | callgrind_calls f32/NAME | f64/NAME");
            eprintln!("unknown case {arg:?}; `callgrind_calls list` prints the names");
            std::process::exit(2);
        }
    }
}
