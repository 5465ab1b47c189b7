//! criterion benches of the cubic and quartic solvers beside the `roots` crate (v0.0.8), f32 and
//! f64, on the same deterministic coefficient sets.
//!
//! Groups are `KIND/SET/PREC` (e.g. `cubic/random/f64`) with the functions `elastica` and
//! `roots`; one iteration solves all polynomials of the set, so the time per polynomial is the
//! iteration time / set size (criterion's throughput line gives polynomials/s).
//! Sets: `random` (256 polynomials: half from random roots with magnitudes 1e-3…1e3, some complex
//! pairs, half with coefficients uniform in [−1, 1]); `hard` (Flocke's published cubic and quartic
//! cases and the multiple-root cases of `host-tests/tests/polyroots.rs`, coefficients formed in
//! f64 from the roots).
//!
//! Full run: `cargo bench -p benches --bench polyroots`; smoke run: add `-- --test`.
mod common;
use std::hint::black_box;

use benches::polyroots::{coeffs, random_set};
use criterion::{criterion_main, Criterion, Throughput};
use elastica_polyroots::{cubic_roots, quartic_roots};
use elastica_real::Real;

const N: usize = 256;

fn hard_cubics() -> Vec<Vec<f64>> {
    let mut v = vec![
        coeffs(1.0, &[1.0, 1e7, 1e14], &[]),
        coeffs(1.0, &[1.0, 1.000001, 1.000002], &[]),
        coeffs(1.0, &[1.0, -1.0, -1e24], &[]),
        coeffs(1.0, &[1e14, 1e14, -1.0], &[]),
        coeffs(1.0, &[1e5], &[(1e5, 1.0)]),
        coeffs(1.0, &[1.0], &[(1.0, 1e7)]),
        coeffs(1.0, &[1.0], &[(1e7, 1.0)]),
        coeffs(1.0, &[-1e14], &[(1.0, 1.0)]),
        coeffs(1.0, &[1.0, 1.0, 4.0], &[]),
        coeffs(1.0, &[0.75, 0.75, 0.75], &[]),
        vec![1.0, 10000.0, 200.0, 1.0],
        vec![-4.04e-17, 1.0, -3.0, 2.0],
    ];
    let base = v.clone();
    while v.len() < N {
        v.extend(base.iter().cloned());
    }
    v.truncate(N);
    v
}

fn hard_quartics() -> Vec<Vec<f64>> {
    let mut v = vec![
        coeffs(1.0, &[1e9, 1e6, 1e3, 1.0], &[]),
        coeffs(1.0, &[1.003, 1.002, 1.001, 1.0], &[]),
        coeffs(1.0, &[1e14, 2.0, 1.0, -1.0], &[]),
        coeffs(1.0, &[1e7, 1.0, -1.0, -2e7], &[]),
        coeffs(1.0, &[1e7, -1e6], &[(1.0, 1.0)]),
        coeffs(1.0, &[-4.0, -7.0], &[(-1e6, 1e5)]),
        coeffs(1.0, &[1e8, 11.0], &[(1e3, 1.0)]),
        coeffs(1.0, &[], &[(1e7, 1e6), (1.0, 2.0)]),
        coeffs(1.0, &[], &[(1e4, 3.0), (-7.0, 1e3)]),
        coeffs(1.0, &[], &[(1.002, 4.998), (1.001, 5.001)]),
        coeffs(1.0, &[], &[(1e3, 3.0), (1e3, 1.0)]),
        coeffs(1.0, &[1e3, 1e3, 1e3, 1e3], &[]),
        coeffs(1.0, &[3.0, 3.0, -1.0, -1.0], &[]),
        coeffs(1.0, &[1e53, 1e50, 1e49, 1e47], &[]),
        vec![3.07e-8, 1.0, -3.0, 3.0, -1.0],
    ];
    let base = v.clone();
    while v.len() < N {
        v.extend(base.iter().cloned());
    }
    v.truncate(N);
    v
}

fn cast<T: Real, const K: usize>(set: &[Vec<f64>]) -> Vec<[T; K]> {
    set.iter()
        .map(|c| core::array::from_fn(|i| T::c(c.get(i).copied().unwrap_or(0.0))))
        .collect()
}

/// Our kernel and the `roots` crate's on every point of each named set (one criterion group a
/// set: `{family}/{set}/{prec}`).
fn bench_family<P: Copy, A, B>(
    c: &mut Criterion,
    family: &str,
    prec: &str,
    sets: &[(&str, Vec<P>)],
    ours: impl Fn(P) -> A,
    peer: impl Fn(P) -> B,
) {
    for (name, pts) in sets {
        let mut g = c.benchmark_group(format!("{family}/{name}/{prec}"));
        g.throughput(Throughput::Elements(pts.len() as u64));
        g.bench_function("elastica", |b| {
            b.iter(|| {
                for &p in pts {
                    black_box(ours(black_box(p)));
                }
            })
        });
        g.bench_function("roots", |b| {
            b.iter(|| {
                for &p in pts {
                    black_box(peer(black_box(p)));
                }
            })
        });
        g.finish();
    }
}

/// One root family in precision `$t`: the random and the hard set (coefficient arrays of
/// length `$k`), each through our kernel and the `roots` crate's, the arguments `$x`.
macro_rules! family {
    ($c:ident, $fam:literal, $t:ty, $k:literal, $random:expr, $hard:expr, $ours:path, $peer:path, [$($x:ident),*]) => {
        bench_family(
            $c,
            $fam,
            stringify!($t),
            &[("random", cast::<$t, $k>(&$random)), ("hard", cast::<$t, $k>(&$hard))],
            |[$($x),*]| $ours($($x),*),
            |[$($x),*]| $peer($($x),*),
        )
    };
}

macro_rules! bench_prec {
    ($fname:ident, $t:ty) => {
        fn $fname(c: &mut Criterion) {
            family!(
                c,
                "cubic",
                $t,
                4,
                random_set(3, 31),
                hard_cubics(),
                cubic_roots,
                roots::find_roots_cubic,
                [a, b3, cc, d]
            );
            family!(
                c,
                "quartic",
                $t,
                5,
                random_set(4, 41),
                hard_quartics(),
                quartic_roots,
                roots::find_roots_quartic,
                [a, b3, cc, d, e]
            );
        }
    };
}

bench_prec!(bench_f64, f64);
bench_prec!(bench_f32, f32);

common::short_group!(polyroots, 1, 30, bench_f64, bench_f32);
criterion_main!(polyroots);
