//! criterion benches of the elliptic and Jacobi kernels beside the `ellip` crate (v1.2),
//! f32 and f64, on the same deterministic point sets (`benches::elliptic`).
//!
//! Groups are `FUNC/PREC` (e.g. `ellip_f/f64`) with the functions `elastica` and `ellip`; one
//! iteration evaluates all [`N_POINTS`] points of the set, so the time per call is the
//! iteration time / N_POINTS (criterion's throughput line gives calls/s). `ellip` has no Jacobi
//! functions: the `jacobi_sncndn/PREC` groups put sn+cn+dn (one call) beside one libm
//! `sincos` / `sincosf` call on the same u (issue 2's goal: ≤ 3× sin_cos).
//!
//! Full run (about two minutes on 2 cores): `cargo bench -p benches --bench elliptic`;
//! smoke run: `cargo bench -p benches --bench elliptic -- --test`.
//!
//! On a shared host criterion's per-function timings drift with the load of the moment, so
//! a ratio of two functions timed a few seconds apart can be off by a factor 1.5. With
//! `ELASTICA_INTERLEAVED=1` the bench also prints, after the criterion groups, the
//! incomplete integrals F(φ|m) and E(φ|m) of both libraries timed in short interleaved
//! batches (20 passes over the same set, 150 rounds, minimum per function), which is stable
//! to ±1 % from run to run under load:
//! `ELASTICA_INTERLEAVED=1 cargo bench -p benches --bench elliptic -- ellip_f/f64/elastica`.
mod common;
use common::per_point;
use std::hint::black_box;

use benches::{cast, elliptic as sets, N_POINTS};
use criterion::measurement::WallTime;
use criterion::{BenchmarkGroup, Criterion, Throughput};
use elastica_elliptic as ee;
use elastica_real::Real;

/// A group named `name/prec`, with throughput counted in calls.
fn group<'a>(c: &'a mut Criterion, name: &str, prec: &str) -> BenchmarkGroup<'a, WallTime> {
    let mut g = c.benchmark_group(format!("{name}/{prec}"));
    g.throughput(Throughput::Elements(N_POINTS as u64));
    g
}

/// For each line `name, set, ours, peer;`: the group `name/prec` with `elastica` and `ellip`
/// on the same set.
macro_rules! pairs {
    ($c:expr, $prec:expr; $($name:literal, $set:expr, $ours:expr, $peer:expr;)*) => {$({
        let pts = &$set;
        let mut g = group($c, $name, $prec);
        g.bench_function("elastica", |b| per_point(b, pts, $ours));
        g.bench_function("ellip", |b| per_point(b, pts, $peer));
        g.finish();
    })*};
}

/// Every elliptic group for one precision (one body, instantiated for f32 and f64).
macro_rules! elliptic_benches {
    ($fname:ident, $t:ty) => {
        fn $fname(c: &mut Criterion) {
            let prec = stringify!($t);
            let m = cast::<$t, 1>(&sets::m(N_POINTS));
            let n_m = cast::<$t, 2>(&sets::n_m(N_POINTS));
            let phi_m = cast::<$t, 2>(&sets::phi_m(N_POINTS));
            let n_phi_m = cast::<$t, 3>(&sets::n_phi_m(N_POINTS));
            let xyz = cast::<$t, 3>(&sets::xyz(N_POINTS));
            let xyzp = cast::<$t, 4>(&sets::xyzp(N_POINTS));
            let xy = cast::<$t, 2>(&sets::xy(N_POINTS));
            let u_m = cast::<$t, 2>(&sets::u_m(N_POINTS));

            pairs! { c, prec;
                "ellip_k", m, |[m]| ee::ellip_k(m), |[m]| ellip::ellipk(m);
                "ellip_e", m, |[m]| ee::ellip_e(m), |[m]| ellip::ellipe(m);
                "ellip_pi", n_m, |[n, m]| ee::ellip_pi(n, m), |[n, m]| ellip::ellippi(n, m);
                "ellip_f", phi_m, |[p, m]| ee::ellip_f(p, m), |[p, m]| ellip::ellipf(p, m);
                "ellip_einc", phi_m, |[p, m]| ee::ellip_einc(p, m), |[p, m]| ellip::ellipeinc(p, m);
                "ellip_piinc", n_phi_m, |[n, p, m]| ee::ellip_piinc(n, p, m), |[n, p, m]| ellip::ellippiinc(p, n, m);
                "carlson_rf", xyz, |[x, y, z]| ee::carlson_rf(x, y, z), |[x, y, z]| ellip::elliprf(x, y, z);
                "carlson_rd", xyz, |[x, y, z]| ee::carlson_rd(x, y, z), |[x, y, z]| ellip::elliprd(x, y, z);
                "carlson_rj", xyzp, |[x, y, z, p]| ee::carlson_rj(x, y, z, p), |[x, y, z, p]| ellip::elliprj(x, y, z, p);
                "carlson_rc", xy, |[x, y]| ee::carlson_rc(x, y), |[x, y]| ellip::elliprc(x, y);
            }

            let mut g = group(c, "jacobi_sncndn", prec);
            g.bench_function("elastica", |b| {
                per_point(b, &u_m, |[u, m]| ee::jacobi_sncndn(u, m))
            });
            // libm baseline: Real::sin_cos is libm::sincos / libm::sincosf, inlined.
            g.bench_function("libm_sin_cos", |b| {
                per_point(b, &u_m, |[u, _]| <$t as Real>::sin_cos(u))
            });
            g.finish();
        }
    };
}

elliptic_benches!(elliptic_f64, f64);
elliptic_benches!(elliptic_f32, f32);

common::short_group!(elliptic, 1, 50, elliptic_f64, elliptic_f32);

/// ns per call of one pass-batch: `passes` passes of `f` over `pts`.
fn batch_ns<T: Copy, const K: usize, R>(
    pts: &[[T; K]],
    passes: usize,
    f: impl Fn([T; K]) -> R,
) -> f64 {
    let t = std::time::Instant::now();
    for _ in 0..passes {
        for &p in pts {
            black_box(f(black_box(p)));
        }
    }
    t.elapsed().as_secs_f64() * 1e9 / (passes * pts.len()) as f64
}

/// One batch each of F, ellip's F, E(φ), ellip's E(φ) on `pts`, in that order: ns per call.
macro_rules! f_einc_round_of {
    ($pts:expr) => {
        [
            batch_ns($pts, 20, |[p, m]| ee::ellip_f(p, m)),
            batch_ns($pts, 20, |[p, m]| ellip::ellipf(p, m)),
            batch_ns($pts, 20, |[p, m]| ee::ellip_einc(p, m)),
            batch_ns($pts, 20, |[p, m]| ellip::ellipeinc(p, m)),
        ]
    };
}

/// The interleaved minimum-time table of F and E(φ) beside `ellip` (see the module docs).
fn interleaved_report() {
    let p64 = cast::<f64, 2>(&sets::phi_m(N_POINTS));
    let p32 = cast::<f32, 2>(&sets::phi_m(N_POINTS));
    let mut best = [f64::INFINITY; 8];
    for _ in 0..150 {
        let [a, b, c, d] = f_einc_round_of!(&p64);
        let [e, f, g, h] = f_einc_round_of!(&p32);
        let t = [a, b, c, d, e, f, g, h];
        for (b, v) in best.iter_mut().zip(t) {
            *b = b.min(v);
        }
    }
    println!("interleaved minimum, ns per call (ellip_f / ellip_einc sets, {N_POINTS} points):");
    for (i, name) in ["F f64", "E(φ) f64", "F f32", "E(φ) f32"]
        .iter()
        .enumerate()
    {
        let (ours, peer) = (best[2 * i], best[2 * i + 1]);
        println!(
            "  {name:9} elastica {ours:6.1}  ellip {peer:6.1}  ratio {:.2}",
            peer / ours
        );
    }
}

fn main() {
    elliptic();
    Criterion::default().configure_from_args().final_summary();
    if std::env::var_os("ELASTICA_INTERLEAVED").is_some() {
        interleaved_report();
    }
}
