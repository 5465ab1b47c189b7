//! Precision of the Jacobi kernel (sn, cn, dn, am, ε) in f64 and f32 against MPFR references
//! computed by descending Landen in MPFR (cross-checked by theta series), with E(am u|m) by
//! Carlson integrals in MPFR.
//!
//! Run: `cargo test -p host-tests --test jacobi -- --nocapture` (prints `ACCURACY|…` lines).
//!
//! Budgets (issue 2): sn, cn, dn ≤ 4 ε absolute everywhere and ≤ 4 ulp relative away from
//! their zeros. "Away from zeros" means: |f| ≥ 2⁻⁴⁰ (f64) or 2⁻¹⁸ (f32) — close to a zero the
//! relative error is the distance of the f64 input from the exact zero, not the kernel's.

use elastica_elliptic::{jacobi_am, jacobi_epsilon, jacobi_sncndn, jacobi_sncndn_mc, raw};
use elastica_real::Real;
use host_tests::mp_jacobi::{self, from_m, from_mc, JacRef};
use host_tests::rng::{log_space, Rng};
use host_tests::stats::report;
use host_tests::ulp::{eps_error, ulp_error};
use rug::Float;

/// How a point gives its parameter.
#[derive(Clone, Copy, Debug)]
enum Par {
    M(f64),
    Mc(f64),
}

/// K(m) in f64 for placing points (test-side, by MPFR; not the kernel's); for m outside
/// [0, 1] the quarter period of sn(u|m) in u: K(1/m)/√m (m > 1), K(−m/(1−m))/√(1−m) (m < 0).
fn k_of(par: Par) -> f64 {
    if let Par::M(m) = par {
        if m > 1.0 {
            return k_of(Par::Mc((m - 1.0) / m)) / m.sqrt();
        }
        if m < 0.0 {
            return k_of(Par::Mc(1.0 / (1.0 - m))) / (1.0 - m).sqrt();
        }
    }
    let (_, mc) = match par {
        Par::M(m) => from_m(m),
        Par::Mc(mc) => from_mc(mc),
    };
    if mc.is_zero() {
        return 40.0;
    }
    mp_jacobi::ellip_k(&mc).to_f64()
}

struct Errs {
    rel: [Vec<f64>; 3],
    abs: [Vec<f64>; 3],
    am: Vec<f64>,
    eps: Vec<f64>,
    worst: Vec<(f64, String)>,
}

fn prec_name<T: Real>() -> &'static str {
    if T::MANTISSA_DIGITS == 24 {
        "f32"
    } else {
        "f64"
    }
}

/// Evaluate the kernel at the points (inputs rounded to T first; references at those exact
/// values) and collect errors.
fn measure<T: Real>(pts: &[(f64, Par)]) -> Errs {
    let mut e = Errs {
        rel: [vec![], vec![], vec![]],
        abs: [vec![], vec![], vec![]],
        am: vec![],
        eps: vec![],
        worst: vec![],
    };
    let floor = if T::MANTISSA_DIGITS == 24 {
        2f64.powi(-18)
    } else {
        2f64.powi(-40)
    };
    for &(u, par) in pts {
        let ut = T::c(u);
        let uf = ut.to_f64();
        let (j, m, mc, am_eps) = match par {
            Par::M(m) => {
                let mt = T::c(m);
                let (r, mm, mmc) = mp_jacobi::general(uf, mt.to_f64());
                let j = jacobi_sncndn(ut, mt).expect("valid");
                let a = jacobi_am(ut, mt).expect("valid");
                let ep = jacobi_epsilon(ut, mt).expect("valid");
                (j, mm, mmc, Some((a, ep, r)))
            }
            Par::Mc(mc) => {
                let mct = T::c(mc);
                let (mm, mmc) = from_mc(mct.to_f64());
                let j = jacobi_sncndn_mc(ut, mct).expect("valid");
                assert_eq!(j, raw::jacobi_sncndn_mc(ut, mct));
                (j, mm, mmc, None)
            }
        };
        let r: JacRef = match &am_eps {
            Some((_, _, r)) => r.clone(),
            None => mp_jacobi::landen(uf, &m, &mc),
        };
        let vals = [(j.sn, &r.sn), (j.cn, &r.cn), (j.dn, &r.dn)];
        for (i, (x, rf)) in vals.iter().enumerate() {
            assert!(x.is_finite(), "non-finite at u={uf} m={}", m.to_f64());
            // Absolute errors in units of ε·max(1, |f|): dn reaches √(1 − m) > 1 for m < 0.
            let a = eps_error::<T>(*x, rf, rf.to_f64().abs().max(1.0));
            e.abs[i].push(a);
            if (*rf).clone().abs() >= floor {
                let ul = ulp_error::<T>(*x, rf);
                e.rel[i].push(ul);
                if ul > 2.0 {
                    e.worst.push((
                        ul,
                        format!(
                            "{} u={uf:e} mc={:e} got={x:e} ref={:e}",
                            ["sn", "cn", "dn"][i],
                            mc.to_f64(),
                            rf.to_f64()
                        ),
                    ));
                }
            }
        }
        if let Some((a, ep, _)) = am_eps {
            e.am.push(ulp_error::<T>(a, &r.am));
            let er = mp_jacobi::epsilon_general(uf, m.to_f64());
            let ul = ulp_error::<T>(ep, &er);
            if ul > 4.0 {
                e.worst.push((
                    ul,
                    format!(
                        "eps u={uf:e} mc={:e} got={ep:e} ref={:e}",
                        mc.to_f64(),
                        er.to_f64()
                    ),
                ));
            }
            e.eps.push(ul);
        }
    }
    e
}

/// Report one set; returns (max rel over sn cn dn, max abs, max am, max eps).
fn run<T: Real>(set: &str, pts: &[(f64, Par)]) -> [f64; 4] {
    let e = measure::<T>(pts);
    let pn = prec_name::<T>();
    let mut out = [0.0f64; 4];
    for (i, f) in ["sn", "cn", "dn"].iter().enumerate() {
        let s = report(f, pn, set, "ulp", &e.rel[i]);
        let a = report(f, pn, set, "eps-abs", &e.abs[i]);
        a.nonempty(set);
        out[0] = out[0].max(s.max);
        out[1] = out[1].max(a.max);
    }
    if !e.am.is_empty() {
        out[2] = report("am", pn, set, "ulp", &e.am).max;
        out[3] = report("jacobi_epsilon", pn, set, "ulp", &e.eps).max;
    }
    let mut w = e.worst;
    w.sort_by(|a, b| b.0.total_cmp(&a.0));
    for (ul, s) in w.iter().take(4) {
        println!("  worst {set} {pn}: {ul:.2} ulp {s}");
    }
    out
}

fn uniform(n: usize, seed: u64) -> Vec<(f64, Par)> {
    let mut g = Rng::new(seed);
    (0..n)
        .map(|_| {
            let m = g.unit();
            let k = k_of(Par::M(m));
            (g.uniform(-4.0 * k, 4.0 * k), Par::M(m))
        })
        .collect()
}

fn near_one(n_per: usize, seed: u64, via_mc: bool) -> Vec<(f64, Par)> {
    let mut g = Rng::new(seed);
    let mut v = vec![];
    for mc in log_space(1e-1, 1e-16, 31) {
        let par = if via_mc {
            Par::Mc(mc)
        } else {
            Par::M(1.0 - mc)
        };
        let k = k_of(par);
        for _ in 0..n_per {
            v.push((g.uniform(-4.0 * k, 4.0 * k), par));
        }
    }
    v
}

fn tiny_m(n: usize, seed: u64, lo: f64) -> Vec<(f64, Par)> {
    let mut g = Rng::new(seed);
    (0..n)
        .map(|_| {
            let m = g.log_uniform(lo, 1e-3);
            (g.uniform(-7.0, 7.0), Par::M(m))
        })
        .collect()
}

fn large_u(n: usize, seed: u64) -> Vec<(f64, Par)> {
    let mut g = Rng::new(seed);
    (0..n)
        .map(|i| {
            let par = if i % 2 == 0 {
                Par::M(g.unit())
            } else {
                Par::Mc(g.log_uniform(1e-16, 0.5))
            };
            let k = k_of(par);
            (g.uniform(-1.0, 1.0) * 4000.0 * k, par)
        })
        .collect()
}

/// Points at and next to the zeros of sn (2iK) and cn ((2i+1)K) and the extrema.
fn near_zeros(seed: u64) -> Vec<(f64, Par)> {
    let mut g = Rng::new(seed);
    let mut v = vec![];
    for _ in 0..40 {
        let par = if g.unit() < 0.5 {
            Par::M(g.unit())
        } else {
            Par::Mc(g.log_uniform(1e-16, 0.1))
        };
        let k = k_of(par);
        let i = 1 + (g.next_u64() % 8) as i32;
        let z = i as f64 * k;
        for d in [0.0, 1e-12, -1e-9, 1e-6, -1e-3] {
            v.push((z + d * z, par));
        }
    }
    v
}

fn special() -> Vec<(f64, Par)> {
    let ms = 0.99999999997f64 * 0.99999999997;
    let mut v = vec![
        (50.0, Par::M(ms)),
        (50.0, Par::Mc(1.0 - ms)),
        (0.0, Par::M(0.3)),
        (1e-300, Par::M(0.3)),
    ];
    for i in 0..30 {
        let u = -30.0 + 2.07 * i as f64;
        v.push((u, Par::M(1.0)));
        v.push((u, Par::M(0.0)));
        v.push((u, Par::Mc(1e-300)));
        v.push((u, Par::Mc(5e-324)));
    }
    v
}

/// The two reference methods agree (to far below the test precision).
#[test]
fn references_cross_check() {
    let mut g = Rng::new(77);
    let mut worst = 0.0f64;
    for i in 0..40 {
        let (m, mc) = if i % 2 == 0 {
            from_m(g.unit())
        } else {
            from_mc(g.log_uniform(1e-16, 0.5))
        };
        let u = g.uniform(-30.0, 30.0);
        let a = mp_jacobi::landen(u, &m, &mc);
        let (sn, cn, dn) = mp_jacobi::theta(u, &m, &mc);
        for (x, y) in [(&a.sn, &sn), (&a.cn, &cn), (&a.dn, &dn)] {
            let d = Float::with_val(64, x - y).abs().to_f64();
            let rel = d / y.to_f64().abs().max(1e-300);
            worst = worst.max(rel.min(d * 1e20));
        }
    }
    println!("reference cross-check: max relative difference Landen vs theta = {worst:e}");
    assert!(worst < 1e-60, "{worst:e}");
}

#[test]
fn scipy_failure_point() {
    // scipy.special.ellipj(50, 0.99999999997**2) returns cn = -3.9e10.
    let m = 0.99999999997f64 * 0.99999999997;
    let j = jacobi_sncndn(50.0, m).expect("valid");
    let (mm, mmc) = from_m(m);
    let r = mp_jacobi::landen(50.0, &mm, &mmc);
    println!(
        "ellipj(50, {m:?}): sn={:e} cn={:e} dn={:e}",
        j.sn, j.cn, j.dn
    );
    assert!(ulp_error(j.sn, &r.sn) <= 4.0);
    assert!(
        ulp_error(j.cn, &r.cn) <= 4.0,
        "{} vs {}",
        j.cn,
        r.cn.to_f64()
    );
    assert!(ulp_error(j.dn, &r.dn) <= 4.0);
}

/// m outside [0, 1] next to the seams: m = 1 + δ and m = −δ, δ from 1e−1 down to 1e−16.
fn seams(n_per: usize, seed: u64, above_one: bool) -> Vec<(f64, Par)> {
    let mut g = Rng::new(seed);
    let mut v = vec![];
    for d in log_space(1e-1, 1e-16, 16) {
        let par = Par::M(if above_one { 1.0 + d } else { -d });
        let k = k_of(par);
        for _ in 0..n_per {
            v.push((g.uniform(-4.0 * k, 4.0 * k), par));
        }
    }
    v
}

/// m > 1 (up to `hi`) or m < 0 (down to −`hi`), u within ±4 quarter periods (or ±4000 with
/// `far`).
fn outside(n: usize, seed: u64, above_one: bool, hi: f64, far: bool) -> Vec<(f64, Par)> {
    let mut g = Rng::new(seed);
    (0..n)
        .map(|_| {
            let d = g.log_uniform(1e-3, hi);
            let par = Par::M(if above_one { 1.0 + d } else { -d });
            let k = k_of(par) * if far { 4000.0 } else { 4.0 };
            (g.uniform(-k, k), par)
        })
        .collect()
}

/// The reference of m outside [0, 1] (exact transformations in MPFR) satisfies the defining
/// equations: sn′ = cn dn, cn′ = −sn dn, dn′ = −m sn cn and am′ = dn, by central differences
/// in MPFR (step 2^−90, truncation ≈ 2^−180), and sn = sin am, cn = cos am.
#[test]
fn references_outside_unit() {
    let mut worst = 0.0f64;
    for (u, m) in [
        (0.5, 2.0),
        (1.5, -2.0),
        (3.7, 1.0 + 1e-9),
        (-7.2, 17.0),
        (2.2, -1e-7),
        (40.0, -30.0),
    ] {
        let h = 2f64.powi(-90);
        let (r0, mm, _) = mp_jacobi::general(u, m);
        let p = r0.sn.prec() + 200;
        // the reference at u ± h, with u ± h exact at precision p (not an f64)
        let at = |d: i32| {
            let (mu, muc, s) = if m > 1.0 {
                let mf = Float::with_val(p, m);
                (
                    Float::with_val(p, mf.recip_ref()),
                    Float::with_val(p, Float::with_val(p, &mf - 1u32) / &mf),
                    Float::with_val(p, mf.sqrt_ref()),
                )
            } else {
                let om = Float::with_val(p, 1u32 - Float::with_val(p, m));
                let muc = Float::with_val(p, om.recip_ref());
                (
                    Float::with_val(p, 1u32 - &muc),
                    muc,
                    Float::with_val(p, om.sqrt_ref()),
                )
            };
            let ud = Float::with_val(p, u) + Float::with_val(p, h) * d;
            let r = mp_jacobi::landen_mp(&Float::with_val(p, &ud * &s), &mu, &muc);
            if m > 1.0 {
                (Float::with_val(p, &r.sn / &s), r.dn, r.cn)
            } else {
                let sn = Float::with_val(p, &r.sn / &s) / &r.dn;
                (sn, Float::with_val(p, &r.cn / &r.dn), r.dn.recip())
            }
        };
        let (sp, cp, dp) = at(1);
        let (sm, cm, dm) = at(-1);
        let two_h = Float::with_val(p, h) * 2u32;
        let d = |a: &Float, b: &Float| Float::with_val(p, a - b) / &two_h;
        let res = [
            Float::with_val(p, d(&sp, &sm) - Float::with_val(p, &r0.cn * &r0.dn)),
            Float::with_val(p, d(&cp, &cm) + Float::with_val(p, &r0.sn * &r0.dn)),
            Float::with_val(p, d(&dp, &dm) + Float::with_val(p, &mm * &r0.sn) * &r0.cn),
            Float::with_val(p, &r0.sn - Float::with_val(p, r0.am.sin_ref())),
            Float::with_val(p, &r0.cn - Float::with_val(p, r0.am.cos_ref())),
        ];
        for x in res {
            worst = worst.max(x.abs().to_f64());
        }
    }
    println!("outside-[0,1] reference: max residual of the defining equations {worst:e}");
    assert!(worst < 1e-40, "{worst:e}");
}

/// m uniform in (1, 2] (μ = 1/m in [1/2, 1), the hyperbolic series of the reciprocal-modulus
/// transformation), u uniform within ±2 quarter periods: where ε(u|m) = √m (ε(v|μ) − μ_c v)
/// is a sum of terms up to 3.7 times the value (fuzz finding
/// `epsilon-reciprocal-modulus-hyperbolic-f32-1`, f32 ε(0.5 | 1.78125) at 12.7 ulp); the set
/// "m in (1, 21]" has m log-uniform from 1 + 1e-3 and placed few points there.
fn above_one_uniform(n: usize, seed: u64) -> Vec<(f64, Par)> {
    let mut g = Rng::new(seed);
    (0..n)
        .map(|_| {
            let par = Par::M(1.0 + g.unit());
            let k = 2.0 * k_of(par);
            (g.uniform(-k, k), par)
        })
        .collect()
}

/// |m| ≫ 1: m = ±10^3 … ±`hi` (log-uniform, both signs; `hi` near the precision's largest), u = ±√(t/|m|) with t = |m|u²
/// log-uniform in [1e−9, 30], so the scaled argument v = √|m| u runs from far below the
/// small-u branch's cut (|m|u² ≤ ε) to several quarter periods, at nomes of the mapped
/// parameter μ ≈ 1/m below ε² (the theta series keeps only the first term there).
fn huge_m(n: usize, seed: u64, hi: f64) -> Vec<(f64, Par)> {
    let mut g = Rng::new(seed);
    (0..n)
        .map(|i| {
            let am = g.log_uniform(1e3, hi);
            let m = if i % 2 == 0 { am } else { -am };
            let t = g.log_uniform(1e-9, 30.0);
            let u = (t / am).sqrt() * if i % 4 < 2 { 1.0 } else { -1.0 };
            (u, Par::M(m))
        })
        .collect()
}

/// Small arguments: |u| log-uniform from `lo` to 1e−1, m uniform in [0, 1] and (every third
/// point) outside, in (1, 5] and [−4, 0).
fn tiny_u(n: usize, seed: u64, lo: f64) -> Vec<(f64, Par)> {
    let mut g = Rng::new(seed);
    (0..n)
        .map(|i| {
            let u = g.log_uniform(lo, 1e-1) * if i % 2 == 0 { 1.0 } else { -1.0 };
            let m = match i % 3 {
                0 => g.unit(),
                1 => 1.0 + g.log_uniform(1e-3, 4.0),
                _ => -g.log_uniform(1e-3, 4.0),
            };
            (u, Par::M(m))
        })
        .collect()
}

fn all_sets<T: Real>() -> Vec<(&'static str, Vec<(f64, Par)>)> {
    let f32p = T::MANTISSA_DIGITS == 24;
    vec![
        ("uniform", uniform(1500, 1)),
        ("mc-1e-1..1e-16 (mc input)", near_one(30, 2, true)),
        ("mc-1e-1..1e-16 (m input)", near_one(12, 3, false)),
        ("tiny-m", tiny_m(400, 4, if f32p { 1e-38 } else { 1e-300 })),
        ("u-to-1e3-periods", large_u(400, 5)),
        ("near-zeros", near_zeros(6)),
        ("special", special()),
        ("tiny-u", tiny_u(600, 13, if f32p { 1e-36 } else { 1e-300 })),
        ("m = 1 + 1e-1..1e-16", seams(20, 7, true)),
        ("m = -1e-1..-1e-16", seams(20, 8, false)),
        ("m in (1, 21]", outside(600, 9, true, 20.0, false)),
        ("m in [-20, 0)", outside(600, 10, false, 20.0, false)),
        (
            "m in (1, 2], u within 2 quarter periods",
            above_one_uniform(600, 15),
        ),
        (
            "abs(m) >= 1e3, abs(m) u^2 in [1e-9, 30]",
            huge_m(600, 14, if f32p { 3e38 } else { 1.7e308 }),
        ),
        ("m outside, u to 1e3 periods", {
            let mut v = outside(150, 11, true, 3.0, true);
            v.extend(outside(150, 12, false, 3.0, true));
            v
        }),
    ]
}

fn check<T: Real>() {
    let mut tot = [0.0f64; 4];
    for (name, pts) in all_sets::<T>() {
        let o = run::<T>(name, &pts);
        for i in 0..4 {
            tot[i] = tot[i].max(o[i]);
        }
    }
    let pn = prec_name::<T>();
    println!(
        "{pn}: max over all sets: sn/cn/dn {:.2} ulp, {:.2} eps abs; am {:.2} ulp; epsilon {:.2} ulp",
        tot[0], tot[1], tot[2], tot[3]
    );
    assert!(
        tot[0] <= 4.0,
        "{pn} sn/cn/dn relative {:.2} ulp > 4",
        tot[0]
    );
    assert!(
        tot[1] <= 4.0,
        "{pn} sn/cn/dn absolute {:.2} eps > 4",
        tot[1]
    );
    assert!(tot[2] <= 4.0, "{pn} am {:.2} ulp", tot[2]);
    assert!(tot[3] <= 8.0, "{pn} epsilon {:.2} ulp", tot[3]);
}

#[test]
fn precision_f64() {
    check::<f64>();
}

#[test]
fn precision_f32() {
    check::<f32>();
}
