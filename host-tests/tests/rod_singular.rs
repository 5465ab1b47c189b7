//! Issue 4: the kernel's positions at distances ε = 1e-2 … 1e-15 from each singular set, on both
//! sides, and exactly on it, f64 and f32, against the MPFR reference rods. Budget: |Δr| ≤ 32 eps ·
//! max(1, |s|, √u3). Sets: n = 1 (u2 = 0, axis crossing: tP → aλ/2, |a| < 2), m = 1 (homoclinic
//! λ = tP, a → 2), u3 = 0 (straight rods a = ±2, tP = aλ/2), u2 = u3 (helices, a → a_Min from
//! above; below a_Min the kernel must reject the input).
//!
//! Run: `cargo test -p host-tests --test rod_singular -- --nocapture --test-threads 2`
#![allow(clippy::needless_range_loop)]

mod rod_common;

use elastica_real::Real;
use host_tests::mp_rod::{a_min, RefRod, RP};
use host_tests::rng::Rng;
use host_tests::stats::Stats;
use rod_common::*;
use rug::Float;

fn n1<T: Real>() {
    position_set::<T>(101, "n=1 (axis crossing)", "n=1", &n1_cases(), 3);
}

fn m1<T: Real>() {
    position_set::<T>(102, "m=1 (homoclinic)", "m=1", &m1_cases(), 3);
}

fn u3zero<T: Real>() {
    position_set::<T>(103, "u3=0 (straight rod)", "u3=0", &u3zero_cases(), 3);
}

fn helix<T: Real>() {
    position_set::<T>(104, "u2=u3 (helix)", "u2=u3", &helix_cases(), 3);
}

/// Below a_Min (by more than the rounding band) the kernel rejects the parameters.
fn below_a_min<T: Real>() {
    let mut rng = Rng::new(105);
    let mut checked = 0;
    let mut bad = Vec::new();
    for i in 0..200 {
        let (l, t) = match i % 4 {
            0 => (rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)),
            1 => {
                let l = rng.uniform(-2.0, 2.0);
                (l, l) // tP = λ ∈ [−2, 2]: a_Min = a2
            }
            2 => {
                let l = rng.uniform(-3.0, 3.0);
                (l, -l) // tP = −λ: a_Min = −2
            }
            _ => (rng.uniform(-10.0, 10.0), rng.uniform(-10.0, 10.0)),
        };
        let (l, t) = (rt::<T>(l), rt::<T>(t));
        let am = a_min(l, t).to_f64();
        for e in eps_list() {
            let a = rt::<T>(am - e * (1.0 + am.abs()));
            if e < 1e3 * T::EPS.to_f64() {
                continue; // inside the band where the input cannot decide
            }
            if host_tests::mp_rod::RefRod::new(l, t, a).is_ok() {
                continue; // e.g. tP = λ: a ∈ [a2, a3] is allowed
            }
            checked += 1;
            if kernel::KRod::<T>::new(T::c(l), T::c(t), T::c(a)).is_ok() {
                bad.push((l, t, a));
            }
        }
    }
    println!(
        "below a_Min {}: {checked} rejected inputs checked, {} accepted by the kernel",
        prec_name::<T>(),
        bad.len()
    );
    for b in bad.iter().take(10) {
        println!(
            "  ACCEPTED OUT OF DOMAIN: λ={:e} tP={:e} a={:e}",
            b.0, b.1, b.2
        );
    }
    assert!(checked > 100);
    assert!(bad.is_empty());
}

/// Fuzz findings (issue 7, fuzz/regressions/rod) of `Rod::from_roots` near m = 1 and n = 1 at
/// once (ERRATA C1, C4), against the MPFR reference built from the same exact roots
/// (`RefRod::from_roots`: branches from the quartic of eq. 2.28 in MPFR, trajectory by
/// quadrature). Before the fix, f32 rounded q = 2tP − λa to 0 (or took its sign from rounded
/// (λ, tP, a)) and dropped the φ turn C·Π of about ±1.05 rad per period; f64 was right there.
/// Budget: 32 eps · max(1, |s|, √u3), both precisions; the kernel's branch must be the
/// reference's (same index, same λ).
fn from_roots_near_m1_n1<T: Real>() -> Stats {
    let cases: [([f32; 3], usize); 6] = [
        ([-8.881848e-16, 2.664529e-15, 1.9949907], 1), // crash-005f63e0, s = 40
        ([-1.5604079e-15, 5.5450195e-15, 1.9922363], 0), // twin order (a > 0)
        ([-1.7347235e-18, 4.038968e-28, 1.9999847], 3), // −u1·n_c underflowed in f32
        ([-1.0842022e-19, 6.0584518e-28, 0.33648437], 0),
        ([-1.2136949e-12, 6.0529446e-13, 1.9999999], 1),
        ([-1.3599731e-7, 1.19207506e-7, 1.9999701], 1), // n → 1 side
    ];
    let mut errs = Vec::new();
    let mut worst = (0.0, String::new());
    for ([u1, u2, u3], br) in cases {
        let (u1, u2, u3) = (f64::from(u1), f64::from(u2), f64::from(u3));
        let rr = RefRod::from_roots(u1, u2, u3, br).expect("reference branch");
        let kr = elastica::Rod::<T>::from_roots(T::c(u1), T::c(u2), T::c(u3), br)
            .expect("kernel accepts the roots");
        let (kl, _, _) = kr.params();
        let dl = (Float::with_val(RP, kl.to_f64()) - &rr.lambda)
            .abs()
            .to_f64();
        assert!(
            dl <= 64.0 * T::EPS.to_f64() * rr.lambda.to_f64().abs().max(1.0),
            "branch {br} of {u1:e} {u2:e} {u3:e}: kernel λ = {kl:?}, reference {}",
            rr.lambda.to_f64()
        );
        let sp = rr.s_per.as_ref().map(|x| x.to_f64()).unwrap_or(50.0);
        let mut ss: Vec<f64> = vec![40.0, -40.0, 0.3 * sp, 0.5 * sp - 1.0, 0.5 * sp + 1.0];
        ss.extend([3.0 * sp + 7.0, -7.0 * sp - 2.5, 255.0, 1000.0]);
        let ss: Vec<f64> = ss.into_iter().map(|s| T::c(s).to_f64()).collect();
        let sf: Vec<Float> = ss.iter().map(|&s| Float::with_val(RP, s)).collect();
        let refs = rr.eval_many(&sf);
        let scale_u = rr.u3().to_f64().sqrt();
        for (s, p) in ss.iter().zip(refs.iter()) {
            let k = kr.position(T::c(*s)).expect("position");
            let mut d2 = Float::with_val(RP, 0);
            for i in 0..3 {
                let d = Float::with_val(RP, k[i].to_f64()) - &p.r[i];
                d2 += Float::with_val(RP, d.square_ref());
            }
            let e = d2.sqrt().to_f64() / (T::EPS.to_f64() * 1f64.max(s.abs()).max(scale_u));
            if e > worst.0 {
                worst = (
                    e,
                    format!("roots ({u1:e}, {u2:e}, {u3:e}) branch {br} s = {s}"),
                );
            }
            errs.push(e);
        }
    }
    let st = Stats::of(&errs);
    println!(
        "from_roots near m = n = 1 {}: {} points, max/p99/mean = {:.2}/{:.2}/{:.2} eps·scale; worst at {}",
        prec_name::<T>(),
        errs.len(),
        st.max,
        st.p99,
        st.mean,
        worst.1
    );
    assert!(
        st.max <= BUDGET,
        "over budget: {:.2} at {}",
        st.max,
        worst.1
    );
    st
}

/// Fuzz findings (issue 7) that the kernel accepted with garbage roots and must reject, as the
/// reference does: a near-triple negative root of f (λ = tP = −2.90934, a = 1 < a_Min = 2),
/// and f32 a values on or above f32's own a_Min at tP ≈ −λ but below the true a_Min (the
/// reference and f64 reject them; the kernel's helix clamp now also requires the clamped
/// helix to be consistent, f(c)/(8c) ≤ 32 eps). f32 inputs, both precisions.
#[test]
fn fuzz_out_of_domain_rejected() {
    for (l, t, a) in [
        (-2.90934f32, -2.90934f32, 1.0f32),
        (-3.9999995, 4.0000014, -2.000001),
        (-3.9999974, 3.9999983, -2.0000005),
        (-4.0, 4.000004, -2.0000017), // 140 ulps below a_Min; f32's a_Min was −2.000002
    ] {
        let (l64, t64, a64) = (f64::from(l), f64::from(t), f64::from(a));
        assert!(
            RefRod::new(l64, t64, a64).is_err(),
            "reference accepts {l} {t} {a}"
        );
        assert!(
            elastica::Rod::new(l64, t64, a64).is_err(),
            "f64 kernel accepts {l} {t} {a}"
        );
        assert!(
            elastica::Rod::new(l, t, a).is_err(),
            "f32 kernel accepts {l} {t} {a}"
        );
    }
}

host_tests::both_precisions!(n1, m1, u3zero, helix, below_a_min, from_roots_near_m1_n1);
