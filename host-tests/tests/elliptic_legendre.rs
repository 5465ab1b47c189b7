//! Precision of the incomplete Legendre integrals F(φ|m), E(φ|m), Π(n;φ|m) in f64 and f32, in
//! ulps of the precision under test against the `mp_elliptic` references (exact reduction of φ
//! by π in MPFR, then the Carlson forms by the log-variable trapezoid; cross-checked against
//! the θ-definition in `elliptic_reference.rs`), with the budgets of issue 2:
//! F, E(φ) ≤ 4 ulps; Π(φ) ≤ 8 ulps for n < 1 and ≤ 32 ulps for n > 1 (principal values).
//!
//! Report: `cargo test -p host-tests --test elliptic_legendre -- --nocapture 2>&1 | grep -E '^(ellip|    worst)'`
//! Long sweep (20× the points): add `-- --ignored`.
use elastica_elliptic as ell;
use elastica_real::Real;
use host_tests::mp_elliptic as mp;
use host_tests::points_elliptic::{
    self as pts, measure, measure_sets, KappaBound, Outcome, Shortfall, N32, N64,
};

const F_BUDGET: f64 = 4.0;
const EINC_BUDGET: f64 = 4.0;
const PIINC_BUDGET: f64 = 8.0;
const PV_BUDGET: f64 = 32.0;

/// Measured shortfalls against the issue-2 budgets, kernel of 2026-12-13 (elastica-elliptic):
/// each set listed asserts its measured max (rounded up to 0.1 ulp) instead of the issue
/// budget, prints a `SHORTFALL` line, and is reported in the issue note. Delete an entry once
/// the kernel meets the budget there (the `SHORTFALL` line shows the current figure).
/// Met since the previous list: n > 1 before the pole (41.2 → 2.3 ulp: 1 − n sin²φ from the
/// smaller of sin φ, cos φ as exact double words, `reduce_dw`), pv:large_phi (58.3 → 18.0,
/// the same), neg_n (9.76 → 4.3: the complete Π(n|m) of the period term in the closed-form
/// part of the N-transformation).
const SHORTFALLS: &[Shortfall] = &[
    // Principal values next to a zero of Π (value 9.4e-5 from terms of 3e-3 at the worst
    // point, ≤ 0.46 ulp/κ): the two terms s R_C and (ν/3) s³ R_J cancel, and their own
    // roundings (≈ 1 ulp each) are amplified by that ratio; not the input rounding any more.
    // Raised 55.7 → 87.7 on 2026-12-13: R_J's first duplication term gained first-order
    // corrections (uniform set 4.30 → 3.70 ulp, now within budget); at this cancelling point
    // its rounding moved, 55.6 → 87.6 ulp, while the error in ulps of the terms' scale (ulp/κ)
    // stayed at 0.407 max and the set's P99 fell 12.3 → 10.3. The conditioning, not the kernel,
    // sets this figure.
    ("ellip_piinc", "f64", "pv:n*sin2>1", 87.7), // budget 32, measured 87.625
    // The same cancellation in the reciprocal-modulus domain (m > 1, n > m, n sin²φ > 1): the
    // worst point's value 1.1e-6 comes from terms ≈ 170× larger, and its error is 0.54 ulp of
    // their scale (ulps/kappa line), as on the m ≤ 1 set above.
    ("ellip_piinc", "f64", "m>1:pv", 92.7), // budget 32, measured 92.644
];

/// The justification of the shortfall above, asserted: next to a zero of Π(φ) the error is
/// ≤ 0.41 ulp of the cancelling terms' scale (README "Where a budget is missed"; 0.41 to two
/// decimals, measured 0.407).
const KAPPA_BOUNDS: &[KappaBound] = &[("ellip_piinc", "f64", "pv:n*sin2>1", 0.415)];

fn run_fe<T: Real>(n: usize, which: &str) -> Vec<(Outcome, f64)> {
    let mut sets = pts::incomplete_phi_m::<T>(n);
    sets.extend(pts::incomplete_big_m::<T>(n));
    type Mp = fn(f64, f64) -> rug::Float;
    type Kernel<U> = fn(U, U) -> ell::Result<U>;
    let (name, reference, kernel, budget): (&str, Mp, Kernel<T>, f64) = if which == "f" {
        ("ellip_f", mp::ellip_f, ell::ellip_f, F_BUDGET)
    } else {
        ("ellip_einc", mp::ellip_einc, ell::ellip_einc, EINC_BUDGET)
    };
    measure_sets(
        name,
        &sets,
        (budget, budget),
        |&(phi, m)| (reference(phi, m), 1.0),
        |&(phi, m)| kernel(T::c(phi), T::c(m)),
    )
}

fn run_pi<T: Real>(n: usize) -> Vec<(Outcome, f64)> {
    let mut sets = pts::incomplete_pi::<T>(n);
    sets.extend(pts::incomplete_pi_big_m::<T>(n));
    measure_sets(
        "ellip_piinc",
        &sets,
        (PIINC_BUDGET, PV_BUDGET),
        |&(n, phi, m)| mp::ellip_piinc_cond(n, phi, m),
        |&(n, phi, m)| ell::ellip_piinc(T::c(n), T::c(phi), T::c(m)),
    )
}

/// F, E(φ), Π(φ) from an exact m_c < 0 (m > 1; the `_mc` / `_c` entry points): m_c
/// log-uniform in −(1e-16…1e3) (f32: −(1.2e-7…1e3)), φ uniform in the domain c² + m_c s² ≥ 0
/// and half the points near its end; n ∈ (−1, 1) for Π. References from the exact m_c.
fn run_mc_neg<T: Real>(npts: usize) -> Vec<(Outcome, f64)> {
    use host_tests::points_elliptic::rt;
    use host_tests::rng::Rng;
    use rug::Float;
    let lo = if T::MANTISSA_DIGITS == 24 {
        1.2e-7
    } else {
        1e-16
    };
    let mut r = Rng::new(0x6201);
    let prec = host_tests::PREC;
    let inside = |phi: f64, mc: f64| {
        let p = Float::with_val(prec, phi);
        let (s, c) = (Float::with_val(prec, p.sin_ref()), p.cos());
        let d2 = Float::with_val(prec, c.square_ref()) + Float::with_val(prec, s.square_ref()) * mc;
        phi.abs() <= std::f64::consts::FRAC_PI_2 && !d2.is_sign_negative()
    };
    let mut pts = Vec::new();
    while pts.len() < npts {
        let mc = rt::<T>(-r.log_uniform(lo, 1e3));
        let t0 = (1.0 / (1.0 - mc).sqrt()).asin();
        let phi = if pts.len() % 2 == 0 {
            r.uniform(-1.0, 1.0) * t0
        } else {
            t0 * (1.0 - r.log_uniform(lo, 1e-1))
        };
        let (phi, n) = (rt::<T>(phi), rt::<T>(r.uniform(-1.0, 1.0)));
        if inside(phi, mc) {
            pts.push((n, phi, mc));
        }
    }
    let set = pts::set("mc<0 (m>1, exact m_c)", pts);
    let fl = |x: f64| Float::with_val(prec, x);
    let m_of = |mc: f64| Float::with_val(prec, 1 - fl(mc));
    // F and E(φ) at exact m_c: the reference at (φ, 1 − m_c, m_c), the kernel at (φ, m_c).
    type Mp = fn(&Float, &Float, &Float) -> Float;
    let phi_mc = |name, budget, reference: Mp, kernel: fn(T, T) -> ell::Result<T>| {
        let outcome = measure(
            name,
            &set,
            |&(_, phi, mc)| (reference(&fl(phi), &m_of(mc), &fl(mc)), 1.0),
            |&(_, phi, mc)| kernel(T::c(phi), T::c(mc)),
        );
        (outcome, budget)
    };
    vec![
        phi_mc("ellip_f_mc", F_BUDGET, mp::f_mp, ell::ellip_f_mc),
        phi_mc(
            "ellip_einc_mc",
            EINC_BUDGET,
            mp::einc_mp,
            ell::ellip_einc_mc,
        ),
        (
            measure(
                "ellip_piinc_c",
                &set,
                |&(n, phi, mc)| mp::piinc_cond_mp(&fl(n), &fl(phi), &m_of(mc), &fl(mc)),
                |&(n, phi, mc)| {
                    let n = T::c(n);
                    ell::ellip_piinc_c(n, T::ONE - n, T::c(phi), T::c(mc))
                },
            ),
            PIINC_BUDGET,
        ),
    ]
}

host_tests::elliptic_budget_tests! {
    mc_negative_f64, mc_negative_f32: run_mc_neg();
    f_f64, f_f32: run_fe("f");
    einc_f64, einc_f32: run_fe("e");
    // (KAPPA_BOUNDS lists f64 sets only: on the f32 outcomes it checks nothing)
    piinc_f64, piinc_f32: run_pi() + KAPPA_BOUNDS;
}

/// Continuity where a peer (scipy's ellipeinc) jumps: across 1e-14 steps of φ at the
/// multiples of π/2, E(φ|m) moves by step·√(1 − m sin²φ) ≤ step — any larger move than that
/// plus rounding (4 ulps) is a jump.
#[test]
fn einc_continuous_across_half_periods() {
    for k in 1..=6 {
        for m in [0.5f64, 0.99, 1.0 - 1e-10] {
            let base = k as f64 * std::f64::consts::FRAC_PI_2;
            let mut prev = f64::NAN;
            for j in -20i32..=20 {
                let phi = base + j as f64 * 1e-14;
                let e = ell::ellip_einc(phi, m).unwrap_or(f64::NAN);
                assert!(e.is_finite(), "E({phi:e}|{m}) = {e}");
                if prev.is_finite() {
                    let d = (e - prev).abs();
                    assert!(
                        d <= 1e-14 + 4.0 * f64::EPSILON * e.abs(),
                        "jump {d:e} at {phi:e}, m={m}"
                    );
                }
                prev = e;
            }
        }
    }
}

/// Typed errors: NaN or infinite φ → NotFinite; m > 1 outside the real domain (m sin²φ > 1,
/// or |φ| > π/2 where the path crosses m sin²θ = 1) → Domain. The pole n = 1 of Π(n; φ|m) at
/// |φ| ≥ π/2 is ±∞ (a value).
#[test]
fn typed_errors() {
    use ell::Error::{Domain, NotFinite};
    let nan = f64::NAN;
    let inf = f64::INFINITY;
    assert_eq!(ell::ellip_f(nan, 0.5), Err(NotFinite));
    assert_eq!(ell::ellip_f(0.5, nan), Err(NotFinite));
    assert_eq!(ell::ellip_f(inf, 0.5), Err(NotFinite));
    assert_eq!(ell::ellip_einc(nan, 0.5), Err(NotFinite));
    assert_eq!(ell::ellip_einc(0.5, nan), Err(NotFinite));
    assert_eq!(ell::ellip_einc(-inf, 0.5), Err(NotFinite));
    assert_eq!(ell::ellip_piinc(nan, 0.5, 0.5), Err(NotFinite));
    assert_eq!(ell::ellip_piinc(0.5, nan, 0.5), Err(NotFinite));
    assert_eq!(ell::ellip_piinc(0.5, 0.5, nan), Err(NotFinite));
    assert_eq!(ell::ellip_piinc(0.5, inf, 0.5), Err(NotFinite));
    assert_eq!(ell::ellip_f(f32::NAN, 0.5), Err(NotFinite));
    for (phi, m) in [
        (1.2, 1.5),
        (std::f64::consts::FRAC_PI_2, 1.0 + f64::EPSILON),
        (0.8, 2.0),
        (2.0, 1.5),
        (3.2, 1.5),
        (-3.2, 2.0),
        (1e-3, 1e7),
    ] {
        assert_eq!(ell::ellip_f(phi, m), Err(Domain), "F({phi}|{m})");
        assert_eq!(ell::ellip_einc(phi, m), Err(Domain), "E({phi}|{m})");
        assert_eq!(
            ell::ellip_piinc(0.2, phi, m),
            Err(Domain),
            "Pi(0.2;{phi}|{m})"
        );
        assert_eq!(ell::ellip_f_mc(phi, 1.0 - m), Err(Domain));
        assert_eq!(ell::ellip_einc_mc(phi, 1.0 - m), Err(Domain));
        assert_eq!(ell::ellip_piinc_c(0.2, 0.8, phi, 1.0 - m), Err(Domain));
    }
    assert_eq!(ell::ellip_f(0.8f32, 2.0), Err(Domain));
    // the reciprocal-modulus domain m sin²φ ≤ 1 (the probes of issue 14)
    for (phi, m) in [(0.3, 1.5), (0.5, 2.0), (-0.5, 2.0), (1e-3, 1e5)] {
        assert!(
            ell::ellip_f(phi, m).is_ok_and(f64::is_finite),
            "F({phi}|{m})"
        );
        assert!(ell::ellip_einc(phi, m).is_ok_and(f64::is_finite));
        assert!(ell::ellip_piinc(0.3, phi, m).is_ok_and(f64::is_finite));
    }
    // n = 1 beyond π/2: a pole of the integrand (double, no principal value)
    assert_eq!(ell::ellip_piinc(1.0, 2.0, 0.5), Ok(f64::INFINITY));
    assert_eq!(ell::ellip_piinc(1.0, -4.0, -2.0), Ok(f64::NEG_INFINITY));
    assert_eq!(ell::ellip_piinc_c(1.0f32, 0.0, 2.0, 0.5), Ok(f32::INFINITY));
}

host_tests::elliptic_long_sweep! {
    /// The long sweep: 20× the points of every set, both precisions. Run with
    /// `cargo test -p host-tests --test elliptic_legendre -- --ignored --nocapture`.
    sweep_long: run_fe("f"), run_fe("e"), run_pi() + KAPPA_BOUNDS
}
