//! Self-validation of the MPFR reference rods (host_tests::mp_rod) before they judge the kernel.
//!
//! - sn/cn/dn: F(am(w) | m) = w by quadrature; sn² + cn² = 1; dn² + m sn² = 1.
//! - roots: Table II rows exactly; Vieta; the trigonometric formula 2.31 agrees on random rods.
//! - a_Min: exact helices (built from the z-parametrisation, App. C) sit at a_Min with Δ = 0 and
//!   u2 = u3 exactly; Δ changes sign across a_Min; the tP = ±λ cases.
//! - the closed form satisfies the equilibrium (2.22) and |r'| = 1 (6th-order differences) and
//!   agrees with an order-100 Taylor integration of r'' = M × r' over ±3 periods, on generic rods
//!   and at 1e-3 … 1e-15 from every singular set, and on them.
//! - Table II characteristics: circle radius and z ≡ 0, helix radius and pitch, planar 2D
//!   elastica with m, homoclinic ρ_max.
//!
//! Run: `cargo test -p host-tests --test rod_reference -- --nocapture` (prints REF lines).
#![allow(clippy::needless_range_loop)]

use host_tests::mp_rod::jacobi::{ellip_k_mc, sncndn};
use host_tests::mp_rod::roots::{delta_quartic, p3_coeffs};
use host_tests::mp_rod::*;
use host_tests::rng::Rng;
use rug::ops::Pow;
use rug::Float;

const P: u32 = RP;

fn fv(x: f64) -> Float {
    Float::with_val(P, x)
}
fn ab(x: Float) -> f64 {
    x.abs().to_f64()
}
fn dist3(a: &[Float; 3], b: &[Float; 3]) -> f64 {
    (0..3)
        .map(|i| ab(Float::with_val(P, &a[i] - &b[i])))
        .fold(0.0, f64::max)
}

/// The exact helices of [`exact_helices`] for (p, q) up to (7.875, 8.125).
fn exact_helix_set() -> Vec<(f64, f64, f64, f64, f64)> {
    exact_helices(&[(0.0, 2.0), (1.5, 2.5), (3.75, 4.25), (7.875, 8.125)])
}

#[test]
fn jacobi_against_quadrature_of_f() {
    let mut rng = Rng::new(41);
    let mut worst: f64 = 0.0;
    let mut worst_id: f64 = 0.0;
    for i in 0..40 {
        let mc = match i % 4 {
            0 => rng.unit(),
            1 => rng.log_uniform(1e-30, 1e-2),
            2 => 1.0 - rng.log_uniform(1e-30, 1e-2),
            _ => rng.log_uniform(1e-3, 1.0),
        };
        let mcf = fv(mc);
        let m = Float::with_val(P, 1u32 - &mcf);
        let k = ellip_k_mc(&mcf, P);
        let w = Float::with_val(P, &k * rng.uniform(-1.0, 1.0));
        let (sn, cn, dn) = sncndn(&w, &mcf, P);
        let id1 = Float::with_val(P, sn.square_ref()) + Float::with_val(P, cn.square_ref()) - 1u32;
        let id2 = Float::with_val(P, dn.square_ref())
            + Float::with_val(P, &m * Float::with_val(P, sn.square_ref()))
            - 1u32;
        worst_id = worst_id.max(ab(id1)).max(ab(id2));
        // am = atan2(sn, cn) ∈ [−π/2, π/2]; F(am | m) = ∫0^am dθ/√(1 − m sin²θ).
        let am = Float::with_val(P, sn.atan2_ref(&cn));
        let (lo, hi, sg) = if am.is_sign_negative() {
            (Float::with_val(P, &am), fv(0.0), -1.0)
        } else {
            (fv(0.0), Float::with_val(P, &am), 1.0)
        };
        // Branch points of the integrand at θ = ±π/2 + i acosh(1/√m).
        let ybr = if m.is_zero() {
            f64::INFINITY
        } else {
            (1.0 / m.to_f64().sqrt()).acosh().max(1e-300)
        };
        let dist = |x: &Float| {
            let d = (x.to_f64().abs() - std::f64::consts::FRAC_PI_2).abs();
            d.hypot(ybr)
        };
        let mut fint = |th: &Float| {
            let s = Float::with_val(P, th.sin_ref());
            let v = Float::with_val(P, 1u32 - Float::with_val(P, &m * s.square()));
            [v.sqrt().recip()]
        };
        let ([fval], _) = quad::integrate(&lo, &hi, &dist, &mut fint);
        let err = ab(Float::with_val(P, &fval * sg) - &w) / w.to_f64().abs().max(1e-300);
        worst = worst.max(err);
    }
    println!("REF jacobi: max rel |F(am w) - w| / |w| = {worst:.3e}, identities {worst_id:.3e}");
    assert!(worst < 1e-85, "{worst}");
    assert!(worst_id < 1e-90, "{worst_id}");
}

#[test]
fn roots_table_ii_and_vieta() {
    let chk = |l: f64, t: f64, a: f64, want: [f64; 3]| {
        let r = p3_roots(l, t, a).unwrap();
        for i in 0..3 {
            assert_eq!(
                r.u[i],
                want[i],
                "({l},{t},{a}) root {i}: {}",
                r.u[i].to_f64()
            );
        }
        r
    };
    // Circles (λ = 1/√a, tP = 1/λ): u2 = u3 = a, u1 = −λ² (from u1 + 2a = 2a − λ²).
    for &(l, t, a) in &[
        (1.0, 1.0, 1.0),
        (0.5, 2.0, 4.0),
        (2.0, 0.5, 0.25),
        (-1.0, -1.0, 1.0),
    ] {
        chk(l, t, a, [-l * l, a, a]);
        assert_eq!(RefRod::new(l, t, a).unwrap().kind, RodKind::Uniform);
    }
    // Inflexional 2D elastica: (a − 2, 0, a + 2), m = (2 + a)/4.
    for &a in &[-1.5, -0.25, 0.0, 1.0, 1.875] {
        chk(0.0, 0.0, a, [a - 2.0, 0.0, a + 2.0]);
        let rod = RefRod::new(0.0, 0.0, a).unwrap();
        assert_eq!(rod.kind, RodKind::AxisCrossing);
        assert_eq!(rod.m, Float::with_val(P, 2.0 + a) / 4u32);
    }
    // Non-inflexional 2D elastica: (0, a − 2, a + 2), m = 4/(2 + a).
    for &a in &[2.5, 3.0, 7.0] {
        chk(0.0, 0.0, a, [0.0, a - 2.0, a + 2.0]);
        let rod = RefRod::new(0.0, 0.0, a).unwrap();
        assert_eq!(rod.kind, RodKind::Generic);
        assert!(rod.c0.is_zero());
        let m = Float::with_val(P, 4.0) / Float::with_val(P, 2.0 + a);
        assert!(ab(Float::with_val(P, &rod.m - &m)) < 1e-110);
    }
    // Homoclinics λ = tP, a = 2: u1 = u2 = 0, u3 = 4 − λ² = ρ_max².
    for &l in &[0.5, -1.25, 1.875, 0.0] {
        chk(l, l, 2.0, [0.0, 0.0, 4.0 - l * l]);
        let rod = RefRod::new(l, l, 2.0).unwrap();
        assert_eq!(rod.kind, RodKind::Homoclinic);
        assert_eq!(rod.m, 1u32);
    }
    // Straight rods: a = 2, tP = λ, |λ| > 2 and a = −2, tP = −λ: u2 = u3 = 0.
    chk(3.0, 3.0, 2.0, [-5.0, 0.0, 0.0]);
    chk(0.75, -0.75, -2.0, [-4.5625, 0.0, 0.0]);
    assert_eq!(
        RefRod::new(0.75, -0.75, -2.0).unwrap().kind,
        RodKind::Straight
    );
    // Out of domain.
    assert!(RefRod::new(0.3, 0.7, -1.0).is_err());

    // Vieta and the trigonometric formula (2.31) on random rods.
    let mut rng = Rng::new(7);
    let mut worst_v: f64 = 0.0;
    let mut worst_t: f64 = 0.0;
    let mut n = 0;
    while n < 200 {
        let l = rng.uniform(-3.0, 3.0);
        let t = rng.uniform(-3.0, 3.0);
        let am = a_min(l, t).to_f64();
        let a = am + rng.uniform(0.0, 5.0);
        let Ok(r) = p3_roots(l, t, a) else { continue };
        n += 1;
        let [e2, e1, e0] = &r.eps;
        let [u1, u2, u3] = &r.u;
        let s1 = Float::with_val(P, u1 + u2) + u3 + e2;
        let s2 =
            Float::with_val(P, u1 * u2) + Float::with_val(P, u1 * u3) + Float::with_val(P, u2 * u3)
                - e1;
        let s3 = Float::with_val(P, u1 * u2) * u3 + e0;
        let sc = 1.0 + e2.to_f64().abs() + e1.to_f64().abs() + e0.to_f64().abs();
        worst_v = worst_v.max((ab(s1) + ab(s2) + ab(s3)) / sc);
        // 2.31: u_k = (2a − λ²)/3 + 2√(−p/3) cos(acos(−q/2 √(−27/p³))/3 + 2kπ/3).
        let pp = Float::with_val(P, e1 - Float::with_val(P, e2.square_ref()) / 3u32);
        let qq = Float::with_val(P, e2.square_ref()) * e2 * 2u32 / 27u32
            - Float::with_val(P, e1 * e2) / 3u32
            + e0;
        let mp3 = Float::with_val(P, -&pp) / 3u32;
        let arg = Float::with_val(P, -&qq) / 2u32
            * Float::with_val(
                P,
                Float::with_val(P, 27u32) / Float::with_val(P, -&pp).pow(3u32),
            )
            .sqrt();
        let th = arg.clamp(&-1.0f64, &1.0f64).acos() / 3u32;
        let mut trig: Vec<Float> = (1..=3)
            .map(|k| {
                let ang = Float::with_val(P, &th + Float::with_val(P, pi(P) * (2 * k)) / 3u32);
                Float::with_val(P, -e2) / 3u32
                    + Float::with_val(P, mp3.sqrt_ref()) * ang.cos() * 2u32
            })
            .collect();
        trig.sort_by(|x, y| x.partial_cmp(y).unwrap());
        for k in 0..3 {
            worst_t = worst_t.max(ab(Float::with_val(P, &trig[k] - &r.u[k])) / sc);
        }
    }
    println!("REF roots: Vieta max {worst_v:.3e}, vs trig formula 2.31 max {worst_t:.3e} (200 random rods)");
    assert!(worst_v < 1e-100, "{worst_v}");
    // 2.31 loses half the digits near double roots (acos near ±1); random rods are not there.
    assert!(worst_t < 1e-40, "{worst_t}");
}

#[test]
fn a_min_helices_and_domain_boundary() {
    // Exact helices: Δ = 0 and u2 = u3 exactly, and a = a_Min(λ, tP).
    let hel = exact_helix_set();
    assert!(hel.len() > 30);
    let mut worst: f64 = 0.0;
    let mut n = 0;
    for &(l, t, a, u23, u1) in &hel {
        let r = p3_roots(l, t, a).unwrap();
        assert_eq!(r.delta, std::cmp::Ordering::Equal, "({l},{t},{a})");
        assert_eq!(r.u[1], u23);
        assert_eq!(r.u[2], u23);
        assert_eq!(r.u[0], u1);
        let am = a_min(l, t);
        let d = ab(Float::with_val(P, &am - a));
        if d > 1e-80 {
            println!(
                "helix ({l},{t},{a}) u23={u23}: a_Min = {} (not at a_Min)",
                am.to_f64()
            );
        } else {
            n += 1;
        }
        worst = worst.max(d.min(1.0));
        let rod = RefRod::new(l, t, a).unwrap();
        assert_eq!(rod.kind, RodKind::Uniform);
        // Table II: ρ0 = √((2a − λ² + √(−3p))/3), p_z = 2π (a − ρ0²)ρ0² / (λρ0² + 2tP − aλ).
        let [e2, e1, _] = p3_coeffs(&fv(l), &fv(t), &fv(a));
        let pp = Float::with_val(P, &e1 - Float::with_val(P, e2.square_ref()) / 3u32);
        let rho2 = (Float::with_val(P, 2.0 * a - l * l)
            + Float::with_val(P, Float::with_val(P, -3 * pp).sqrt()))
            / 3u32;
        assert!(ab(Float::with_val(P, &rho2 - u23)) < 1e-100);
        let s1 = fv(1.375);
        let p0 = rod.eval(&fv(0.0));
        let p1 = rod.eval(&s1);
        let rho = Float::with_val(
            P,
            Float::with_val(P, p1.r[0].square_ref()) + p1.r[1].clone().square(),
        )
        .sqrt();
        assert!(ab(Float::with_val(P, rho.square_ref()) - &rho2) < 1e-100);
        let den = Float::with_val(P, &rho2 * l) + 2.0 * t - Float::with_val(P, a * l);
        if !den.is_zero() {
            let pz =
                Float::with_val(P, a - Float::with_val(P, &rho2)) * &rho2 * pi(P) * 2u32 / &den;
            let dphi = Float::with_val(P, p1.phi.as_ref().unwrap() - p0.phi.as_ref().unwrap());
            let pz_cf = Float::with_val(P, &p1.r[2] - &p0.r[2]) * pi(P) * 2u32 / dphi;
            assert!(ab(Float::with_val(P, &pz - &pz_cf)) < 1e-90 * (1.0 + pz.to_f64().abs()));
        }
    }
    println!(
        "REF a_Min: {n}/{} exact helices at a_Min (|a − a_Min| ≤ 1e-80)",
        hel.len()
    );
    assert_eq!(n, hel.len(), "helices off a_Min");

    // Domain boundary: Δ ≥ 0 and u3 ≥ 0 just above a_Min, not just below; u3 − u2 → 0 at a_Min.
    let mut rng = Rng::new(3);
    let mut worst_gap: f64 = 0.0;
    for _ in 0..60 {
        let l = rng.uniform(-4.0, 4.0);
        let t = rng.uniform(-4.0, 4.0);
        let am = a_min(l, t);
        let sc = 1.0 + am.to_f64().abs();
        let up = Float::with_val(P, &am + 1e-70 * sc);
        let dn = Float::with_val(P, &am - 1e-70 * sc);
        let r_up = p3_roots_mp(&fv(l), &fv(t), &up);
        assert!(r_up.is_ok(), "({l},{t}) above a_Min rejected");
        let gap = r_up.unwrap().d32.to_f64();
        worst_gap = worst_gap.max(gap);
        assert!(
            p3_roots_mp(&fv(l), &fv(t), &dn).is_err(),
            "({l},{t}) below a_Min accepted"
        );
        // Δ(a) of D1 vanishes at a_Min.
        let q = delta_quartic(l, t);
        let mut v = Float::with_val(P, 0);
        for c in &q {
            v = v * &am + c;
        }
        assert!(ab(v) < 1e-80 * sc.powi(4));
    }
    println!("REF a_Min: 60 random (λ,tP): accepted at a_Min+1e-70, rejected at a_Min−1e-70; max u3−u2 at a_Min+1e-70 = {worst_gap:.3e}");
    assert!(worst_gap < 1e-30);
    // tP = −λ: a_Min = −2 (double root); tP = λ ∈ [−2, 2]: a_Min = a2 < 2; λ = tP = 0: −2.
    assert!(ab(a_min(0.8, -0.8) + 2.0) < 1e-90);
    assert!(ab(a_min(0.0, 0.0) + 2.0) < 1e-90);
    let a2 = a_min(1.0, 1.0);
    assert!(a2 < 2.0 && a2 > -2.0);
    assert!(
        ab(Float::with_val(P, &a2 - 1.0)) < 1e-90,
        "λ=tP=1 helix/circle at a=1"
    );
    assert!(ab(a_min(2.0, 2.0) - 2.0) < 1e-90);
    assert!(ab(a_min(3.0, 3.0) - 2.0) < 1e-90);
}

/// Rods on and near every singular set, plus generic ones.
fn rod_sets() -> Vec<(&'static str, f64, f64, f64)> {
    let mut v: Vec<(&'static str, f64, f64, f64)> = Vec::new();
    let mut rng = Rng::new(11);
    while v.len() < 6 {
        let l = rng.uniform(-3.0, 3.0);
        let t = rng.uniform(-3.0, 3.0);
        let a = a_min(l, t).to_f64() + rng.uniform(0.01, 4.0);
        if RefRod::new(l, t, a).is_ok() {
            v.push(("generic", l, t, a));
        }
    }
    for &e in &[1e-3, 1e-9, 1e-15] {
        // n = 1: tP = aλ/2 ± ε (λ = 0.75, a = −1.25 and λ = 1, a = 1).
        v.push(("n=1", 0.75, -0.46875 + e, -1.25));
        v.push(("n=1", 0.75, -0.46875 - e, -1.25));
        v.push(("n=1", 1.0, 0.5 + e, 1.0));
        // m = 1: λ = tP, a = 2 ± ε.
        v.push(("m=1", 0.5, 0.5, 2.0 + e));
        v.push(("m=1", 0.5, 0.5, 2.0 - e));
        // u3 = 0: a = −2 + ε, tP = −λ; a = 2 + ε, tP = λ = 3.
        v.push(("u3=0", 0.75, -0.75, -2.0 + e));
        v.push(("u3=0", 3.0, 3.0, 2.0 + e));
        // u2 = u3: exact helix plus ε.
        v.push(("u2=u3", 2.25, 1.5, 1.1875 + e));
        // 2D elastica near a = 2.
        v.push(("2D", 0.0, 0.0, 2.0 - e));
        v.push(("2D", 0.0, 0.0, 2.0 + e));
    }
    // Exactly singular.
    v.push(("n=1 exact", 0.75, -0.46875, -1.25));
    v.push(("m=1 exact", 0.5, 0.5, 2.0));
    v.push(("u3=0 exact", 0.75, -0.75, -2.0));
    v.push(("helix exact", 2.25, 1.5, 1.1875));
    v.push(("circle", 0.5, 2.0, 4.0));
    v.push(("2D infl", 0.0, 0.0, 0.5));
    v.push(("2D non-infl", 0.0, 0.0, 3.0));
    v
}

fn sample_s(rod: &RefRod) -> Vec<f64> {
    match &rod.s_per {
        Some(sp) if rod.kind != RodKind::Uniform => {
            let sp = sp.to_f64();
            vec![
                0.37 * sp,
                0.5 * sp * (1.0 - 1e-3),
                0.5 * sp,
                1.5 * sp,
                2.3 * sp,
                -1.7 * sp,
            ]
        }
        _ => vec![0.3, -1.1, 4.0, 0.0],
    }
}

#[test]
fn residual_of_equilibrium() {
    let mut worst = [0.0f64; 3];
    let mut count = 0;
    for (name, l, t, a) in rod_sets() {
        let rod = match RefRod::new(l, t, a) {
            Ok(r) => r,
            Err(e) => {
                println!("  skip {name} ({l},{t},{a}): {e:?}");
                continue;
            }
        };
        let mut w = [0.0f64; 3];
        for s in sample_s(&rod) {
            let (res, unit, td) = residual(&rod, &fv(s));
            w[0] = w[0].max(res.to_f64());
            w[1] = w[1].max(unit.to_f64());
            w[2] = w[2].max(td.to_f64());
            count += 1;
        }
        if w[0] > 1e-60 || w[1] > 1e-60 || w[2] > 1e-60 {
            println!(
                "  {name} ({l:e},{t:e},{a:e}) {:?}: res {:.2e} unit {:.2e} tangent {:.2e}",
                rod.kind, w[0], w[1], w[2]
            );
        }
        for i in 0..3 {
            worst[i] = worst[i].max(w[i]);
        }
    }
    println!(
        "REF residual (2.22) over {count} points: max |r'×r''+tP r'−(e_k×r+λe_k)| = {:.3e}, max ||r'|−1| = {:.3e}, max |r'_fd − t| = {:.3e}",
        worst[0], worst[1], worst[2]
    );
    assert!(
        worst[0] < 1e-60 && worst[1] < 1e-60 && worst[2] < 1e-60,
        "{worst:?}"
    );
}

#[test]
fn taylor_ode_matches_closed_form() {
    let mut worst: f64 = 0.0;
    let mut worst_name = String::new();
    let mut rods = 0;
    for (name, l, t, a) in rod_sets() {
        // The ODE check is slower: every generic rod, and ε = 1e-9, 1e-15 and exact singular ones.
        let Ok(rod) = RefRod::new(l, t, a) else {
            continue;
        };
        if name.contains("2D") && !name.contains("infl") {
            continue;
        }
        let span = match (&rod.s_per, rod.kind) {
            (Some(sp), k) if k != RodKind::Uniform => 3.0 * sp.to_f64(),
            _ => 10.0,
        };
        let st0 = rod.state0();
        let mut w: f64 = 0.0;
        for dir in [1.0, -1.0] {
            let mut st = st0.clone();
            let mut prev = fv(0.0);
            let ss: Vec<f64> = (1..=7).map(|k| dir * span * k as f64 / 7.0).collect();
            let refs = rod.eval_many(&ss.iter().map(|&s| fv(s)).collect::<Vec<_>>());
            for (s, rp) in ss.iter().zip(refs.iter()) {
                let sf = fv(*s);
                let (ns, _) = integrate(&rod.lambda, &st, &prev, &sf);
                st = ns;
                prev = sf;
                w = w.max(dist3(&st.r, &rp.r)).max(dist3(&st.t, &rp.t));
            }
        }
        rods += 1;
        if w > 1e-60 {
            println!(
                "  {name} ({l:e},{t:e},{a:e}) {:?}: |closed − ODE| = {w:.3e}",
                rod.kind
            );
        }
        if w > worst {
            worst = w;
            worst_name = format!("{name} ({l:e},{t:e},{a:e})");
        }
    }
    println!("REF Taylor ODE (order 100) vs closed form over ±3 periods, {rods} rods: max |Δr|,|Δr'| = {worst:.3e} at {worst_name}");
    assert!(worst < 1e-60, "{worst}");
}

#[test]
fn table_ii_characteristics() {
    // Circles: radius √a and z ≡ 0.
    for &(l, t, a) in &[(1.0, 1.0, 1.0), (0.5, 2.0, 4.0), (2.0, 0.5, 0.25)] {
        let rod = RefRod::new(l, t, a).unwrap();
        for s in [0.7, -3.0, 11.0] {
            let p = rod.eval_f64(s);
            assert!(p.r[2].is_zero());
            let rho2 = Float::with_val(P, p.r[0].square_ref()) + p.r[1].clone().square();
            assert!(ab(rho2 - a) < 1e-100);
        }
    }
    // 2D elastica λ = tP = 0: planar (y ≡ 0).
    for &a in &[-1.5, 0.5, 1.875, 2.5, 6.0] {
        let rod = RefRod::new(0.0, 0.0, a).unwrap();
        for s in [0.7, -3.0, 11.0] {
            let p = rod.eval_f64(s);
            assert!(ab(p.r[1].clone()) < 1e-100, "a={a} s={s}");
        }
    }
    // Homoclinic: ρ(0) = ρ_max = √(4 − λ²), ρ → 0 as s → ∞, φ = λ s/2.
    for &l in &[0.5, -1.25] {
        let rod = RefRod::new(l, l, 2.0).unwrap();
        let p0 = rod.eval_f64(0.0);
        assert!(ab(Float::with_val(P, p0.r[0].square_ref()) - (4.0 - l * l)) < 1e-100);
        let p = rod.eval_f64(120.0);
        assert!(p.u.to_f64() < 1e-40);
        assert!(ab(Float::with_val(P, p.phi.as_ref().unwrap() - 60.0 * l)) < 1e-100);
    }
    // Quasi-periodicity: r(s + s_per) has z advanced by z_per and φ by λ s_per/2 + φ_per_q.
    let rod = RefRod::new(0.3, 0.7, 2.5).unwrap();
    let sp = rod.s_per.clone().unwrap();
    let s0 = fv(0.41);
    let s1 = Float::with_val(P, &s0 + &sp);
    let (a, b) = (rod.eval(&s0), rod.eval(&s1));
    let dz = Float::with_val(P, &b.r[2] - &a.r[2]) - &rod.z_per;
    assert!(ab(dz) < 1e-90);
    println!("REF Table II: circles, 2D planarity, homoclinic ρ_max, quasi-periodicity OK");
}
