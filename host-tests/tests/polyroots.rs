//! Precision tests of elastica-polyroots against MPFR references (host_tests::mp_poly).
//!
//! Reference roots are those of the exact given coefficients (the `f64`/`f32` values the kernel
//! sees), found in MPFR at 320 bits by critical-point isolation and bracketed Newton, a method
//! unrelated to the kernel's. Errors in ulps of the precision under test.
//!
//! Budget per real root: err ≤ 4 ulp + the conditioning bound, where the conditioning bound is the
//! change of the root under relative perturbations of 1 ulp of every coefficient:
//! `min(u Σ|cᵢ||r|ⁱ / |p'(r)|, √(2u Σ/|p''(r)|), ∛(6u Σ/|p'''(r)|))` (u = unit roundoff), in ulps
//! of r. For a well-conditioned root it is below 1 ulp, so the budget is ≈ 4 ulp.

#![allow(clippy::indexing_slicing, clippy::unwrap_used, clippy::panic)]

use elastica_polyroots::{
    cubic_discriminant, cubic_roots, cubic_roots_dd, cubic_roots_with_gaps, quartic_roots,
    quartic_roots_complex, Dd, Error,
};
use elastica_real::Real;
use host_tests::mp_poly::{
    elastica_delta_in_a, elastica_eps, eval, poly_from_factors, random_from_roots, real_roots,
};
use host_tests::rng::Rng;
use host_tests::stats::Stats;
use host_tests::ulp::{ulp_error, ulp_of};
use host_tests::PREC;
use rug::Float;

fn fl(x: f64) -> Float {
    Float::with_val(PREC, x)
}

/// Conditioning bound (ulps of T at r) of root r of exact polynomial c.
fn cond_ulps<T: Real>(c: &[Float], r: &Float) -> f64 {
    let n = c.len() - 1;
    let u = T::EPS.to_f64() / 2.0;
    let (_, sigma) = eval(c, r);
    // derivatives
    let mut d = c.to_vec();
    let mut ders = Vec::new();
    let mut fact = 1.0;
    for k in 1..=3.min(n) {
        d = d
            .iter()
            .take(d.len() - 1)
            .enumerate()
            .map(|(i, ci)| Float::with_val(PREC, ci * ((d.len() - 1 - i) as u32)))
            .collect();
        fact *= k as f64;
        let (v, _) = eval(&d, r);
        ders.push((v.to_f64().abs(), fact));
    }
    let s = sigma.to_f64();
    let mut best = f64::INFINITY;
    for (k, (v, fct)) in ders.iter().enumerate() {
        if *v > 0.0 {
            let b = (fct * u * s / v).powf(1.0 / (k as f64 + 1.0));
            best = best.min(b);
        }
    }
    best / ulp_of::<T>(r).to_f64()
}

struct Outcome {
    errs: Vec<f64>,
    excess: Vec<f64>,
    /// Root counts that differ from the reference with a backward error above 8u.
    count_mismatch: usize,
    /// Root counts that differ, but the computed roots (with their complex pairs) are the exact
    /// roots of a polynomial within normwise relative distance 8u of the input: the number of real
    /// roots is then not determined by the working precision (a cluster below the conditioning
    /// bound). Reported, not failed.
    justified: usize,
    worst: String,
}

/// Normwise relative backward error ‖ĉ − c‖₂/‖c‖₂ of the solver's complete root set, ĉ the
/// coefficients of lead·Π(x − computed roots) in MPFR, in units of u = eps/2.
fn backward_error_u<T: Real>(c: &[T]) -> f64 {
    let (lead, q) = match *c {
        [a, b, cc, d] => (a, quartic_roots_complex(T::ZERO, a, b, cc, d).unwrap()),
        [a, b, cc, d, e] => (a, quartic_roots_complex(a, b, cc, d, e).unwrap()),
        _ => unreachable!(),
    };
    let real: Vec<f64> = q.real.as_slice().iter().map(|x| Real::to_f64(*x)).collect();
    let pairs: Vec<(f64, f64)> = q
        .complex_pairs()
        .iter()
        .map(|(a, b)| (Real::to_f64(*a), Real::to_f64(*b)))
        .collect();
    let chat = poly_from_factors(Real::to_f64(lead), &real, &pairs);
    if chat.len() != c.len() {
        return f64::INFINITY;
    }
    let mut num = Float::with_val(PREC, 0);
    let mut den = Float::with_val(PREC, 0);
    for (x, y) in chat.iter().zip(c.iter()) {
        let d = Float::with_val(PREC, x - fl(Real::to_f64(*y)));
        num += Float::with_val(PREC, &d * &d);
        den += fl(Real::to_f64(*y) * Real::to_f64(*y));
    }
    (num / den).sqrt().to_f64() / (T::EPS.to_f64() / 2.0)
}

impl Outcome {
    fn new() -> Self {
        Outcome {
            errs: vec![],
            excess: vec![],
            count_mismatch: 0,
            justified: 0,
            worst: String::new(),
        }
    }
    /// Compare computed roots with the reference of exact coefficients `c`.
    fn check<T: Real>(&mut self, label: &str, c: &[Float], got: &[T]) {
        let refr = real_roots(c);
        if refr.len() != got.len() {
            let ct: Vec<T> = c.iter().map(|x| to_t::<T>(x)).collect();
            let be = backward_error_u(&ct);
            let justified = be <= 8.0;
            if justified {
                self.justified += 1;
            } else {
                self.count_mismatch += 1;
            }
            if self.count_mismatch + self.justified <= 8 {
                eprintln!(
                    "{label}: count differs: got {:?}, ref {:?}; backward error {be:.2} u{} (coefficients {:?})",
                    got,
                    refr.iter().map(|r| r.to_f64()).collect::<Vec<_>>(),
                    if justified { " (below the precision's resolution)" } else { " FAIL" },
                    ct
                );
            }
            return;
        }
        for (g, r) in got.iter().zip(refr.iter()) {
            let e = ulp_error(*g, r);
            let b = cond_ulps::<T>(c, r);
            let ex = e - b;
            if ex
                > self
                    .excess
                    .iter()
                    .cloned()
                    .fold(f64::NEG_INFINITY, f64::max)
            {
                self.worst = format!(
                    "{label}: got {:?} ref {:.20e} err {e:.2} ulp, cond {b:.2}",
                    g,
                    r.to_f64()
                );
            }
            self.errs.push(e);
            self.excess.push(ex);
        }
    }
    fn report(&self, name: &str) -> (Stats, Stats) {
        // The README table line: "cubic hard f32" -> function "cubic roots", set "hard", f32.
        let words: Vec<&str> = name.split_whitespace().collect();
        if let (Some(f), Some(p)) = (words.first(), words.last()) {
            if words.len() >= 3 && (*p == "f32" || *p == "f64") {
                let set = words[1..words.len() - 1].join(" ");
                host_tests::stats::report(
                    &format!("{f} roots"),
                    p,
                    &set,
                    "ulp rel/root",
                    &self.errs,
                );
            }
        }
        let s = Stats::of(&self.errs);
        let x = Stats::of(&self.excess);
        println!(
            "{name}: err {s}; err−cond max {:.3}; count mismatches {} (+{} within backward error 8u); worst: {}",
            x.max, self.count_mismatch, self.justified, self.worst
        );
        (s, x)
    }
}

fn to_t<T: Real>(x: &Float) -> T {
    host_tests::ulp::round_to::<T>(x)
}

fn exact_t<T: Real>(c: &[T]) -> Vec<Float> {
    c.iter().map(|x| fl(Real::to_f64(*x))).collect()
}

/// −1 or 1 with equal probability.
fn random_sign(rng: &mut Rng) -> f64 {
    if rng.unit() < 0.5 {
        -1.0
    } else {
        1.0
    }
}

fn round_coeffs<T: Real>(c: &[Float]) -> Vec<T> {
    c.iter().map(|x| to_t::<T>(x)).collect()
}

fn solve_t<T: Real>(c: &[T]) -> Result<Vec<T>, Error> {
    match *c {
        [a, b, cc, d] => cubic_roots(a, b, cc, d).map(|r| r.as_slice().to_vec()),
        [a, b, cc, d, e] => quartic_roots(a, b, cc, d, e).map(|r| r.as_slice().to_vec()),
        _ => unreachable!(),
    }
}

/// Random polynomials of degree 3 or 4: half from chosen roots (some complex pairs), half with
/// random coefficients.
fn random_polys<T: Real>(deg: usize, seed: u64, n: usize) -> Outcome {
    let mut rng = Rng::new(seed);
    let mut out = Outcome::new();
    for i in 0..n {
        let c: Vec<T> = if i % 2 == 0 {
            round_coeffs::<T>(&random_from_roots(&mut rng, deg))
        } else {
            (0..=deg).map(|_| T::c(rng.uniform(-1.0, 1.0))).collect()
        };
        match solve_t(&c) {
            Ok(r) => out.check("random", &exact_t(&c), &r),
            Err(e) => panic!("{e:?} for {c:?}"),
        }
    }
    out
}

/// The two precisions' tests of one set: `#[test] fn $f64()` and `fn $f32()` run `$e64` and
/// `$e32` (an [`Outcome`]), report them under "`$label` f64/f32", and assert no root-count
/// mismatch and the 4-ulp budget.
macro_rules! budget_tests {
    ($($f64:ident, $f32:ident, $label:literal: $e64:expr, $e32:expr;)*) => {$(
        #[test]
        fn $f64() {
            assert_budget(&$e64, concat!($label, " f64"));
        }
        #[test]
        fn $f32() {
            assert_budget(&$e32, concat!($label, " f32"));
        }
    )*};
}

fn assert_budget(o: &Outcome, label: &str) {
    let (_, x) = o.report(label);
    assert_eq!(o.count_mismatch, 0);
    assert!(x.max <= 4.0, "excess {}", x.max);
}

budget_tests! {
    cubic_random_f64, cubic_random_f32, "cubic random":
        random_polys::<f64>(3, 1, 4000),
        random_polys::<f32>(3, 2, 4000);
    quartic_random_f64, quartic_random_f32, "quartic random":
        random_polys::<f64>(4, 3, 4000),
        random_polys::<f32>(4, 4, 4000);
}

/// A hard case: leading coefficient, real roots, complex pairs (re, im).
struct Case {
    name: &'static str,
    lead: f64,
    real: &'static [f64],
    pairs: &'static [(f64, f64)],
}

const fn case(name: &'static str, real: &'static [f64], pairs: &'static [(f64, f64)]) -> Case {
    Case {
        name,
        lead: 1.0,
        real,
        pairs,
    }
}

/// 2^-48 as a literal (for the triple-root case).
const TWO_M48: f64 = 3.552713678800501e-15;

/// Quartic hard set, reconstructed for Algorithm 1010's Table 1 (24 cases). Q1–Q13 are the
/// thirteen quartic cases of Flocke's Algorithm 954 test program (roots as published), which
/// Orellana & De Michele's table contains; Q14–Q19 are the further cases the issue quotes from
/// that table; Q20–Q24 are added here in the same spirit (exact double pairs, a near-double
/// pair, tiny and huge pairs together). The polynomial given to the solver is the one built from
/// these roots and rounded to the precision; the reference is MPFR on that rounded polynomial.
const QUARTIC_HARD: &[Case] = &[
    case("Q1 1e9,1e6,1e3,1", &[1e9, 1e6, 1e3, 1.0], &[]),
    case("Q2 1.003..1.000", &[1.003, 1.002, 1.001, 1.0], &[]),
    case(
        "Q3 1e80,-1e74,-1e76,-1e77",
        &[1e80, -1e74, -1e76, -1e77],
        &[],
    ),
    case("Q4 1e14,2,1,-1", &[1e14, 2.0, 1.0, -1.0], &[]),
    case("Q5 1e7,1,-1,-2e7", &[1e7, 1.0, -1.0, -2e7], &[]),
    case("Q6 1e7,-1e6,1±i", &[1e7, -1e6], &[(1.0, 1.0)]),
    case("Q7 -4,-7,-1e6±1e5i", &[-4.0, -7.0], &[(-1e6, 1e5)]),
    case("Q8 1e8,11,1e3±i", &[1e8, 11.0], &[(1e3, 1.0)]),
    case("Q9 1e7±1e6i,1±2i", &[], &[(1e7, 1e6), (1.0, 2.0)]),
    case("Q10 1e4±3i,-7±1e3i", &[], &[(1e4, 3.0), (-7.0, 1e3)]),
    case(
        "Q11 1.002±4.998i,1.001±5.001i",
        &[],
        &[(1.002, 4.998), (1.001, 5.001)],
    ),
    case("Q12 1e3±3i,1e3±i", &[], &[(1e3, 3.0), (1e3, 1.0)]),
    case("Q13 2±1e4i,1±1e3i", &[], &[(2.0, 1e4), (1.0, 1e3)]),
    case("Q14 2.003,2.002,2.001,2", &[2.003, 2.002, 2.001, 2.0], &[]),
    case("Q15 1e53,1e50,1e49,1e47", &[1e53, 1e50, 1e49, 1e47], &[]),
    case("Q16 quadruple 1000", &[1e3, 1e3, 1e3, 1e3], &[]),
    case(
        "Q17 triple 1000, 1000(1+2^-48)",
        &[1e3, 1e3, 1e3, 1e3 * (1.0 + TWO_M48)],
        &[],
    ),
    case("Q18 1e16±1e7i,1±0.1i", &[], &[(1e16, 1e7), (1.0, 0.1)]),
    case("Q19 1e154,1e152,10,1", &[1e154, 1e152, 10.0, 1.0], &[]),
    case("Q20 double pairs 3,3,-1,-1", &[3.0, 3.0, -1.0, -1.0], &[]),
    case("Q21 double 0.5, 2, -7", &[0.5, 0.5, 2.0, -7.0], &[]),
    case(
        "Q22 near-double 1,1+2^-20,5,6",
        &[1.0, 1.0 + 9.5367431640625e-7, 5.0, 6.0],
        &[],
    ),
    case(
        "Q23 1e-30,1e-20,1e20,1e30",
        &[1e-30, 1e-20, 1e20, 1e30],
        &[],
    ),
    case("Q24 ±1e-5i with 1e5,-1e5", &[1e5, -1e5], &[(0.0, 1e-5)]),
];

/// Cubic hard set: Flocke's nine cubic cases, Boost #757, and tiny leading coefficients.
const CUBIC_HARD: &[Case] = &[
    case("C1 1,1e7,1e14", &[1.0, 1e7, 1e14], &[]),
    case("C2 1,1.000001,1.000002", &[1.0, 1.000001, 1.000002], &[]),
    case("C3 1e80,1e77,-1e81", &[1e80, 1e77, -1e81], &[]),
    case("C4 1,-1,-1e24", &[1.0, -1.0, -1e24], &[]),
    case("C5 1e14,1e14,-1", &[1e14, 1e14, -1.0], &[]),
    case("C6 1e5,1e5±i", &[1e5], &[(1e5, 1.0)]),
    case("C7 1,1±1e7i", &[1.0], &[(1.0, 1e7)]),
    case("C8 1,1e7±i", &[1.0], &[(1e7, 1.0)]),
    case("C9 -1e14,1±i", &[-1e14], &[(1.0, 1.0)]),
    case("C10 double 1, 4", &[1.0, 1.0, 4.0], &[]),
    case("C11 triple 0.75", &[0.75, 0.75, 0.75], &[]),
    case("C12 double -3 and 1e-8", &[-3.0, -3.0, 1e-8], &[]),
];

fn run_hard<T: Real>(cases: &[Case], deg: usize) -> Outcome {
    let mut out = Outcome::new();
    for cs in cases {
        let exactc = poly_from_factors(cs.lead, cs.real, cs.pairs);
        assert_eq!(exactc.len(), deg + 1, "{}", cs.name);
        let c = round_coeffs::<T>(&exactc);
        if c.iter().any(|x| !x.is_finite()) {
            println!(
                "{}: coefficients overflow {:?}, skipped",
                cs.name,
                T::MANTISSA_DIGITS
            );
            continue;
        }
        let r = solve_t(&c).unwrap();
        let before = out.errs.len();
        out.check(cs.name, &exact_t(&c), &r);
        let e = out.errs[before..].iter().cloned().fold(0.0, f64::max);
        let x = out.excess[before..]
            .iter()
            .cloned()
            .fold(f64::NEG_INFINITY, f64::max);
        println!(
            "  {:<34} roots {:?}  max err {e:.2} ulp, err−cond {x:.2}",
            cs.name, r
        );
    }
    out
}

budget_tests! {
    quartic_hard_f64, quartic_hard_f32, "quartic hard":
        run_hard::<f64>(QUARTIC_HARD, 4),
        run_hard::<f32>(QUARTIC_HARD, 4);
    cubic_hard_f64, cubic_hard_f32, "cubic hard":
        run_hard::<f64>(CUBIC_HARD, 3),
        run_hard::<f32>(CUBIC_HARD, 3);
}

/// Public failures of other solvers.
fn public_failures<T: Real>() -> Outcome {
    let mut out = Outcome::new();
    let mut go = |name: &str, c: Vec<f64>| {
        let ct: Vec<T> = c.iter().map(|&x| T::c(x)).collect();
        let r = solve_t(&ct).unwrap();
        println!("  {name:<40} {:?}", r);
        out.check(name, &exact_t(&ct), &r);
    };
    // Boost #757: Boost returned −3413.62 twice; the roots are one real root near −9999.98
    // and a pair near −0.01 (the small quadratic 10000x² + 200x + 1 is a perfect square).
    go(
        "boost757 cubic(1,1e4,200,1)",
        vec![1.0, 10000.0, 200.0, 1.0],
    );
    // Tiny leading coefficient: one huge root ≈ 2.5e16 and the quadratic's two.
    go("lead -4.04e-17 cubic", vec![-4.04e-17, 1.0, -3.0, 2.0]);
    go("lead -4.04e-17 cubic b", vec![-4.04e-17, 0.3, 0.7, -0.9]);
    // Quartics with leading coefficient 3.07e-8.
    go("lead 3.07e-8 quartic", vec![3.07e-8, 1.0, -3.0, 3.0, -1.0]);
    go("lead 3.07e-8 quartic b", vec![3.07e-8, -0.5, 0.1, 2.0, 1.5]);
    out
}

budget_tests! {
    public_failures_f64, public_failures_f32, "public failures":
        public_failures::<f64>(),
        public_failures::<f32>();
}

/// Exactly representable multiple roots stay multiple under scaling of coefficients and of x,
/// and the roots are bit-identical / exactly scaled.
fn scaling_invariance<T: Real>() -> (usize, usize) {
    let cubics: &[&[f64]] = &[
        &[1.0, 1.0, 4.0],
        &[-3.0, -3.0, 0.5],
        &[0.75, 0.75, 0.75],
        &[1.0, 2.0, 3.0],
        &[5.0, 5.0, -0.125],
    ];
    let quartics: &[&[f64]] = &[
        &[1.0, 1.0, 2.0, 3.0],
        &[3.0, 3.0, -1.0, -1.0],
        &[2.0, 2.0, 2.0, -5.0],
        &[7.0, 7.0, 7.0, 7.0],
        &[1.0, 2.0, 3.0, 4.0],
        &[-0.5, -0.5, 6.0, 6.0],
    ];
    let mut checked = 0usize;
    let mut fails = 0usize;
    let mut run = |roots: &[f64]| {
        let base = poly_from_factors(1.0, roots, &[]);
        let c0 = round_coeffs::<T>(&base);
        let r0 = solve_t(&c0).unwrap();
        // multiplicity: exact coefficients here (small dyadic roots)
        let want: Vec<T> = {
            let mut v: Vec<T> = roots.iter().map(|&x| T::c(x)).collect();
            v.sort_by(|a, b| a.partial_cmp(b).unwrap());
            v
        };
        if r0 != want {
            fails += 1;
            eprintln!("multiplicity/values: roots {roots:?} got {r0:?}");
        }
        // f64: up to 2^±300, across the 2^±100 threshold where the solvers switch to explicit
        // balancing; f32: 2^±40 (threshold 2^±10). Both paths must agree bit for bit.
        let kmax: i32 = if T::MANTISSA_DIGITS > 24 { 300 } else { 40 };
        for k in (-kmax..=kmax).step_by(5) {
            // coefficients × 2^k: bit-identical roots
            let ck: Vec<T> = c0.iter().map(|x| x.scalbn(k)).collect();
            let rk = solve_t(&ck).unwrap();
            checked += 1;
            if rk != r0 {
                fails += 1;
                eprintln!("coef scale 2^{k}: {rk:?} vs {r0:?}");
            }
            // x × 2^k: c_i → c_i 2^{-ik} (i = power of x), roots × 2^k exactly
            let n = c0.len() - 1;
            let kk = k / if T::MANTISSA_DIGITS > 24 { 20 } else { 5 };
            let cx: Vec<T> = c0
                .iter()
                .enumerate()
                .map(|(j, x)| x.scalbn(-((n - j) as i32) * kk))
                .collect();
            let rx = solve_t(&cx).unwrap();
            let want: Vec<T> = r0.iter().map(|x| x.scalbn(kk)).collect();
            checked += 1;
            if rx != want {
                fails += 1;
                eprintln!("x scale 2^{kk}: {rx:?} vs {want:?}");
            }
        }
    };
    for r in cubics {
        run(r);
    }
    for r in quartics {
        run(r);
    }
    (checked, fails)
}

#[test]
fn scaling_and_multiplicity_f64() {
    let (n, f) = scaling_invariance::<f64>();
    println!("scaling f64: {n} checks, {f} failures");
    assert_eq!(f, 0);
}

#[test]
fn scaling_and_multiplicity_f32() {
    let (n, f) = scaling_invariance::<f32>();
    println!("scaling f32: {n} checks, {f} failures");
    assert_eq!(f, 0);
}

/// Ferrari's spurious real roots in f32: a complex pair close to the real axis.
#[test]
fn no_spurious_real_roots_f32() {
    let mut rng = Rng::new(7);
    let mut out = Outcome::new();
    for _ in 0..2000 {
        let (re, im) = (rng.uniform(-3.0, 3.0), rng.log_uniform(1e-3, 1e-1));
        let r1 = rng.uniform(-5.0, 5.0);
        let r2 = rng.uniform(-5.0, 5.0);
        let c = round_coeffs::<f32>(&poly_from_factors(1.0, &[r1, r2], &[(re, im)]));
        let r = solve_t(&c).unwrap();
        out.check("near-axis pair f32", &exact_t(&c), &r);
    }
    assert_budget(&out, "near-axis complex pair f32");
}

/// Discriminant: exact zeros are zero; otherwise compare with MPFR.
#[test]
fn discriminant() {
    assert_eq!(cubic_discriminant(1.0f64, -6.0, 9.0, -4.0).unwrap(), 0.0);
    assert_eq!(
        cubic_discriminant(1.0f32, -2.25, 1.6875, -0.421875).unwrap(),
        0.0
    );
    assert_eq!(
        cubic_discriminant(f64::NAN, 1.0, 1.0, 1.0),
        Err(Error::NotFinite)
    );
    let mut rng = Rng::new(11);
    let mut errs = vec![];
    for _ in 0..2000 {
        let c: Vec<f64> = (0..4).map(|_| rng.uniform(-2.0, 2.0)).collect();
        let d = cubic_discriminant(c[0], c[1], c[2], c[3]).unwrap();
        let [a, b, cc, dd] = [fl(c[0]), fl(c[1]), fl(c[2]), fl(c[3])];
        let m = |x: &Float, y: &Float| Float::with_val(PREC, x * y);
        let refd = m(&m(&b, &b), &m(&cc, &cc))
            - m(&m(&a, &cc), &m(&cc, &cc)) * 4u32
            - m(&m(&b, &b), &m(&b, &dd)) * 4u32
            - m(&m(&a, &a), &m(&dd, &dd)) * 27u32
            + m(&m(&a, &b), &m(&cc, &dd)) * 18u32;
        let refd = Float::with_val(PREC, refd);
        errs.push(ulp_error(d, &refd));
    }
    let s = Stats::of(&errs);
    println!("discriminant f64 random: {s}");
    assert!(s.max <= 2.0);
}

// ---------------------------------------------------------------------------------------------
// The elastica cubic p3(u) = −(u³ + ε2u² + ε1u + ε0) (paper eq. 2.26–2.27) near its singular sets.

/// ε3..ε0 as double-words from exact (λ, tP, a): the products are exact, the sums nearly so.
fn eps_dd(l: f64, t: f64, a: f64) -> [Dd<f64>; 4] {
    let l2 = Dd::prod(l, l);
    let e2 = l2.sub_accurate(Dd::new(2.0 * a));
    let lt4 = Dd::prod(l, t).scalbn(2);
    let l2a2 = l2.mul(Dd::new(a)).scalbn(1);
    let a2 = Dd::prod(a, a);
    let e1 = lt4
        .sub_accurate(l2a2)
        .add_accurate(a2)
        .sub_accurate(Dd::new(4.0));
    let q = Dd::prod(l, a).sub_accurate(Dd::new(2.0 * t));
    let e0 = q.mul(q);
    [Dd::new(1.0), e2, e1, e0]
}

fn eps_plain<T: Real>(l: T, t: T, a: T) -> [T; 4] {
    let q = l * a - T::TWO * t;
    [
        T::ONE,
        l * l - T::TWO * a,
        T::c(4.0) * l * t - T::TWO * l * l * a + a * a - T::c(4.0),
        q * q,
    ]
}

/// Largest real root of Δ(a) for (λ, tP), i.e. a_Min away from tP = λ (paper eq. 3.8).
fn a_min_ref(l: f64, t: f64) -> Float {
    let d = elastica_delta_in_a(l, t);
    real_roots(&d).pop().unwrap()
}

struct Elastica {
    name: String,
    l: f64,
    t: f64,
    a: f64,
}

fn elastica_points() -> Vec<Elastica> {
    let mut v = vec![];
    let dists: Vec<f64> = (2..=15).map(|k| 10f64.powi(-k)).collect();
    // Helices: a → a_Min(λ, tP) from above.
    for &(l, t) in &[(0.3, 0.7), (1.0, -0.5), (-1.2, 0.4), (2.5, 1.0)] {
        let am = a_min_ref(l, t);
        for &d in &dists {
            let a = Float::with_val(
                PREC,
                &am + Float::with_val(PREC, d) * (1.0 + am.to_f64().abs()),
            );
            v.push(Elastica {
                name: format!("helix l={l} t={t} d={d:e}"),
                l,
                t,
                a: a.to_f64(),
            });
        }
    }
    // Homoclinic: λ = tP, a = 2 + δ and tP = λ + δ, a = 2 (u1 = u2 = 0 at δ = 0).
    for &l in &[0.5, 1.0, -1.5] {
        for &d in &dists {
            v.push(Elastica {
                name: format!("homoclinic a=2+d l=tP={l} d={d:e}"),
                l,
                t: l,
                a: 2.0 + d,
            });
            v.push(Elastica {
                name: format!("homoclinic tP=l+d l={l} d={d:e}"),
                l,
                t: l + d,
                a: 2.0,
            });
        }
    }
    // Straight rods: a = −2, tP = −λ gives u2 = u3 = 0.
    for &l in &[0.5, 1.25, -2.0] {
        for &d in &dists {
            v.push(Elastica {
                name: format!("straight tP=-l+d l={l} d={d:e}"),
                l,
                t: -l + d,
                a: -2.0,
            });
            v.push(Elastica {
                name: format!("straight a=-2+d l={l} d={d:e}"),
                l,
                t: -l,
                a: -2.0 + d,
            });
        }
    }
    v
}

/// Relative error in ulps of f64 (for gaps and u3), infinite if the reference is zero but the
/// value is not.
fn rel_ulps(x: f64, r: &Float) -> f64 {
    if r.is_zero() {
        return if x == 0.0 { 0.0 } else { f64::INFINITY };
    }
    ulp_error(x, r)
}

#[test]
fn elastica_cubic_near_singular_sets() {
    let pts = elastica_points();
    let mut e_dd = vec![];
    let mut e_plain = vec![];
    let mut plain = Outcome::new();
    let mut worst = (0.0, String::new());
    for p in &pts {
        let refc = elastica_eps(p.l, p.t, p.a);
        let rr = real_roots(&refc);
        if rr.len() != 3 {
            continue;
        }
        let g21 = Float::with_val(PREC, &rr[1] - &rr[0]);
        let g32 = Float::with_val(PREC, &rr[2] - &rr[1]);
        // double-word coefficient path
        let w = cubic_roots_dd(eps_dd(p.l, p.t, p.a)).unwrap();
        let r = w.roots.as_slice();
        assert_eq!(r.len(), 3, "{}: {:?}", p.name, r);
        let g = w.gaps();
        let errs = [
            rel_ulps(g[0], &g21),
            rel_ulps(g[1], &g32),
            rel_ulps(r[2], &rr[2]),
        ];
        let m = errs.iter().cloned().fold(0.0, f64::max);
        if m > worst.0 {
            worst = (
                m,
                format!("{}: gaps {:?} u3 {:?} errs {errs:?}", p.name, g, r[2]),
            );
        }
        e_dd.extend_from_slice(&errs);
        // plain path (ε rounded to f64): judged by conditioning in ε
        let c = eps_plain(p.l, p.t, p.a);
        let wp = cubic_roots_with_gaps(c[0], c[1], c[2], c[3]).unwrap();
        let cex = exact_t(&c);
        if wp.roots.len() == 3 {
            // against the exact (λ, tP, a): what a caller that rounds ε gets (information only)
            e_plain.push(ulp_error(wp.roots.as_slice()[2], &rr[2]));
        }
        // the solver itself, on the rounded ε it was given
        plain.check(&p.name, &cex, wp.roots.as_slice());
    }
    let s = Stats::of(&e_dd);
    println!(
        "elastica p3, double-word ε: gaps and u3 vs rug (ulps): {s}; worst {}",
        worst.1
    );
    let sp = Stats::of(&e_plain);
    println!("elastica p3, ε rounded to f64 first: u3 vs exact (λ,tP,a): {sp} (information: the rounding of ε dominates)");
    let (_, xp) = plain.report("elastica p3, ε rounded: solver vs its own input");
    assert!(s.max <= 8.0, "double-word path: {}", s.max);
    assert_eq!(plain.count_mismatch, 0);
    assert!(xp.max <= 4.0);
}

/// Appendix D: the quartic Δ(a); its largest real root is a_Min.
#[test]
fn elastica_delta_quartic() {
    let mut out = Outcome::new();
    let mut rng = Rng::new(5);
    for i in 0..400 {
        let (l, t) = if i % 10 == 0 {
            let l = rng.uniform(-1.9, 1.9);
            (l, l) // tP = λ: double root a = 2
        } else {
            (rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0))
        };
        let d = elastica_delta_in_a(l, t);
        let c = round_coeffs::<f64>(&d);
        let r = solve_t(&c).unwrap();
        out.check("delta(a)", &exact_t(&c), &r);
    }
    assert_budget(&out, "elastica Δ(a) quartic f64");
}

/// `cubic_roots_with_gaps`: exact-coefficient cubics with a close pair r, r(1 + 2^-k) and a third
/// root; the differences are compared with the exact ones in ulps of the difference itself.
#[test]
fn gaps_of_close_pairs() {
    let mut errs = vec![];
    for &r in &[1.0f64, -3.0, 0.375, 1024.0] {
        for &r3 in &[5.0f64, -2.0, 1e-3] {
            for k in 8..=24 {
                // r(1 + 2^-k) has ≤ 25 significant bits: the coefficients stay exact in f64.
                let r2 = r * (1.0 + (-(k as f64)).exp2());
                let c = poly_from_factors(1.0, &[r, r2, r3], &[]);
                let ct: Vec<f64> = c.iter().map(|x| x.to_f64()).collect();
                if c.iter().zip(&ct).any(|(x, y)| *x != *y) {
                    continue; // not exact in f64
                }
                let w = cubic_roots_with_gaps(ct[0], ct[1], ct[2], ct[3]).unwrap();
                let mut sorted = [r, r2, r3];
                sorted.sort_by(|a, b| a.partial_cmp(b).unwrap());
                assert_eq!(w.roots.len(), 3);
                let g = w.gaps();
                let g21 = Float::with_val(PREC, fl(sorted[1]) - fl(sorted[0]));
                let g32 = Float::with_val(PREC, fl(sorted[2]) - fl(sorted[1]));
                let (e1, e2) = (ulp_error(g[0], &g21), ulp_error(g[1], &g32));
                if e1.max(e2) > 8.0 {
                    println!("  gap err {e1:.1} {e2:.1} for roots {sorted:?}: gaps {g:?}");
                }
                errs.push(e1);
                errs.push(e2);
            }
        }
    }
    let s = Stats::of(&errs);
    println!("cubic gaps, exact coefficients, pairs 2^-8..2^-24 apart: {s}");
    assert!(s.n > 50);
    assert!(s.max <= 4.0, "{s}");
}

/// Complex pairs of the quartic (and of a cubic through c4 = 0) on the hard cases with exact
/// complex roots (f64): relative error of re + i·im against the chosen roots, and of the count.
#[test]
fn quartic_complex_pairs() {
    let mut errs = vec![];
    for cs in QUARTIC_HARD.iter().chain(CUBIC_HARD.iter()) {
        if cs.pairs.is_empty() {
            continue;
        }
        let exactc = poly_from_factors(cs.lead, cs.real, cs.pairs);
        let c: Vec<f64> = round_coeffs::<f64>(&exactc);
        let q = if c.len() == 5 {
            quartic_roots_complex(c[0], c[1], c[2], c[3], c[4]).unwrap()
        } else {
            quartic_roots_complex(0.0, c[0], c[1], c[2], c[3]).unwrap()
        };
        let got = q.complex_pairs();
        println!("  {:<34} pairs {:?}", cs.name, got);
        if got.len() != cs.pairs.len() {
            continue; // a pair at the resolution limit became real (checked by the real tests)
        }
        for &(re, im) in cs.pairs {
            let best = got
                .iter()
                .map(|&(gr, gi)| ((gr - re).hypot(gi - im)) / re.hypot(im))
                .fold(f64::INFINITY, f64::min);
            errs.push(best);
        }
    }
    let s = Stats::of(&errs);
    println!("complex pairs: relative error of the pair vs the chosen roots: {s}");
    assert!(s.n >= 10);
    // The pairs of these cases are well conditioned except Q11/Q12 (two close pairs).
    assert!(s.p99 <= 1e-6, "{s}");
}

/// The per-root backward error that the fuzz property `polyroots` asserts
/// (fuzz/props/src/polyroots.rs): |p(x)| / (eps·Σ|cᵢ||x|ⁱ) of each returned root x of the exact
/// coefficients the solver was given, p in MPFR. Budget 2d = 8 (Wilkinson: x is a root of a
/// polynomial within 8 eps componentwise of the input; a correctly rounded root has up to d/2).
const BACKWARD_BUDGET_EPS: f64 = 8.0;

fn root_backward_eps<T: Real>(c: &[T], x: T) -> f64 {
    let (v, s) = eval(&exact_t(c), &fl(Real::to_f64(x)));
    let r = Float::with_val(PREC, v.abs_ref()) / s;
    r.to_f64() / T::EPS.to_f64()
}

/// A set checked by backward error per root, root count against MPFR (a differing count only
/// where the whole root set is within 8u normwise, as [`Outcome`] does) and the forward error
/// budget of the other sets.
fn assert_backward_set<T: Real>(label: &str, polys: &[Vec<T>]) {
    assert!(!polys.is_empty());
    let mut out = Outcome::new();
    let mut worst = (0.0f64, String::new());
    let mut be = vec![];
    for c in polys {
        let r = solve_t(c).unwrap_or_else(|e| panic!("{e:?} for {c:?}"));
        for &x in &r {
            let b = root_backward_eps(c, x);
            if b > worst.0 {
                worst = (b, format!("root {x:?} of {c:?}"));
            }
            be.push(b);
        }
        out.check(label, &exact_t(c), &r);
    }
    let s = Stats::of(&be);
    println!(
        "{label}: {} polynomials, backward error per root (eps) {s}; worst {}",
        polys.len(),
        worst.1
    );
    assert!(s.n > 0);
    assert!(
        s.max <= BACKWARD_BUDGET_EPS,
        "{label}: backward error {:.2} eps > {BACKWARD_BUDGET_EPS}: {}",
        s.max,
        worst.1
    );
    assert_budget(&out, label);
}

/// Four roots clustered at a centre x0 (4 and log-uniform in ±[1e-3, 1e3]): half lead·(x − x0)⁴
/// rounded and each coefficient perturbed by a relative amount log-uniform in [eps, 2^-6] (the
/// shape of the fuzz findings: the cluster splits by the fourth root of the perturbation), half
/// from four roots x0(1 + δᵢ), |δᵢ| ≤ ρ, ρ log-uniform in [eps^(1/2), 2^-6].
fn fourfold_clusters<T: Real>(seed: u64, n: usize) -> Vec<Vec<T>> {
    let mut rng = Rng::new(seed);
    (0..n)
        .map(|i| {
            let x0 = if i % 4 == 0 {
                4.0
            } else {
                let s = random_sign(&mut rng);
                s * rng.log_uniform(1e-3, 1e3)
            };
            let lead = rng.log_uniform(1e-2, 1e2);
            cluster_poly::<T>(&mut rng, lead, x0, 4, None, i % 2 == 0)
        })
        .collect()
}

/// A quartic with `k` roots clustered at x0 and the root `far` where given (leading coefficient
/// `lead`): where `perturb_coefficients`, the coefficients of the exact cluster rounded and
/// each perturbed by a relative amount ±[eps, 2^-6] (log-uniform, random sign), otherwise the
/// rounded coefficients of the roots x0(1 + δᵢ), |δᵢ| ≤ ρ, ρ log-uniform in [eps^(1/2), 2^-6].
fn cluster_poly<T: Real>(
    rng: &mut Rng,
    lead: f64,
    x0: f64,
    k: usize,
    far: Option<f64>,
    perturb_coefficients: bool,
) -> Vec<T> {
    let eps = T::EPS.to_f64();
    if perturb_coefficients {
        let mut r = vec![x0; k];
        r.extend(far);
        let c = round_coeffs::<T>(&poly_from_factors(lead, &r, &[]));
        c.iter()
            .map(|&x| {
                let s = random_sign(rng);
                let d = s * rng.log_uniform(eps, 1.0 / 64.0);
                T::c(Real::to_f64(x) * (1.0 + d))
            })
            .collect()
    } else {
        let rho = rng.log_uniform(eps.sqrt(), 1.0 / 64.0);
        let mut r: Vec<f64> = (0..k)
            .map(|_| x0 * (1.0 + rng.uniform(-rho, rho)))
            .collect();
        r.extend(far);
        round_coeffs::<T>(&poly_from_factors(lead, &r, &[]))
    }
}

/// Coefficients with random signs and magnitudes 2^u, u uniform in [−e/8, e/8] (e = 1024 f64,
/// 128 f32): every spread up to the fuzz property's checked domain 2^(e/4), including the
/// Newton polygons with isolated extreme roots of the fuzz findings (c3, c1 ≫ c4, c2, c0).
/// Every fourth polynomial has |c4|, |c2|, |c0| near 1 and |c3|, |c1| at 2^(e/8)·[2^-8, 1].
fn wide_spread<T: Real>(seed: u64, n: usize) -> Vec<Vec<T>> {
    let mut rng = Rng::new(seed);
    let l = if T::MANTISSA_DIGITS > 24 { 128.0 } else { 16.0 };
    (0..n)
        .map(|i| {
            (0..5)
                .map(|j| {
                    let s = random_sign(&mut rng);
                    let u = if i % 4 == 0 {
                        if j % 2 == 1 {
                            rng.uniform(l - 8.0, l)
                        } else {
                            rng.uniform(-1.0, 1.0)
                        }
                    } else {
                        rng.uniform(-l, l)
                    };
                    T::c(s * u.exp2())
                })
                .collect()
        })
        .collect()
}

/// Three roots clustered at x0 (perturbed as in [`fourfold_clusters`]) and one more root at
/// x0·k, k log-uniform in ±[2^-6, 2^6]: the cluster off the centroid.
fn threefold_clusters<T: Real>(seed: u64, n: usize) -> Vec<Vec<T>> {
    let mut rng = Rng::new(seed);
    (0..n)
        .map(|i| {
            let s = random_sign(&mut rng);
            let x0 = s * rng.log_uniform(1e-3, 1e3);
            let s = random_sign(&mut rng);
            let far = x0 * s * rng.log_uniform(1.0 / 64.0, 64.0);
            let lead = rng.log_uniform(1e-2, 1e2);
            cluster_poly::<T>(&mut rng, lead, x0, 3, Some(far), i % 2 == 0)
        })
        .collect()
}

/// Even-dominant quartics: |c4|, |c0| = 2^u, u uniform in [−4, 4], c2 the same or 2^-(e/8)·that
/// (every other polynomial), and odd coefficients c3, c1 at 2^-u, u uniform in [e/16, e/8]
/// (e = 1024 f64, 128 f32): all four roots near |c0/c4|^(1/4), the odd terms negligible there,
/// the factorization's α's tiny (the fuzz finding of 1000x⁴ + 3.3e-57x³ − 2.3e-37x² + 1e-18x − 4).
fn even_dominant<T: Real>(seed: u64, n: usize) -> Vec<Vec<T>> {
    let mut rng = Rng::new(seed);
    let l = if T::MANTISSA_DIGITS > 24 { 128.0 } else { 16.0 };
    (0..n)
        .map(|i| {
            let mut sgn = || random_sign(&mut rng);
            let (s4, s3, s2, s1, s0) = (sgn(), sgn(), sgn(), sgn(), sgn());
            let c2 = if i % 2 == 0 {
                rng.uniform(-4.0, 4.0)
            } else {
                -rng.uniform(l / 2.0, l)
            };
            [
                s4 * rng.uniform(-4.0, 4.0).exp2(),
                s3 * (-rng.uniform(l / 2.0, l)).exp2(),
                s2 * c2.exp2(),
                s1 * (-rng.uniform(l / 2.0, l)).exp2(),
                s0 * rng.uniform(-4.0, 4.0).exp2(),
            ]
            .iter()
            .map(|&x| T::c(x))
            .collect()
        })
        .collect()
}

/// Two pairs far apart (a Newton-polygon vertex at c2): a small real pair x0(1 ± δ), |x0| in
/// [1/2, 2], δ log-uniform in [eps^(1/2), 2^-4] (or a complex pair x0 ± i·δx0), and a large
/// pair at R = 2^u, u uniform in [e/64, e/16] (e = 1024 f64, 128 f32), real ±R·(1, k) or complex
/// (the fuzz finding 4.9e-33x⁴ + 4.9e-33x³ − x² − 2x − 1, a close pair at −1 next to ±1.4e16).
fn pairs_apart<T: Real>(seed: u64, n: usize) -> Vec<Vec<T>> {
    let mut rng = Rng::new(seed);
    let eps = T::EPS.to_f64();
    let l = if T::MANTISSA_DIGITS > 24 { 128.0 } else { 16.0 };
    (0..n)
        .map(|i| {
            let s = random_sign(&mut rng);
            let x0 = s * rng.log_uniform(0.5, 2.0);
            let d = rng.log_uniform(eps.sqrt(), 1.0 / 16.0);
            let big = rng.uniform(l / 8.0, l / 2.0).exp2();
            let k = random_sign(&mut rng) * rng.log_uniform(0.5, 2.0);
            let mut real = vec![];
            let mut pairs = vec![];
            if i % 3 == 2 {
                pairs.push((x0, d * x0.abs()));
            } else {
                real.extend([x0 * (1.0 - d), x0 * (1.0 + d)]);
            }
            if i % 2 == 1 {
                pairs.push((big * k * 0.5, big));
            } else {
                real.extend([big, big * k]);
            }
            let lead = rng.log_uniform(1e-2, 1e2);
            round_coeffs::<T>(&poly_from_factors(lead, &real, &pairs))
        })
        .collect()
}

/// An extreme root beside a near-double pair and a simple root (the fuzz finding
/// 2x⁴ − 1.1e52x³ − 1.7e52x² + 1.0e38x + 5.7e51, roots 5.7e51, −1 ± 4.2e-9i and 0.5): the pair
/// x0(1 ± δ) or x0 ± iδx0 (every third polynomial), |x0| in [1/2, 2], δ log-uniform in
/// [eps, 16√eps] (after rounding the coefficients the pair may be real or complex), the simple
/// root −x0/2 (odd polynomials: the symmetric functions of the three small roots cancel in c1,
/// as in the finding) or x0·k, k log-uniform in ±[1/4, 4], and the extreme root ±2^u (or the
/// tiny root ±2^-u, every fourth polynomial), u uniform in [e/16, e/4 − 8] (e = 1024 f64, 128
/// f32). The factor refinement can settle on a spurious
/// factorization there (the terms of b = α1α2 + β1 + β2 cancel), the extreme root is split
/// off, and the cubic left by deflation holds the near-double pair.
fn isolated_near_double<T: Real>(seed: u64, n: usize) -> Vec<Vec<T>> {
    let mut rng = Rng::new(seed);
    let eps = T::EPS.to_f64();
    (0..n)
        .map(|i| {
            let mut sgn = || random_sign(&mut rng);
            let (s0, s1, s2) = (sgn(), sgn(), sgn());
            let x0 = s0 * rng.log_uniform(0.5, 2.0);
            let d = rng.log_uniform(eps, 16.0 * eps.sqrt());
            let x1 = if i % 2 == 1 {
                -x0 * 0.5
            } else {
                x0 * s1 * rng.log_uniform(0.25, 4.0)
            };
            let far = extreme_root::<T>(&mut rng, s2, i % 4 == 3);
            let (real, pairs) = if i % 3 == 2 {
                (vec![x1, far], vec![(x0, d * x0.abs())])
            } else {
                (vec![x0 * (1.0 - d), x0 * (1.0 + d), x1, far], vec![])
            };
            let lead = rng.log_uniform(1e-2, 1e2);
            round_coeffs::<T>(&poly_from_factors(lead, &real, &pairs))
        })
        .collect()
}

/// The extreme root of the isolated families: sign·2^u, or sign·2^-u where `tiny`, with u
/// uniform in [e/16, e/4 − 8] (e = 1024 f64, 128 f32).
fn extreme_root<T: Real>(rng: &mut Rng, sign: f64, tiny: bool) -> f64 {
    let e = if T::MANTISSA_DIGITS > 24 {
        1024.0
    } else {
        128.0
    };
    let u = rng.uniform(e / 16.0, e / 4.0 - 8.0);
    sign * if tiny { -u } else { u }.exp2()
}

/// Members of [`isolated_near_double`]'s family where the factorization fails and the split of
/// the extreme root decides (the fuzz finding `quartic-wide-spread-f64-4` and eight polynomials
/// of that construction in f64 arithmetic with the simple root −x0/2; beyond f32's range).
const ISOLATED_NEAR_DOUBLE_F64: [[f64; 5]; 9] = [
    [
        2.0000000000000036,
        -1.1489399359438541e52,
        -1.723409903915773e52,
        1.0204636566369737e38,
        5.744699679719291e51,
    ],
    [
        0.11345310780050623,
        -1.7855715097017963e38,
        -2.884659866920411e38,
        -0.07087037292110068,
        1.1153869754927452e38,
    ],
    [
        0.021696564979840884,
        -1.600599061282203e55,
        1.6660331783107942e55,
        0.0036248536147473385,
        -2.674127124934659e54,
    ],
    [
        0.9681675571889642,
        3.686739308601769e62,
        8.97528212370132e62,
        -2.069492185051915,
        -7.880534862816027e62,
    ],
    [
        0.5055682145611006,
        2.433469163889707e47,
        4.422162624598946e47,
        -0.44947193104757804,
        -2.1634589610974313e47,
    ],
    [
        0.011811668803505463,
        5.954800285638792e31,
        8.774134372681803e31,
        -0.005597817430109157,
        -2.822114756712023e31,
    ],
    [
        0.72768757043794,
        -2.8510173194055473e62,
        -2.323081337731657e62,
        -0.058322329902027105,
        2.2850187280056635e61,
    ],
    [
        4.2122149454539946,
        -3.3793896421235887e44,
        -5.1131837880303884e44,
        -2.161554329822524,
        1.7341789076963462e44,
    ],
    [
        7.656729793939173,
        1.915408754626454e41,
        5.664853079082477e41,
        -29.34412041133672,
        -7.340729873630656e41,
    ],
];

/// An extreme root beside an exact double root x0 and the simple root −2x0 (the fuzz finding
/// −4x⁴ − 4.2e42x³ + 12x² + 1.26e43x + 8.4e42: the extreme root −1.05e42 and
/// −4.2e42·(x − 2)(x + 1)², whose rounded coefficients make the pair −1 ± 7.5e-9i). The
/// three small roots sum to zero, so c2 is tiny against its neighbours; the cubic left by the
/// split has a deflated quadratic with an exact double root. |x0| in [1/2, 2], the extreme root
/// as in [`isolated_near_double`]; the finding is appended in f64.
fn isolated_exact_double<T: Real>(seed: u64, n: usize) -> Vec<Vec<T>> {
    let mut rng = Rng::new(seed);
    (0..n)
        .map(|i| {
            let mut sgn = || random_sign(&mut rng);
            let (s0, s2) = (sgn(), sgn());
            let x0 = s0 * rng.log_uniform(0.5, 2.0);
            let far = extreme_root::<T>(&mut rng, s2, i % 4 == 3);
            let lead = rng.log_uniform(1e-2, 1e2);
            let real = vec![x0, x0, -2.0 * x0, far];
            round_coeffs::<T>(&poly_from_factors(lead, &real, &[]))
        })
        .collect()
}

/// `polys` with the fuzz findings `findings` appended.
fn with_findings(mut polys: Vec<Vec<f64>>, findings: &[[f64; 5]]) -> Vec<Vec<f64>> {
    polys.extend(findings.iter().map(|c| c.to_vec()));
    polys
}

/// The fuzz finding of [`isolated_exact_double`] (f64).
const ISOLATED_EXACT_DOUBLE_F64: [[f64; 5]; 1] = [[
    -4.0,
    -4.2000812356514227e42,
    12.0,
    1.2600243706954267e43,
    8.400162471302845e42,
]];

/// The f64 and f32 tests of generated sets: `#[test] fn $f64()` and `fn $f32()` run
/// [`assert_backward_set`] on `$gen::<f64>($s64, $n)` (with the f64 fuzz findings `$findings`
/// appended where given) and `$gen::<f32>($s32, $n)`, labelled "`$label` f64" / "`$label` f32".
macro_rules! backward_set_tests {
    ($($f64:ident, $f32:ident, $label:literal:
        $gen:ident($s64:literal, $s32:literal, $n:literal) $(+ $findings:expr)?;)*) => {$(
        #[test]
        fn $f64() {
            let polys = $gen::<f64>($s64, $n);
            $(let polys = with_findings(polys, &$findings);)?
            assert_backward_set(concat!($label, " f64"), &polys);
        }

        #[test]
        fn $f32() {
            assert_backward_set(concat!($label, " f32"), &$gen::<f32>($s32, $n));
        }
    )*};
}

backward_set_tests! {
    quartic_fourfold_cluster_f64, quartic_fourfold_cluster_f32, "quartic fourfold cluster": fourfold_clusters(21, 22, 2000);
    quartic_wide_spread_f64, quartic_wide_spread_f32, "quartic wide spread": wide_spread(23, 24, 2000);
    quartic_threefold_cluster_f64, quartic_threefold_cluster_f32, "quartic threefold cluster": threefold_clusters(25, 26, 2000);
    quartic_even_dominant_f64, quartic_even_dominant_f32, "quartic even dominant": even_dominant(27, 28, 2000);
    quartic_pairs_apart_f64, quartic_pairs_apart_f32, "quartic pairs apart": pairs_apart(29, 30, 2000);
    quartic_isolated_near_double_f64, quartic_isolated_near_double_f32, "quartic isolated near-double":
        isolated_near_double(31, 32, 4000) + ISOLATED_NEAR_DOUBLE_F64;
    quartic_isolated_exact_double_f64, quartic_isolated_exact_double_f32, "quartic isolated exact double":
        isolated_exact_double(33, 34, 2000) + ISOLATED_EXACT_DOUBLE_F64;
}
