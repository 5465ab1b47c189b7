//! Issue 6: geometry and classification — core helix (ρH, c_φ, c_z, p_H), tube radius ρG,
//! Table II classes on exact inputs, helix radius/pitch and its inverse, chirality S_G sign
//! rule (checked against an independent winding count), closed shapes (c_z = 0 against the MPFR
//! quadrature reference), the line u2 = 0 ∩ c_φ = 0, the Fig. 9 asymptote, round trips.
//!
//! Run: `cargo test -p host-tests --test rod_geometry -- --nocapture --test-threads 2`
//! (prints `ACCURACY|…` lines).

use elastica::{Class, Rod};
use elastica_real::Real;
use host_tests::mp_rod::{RefRod, RodKind};
use host_tests::rng::Rng;
use host_tests::stats::report;
use host_tests::ulp::{eps_error, ulp_error};
use rug::Float;

/// The f64 and the f32 test `$f64`, `$f32` of `$run::<T>(precision name)`.
macro_rules! in_both_precisions {
    ($f64:ident, $f32:ident, $run:ident) => {
        #[test]
        fn $f64() {
            $run::<f64>("f64");
        }
        #[test]
        fn $f32() {
            $run::<f32>("f32");
        }
    };
}

const P: u32 = host_tests::PREC;

fn fl(x: f64) -> Float {
    Float::with_val(P, x)
}

/// MPFR reference constants of the core helix from the quadrature reference rod.
struct RefHelix {
    rho_h: Float,
    rho_g: Float,
    c_phi: Float,
    c_z: Float,
}

fn ref_helix(r: &RefRod) -> RefHelix {
    let [u1, u2, u3] = &r.roots.u;
    let s3 = Float::with_val(P, u3.sqrt_ref());
    let s2 = Float::with_val(P, u2.sqrt_ref());
    let sum = Float::with_val(P, &s3 + &s2);
    let rho_h = Float::with_val(P, &sum / 2u32);
    let rho_g = if sum.is_zero() {
        fl(0.0)
    } else {
        Float::with_val(P, &r.roots.d32 / Float::with_val(P, &sum * 2u32))
    };
    let half_l = Float::with_val(P, &r.lambda / 2u32);
    let (c_phi, c_z) = match r.kind {
        RodKind::Straight => (fl(0.0), Float::with_val(P, &r.a / 2u32)),
        RodKind::Homoclinic => (
            half_l,
            Float::with_val(P, Float::with_val(P, &r.a - u1) / 2u32),
        ),
        _ => {
            let sp = r.s_per.clone().unwrap();
            let extra = if r.kind == RodKind::AxisCrossing {
                // the signed-radius reference has φ = λs/2; the paper's φ_cor adds +π per period
                Float::with_val(P, host_tests::mp_rod::pi(P))
            } else {
                Float::with_val(P, &r.phi_per_q)
            };
            let cphi = Float::with_val(P, &half_l + Float::with_val(P, extra / &sp));
            let cz = Float::with_val(P, &r.z_per / &sp);
            (cphi, cz)
        }
    };
    RefHelix {
        rho_h,
        rho_g,
        c_phi,
        c_z,
    }
}

#[derive(Default)]
struct Errs {
    rho_h: Vec<f64>,
    rho_g: Vec<f64>,
    c_phi: Vec<f64>,
    c_z: Vec<f64>,
    p_h: Vec<f64>,
}

/// Kernel constants in precision T at binary (λ, tP, a) (exact in T) vs the MPFR reference.
fn measure<T: Real>(pts: &[(f64, f64, f64)], e: &mut Errs) {
    for &(l, t, a) in pts {
        let (lt, tt, at) = (T::c(l), T::c(t), T::c(a));
        let Ok(rod) = Rod::new(lt, tt, at) else {
            continue;
        };
        let Ok(rr) = RefRod::new(lt.to_f64(), tt.to_f64(), at.to_f64()) else {
            continue;
        };
        let h = rod.core_helix();
        let rh = ref_helix(&rr);
        e.rho_h.push(ulp_error(h.rho_h, &rh.rho_h));
        e.rho_g.push(ulp_error(h.rho_g, &rh.rho_g));
        let c = rod.constants();
        // absolute, in eps of the size of each constant's terms
        let sphi = 1f64.max((l / 2.0).abs()).max(rh.c_phi.to_f64().abs()).max(
            ((2.0 * t - l * a) / c.u3.to_f64().max(1e-300))
                .abs()
                .min(1.0),
        );
        e.c_phi.push(eps_error(h.c_phi, &rh.c_phi, sphi));
        let sz = 1f64.max((c.a - c.u1).to_f64().abs()).max(c.d31.to_f64());
        e.c_z.push(eps_error(h.c_z, &rh.c_z, sz));
        if rh.c_phi.to_f64().abs() > 0.05 {
            let tau = Float::with_val(P, host_tests::mp_rod::pi(P) * 2u32);
            let ph = Float::with_val(P, tau * &rh.c_z / &rh.c_phi);
            // relative, in eps, scaled by the conditioning max(1, |c_z|/|c_φ| terms)
            let cond = (sz / rh.c_z.to_f64().abs().max(1e-300)).clamp(1.0, 1e6)
                + sphi / rh.c_phi.to_f64().abs();
            let pk = h.p_h.unwrap();
            e.p_h.push(eps_error(pk, &ph, ph.to_f64().abs() * cond));
        }
    }
}

fn generic_pts(seed: u64, n: usize) -> Vec<(f64, f64, f64)> {
    let mut rng = Rng::new(seed);
    (0..n)
        .map(|_| {
            let l = rng.uniform(-2.5, 2.5);
            let t = rng.uniform(-2.5, 2.5);
            let am = elastica::a_min(l, t).unwrap();
            (l, t, am + rng.uniform(0.02, 4.0))
        })
        .collect()
}

/// Frontier neighbourhoods: n = 1 (tP = aλ/2 ± ε, dyadic λ, a), m → 1 (a = 2 + ε, tP = λ),
/// helices a → a_Min (a = a_Min + ε).
fn frontier_pts() -> Vec<(f64, f64, f64)> {
    let mut v = Vec::new();
    let eps = host_tests::rng::log_space(1e-2, 1e-14, 7);
    for &(l, a) in &[(0.75, -1.25), (1.0, 1.0), (0.375, 1.875)] {
        let t0 = a * l / 2.0;
        v.push((l, t0, a));
        for &e in &eps {
            v.push((l, t0 + e, a));
            v.push((l, t0 - e, a));
        }
    }
    for &l in &[0.5, -1.25] {
        for &e in &eps {
            v.push((l, l, 2.0 + e));
        }
    }
    for &(l, t) in &[(0.3, 0.9), (-1.1, 0.4)] {
        let am = elastica::a_min(l, t).unwrap();
        for &e in &eps {
            v.push((l, t, am + e));
        }
    }
    v
}

fn run_constants<T: Real>(name: &str, set: &str, pts: &[(f64, f64, f64)]) -> Errs {
    let mut e = Errs::default();
    measure::<T>(pts, &mut e);
    let rh = report("rho_h", name, set, "ulp", &e.rho_h);
    let rg = report("rho_g", name, set, "ulp", &e.rho_g);
    let cp = report(
        "c_phi",
        name,
        set,
        "eps*max(1,|lambda|/2,|c_phi|)",
        &e.c_phi,
    );
    let cz = report("c_z", name, set, "eps*max(1,|a-u1|,u3-u1)", &e.c_z);
    let ph = report("p_h", name, set, "eps*|p_h|*cond", &e.p_h);
    assert!(rh.n > pts.len() / 2);
    // budgets (measured max ≈ 1.2 / 3.1 / 2.0 / 0.9 / 0.5): radii in ulps, rates in eps of
    // their terms
    assert!(rh.max <= 2.0, "rho_h {rh}");
    assert!(rg.max <= 4.0, "rho_g {rg}");
    assert!(cp.max <= 4.0, "c_phi {cp}");
    assert!(cz.max <= 2.0, "c_z {cz}");
    assert!(ph.n == 0 || ph.max <= 2.0, "p_h {ph}");
    e
}

#[test]
fn constants_generic_f64() {
    run_constants::<f64>("f64", "generic", &generic_pts(61, 40));
}
#[test]
fn constants_generic_f32() {
    run_constants::<f32>("f32", "generic", &generic_pts(62, 40));
}
#[test]
fn constants_frontier_f64() {
    run_constants::<f64>("f64", "frontier", &frontier_pts());
}
#[test]
fn constants_frontier_f32() {
    run_constants::<f32>("f32", "frontier", &frontier_pts());
}

// ---------------------------------------------------------------- Table II on exact inputs

fn table2<T: Real>() {
    let c = T::c;
    let cls = |l: f64, t: f64, a: f64| Rod::new(c(l), c(t), c(a)).unwrap().class();
    // straight: tP = aλ/2, a = ±2 (at a = 2 with λ² < 4 the double root 0 is u1 = u2 and
    // the rod is the homoclinic, ERRATA C5; the straight rod a = 2 needs λ² ≥ 4)
    for &l in &[0.0, 0.5, -1.25, 3.0] {
        assert_eq!(cls(l, -l, -2.0), Class::Straight, "λ={l}");
    }
    for &l in &[2.0, -2.5, 3.0] {
        assert_eq!(cls(l, l, 2.0), Class::Straight, "λ={l}");
    }
    // circles λ = ±1/√a, tP = 1/λ: exact for a = 1/4, 1, 4 (λ = ±2, ±1, ±1/2)
    for &(l, a) in &[
        (2.0, 0.25),
        (1.0, 1.0),
        (0.5, 4.0),
        (-1.0, 1.0),
        (-0.5, 4.0),
    ] {
        let rod = Rod::new(c(l), c(1.0 / l), c(a)).unwrap();
        assert_eq!(rod.class(), Class::Circle, "λ={l}");
        let h = rod.core_helix();
        assert_eq!(h.rho_h, c(a).sqrt()); // radius ρ0 = √a
        assert_eq!(h.c_z, T::ZERO); // z ≡ 0
        assert_eq!(rod.constants().u2, c(a));
    }
    // 2D elastica with m from Table II
    for &a in &[-1.5, -1.0, 0.0, 0.5, 1.0, 1.75] {
        let rod = Rod::new(T::ZERO, T::ZERO, c(a)).unwrap();
        assert_eq!(rod.class(), Class::PlanarInflexional, "a={a}");
        let k = rod.constants();
        assert_eq!((k.u1, k.u2, k.u3), (c(a - 2.0), T::ZERO, c(a + 2.0)));
        assert_eq!(k.m, c((2.0 + a) / 4.0));
    }
    for &a in &[2.5, 3.0, 6.0, 14.0] {
        let rod = Rod::new(T::ZERO, T::ZERO, c(a)).unwrap();
        assert_eq!(rod.class(), Class::PlanarNoninflexional, "a={a}");
        let k = rod.constants();
        assert_eq!((k.u1, k.u2, k.u3), (T::ZERO, c(a - 2.0), c(a + 2.0)));
        assert_eq!(k.m, c(4.0 / (2.0 + a)));
    }
    // homoclinics λ² < 4, tP = λ, a = 2: u1 = u2 = 0, ρ_max = √(4 − λ²) = √u3
    for &l in &[0.0, 0.5, -1.5, 1.75] {
        let rod = Rod::new(c(l), c(l), T::TWO).unwrap();
        assert_eq!(rod.class(), Class::Homoclinic, "λ={l}");
        let k = rod.constants();
        assert_eq!((k.u1, k.u2), (T::ZERO, T::ZERO));
        assert_eq!(k.u3.sqrt(), c(4.0 - l * l).sqrt());
        let h = rod.core_helix();
        assert_eq!(h.c_phi, c(l / 2.0)); // eq. 5.6
    }
    // helices at a = a_Min (helix constructor: u2 = u3 exactly)
    for &(r, p, sg) in &[
        (0.8, 1.3, 1.0),
        (0.8, 1.3, -1.0),
        (1.5, -4.0, 1.0),
        (0.3, 0.25, -1.0),
    ] {
        let rod = Rod::from_helix(c(r), c(p), c(sg)).unwrap();
        assert_eq!(rod.class(), Class::Helix);
    }
    // generic stays generic
    assert_eq!(cls(0.3, 0.2, 1.5), Class::General);
    assert_eq!(cls(0.0, 0.0, 2.0), Class::Homoclinic);
    assert_eq!(cls(0.0, 0.0, -2.0), Class::Straight);
}

// ---------------------------------------------------------------- helix radius/pitch and inverse

#[test]
fn helix_radius_pitch_and_inverse() {
    let mut rng = Rng::new(5);
    let mut e_r = Vec::new();
    let mut e_p = Vec::new();
    let mut e_rt = Vec::new();
    let mut seen = [false; 2];
    for _ in 0..40 {
        let l = rng.uniform(-2.5, 2.5);
        let t = rng.uniform(-2.5, 2.5);
        let (a, r0, pz) = elastica::helix_of(l, t).unwrap();
        // reference: the MPFR a_Min and the double root there
        let am = host_tests::mp_rod::a_min(l, t);
        e_r.push(eps_error(a, &am, 1f64.max(a.abs())));
        let pz = pz.unwrap();
        // inverse (eq. 4.1, ERRATA B6): one of sg = ±1 gives back (λ, tP, a)
        let mut best = f64::INFINITY;
        for (i, sg) in [1.0, -1.0].into_iter().enumerate() {
            let (l2, t2, a2) = elastica::helix_params(r0, pz, sg).unwrap();
            let d = (l2 - l).abs().max((t2 - t).abs()).max((a2 - a).abs());
            if d < best {
                best = d;
                if d < 1e-6 {
                    seen[i] = true;
                }
            }
        }
        e_rt.push(best / (f64::EPSILON * 1f64.max(l.abs()).max(t.abs()).max(a.abs())));
        // pitch from the rod's own core helix (2π c_z/c_φ at the helix)
        let rod = Rod::from_helix(r0, pz, 1.0).unwrap();
        let ph = rod.core_helix().p_h.unwrap();
        e_p.push(((ph - pz) / pz).abs() / f64::EPSILON);
    }
    let s = report("helix a_min", "f64", "random (λ,tP)", "eps", &e_r);
    let rt = report(
        "helix inverse",
        "f64",
        "random (λ,tP)",
        "eps*max(1,|λ|,|tP|,|a|)",
        &e_rt,
    );
    let p = report(
        "helix pitch vs core helix",
        "f64",
        "random",
        "eps rel",
        &e_p,
    );
    assert!(s.max <= 8.0, "{s}");
    assert!(rt.max <= 32.0, "{rt}"); // measured 20
    assert!(p.max <= 16.0, "{p}");
    assert!(seen[0] && seen[1], "both sg = ±1 occur: {seen:?}");
}

/// Rods built at a = fl(a_Min), which the constructor clamps to the helix u2 = u3 (ERRATA C6),
/// are their own core helix: the positions turn at the core helix's c_φ. Random (λ, tP) over
/// many scales plus the theta fuzz target's f32 finding (λ = tP = −3.1664968e-8,
/// a = −1.9999999, 7.4e-9 below the exact a_Min): there the roots (u1, c, c), c = 6e−8, and
/// q = 2tP − λa disagree by a's rounding, and a rate taken from q turned 6 % faster than the
/// helix of those roots (|Δr| = 1.5e−5 at s = 1, 127 eps32).
fn clamped_helix_is_its_core_helix<T: Real>() -> f64 {
    let mut rng = Rng::new(23);
    let mut cases: Vec<(f64, f64)> = Vec::new();
    for _ in 0..400 {
        let sc = 10f64.powf(rng.uniform(-8.0, 2.0));
        cases.push((rng.uniform(-1.0, 1.0) * sc, rng.uniform(-1.0, 1.0) * sc));
    }
    let eps = T::EPS.to_f64();
    let (mut worst, mut clamped) = (0f64, 0usize);
    for (l, t) in cases {
        let (lt, tt) = (T::c(l), T::c(t));
        let Ok(am) = elastica::a_min(lt, tt) else {
            continue;
        };
        // a = fl(a_Min) and its neighbours within the clamp's reach (half-ulp steps)
        for k in -2..=2 {
            let a = am + T::c(k as f64 * 0.5) * T::EPS * am.abs();
            let Ok(rod) = Rod::new(lt, tt, a) else {
                continue;
            };
            if rod.kind() != elastica::Kind::Helix {
                continue;
            }
            clamped += 1;
            let h = rod.core_helix();
            let u3 = rod.constants().u3.to_f64();
            for s in [0.5, 1.0, 3.0, -7.0] {
                let p = rod.position(T::c(s)).unwrap();
                let q = h.point(T::c(s));
                let d = (0..3)
                    .map(|i| (p[i].to_f64() - q[i].to_f64()).powi(2))
                    .sum::<f64>()
                    .sqrt();
                worst = worst.max(d / (eps * 1f64.max(s.abs()).max(u3.sqrt())));
            }
        }
    }
    // the finding's own input (a = −1.9999999 in f32; below a_Min, rejected, in f64)
    if let Ok(rod) = Rod::new(
        T::c(-3.166_496_8e-8),
        T::c(-3.166_496_8e-8),
        T::c(-1.999_999_9),
    ) {
        let (p, q) = (
            rod.position(T::ONE).unwrap(),
            rod.core_helix().point(T::ONE),
        );
        let d = (0..3)
            .map(|i| (p[i].to_f64() - q[i].to_f64()).powi(2))
            .sum::<f64>()
            .sqrt();
        worst = worst.max(d / eps);
    }
    assert!(clamped > 100, "{clamped} clamped helices");
    println!(
        "clamped helix vs core helix p = {}: max {worst:.2} eps·max(1, |s|, √u3)",
        T::MANTISSA_DIGITS
    );
    worst
}

#[test]
fn clamped_helix_is_its_core_helix_f64() {
    let w = clamped_helix_is_its_core_helix::<f64>();
    assert!(w <= 32.0, "{w}");
}

#[test]
fn clamped_helix_is_its_core_helix_f32() {
    let w = clamped_helix_is_its_core_helix::<f32>();
    assert!(w <= 32.0, "{w}");
}

// ---------------------------------------------------------------- S_G sign rule (ERRATA B9)

/// S_G = sign(p_G) checked against the winding of φ_F over one period, counted independently of
/// eq. 5.13–5.14 by the adaptive continuation of the projection (`continuation` below: Newton on
/// the corrected 5.10c of ERRATA B8 from s_H(0) = 0, unwrapped angle of (−r_n, −r_b) of
/// 5.10–5.11). Random rods, including |g| > π|c_z| (where reducing g modulo 2π c_z, the other
/// reading of B9, flips the sign), plus rods at 1e-2 … 1e-5 in a from the crossing surface g = 0
/// found by bisection on `Frontiers::g`.
#[test]
fn s_g_sign_rule() {
    let mut rng = Rng::new(99);
    let mut pts = Vec::new();
    for _ in 0..1000 {
        let l = rng.uniform(-2.5, 2.5);
        let t = rng.uniform(-2.5, 2.5);
        let a = elastica::a_min(l, t).unwrap() + rng.uniform(0.02, 3.0);
        pts.push((l, t, a));
    }
    // near the crossing surface
    let mut near = 0;
    for _ in 0..300 {
        let l = rng.uniform(-2.5, 2.5);
        let t = rng.uniform(-2.5, 2.5);
        let am = elastica::a_min(l, t).unwrap();
        let g = |a: f64| Rod::new(l, t, a).ok().and_then(|r| r.frontiers().g);
        let mut prev: Option<(f64, f64)> = None;
        for j in 0..30 {
            let a = am + 0.02 + 3.0 * j as f64 / 30.0;
            let Some(gv) = g(a) else { continue };
            if let Some((pa, pg)) = prev {
                if (pg > 0.0) != (gv > 0.0) && (pg - gv).abs() < 0.5 {
                    if let Ok(r) = elastica::bisect(g, pa, a) {
                        for e in [1e-2, 1e-3, 1e-5, -1e-2, -1e-3, -1e-5] {
                            pts.push((l, t, r + e));
                            near += 1;
                        }
                    }
                }
            }
            prev = Some((a, gv));
        }
    }
    let (mut agree, mut disagree, mut beyond, mut reduced_wrong, mut undecided) = (0, 0, 0, 0, 0);
    let (mut wrange, mut max_phi_dev, mut max_sh_dev) = ((0f64, 0f64), 0f64, 0f64);
    let mut combos = std::collections::BTreeSet::new();
    for (l, t, a) in pts {
        let Ok(rod) = Rod::new(l, t, a) else { continue };
        let f = rod.frontiers();
        let Some(g) = f.g else { continue };
        let Some(sp) = rod.constants().s_per else {
            continue;
        };
        let Some(c) = continuation(&rod, sp, 400) else {
            undecided += 1;
            continue;
        };
        let turns = c.phi_f / std::f64::consts::TAU;
        if (turns.abs() - 1.0).abs() > 1e-6 {
            undecided += 1;
            println!("no single turn at ({l}, {t}, {a}): {turns}");
            continue;
        }
        let w = turns.signum() as i8;
        let sg = rod.chirality().s_g;
        let pg = rod.p_g().map(|p| p.signum() as i8);
        combos.insert((f.c_phi > 0.0, f.c_z > 0.0, sg));
        let per = std::f64::consts::TAU * f.c_z.abs();
        if g.abs() > per / 2.0 {
            beyond += 1;
            let gr = g - per * (g / per).round();
            if (gr > 0.0) != (w > 0) {
                reduced_wrong += 1;
            }
        }
        // the kernel's pointwise φ_F branch against the unwrapped continuation, and the range
        // of S_G·φ_F over the first half period that the branch rule relies on
        let half = continuation(&rod, 0.5 * sp, 200).unwrap();
        let r = if w > 0 {
            half.range
        } else {
            (-half.range.1, -half.range.0)
        };
        wrange = (wrange.0.min(r.0), wrange.1.max(r.1));
        for frac in [0.3, 0.45, -0.4, 1.3] {
            let c = continuation(&rod, frac * sp, 200).unwrap();
            if let Ok(k) = rod.phi_f(frac * sp) {
                let d = (k - c.phi_f).abs();
                max_phi_dev = max_phi_dev.max(d);
                if d > 1e-6 {
                    println!(
                        "φ_F branch at ({l}, {t}, {a}) s = {frac}·s_per: {k} vs {}",
                        c.phi_f
                    );
                }
            }
            let shk = rod.s_h_perp(frac * sp).unwrap();
            max_sh_dev = max_sh_dev.max((shk - c.s_h).abs() / sp);
        }
        if w == sg && pg == Some(w) {
            agree += 1;
        } else {
            disagree += 1;
            println!("S_G mismatch at ({l}, {t}, {a}): g={g} winding={w} s_g={sg} p_g={pg:?}");
        }
    }
    println!(
        "S_G sign rule: agree {agree}, disagree {disagree}, undecided {undecided}; \
         near the crossing {near}; |g| > π|c_z| {beyond}, of which the mod-2πc_z reading gets \
         {reduced_wrong} wrong; sign combos {combos:?}"
    );
    println!(
        "S_G·φ_F over [0, s_per/2] in [{:.3}, {:.3}] (kernel branch rule [−π/2, 3π/2)); \
         kernel φ_F vs continuation max {max_phi_dev:.2e} rad, s_H⊥ max {max_sh_dev:.2e}·s_per",
        wrange.0, wrange.1
    );
    assert!(wrange.0 > -std::f64::consts::FRAC_PI_2 && wrange.1 < 1.5 * std::f64::consts::PI);
    assert!(max_phi_dev < 1e-6 && max_sh_dev < 1e-6);
    assert!(
        agree >= 1000 && near >= 100,
        "too few decided cases: {agree}"
    );
    assert!(
        beyond >= 40 && reduced_wrong > 0,
        "the |g| > π|c_z| cases must be covered: {beyond}"
    );
    assert_eq!(undecided, 0);
    assert_eq!(disagree, 0);
}

// ---------------------------------------------------------------- closed shapes (4.8, ERRATA B7)

#[test]
fn closed_shapes_c_z_zero() {
    let mut errs = Vec::new();
    let mut n_closed = 0;
    for &m in &[0.05, 0.2, 0.4, 0.6, 0.75, 0.82] {
        let (lo, hi) = elastica::closed_z3_range(m).unwrap();
        for j in 0..4 {
            let z3 = lo + (hi - lo) * (0.1 + 0.8 * j as f64 / 3.0);
            for (sg1, sg2) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)] {
                let rod = Rod::closed(m, z3, sg1, sg2).unwrap();
                let k = rod.constants();
                assert!(rod.is_closed(), "m={m} z3={z3}");
                n_closed += 1;
                // MPFR quadrature reference at the rod's binary64 (λ, tP, a)
                let rr = RefRod::new(k.lambda, k.tp, k.a).unwrap();
                let sp = rr.s_per.clone().unwrap();
                let cz = Float::with_val(P, &rr.z_per / &sp);
                // z3 scale: c_z's terms are (a − u1)/2 = z3 and (u3 − u1)E/2K
                errs.push(eps_error(0.0f64, &cz, z3));
                assert!((k.m - m).abs() <= 4.0 * f64::EPSILON, "m {} vs {m}", k.m);
            }
        }
    }
    let s = report(
        "c_z on closed shapes (MPFR)",
        "f64",
        "m x z3 x sg",
        "eps*z3",
        &errs,
    );
    assert!(n_closed == 96);
    assert!(s.max <= 16.0, "{s}");
    // the range ends near m* where K = 2E (figure eight, m ≈ 0.8261)
    assert!(elastica::closed_z3_range(0.83f64).is_none());
    // ERRATA B7's point: λ = 0.3, tP = 0.2 has c_z = 0 at a = 1.27690…
    let a = elastica::closed_a(0.3f64, 0.2, 1.2, 1.35).unwrap();
    let rr = RefRod::new(0.3, 0.2, a).unwrap();
    let cz = Float::with_val(P, &rr.z_per / rr.s_per.as_ref().unwrap()).to_f64();
    assert!(cz.abs() < 8.0 * f64::EPSILON, "c_z ref at solved a: {cz}");
    assert!((a - 1.2769).abs() < 1e-4);
    // winding rational and the closing K0/K3 (4.5b–c)
    let rod = Rod::closed(0.5f64, 1.05, 1.0, -1.0).unwrap();
    let (qp, qz, w) = rod.winding(1000).unwrap();
    assert!((qp as f64 / qz as f64 - w).abs() <= 1.0 / (qz as f64 * 1000.0) + 1e-15);
    let rest = rod
        .with_frame(1.0, 0.0)
        .unwrap()
        .constants()
        .phi_e_per
        .unwrap();
    let qphi = (qz as f64 * rest / std::f64::consts::TAU).round() as i64;
    let k = rod.closing_k0k3(qz, qphi).unwrap();
    assert!(k > 0.0, "K0/K3 = {k}");
    let fr = rod.with_frame(k, 0.0).unwrap();
    let per = fr.constants().phi_e_per.unwrap();
    let target = std::f64::consts::TAU * qphi as f64 / qz as f64;
    assert!(
        (per - target).abs() < 1e-12,
        "φE period {per} vs {target} with K0/K3 = {k}"
    );
}

// ---------------------------------------------------------------- u2 = 0 ∩ c_φ = 0 (5.17–5.19)

#[test]
fn axis_cphi_line() {
    let mut errs = Vec::new();
    for &m in &[0.05, 0.2, 0.5, 0.8, 0.95, 0.99] {
        let (l, t, a, u1, u3) = elastica::axis_cphi_line(m).unwrap();
        // MPFR roots at the binary64 point: u2 = 0 to rounding of (λ, tP, a)
        let rr = RefRod::new(l, t, a).unwrap();
        let u2 = rr.roots.u[1].to_f64();
        assert!(u2.abs() < 64.0 * f64::EPSILON, "u2 = {u2} at m={m}");
        assert!((rr.roots.u[0].to_f64() - u1).abs() < 64.0 * f64::EPSILON);
        assert!((rr.roots.u[2].to_f64() - u3).abs() < 64.0 * f64::EPSILON * u3);
        // (5.5) with sign −1: λ/2 − π/s_per = 0 (MPFR s_per)
        let sp = rr.s_per.clone().unwrap();
        let c = Float::with_val(P, host_tests::mp_rod::pi(P) / &sp);
        let c = Float::with_val(P, fl(l / 2.0) - c);
        errs.push(c.to_f64().abs() / f64::EPSILON);
        // and the kernel rod there, approached from 2tP − λa < 0, has c_φ → 0
        let rod = Rod::new(l, t - 1e-9, a).unwrap();
        assert!(rod.core_helix().c_phi.abs() < 1e-6, "m={m}");
    }
    let s = report(
        "c_phi on line 5.17-5.19 (MPFR)",
        "f64",
        "m grid",
        "eps",
        &errs,
    );
    assert!(s.max <= 16.0, "{s}");
}

// ---------------------------------------------------------------- Fig. 9 asymptote (ERRATA B17)

#[test]
fn fig9_asymptote() {
    let a = elastica::envelope_asymptote(1.2f64, 0.5, 3, 1.8, 1.9).unwrap();
    let want = Float::with_val(P, Float::parse("1.852136402880496320779354").unwrap());
    let rel = (Float::with_val(P, &want - a) / &want).to_f64().abs();
    report(
        "fig9 asymptote",
        "f64",
        "rhoH=1.2 rhoG=0.5 k=3",
        "rel",
        &[rel],
    );
    println!("fig9 asymptote a = {a:.17} (ERRATA B17 1.852136402880496320779354), rel {rel:.3e}");
    assert!(rel < 1e-12, "a = {a}, rel {rel}");
    // the MPFR reference c_φ at the kernel's branch-3 rod is 0 to rounding
    let rod = Rod::from_envelope(1.2f64, 0.5, a, 3).unwrap();
    let (l, t, _) = rod.params();
    assert!(
        (l - 1.6381171556724029881).abs() < 1e-12 && (t - 0.60311551615362168303).abs() < 1e-12
    );
    let rr = RefRod::new(l, t, a).unwrap();
    let rh = ref_helix(&rr);
    assert!(rh.c_phi.to_f64().abs() < 1e-13, "ref c_phi {}", rh.c_phi);
    // p_H changes sign across it (−2512 / +2532 at ∓1e-3)
    let lo = elastica::envelope_p_h(1.2f64, 0.5, a - 1e-3, 3)
        .unwrap()
        .unwrap();
    let hi = elastica::envelope_p_h(1.2f64, 0.5, a + 1e-3, 3)
        .unwrap()
        .unwrap();
    assert!(lo < -2000.0 && hi > 2000.0, "{lo} {hi}");
    // f32 too, to its precision
    let a32 = elastica::envelope_asymptote(1.2f32, 0.5, 3, 1.8, 1.9).unwrap();
    assert!(((a32 as f64 - a) / a).abs() < 1e-5, "{a32}");
}

// ---------------------------------------------------------------- round trips

fn round_trips<T: Real>(name: &str) {
    let mut rng = Rng::new(77);
    let mut ez = Vec::new();
    let mut ee = Vec::new();
    for _ in 0..60 {
        let l = rng.uniform(-2.0, 2.0);
        let t = rng.uniform(-2.0, 2.0);
        let a = elastica::a_min(l, t).unwrap() + rng.uniform(0.05, 3.0);
        let (l, t, a) = (T::c(l), T::c(t), T::c(a));
        let Ok(rod) = Rod::new(l, t, a) else { continue };
        let k = rod.constants();
        // (λ, tP, a) → z (4.7, with the kernel's root differences) → (λ, tP, a) (App. C)
        let z1 = (a - k.u3) * T::HALF;
        let z2 = z1 + k.d23 * T::HALF;
        let z3 = z1 + k.d31 * T::HALF;
        let sg = |x: T| if x < T::ZERO { -T::ONE } else { T::ONE };
        if let Ok((l2, t2, a2)) = elastica::z_params(z1, z2, z3, sg(l + t), sg(l - t)) {
            let sc = T::ONE.max(l.abs()).max(t.abs()).max(a.abs()).max(z3.abs());
            let d = (l2 - l).abs().max((t2 - t).abs()).max((a2 - a).abs());
            ez.push((d / (T::EPS * sc)).to_f64());
        }
        // envelope → rods → (ρH, ρG): the branch holding (λ, tP) returns them
        let h = rod.core_helix();
        if h.rho_g > T::ZERO && h.rho_g < h.rho_h {
            let mut best = f64::INFINITY;
            for kb in 1..=4u8 {
                if let Ok(r2) = Rod::from_envelope(h.rho_h, h.rho_g, a, kb) {
                    let (l2, t2, _) = r2.params();
                    let h2 = r2.core_helix();
                    let dp = ((l2 - l).abs().max((t2 - t).abs())).to_f64();
                    if dp < 1e-3 {
                        let d = ((h2.rho_h - h.rho_h).abs() / h.rho_h)
                            .max((h2.rho_g - h.rho_g).abs() / h.rho_g);
                        best = best.min((d / T::EPS).to_f64());
                    }
                }
            }
            if best.is_finite() {
                ee.push(best);
            }
        }
    }
    let a = report(
        "round trip (l,tp,a)->z->(l,tp,a)",
        name,
        "generic",
        "eps*max(1,|.|)",
        &ez,
    );
    let b = report(
        "round trip envelope->rod->(rhoH,rhoG)",
        name,
        "generic",
        "eps rel",
        &ee,
    );
    // measured max: 8.9 (f64), 17.0 (f32); z3 = (a − u1)/2 sets the scale of the sums in C9
    assert!(a.n >= 40 && a.max <= 24.0, "{a}");
    assert!(b.n >= 20 && b.max <= 8.0, "{b}");
}

in_both_precisions!(round_trips_f64, round_trips_f32, round_trips);

// ---------------------------------------------------------------- p_G, s_H⊥, φ_F (eq. 5.10–5.12)
//
// Reference, independent of the kernel's solver and of its trajectory formulas:
// - the branch is chosen by continuation from s_H(0) = 0 along s (the paper's definition: φ_F
//   continuous, φ_F(0) = 0), Newton on the Cartesian projection condition
//   f(s_H) = (r − r_H)·r_H' = ρH c_φ (y cos α − x sin α) + (z − c_z s_H) c_z, α = c_φ s_H,
//   with f64 positions (it only selects the root);
// - the root is then polished by Newton at 320 bits on the MPFR reference rod's position r(s)
//   (quadrature of the rates, `mp_rod`) with the MPFR core-helix constants (`ref_helix`);
// - φ_F = arg(−r_n − i r_b) with r_n = (r − r_H)·n_H, r_b = (r − r_H)·b_H (eq. 5.10a–b) at the
//   polished root, on the branch of the continuation's unwrapped angle;
// - |p_G| = L s_per (L = √(c_z² + c_φ²ρH²)) with the sign of the continuation's winding over
//   one period (not the kernel's sign rule).

struct Cont {
    s_h: f64,
    phi_f: f64,
    /// min and max of the unwrapped φ_F along the path
    range: (f64, f64),
}

/// Projection root by Newton from sh0 at the f64 position xyz; `None` unless it converges
/// to a local minimum of the distance (f' < 0).
fn newton_proj(h: &elastica::CoreHelix<f64>, xyz: [f64; 3], sh0: f64) -> Option<f64> {
    let [x, y, z] = xyz;
    let mut sh = sh0;
    for _ in 0..40 {
        let (sa, ca) = (h.c_phi * sh).sin_cos();
        let f = h.rho_h * h.c_phi * (y * ca - x * sa) + (z - h.c_z * sh) * h.c_z;
        let fp = h.rho_h * h.c_phi * h.c_phi * (-y * sa - x * ca) - h.c_z * h.c_z;
        if fp.is_nan() || fp >= 0.0 {
            return None;
        }
        let step = f / fp;
        sh -= step;
        if step.abs() <= 1e-14 * (1.0 + sh.abs()) {
            return Some(sh);
        }
    }
    None
}

fn frenet_angle(h: &elastica::CoreHelix<f64>, xyz: [f64; 3], sh: f64) -> f64 {
    let [x, y, z] = xyz;
    let (sa, ca) = (h.c_phi * sh).sin_cos();
    let (dx, dy, dz) = (x - h.rho_h * ca, y - h.rho_h * sa, z - h.c_z * sh);
    let rn = -(dx * ca + dy * sa);
    let rb = (h.c_z * (dx * sa - dy * ca) + dz * h.rho_h * h.c_phi) / h.speed();
    (-rb).atan2(-rn)
}

/// Continuation of the projection from s = 0 to s1 on the f64 rod in n base steps, each halved
/// as often as needed until Newton from the previous root converges to a distance minimum
/// (f' < 0) with |Δs_H| ≤ 0.02·max(1, s_per) and |Δφ_F| ≤ 0.2 (so no branch is skipped).
fn continuation(rod: &Rod<f64>, s1: f64, n: usize) -> Option<Cont> {
    let h = rod.core_helix();
    let sp = rod.constants().s_per?;
    let dsh_max = 0.02 * sp.max(1.0);
    let x0 = rod.position(0.0).ok()?;
    let (mut s, mut sh, mut ang) = (0.0f64, 0.0f64, frenet_angle(&h, x0, 0.0));
    let mut prev = ang;
    let mut range = (ang, ang);
    let base = s1 / n as f64;
    let mut ds = base;
    let mut guard = 0u64;
    while (s1 > 0.0 && s < s1) || (s1 < 0.0 && s > s1) {
        guard += 1;
        if guard > 50_000_000 || ds.abs() < 1e-13 * sp {
            return None;
        }
        let sn = if (s1 > 0.0 && s + ds > s1) || (s1 < 0.0 && s + ds < s1) {
            s1
        } else {
            s + ds
        };
        let xyz = rod.position(sn).ok()?;
        let ok = newton_proj(&h, xyz, sh).and_then(|shn| {
            let a = frenet_angle(&h, xyz, shn);
            let mut da = a - prev;
            while da > std::f64::consts::PI {
                da -= std::f64::consts::TAU;
            }
            while da < -std::f64::consts::PI {
                da += std::f64::consts::TAU;
            }
            ((shn - sh).abs() <= dsh_max && da.abs() <= 0.2).then_some((shn, a, da))
        });
        match ok {
            Some((shn, a, da)) => {
                s = sn;
                sh = shn;
                ang += da;
                prev = a;
                range = (range.0.min(ang), range.1.max(ang));
                if ds.abs() < base.abs() {
                    ds *= 2.0;
                }
            }
            None => ds *= 0.5,
        }
    }
    Some(Cont {
        s_h: sh,
        phi_f: ang,
        range,
    })
}

/// MPFR polish of the projection root at s (reference rod rr, reference helix rh) from s_h0;
/// returns (s_H, φ_F on the branch nearest phi0).
fn mp_projection(rr: &RefRod, rh: &RefHelix, s: f64, s_h0: f64, phi0: f64) -> (Float, Float) {
    let p = rr.eval_f64(s);
    let [x, y, z] = &p.r;
    let w = Float::with_val(P, &rh.rho_h * &rh.c_phi);
    let cz2 = Float::with_val(P, rh.c_z.square_ref());
    let mut sh = fl(s_h0);
    for _ in 0..8 {
        let al = Float::with_val(P, &rh.c_phi * &sh);
        let (sa, ca) = al.sin_cos(Float::new(P));
        let f = Float::with_val(
            P,
            &w * Float::with_val(P, Float::with_val(P, y * &ca) - Float::with_val(P, x * &sa)),
        ) + Float::with_val(
            P,
            Float::with_val(P, z - Float::with_val(P, &rh.c_z * &sh)) * &rh.c_z,
        );
        let fp = Float::with_val(
            P,
            Float::with_val(P, &w * &rh.c_phi)
                * Float::with_val(
                    P,
                    -Float::with_val(P, y * &sa) - Float::with_val(P, x * &ca),
                ),
        ) - &cz2;
        sh -= Float::with_val(P, f / fp);
    }
    let al = Float::with_val(P, &rh.c_phi * &sh);
    let (sa, ca) = al.sin_cos(Float::new(P));
    let dx = Float::with_val(P, x - Float::with_val(P, &rh.rho_h * &ca));
    let dy = Float::with_val(P, y - Float::with_val(P, &rh.rho_h * &sa));
    let dz = Float::with_val(P, z - Float::with_val(P, &rh.c_z * &sh));
    let l = Float::with_val(P, Float::with_val(P, w.square_ref()) + &cz2).sqrt();
    let rn = -Float::with_val(
        P,
        Float::with_val(P, &dx * &ca) + Float::with_val(P, &dy * &sa),
    );
    let rb = Float::with_val(
        P,
        Float::with_val(
            P,
            &rh.c_z
                * Float::with_val(
                    P,
                    Float::with_val(P, &dx * &sa) - Float::with_val(P, &dy * &ca),
                ),
        ) + Float::with_val(P, &dz * &w),
    ) / &l;
    let a = Float::with_val(P, (-rb).atan2(&-rn));
    let tau = Float::with_val(P, host_tests::mp_rod::pi(P) * 2u32);
    let k = ((phi0 - a.to_f64()) / std::f64::consts::TAU).round();
    let phi = Float::with_val(P, a + Float::with_val(P, &tau * k));
    (sh, phi)
}

/// Rods for the p_G tests: generic, plus frontier neighbourhoods (near u2 = 0, near a helix,
/// near c_z = 0 (ERRATA B7 closed point), near c_φ = 0 (Fig. 9 asymptote, branch 3)).
fn pg_rods() -> Vec<(f64, f64, f64)> {
    let mut v = generic_pts(71, 14);
    v.push((0.75, -1.25 * 0.75 / 2.0 + 1e-6, -1.25));
    v.push((1.0, 0.5 - 1e-9, 1.0));
    v.push((1.0, 0.5 + 1e-3, 1.0));
    let am = elastica::a_min(0.3, 0.9).unwrap();
    v.push((0.3, 0.9, am + 1e-4));
    v.push((0.3, 0.2, 1.2769));
    v.push((1.6381171556724029881, 0.60311551615362168303, 1.8521364));
    v
}

#[derive(Default)]
struct PgErrs {
    s_h: Vec<f64>,
    s_h_raw: Vec<f64>,
    phi_f: Vec<f64>,
    p_g: Vec<f64>,
    resid: Vec<f64>,
    per: Vec<f64>,
}

fn run_p_g<T: Real>(name: &str) {
    let mut e = PgErrs::default();
    let (mut defined, mut sign_ok) = (0, 0);
    for (l, t, a) in pg_rods() {
        let (lt, tt, at) = (T::c(l), T::c(t), T::c(a));
        let Ok(rod) = Rod::new(lt, tt, at) else {
            continue;
        };
        let (l64, t64, a64) = (lt.to_f64(), tt.to_f64(), at.to_f64());
        let rod64 = Rod::new(l64, t64, a64).unwrap();
        let Some(sp) = rod64.constants().s_per else {
            continue;
        };
        if rod64.core_helix().rho_g == 0.0 {
            continue;
        }
        let Ok(rr) = RefRod::new(l64, t64, a64) else {
            continue;
        };
        let rh = ref_helix(&rr);
        // winding over one period, independent of the kernel's sign rule
        let c1 = continuation(&rod64, sp, 400).unwrap();
        let turns = c1.phi_f / std::f64::consts::TAU;
        assert!(
            (turns.abs() - 1.0).abs() < 1e-6,
            "one turn per period ({l},{t},{a}): {turns}"
        );
        assert!(
            (c1.s_h - sp).abs() <= 1e-9 * sp,
            "s_H(s_per) = s_per: {} vs {sp}",
            c1.s_h
        );
        let w = turns.signum();
        // p_G (eq. 5.12)
        let lref = Float::with_val(
            P,
            Float::with_val(P, Float::with_val(P, &rh.rho_h * &rh.c_phi).square_ref())
                + Float::with_val(P, rh.c_z.square_ref()),
        )
        .sqrt();
        let pref = Float::with_val(P, lref * rr.s_per.as_ref().unwrap()) * w;
        if let Some(pg) = rod.p_g() {
            defined += 1;
            if pg.to_f64().signum() == w {
                sign_ok += 1;
            }
            e.p_g.push(ulp_error(pg, &pref));
        }
        // s_H⊥(s_per) = s_per and φ_F(s_per) = ±2π in the kernel
        let spt = T::c(sp);
        let shk = rod.s_h_perp(spt).unwrap().to_f64();
        e.per
            .push((shk - spt.to_f64()).abs() / (T::EPS.to_f64() * sp));
        if let Ok(pf) = rod.phi_f(spt) {
            e.per
                .push((pf.to_f64() - w * std::f64::consts::TAU).abs() / (T::EPS.to_f64() * 8.0));
        }
        for frac in [0.0, 0.17, -0.17, 0.5, -0.5, 0.83, 1.0, -1.0, 1.37, 2.5] {
            let s = T::c(frac * sp);
            let sf = s.to_f64();
            let n = ((sf.abs() / sp) * 200.0) as usize + 20;
            let c = continuation(&rod64, sf, n).unwrap();
            let (shr, phr) = mp_projection(&rr, &rh, sf, c.s_h, c.phi_f);
            let shk = rod.s_h_perp(s).unwrap();
            let scale = 1f64.max(sf.abs()).max(sp);
            // conditioning of the root: |f'| at the root against the size of f's terms
            let fpr = {
                let h64 = rod64.core_helix();
                let [x, y, _] = rod64.position(sf).unwrap();
                let (sa, ca) = (h64.c_phi * shr.to_f64()).sin_cos();
                (h64.rho_h * h64.c_phi * h64.c_phi * (-y * sa - x * ca) - h64.c_z * h64.c_z).abs()
            };
            let raw = eps_error(shk, &shr, scale);
            e.s_h_raw.push(raw);
            // the B8 residual at the kernel's root, with the reference rod and helix
            let p = rr.eval_f64(sf);
            let [x, y, z] = &p.r;
            let shf = fl(shk.to_f64());
            let al = Float::with_val(P, &rh.c_phi * &shf);
            let (sa, ca) = al.sin_cos(Float::new(P));
            let wv = Float::with_val(P, &rh.rho_h * &rh.c_phi);
            let f = Float::with_val(
                P,
                &wv * Float::with_val(P, Float::with_val(P, y * &ca) - Float::with_val(P, x * &sa)),
            ) + Float::with_val(
                P,
                Float::with_val(P, z - Float::with_val(P, &rh.c_z * &shf)) * &rh.c_z,
            );
            let fs = wv.to_f64().abs() * rr.u3().to_f64().sqrt()
                + rh.c_z.to_f64().abs() * (1.0 + z.to_f64().abs());
            e.resid
                .push(f.to_f64().abs() / (T::EPS.to_f64() * fs.max(1e-300) * scale));
            // forward error of s_H in units of the root's conditioning eps·|terms|/|f'|
            e.s_h.push(raw * fpr / fs.max(1e-300));
            if raw > 100.0 {
                println!("s_H cond ({l},{t},{a}) s={frac}·s_per: raw {raw:.1} eps, |f'|/|terms| = {:.2e}", fpr / fs);
            }
            if let Ok(pf) = rod.phi_f(s) {
                // the angle of (−r_n, −r_b) is conditioned by √u3/ρ_F (ρ_F → 0 near a helix
                // and where the rod meets its core helix), and it inherits the projection's
                // conditioning: moving the foot point by δs_H turns the helix's Frenet frame,
                // d r_b/ds_H = −(c_z c_φ/L) r_n (torsion times the helix speed L, r_t = 0 at
                // the root), with δs_H up to eps·scale·|terms|/|f'| (the root's conditioning,
                // as in the s_H rows above). That term dominates at an exact axis crossing
                // (|f'|/|terms| ≈ 8e-6 at (1, 0.499999999, 1) in f32, s = s_per/2).
                let (rn, rb) = rod64.core_frame_coords(sf).unwrap();
                let h64 = rod64.core_helix();
                let speed = h64.c_z.hypot(h64.c_phi * h64.rho_h);
                let turn =
                    (h64.c_z * h64.c_phi / speed).abs() * rn.abs() * scale * fs / fpr.max(1e-300);
                let cond = ((rr.u3().to_f64().sqrt() + turn) / rn.hypot(rb)).max(1.0);
                let ep = eps_error(pf, &phr, 1f64.max(phr.to_f64().abs()) * cond);
                if ep > 30.0 {
                    println!(
                        "phi_F ({l},{t},{a}) s={frac}·s_per: {ep:.1} eps (g = {:?})",
                        rod64.frontiers().g
                    );
                }
                e.phi_f.push(ep);
            }
        }
    }
    report(
        "s_h_perp_raw",
        name,
        "pg_rods",
        "eps*max(1,|s|,s_per)",
        &e.s_h_raw,
    );
    let sh = report(
        "s_h_perp",
        name,
        "pg_rods",
        "eps*max(1,|s|,s_per)*|terms|/|f'|",
        &e.s_h,
    );
    let rs = report(
        "b8_residual",
        name,
        "pg_rods",
        "eps*|terms|*max(1,|s|,s_per)",
        &e.resid,
    );
    let pf = report(
        "phi_f",
        name,
        "pg_rods",
        "eps*max(1,|phi_F|)*max(1,(sqrt(u3)+turn)/rho_F)",
        &e.phi_f,
    );
    let pg = report("p_g", name, "pg_rods", "ulp", &e.p_g);
    let pe = report(
        "s_h_perp_and_phi_f_at_s_per",
        name,
        "pg_rods",
        "eps*s_per; eps*8",
        &e.per,
    );
    println!("p_G defined on {defined} rods, sign = continuation winding on {sign_ok}");
    assert!(defined >= 15 && sign_ok == defined);
    assert!(sh.n >= 150);
    // measured max (f64 / f32): s_H (conditioned) 1.04 / 0.58, B8 residual 1.04 / 0.58,
    // φ_F 1.74 / 0.79 (in units that carry the projection's conditioning, `turn`; without it
    // the exact axis crossing, where tP rounds to aλ/2 in f32, read 143 eps), p_G 6.9 /
    // 11.7 ulp (from c_φ's cancellation near c_φ = 0), s_H⊥(s_per) − s_per and φ_F(s_per) −
    // 2π S_G 0 / 0.68. Raw s_H errors reach 3.2e3 / 1.6e4 eps at the near-axis rods, where
    // |f'| is 4e-5 / 8e-6 of f's terms (the projection swings by half a helix turn as the rod
    // passes the axis).
    assert!(sh.max <= 16.0, "{sh}");
    assert!(rs.max <= 16.0, "{rs}");
    assert!(pf.max <= 8.0, "{pf}");
    assert!(pg.max <= 16.0, "{pg}");
    assert!(pe.max <= 4.0, "{pe}");
}

in_both_precisions!(p_g_f64, p_g_f32, run_p_g);

// ---------------------------------------------------------------- a_Low near tP = −2, λ = −0.5

/// The "jump" of a_Low seen at tP = −2, λ ≈ −0.5 is a steep but continuous branch switch of
/// eq. 3.6: a_Low = λ²/2 for (tP − 1/λ − 3λ³/16)λ ≥ 0, else λ² − √(4 − 4λtP + λ⁴) (ERRATA A,
/// B11). The switch is at tP = 1/λ + 3λ³/16 (λ ≈ −0.5069 for tP = −2), where both branches equal
/// λ²/2; past it the second branch falls with slope ≈ −30 (through 0 at λ = −0.5). Checked:
/// the kernel against the printed branch form at 320 bits; continuity (bounded difference
/// quotient on a 1e-5 grid through the switch); a3 < a_Low < a4 (MPFR roots of Δ(a), eq. D1),
/// so the switch cannot move the domain bound; a_Min smooth there.
#[test]
fn a_low_branch_switch_tp_minus_2() {
    let tp = -2.0f64;
    let mp = |l: f64| -> Float {
        let (lf, tf) = (fl(l), fl(tp));
        let l2 = Float::with_val(P, lf.square_ref());
        let c = Float::with_val(
            P,
            Float::with_val(P, &tf - Float::with_val(P, 1.0 / &lf))
                - Float::with_val(P, Float::with_val(P, &l2 * &lf) * 3u32) / 16u32,
        ) * &lf;
        if c < 0 {
            let r2 = Float::with_val(P, 4u32 - Float::with_val(P, &lf * &tf) * 4u32)
                + Float::with_val(P, l2.square_ref());
            Float::with_val(P, &l2 - r2.sqrt())
        } else {
            Float::with_val(P, &l2 / 2u32)
        }
    };
    let (lo, hi, n) = (-0.53f64, -0.47f64, 6000usize);
    let h = (hi - lo) / n as f64;
    let (mut errs, mut max_slope, mut at) = (Vec::new(), 0f64, 0f64);
    let (mut prev_low, mut prev_min): (Option<f64>, Option<f64>) = (None, None);
    let mut max_min_slope = 0f64;
    for i in 0..=n {
        let l = lo + h * i as f64;
        let a = elastica::a_low(l, tp).unwrap();
        errs.push(eps_error(a, &mp(l), 1f64.max(l * l)));
        let am = elastica::a_min(l, tp).unwrap();
        if let (Some(p), Some(pm)) = (prev_low, prev_min) {
            let sl = ((a - p) / h).abs();
            if sl > max_slope {
                max_slope = sl;
                at = l;
            }
            max_min_slope = max_min_slope.max(((am - pm) / h).abs());
        }
        prev_low = Some(a);
        prev_min = Some(am);
        if i % 200 == 0 {
            let q = host_tests::mp_rod::roots::delta_quartic(l, tp);
            let r = host_tests::mp_rod::roots::real_roots_distinct(&q);
            let r: Vec<f64> = r.iter().map(|x| x.to_f64()).collect();
            // the two largest real roots a3 < a4 bracket a_Low
            assert!(r.len() >= 2, "{r:?}");
            let (a3, a4) = (r[r.len() - 2], r[r.len() - 1]);
            assert!(a3 < a && a < a4, "a3 {a3} < a_Low {a} < a4 {a4} at λ = {l}");
            assert!((am - a4).abs() <= 1e-12 * a4.abs(), "a_Min {am} = a4 {a4}");
        }
    }
    let st = report("a_low", "f64", "tp=-2 switch", "eps*max(1,lambda^2)", &errs);
    println!(
        "a_Low max |difference quotient| {max_slope:.2} at λ = {at:.5}; a_Min {max_min_slope:.3}"
    );
    assert!(st.max <= 4.0, "{st}");
    assert!(
        max_slope <= 40.0,
        "a_Low continuous with bounded slope: {max_slope}"
    );
    assert!(max_min_slope <= 1.0, "a_Min smooth: {max_min_slope}");
}

/// s_H⊥, φ_F and p_G on the exact singular sets: undefined where the paper leaves them
/// undefined, and the exact values where the projection is known in closed form.
#[test]
fn p_g_special_rods() {
    use elastica::SolveError;
    // straight rod: no core helix
    let st = Rod::new(0.5f64, -0.5, -2.0).unwrap();
    assert_eq!(st.class(), Class::Straight);
    assert_eq!(st.s_h_perp(1.0), Err(SolveError::Undefined));
    assert_eq!(st.p_g(), None);
    // helix: the rod is its own core helix, s_H⊥(s) = s; ρ_F ≡ 0 so φ_F, p_G undefined
    let hx = Rod::from_helix(0.8f64, 1.3, 1.0).unwrap();
    for s in [-7.0, -0.3, 0.0, 2.5, 40.0] {
        let e = (hx.s_h_perp(s).unwrap() - s).abs();
        assert!(
            e <= 4.0 * f64::EPSILON * 1f64.max(s.abs()),
            "helix s={s}: {e}"
        );
    }
    assert_eq!(hx.p_g(), None);
    assert_eq!(hx.phi_f(1.0), Err(SolveError::Undefined));
    // circle (c_z = 0): s_H⊥(s) = s exactly on the closed form δ = 0
    let ci = Rod::new(1.0f64, 1.0, 1.0).unwrap();
    assert_eq!(ci.class(), Class::Circle);
    for s in [-3.0, 0.7, 5.0] {
        assert!((ci.s_h_perp(s).unwrap() - s).abs() <= 4.0 * f64::EPSILON * s.abs());
    }
    assert_eq!(ci.p_g(), None);
    // homoclinic: infinite period, p_G undefined; s_H⊥ odd and finite
    let ho = Rod::new(0.5f64, 0.5, 2.0).unwrap();
    assert_eq!(ho.class(), Class::Homoclinic);
    assert_eq!(ho.p_g(), None);
    for s in [0.5, 3.0, 20.0] {
        let (p, m) = (ho.s_h_perp(s).unwrap(), ho.s_h_perp(-s).unwrap());
        assert!(p.is_finite() && (p + m).abs() <= 8.0 * f64::EPSILON * p.abs().max(1.0));
    }
    // exact axis crossing (u2 = 0, tP = aλ/2): s_H⊥(s_per/2) = s_per/2 (the rod is on the axis
    // there), p_G defined, one turn per period
    let ax = Rod::new(0.75f64, -0.46875, -1.25).unwrap();
    assert!(ax.constants().singular.axis);
    let sp = ax.constants().s_per.unwrap();
    let e = (ax.s_h_perp(0.5 * sp).unwrap() - 0.5 * sp).abs();
    assert!(e <= 8.0 * f64::EPSILON * sp, "axis: {e}");
    let pg = ax.p_g().unwrap();
    let w = f64::from(ax.chirality().s_g);
    assert!((ax.phi_f(sp).unwrap() - w * std::f64::consts::TAU).abs() < 1e-12);
    assert!((pg - w * ax.core_helix().speed() * sp).abs() <= 4.0 * f64::EPSILON * pg.abs());
    // non-finite s
    let g = Rod::new(0.3f64, 0.2, 1.5).unwrap();
    assert_eq!(g.s_h_perp(f64::NAN), Err(SolveError::Undefined));
    assert_eq!(g.phi_f(f64::INFINITY), Err(SolveError::Undefined));
}

host_tests::both_precisions!(table2);
