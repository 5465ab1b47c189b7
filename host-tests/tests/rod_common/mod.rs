//! Shared machinery of the rod kernel tests: the adapter to the kernel's API, point-set
//! generators on and near every singular set, and the error measurement against the MPFR
//! reference rods of `host_tests::mp_rod`.
//!
//! Error of a position: |r_kernel − r_ref| (Euclidean, evaluated in MPFR) divided by
//! eps_T · max(1, |s|, √u3) (issue 4's budget scale). Inputs are exact values of the precision
//! under test (built in f64, rounded to T, and handed to the reference as the exact T value).
#![allow(
    dead_code,
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::needless_range_loop,
    missing_docs
)]

pub mod kernel;

use elastica_real::Real;
use host_tests::mp_rod::{a_min, random_params, RefRod, RodKind, RP};
use host_tests::rng::{log_space, Rng};
use host_tests::stats::{report, Stats};
use rug::Float;

/// Budget of issue 4: position error ≤ 32 eps · max(1, |s|, √u3), f64 and f32.
pub const BUDGET: f64 = 32.0;

/// A rod case: name and (λ, tP, a) as f64 (rounded to T by the runner).
#[derive(Clone, Debug)]
pub struct Case {
    pub set: String,
    pub l: f64,
    pub t: f64,
    pub a: f64,
}

pub fn case(set: &str, l: f64, t: f64, a: f64) -> Case {
    Case {
        set: set.to_string(),
        l,
        t,
        a,
    }
}

/// Outcome of a set.
#[derive(Debug, Default)]
pub struct SetResult {
    pub stats: Stats,
    pub worst: String,
    /// (λ, tP, a, s, error) of points over budget.
    pub over: Vec<(f64, f64, f64, f64, f64)>,
    /// Reference rejects (out of domain) but kernel accepts, or vice versa, beyond the boundary
    /// tolerance.
    pub domain_mismatch: Vec<String>,
    /// Near-boundary points where the two disagree within tolerance (either answer is right).
    pub domain_ambiguous: usize,
    /// Kernel evaluation errors on valid input.
    pub eval_errors: Vec<String>,
    pub rods: usize,
}

pub use host_tests::{prec_name, rt};

fn fv(x: f64) -> Float {
    Float::with_val(RP, x)
}

/// Default s samples for a rod: 0, around the half period (axis crossing / minimum of u) at
/// relative distances 1e-2 … 1e-12 and exactly, whole and half periods, random in ±3 periods.
pub fn default_s(rod: &RefRod, rng: &mut Rng, nrand: usize) -> Vec<f64> {
    let mut v = vec![0.0];
    match (&rod.s_per, rod.kind) {
        (Some(sp), k) if k != RodKind::Uniform => {
            let sp = sp.to_f64();
            let sh = sp / 2.0;
            v.push(sh);
            for e in [1e-2, 1e-5, 1e-8, 1e-12] {
                v.push(sh * (1.0 - e));
                v.push(sh * (1.0 + e));
            }
            v.extend([sp, 1.5 * sp, -0.5 * sp, 2.75 * sp]);
            for _ in 0..nrand {
                v.push(rng.uniform(-3.0, 3.0) * sp);
            }
        }
        _ => {
            // homoclinic, straight rod, helix/circle: a range of s in units of 1.
            v.extend([0.5, -0.5, 2.0, -2.0, 5.0, 20.0, -50.0]);
            for _ in 0..nrand {
                v.push(rng.uniform(-20.0, 20.0));
            }
        }
    }
    v
}

/// |a − a_Min| ≤ tol: within the band where f64/f32 inputs cannot decide the domain test.
fn near_boundary<T: Real>(l: f64, t: f64, a: f64) -> bool {
    let am = a_min(l, t).to_f64();
    (a - am).abs() <= 64.0 * T::EPS.to_f64() * (1.0 + a.abs().max(l * l).max(t.abs()))
}

/// Which kernel output is compared.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// rod.position(s) against the reference r(s); scale max(1, |s|, √u3).
    Position,
    /// rod.tangent(s) against the reference r'(s); scale max(1, |s|).
    Tangent,
}

/// A case rounded to T, (λ, tP, a), with its reference rod and the kernel's.
pub type Rods<T> = ((f64, f64, f64), RefRod, kernel::KRod<T>);

/// The case's [`Rods`]; `None` when either rod rejects it.
pub fn rods_of<T: Real>(c: &Case) -> Option<Rods<T>> {
    let (l, t, a) = (rt::<T>(c.l), rt::<T>(c.t), rt::<T>(c.a));
    let rr = RefRod::new(l, t, a).ok()?;
    let kr = kernel::KRod::<T>::new(T::c(l), T::c(t), T::c(a)).ok()?;
    Some(((l, t, a), rr, kr))
}

/// Measure the kernel's positions on `cases` in precision T, with s samples from `s_of`.
pub fn run_positions<T: Real>(
    set: &str,
    cases: &[Case],
    s_of: impl FnMut(&RefRod) -> Vec<f64>,
) -> SetResult {
    run_quantity::<T>(Quantity::Position, set, cases, s_of)
}

/// Measure a kernel output on `cases` in precision T, with s samples from `s_of`.
pub fn run_quantity<T: Real>(
    q: Quantity,
    set: &str,
    cases: &[Case],
    mut s_of: impl FnMut(&RefRod) -> Vec<f64>,
) -> SetResult {
    let mut res = SetResult::default();
    let mut errs: Vec<f64> = Vec::new();
    let mut seen: Vec<(f64, f64, f64)> = Vec::new();
    let mut worst = -1.0f64;
    for c in cases {
        let (l, t, a) = (rt::<T>(c.l), rt::<T>(c.t), rt::<T>(c.a));
        if seen.contains(&(l, t, a)) {
            continue;
        }
        seen.push((l, t, a));
        let rref = RefRod::new(l, t, a);
        let krod = kernel::KRod::<T>::new(T::c(l), T::c(t), T::c(a));
        let rod = match (rref, krod) {
            (Ok(r), Ok(k)) => (r, k),
            (Err(_), Err(_)) => continue,
            (Err(e), Ok(_)) => {
                if near_boundary::<T>(l, t, a) {
                    res.domain_ambiguous += 1;
                } else {
                    res.domain_mismatch.push(format!(
                        "kernel accepts ({l:e},{t:e},{a:e}), reference {e:?}"
                    ));
                }
                continue;
            }
            (Ok(_), Err(e)) => {
                if near_boundary::<T>(l, t, a) {
                    res.domain_ambiguous += 1;
                } else {
                    res.domain_mismatch
                        .push(format!("kernel rejects ({l:e},{t:e},{a:e}): {e}"));
                }
                continue;
            }
        };
        let (rr, kr) = rod;
        res.rods += 1;
        let ss: Vec<f64> = s_of(&rr).into_iter().map(rt::<T>).collect();
        let refs = rr.eval_many(&ss.iter().map(|&s| fv(s)).collect::<Vec<_>>());
        let sq3 = rr.u3().to_f64().max(0.0).sqrt();
        for (s, p) in ss.iter().zip(refs.iter()) {
            let (scale, out, want) = match q {
                Quantity::Position => (1f64.max(s.abs()).max(sq3), kr.position(T::c(*s)), &p.r),
                Quantity::Tangent => (1f64.max(s.abs()), kr.tangent(T::c(*s)), &p.t),
            };
            match out {
                Ok(x) => {
                    let mut d2 = Float::with_val(RP, 0);
                    for i in 0..3 {
                        let d = Float::with_val(RP, &want[i] - x[i]);
                        d2 += d.square();
                    }
                    let e = d2.sqrt().to_f64() / (T::EPS.to_f64() * scale);
                    if e > worst {
                        worst = e;
                        res.worst =
                            format!("({l:e},{t:e},{a:e}) s={s:e} [{:?}] err={e:.3}", rr.kind);
                    }
                    if e > BUDGET {
                        res.over.push((l, t, a, *s, e));
                    }
                    errs.push(e);
                }
                Err(e) => {
                    res.eval_errors
                        .push(format!("({l:e},{t:e},{a:e}) s={s:e}: {e}"));
                    errs.push(f64::INFINITY);
                }
            }
        }
    }
    let prec = prec_name::<T>();
    res.stats = match q {
        Quantity::Position => report("rod position", prec, set, "eps*max(1,|s|,sqrt(u3))", &errs),
        Quantity::Tangent => report("rod tangent", prec, set, "eps*max(1,|s|)", &errs),
    };
    println!("{set} {prec}: {} rods={}", res.stats, res.rods);
    if !res.worst.is_empty() {
        println!("  worst: {}", res.worst);
    }
    for o in res.over.iter().take(8) {
        println!(
            "  OVER BUDGET: λ={:e} tP={:e} a={:e} s={:e} err={:.2}",
            o.0, o.1, o.2, o.3, o.4
        );
    }
    if res.over.len() > 8 {
        println!("  ... {} points over budget", res.over.len());
    }
    for m in res.domain_mismatch.iter().take(8) {
        println!("  DOMAIN MISMATCH: {m}");
    }
    for m in res.eval_errors.iter().take(8) {
        println!("  EVAL ERROR: {m}");
    }
    if res.domain_ambiguous > 0 {
        println!(
            "  {} rods within the boundary band (either answer accepted)",
            res.domain_ambiguous
        );
    }
    res
}

/// One position set: `cases` at [`default_s`] with `nrand` random s per rod drawn from
/// `Rng::new(seed)`, reported as `set` and asserted ([`assert_set`]) as `name`.
pub fn position_set<T: Real>(seed: u64, set: &str, name: &str, cases: &[Case], nrand: usize) {
    let mut rng = Rng::new(seed);
    let r = run_positions::<T>(set, cases, |rod| default_s(rod, &mut rng, nrand));
    assert_set(name, &r);
}

/// Assert a set's result against the budget (and no domain mismatch / eval error).
pub fn assert_set(name: &str, r: &SetResult) {
    assert!(r.rods > 0 && r.stats.n > 0, "{name}: empty set");
    assert!(
        r.domain_mismatch.is_empty(),
        "{name}: domain mismatches {:?}",
        r.domain_mismatch
    );
    assert!(
        r.eval_errors.is_empty(),
        "{name}: eval errors {:?}",
        r.eval_errors
    );
    assert!(
        r.stats.max <= BUDGET,
        "{name}: max error {:.2} > {BUDGET} (worst {})",
        r.stats.max,
        r.worst
    );
}

/// Generic random rods: λ, tP uniform in [−3, 3], a = a_Min + uniform [0.01, 5].
pub fn generic_cases(seed: u64, n: usize) -> Vec<Case> {
    let mut rng = Rng::new(seed);
    let mut v = Vec::new();
    while v.len() < n {
        let (l, t, a) = random_params(&mut rng, 3.0, (0.01, 5.0));
        v.push(case("generic", l, t, a));
    }
    v
}

/// Distances ε = 1e-2 … 1e-15 (14 values).
pub fn eps_list() -> Vec<f64> {
    log_space(1e-2, 1e-15, 14)
}

/// n = 1 (u2 = 0): tP = aλ/2 ± ε with |a| < 2, for dyadic (λ, a) so aλ/2 is exact; and exactly.
pub fn n1_cases() -> Vec<Case> {
    let mut v = Vec::new();
    for &(l, a) in &[(0.75, -1.25), (1.0, 1.0), (-2.5, 0.5), (0.375, 1.875)] {
        let t0 = a * l / 2.0;
        v.push(case("n=1", l, t0, a));
        for e in eps_list() {
            v.push(case("n=1", l, t0 + e, a));
            v.push(case("n=1", l, t0 - e, a));
        }
    }
    v
}

/// m = 1 (homoclinic λ = tP, a = 2, |λ| < 2): a = 2 ± ε, and tP = λ ± ε at a = 2; and exactly.
pub fn m1_cases() -> Vec<Case> {
    let mut v = Vec::new();
    for &l in &[0.5, -1.25, 1.75, 0.0] {
        v.push(case("m=1", l, l, 2.0));
        for e in eps_list() {
            v.push(case("m=1", l, l, 2.0 + e));
            v.push(case("m=1", l, l, 2.0 - e));
            v.push(case("m=1", l, l + e, 2.0));
            v.push(case("m=1", l, l - e, 2.0));
        }
    }
    v
}

/// u3 = 0 (straight rods a = ±2, tP = aλ/2 on the axis): a = −2 + ε with tP = −λ; a = 2 + ε with
/// tP = λ, |λ| > 2; tP = aλ/2 ± ε at a = ±2; and exactly.
pub fn u3zero_cases() -> Vec<Case> {
    let mut v = Vec::new();
    for &l in &[0.75, -1.5, 2.5] {
        v.push(case("u3=0", l, -l, -2.0));
        for e in eps_list() {
            v.push(case("u3=0", l, -l, -2.0 + e));
            v.push(case("u3=0", l, -l + e, -2.0));
            v.push(case("u3=0", l, -l - e, -2.0));
        }
    }
    for &l in &[3.0, -2.25] {
        v.push(case("u3=0", l, l, 2.0));
        for e in eps_list() {
            v.push(case("u3=0", l, l, 2.0 + e));
            v.push(case("u3=0", l, l + e, 2.0));
            v.push(case("u3=0", l, l - e, 2.0));
        }
    }
    v
}

/// Exact helices (u2 = u3 > 0, a = a_Min) from the z-parametrisation: dyadic (λ, tP, a).
pub fn exact_helices() -> Vec<(f64, f64, f64)> {
    host_tests::mp_rod::exact_helices(&[(0.0, 2.0), (1.5, 2.5), (3.75, 4.25)])
        .into_iter()
        .filter(|h| h.3 > 0.0)
        .map(|(l, t, a, _, _)| (l, t, a))
        .collect()
}

/// u2 = u3 (helices, a → a_Min): exact helices and a = a_Min + ε·(1 + |a|) above (below is out
/// of the domain and checked separately), for exact and random (λ, tP).
pub fn helix_cases() -> Vec<Case> {
    let mut v = Vec::new();
    let hel = exact_helices();
    for (i, &(l, t, a)) in hel.iter().enumerate() {
        v.push(case("u2=u3", l, t, a));
        if i % 3 == 0 {
            for e in eps_list() {
                v.push(case("u2=u3", l, t, a + e * (1.0 + a.abs())));
            }
        }
    }
    let mut rng = Rng::new(99);
    for _ in 0..4 {
        let l = rng.uniform(-3.0, 3.0);
        let t = rng.uniform(-3.0, 3.0);
        let am = a_min(l, t).to_f64();
        for e in eps_list() {
            v.push(case("u2=u3", l, t, am + e * (1.0 + am.abs())));
        }
    }
    v
}

/// 2D elastica λ = tP = 0: inflexional a ∈ [−2, 2), non-inflexional a ≥ 2.
pub fn planar_cases() -> Vec<Case> {
    let mut v = Vec::new();
    for &a in &[-2.0, -1.9375, -1.5, -0.5, 0.0, 0.5, 1.0, 1.5, 1.9375, 1.999] {
        v.push(case("2D inflexional", 0.0, 0.0, a));
    }
    for &a in &[2.0, 2.001, 2.0625, 2.5, 3.0, 5.0, 10.0, 100.0] {
        v.push(case("2D non-inflexional", 0.0, 0.0, a));
    }
    v
}

/// Circles (λ = ±1/√a, tP = 1/λ): exact dyadic ones, and rounded ones (near-circles at a_Min).
pub fn circle_cases() -> Vec<Case> {
    let mut v = Vec::new();
    for &(l, t, a) in &[
        (1.0, 1.0, 1.0),
        (-1.0, -1.0, 1.0),
        (0.5, 2.0, 4.0),
        (2.0, 0.5, 0.25),
        (4.0, 0.25, 0.0625),
        (0.25, 4.0, 16.0),
    ] {
        v.push(case("circle", l, t, a));
    }
    let mut rng = Rng::new(5);
    for _ in 0..6 {
        let a: f64 = rng.uniform(0.1, 5.0);
        let l = 1.0 / a.sqrt();
        let t = 1.0 / l;
        let am = a_min(l, t).to_f64();
        v.push(case("circle", l, t, a.max(am)));
    }
    v
}

/// Rods for the large-s set: generic, near-singular and homoclinic-like.
pub fn large_s_cases() -> Vec<Case> {
    vec![
        case("large s", 0.3, 0.7, 2.5),
        case("large s", -1.1, 0.45, 1.75),
        case("large s", 0.75, -0.46875 + 1e-9, -1.25),
        case("large s", 0.0, 0.0, 1.0),
        case("large s", 2.25, 1.5, 1.1875 + 1e-6),
        case("large s", 0.5, 0.5, 2.0 - 1e-6),
    ]
}

/// s up to 1e4 periods: k·s_per + remainder for k = 10^j, and random in ±1e4 periods.
pub fn large_s(rod: &RefRod, rng: &mut Rng) -> Vec<f64> {
    let Some(sp) = &rod.s_per else {
        return vec![1e3, -1e4];
    };
    let sp = sp.to_f64();
    let mut v = Vec::new();
    for k in [10.0, 100.0, 1000.0, 10000.0] {
        v.push(k * sp + 0.3 * sp);
        v.push(-k * sp - 0.5 * sp);
        v.push(k * sp);
    }
    for _ in 0..6 {
        v.push(rng.uniform(-1e4, 1e4) * sp);
    }
    v
}
