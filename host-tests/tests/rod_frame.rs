//! Issue 5 verification: the kernel's cross-section orientation (Euler angles, Darboux frame,
//! ζ), curvature, torsion and loads against an MPFR integration of the frame ODE
//! d_μ' = Ω × d_μ, Ω = M + (K0/K3 − 1) tP t, alongside r'' = M × r' (ERRATA B20), started from
//! the closed-form state at s = 0 (`host_tests::mp_frame`). Independent of the kernel's ψ±/ζ
//! formulas: the reference never evaluates an elliptic integral of the third kind.
//!
//! Frame error: max over the 9 entries of (d1, d2, d3) of |kernel − reference| in units of
//! eps · max(1, |s|) (budget 64, f64 and f32). Reproduce:
//! `cargo test -p host-tests --test rod_frame -- --nocapture --test-threads 2`.
#![allow(clippy::needless_range_loop)]

use elastica::{FrameWant, Rod};
use elastica_real::Real;
use host_tests::mp_frame::{angle_diff, FrameRef};
use host_tests::mp_rod::{a_min, random_params, RefRod, RodKind, RP};
use host_tests::rng::{log_space, Rng};
use host_tests::stats::report;
use host_tests::{prec_name, rt};
use rug::Float;

const BUDGET: f64 = 64.0;

#[derive(Clone, Debug)]
struct FCase {
    l: f64,
    t: f64,
    a: f64,
    k: f64,
    phi: f64,
}

fn fc(l: f64, t: f64, a: f64, k: f64, phi: f64) -> FCase {
    FCase { l, t, a, k, phi }
}

/// Distances from a singular set: 1e-2, 1e-4, …, 1e-14 and 1e-15.
fn eps_list() -> Vec<f64> {
    let mut v: Vec<f64> = log_space(1e-2, 1e-14, 7);
    v.push(1e-15);
    v
}

/// Per-set error samples (eps-scaled).
#[derive(Default)]
struct Errs {
    frame: Vec<f64>,
    d3: Vec<f64>,
    euler: Vec<f64>,
    zeta: Vec<f64>,
    frenet: Vec<f64>,
    kappa: Vec<f64>,
    tg: Vec<f64>,
    darboux: Vec<f64>,
    energy: Vec<f64>,
    ode_self: f64,
    identity: f64,
    worst: String,
    worst_e: f64,
    rods: usize,
    skipped: usize,
}

/// s samples: 0, the half period ± 1e-2…1e-12 relative, whole and half periods, and random
/// within ±`periods` periods; a fixed range for infinite periods.
fn samples(rr: &RefRod, rng: &mut Rng, nrand: usize, periods: f64, smax: f64) -> Vec<f64> {
    let mut v = vec![0.0, 1e-9, -1e-9];
    match (&rr.s_per, rr.kind) {
        (Some(sp), k) if k != RodKind::Uniform => {
            let sp = sp.to_f64();
            let sh = sp / 2.0;
            v.push(sh);
            for e in [1e-2, 1e-6, 1e-12] {
                v.push(sh * (1.0 - e));
                v.push(sh * (1.0 + e));
            }
            v.extend([sp, -sp * (1.0 - 1e-9), 1.5 * sp, -0.5 * sp]);
            // at most |s| ≈ smax (the reference integrates through every sample)
            let pr = periods.min(smax / sp).max(1.0);
            for _ in 0..nrand {
                v.push(rng.uniform(-pr, pr) * sp);
            }
        }
        _ => {
            v.extend([0.5, -0.5, 2.0, -3.0, 6.0]);
            for _ in 0..nrand {
                v.push(rng.uniform(-8.0, 8.0));
            }
        }
    }
    v
}

fn run<T: Real + elastica::GlamReal>(set: &str, cases: &[FCase], nrand: usize) -> Errs {
    run_s::<T>(set, cases, nrand, 3.0, 60.0)
}

fn run_s<T: Real + elastica::GlamReal>(
    set: &str,
    cases: &[FCase],
    nrand: usize,
    periods: f64,
    smax: f64,
) -> Errs {
    let mut e = Errs::default();
    let epsf = T::EPS.to_f64();
    let mut rng = Rng::new(0x5eed_f4a3);
    let mut seen: Vec<[f64; 5]> = Vec::new();
    for c in cases {
        let (l, t, a) = (rt::<T>(c.l), rt::<T>(c.t), rt::<T>(c.a));
        let (k, phi) = (rt::<T>(c.k), rt::<T>(c.phi));
        if seen.contains(&[l, t, a, k, phi]) {
            continue;
        }
        seen.push([l, t, a, k, phi]);
        let Ok(rr) = RefRod::new(l, t, a) else {
            e.skipped += 1;
            continue;
        };
        let Ok(kr) = Rod::<T>::new(T::c(l), T::c(t), T::c(a)) else {
            e.skipped += 1;
            continue;
        };
        let kf = kr
            .with_frame(T::c(k), T::c(phi))
            .expect("valid frame inputs");
        e.rods += 1;
        let fref = FrameRef::new(&rr, k, phi);
        let ss: Vec<f64> = samples(&rr, &mut rng, nrand, periods, smax)
            .into_iter()
            .map(rt::<T>)
            .collect();
        let (states, _steps) = fref.states_at(&ss);
        let closed = rr.eval_many(
            &ss.iter()
                .map(|&s| Float::with_val(RP, s))
                .collect::<Vec<_>>(),
        );
        let lam = Float::with_val(RP, l);
        let tpf = Float::with_val(RP, t);
        let h_ref = {
            let x = Float::with_val(RP, a)
                + Float::with_val(RP, &lam * &lam)
                + Float::with_val(RP, Float::with_val(RP, k) - 1u32)
                    * Float::with_val(RP, &tpf * &tpf);
            x / 2u32
        };
        let k0 = fref.kappa(&fref.s0).to_f64();
        let bval = {
            // B = 2λ − (a + λ² − tP²) tP
            let q = Float::with_val(RP, a) + Float::with_val(RP, &lam * &lam)
                - Float::with_val(RP, &tpf * &tpf);
            (Float::with_val(RP, 2 * &lam) - q * &tpf).to_f64()
        };
        for ((s, st), cp) in ss.iter().zip(states.iter()).zip(closed.iter()) {
            let scale = 1f64.max(s.abs());
            // ODE self-check against the closed form (absolute)
            for i in 0..3 {
                let d = Float::with_val(RP, &st.r[i] - &cp.r[i]).abs().to_f64();
                let dt = Float::with_val(RP, &st.t[i] - &cp.t[i]).abs().to_f64();
                e.ode_self = e.ode_self.max(d).max(dt);
            }
            let ks = kf.sample(T::c(*s), FrameWant::ALL).expect("finite s");
            let o = ks.orientation;
            let rows = st.rows();
            let mut fe = 0.0f64;
            for mu in 0..3 {
                for i in 0..3 {
                    let d = Float::with_val(RP, &rows[mu][i] - o.d[mu][i].to_f64())
                        .abs()
                        .to_f64();
                    fe = fe.max(d);
                }
            }
            let fe = fe / (epsf * scale);
            if fe > e.worst_e {
                e.worst_e = fe;
                e.worst = format!(
                    "({l:e},{t:e},{a:e}) K0/K3={k} phi0={phi:.3} s={s:e} [{:?}] err={fe:.2}",
                    rr.kind
                );
            }
            e.frame.push(fe);
            let mut d3e = 0.0f64;
            for i in 0..3 {
                let d = Float::with_val(RP, &cp.t[i] - o.d[2][i].to_f64())
                    .abs()
                    .to_f64();
                d3e = d3e.max(d);
            }
            e.d3.push(d3e / (epsf * scale));
            // Euler angles (mod 2π, ψ and φE weighted by sin θ)
            let (rpsi, rth, rphi) = fref.euler(st);
            let the = (rth.to_f64() - o.theta.to_f64()).abs();
            let sth = rth.to_f64().sin();
            let mut eu = the;
            if let (Some(rp), Some(kp)) = (&rpsi, o.psi) {
                eu = eu.max(angle_diff(rp, &Float::with_val(RP, kp.to_f64())) * sth);
            }
            if let (Some(rp), Some(kp)) = (&rphi, o.phi_e) {
                eu = eu.max(angle_diff(rp, &Float::with_val(RP, kp.to_f64())) * sth);
            }
            e.euler.push(eu / (epsf * scale));
            // κ, ζ, t_G, Ω, H
            let kref = fref.kappa(st).to_f64();
            let ld = ks.loading.expect("asked");
            e.kappa
                .push((ld.kappa.to_f64() - kref).abs() / (epsf * scale * k0.max(1.0)));
            if let (Some(rz), Some(kz)) = (fref.zeta(st), ks.zeta) {
                let w = if k0 > 0.0 { (kref / k0).min(1.0) } else { 0.0 };
                e.zeta
                    .push(angle_diff(&rz, &Float::with_val(RP, kz.to_f64())) * w / (epsf * scale));
            }
            if let (Some((rn, rb)), Some(kf_)) = (fref.frenet(st), ks.frenet) {
                let w = if k0 > 0.0 { (kref / k0).min(1.0) } else { 0.0 };
                let mut d = 0.0f64;
                for i in 0..3 {
                    d = d.max(
                        Float::with_val(RP, &rn[i] - kf_[0][i].to_f64())
                            .abs()
                            .to_f64(),
                    );
                    d = d.max(
                        Float::with_val(RP, &rb[i] - kf_[1][i].to_f64())
                            .abs()
                            .to_f64(),
                    );
                }
                e.frenet.push(d * w / (epsf * scale));
            }
            if let (Some(rt_), Some(kt)) = (fref.torsion(st), ld.t_g) {
                let w = kref * kref;
                let den = k0 * k0 * t.abs().max(1.0) + bval.abs();
                e.tg.push((rt_.to_f64() - kt.to_f64()).abs() * w / (epsf * scale * den));
            }
            let om = fref.darboux(st);
            // identity (ERRATA B20): Ω = M + (K0/K3 − 1) tP t equals r' × r'' + (K0/K3) tP r'
            // along the integrated trajectory (M = r' × r'' + tP r', eq. 2.22)
            {
                let r2 = fref.r2(st);
                let tr = host_tests::mp_frame::cross(&st.t, &r2);
                let kt = Float::with_val(RP, k) * &tpf;
                for i in 0..3 {
                    let alt = Float::with_val(RP, &tr[i] + Float::with_val(RP, &kt * &st.t[i]));
                    let d = Float::with_val(RP, &om[i] - &alt).abs().to_f64();
                    e.identity = e.identity.max(d);
                }
            }
            let mut de = 0.0f64;
            for i in 0..3 {
                de = de.max(
                    Float::with_val(RP, &om[i] - ld.darboux[i].to_f64())
                        .abs()
                        .to_f64(),
                );
            }
            let msz = 1f64
                .max(rr.u3().to_f64().sqrt())
                .max(l.abs())
                .max(t.abs() * k);
            e.darboux.push(de / (epsf * scale * msz));
            let he = Float::with_val(RP, &h_ref - ld.energy.to_f64())
                .abs()
                .to_f64();
            e.energy.push(he / (epsf * scale * msz * msz));
        }
    }
    let p = prec_name::<T>();
    let st = report("frame", p, set, "eps*max(1,|s|)", &e.frame);
    report("d3_vs_tangent", p, set, "eps*max(1,|s|)", &e.d3);
    report(
        "euler",
        p,
        set,
        "eps*max(1,|s|) (psi,phiE weighted by sin theta)",
        &e.euler,
    );
    report(
        "zeta",
        p,
        set,
        "eps*max(1,|s|) (weighted by kappa/kappa0)",
        &e.zeta,
    );
    report(
        "frenet",
        p,
        set,
        "eps*max(1,|s|) (weighted by kappa/kappa0)",
        &e.frenet,
    );
    report("kappa", p, set, "eps*max(1,|s|,kappa0)", &e.kappa);
    report("t_g", p, set, "eps*max(1,|s|) (weighted by kappa^2)", &e.tg);
    report("darboux", p, set, "eps*max(1,|s|)*|M|", &e.darboux);
    report("energy", p, set, "eps*max(1,|s|)*|M|^2", &e.energy);
    println!(
        "{p} {set}: rods={} skipped={} ode-vs-closed max abs {:.2e}; Darboux identity \
         residual {:.2e}; worst frame {}",
        e.rods, e.skipped, e.ode_self, e.identity, e.worst
    );
    assert!(e.rods > 0, "{set}: no rods");
    assert!(
        e.ode_self < 1e-30,
        "{set}: reference ODE disagrees with the closed form"
    );
    let _ = st;
    e
}

fn check(set: &str, e: &Errs, budget: f64) {
    let mx = |v: &Vec<f64>| v.iter().copied().fold(0.0, f64::max);
    let m = mx(&e.frame);
    let d = mx(&e.d3);
    assert!(
        m <= budget && d <= budget,
        "{set}: frame max {m:.2} / d3 max {d:.2} over budget {budget}: {}",
        e.worst
    );
    // The secondary quantities under the same budget, each in the unit printed on its
    // ACCURACY line (angles weighted by their conditioning: sin θ for ψ and φE, κ/κ(0) for
    // ζ and the Frenet frame, κ² for t_G).
    for (name, v) in [
        ("euler", &e.euler),
        ("zeta", &e.zeta),
        ("frenet", &e.frenet),
        ("kappa", &e.kappa),
        ("t_g", &e.tg),
        ("darboux", &e.darboux),
        ("energy", &e.energy),
    ] {
        let x = mx(v);
        assert!(x <= budget, "{set}: {name} max {x:.2} over budget {budget}");
    }
}

fn generic_cases(seed: u64, n: usize) -> Vec<FCase> {
    let mut rng = Rng::new(seed);
    let mut v = Vec::new();
    while v.len() < n {
        let (l, t, a) = random_params(&mut rng, 2.5, (0.05, 4.0));
        let k = rng.uniform(0.5, 2.0);
        let phi = rng.uniform(0.0, 6.0);
        v.push(fc(l, t, a, k, phi));
    }
    v
}

#[test]
fn frame_generic_f64() {
    let e = run::<f64>("generic", &generic_cases(11, 10), 6);
    check("generic f64", &e, BUDGET);
}

#[test]
fn frame_generic_f32() {
    let e = run::<f32>("generic", &generic_cases(12, 8), 6);
    check("generic f32", &e, BUDGET);
}

/// K0/K3 at the ends of [0.5, 2] and φE(0) ≠ 0 on a few generic rods.
#[test]
fn frame_stiffness_ends() {
    let mut v = Vec::new();
    for c in generic_cases(21, 4) {
        for k in [0.5, 2.0] {
            v.push(fc(c.l, c.t, c.a, k, c.phi));
        }
    }
    let e = run::<f64>("K0/K3 in {0.5,2}", &v, 4);
    check("K0/K3 ends f64", &e, BUDGET);
    let e = run::<f32>("K0/K3 in {0.5,2}", &v, 4);
    check("K0/K3 ends f32", &e, BUDGET);
}

fn kphi(i: usize) -> (f64, f64) {
    let ks = [0.5, 0.75, 1.0, 1.3, 2.0];
    (ks[i % ks.len()], 0.4 * (i % 7) as f64)
}

/// The cases at the points (λ, tP, a) of `base` where `exact`, else at (λ, tP ± ε, a) for every ε
/// of [`eps_list`]; (k, φ) from [`kphi`] in turn.
fn exact_or_tp_perturbed(base: impl Iterator<Item = (f64, f64, f64)>, exact: bool) -> Vec<FCase> {
    let mut v = Vec::new();
    let mut i = 0;
    let mut push = |l, t, a| {
        let (k, p) = kphi(i);
        i += 1;
        v.push(fc(l, t, a, k, p));
    };
    for (l, t, a) in base {
        if exact {
            push(l, t, a);
            continue;
        }
        for e in eps_list() {
            for sg in [1.0, -1.0] {
                push(l, t + sg * e, a);
            }
        }
    }
    v
}

/// u3 = a + 2 (λ = −tP, θ reaches π at s = k s_per): exactly and at tP = −λ ± ε.
fn theta_pi_cases(exact: bool) -> Vec<FCase> {
    let la: &[(f64, f64)] = if exact {
        &[(0.5, 0.75), (-1.25, 1.5), (0.75, 0.25), (2.5, 2.0)]
    } else {
        &[(0.5, 0.75), (-1.25, 1.5)]
    };
    let base = la
        .iter()
        .map(|&(l, da)| (l, -l, a_min(l, -l).to_f64() + da));
    exact_or_tp_perturbed(base, exact)
}

/// u2 = a − 2 (λ = tP with a − 2 the middle root, θ reaches 0 at s = s_per/2 + k s_per).
fn theta_zero_cases(exact: bool) -> Vec<FCase> {
    let la: &[(f64, f64)] = if exact {
        &[(0.5, 2.5), (-1.25, 3.0), (1.0, 2.25), (0.75, 4.0)]
    } else {
        &[(0.5, 2.5), (-1.25, 3.0)]
    };
    exact_or_tp_perturbed(la.iter().map(|&(l, a)| (l, l, a)), exact)
}

/// The inflexion family B = 0, u2 = tP² − λ² (κ reaches 0, ERRATA B13): a = 2λ/tP − λ² + tP²
/// for dyadic (λ, tP), the 2D members λ = tP = 0, a < 2; and a ± ε, tP ± ε around them.
fn kappa_zero_cases(exact: bool) -> Vec<FCase> {
    let mut v = Vec::new();
    let mut i = 0;
    let mut base: Vec<(f64, f64, f64)> = Vec::new();
    for &(l, t) in &[(0.25, 0.5), (0.5, 1.0), (0.125, 0.5), (-0.25, -0.5)] {
        base.push((l, t, 2.0 * l / t - l * l + t * t));
    }
    for &a in &[-1.0, 0.5, 1.5] {
        base.push((0.0, 0.0, a));
    }
    for &(l, t, a) in &base {
        if exact {
            let (k, p) = kphi(i);
            i += 1;
            v.push(fc(l, t, a, k, p));
            continue;
        }
        if l == 0.0 || l == 0.125 || l == -0.25 {
            continue;
        }
        for e in eps_list() {
            for sg in [1.0, -1.0] {
                let (k, p) = kphi(i);
                i += 1;
                v.push(fc(l, t, a + sg * e, k, p));
                v.push(fc(l, t + sg * e, a, k, p));
            }
        }
    }
    v
}

fn both(set: &str, cases: &[FCase], nrand: usize) {
    let e = run::<f64>(set, cases, nrand);
    check(&format!("{set} f64"), &e, BUDGET);
    let e = run::<f32>(set, cases, nrand);
    check(&format!("{set} f32"), &e, BUDGET);
}

/// One `#[test]` per frame set: `$name` checks `$cases` in both precisions ([`both`]).
macro_rules! frame_set_tests {
    ($($name:ident: $label:literal, $cases:expr, $nrand:literal;)*) => {$(
        #[test]
        fn $name() {
            both($label, &$cases, $nrand);
        }
    )*};
}

frame_set_tests! {
    frame_theta_pi_exact: "u3=a+2 exact", theta_pi_cases(true), 6;
    frame_theta_pi_near: "u3=a+2 eps", theta_pi_cases(false), 2;
    frame_theta_zero_exact: "u2=a-2 exact", theta_zero_cases(true), 6;
    frame_theta_zero_near: "u2=a-2 eps", theta_zero_cases(false), 2;
    frame_kappa_zero_exact: "inflexion exact", kappa_zero_cases(true), 6;
    frame_kappa_zero_near: "inflexion eps", kappa_zero_cases(false), 1;
}

/// The trajectory issue's singular sets, for the frame: n = 1 (axis crossing), m = 1
/// (homoclinic), u3 = 0 (straight rods), u2 = u3 (helices), 2D elastica and circles; exactly
/// and at distances ε from each.
fn trajectory_sets() -> Vec<(&'static str, Vec<FCase>)> {
    let mut n1 = Vec::new();
    let mut m1 = Vec::new();
    let mut u3 = Vec::new();
    let mut hel = Vec::new();
    let mut i = 0;
    let mut kp = || {
        i += 1;
        kphi(i)
    };
    for &(l, a) in &[(0.75, -1.25), (1.0, 1.0)] {
        let t0 = a * l / 2.0;
        let (k, p) = kp();
        n1.push(fc(l, t0, a, k, p));
        for e in eps_list() {
            let (k, p) = kp();
            n1.push(fc(l, t0 + e, a, k, p));
            n1.push(fc(l, t0 - e, a, k, p));
        }
    }
    for &l in &[0.5, 0.0] {
        let (k, p) = kp();
        m1.push(fc(l, l, 2.0, k, p));
        for e in eps_list() {
            let (k, p) = kp();
            m1.push(fc(l, l, 2.0 + e, k, p));
            m1.push(fc(l, l, 2.0 - e, k, p));
            m1.push(fc(l, l + e, 2.0, k, p));
        }
    }
    for &(l, t, a) in &[(0.75, -0.75, -2.0), (3.0, 3.0, 2.0)] {
        let (k, p) = kp();
        u3.push(fc(l, t, a, k, p));
        for e in eps_list() {
            let (k, p) = kp();
            u3.push(fc(l, t, a + e, k, p));
            u3.push(fc(l, t + e, a, k, p));
        }
    }
    // exact helices from the z-parametrisation (dyadic), and a = a_Min + ε(1 + |a|)
    for &(z1, s1, s2) in &[(-0.5, 1.0, 1.0), (0.25, 1.0, -1.0), (0.5, -1.0, 1.0)] {
        let (p, q) = (1.5f64, 2.5f64);
        let z3 = 1.0 + p * p / 2.0;
        let lp = s1 * q * (1.0 + z1);
        let lm = s2 * p * (1.0 - z1);
        let (l, t) = ((lp + lm) / 2.0, (lp - lm) / 2.0);
        let a = 2.0 * (2.0 * z1 + z3) - l * l;
        let (k, ph) = kp();
        hel.push(fc(l, t, a, k, ph));
    }
    for &(l, t) in &[(0.3, 0.7), (-1.1, 0.45)] {
        let am = a_min(l, t).to_f64();
        for e in eps_list() {
            let (k, p) = kp();
            hel.push(fc(l, t, am + e * (1.0 + am.abs()), k, p));
        }
    }
    let mut planar = Vec::new();
    for &a in &[-1.5, 0.5, 1.9375, 2.0625, 3.0, 10.0] {
        let (k, p) = kp();
        planar.push(fc(0.0, 0.0, a, k, p));
    }
    for &(l, t, a) in &[(1.0, 1.0, 1.0), (0.5, 2.0, 4.0), (2.0, 0.5, 0.25)] {
        let (k, p) = kp();
        planar.push(fc(l, t, a, k, p));
    }
    vec![
        ("n=1", n1),
        ("m=1", m1),
        ("u3=0", u3),
        ("u2=u3", hel),
        ("2D+circles", planar),
    ]
}

fn trajectory_set(i: usize) {
    let sets = trajectory_sets();
    let (set, cases) = &sets[i];
    both(set, cases, 1);
}

#[test]
fn frame_axis_crossing() {
    trajectory_set(0);
}

#[test]
fn frame_homoclinic() {
    trajectory_set(1);
}

#[test]
fn frame_straight() {
    trajectory_set(2);
}

#[test]
fn frame_helix() {
    trajectory_set(3);
}

#[test]
fn frame_planar_circles() {
    trajectory_set(4);
}

#[test]
#[ignore]
fn debug_case() {
    let args: Vec<f64> = std::env::var("FRAME_CASE")
        .unwrap()
        .split(',')
        .map(|x| x.parse().unwrap())
        .collect();
    let (l, t, a, k, phi) = (args[0], args[1], args[2], args[3], args[4]);
    let rr = RefRod::new(l, t, a).unwrap();
    let kr = Rod::<f64>::new(l, t, a).unwrap();
    let kf = kr.with_frame(k, phi).unwrap();
    println!("{:?}\n{:?}\n{:?}", kr.constants(), kf.constants(), kf);
    let fref = FrameRef::new(&rr, k, phi);
    let ss: Vec<f64> = args[5..].to_vec();
    let (states, _) = fref.states_at(&ss);
    for (s, st) in ss.iter().zip(states.iter()) {
        let o = kf.orientation(*s).unwrap();
        let (rp, rth, rph) = fref.euler(st);
        println!(
            "s={s} kernel psi={:?} th={:?} phi={:?} | ref psi={:?} th={} phi={:?}",
            o.psi,
            o.theta,
            o.phi_e,
            rp.map(|x| x.to_f64()),
            rth.to_f64(),
            rph.map(|x| x.to_f64())
        );
        for mu in 0..3 {
            let r = st.rows()[mu];
            println!(
                "  d{} k={:?} ref=[{:.17e}, {:.17e}, {:.17e}]",
                mu + 1,
                o.d[mu],
                r[0].to_f64(),
                r[1].to_f64(),
                r[2].to_f64()
            );
        }
    }
}

/// Up to ±20 periods (|s| ≤ 250): the error scale max(1, |s|) of the budget.
#[test]
fn frame_many_periods() {
    let v = vec![
        fc(0.3, 0.7, 2.5, 1.3, 0.5),
        fc(-1.1, 0.45, 1.75, 0.7, 2.0),
        fc(0.25, 0.5, 1.1875 + 1e-9, 2.0, 1.0),
        fc(0.5, -0.5 + 1e-7, 1.0, 0.5, 0.25),
    ];
    let e = run_s::<f64>("20 periods", &v, 12, 20.0, 250.0);
    check("20 periods f64", &e, BUDGET);
    let e = run_s::<f32>("20 periods", &v, 12, 20.0, 250.0);
    check("20 periods f32", &e, BUDGET);
}

/// Kernel self-consistency (f64): ½ Σ d_μ × d_μ' from central differences of the kernel's
/// own frame equals its `Loading::darboux` (to the O(h²) + O(eps/h) of the differences), and
/// the pointwise H equals the constant of eq. 2.19.
#[test]
fn darboux_from_frame_derivative() {
    let mut cases = generic_cases(31, 6);
    cases.extend(theta_pi_cases(true));
    cases.extend(theta_zero_cases(true));
    cases.extend(kappa_zero_cases(true));
    let h = 1e-5;
    let mut worst = 0.0f64;
    let mut worst_h = 0.0f64;
    for c in &cases {
        let Ok(rod) = Rod::<f64>::new(c.l, c.t, c.a) else {
            continue;
        };
        let fr = rod.with_frame(c.k, c.phi).unwrap();
        for &s in &[0.37, 1.3, -2.9, 5.1] {
            let dp = fr.orientation(s + h).unwrap().d;
            let dm = fr.orientation(s - h).unwrap().d;
            let d0 = fr.orientation(s).unwrap().d;
            let mut om = [0.0f64; 3];
            for mu in 0..3 {
                let der: Vec<f64> = (0..3)
                    .map(|i| (dp[mu][i] - dm[mu][i]) / (2.0 * h))
                    .collect();
                let a = d0[mu];
                om[0] += 0.5 * (a[1] * der[2] - a[2] * der[1]);
                om[1] += 0.5 * (a[2] * der[0] - a[0] * der[2]);
                om[2] += 0.5 * (a[0] * der[1] - a[1] * der[0]);
            }
            // glam forms: the matrix has columns d1 d2 d3, the quaternion is the same rotation
            let m = fr.frame_mat3(s).unwrap();
            let q = fr.frame_quat(s).unwrap();
            assert!((m.determinant() - 1.0).abs() < 1e-14);
            let qz = q * glam::DVec3::Z;
            let qx = q * glam::DVec3::X;
            for i in 0..3 {
                assert!((qz[i] - d0[2][i]).abs() < 1e-14 && (qx[i] - d0[0][i]).abs() < 1e-14);
                assert!((m.col(1)[i] - d0[1][i]).abs() == 0.0);
            }
            let mut batch = [fr.orientation(0.0).unwrap(); 2];
            fr.orientations_into(&[s, s + h], &mut batch).unwrap();
            assert_eq!(batch[0].d, d0);
            assert_eq!(batch[1].d, dp);
            let ld = fr.loading(s).unwrap();
            let sz = ld.darboux.iter().fold(1.0f64, |m, x| m.max(x.abs()));
            for i in 0..3 {
                worst = worst.max((om[i] - ld.darboux[i]).abs() / sz);
            }
            worst_h = worst_h.max((ld.energy - fr.hamiltonian()).abs() / sz / sz);
        }
    }
    println!(
        "Darboux from kernel frame derivative: max rel diff {worst:.2e}; H drift {worst_h:.2e}"
    );
    assert!(
        worst < 1e-8,
        "Darboux vector vs frame derivative: {worst:.2e}"
    );
    assert!(worst_h < 1e-13, "H not constant: {worst_h:.2e}");
}

/// Rough cost per point (not a benchmark; criterion benches belong in benches/):
/// `cargo test -p host-tests --test rod_frame timing -- --ignored --nocapture`.
#[test]
#[ignore]
fn timing() {
    use std::hint::black_box;
    use std::time::Instant;
    fn go<T: Real + elastica::GlamReal>(name: &str) {
        let rod = Rod::<T>::new(T::c(0.3), T::c(0.7), T::c(2.5)).unwrap();
        let fr = rod.with_frame(T::c(1.3), T::c(0.5)).unwrap();
        let n = 200_000;
        let ss: Vec<T> = (0..n).map(|i| T::c(i as f64 * 1e-3 - 50.0)).collect();
        let t0 = Instant::now();
        let mut acc = T::ZERO;
        for &s in &ss {
            acc = acc + rod.position(black_box(s)).unwrap()[0];
        }
        let tp = t0.elapsed().as_nanos() as f64 / n as f64;
        let t0 = Instant::now();
        for &s in &ss {
            acc = acc + fr.orientation(black_box(s)).unwrap().d[0][0];
        }
        let to = t0.elapsed().as_nanos() as f64 / n as f64;
        let t0 = Instant::now();
        for &s in &ss {
            let p = fr.sample(black_box(s), FrameWant::ALL).unwrap();
            acc = acc + p.position[0] + p.orientation.d[1][1];
        }
        let ta = t0.elapsed().as_nanos() as f64 / n as f64;
        let t0 = Instant::now();
        for &s in &ss {
            let (a, b) = black_box(s).sin_cos();
            acc = acc + a + b;
        }
        let tsc = t0.elapsed().as_nanos() as f64 / n as f64;
        black_box(acc);
        println!(
            "{name}: position {tp:.1} ns, orientation {to:.1} ns, full sample (pos+frame+zeta+Frenet+loads) {ta:.1} ns, sin_cos {tsc:.1} ns"
        );
    }
    go::<f64>("f64");
    go::<f32>("f32");
}
