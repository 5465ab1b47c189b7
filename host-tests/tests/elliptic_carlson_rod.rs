//! Precision of the fused rod kernels `raw::carlson_rd_rj_rod`, `raw::carlson_rj2_rod`,
//! `raw::carlson_rd_rod`, `raw::carlson_rj_rod` (R_D(c², Δ², 1) and R_J(c², Δ², 1, p) from c = |cn|, Δ = dn, p) in
//! f64 and f32, in ulps of the precision under test against the `mp_elliptic` references
//! (log-variable trapezoid at 320 bits, independent of duplication) at the exact c², Δ² (the
//! kernels take c and Δ, never a rounded c²). Budgets as the general kernels (issue 2):
//! R_D ≤ 3 ulp, R_J ≤ 4 ulp.
//!
//! Sets over the rod's argument ranges (Δ² = m_c + m c², p = 1 − ν sn², sn² = 1 − c²):
//! generic (φ, m uniform, ν ∈ [−1, 1)); m → 1 (m_c log-spaced to 2^-110); cn → 0 (c
//! log-spaced to 1e-18, and c = 0); m = 1 (c = Δ, cn = dn = sech); p → 0 (the rod's
//! p = n_c + n c² with n_c down to 1e-30 and c small); p large (up to 2^20); p ≈ c², Δ², 1.
//!
//! Report: `cargo test -p host-tests --test elliptic_carlson_rod -- --nocapture 2>&1 | grep -E '^(carlson|    worst)'`
//! The general kernels on the rounded squares (what eval.rs computes today), for comparison:
//! add `-- --ignored general_path`.
use elastica_elliptic::raw;
use elastica_real::Real;
use host_tests::mp_elliptic as mp;
use host_tests::points_elliptic::{assert_budgets, measure, rt, Outcome, Set};
use host_tests::rng::{log_space, Rng};
use host_tests::PREC;
use rug::Float;

const N64: usize = 200;
const N32: usize = 120;
const RD_BUDGET: f64 = 3.0;
const RJ_BUDGET: f64 = 4.0;

/// A point: c, Δ, p₁, p₂ (each representable in the precision under test).
type Pt = [f64; 4];

fn set(name: &'static str, pts: Vec<Pt>) -> Set<Pt> {
    Set {
        name,
        pts,
        pv: false,
    }
}

/// c, Δ from φ and m (rounded to T), with p₁ = 1 − ν sn² and a second p₂ = 1 − ν₂ sn² (sn²
/// from the rounded c).
fn point<T: Real>(c: f64, m: f64, nu: f64, nu2: f64) -> Pt {
    let c = rt::<T>(c);
    let d = rt::<T>(((1.0 - m) + m * c * c).sqrt());
    let s2 = 1.0 - c * c;
    [c, d, rt::<T>(1.0 - nu * s2), rt::<T>(1.0 - nu2 * s2)]
}

fn sets<T: Real>(n: usize) -> Vec<Set<Pt>> {
    let f32 = T::MANTISSA_DIGITS == 24;
    let mut r = Rng::new(0x7201);
    let generic = (0..n)
        .map(|_| {
            let phi = r.uniform(0.0, std::f64::consts::FRAC_PI_2);
            point::<T>(
                phi.cos(),
                r.uniform(0.0, 1.0),
                r.uniform(-1.0, 1.0),
                r.uniform(-1.0, 1.0),
            )
        })
        .collect();
    // m → 1: m_c log-spaced to 2^-110 (Δ ≥ 2^-55), c uniform or small
    let mut r = Rng::new(0x7202);
    let m1 = log_space(1.0e-33, 0.1, n)
        .into_iter()
        .enumerate()
        .map(|(i, mc)| {
            let c = if i % 2 == 0 {
                r.uniform(0.0, 1.0)
            } else {
                r.log_uniform(1e-18, 1e-2)
            };
            let c = rt::<T>(c);
            let d = rt::<T>((mc + (1.0 - mc) * c * c).sqrt());
            let s2 = 1.0 - c * c;
            let (nu, nu2) = (r.uniform(-1.0, 1.0), r.uniform(-1.0, 1.0));
            [c, d, rt::<T>(1.0 - nu * s2), rt::<T>(1.0 - nu2 * s2)]
        })
        .collect();
    // cn → 0: c log-spaced to 1e-18 (and c = 0 every tenth point), m uniform
    let mut r = Rng::new(0x7203);
    let cn0 = log_space(1e-18, 0.1, n)
        .into_iter()
        .enumerate()
        .map(|(i, c)| {
            let c = if i % 10 == 0 { 0.0 } else { c };
            point::<T>(
                c,
                r.uniform(0.0, 1.0),
                r.uniform(-1.0, 1.0),
                r.uniform(-1.0, 1.0),
            )
        })
        .collect();
    // m = 1: c = Δ (the homoclinic rod's cn = dn = sech w), w up to 40
    let mut r = Rng::new(0x7204);
    let meq1 = (0..n)
        .map(|_| {
            let c = rt::<T>(1.0 / r.uniform(0.0, 40.0).cosh());
            let s2 = 1.0 - c * c;
            let (nu, nu2) = (r.uniform(-1.0, 1.0), r.uniform(-1.0, 1.0));
            [c, c, rt::<T>(1.0 - nu * s2), rt::<T>(1.0 - nu2 * s2)]
        })
        .collect();
    // p → 0: the rod's p = n_c + n c² with n_c log-spaced down to 1e-30 (f32: 1e-30 too, a
    // normal number), c and Δ small or generic
    let mut r = Rng::new(0x7205);
    let p0 = log_space(1e-30, 1e-2, n)
        .into_iter()
        .enumerate()
        .map(|(i, nc)| {
            let c = rt::<T>(if i % 2 == 0 {
                r.log_uniform(1e-12, 1.0)
            } else {
                r.uniform(0.0, 1.0)
            });
            let mc = if i % 3 == 0 {
                r.log_uniform(1e-20, 1e-3)
            } else {
                r.uniform(0.0, 1.0)
            };
            let d = rt::<T>((mc + (1.0 - mc) * c * c).sqrt());
            let c2 = c * c;
            let p1 = rt::<T>(nc + (1.0 - nc) * c2);
            let nc2 = nc * r.log_uniform(1e-3, 1e3);
            let p2 = rt::<T>(nc2 + (1.0 - nc2).max(0.0) * c2);
            [c, d, p1.max(1e-36), p2.max(1e-36)]
        })
        .collect();
    // p large: up to 2^20
    let mut r = Rng::new(0x7206);
    let plarge = log_space(2.0, 1048576.0, n)
        .into_iter()
        .map(|p| {
            let c = rt::<T>(r.uniform(0.0, 1.0));
            let m = r.uniform(0.0, 1.0);
            let d = rt::<T>(((1.0 - m) + m * c * c).sqrt());
            [c, d, rt::<T>(p), rt::<T>(p * r.log_uniform(0.01, 1.0))]
        })
        .collect();
    // p ≈ c², Δ², 1 (e₀ → 0 and the R_C terms at their series)
    let mut r = Rng::new(0x7207);
    let pnear = (0..n)
        .map(|i| {
            let c = rt::<T>(r.uniform(0.0, 1.0));
            let m = r.uniform(0.0, 1.0);
            let d = rt::<T>(((1.0 - m) + m * c * c).sqrt());
            let e = r.log_uniform(if f32 { 1e-7 } else { 1e-16 }, 1e-1);
            let e = if r.unit() < 0.5 { -e } else { e };
            let base = [c * c, d * d, 1.0][i % 3];
            let p = rt::<T>((base * (1.0 + e)).max(1e-30));
            [c, d, p, rt::<T>(base)]
        })
        .collect();
    vec![
        set("generic", generic),
        set("m->1", m1),
        set("cn->0", cn0),
        set("m=1", meq1),
        set("p->0", p0),
        set("p_large", plarge),
        set("p~c2,d2,1", pnear),
    ]
}

fn exact_sq(c: f64) -> Float {
    let f = mp::fl(c);
    Float::with_val(PREC, &f * &f)
}

fn ref_rd(pt: &Pt) -> Float {
    mp::rd_mp(&exact_sq(pt[0]), &exact_sq(pt[1]), &mp::fl(1.0))
}

fn ref_rj(pt: &Pt, k: usize) -> Float {
    mp::rj_mp(
        &exact_sq(pt[0]),
        &exact_sq(pt[1]),
        &mp::fl(1.0),
        &mp::fl(pt[2 + k]),
    )
}

fn run<T: Real>(n: usize) -> Vec<(Outcome, f64)> {
    let mut out = Vec::new();
    for s in sets::<T>(n) {
        let t = |x: f64| T::c(x);
        out.push((
            measure(
                "rod_rd_rj:rd",
                &s,
                |p| (ref_rd(p), 1.0),
                |p| Ok::<T, ()>(raw::carlson_rd_rj_rod(t(p[0]), t(p[1]), t(p[2])).0),
            ),
            RD_BUDGET,
        ));
        out.push((
            measure(
                "rod_rd",
                &s,
                |p| (ref_rd(p), 1.0),
                |p| Ok::<T, ()>(raw::carlson_rd_rod(t(p[0]), t(p[1]))),
            ),
            RD_BUDGET,
        ));
        out.push((
            measure(
                "rod_rd_rj:rj",
                &s,
                |p| (ref_rj(p, 0), 1.0),
                |p| Ok::<T, ()>(raw::carlson_rd_rj_rod(t(p[0]), t(p[1]), t(p[2])).1),
            ),
            RJ_BUDGET,
        ));
        out.push((
            measure(
                "rod_rj2:p1",
                &s,
                |p| (ref_rj(p, 0), 1.0),
                |p| Ok::<T, ()>(raw::carlson_rj2_rod(t(p[0]), t(p[1]), t(p[2]), t(p[3])).0),
            ),
            RJ_BUDGET,
        ));
        out.push((
            measure(
                "rod_rj2:p2",
                &s,
                |p| (ref_rj(p, 1), 1.0),
                |p| Ok::<T, ()>(raw::carlson_rj2_rod(t(p[0]), t(p[1]), t(p[2]), t(p[3])).1),
            ),
            RJ_BUDGET,
        ));
        out.push((
            measure(
                "rod_rj",
                &s,
                |p| (ref_rj(p, 1), 1.0),
                |p| Ok::<T, ()>(raw::carlson_rj_rod(t(p[0]), t(p[1]), t(p[3]))),
            ),
            RJ_BUDGET,
        ));
    }
    out
}

#[test]
fn rod_fused_f64() {
    assert_budgets(&run::<f64>(N64));
}

#[test]
fn rod_fused_f32() {
    assert_budgets(&run::<f32>(N32));
}

/// The results agree with the general kernels on the same (rounded) arguments where c² and
/// Δ² are exact (c, Δ with few significant bits), to the sum of both budgets: a check that
/// does not depend on the reference.
#[test]
fn rod_fused_vs_general_exact_squares() {
    let mut r = Rng::new(0x7210);
    for _ in 0..2000 {
        let c = (r.uniform(0.0, 1.0) * 1048576.0).floor() / 1048576.0;
        let d = c + (1.0 - c) * (r.uniform(0.0, 1.0) * 1048576.0).floor() / 1048576.0;
        let p = r.uniform(1e-3, 2.0);
        if c + d == 0.0 {
            continue;
        }
        let (rd, rj) = raw::carlson_rd_rj_rod(c, d, p);
        let rd0 = raw::carlson_rd(c * c, d * d, 1.0);
        let rj0 = raw::carlson_rj(c * c, d * d, 1.0, p);
        assert!(
            (rd - rd0).abs() <= 6.0 * f64::EPSILON * rd0,
            "{c} {d}: {rd} {rd0}"
        );
        assert!(
            (rj - rj0).abs() <= 8.0 * f64::EPSILON * rj0,
            "{c} {d} {p}: {rj} {rj0}"
        );
    }
}

/// The general kernels on fl(c²), fl(Δ²) (what the rod evaluates today) against the same
/// exact-c² references: the "before" figures of the issue note (printed, not asserted: the
/// rounding of c² is the caller's, not a kernel's error).
#[test]
#[ignore]
fn general_path() {
    for (prec, n) in [("f64", N64), ("f32", N32)] {
        let _ = prec;
        if n == N64 {
            for s in sets::<f64>(n) {
                measure(
                    "general:rd",
                    &s,
                    |p| (ref_rd(p), 1.0),
                    |p| Ok::<f64, ()>(raw::carlson_rd(p[0] * p[0], p[1] * p[1], 1.0)),
                );
                measure(
                    "general:rj",
                    &s,
                    |p| (ref_rj(p, 0), 1.0),
                    |p| Ok::<f64, ()>(raw::carlson_rj(p[0] * p[0], p[1] * p[1], 1.0, p[2])),
                );
            }
        } else {
            for s in sets::<f32>(n) {
                let t = |x: f64| x as f32;
                measure(
                    "general:rd",
                    &s,
                    |p| (ref_rd(p), 1.0),
                    |p| {
                        let (c, d) = (t(p[0]), t(p[1]));
                        Ok::<f32, ()>(raw::carlson_rd(c * c, d * d, 1.0))
                    },
                );
                measure(
                    "general:rj",
                    &s,
                    |p| (ref_rj(p, 0), 1.0),
                    |p| {
                        let (c, d) = (t(p[0]), t(p[1]));
                        Ok::<f32, ()>(raw::carlson_rj(c * c, d * d, 1.0, t(p[2])))
                    },
                );
            }
        }
    }
}
