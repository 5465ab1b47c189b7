//! The fixed-parameter Jacobi fast path [`JacobiParam::sncndn`] (sn, cn, dn in one call, the
//! hot path of the rod kernel) beside one libm `sincos` / `sincosf` call on the same
//! arguments, f32 and f64, for m ∈ {0.3, 0.7, 0.999999} (m ≤ 1/2 uses the trigonometric
//! theta series, m > 1/2 the hyperbolic one, 0.999999 is close to the homoclinic limit).
//!
//! Arguments: [`N_POINTS`] deterministic u uniform in [−K, K] (what the rod passes after its
//! own period reduction), so all four quarter-period cases and both signs occur in random
//! order. One iteration evaluates all points; time per call = iteration time / N_POINTS.
//! Goal (issue 2): sncndn ≤ 3× sin_cos in f64, f32 faster than f64.
//!
//! The one-shot [`jacobi_sncndn`] (the parameter work on every call) is measured beside them on
//! [`N_POINTS`] (u, m) pairs, m uniform in [0, 1], u uniform in ±4K(m) (group
//! `jacobi_oneshot/PREC`, and the `one-shot` line of the minimum-time figures).
//!
//! Run: `cargo bench -p benches --bench jacobi_param`
//! (smoke: `cargo bench -p benches --bench jacobi_param -- --test`; minimum-of-2000 figures,
//! robust on a loaded machine: `JACOBI_PARAM_MIN=1 cargo bench -p benches --bench jacobi_param`).
mod common;
use common::per_point;
use std::hint::black_box;

use benches::{SplitMix64, N_POINTS};
use criterion::{Criterion, Throughput};
use elastica_elliptic::{jacobi_sncndn, JacobiParam};
use elastica_real::Real;

/// The m values of the groups, and their labels.
const MS: [(f64, &str); 3] = [(0.3, "m0.3"), (0.7, "m0.7"), (0.999_999, "m0.999999")];

fn bench_prec<T: Real>(c: &mut Criterion, prec: &str) {
    for (m, label) in MS {
        let mc = 1.0 - m;
        let Ok(jp) = JacobiParam::<T>::new(T::c(mc)) else {
            continue;
        };
        let k = jp.quarter_period().to_f64();
        let mut g = SplitMix64::new(0x5eed ^ m.to_bits());
        let us: Vec<T> = (0..N_POINTS).map(|_| T::c(g.uniform(-k, k))).collect();
        let mut grp = c.benchmark_group(format!("jacobi_param/{prec}/{label}"));
        grp.throughput(Throughput::Elements(N_POINTS as u64));
        grp.bench_function("sncndn", |b| {
            b.iter(|| {
                for &u in &us {
                    black_box(black_box(&jp).sncndn(black_box(u)));
                }
            })
        });
        // Real::sin_cos: libm::sincos (f64), the pure-f32 trig_f32::sincosf (f32).
        grp.bench_function("libm_sin_cos", |b| per_point(b, &us, |u| u.sin_cos()));
        grp.finish();
    }
}

/// (u, m) pairs of the one-shot: m uniform in [0, 1], u uniform in ±4K(m).
fn oneshot_points<T: Real>() -> Vec<(T, T)> {
    let mut g = SplitMix64::new(0x00ae_51e7);
    (0..N_POINTS)
        .map(|_| {
            let m = T::c(g.uniform(0.0, 1.0));
            let k = JacobiParam::from_m(m)
                .map(|p| p.quarter_period().to_f64())
                .unwrap_or(2.0);
            (T::c(g.uniform(-4.0 * k, 4.0 * k)), m)
        })
        .collect()
}

fn bench_oneshot<T: Real>(c: &mut Criterion, prec: &str) {
    let pts = oneshot_points::<T>();
    let mut grp = c.benchmark_group(format!("jacobi_oneshot/{prec}"));
    grp.throughput(Throughput::Elements(N_POINTS as u64));
    grp.bench_function("jacobi_sncndn", |b| {
        b.iter(|| {
            for &(u, m) in &pts {
                let _ = black_box(jacobi_sncndn(black_box(u), black_box(m)));
            }
        })
    });
    grp.bench_function("libm_sin_cos", |b| {
        b.iter(|| {
            for &(u, _) in &pts {
                black_box(black_box(u).sin_cos());
            }
        })
    });
    grp.finish();
}

fn jacobi_param(c: &mut Criterion) {
    bench_oneshot::<f64>(c, "f64");
    bench_oneshot::<f32>(c, "f32");
    bench_prec::<f64>(c, "f64");
    bench_prec::<f32>(c, "f32");
}

common::short_group!(benches, 1, 30, jacobi_param);

/// Minimum over many repetitions of one pass over the points, in ns per call: on a shared,
/// loaded machine the minimum is far more repeatable than criterion's mean, since every
/// preempted repetition only ever makes a sample slower.
fn min_ns(mut pass: impl FnMut()) -> f64 {
    let mut best = f64::INFINITY;
    for _ in 0..2000 {
        let t = std::time::Instant::now();
        pass();
        best = best.min(t.elapsed().as_secs_f64());
    }
    best * 1e9 / N_POINTS as f64
}

fn min_report<T: Real>(prec: &str) {
    let pts = oneshot_points::<T>();
    let a = min_ns(|| {
        for &(u, m) in &pts {
            let _ = black_box(jacobi_sncndn(black_box(u), black_box(m)));
        }
    });
    let b = min_ns(|| {
        for &(u, _) in &pts {
            black_box(black_box(u).sin_cos());
        }
    });
    println!(
        "min-of-2000 {prec} one-shot (u, m): jacobi_sncndn {a:.2} ns, sin_cos {b:.2} ns, ratio {:.2}",
        a / b
    );
    for (m, label) in MS {
        let Ok(jp) = JacobiParam::<T>::new(T::c(1.0 - m)) else {
            continue;
        };
        let k = jp.quarter_period().to_f64();
        let mut g = SplitMix64::new(0x5eed ^ m.to_bits());
        let us: Vec<T> = (0..N_POINTS).map(|_| T::c(g.uniform(-k, k))).collect();
        let a = min_ns(|| {
            for &u in &us {
                black_box(black_box(&jp).sncndn(black_box(u)));
            }
        });
        let b = min_ns(|| {
            for &u in &us {
                black_box(black_box(u).sin_cos());
            }
        });
        println!(
            "min-of-2000 {prec} {label}: sncndn {a:.2} ns, sin_cos {b:.2} ns, ratio {:.2}",
            a / b
        );
    }
}

/// `JACOBI_PARAM_MIN=1 cargo bench -p benches --bench jacobi_param` prints the minimum-time
/// figures (ns per call and the ratio to sin_cos) instead of running criterion.
fn main() {
    if std::env::var_os("JACOBI_PARAM_MIN").is_some() {
        min_report::<f64>("f64");
        min_report::<f32>("f32");
        return;
    }
    benches();
    Criterion::default().configure_from_args().final_summary();
}
