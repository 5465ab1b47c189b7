//! criterion benches of the world rod (issue 9): the initial-value constructor
//! `WorldRod::from_state` (roots, rod and frame precompute, s*, the rigid transform), alone and
//! followed by the state at L = 1 m (the pair a boundary-value solve evaluates), and one
//! world-rod point (position; full frame; full state with the moment), in f32 and f64, beside the
//! canonical `Rod::position` / `RodFrame::orientation` on the same arcs for the overhead.
//! 256 arc lengths spread over ±5 unit lengths μ̃.
//!
//!   cargo bench -p benches --bench world
mod common;
use common::per_point;
use criterion::{criterion_main, BenchmarkId, Criterion};
use elastica::{Stiffness, WorldRod};
use elastica_real::Real;
use std::hint::black_box;

/// A generic controller-style state: (K0, K3, tangent, d1, F, M).
type State = (f64, f64, [f64; 3], [f64; 3], [f64; 3], [f64; 3]);
const STATE: State = (
    1.3,
    0.9,
    [0.6, 0.0, 0.8],
    [0.8, 0.0, -0.6],
    [0.3, -0.4, 1.1],
    [0.2, 0.5, -0.1],
);

fn bench_prec<T: Real>(c: &mut Criterion, prec: &str) {
    let (k0, k3, t, d1, f, m) = STATE;
    let c3 = |v: [f64; 3]| v.map(T::c);
    let k = Stiffness {
        k0: T::c(k0),
        k3: T::c(k3),
    };
    let r0 = [T::ZERO; 3];
    let Ok(rod) = WorldRod::from_state(k, r0, c3(t), Some(c3(d1)), c3(f), c3(m)) else {
        return;
    };
    let (Some((l, tp, a)), Some(mu), Some(s_star)) =
        (rod.params(), rod.unit_length(), rod.s_offset())
    else {
        return;
    };
    let Ok(canon) = elastica::Rod::new(l, tp, a) else {
        return;
    };
    let Ok(canon_frame) = canon.with_frame(k.k0 / k.k3, T::ZERO) else {
        return;
    };
    let span = 5.0 * mu.to_f64();
    let sig: Vec<T> = (0..256)
        .map(|i| T::c(-span + 2.0 * span * ((i as f64 * 0.618_033_988_75) % 1.0)))
        .collect();
    let s_can: Vec<T> = sig.iter().map(|&x| s_star + x / mu).collect();
    let mut g = c.benchmark_group(format!("world/{prec}"));
    // The constructor on the state, with the force `force` (black-boxed or not).
    let from_state = |force: [T; 3]| {
        black_box(
            WorldRod::from_state(
                black_box(k),
                r0,
                black_box(c3(t)),
                Some(c3(d1)),
                force,
                black_box(c3(m)),
            )
            .ok(),
        )
    };
    g.bench_function("from_state", |b| b.iter(|| from_state(black_box(c3(f)))));
    // The initial-value map as the boundary-value solvers use it: from_state, then the state
    // at the length L = 1 m (black-boxed).
    g.bench_function("from_state_state_at_L", |b| {
        b.iter(|| {
            let rod = WorldRod::from_state(
                black_box(k),
                r0,
                black_box(c3(t)),
                Some(c3(d1)),
                black_box(c3(f)),
                black_box(c3(m)),
            );
            black_box(rod.and_then(|r| r.state(black_box(T::ONE))).ok())
        })
    });
    g.bench_function("from_state_force_free", |b| {
        b.iter(|| from_state([T::ZERO; 3]))
    });
    g.bench_function(BenchmarkId::new("world_position", 256), |b| {
        per_point(b, &sig, |x| rod.position(x).ok())
    });
    g.bench_function(BenchmarkId::new("canonical_position", 256), |b| {
        per_point(b, &s_can, |x| canon.position(x).ok())
    });
    g.bench_function(BenchmarkId::new("world_frame", 256), |b| {
        per_point(b, &sig, |x| rod.frame(x).ok())
    });
    g.bench_function(BenchmarkId::new("canonical_orientation", 256), |b| {
        per_point(b, &s_can, |x| canon_frame.orientation(x).ok())
    });
    g.bench_function(BenchmarkId::new("world_state", 256), |b| {
        per_point(b, &sig, |x| rod.state(x).ok())
    });
    g.finish();
}

common::in_precisions!(world, bench_prec, f32, f64);

common::short_group!(benches, 1, 30, world);
criterion_main!(benches);
