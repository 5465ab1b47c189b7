//! criterion benches of a rod point: positions only, with tangent, the full frame, and a uniform
//! grid, in f32 and f64, beside one libm sin_cos on the same arcs (the unit the goals of issue 8
//! are stated in). One rod per group; 256 arc lengths spread over ±10 periods.
//!
//!   cargo bench -p benches --bench rod
mod common;
use common::per_point;
use criterion::{criterion_main, BenchmarkId, Criterion};
use elastica::{FrameWant, Rod, Want};
use elastica_real::Real;
use std::hint::black_box;

/// Generic rods (λ, tP, a): a general 3D rod and one near the axis-crossing set n = 1.
const RODS: [(&str, f64, f64, f64); 2] = [
    ("generic", 0.3, 0.2, 1.5),
    ("near_n1", 0.75, -0.46875, -1.2499),
];

fn arcs<T: Real>(s_per: f64) -> Vec<T> {
    let span = if s_per.is_finite() {
        10.0 * s_per
    } else {
        50.0
    };
    (0..256)
        .map(|i| T::c(-span + 2.0 * span * ((i as f64 * 0.618_033_988_75) % 1.0)))
        .collect()
}

fn bench_prec<T: Real>(c: &mut Criterion, prec: &str) {
    for (name, l, t, a) in RODS {
        let Ok(rod) = Rod::<T>::new(T::c(l), T::c(t), T::c(a)) else {
            continue;
        };
        let s_per = rod.constants().s_per.map_or(f64::INFINITY, |p| p.to_f64());
        let s = arcs::<T>(s_per);
        let Ok(frame) = rod.with_frame(T::ONE, T::ZERO) else {
            continue;
        };
        let mut g = c.benchmark_group(format!("rod_{name}/{prec}"));
        g.bench_function(BenchmarkId::new("position", 256), |b| {
            per_point(b, &s, |x| rod.position(x).ok())
        });
        g.bench_function(BenchmarkId::new("tangent", 256), |b| {
            per_point(b, &s, |x| rod.sample(x, Want::TANGENT).ok())
        });
        g.bench_function(BenchmarkId::new("full_frame", 256), |b| {
            per_point(b, &s, |x| frame.sample(x, FrameWant::ALL).ok())
        });
        let mut out = vec![[T::ZERO; 3]; 256];
        let h = T::c(if s_per.is_finite() { s_per / 25.6 } else { 0.4 });
        g.bench_function(BenchmarkId::new("grid", 256), |b| {
            b.iter(|| {
                black_box(rod.positions_grid(black_box(s[0]), h, &mut out).ok());
            })
        });
        g.bench_function(BenchmarkId::new("libm_sin_cos", 256), |b| {
            per_point(b, &s, |x| x.sin_cos())
        });
        g.finish();
    }
}

common::in_precisions!(rods, bench_prec, f32, f64);

common::short_group!(benches, 1, 30, rods);
criterion_main!(benches);
