//! Precision of Carlson's R_F, R_D, R_J, R_C in f64 and f32, in ulps of the precision under
//! test against the `mp_elliptic` references (log-variable trapezoid, principal values by
//! symmetric nodes; R_C in closed form; cross-checked in `elliptic_reference.rs`), with the
//! budgets of issue 2: R_F, R_C ≤ 2 (R_C's principal value y < 0 included); R_D ≤ 3;
//! R_J ≤ 4; R_J's principal values (p < 0) ≤ 32. Points whose true value overflows or underflows the precision are skipped
//! (counted in the report line).
//!
//! Report: `cargo test -p host-tests --test elliptic_carlson -- --nocapture 2>&1 | grep -E '^(carlson|    worst)'`
//! Long sweep (20× the points): add `-- --ignored`.
use elastica_elliptic as ell;
use elastica_real::Real;
use host_tests::mp_elliptic as mp;
use host_tests::points_elliptic::{
    self as pts, measure_sets, KappaBound, Outcome, Shortfall, N32, N64,
};
use rug::Float;

const RF_BUDGET: f64 = 2.0;
const RD_BUDGET: f64 = 3.0;
const RJ_BUDGET: f64 = 4.0;
const RC_BUDGET: f64 = 2.0;
const PV_BUDGET: f64 = 32.0;

/// Measured shortfalls against the issue-2 budgets, kernel at commit ef62214 (elastica-elliptic,
/// 2026-12-12): each set listed asserts its measured max (rounded up to 0.1 ulp) instead of the
/// issue budget, prints a `SHORTFALL` line, and is reported in the issue note. Delete an entry
/// once the kernel meets the budget there (the `SHORTFALL` line shows the current figure).
const SHORTFALLS: &[Shortfall] = &[
    // Principal values next to a zero of R_J(p < 0): the value is ~1e-3 of ∫|integrand|, and
    // the kernel's error is ≤ 1.2 ulp of that scale (the `ulps/kappa` line): the loss is the
    // cancellation of DLMF 19.20.14's terms, not a wrong value. Budget 32. Re-measured after
    // the principal value's one-step duplication form (taken where the transformation's terms
    // cancel and the step's error estimate is smaller): f32 95.1 → 42.1, f64 1913.2 → 735.2
    // (the worst f64 point, [6.506, 5.045, 3.058, −2.015], keeps 0.92 ulp/κ).
    ("carlson_rj", "f32", "pv:p<0", 42.1),  // measured 42.042
    ("carlson_rj", "f64", "pv:p<0", 735.2), // measured 735.140
];

/// The justification of the principal-value shortfalls above, asserted: next to a zero of R_J
/// the error is ≤ 1.37 ulp of the cancelling terms' scale (README "Where a budget is missed";
/// the bound is 1.37 to two decimals, measured 1.371 f64 and 1.117 f32).
const KAPPA_BOUNDS: &[KappaBound] = &[
    ("carlson_rj", "f32", "pv:p<0", 1.375),
    ("carlson_rj", "f64", "pv:p<0", 1.375),
];

/// R_F or R_D (`func`: "carlson_rf", "carlson_rd") on its sets, under its budget.
fn run_rf_rd<T: Real>(n: usize, func: &str) -> Vec<(Outcome, f64)> {
    type Mp = fn(f64, f64, f64) -> Float;
    type Kernel<U> = fn(U, U, U) -> ell::Result<U>;
    let (sets, budget, reference, kernel): (_, f64, Mp, Kernel<T>) = if func == "carlson_rf" {
        (pts::carlson_rf::<T>(n), RF_BUDGET, mp::rf, ell::carlson_rf)
    } else {
        (pts::carlson_rd::<T>(n), RD_BUDGET, mp::rd, ell::carlson_rd)
    };
    measure_sets(
        func,
        &sets,
        (budget, budget),
        |&[x, y, z]| (reference(x, y, z), 1.0),
        |&[x, y, z]| kernel(T::c(x), T::c(y), T::c(z)),
    )
}

fn run_rj<T: Real>(n: usize) -> Vec<(Outcome, f64)> {
    measure_sets(
        "carlson_rj",
        &pts::carlson_rj::<T>(n),
        (RJ_BUDGET, PV_BUDGET),
        |&[x, y, z, p]| mp::rj_cond(x, y, z, p),
        |&[x, y, z, p]| ell::carlson_rj(T::c(x), T::c(y), T::c(z), T::c(p)),
    )
}

fn run_rc<T: Real>(n: usize) -> Vec<(Outcome, f64)> {
    // R_C's principal value is a closed form without cancellation: it is held to R_C's own
    // budget (2), not to the principal-value budget 32
    measure_sets(
        "carlson_rc",
        &pts::carlson_rc::<T>(n),
        (RC_BUDGET, RC_BUDGET),
        |&[x, y]| (mp::rc(x, y), 1.0),
        |&[x, y]| ell::carlson_rc(T::c(x), T::c(y)),
    )
}

host_tests::elliptic_budget_tests! {
    rf_f64, rf_f32: run_rf_rd("carlson_rf");
    rd_f64, rd_f32: run_rf_rd("carlson_rd");
    rc_f64, rc_f32: run_rc();
    rj_f64, rj_f32: run_rj() + KAPPA_BOUNDS;
}

/// Typed errors: NaN → NotFinite; a negative argument (outside the real domain) → Domain. The
/// poles (two zero arguments, z = 0 in R_D, p = 0 in R_J, y = 0 in R_C) are values: +∞ (−∞
/// for R_J with p < 0 and two zeros among x, y, z), the C library's convention for log(0).
#[test]
fn typed_errors() {
    use ell::Error::{Domain, NotFinite};
    let nan = f64::NAN;
    assert_eq!(ell::carlson_rf(nan, 1.0, 1.0), Err(NotFinite));
    assert_eq!(ell::carlson_rf(1.0, 1.0, nan), Err(NotFinite));
    assert_eq!(ell::carlson_rd(1.0, nan, 1.0), Err(NotFinite));
    assert_eq!(ell::carlson_rj(1.0, 1.0, 1.0, nan), Err(NotFinite));
    assert_eq!(ell::carlson_rc(nan, 1.0), Err(NotFinite));
    assert_eq!(ell::carlson_rc(1.0, nan), Err(NotFinite));
    assert_eq!(ell::carlson_rf(f32::NAN, 1.0, 1.0), Err(NotFinite));
    assert_eq!(ell::carlson_rf(-1.0, 1.0, 1.0), Err(Domain));
    assert_eq!(ell::carlson_rd(-1e-300, 1.0, 1.0), Err(Domain));
    assert_eq!(ell::carlson_rd(1.0, 1.0, -1.0), Err(Domain));
    assert_eq!(ell::carlson_rj(1.0, -1.0, 1.0, 1.0), Err(Domain));
    assert_eq!(ell::carlson_rj(1.0, 1.0, 1.0, nan), Err(NotFinite));
    assert_eq!(ell::carlson_rc(-1.0, 1.0), Err(Domain));
    assert_eq!(ell::carlson_rf(-1.0f32, 1.0, 1.0), Err(Domain));
    assert_eq!(ell::carlson_rf(0.0, -0.0, -1.0), Err(Domain));
    // poles
    let inf = f64::INFINITY;
    assert_eq!(ell::carlson_rf(0.0, 0.0, 1.0), Ok(inf));
    assert_eq!(ell::carlson_rf(0.0, 0.0, 0.0), Ok(inf));
    assert_eq!(ell::carlson_rf(0.0f32, 0.0, 3.0), Ok(f32::INFINITY));
    assert_eq!(ell::carlson_rd(1.0, 1.0, 0.0), Ok(inf));
    assert_eq!(ell::carlson_rd(0.0, 0.0, 1.0), Ok(inf));
    assert_eq!(ell::carlson_rd(0.0f32, 2.0, 0.0), Ok(f32::INFINITY));
    assert_eq!(ell::carlson_rj(1.0, 1.0, 1.0, 0.0), Ok(inf));
    assert_eq!(ell::carlson_rj(0.0, 0.0, 1.0, 1.0), Ok(inf));
    assert_eq!(ell::carlson_rj(0.0, 1.0, 0.0, 0.0), Ok(inf));
    assert_eq!(ell::carlson_rj(0.0, 0.0, 1.0, -1.0), Ok(-inf));
    assert_eq!(ell::carlson_rj(0.0f32, 0.0, 2.0, 0.5), Ok(f32::INFINITY));
    assert_eq!(ell::carlson_rc(1.0, 0.0), Ok(inf));
    assert_eq!(ell::carlson_rc(0.0, 0.0), Ok(inf));
    assert_eq!(ell::carlson_rc(2.0f32, 0.0), Ok(f32::INFINITY));
    // the integrals grow without bound towards each pole (the value there is their limit)
    assert!(ell::carlson_rf(0.0, 1e-300, 1.0).unwrap_or(0.0) > 300.0);
    assert!(ell::carlson_rd(1.0, 1.0, 1e-300).unwrap_or(0.0) > 1e149);
    assert!(ell::carlson_rj(1.0, 1.0, 1.0, 1e-300).unwrap_or(0.0) > 1e3);
    assert!(ell::carlson_rj(0.0, 1e-300, 1.0, -1.0).unwrap_or(0.0) < -1e2);
    assert!(ell::carlson_rc(1.0, 1e-300).unwrap_or(0.0) > 300.0);
}

host_tests::elliptic_long_sweep! {
    /// The long sweep: 20× the points of every set, both precisions. Run with
    /// `cargo test -p host-tests --test elliptic_carlson -- --ignored --nocapture`.
    sweep_long: run_rf_rd("carlson_rf"), run_rf_rd("carlson_rd"), run_rj(), run_rc() + KAPPA_BOUNDS
}
