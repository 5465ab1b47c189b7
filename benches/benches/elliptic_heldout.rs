//! The elliptic kernels beside the `ellip` crate (v1.2) on the held-out point sets
//! (`host-tests/vectors/heldout_*.csv`, sets `uniform` and `hard`, written by
//! `cargo run -p host-tests --release --bin gen_vectors -- heldout`; no precision test uses
//! these points), f32 and f64, timed in short interleaved batches so that both libraries see
//! the same load: per round, `PASSES` passes of ours over the set, then `PASSES` passes of
//! `ellip`, alternating which goes first; the minimum ns per call over `ROUNDS` rounds.
//!
//! `cargo bench -p benches --bench elliptic_heldout` (about a minute on a loaded 2-core host);
//! a subset: `cargo bench -p benches --bench elliptic_heldout -- R_F R_J`; smoke run (one
//! round): `-- --test`. The output is one
//! line per kernel, precision and set with both times and the ratio ours / ellip (≤ 1: ours at
//! least as fast).
use std::hint::black_box;
use std::time::Instant;

use benches::heldout_rows as load;
use elastica_elliptic as ee;

/// Passes over a set per timed batch.
const PASSES: usize = 8;
/// Interleaved rounds (the minimum is reported); 1 under `cargo bench -- --test` (smoke run).
fn rounds() -> usize {
    if std::env::args().any(|a| a == "--test") {
        1
    } else {
        60
    }
}

/// ns per call of `passes` passes of `f` over `pts`.
fn batch<T: Copy, R>(pts: &[[T; 4]], f: &impl Fn(&[T; 4]) -> R) -> f64 {
    let t = Instant::now();
    for _ in 0..PASSES {
        for p in pts {
            black_box(f(black_box(p)));
        }
    }
    t.elapsed().as_secs_f64() * 1e9 / (PASSES * pts.len()) as f64
}

/// Interleaved minima (ours, peer).
fn race<T: Copy, R1, R2>(
    pts: &[[T; 4]],
    ours: impl Fn(&[T; 4]) -> R1,
    peer: impl Fn(&[T; 4]) -> R2,
) -> (f64, f64) {
    let (mut a, mut b) = (f64::INFINITY, f64::INFINITY);
    for r in 0..rounds() {
        if r % 2 == 0 {
            a = a.min(batch(pts, &ours));
            b = b.min(batch(pts, &peer));
        } else {
            b = b.min(batch(pts, &peer));
            a = a.min(batch(pts, &ours));
        }
    }
    (a, b)
}

/// For each line `label, file, |p| ours, peer;` of the table: if `$want(label)`, the race of
/// ours and the peer on both sets of `file_PREC.csv`, one printed line per set.
macro_rules! kernels {
    ($want:expr, $t:ty; $($label:literal, $file:literal, |$p:ident| $ours:expr, $peer:expr;)*) => {$({
        if $want($label) {
            let prec = stringify!($t);
            let rows = load(&format!("{}_{prec}", $file));
            for set in ["uniform", "hard"] {
                let pts: Vec<[$t; 4]> = rows
                    .iter()
                    .filter(|(s, _)| s == set)
                    .map(|(_, v)| {
                        let mut a = [0.0 as $t; 4];
                        for (o, x) in a.iter_mut().zip(v) {
                            *o = *x as $t;
                        }
                        a
                    })
                    .collect();
                let (o, e) = race(&pts, |$p: &[$t; 4]| $ours, |$p: &[$t; 4]| $peer);
                println!(
                    "{:10} {prec} {set:7}  elastica {o:7.1} ns  ellip {e:7.1} ns  ours/ellip {:.2}",
                    $label,
                    o / e
                );
            }
        }
    })*};
}

/// Every kernel in precision `$t`, in table order.
macro_rules! all {
    ($want:expr, $t:ty) => {
        kernels! { $want, $t;
            "R_F", "heldout_elliprf", |p| ee::carlson_rf(p[0], p[1], p[2]), ellip::elliprf(p[0], p[1], p[2]);
            "R_D", "heldout_elliprd", |p| ee::carlson_rd(p[0], p[1], p[2]), ellip::elliprd(p[0], p[1], p[2]);
            "R_J", "heldout_elliprj", |p| ee::carlson_rj(p[0], p[1], p[2], p[3]), ellip::elliprj(p[0], p[1], p[2], p[3]);
            "R_C", "heldout_elliprc", |p| ee::carlson_rc(p[0], p[1]), ellip::elliprc(p[0], p[1]);
            "Pi(n|m)", "heldout_ellippi", |p| ee::ellip_pi(p[0], p[1]), ellip::ellippi(p[0], p[1]);
            "F", "heldout_ellipf", |p| ee::ellip_f(p[0], p[1]), ellip::ellipf(p[0], p[1]);
            "E(phi)", "heldout_ellipeinc", |p| ee::ellip_einc(p[0], p[1]), ellip::ellipeinc(p[0], p[1]);
            "Pi(phi)", "heldout_ellippiinc", |p| ee::ellip_piinc(p[0], p[1], p[2]), ellip::ellippiinc(p[1], p[0], p[2]);
        }
    };
}

fn main() {
    // cargo bench passes `--bench`; every other argument selects kernels by label
    let sel: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with("--"))
        .collect();
    let want = |k: &str| sel.is_empty() || sel.iter().any(|s| s == k);
    all!(want, f64);
    all!(want, f32);
}
