//! criterion bench of the fused rod kernels (`raw::carlson_rd_rj_rod`, `raw::carlson_rj2_rod`)
//! beside the general kernels they replace (`raw::carlson_rd` + `raw::carlson_rj`, and two
//! `raw::carlson_rj`), on the arguments a rod point passes them: (cn, dn) from
//! `Rod::phase` at 256 arcs over ±10 periods of the bench rods of `benches/rod.rs`, p = n_c +
//! n cn² (position) and p = 1 − n± sn² (the frame's ψ± terms, n± from the frame constants;
//! n⁺ ∈ [−1, 0] there).
//!
//! Groups `carlson_rod_{rod}/{prec}` with `general_rd_rj` / `fused_rd_rj` (position) and
//! `general_rj_rj` / `fused_rj2` (frame). One iteration evaluates all 256 points.
//!
//!   cargo bench -p benches --bench carlson_rod -- --warm-up-time 1 --measurement-time 3
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use elastica::Rod;
use elastica_elliptic::raw;
use elastica_real::Real;
use std::hint::black_box;
use std::time::Duration;

/// The rods of `benches/rod.rs`: a general 3D rod and one near the axis-crossing set n = 1.
const RODS: [(&str, f64, f64, f64); 2] = [
    ("generic", 0.3, 0.2, 1.5),
    ("near_n1", 0.75, -0.46875, -1.2499),
];

fn bench_prec<T: Real>(c: &mut Criterion, prec: &str) {
    for (name, l, t, a) in RODS {
        let Ok(rod) = Rod::<T>::new(T::c(l), T::c(t), T::c(a)) else {
            continue;
        };
        let pts = benches::carlson_rod::points(&rod);
        let n = pts.len();
        let mut g = c.benchmark_group(format!("carlson_rod_{name}/{prec}"));
        g.bench_function(BenchmarkId::new("general_rd_rj", n), |b| {
            b.iter(|| {
                for &[cc, d, p, _, _] in &pts {
                    let (cc, d, p) = black_box((cc, d, p));
                    let (x, y) = (cc * cc, d * d);
                    black_box((
                        raw::carlson_rd(x, y, T::ONE),
                        raw::carlson_rj(x, y, T::ONE, p),
                    ));
                }
            })
        });
        g.bench_function(BenchmarkId::new("fused_rd_rj", n), |b| {
            b.iter(|| {
                for &[cc, d, p, _, _] in &pts {
                    let (cc, d, p) = black_box((cc, d, p));
                    black_box(raw::carlson_rd_rj_rod(cc, d, p));
                }
            })
        });
        g.bench_function(BenchmarkId::new("general_rj_rj", n), |b| {
            b.iter(|| {
                for &[cc, d, _, p1, p2] in &pts {
                    let (cc, d, p1, p2) = black_box((cc, d, p1, p2));
                    let (x, y) = (cc * cc, d * d);
                    black_box((
                        raw::carlson_rj(x, y, T::ONE, p1),
                        raw::carlson_rj(x, y, T::ONE, p2),
                    ));
                }
            })
        });
        g.bench_function(BenchmarkId::new("fused_rj2", n), |b| {
            b.iter(|| {
                for &[cc, d, _, p1, p2] in &pts {
                    let (cc, d, p1, p2) = black_box((cc, d, p1, p2));
                    black_box(raw::carlson_rj2_rod(cc, d, p1, p2));
                }
            })
        });
        g.finish();
    }
}

fn benches(c: &mut Criterion) {
    bench_prec::<f64>(c, "f64");
    bench_prec::<f32>(c, "f32");
}

criterion_group! {
    name = group;
    config = Criterion::default()
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3));
    targets = benches
}
criterion_main!(group);
