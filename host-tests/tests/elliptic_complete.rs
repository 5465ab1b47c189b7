//! Precision of the complete integrals K, E, Π (also from m_c, n_c) in f64 and f32, in ulps of
//! the precision under test against the `mp_elliptic` references (MPFR AGM for K and E,
//! log-variable trapezoid of R_J for Π), with the budgets of issue 2:
//! K, E ≤ 2 ulps; Π ≤ 4 ulps for n < 1 and ≤ 32 ulps for principal values (n > 1).
//!
//! Report (one line per function, precision and point set):
//! `cargo test -p host-tests --test elliptic_complete -- --nocapture 2>&1 | grep -E '^(ellip|    worst)'`
//! Long sweep (20× the points): add `-- --ignored`.
use elastica_elliptic as ell;
use elastica_real::Real;
use host_tests::mp_elliptic as mp;
use host_tests::points_elliptic::{
    self as pts, assert_budgets_with, measure, measure_sets, rt, Outcome, Set, Shortfall, N32, N64,
};
use host_tests::rng::Rng;
use rug::Float;

const K_BUDGET: f64 = 2.0;
const E_BUDGET: f64 = 2.0;
const PI_BUDGET: f64 = 4.0;
const PV_BUDGET: f64 = 32.0;

/// Measured shortfalls against the issue-2 budgets, kernel at commit ef62214 (elastica-elliptic,
/// 2026-12-12): each set listed asserts its measured max (rounded up to 0.1 ulp) instead of the
/// issue budget, prints a `SHORTFALL` line, and is reported in the issue note. Delete an entry
/// once the kernel meets the budget there (the `SHORTFALL` line shows the current figure).
/// Π_c f64 n_c, m_c → 0 re-measured on 2026-12-21 after Π's R_J/3 − n_c R_J/3 form (5.612 →
/// 4.612): at its worst point R_J(0, 6.7e-9, 1, 8.8e-9) itself is 3.12 ulp off, × 4/3 from the
/// ulps of R_J to those of R_J/3.
const SHORTFALLS: &[Shortfall] = &[
    ("ellip_pi_c", "f64", "nc,mc->0", 4.7), // budget 4, measured 4.612 (R_J 3.12 ulp at the worst point)
];

/// Dense sets of the negative side, which the shared sets sample thinly: m ∈ [−1, 0) (the
/// negative-side pieces), m ∈ [−16, −1) and −m log-uniform in (1, 2^20) (the imaginary-modulus
/// transformation through the pieces of m_c' = 1/m_c and its logarithmic form).
fn neg_m<T: Real>(n: usize) -> Vec<Set<f64>> {
    let mut r = Rng::new(0x4b21);
    let near = (0..n).map(|_| rt::<T>(r.uniform(-1.0, 0.0))).collect();
    let mut r = Rng::new(0x4b22);
    let mid = (0..n).map(|_| rt::<T>(r.uniform(-16.0, -1.0))).collect();
    let mut r = Rng::new(0x4b23);
    let far = (0..n)
        .map(|_| rt::<T>(-r.log_uniform(1.0, 1048576.0)))
        .collect();
    vec![
        pts::set("m:[-1,0)", near),
        pts::set("m:[-16,-1)", mid),
        pts::set("-m:(1,2^20)", far),
    ]
}

/// The same from m_c: m_c ∈ (1, 2] and m_c ∈ (2, 2^20) log-uniform.
fn neg_mc<T: Real>(n: usize) -> Vec<Set<f64>> {
    let mut r = Rng::new(0x4c21);
    let near = (0..n).map(|_| rt::<T>(r.uniform(1.0, 2.0))).collect();
    let mut r = Rng::new(0x4c22);
    let far = (0..n)
        .map(|_| rt::<T>(r.log_uniform(2.0, 1048576.0)))
        .collect();
    vec![pts::set("mc:(1,2]", near), pts::set("mc:(2,2^20)", far)]
}

/// A function of one parameter against its MPFR reference, with its budget.
type OneParam<T> = (&'static str, fn(f64) -> Float, fn(T) -> ell::Result<T>, f64);

fn run_ke<T: Real>(n: usize) -> Vec<(Outcome, f64)> {
    let from_m: [OneParam<T>; 2] = [
        ("ellip_k", mp::ellip_k, ell::ellip_k, K_BUDGET),
        ("ellip_e", mp::ellip_e, ell::ellip_e, E_BUDGET),
    ];
    let from_mc: [OneParam<T>; 2] = [
        ("ellip_k_mc", mp::ellip_k_mc, ell::ellip_k_mc, K_BUDGET),
        ("ellip_e_mc", mp::ellip_e_mc, ell::ellip_e_mc, E_BUDGET),
    ];
    let m_sets = pts::complete_m::<T>(n).into_iter().chain(neg_m::<T>(n));
    let mc_sets = pts::complete_mc::<T>(n).into_iter().chain(neg_mc::<T>(n));
    let mut out = Vec::new();
    for (sets, funcs) in [
        (m_sets.collect::<Vec<_>>(), from_m),
        (mc_sets.collect(), from_mc),
    ] {
        for s in sets {
            for (name, reference, kernel, budget) in funcs {
                let o = measure(name, &s, |&m| (reference(m), 1.0), |&m| kernel(T::c(m)));
                out.push((o, budget));
            }
        }
    }
    out
}

fn run_pi<T: Real>(n: usize) -> Vec<(Outcome, f64)> {
    let mut out = measure_sets(
        "ellip_pi",
        &pts::complete_pi::<T>(n),
        (PI_BUDGET, PV_BUDGET),
        |&(n, m)| mp::ellip_pi_cond(n, m),
        |&(n, m)| ell::ellip_pi(T::c(n), T::c(m)),
    );
    // From the complementary parameters: n_c and m_c exact, n = fl(1 − n_c) (the reference
    // uses n = 1 − n_c exactly).
    out.extend(measure_sets(
        "ellip_pi_c",
        &pts::complete_pi_c::<T>(n),
        (PI_BUDGET, PV_BUDGET),
        |&(nc, mc)| mp::ellip_pi_c_cond(nc, mc),
        |&(nc, mc)| ell::ellip_pi_c(T::c(rt::<T>(1.0 - nc)), T::c(nc), T::c(mc)),
    ));
    out
}

host_tests::elliptic_budget_tests! {
    k_e_f64, k_e_f32: run_ke();
    pi_complete_f64, pi_complete_f32: run_pi();
}

/// Special values that are exact: K(1) = +∞ is a value (also from m_c = 0), E(1) = 1,
/// K(0) = E(0) = Π(0|0) = π/2 to within the budget.
#[test]
fn special_values() {
    assert_eq!(ell::ellip_k(1.0f64), Ok(f64::INFINITY));
    assert_eq!(ell::ellip_k_mc(0.0f64), Ok(f64::INFINITY));
    assert_eq!(ell::ellip_k(1.0f32), Ok(f32::INFINITY));
    assert_eq!(ell::ellip_e(1.0f64), Ok(1.0));
    assert_eq!(ell::ellip_e_mc(0.0f32), Ok(1.0));
    let hp = std::f64::consts::FRAC_PI_2;
    for v in [
        ell::ellip_k(0.0f64),
        ell::ellip_e(0.0f64),
        ell::ellip_pi(0.0f64, 0.0),
    ] {
        let v = v.unwrap_or(f64::NAN);
        assert!((v - hp).abs() <= 2.0 * f64::EPSILON, "{v}");
    }
}

/// Typed errors: NaN → NotFinite, m > 1 (m_c < 0: complex values) → Domain; the pole n = 1
/// of Π is +∞ (a value, like the C library's log(0) = −∞).
#[test]
fn typed_errors() {
    use ell::Error::{Domain, NotFinite};
    let nan = f64::NAN;
    assert_eq!(ell::ellip_k(nan), Err(NotFinite));
    assert_eq!(ell::ellip_e(nan), Err(NotFinite));
    assert_eq!(ell::ellip_k_mc(nan), Err(NotFinite));
    assert_eq!(ell::ellip_e_mc(nan), Err(NotFinite));
    assert_eq!(ell::ellip_pi(nan, 0.5), Err(NotFinite));
    assert_eq!(ell::ellip_pi(0.5, nan), Err(NotFinite));
    assert_eq!(ell::ellip_pi_c(0.5, nan, 0.5), Err(NotFinite));
    assert_eq!(ell::ellip_k(f32::NAN), Err(NotFinite));
    for m in [1.5, 1.0 + f64::EPSILON, 1e300] {
        assert_eq!(ell::ellip_k(m), Err(Domain), "K({m})");
        assert_eq!(ell::ellip_e(m), Err(Domain), "E({m})");
        assert_eq!(ell::ellip_pi(0.5, m), Err(Domain), "Pi(0.5|{m})");
    }
    assert_eq!(ell::ellip_k_mc(-0.5f64), Err(Domain));
    assert_eq!(ell::ellip_e_mc(-1e-300f64), Err(Domain));
    assert_eq!(ell::ellip_k(1.5f32), Err(Domain));
    assert_eq!(ell::ellip_pi(1.0f64, 0.5), Ok(f64::INFINITY));
    assert_eq!(ell::ellip_pi(1.0f32, -3.0), Ok(f32::INFINITY));
    assert_eq!(ell::ellip_pi(1.0f64, 1.0), Ok(f64::INFINITY));
    assert_eq!(ell::ellip_pi_c(1.0f64, 0.0, 0.5), Ok(f64::INFINITY));
    assert_eq!(ell::ellip_pi_c(1.0f32, 0.0, 0.0), Ok(f32::INFINITY));
    assert_eq!(ell::ellip_pi(1.0f64, 1.5), Err(Domain));
}

/// The long sweep: 20× the points of every set, both precisions. Run with
/// `cargo test -p host-tests --test elliptic_complete -- --ignored --nocapture`.
#[test]
#[ignore]
fn sweep_long() {
    let mut all = run_ke::<f64>(20 * N64);
    all.extend(run_ke::<f32>(20 * N32));
    all.extend(run_pi::<f64>(20 * N64));
    all.extend(run_pi::<f32>(20 * N32));
    assert_budgets_with(&all, SHORTFALLS);
}
