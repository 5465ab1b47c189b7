//! Issue 4: the kernel's positions r(s) against the MPFR reference rods, f64 and f32, on generic
//! rods, 2D elastica, circles, helices and s up to 1e4 periods. Budget: |Δr| ≤ 32 eps ·
//! max(1, |s|, √u3). The singular neighbourhoods are in `rod_singular.rs`.
//!
//! Run: `cargo test -p host-tests --test rod_position -- --nocapture --test-threads 2`
//! (prints `SET PREC: n= max= p99= mean=` and `ACCURACY|…` lines).

mod rod_common;

use elastica_real::Real;
use host_tests::rng::Rng;
use rod_common::*;

fn generic<T: Real>() {
    position_set::<T>(2024, "generic", "generic", &generic_cases(17, 120), 4);
}

fn planar<T: Real>() {
    position_set::<T>(7, "2D elastica", "2D elastica", &planar_cases(), 6);
}

fn circles_helices<T: Real>() {
    let mut rng = Rng::new(8);
    let r = run_positions::<T>("circle", &circle_cases(), |rod| default_s(rod, &mut rng, 6));
    assert_set("circle", &r);
    let hel: Vec<Case> = exact_helices()
        .into_iter()
        .map(|(l, t, a)| case("helix exact", l, t, a))
        .collect();
    let r = run_positions::<T>("helix exact", &hel, |rod| default_s(rod, &mut rng, 6));
    assert_set("helix exact", &r);
}

fn large<T: Real>() {
    let mut rng = Rng::new(9);
    let r = run_positions::<T>("s to 1e4 periods", &large_s_cases(), |rod| {
        large_s(rod, &mut rng)
    });
    assert_set("s to 1e4 periods", &r);
}

/// Long sweep (about 5 minutes on 2 cores; measured max 7.8 eps f64 / 5.8 f32 generic, 8.3 / 7.4 n = 1):
/// `cargo test -p host-tests --test rod_position -- --ignored --nocapture --test-threads 2`
fn sweep<T: Real>() {
    let mut rng = Rng::new(77);
    let r = run_positions::<T>("generic sweep", &generic_cases(1234, 1500), |rod| {
        default_s(rod, &mut rng, 6)
    });
    assert_set("generic sweep", &r);
    let mut cases = Vec::new();
    let mut g = Rng::new(78);
    for _ in 0..20 {
        // n = 1 at random dyadic (λ, a), |a| < 2, 40 distances down to 1e-16.
        let l = (g.uniform(-3.0, 3.0) * 64.0).round() / 64.0;
        let a = (g.uniform(-1.99, 1.99) * 64.0).round() / 64.0;
        let t0 = a * l / 2.0;
        cases.push(case("n=1 sweep", l, t0, a));
        for e in host_tests::rng::log_space(1e-2, 1e-16, 40) {
            cases.push(case("n=1 sweep", l, t0 + e, a));
            cases.push(case("n=1 sweep", l, t0 - e, a));
        }
    }
    let r = run_positions::<T>("n=1 sweep", &cases, |rod| default_s(rod, &mut rng, 2));
    assert_set("n=1 sweep", &r);
}

host_tests::both_precisions!(
    generic,
    planar,
    circles_helices,
    large,
    #[ignore = "long sweep; see the doc comment for the command"]
    sweep
);
