//! The elliptic kernel at extreme magnitudes (issue 2: "a valid input never returns NaN"):
//! R_J with arguments from subnormal to near overflow in one call, Π(n; φ|m) and Π(n|m) with
//! |n|, |m| up to the largest finite values, in f64 and f32. Every accepted point must give a
//! non-NaN value; where the true value is a normal number of the precision, its error is
//! measured in ulps against rug references computed independently of the kernel
//! (`host_tests::mp_extreme` for Π: a cancellation-free integrand by the log-variable
//! trapezoid, cross-checked below against `mp_elliptic`; `mp_elliptic::rj_cond` for R_J).
//! Budgets are issue 2's: R_J ≤ 4 ulps (≤ 32 for principal values), Π(φ) ≤ 8 (n < 1) and ≤ 32 (principal values),
//! Π ≤ 4 (n < 1) and ≤ 32 (n > 1).
//!
//! Report: `cargo test -p host-tests --test elliptic_extremes -- --nocapture 2>&1 | grep -E '^(ellip|carlson|    worst)'`
use elastica_elliptic as ell;
use elastica_real::Real;
use host_tests::mp_elliptic as mp;
use host_tests::mp_extreme as mx;
use host_tests::points_elliptic::{
    assert_budgets_with, measure_sets, pv_set, rt, set, Outcome, Set, Shortfall,
};
use host_tests::rng::Rng;
use rug::Float;

const RJ_BUDGET: f64 = 4.0;
const PIINC_BUDGET: f64 = 8.0;
const PI_BUDGET: f64 = 4.0;
const PV_BUDGET: f64 = 32.0;

/// Sets that do not meet the issue budget assert their measured max here (rounded up to 0.1).
/// Empty since 2026-12-13: f32 principal values at n sin²φ ≫ 1 (56.9 ulp before) measure
/// 7.1 ulp after R_C's principal value moved to double word (DLMF 19.2.20).
const SHORTFALLS: &[Shortfall] = &[];

/// Saved fuzz findings of fuzz/regressions/elliptic (were NaN): (function, inputs).
const FUZZ_FOUND: &[(&str, [f64; 4])] = &[
    (
        "ellip_piinc",
        [
            -1.0912124692173138e171,
            -8.76671506488447e-111,
            -1.8032110129953245e152,
            0.0,
        ],
    ),
    (
        "ellip_pi",
        [-2.1258727885648873e304, -2.0183244261270817e184, 0.0, 0.0],
    ),
    (
        "carlson_rj",
        [5e-324, 5.304989477e-315, 2.247116496011134e307, 5e-324],
    ),
    // principal values (the second fuzz run, 2026-12-13)
    (
        "carlson_rj",
        [5e-324, 2.53e-321, 2.247116496011134e307, -5e-324],
    ),
    ("carlson_rj", [2.884514564408909e305, 5e-324, 0.0, -1e-323]),
    (
        "carlson_rj",
        [
            4.5139718021855e-311,
            1.2359140302178422e308,
            2.7160505694728902e-306,
            -8.972902310014809e307,
        ],
    ),
];

/// log2 of the largest finite value and of the smallest subnormal of `T`.
fn exp_range<T: Real>() -> (f64, f64) {
    if T::MANTISSA_DIGITS == 24 {
        (-149.0, 127.9)
    } else {
        (-1074.0, 1023.9)
    }
}

/// A magnitude 2^e, e uniform over the whole finite range of `T` (subnormals included).
fn any_mag<T: Real>(r: &mut Rng) -> f64 {
    let (lo, hi) = exp_range::<T>();
    let v = rt::<T>(r.uniform(lo, hi).exp2());
    if v == 0.0 {
        rt::<T>(T::MIN_POSITIVE.to_f64())
    } else {
        v
    }
}

/// 10^u with u uniform in [lo, hi] (clamped to the finite range of `T`).
fn pow10<T: Real>(r: &mut Rng, lo: f64, hi: f64) -> f64 {
    let v = 10f64.powf(r.uniform(lo, hi));
    rt::<T>(v.min(T::MAX.to_f64()))
}

fn sign(r: &mut Rng) -> f64 {
    if r.unit() < 0.5 {
        -1.0
    } else {
        1.0
    }
}

/// Four [`any_mag`] draws, in order.
fn four_mags<T: Real>(r: &mut Rng) -> [f64; 4] {
    [
        any_mag::<T>(r),
        any_mag::<T>(r),
        any_mag::<T>(r),
        any_mag::<T>(r),
    ]
}

/// The largest decimal exponent usable in `T` (300 in f64, 37 in f32).
fn dec_max<T: Real>() -> f64 {
    if T::MANTISSA_DIGITS == 24 {
        37.0
    } else {
        300.0
    }
}

fn rj_sets<T: Real>(n: usize) -> Vec<Set<[f64; 4]>> {
    let mut r = Rng::new(0xe001);
    let spread = (0..n).map(|_| four_mags::<T>(&mut r)).collect();
    let mut r = Rng::new(0xe002);
    let one_zero = (0..n)
        .map(|i| {
            let mut a = four_mags::<T>(&mut r);
            if let Some(v) = a.get_mut(i % 3) {
                *v = 0.0;
            }
            a
        })
        .collect();
    // the fuzz finding's shape: two subnormal, one tiny, one near overflow, permuted
    let mut r = Rng::new(0xe003);
    let (lo, hi) = exp_range::<T>();
    let sub_huge = (0..n)
        .map(|i| {
            let tiny =
                |r: &mut Rng| rt::<T>(r.uniform(lo, lo + 60.0).exp2()).max(rt::<T>(lo.exp2()));
            let huge = rt::<T>(r.uniform(hi - 20.0, hi).exp2());
            let (a, b, c) = (tiny(&mut r), tiny(&mut r), tiny(&mut r));
            match i % 4 {
                0 => [a, b, huge, c],
                1 => [a, huge, b, c],
                2 => [huge, a, b, c],
                _ => [a, b, c, huge],
            }
        })
        .collect();
    // principal values (p < 0) over the same spread, one of x, y, z zero in a third of them
    let mut r = Rng::new(0xe004);
    let pv = (0..n)
        .map(|i| {
            let mut a = four_mags::<T>(&mut r);
            a[3] = -a[3];
            if i % 3 == 0 {
                if let Some(v) = a.get_mut(i % 2) {
                    *v = 0.0;
                }
            }
            a
        })
        .collect();
    // the fuzz findings' shape for p < 0: subnormal and zero beside near-overflow arguments
    let mut r = Rng::new(0xe005);
    let pv_sub_huge = (0..n)
        .map(|i| {
            let tiny =
                |r: &mut Rng| rt::<T>(r.uniform(lo, lo + 60.0).exp2()).max(rt::<T>(lo.exp2()));
            let huge = rt::<T>(r.uniform(hi - 20.0, hi).exp2());
            let (a, b) = (tiny(&mut r), tiny(&mut r));
            let z = if i % 3 == 0 { 0.0 } else { tiny(&mut r) };
            match i % 4 {
                0 => [a, z, b, -huge],
                1 => [huge, a, z, -b],
                2 => [a, huge, b, -huge],
                _ => [z, a, huge, -b],
            }
        })
        .collect();
    vec![
        pv_set("rj:pv_subnormal+huge", pv_sub_huge),
        pv_set("rj:pv_spread", pv),
        set("rj:spread", spread),
        set("rj:one_zero", one_zero),
        set("rj:subnormal+huge", sub_huge),
    ]
}

fn pi_inc_sets<T: Real>(n: usize) -> Vec<Set<(f64, f64, f64)>> {
    let dm = dec_max::<T>();
    let phi_any = |r: &mut Rng| {
        let lo = if T::MANTISSA_DIGITS == 24 {
            -30.0
        } else {
            -150.0
        };
        sign(r)
            * rt::<T>(
                10f64
                    .powf(r.uniform(lo, 0.19))
                    .min(std::f64::consts::FRAC_PI_2),
            )
    };
    let m_any = |r: &mut Rng| {
        if r.unit() < 0.3 {
            rt::<T>(r.uniform(-1.0, 1.0))
        } else {
            -pow10::<T>(r, 0.0, dm)
        }
    };
    let mut r = Rng::new(0xe101);
    let neg_n = (0..n)
        .map(|_| (-pow10::<T>(&mut r, 1.0, dm), phi_any(&mut r), m_any(&mut r)))
        .collect();
    let mut r = Rng::new(0xe102);
    let neg_m = (0..n)
        .map(|_| {
            (
                rt::<T>(r.uniform(-1.0, 0.99)),
                phi_any(&mut r),
                -pow10::<T>(&mut r, 1.0, dm),
            )
        })
        .collect();
    let mut r = Rng::new(0xe103);
    let big_n = (0..n)
        .map(|_| (pow10::<T>(&mut r, 1.0, dm), phi_any(&mut r), m_any(&mut r)))
        .collect();
    // a few periods: the complete integral at the same n, m
    let mut r = Rng::new(0xe104);
    let periods = (0..n)
        .map(|_| {
            let nn = sign(&mut r) * pow10::<T>(&mut r, 1.0, dm);
            (nn, rt::<T>(r.uniform(-20.0, 20.0)), m_any(&mut r))
        })
        .collect();
    // the N-transformation's atanh branch at moderate sizes: m < n < −1/2
    let mut r = Rng::new(0xe105);
    let m_lt_n = (0..n)
        .map(|_| {
            let nn = -rt::<T>(r.log_uniform(0.5, 1e3));
            let m = rt::<T>(nn - r.log_uniform(1e-6, 1e4));
            (nn, sign(&mut r) * rt::<T>(r.uniform(0.0, 3.0)), m)
        })
        .collect();
    vec![
        set("piinc:m<n<-1/2", m_lt_n),
        set("piinc:n<<0", neg_n),
        set("piinc:m<<0", neg_m),
        pv_set("piinc:n>>1", big_n),
        pv_set("piinc:periods", periods),
    ]
}

/// m uniform in [−1, 1] (30 %) or −10^k with k uniform in [0, dm].
fn small_or_negative_m<T: Real>(r: &mut Rng, dm: f64) -> f64 {
    if r.unit() < 0.3 {
        rt::<T>(r.uniform(-1.0, 1.0))
    } else {
        -pow10::<T>(r, 0.0, dm)
    }
}

fn pi_sets<T: Real>(n: usize) -> Vec<Set<(f64, f64)>> {
    let dm = dec_max::<T>();
    let mut r = Rng::new(0xe201);
    let neg_n = (0..n)
        .map(|_| {
            let m = small_or_negative_m::<T>(&mut r, dm);
            (-pow10::<T>(&mut r, 1.0, dm), m)
        })
        .collect();
    let mut r = Rng::new(0xe202);
    let neg_m = (0..n)
        .map(|_| (rt::<T>(r.uniform(-1.0, 0.99)), -pow10::<T>(&mut r, 1.0, dm)))
        .collect();
    let mut r = Rng::new(0xe203);
    let big_n = (0..n)
        .map(|_| {
            let m = small_or_negative_m::<T>(&mut r, dm);
            (pow10::<T>(&mut r, 1.0, dm), m)
        })
        .collect();
    let mut r = Rng::new(0xe204);
    let m_lt_n = (0..n)
        .map(|_| {
            let nn = -rt::<T>(r.log_uniform(0.5, 1e3));
            (nn, rt::<T>(nn - r.log_uniform(1e-6, 1e4)))
        })
        .collect();
    vec![
        set("pi:m<n<-1/2", m_lt_n),
        set("pi:n<<0", neg_n),
        set("pi:m<<0", neg_m),
        pv_set("pi:n>>1", big_n),
    ]
}

/// NaN check over every point of `pts` (whatever the size of the true value).
fn no_nan<P: std::fmt::Debug, T: Real>(
    name: &str,
    pts: &[P],
    f: impl Fn(&P) -> Result<T, ell::Error>,
) {
    for p in pts {
        match f(p) {
            Ok(v) => assert!(!v.is_nan(), "{name} {p:?}: NaN"),
            Err(e) => panic!("{name} {p:?}: valid input rejected with {e:?}"),
        }
    }
}

/// [`no_nan`] over every point of `sets`, then [`measure_sets`].
fn checked_sets<T: Real, P: std::fmt::Debug>(
    func: &str,
    sets: &[Set<P>],
    budgets: (f64, f64),
    reference: impl Fn(&P) -> (Float, f64),
    kernel: impl Fn(&P) -> Result<T, ell::Error>,
) -> Vec<(Outcome, f64)> {
    for s in sets {
        no_nan(s.name, &s.pts, &kernel);
    }
    measure_sets(func, sets, budgets, reference, kernel)
}

fn run<T: Real>(n: usize) -> Vec<(Outcome, f64)> {
    let mut out = checked_sets(
        "carlson_rj",
        &rj_sets::<T>(n),
        (RJ_BUDGET, PV_BUDGET),
        |&[x, y, z, p]| mp::rj_cond(x, y, z, p),
        |&[x, y, z, p]| ell::carlson_rj(T::c(x), T::c(y), T::c(z), T::c(p)),
    );
    out.extend(checked_sets(
        "ellip_piinc",
        &pi_inc_sets::<T>(n),
        (PIINC_BUDGET, PV_BUDGET),
        |&(n, phi, m)| mx::piinc_ext_cond(n, phi, m),
        |&(n, phi, m)| ell::ellip_piinc(T::c(n), T::c(phi), T::c(m)),
    ));
    out.extend(checked_sets(
        "ellip_pi",
        &pi_sets::<T>(n),
        (PI_BUDGET, PV_BUDGET),
        |&(n, m)| mx::pi_ext_cond(n, m),
        |&(n, m)| ell::ellip_pi(T::c(n), T::c(m)),
    ));
    out
}

#[test]
fn extremes_f64() {
    assert_budgets_with(&run::<f64>(60), SHORTFALLS);
}

#[test]
fn extremes_f32() {
    assert_budgets_with(&run::<f32>(60), SHORTFALLS);
}

fn rel(a: &Float, b: &Float) -> f64 {
    let d = Float::with_val(host_tests::PREC, a - b).abs();
    (d / Float::with_val(host_tests::PREC, b.abs_ref())).to_f64()
}

/// The fuzz findings: finite and within the budgets, in f64 (their inputs are not
/// representable in f32).
#[test]
fn fuzz_findings() {
    for &(f, [a, b, c, d]) in FUZZ_FOUND {
        let (got, want, budget) = match f {
            "ellip_piinc" => (
                ell::ellip_piinc(a, b, c),
                mx::piinc_ext(a, b, c),
                PIINC_BUDGET,
            ),
            "ellip_pi" => (ell::ellip_pi(a, b), mx::pi_ext(a, b), PI_BUDGET),
            _ => (
                ell::carlson_rj(a, b, c, d),
                mp::rj(a, b, c, d),
                if d < 0.0 { PV_BUDGET } else { RJ_BUDGET },
            ),
        };
        let got = got.unwrap_or_else(|e| panic!("{f}{:?}: {e:?}", (a, b, c, d)));
        let e = host_tests::ulp::ulp_error(got, &want);
        eprintln!(
            "{f}{:?}: {got:e}, want {want:.20e}, {e:.3} ulp",
            (a, b, c, d)
        );
        assert!(
            e <= budget,
            "{f}{:?}: {got:e} vs {want:.20e}: {e} ulp",
            (a, b, c, d)
        );
    }
}

/// The extreme-magnitude references agree with the `mp_elliptic` ones (a different integrand
/// form) where the latter do not cancel: moderate n, m, both signs, principal values too.
#[test]
fn reference_cross_check() {
    let mut r = Rng::new(0xe301);
    for _ in 0..40 {
        let n = r.uniform(-20.0, 20.0);
        let phi = r.uniform(-4.0, 4.0);
        let m = r.uniform(-20.0, 1.0);
        let (a, ka) = mx::piinc_ext_cond(n, phi, m);
        let (b, kb) = mp::ellip_piinc_cond(n, phi, m);
        let tol = 1e-33 * ka.max(kb).max(1.0);
        assert!(
            rel(&a, &b) < tol,
            "piinc({n}, {phi}, {m}): {a:.30e} vs {b:.30e}"
        );
        let (a, ka) = mx::pi_ext_cond(n, m);
        let (b, kb) = mp::ellip_pi_cond(n, m);
        let tol = 1e-33 * ka.max(kb).max(1.0);
        assert!(rel(&a, &b) < tol, "pi({n}, {m}): {a:.30e} vs {b:.30e}");
    }
    // and against the θ-definition (tanh-sinh) at a huge negative n, where mp_elliptic's
    // Carlson-form integrand cancels: Π(−1e6; 0.3|−1e3)
    let rule = mp::theta::Rule::new(9);
    let a = mx::piinc_ext(-1e6, 0.3, -1e3);
    let b = mp::theta::piinc(&rule, -1e6, 0.3, -1e3);
    assert!(rel(&a, &b) < 1e-30, "{a:.30e} vs {b:.30e}");
}

#[test]
fn dbg_tmp() {
    let (n, phi, m) = (
        -2740762.1400004365f64,
        1.982493012213686f64,
        -0.9050388807617897f64,
    );
    let r = phi - std::f64::consts::PI;
    let a = ell::ellip_pi(n, m).unwrap();
    let ra = mx::pi_ext(n, m);
    let full = ell::ellip_piinc(n, phi, m).unwrap();
    eprintln!(
        "DBG complete {a:e} {:.3} ulp; full {full:e} {:.3}",
        host_tests::ulp::ulp_error(a, &ra),
        host_tests::ulp::ulp_error(full, &mx::piinc_ext(n, phi, m))
    );
    // the reduced part: Π(φ) − 2Π in MPFR
    let rr = Float::with_val(
        320,
        mx::piinc_ext(n, phi, m) - Float::with_val(320, &ra * 2u32),
    );
    let pr = full - 2.0 * a;
    eprintln!(
        "DBG reduced part {pr:e} vs {rr:.20e}: {:.3} ulp ({r})",
        host_tests::ulp::ulp_error(pr, &rr)
    );
}
