//! Issue 8 "Scenes": the per-rod Chebyshev path `FastRod` against the MPFR reference rods, f64
//! (N = 32) and f32 (N = 16), with the issue-4 metric |Δr| / (eps · max(1, |s|, √u3)).
//!
//! Per set: max / P99 / mean over the points of the rods that took the fast path (ACCURACY|rod
//! fast position|…), and how many rods fell back to the exact path (their positions are then the
//! exact path's, bit for bit — checked). Each fast rod's own claim is checked too: its error over
//! the points must stay within max_error()/eps + 16 (the exact path's error at the fit nodes is
//! part of the measured fit error, the reduction error eps·|s| comes on top).
//!
//! Run: `cargo test -p host-tests --test rod_fast -- --nocapture --test-threads 2`
#![allow(
    clippy::unwrap_used,
    clippy::indexing_slicing,
    clippy::needless_range_loop,
    missing_docs
)]

mod rod_common;

use elastica::{Fallback, FastRod, Rod};
use elastica_real::Real;
use host_tests::mp_rod::{RefRod, RP};
use host_tests::rng::Rng;
use host_tests::stats::report;
use rod_common::*;
use rug::Float;

/// The error this file asserts for the fast path at the default tolerance (16 eps of the rod
/// size), every set, f32 and f64: the issue-4 budget of the exact path.
const CLAIM: f64 = 32.0;

#[derive(Default, Debug)]
struct FastResult {
    max: f64,
    rods: usize,
    fast: usize,
    fallbacks: Vec<(f64, f64, f64, Fallback, f64)>,
    /// Largest (measured error − claimed fit error/eps) over the fast rods.
    worst_excess: f64,
    max_terms: usize,
}

fn err_of<T: Real>(want: &[Float; 3], got: [T; 3], scale: f64) -> f64 {
    let mut d2 = Float::with_val(RP, 0);
    for i in 0..3 {
        let d = Float::with_val(RP, &want[i] - got[i].to_f64());
        d2 += d.square();
    }
    d2.sqrt().to_f64() / scale
}

/// Measure FastRod<T, N> at tolerance `tol` (None: default) on `cases`; errors in units of
/// `unit` · max(1, |s|, √u3) (unit = eps for the default tolerance).
fn run_fast<T: Real, const N: usize>(
    set: &str,
    cases: &[Case],
    tol: Option<f64>,
    mut s_of: impl FnMut(&RefRod) -> Vec<f64>,
) -> FastResult {
    let mut res = FastResult::default();
    let mut errs = Vec::new();
    let unit = tol.unwrap_or(T::EPS.to_f64());
    let mut seen = Vec::new();
    for c in cases {
        let (l, t, a) = (rt::<T>(c.l), rt::<T>(c.t), rt::<T>(c.a));
        if seen.contains(&(l, t, a)) {
            continue;
        }
        seen.push((l, t, a));
        let (Ok(rr), Ok(rod)) = (
            RefRod::new(l, t, a),
            Rod::<T>::new(T::c(l), T::c(t), T::c(a)),
        ) else {
            continue;
        };
        res.rods += 1;
        let f = match tol {
            None => FastRod::<T, N>::new(&rod),
            Some(x) => FastRod::<T, N>::with_tolerance(&rod, T::c(x)),
        };
        let ss: Vec<f64> = s_of(&rr).into_iter().map(rt::<T>).collect();
        if let Some(why) = f.fallback() {
            res.fallbacks
                .push((l, t, a, why, f.max_error().to_f64() / T::EPS.to_f64()));
            for &s in &ss {
                assert_eq!(f.position(T::c(s)), rod.position(T::c(s)), "fallback ≠ Rod");
            }
            continue;
        }
        res.fast += 1;
        res.max_terms = res.max_terms.max(f.terms());
        assert!(f.max_error() <= f.tolerance());
        let refs = rr.eval_many(
            &ss.iter()
                .map(|&s| Float::with_val(RP, s))
                .collect::<Vec<_>>(),
        );
        let sq3 = rr.u3().to_f64().max(0.0).sqrt();
        let claim = f.max_error().to_f64() / unit;
        for (s, p) in ss.iter().zip(refs.iter()) {
            let scale = unit * 1f64.max(s.abs()).max(sq3);
            let e = err_of(&p.r, f.position(T::c(*s)).unwrap(), scale);
            res.max = res.max.max(e);
            res.worst_excess = res.worst_excess.max(e - claim);
            errs.push(e);
        }
    }
    let prec = prec_name::<T>();
    let (fname, u) = match tol {
        None => (
            "rod fast position".to_string(),
            "eps*max(1,|s|,sqrt(u3))".to_string(),
        ),
        Some(x) => (
            format!("rod fast position tol={x:e}"),
            format!("{x:e}*max(1,|s|,sqrt(u3))"),
        ),
    };
    let st = report(&fname, prec, set, &u, &errs);
    println!(
        "{set} {prec} N={N}: {st} fast rods={}/{} max terms={} worst (err − claim)={:.3e}",
        res.fast, res.rods, res.max_terms, res.worst_excess
    );
    for fb in res.fallbacks.iter().take(6) {
        println!(
            "  fallback ({:e},{:e},{:e}) {:?} fit error {:.3e} eps",
            fb.0, fb.1, fb.2, fb.3, fb.4
        );
    }
    if res.fallbacks.len() > 6 {
        println!("  ... {} fallbacks", res.fallbacks.len());
    }
    res
}

/// `slack`: the exact path's own error at the nodes plus the reduction, in the set's unit.
fn check(name: &str, r: &FastResult, slack: f64) {
    assert!(r.rods > 0, "{name}: empty");
    assert!(r.max <= CLAIM, "{name}: max {:.2} > {CLAIM}", r.max);
    // each rod's own claim: measured ≤ claimed fit error + slack
    assert!(
        r.worst_excess <= slack,
        "{name}: error exceeds the rod's max_error() by {:.3e}",
        r.worst_excess
    );
}

fn generic<T: Real, const N: usize>(min_fast: f64) {
    let mut rng = Rng::new(2024);
    let r = run_fast::<T, N>("generic", &generic_cases(17, 60), None, |rod| {
        default_s(rod, &mut rng, 4)
    });
    check("generic", &r, 16.0);
    let frac = r.fast as f64 / r.rods as f64;
    println!("generic fast fraction {frac:.3}");
    assert!(frac >= min_fast, "generic: only {frac:.3} of rods fast");
}
#[test]
fn generic_f64() {
    // measured 56/60 rods on the fast path (the rest n within ~1e-3 of 1)
    generic::<f64, 32>(0.9);
}
#[test]
fn generic_f32() {
    generic::<f32, 16>(0.9);
}

fn planar<T: Real, const N: usize>() {
    let mut rng = Rng::new(7);
    let r = run_fast::<T, N>("2D elastica", &planar_cases(), None, |rod| {
        default_s(rod, &mut rng, 6)
    });
    check("2D elastica", &r, 16.0);
    assert!(r.fast >= 10, "2D elastica: {} fast rods", r.fast);
}
#[test]
fn planar_f64() {
    planar::<f64, 32>();
}
#[test]
fn planar_f32() {
    planar::<f32, 16>();
}

fn near_singular_cases() -> Vec<Case> {
    let mut v = n1_cases();
    v.extend(m1_cases());
    v.extend(helix_cases());
    v.extend(circle_cases());
    v.extend(u3zero_cases());
    v
}

fn near_singular<T: Real, const N: usize>() {
    let mut rng = Rng::new(11);
    let r = run_fast::<T, N>("near-singular", &near_singular_cases(), None, |rod| {
        default_s(rod, &mut rng, 2)
    });
    check("near-singular", &r, 16.0);
    // the fast path covers the exact sets n = 1 and helices; m → 1 (within 1e-2) falls back,
    // straight rods and m = 1 always do
    let count = |w: Fallback| r.fallbacks.iter().filter(|f| f.3 == w).count();
    println!(
        "near-singular: fallbacks straight {} infinite period {} not converged {}",
        count(Fallback::Straight),
        count(Fallback::InfinitePeriod),
        count(Fallback::NotConverged)
    );
    assert!(count(Fallback::Straight) > 0 && count(Fallback::InfinitePeriod) > 0);
    assert!(count(Fallback::NotConverged) > 0 && r.fast > 20);
}
#[test]
fn near_singular_f64() {
    near_singular::<f64, 32>();
}
#[test]
fn near_singular_f32() {
    near_singular::<f32, 16>();
}

fn large<T: Real, const N: usize>() {
    let mut rng = Rng::new(9);
    let r = run_fast::<T, N>("s to 1e4 periods", &large_s_cases(), None, |rod| {
        large_s(rod, &mut rng)
    });
    check("s to 1e4 periods", &r, 16.0);
}
#[test]
fn large_s_f64() {
    large::<f64, 32>();
}
#[test]
fn large_s_f32() {
    large::<f32, 16>();
}

/// A scene at 1e-6 of the rod size (rendering): the same sets, errors in units of
/// 1e-6 · max(1, |s|, √u3); more rods near m = 1 and n = 1 take the fast path.
fn coarse<T: Real, const N: usize>() {
    let mut rng = Rng::new(12);
    let mut cases = generic_cases(17, 30);
    cases.extend(planar_cases());
    cases.extend(near_singular_cases().into_iter().step_by(3));
    let r = run_fast::<T, N>("all sets", &cases, Some(1e-6), |rod| {
        default_s(rod, &mut rng, 2)
    });
    assert!(r.max <= 1.0, "tol 1e-6: max {:.3} tol units", r.max);
    // the claim is sampled at N + 1 points per period: allow 1% of tol between them
    check("tol 1e-6", &r, 16.0 * T::EPS.to_f64() / 1e-6 + 0.01);
}
#[test]
fn coarse_f64() {
    coarse::<f64, 32>();
}
#[test]
fn coarse_f32() {
    coarse::<f32, 16>();
}

/// Batches equal single points bit for bit; non-finite input is an error; bad requests fall back.
#[test]
fn batches_and_errors() {
    for (l, t, a) in [
        (0.3, 0.7, 2.5),
        (0.75, -0.46875, -1.2499),
        (0.75, -0.75, -2.0),
    ] {
        let rod = Rod::<f64>::new(l, t, a).unwrap();
        let f = FastRod::<f64, 32>::new(&rod);
        let mut out = vec![[0.0; 3]; 100];
        f.positions_grid(-7.3, 0.37, &mut out).unwrap();
        let s: Vec<f64> = (0..100).map(|k| -7.3 + k as f64 * 0.37).collect();
        let mut out2 = vec![[0.0; 3]; 100];
        f.positions_into(&s, &mut out2).unwrap();
        // positions_into is the per-point path (bitwise); the grid of a fallback rod is
        // Rod::positions_grid, which steps by addition theorems: equal within the position
        // budget 32 eps·max(1, |s|, √u3), not bitwise
        let sq3 = rod.constants().u3.sqrt();
        for k in 0..100 {
            let p = f.position(s[k]).unwrap();
            assert_eq!(out2[k], p);
            let d = (0..3)
                .map(|i| (out[k][i] - p[i]).powi(2))
                .sum::<f64>()
                .sqrt();
            let tol = 32.0 * f64::EPSILON * s[k].abs().max(1.0).max(sq3);
            assert!(
                d <= tol,
                "({l}, {t}, {a}) k={k}: grid vs point {d:e} > {tol:e}"
            );
        }
        assert!(f.position(f64::NAN).is_err());
        assert!(f.positions_grid(0.0, f64::INFINITY, &mut out).is_err());
        assert!(f.positions_into(&s, &mut out2[..10]).is_err());
    }
    let rod = Rod::<f32>::new(0.3, 0.7, 2.5).unwrap();
    for tol in [0.0f32, -1.0, f32::NAN, f32::INFINITY] {
        let f = FastRod::<f32, 16>::with_tolerance(&rod, tol);
        assert_eq!(f.fallback(), Some(Fallback::BadRequest));
        assert!(FastRod::<f32, 16>::try_new(&rod, tol).is_err());
    }
    assert_eq!(
        FastRod::<f32, 0>::new(&rod).fallback(),
        Some(Fallback::BadRequest)
    );
}

/// Where the fast path stops (no MPFR): the largest m that still fits on the inflexional 2D
/// elastica (m = (2 + a)/4, n = 1 exactly), and the smallest distance ε of tP = aλ/2 + ε to the
/// n = 1 set that still fits at (λ, a) = (1, 1) (m ≈ 0.5). Printed, and asserted against the
/// figures quoted in the rustdoc of `FastRod`.
fn coverage<T: Real, const N: usize>(tol: Option<f64>) -> (f64, f64) {
    let fits = |l: f64, t: f64, a: f64| {
        let rod = Rod::<T>::new(T::c(l), T::c(t), T::c(a)).unwrap();
        match tol {
            None => FastRod::<T, N>::new(&rod).is_fast(),
            Some(x) => FastRod::<T, N>::with_tolerance(&rod, T::c(x)).is_fast(),
        }
    };
    // m: bisection on a ∈ [0.5, 2) for the planar rod (fits at a = 0.5)
    let (mut lo, mut hi) = (0.5, 2.0 - 1e-15);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if fits(0.0, 0.0, mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let m_max = (2.0 + lo) / 4.0;
    // n: not monotone (exactly n = 1 fits: ρ = √(u3−u2) cn, φ̃ ≡ 0); scan ε down to 1e-15
    let mut failing = Vec::new();
    for e in host_tests::rng::log_space(1e-1, 1e-15, 15) {
        if !fits(1.0, 0.5 + e, 1.0) {
            let rod = Rod::<f64>::new(1.0, 0.5 + e, 1.0).unwrap();
            failing.push((e, rod.constants().nc));
        }
    }
    assert!(fits(1.0, 0.5, 1.0), "exact n = 1 must fit");
    let (lo, hi) = match (failing.first(), failing.last()) {
        (Some(a), Some(b)) => (a.1, b.1),
        _ => (0.0, 0.0),
    };
    println!(
        "coverage {} N={N} tol={tol:?}: fits up to m = {m_max:.4} (1 − m = {:.2e}); at m ≈ 0.5 falls back for 1 − n in [{hi:.1e}, {lo:.1e}] ({} of 15 ε)",
        prec_name::<T>(),
        1.0 - m_max,
        failing.len()
    );
    (m_max, lo)
}
#[test]
fn coverage_limits() {
    let (m64, n64) = coverage::<f64, 32>(None);
    let (m32, n32) = coverage::<f32, 16>(None);
    let (m64c, n64c) = coverage::<f64, 32>(Some(1e-6));
    let (m32c, n32c) = coverage::<f32, 16>(Some(1e-6));
    // the figures in the FastRod rustdoc: m up to 0.94 (f64) / 0.98 (f32) at the default
    // tolerance; a fallback window in n near 1 that starts at 1 − n ≈ 1e-1 … 1e-2
    assert!(m64 > 0.94 && m32 > 0.98, "m limits {m64} {m32}");
    assert!(n64 > 1e-3 && n32 > 1e-3, "n windows start {n64} {n32}");
    assert!(m64c > m64 && m32c > 0.96 && n64c <= n64 && n32c <= n32);
}
