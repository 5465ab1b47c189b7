//! criterion benches of the boundary-value solvers: clamped–clamped from no guess (the README's
//! quarter-turn rod, and a set of 8 generated targets with |F| L²/K0 up to 10 and |M| L/K0 up to
//! 3, per solve), the control-loop warm start (the tip moved by 1 % of L from the last solution),
//! clamped–pinned from no guess, and the stability test (the cold README solve with it on), in
//! f64 and f32. Stability off unless named.
//!
//!   cargo bench -p benches --bench bvp
mod common;
use criterion::{criterion_main, Criterion};
use elastica::{BvpOptions, Guess, Pose, Stiffness, WorldRod};
use elastica_real::Real;
use std::hint::black_box;

fn bench_prec<T: Real>(c: &mut Criterion, prec: &str) {
    let c3 = |v: [f64; 3]| v.map(T::c);
    let base = Pose {
        position: [T::ZERO; 3],
        tangent: c3([0.0, 0.0, 1.0]),
        d1: c3([1.0, 0.0, 0.0]),
    };
    let off = BvpOptions {
        stability: false,
        ..BvpOptions::default()
    };
    let on = BvpOptions::<T>::default();
    let k = Stiffness {
        k0: T::c(0.02),
        k3: T::c(0.015),
    };
    let len = T::c(0.3);
    let tip = Pose {
        position: c3([0.1, 0.0, 0.25]),
        tangent: c3([1.0, 0.0, 0.0]),
        d1: c3([0.0, 0.0, -1.0]),
    };
    let set: Vec<(Stiffness<T>, T, Pose<T>)> = benches::bvp_cases::<T>()
        .into_iter()
        // only targets the cold solve reaches: the bench's name carries their count
        .filter(|&((k, l, _, _), tip)| {
            WorldRod::clamped_with(k, l, base, tip, Guess::None, &off).is_ok()
        })
        .map(|((k, l, _, _), tip)| (k, l, tip))
        .collect();
    let Ok(first) = WorldRod::clamped_with(k, len, base, tip, Guess::None, &off) else {
        return;
    };
    let mut tip2 = tip;
    tip2.position[0] = tip2.position[0] + T::c(0.003);
    // One clamped solve of the README rod towards `tip` (black-boxed).
    let clamped = |tip: Pose<T>, guess: Guess<'_, T>, opts: &BvpOptions<T>| {
        black_box(WorldRod::clamped_with(
            k,
            len,
            base,
            black_box(tip),
            guess,
            opts,
        ))
    };
    let mut g = c.benchmark_group(format!("bvp/{prec}"));
    g.bench_function("clamped_cold_readme", |b| {
        b.iter(|| clamped(tip, Guess::None, &off))
    });
    g.bench_function(format!("clamped_cold_set_per_solve_{}", set.len()), |b| {
        b.iter_custom(|n| {
            let t0 = std::time::Instant::now();
            for _ in 0..n {
                for &(k, l, tip) in &set {
                    let _ = black_box(WorldRod::clamped_with(
                        k,
                        l,
                        base,
                        black_box(tip),
                        Guess::None,
                        &off,
                    ));
                }
            }
            t0.elapsed() / u32::try_from(set.len().max(1)).unwrap_or(1)
        })
    });
    g.bench_function("clamped_warm_1pct", |b| {
        b.iter(|| clamped(tip2, Guess::Warm(&first), &off))
    });
    g.bench_function("pinned_cold", |b| {
        b.iter(|| {
            black_box(WorldRod::pinned_with(
                k,
                len,
                base,
                black_box(c3([0.05, 0.02, 0.27])),
                Guess::None,
                &off,
            ))
        })
    });
    g.bench_function("clamped_cold_readme_with_stability", |b| {
        b.iter(|| clamped(tip, Guess::None, &on))
    });
    g.finish();
}

common::in_precisions!(benches, bench_prec, f64, f32);

common::short_group!(group, 2, 20, benches);
criterion_main!(group);
