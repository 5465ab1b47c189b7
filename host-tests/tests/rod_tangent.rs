//! Issue 4, checks (b) and (c) applied to the kernel, plus its constants:
//! - the kernel's unit tangent against the reference tangent r'(s) (the reference's own tangent is
//!   verified against differences of its positions and the equilibrium 2.22 in rod_reference.rs);
//! - the kernel's positions against an order-100 Taylor integration in MPFR of r'' = M × r',
//!   M = e_k × r + λ e_k, started from the reference state at s = 0, over ±3 periods;
//! - roots, m, s_per and a_Min against the reference.
//!
//! Run: `cargo test -p host-tests --test rod_tangent -- --nocapture --test-threads 2`
#![allow(clippy::needless_range_loop)]

mod rod_common;

use elastica_real::Real;
use host_tests::mp_rod::{integrate, RodKind, RP};
use host_tests::rng::Rng;
use host_tests::stats::report;
use rod_common::*;
use rug::Float;

/// Every set, thinned (for the constants).
fn all_sets() -> Vec<Case> {
    let mut v = generic_cases(31, 40);
    v.extend(n1_cases().into_iter().step_by(3));
    v.extend(m1_cases().into_iter().step_by(5));
    v.extend(u3zero_cases().into_iter().step_by(3));
    v.extend(helix_cases().into_iter().step_by(6));
    v.extend(planar_cases());
    v.extend(circle_cases());
    v
}

/// Tangent sets. Budget (ours; the issue budgets positions): the same 32 eps, scaled by
/// max(1, |s|). The n = 1 set exercises the tangent at and around the axis crossing s_per/2
/// (s within 1e-12 relative of it on both sides), where an earlier kernel flipped the sign of the
/// horizontal components at s = fl(s_per/2) (λ = 0.75, tP = −0.46875, a = −1.25,
/// s = 1.5637956240639863) and lost digits like 1/ε nearby.
fn tangent_sets() -> Vec<(&'static str, Vec<Case>)> {
    vec![
        ("generic", generic_cases(31, 40)),
        ("n=1 (axis crossing)", n1_cases()),
        (
            "m=1 (homoclinic)",
            m1_cases().into_iter().step_by(3).collect(),
        ),
        (
            "u3=0 (straight rod)",
            u3zero_cases().into_iter().step_by(3).collect(),
        ),
        (
            "u2=u3 (helix)",
            helix_cases().into_iter().step_by(6).collect(),
        ),
        ("2D elastica", planar_cases()),
        ("circle", circle_cases()),
    ]
}

fn tangents<T: Real>() {
    let mut rng = Rng::new(301);
    let mut failed = Vec::new();
    for (name, cases) in tangent_sets() {
        let r = run_quantity::<T>(Quantity::Tangent, name, &cases, |rod| {
            default_s(rod, &mut rng, 2)
        });
        if r.stats.max > BUDGET || !r.eval_errors.is_empty() || !r.domain_mismatch.is_empty() {
            failed.push(format!("{name}: {}", r.stats));
        }
    }
    assert!(failed.is_empty(), "{failed:?}");
}

fn ode_cases() -> Vec<Case> {
    let mut v = generic_cases(32, 4);
    v.extend([
        case("ode", 0.75, -0.46875 + 1e-9, -1.25),
        case("ode", 0.75, -0.46875, -1.25),
        case("ode", 1.0, 0.5 - 1e-15, 1.0),
        case("ode", 0.5, 0.5, 2.0),
        case("ode", 0.5, 0.5, 2.0 + 1e-12),
        case("ode", 0.75, -0.75, -2.0 + 1e-9),
        case("ode", 2.25, 1.5, 1.1875),
        case("ode", 2.25, 1.5, 1.1875 + 1e-10),
        case("ode", 0.0, 0.0, 1.5),
        case("ode", 0.0, 0.0, 3.0),
    ]);
    v
}

fn ode<T: Real>() {
    let mut errs = Vec::new();
    let mut worst = (0.0, String::new());
    for c in ode_cases() {
        let Some(((l, t, a), rr, kr)) = rods_of::<T>(&c) else {
            continue;
        };
        let span = match (&rr.s_per, rr.kind) {
            (Some(sp), k) if k != RodKind::Uniform => 3.0 * sp.to_f64(),
            _ => 12.0,
        };
        let sq3 = rr.u3().to_f64().sqrt();
        let st0 = rr.state0();
        for dir in [1.0, -1.0] {
            let mut st = st0.clone();
            let mut prev = Float::with_val(RP, 0);
            for k in 1..=9 {
                let s = rt::<T>(dir * span * k as f64 / 9.0);
                let sf = Float::with_val(RP, s);
                let (ns, _) = integrate(&rr.lambda, &st, &prev, &sf);
                st = ns;
                prev = sf;
                let x = kr.position(T::c(s)).unwrap();
                let mut d2 = Float::with_val(RP, 0);
                for i in 0..3 {
                    d2 += Float::with_val(RP, &st.r[i] - x[i]).square();
                }
                let e = d2.sqrt().to_f64() / (T::EPS.to_f64() * 1f64.max(s.abs()).max(sq3));
                if e > worst.0 {
                    worst = (e, format!("({l:e},{t:e},{a:e}) s={s:e}"));
                }
                errs.push(e);
            }
        }
    }
    let st = report(
        "rod position vs Taylor ODE",
        prec_name::<T>(),
        "±3 periods",
        "eps*max(1,|s|,sqrt(u3))",
        &errs,
    );
    println!("ODE {}: {st} worst {}", prec_name::<T>(), worst.1);
    assert!(st.n > 100);
    assert!(st.max <= BUDGET, "{st} at {}", worst.1);
}

/// Roots, gaps, m, s_per, a_Min against the reference (reported; asserted where the issue gives a
/// budget: a_Min and the roots at 32 eps of their scale are the position stage's prerequisites).
fn constants<T: Real>() {
    let eps = T::EPS.to_f64();
    let mut e_roots = Vec::new();
    let mut e_gap = Vec::new();
    let mut e_m = Vec::new();
    let mut e_sper = Vec::new();
    let mut e_amin = Vec::new();
    let mut worst_amin = (0.0, String::new());
    for c in all_sets() {
        let Some(((l, t, _), rr, kr)) = rods_of::<T>(&c) else {
            continue;
        };
        let kc = kr.constants();
        let d = |x: f64, r: &Float| Float::with_val(RP, r - x).abs().to_f64();
        let u = &rr.roots.u;
        let sc = 1f64.max(u[2].to_f64()).max(-u[0].to_f64());
        let er = (0..3).map(|i| d(kc.u[i], &u[i])).fold(0.0, f64::max) / (eps * sc);
        e_roots.push(er);
        e_gap.push(d(kc.d32, &rr.roots.d32).max(d(kc.d21, &rr.roots.d21)) / (eps * sc));
        e_m.push(d(kc.m, &rr.m).max(d(kc.mc, &rr.mc)) / eps);
        if let (Some(ks), Some(rs)) = (kc.s_per, &rr.s_per) {
            if rr.kind != RodKind::Uniform {
                e_sper.push(d(ks, rs) / (eps * rs.to_f64()));
            }
        }
        let am = host_tests::mp_rod::a_min(l, t);
        if let Ok(ka) = kernel::a_min::<T>(T::c(l), T::c(t)) {
            let e = d(ka, &am) / (eps * 1f64.max(am.to_f64().abs()));
            if e > worst_amin.0 {
                worst_amin = (e, format!("λ={l:e} tP={t:e}"));
            }
            e_amin.push(e);
        }
    }
    let p = prec_name::<T>();
    let s1 = report(
        "rod roots u1,u2,u3",
        p,
        "all sets",
        "eps*max(1,u3,-u1)",
        &e_roots,
    );
    let s2 = report(
        "rod gaps u3-u2,u2-u1",
        p,
        "all sets",
        "eps*max(1,u3,-u1)",
        &e_gap,
    );
    let s3 = report("rod m, m_c", p, "all sets", "eps", &e_m);
    let s4 = report("rod s_per", p, "all sets", "eps (relative)", &e_sper);
    let s5 = report("a_Min", p, "all sets", "eps*max(1,|a_Min|)", &e_amin);
    println!(
        "constants {p}: roots {s1}\n  gaps {s2}\n  m {s3}\n  s_per {s4}\n  a_Min {s5} worst {}",
        worst_amin.1
    );
    assert!(s5.n > 50);
    assert!(s5.max <= BUDGET, "a_Min {s5} at {}", worst_amin.1);
}

host_tests::both_precisions!(tangents, ode, constants);
