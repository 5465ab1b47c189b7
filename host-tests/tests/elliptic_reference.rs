//! Cross-checks of the elliptic-integral references of `host_tests::mp_elliptic`: every reference
//! is compared against a second, independent method (or an exact identity) at 320 bits, so the
//! precision tests can trust them to far beyond 1e-20 relative.
//!
//! Run: `cargo test -p host-tests --test elliptic_reference -- --nocapture`
#![allow(clippy::indexing_slicing)]
// Points just off π/2 are written out on purpose.
#![allow(clippy::approx_constant)]

use host_tests::mp_elliptic::{self as mp, fl, theta};
use host_tests::PREC;
use rug::float::Constant;
use rug::Float;
use std::time::Instant;

fn rel(a: &Float, b: &Float) -> f64 {
    let d = Float::with_val(PREC, a - b).abs();
    if b.is_zero() {
        return d.to_f64();
    }
    (d / Float::with_val(PREC, &*b.as_abs())).to_f64()
}

/// Largest relative disagreement allowed between two methods (both should be ~1e-43).
const TOL: f64 = 1e-38;

fn check(what: &str, a: &Float, b: &Float, tol: f64) -> f64 {
    let r = rel(a, b);
    assert!(
        r < tol,
        "{what}: rel diff {r:e} (a = {a:.30e}, b = {b:.30e})"
    );
    r
}

const WIDE: [f64; 9] = [0.0, 1e-300, 3.7e-150, 1e-20, 0.37, 1.0, 42.0, 1e150, 1e300];

#[test]
fn trapezoid_step_halving() {
    // The rule at h and h/2 agree to ~1e-43: the h = 0.2 value is converged.
    let mut worst = 0.0f64;
    let pts: [[f64; 4]; 10] = [
        [1e-300, 1.0, 1e300, 1.0],
        [0.0, 2.0, 3.0, 0.5],
        [1.0, 1.0, 1.0, 1e-290],
        [1e-10, 1e-5, 7.0, 1e5],
        [0.3, 0.3, 0.3000001, 0.3],
        [3.0, 1e-300, 1e-300, 2.0],
        [1e100, 2e100, 3e100, -5e99],
        [0.0, 1.0, 2.0, -1.5],
        [1e-300, 1.0, 1e300, -1.0],
        [2.0, 3.0, 4.0, -1e-200],
    ];
    for [x, y, z, p] in pts {
        let (x, y, z, p) = (fl(x), fl(y), fl(z), fl(p));
        let h = mp::LOG_TRAP_H;
        if !(x.is_zero() && y.is_zero()) {
            let a = mp::log_trap(&[&x, &y, &z], &[], h);
            let b = mp::log_trap_opt(&[&x, &y, &z], &[], h / 2.0, false);
            worst = worst.max(check("rf halving", &a, &b, 1e-40));
            let a = mp::log_trap(&[&x, &y, &z], &[&z], h);
            let b = mp::log_trap_opt(&[&x, &y, &z], &[&z], h / 2.0, false);
            worst = worst.max(check("rd halving", &a, &b, 1e-40));
        }
        let a = mp::log_trap(&[&x, &y, &z], &[&p], h);
        let b = mp::log_trap_opt(&[&x, &y, &z], &[&p], h / 2.0, false);
        worst = worst.max(check("rj halving", &a, &b, 1e-40));
    }
    eprintln!("trapezoid (h, tails extrapolated) vs (h/2, tails summed): worst rel diff {worst:e}");
}

#[test]
fn rc_closed_form_vs_quadrature() {
    let mut worst = 0.0f64;
    for &x in &WIDE {
        for &y in &WIDE {
            for y in [y, -y] {
                if y == 0.0 {
                    continue;
                }
                let a = mp::rc(x, y);
                let b = mp::rc_quad_mp(&fl(x), &fl(y));
                if y < 0.0 {
                    // A principal value can be tiny against its integrand (R_C(0, −y) = 0):
                    // the quadrature's absolute error is ~1e-43 of R_C(x, |y|).
                    let scale = mp::rc(x, -y);
                    let d = (Float::with_val(PREC, &a - &b).abs() / &scale).to_f64();
                    assert!(d < TOL, "rc({x:e},{y:e}): {a:.25e} vs {b:.25e}");
                    worst = worst.max(d);
                    continue;
                }
                worst = worst.max(check(&format!("rc({x:e},{y:e})"), &b, &a, TOL));
            }
        }
    }
    // Near-equal arguments (the closed form's cancellation-prone branch).
    for d in [1e-1, 1e-8, 1e-16, -1e-16, -1e-8] {
        let a = mp::rc(1.0 + d, 1.0);
        let b = mp::rc_quad_mp(&fl(1.0 + d), &fl(1.0));
        worst = worst.max(check("rc near-equal", &b, &a, TOL));
    }
    eprintln!("R_C closed form vs quadrature: worst rel diff {worst:e}");
}

#[test]
fn rj_principal_value_two_methods() {
    let mut worst = 0.0f64;
    let xyz: [[f64; 3]; 7] = [
        [0.5, 1.0, 2.0],
        [0.0, 1.0, 2.0],
        [1e-300, 1.0, 1e300],
        [1.0, 1.0, 1.0],
        [1e-20, 3.0, 3.0],
        [2.0, 1e10, 1e20],
        [0.25, 0.5, 0.75],
    ];
    for [x, y, z] in xyz {
        for p in [
            -1e-290, -1e-30, -0.1, -0.5, -1.0, -2.0, -3.7, -1e5, -1e40, -1e300,
        ] {
            let (xf, yf, zf, pf) = (fl(x), fl(y), fl(z), fl(p));
            let a = mp::rj_mp(&xf, &yf, &zf, &pf);
            let b = mp::rj_pv_transform_mp(&xf, &yf, &zf, &pf);
            // The principal value can be small against its pieces: measure against the scale of
            // the non-singular neighbour R_J(x, y, z, |p|) as well.
            let scale = mp::rj_mp(&xf, &yf, &zf, &Float::with_val(PREC, -&pf));
            let d =
                rel(&a, &b).min((Float::with_val(PREC, &a - &b).abs() / scale.clone()).to_f64());
            assert!(
                d < TOL,
                "R_J PV ({x:e},{y:e},{z:e},{p:e}): {a:.25e} vs {b:.25e}"
            );
            worst = worst.max(d);
        }
    }
    eprintln!("R_J principal value, symmetric nodes vs DLMF 19.20.14: worst {worst:e}");
}

#[test]
fn complete_agm_vs_quadrature() {
    let mut worst = 0.0f64;
    for mc in [
        5e-324, 1e-300, 1e-100, 1e-32, 1e-16, 2.2e-16, 1e-8, 1e-3, 0.1, 0.5, 0.99, 1.0, 1.5, 2.0,
        11.0, 1e10, 1e100, 1e300,
    ] {
        let mcf = fl(mc);
        for (name, quad, agm) in [
            ("K", mp::k_quad_mp(&mcf), mp::k_agm_mp(&mcf)),
            ("E", mp::e_quad_mp(&mcf), mp::e_agm_mp(&mcf)),
        ] {
            worst = worst.max(check(&format!("{name} mc={mc:e}"), &quad, &agm, TOL));
        }
    }
    // Legendre's relation E K' + E' K − K K' = π/2 (DLMF 19.7.1), m and m' = 1 − m.
    let half_pi = Float::with_val(PREC, Constant::Pi) / 2u32;
    for m in [1e-300, 1e-10, 0.1, 0.3, 0.5, 0.77, 0.999999] {
        let (mf, mcf) = (fl(m), Float::with_val(PREC, 1 - fl(m)));
        let (k, e) = (mp::k_agm_mp(&mcf), mp::e_agm_mp(&mcf));
        let (kp, ep) = (mp::k_agm_mp(&mf), mp::e_agm_mp(&mf));
        let lhs = Float::with_val(PREC, &e * &kp) + Float::with_val(PREC, &ep * &k)
            - Float::with_val(PREC, &k * &kp);
        worst = worst.max(check("Legendre relation", &lhs, &half_pi, 1e-80));
    }
    eprintln!("K, E: AGM vs quadrature, Legendre relation: worst rel diff {worst:e}");
}

#[test]
fn complete_pi_identities_and_definition() {
    let rule = theta::Rule::new(7);
    let mut worst = 0.0f64;
    // Definition (θ quadrature) for n < 1.
    for (n, m) in [
        (0.5, 0.3),
        (-3.0, 0.9),
        (0.9, -2.0),
        (0.99, 0.5),
        (-0.5, 0.0),
    ] {
        let hp = std::f64::consts::FRAC_PI_2;
        // θ-quadrature at φ = π/2 exactly: integrate over [0, π/2] at 320 bits.
        let zero = fl(0.0);
        let top = Float::with_val(PREC, Constant::Pi) / 2u32;
        let (nf, mf) = (fl(n), fl(m));
        let def = rule.integrate(&zero, &top, &mut |th: &Float| {
            let s2 = Float::with_val(PREC, th.sin_ref()).square();
            let a = Float::with_val(PREC, 1u32 - Float::with_val(PREC, &nf * &s2));
            let b = Float::with_val(PREC, 1u32 - Float::with_val(PREC, &mf * &s2)).sqrt();
            (a * b).recip()
        });
        let _ = hp;
        worst = worst.max(check(
            &format!("Pi({n},{m})"),
            &mp::ellip_pi(n, m),
            &def,
            1e-35,
        ));
    }
    // Diagonal: Π(m|m) = E(m)/m_c (DLMF 19.6.1).
    for m in [-5.0, -0.5, 0.1, 0.5, 0.9, 1.0 - 1e-10] {
        let r = mp::ellip_e(m) / (1 - fl(m));
        worst = worst.max(check(
            &format!("Pi(m|m) m={m}"),
            &mp::ellip_pi(m, m),
            &r,
            TOL,
        ));
    }
    // Principal value: Π(n|m) = K(m) − Π(m/n|m) for n > 1 (DLMF 19.6.5).
    for (n, m) in [
        (2.0, 0.5),
        (1.0 + 1e-10, 0.3),
        (10.0, 0.99),
        (1e6, 0.1),
        (3.0, -1.0),
    ] {
        let r = mp::ellip_k(m) - mp::pi_complete_mp(&(1 - fl(m) / fl(n)), &(1 - fl(m)));
        let v = mp::ellip_pi(n, m);
        let d = (Float::with_val(PREC, &v - &r).abs() / mp::ellip_k(m)).to_f64();
        assert!(d < TOL, "PV Pi({n},{m}) {v:.25e} vs {r:.25e}");
        worst = worst.max(d);
    }
    eprintln!("complete Pi: definition, diagonal, 19.6.5: worst {worst:e}");
}

/// F(φ|m), E(φ|m) and Π(n;φ|m) for each n of `ns`: the MPFR references against the θ-rule
/// quadrature `rule` of their definitions, within 1e-35 relative; the worst difference.
fn f_e_pi(rule: &theta::Rule, phi: f64, m: f64, ns: &[f64]) -> f64 {
    let mut worst = check(
        &format!("F({phi},{m})"),
        &mp::ellip_f(phi, m),
        &theta::f(rule, phi, m),
        1e-35,
    );
    worst = worst.max(check(
        &format!("E({phi},{m})"),
        &mp::ellip_einc(phi, m),
        &theta::einc(rule, phi, m),
        1e-35,
    ));
    for &n in ns {
        worst = worst.max(check(
            &format!("Pi({n};{phi},{m})"),
            &mp::ellip_piinc(n, phi, m),
            &theta::piinc(rule, n, phi, m),
            1e-35,
        ));
    }
    worst
}

#[test]
fn legendre_incomplete_vs_definition() {
    let rule = theta::Rule::new(7);
    let mut worst = 0.0f64;
    let pts: [(f64, f64); 10] = [
        (0.3, 0.5),
        (1.2, 0.99),
        (-0.7, -3.0),
        (1.5, 1.0 - 1e-6),
        (4.0, 0.7),
        (-9.5, 0.2),
        (20.0, -10.0),
        (std::f64::consts::PI, 0.6),
        (1.5707963267948966, 0.9999),
        (2.0e-9, 0.5),
    ];
    for (phi, m) in pts {
        worst = worst.max(f_e_pi(&rule, phi, m, &[-2.0, 0.4, 0.95, m]));
    }
    // Principal values (n sin²φ > 1; poles in several periods) and n > 1 below the pole.
    for (n, phi, m) in [
        (2.0, 4.0, 0.5),
        (1.3, -7.7, -0.4),
        (5.0, 3.0, 0.999),
        (2.0, 1.2, 0.5),
        (1.5, -1.5, 0.9),
        (30.0, 0.5, -1.0),
        (1.0 + 1e-6, 1.57, 0.3),
        (4.0, 0.4, 0.8),
        (1.2, 0.8, 0.99),
    ] {
        let a = mp::ellip_piinc(n, phi, m);
        let b = theta::piinc(&rule, n, phi, m);
        let scale = mp::ellip_f(phi, m);
        let d = (Float::with_val(PREC, &a - &b).abs() / scale.abs()).to_f64();
        assert!(d < 1e-35, "PV Pi({n};{phi},{m}): {a:.25e} vs {b:.25e}");
        worst = worst.max(d);
    }
    // Hard corners: m → 1 with φ → π/2 (the integrand's peak of width √m_c sits at the end).
    let rule8 = theta::Rule::new(8);
    for (phi, m) in [
        (1.5707963267, 1.0 - 1e-12),
        (1.5707963267948966, 1.0 - 1e-16),
        (1.0, 1.0),
        (-1.5, 1.0 - 1e-8),
    ] {
        worst = worst.max(f_e_pi(&rule8, phi, m, &[0.99]));
    }
    // The diagonal n = m: Π(m;φ|m) = (E(φ|m) − m s c/Δ)/m_c (DLMF 19.6.13, k'² = m_c).
    for (phi, m) in [
        (0.7, 0.5),
        (1.5, 0.999),
        (-1.2, -3.0),
        (1.5707963, 1.0 - 1e-9),
    ] {
        let (pf, mf) = (fl(phi), fl(m));
        let s = Float::with_val(PREC, pf.sin_ref());
        let c = Float::with_val(PREC, pf.cos_ref());
        let s2 = Float::with_val(PREC, s.square_ref());
        let d = Float::with_val(PREC, 1u32 - Float::with_val(PREC, &mf * &s2)).sqrt();
        let msc = Float::with_val(PREC, &mf * &s) * &c / &d;
        let r = (mp::ellip_einc(phi, m) - msc) / (1 - fl(m));
        worst = worst.max(check(
            &format!("Pi(m;{phi}|m)"),
            &mp::ellip_piinc(m, phi, m),
            &r,
            1e-35,
        ));
    }
    eprintln!("F, E(phi), Pi(phi): Carlson quadrature vs theta definition: worst {worst:e}");
}

#[test]
fn reference_timing() {
    // Cost per reference (release test profile), to size the point sets.
    let t = Instant::now();
    let mut n = 0;
    for &x in &WIDE[1..] {
        for &z in &WIDE[1..] {
            let _ = mp::rf(x, 1.0, z);
            n += 1;
        }
    }
    let rf_ms = t.elapsed().as_secs_f64() * 1e3 / n as f64;
    let t = Instant::now();
    for i in 0..20 {
        let _ = mp::ellip_piinc(0.3, 0.1 + i as f64 * 7.0, 0.9);
    }
    let pi_ms = t.elapsed().as_secs_f64() * 1e3 / 20.0;
    let t = Instant::now();
    for i in 0..50 {
        let _ = mp::ellip_e(0.01 * i as f64);
    }
    let e_ms = t.elapsed().as_secs_f64() * 1e3 / 50.0;
    eprintln!(
        "reference cost: R_F wide {rf_ms:.2} ms, Pi(n;phi|m) {pi_ms:.2} ms, E(m) AGM {e_ms:.3} ms"
    );
}
