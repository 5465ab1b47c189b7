//! In-crate sanity tests (f64/f32, std): equilibrium residual by finite differences, unit
//! tangent, continuity across period boundaries, quasi-periodicity, Table II special cases.
//! The rug references are in host-tests (rod_*.rs).
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]
use elastica::{a_low, a_min, DomainError, Kind, Rod, Want};

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn norm(a: [f64; 3]) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

/// max over s of |r' × r'' + tP r' − (e_k × r + λ e_k)| (eq. 2.22) with r'' by central
/// differences of the tangent, and |r' − (r(s+h) − r(s−h))/2h|.
fn residuals(rod: &Rod<f64>, ss: &[f64]) -> (f64, f64, f64) {
    let (lambda, tp, _) = rod.params();
    let h = 1e-5;
    let (mut eq, mut fd, mut unit) = (0.0f64, 0.0f64, 0.0f64);
    for &s in ss {
        let r = rod.position(s).unwrap();
        let t = rod.tangent(s).unwrap();
        let tp1 = rod.tangent(s + h).unwrap();
        let tm1 = rod.tangent(s - h).unwrap();
        let rp1 = rod.position(s + h).unwrap();
        let rm1 = rod.position(s - h).unwrap();
        let tt = sub(tp1, tm1).map(|x| x / (2.0 * h));
        let lhs = cross(t, tt);
        let lhs = [lhs[0] + tp * t[0], lhs[1] + tp * t[1], lhs[2] + tp * t[2]];
        let rhs = [-r[1], r[0], lambda];
        eq = eq.max(norm(sub(lhs, rhs)));
        let tfd = sub(rp1, rm1).map(|x| x / (2.0 * h));
        fd = fd.max(norm(sub(tfd, t)));
        unit = unit.max((norm(t) - 1.0).abs());
    }
    (eq, fd, unit)
}

fn grid(rod: &Rod<f64>, periods: f64, n: usize) -> Vec<f64> {
    let sp = rod.constants().s_per.unwrap_or(20.0);
    (0..n)
        .map(|i| -periods * sp + 2.0 * periods * sp * (i as f64 + 0.37) / n as f64)
        .collect()
}

/// [`residuals`] of `rod` at `ss` asserted below `tol` (equations, finite differences) and
/// `unit_tol` (||t| − 1|); `what` names the rod in the message.
fn assert_residuals(rod: &Rod<f64>, ss: &[f64], tol: f64, unit_tol: f64, what: &str) {
    let (eq, fd, unit) = residuals(rod, ss);
    assert!(
        eq < tol && fd < tol && unit < unit_tol,
        "{what}: residual {eq:e}, fd {fd:e}, unit {unit:e}"
    );
}

fn check_residual(l: f64, t: f64, a: f64) {
    let rod = Rod::new(l, t, a).unwrap_or_else(|e| panic!("({l},{t},{a}): {e}"));
    let ss = grid(&rod, 2.5, 97);
    let what = format!("({l},{t},{a}) consts {:?}", rod.constants());
    assert_residuals(&rod, &ss, 1e-7, 1e-13, &what);
}

#[test]
fn equilibrium_residual_generic() {
    for &(l, t, a) in &[
        (0.3, 0.2, 1.5),
        (0.3, -0.7, 2.0),
        (-1.1, 0.4, 3.0),
        (1.7, 1.2, 4.5),
        (0.5, 0.9, 1.0),
        (0.1, 0.3, 0.74667),
        (0.25, 0.5, 1.1875),
        (2.5, -0.3, 7.0),
        (-0.4, -0.35, 0.2),
    ] {
        check_residual(l, t, a);
    }
}

#[test]
fn equilibrium_residual_near_singular() {
    // n → 1 (u2 → 0: tP → aλ/2, |a| < 2), both sides
    for e in [1e-2, 1e-6, 1e-10, 1e-15] {
        check_residual(0.8, 0.8 * 1.2 / 2.0 + e, 1.2);
        check_residual(0.8, 0.8 * 1.2 / 2.0 - e, 1.2);
    }
    // exactly on u2 = 0
    check_residual(0.5, 0.25, 1.0);
    // m → 1 (homoclinic a = 2, tP = λ)
    for e in [1e-3, 1e-8, 1e-14] {
        check_residual(0.6, 0.6, 2.0 + e);
        check_residual(0.6, 0.6 + e, 2.0);
    }
    // near helix a → a_Min
    let am = a_min(0.7f64, 0.3).unwrap();
    for e in [1e-2, 1e-6, 1e-12] {
        check_residual(0.7, 0.3, am + e);
    }
}

#[test]
fn homoclinic_exact() {
    let rod = Rod::new(0.5f64, 0.5, 2.0).unwrap();
    assert_eq!(rod.kind(), Kind::Homoclinic);
    let c = rod.constants();
    assert_eq!((c.u1, c.u2), (0.0, 0.0));
    assert!((c.u3 - (4.0 - 0.25)).abs() < 1e-15);
    assert_eq!(c.s_per, None);
    let ss: Vec<f64> = (0..50).map(|i| -30.0 + 1.2 * i as f64).collect();
    assert_residuals(&rod, &ss, 1e-7, 1e-13, "homoclinic");
    // φ̇ ≡ λ/2 (ERRATA B5)
    let p = rod.cylindrical(3.0).unwrap();
    assert!((p.phi.unwrap() - 0.75).abs() < 1e-15);
    // ρ_max = √(4 − λ²)
    assert!((rod.cylindrical(0.0).unwrap().rho - (3.75f64).sqrt()).abs() < 1e-15);
}

#[test]
fn circles_and_helices() {
    // circle λ = tP = 1/√a: take a = 1
    let rod = Rod::new(1.0f64, 1.0, 1.0).unwrap();
    assert_eq!(rod.kind(), Kind::Circle);
    for s in [0.3, 5.0, -40.0, 1e3] {
        let p = rod.position(s).unwrap();
        assert!(p[2].abs() < 1e-13 * s.abs().max(1.0), "z {p:?}");
        assert!((p[0].hypot(p[1]) - 1.0).abs() < 1e-15);
        // φ = s (radius 1, unit speed)
        assert!(
            (p[0] - s.cos()).abs() < 4e-15 * s.abs().max(1.0),
            "{s} {p:?}"
        );
    }
    // helices from radius and pitch round trip: radius and pitch of the rod
    for (r0, pz, sg) in [(0.8f64, 1.3, 1.0), (0.8, 1.3, -1.0), (2.0, -0.5, 1.0)] {
        let rod = Rod::from_helix(r0, pz, sg).unwrap();
        let c = rod.constants();
        assert_eq!(c.m, 0.0);
        let (l, t, a) = rod.params();
        // the same rod from (λ, tP, a): clamped or tiny m
        let rod2 = Rod::new(l, t, a).unwrap();
        let c2 = rod2.constants();
        assert!((c2.u3 - r0 * r0).abs() < 1e-7, "{c2:?}");
        assert!(
            (c.a_min - a).abs() < 1e-12 * a.abs().max(1.0),
            "a_min {} a {}",
            c.a_min,
            a
        );
        // pitch: z advance per turn of φ
        let s_turn = 2.0 * std::f64::consts::PI / rod.cylindrical(1.0).unwrap().phi.unwrap().abs();
        let z = rod.position(s_turn).unwrap()[2];
        assert!((z.abs() - pz.abs()).abs() < 1e-12, "pitch {z} vs {pz}");
        let ss: Vec<f64> = (0..20).map(|i| 0.7 * i as f64 - 5.0).collect();
        assert_residuals(&rod, &ss, 1e-7, 1e-13, &format!("helix ({r0}, {pz}, {sg})"));
    }
}

#[test]
fn straight_rods() {
    for (l, a) in [(3.0f64, 2.0), (0.4, -2.0), (-2.5, 2.0)] {
        let rod = Rod::new(l, a * l / 2.0, a).unwrap();
        assert_eq!(rod.kind(), Kind::Straight, "{l} {a} {:?}", rod.constants());
        let p = rod.cylindrical(7.0).unwrap();
        assert_eq!(p.phi, None);
        assert_eq!(rod.position(7.0).unwrap(), [0.0, 0.0, a * 3.5]);
        assert_eq!(rod.tangent(7.0).unwrap(), [0.0, 0.0, a / 2.0]);
        assert_eq!(rod.curvature(7.0).unwrap(), 0.0);
    }
    // near straight: u3 small, position continuous, |t| = 1
    for e in [1e-4, 1e-9] {
        // λ = 3 > 2, a = 2 + e, tP = aλ/2 + e²: u3 = O(e)
        let a = 2.0 + e;
        let tp = a * 1.5 + e * e;
        let am = a_min(3.0f64, tp).unwrap();
        let rod = Rod::new(3.0f64, tp, a.max(am)).unwrap();
        let c = rod.constants();
        assert!(c.u3 < 1e-2, "{c:?}");
        let ss = grid(&rod, 2.0, 31);
        assert_residuals(&rod, &ss, 1e-6, 1e-12, &format!("{e} {c:?}"));
    }
}

#[test]
fn planar_elastica() {
    // inflexional: λ = tP = 0, −2 ≤ a < 2: roots (a−2, 0, a+2), m = (2+a)/4, y ≡ 0
    for a in [-1.5f64, 0.0, 0.5, 1.9] {
        let rod = Rod::new(0.0f64, 0.0, a).unwrap();
        let c = rod.constants();
        assert_eq!((c.u1, c.u2, c.u3), (a - 2.0, 0.0, a + 2.0));
        assert!((c.m - (2.0 + a) / 4.0).abs() < 1e-16);
        assert!(c.singular.axis);
        for s in grid(&rod, 3.0, 41) {
            let p = rod.position(s).unwrap();
            assert!(p[1].abs() < 1e-12, "{a} {s} {p:?}");
        }
        let ss = grid(&rod, 2.5, 41);
        assert_residuals(&rod, &ss, 1e-6, 1e-13, &format!("{a}"));
    }
    // non-inflexional: a > 2: roots (0, a−2, a+2), m = 4/(2+a), φ ≡ 0 (ERRATA B12)
    for a in [2.5f64, 4.0] {
        let rod = Rod::new(0.0f64, 0.0, a).unwrap();
        let c = rod.constants();
        assert_eq!((c.u1, c.u2, c.u3), (0.0, a - 2.0, a + 2.0));
        assert!((c.m - 4.0 / (2.0 + a)).abs() < 1e-16);
        for s in grid(&rod, 3.0, 23) {
            let p = rod.cylindrical(s).unwrap();
            assert_eq!(p.phi, Some(0.0));
        }
    }
}

#[test]
fn continuity_and_quasi_periodicity() {
    for &(l, t, a) in &[(0.3f64, 0.2, 1.5), (0.5, 0.25, 1.0), (0.8, 0.4801, 1.2)] {
        let rod = Rod::new(l, t, a).unwrap();
        let c = rod.constants();
        let sp = c.s_per.unwrap();
        for k in [0.5, 1.5, -2.5, 100.5] {
            let s = k * sp;
            let d = 1e-9 * sp;
            let p1 = rod.position(s - d).unwrap();
            let p2 = rod.position(s + d).unwrap();
            assert!(
                norm(sub(p1, p2)) < 3.0 * d + 1e-12,
                "jump at {k} periods: {p1:?} {p2:?}"
            );
        }
        // z(s + k s_per) = z(s) + k z_per
        let zp = c.z_per.unwrap();
        for k in [1.0, 7.0, -3.0, 1000.0] {
            let s = 0.3 * sp;
            let z0 = rod.position(s).unwrap()[2];
            let z1 = rod.position(s + k * sp).unwrap()[2];
            assert!((z1 - z0 - k * zp).abs() < 1e-13 * (k.abs() * sp).max(1.0));
        }
    }
}

#[test]
fn domain_bounds() {
    assert_eq!(a_low(0.0f64, 0.3).unwrap(), -2.0);
    assert_eq!(a_min(0.0f64, 0.0).unwrap(), -2.0);
    assert_eq!(a_min(1.0f64, -1.0).unwrap(), -2.0);
    assert_eq!(a_min(3.0f64, 3.0).unwrap(), 2.0);
    assert_eq!(a_min(1.0f64, 1.0).unwrap(), 1.0);
    // generic: a_min is a helix; just below is out of the domain with the bound reported
    for (l, t) in [(0.7f64, 0.3), (-1.2, 2.0), (0.1, -3.0), (2.5, 1.0)] {
        let am = a_min(l, t).unwrap();
        let rod = Rod::new(l, t, am).unwrap();
        assert!(
            rod.constants().m < 1e-6,
            "{l} {t} {am} {:?}",
            rod.constants()
        );
        match Rod::new(l, t, am - 1e-6 * am.abs().max(1.0)) {
            Err(DomainError::BelowMinimum { a_min }) => assert_eq!(a_min, am),
            other => panic!("{l} {t}: {other:?}"),
        }
    }
    assert!(matches!(
        Rod::new(f64::NAN, 0.0, 1.0),
        Err(DomainError::NotFinite)
    ));
    let rod = Rod::new(0.3f64, 0.2, 1.5).unwrap();
    assert!(rod.position(f64::INFINITY).is_err());
}

#[test]
fn constructors_round_trip() {
    // envelope: the four rods have roots (u1k, (ρH−ρG)², (ρH+ρG)²)
    let (rh, rg, a) = (1.2f64, 0.5, 1.85);
    let list = elastica::envelope_params(rh, rg, a).unwrap();
    let mut found = 0;
    for (k, e) in list.iter().enumerate() {
        if let Some((l, t, a)) = *e {
            found += 1;
            let rod = Rod::new(l, t, a).unwrap();
            let c = rod.constants();
            assert!((c.u2 - (rh - rg).powi(2)).abs() < 1e-12, "k={k} {c:?}");
            assert!((c.u3 - (rh + rg).powi(2)).abs() < 1e-12, "k={k} {c:?}");
            let rod2 = Rod::from_envelope(rh, rg, a, k as u8 + 1).unwrap();
            let p1 = rod.position(3.7).unwrap();
            let p2 = rod2.position(3.7).unwrap();
            assert!(norm(sub(p1, p2)) < 1e-12, "{p1:?} {p2:?}");
        }
    }
    assert!(found >= 2);
    // z-parameters
    let rod = Rod::new(0.3f64, 0.2, 1.5).unwrap();
    let c = rod.constants();
    let (z1, z2, z3) = ((1.5 - c.u3) / 2.0, (1.5 - c.u2) / 2.0, (1.5 - c.u1) / 2.0);
    let (l, t, a) = elastica::z_params(z1, z2, z3, 1.0, 1.0).unwrap();
    assert!((l - 0.3).abs() < 1e-14 && (t - 0.2).abs() < 1e-14 && (a - 1.5).abs() < 1e-14);
    let rz = Rod::from_z(z1, z2, z3, 1.0, 1.0).unwrap();
    assert!(norm(sub(rz.position(5.0).unwrap(), rod.position(5.0).unwrap())) < 1e-13);
    // roots
    let br = elastica::roots_params(c.u1, c.u2, c.u3).unwrap();
    let idx = br
        .iter()
        .position(|&(l, t, a)| {
            (l - 0.3).abs() < 1e-10 && (t - 0.2).abs() < 1e-10 && (a - 1.5).abs() < 1e-10
        })
        .expect("branch");
    let rr = Rod::from_roots(c.u1, c.u2, c.u3, idx).unwrap();
    assert!(norm(sub(rr.position(5.0).unwrap(), rod.position(5.0).unwrap())) < 1e-12);
}

#[test]
fn f32_agrees_with_f64() {
    for &(l, t, a) in &[
        (0.3f32, 0.2, 1.5),
        (0.5, 0.25, 1.0),
        (0.0, 0.0, 0.5),
        (0.6, 0.6, 2.0),
    ] {
        let r32 = Rod::new(l, t, a).unwrap();
        let r64 = Rod::new(l as f64, t as f64, a as f64).unwrap();
        for i in 0..40 {
            let s = -30.0 + 1.53 * i as f32;
            let p = r32.sample(s, Want::ALL).unwrap();
            let q = r64.sample(s as f64, Want::ALL).unwrap();
            let d = norm(sub(p.position.map(|x| x as f64), q.position));
            assert!(
                d < 64.0 * f32::EPSILON as f64 * (s.abs() as f64).max(1.0),
                "{l} {t} {a} s={s}: {d:e}"
            );
        }
    }
}

#[test]
fn batch_matches_single() {
    let rod = Rod::new(0.3f64, 0.2, 1.5).unwrap();
    let mut out = [[0.0; 3]; 16];
    rod.positions_grid(-2.0, 0.5, &mut out).unwrap();
    // the grid steps by addition theorems (module grid): equal to the per-point path within
    // the position budget 32 eps·max(1, |s|, √u3), not bitwise
    let sq3 = rod.constants().u3.sqrt();
    for (i, o) in out.iter().enumerate() {
        let s = -2.0 + 0.5 * i as f64;
        let d = norm(sub(*o, rod.position(s).unwrap()));
        assert!(
            d <= 32.0 * f64::EPSILON * s.abs().max(1.0).max(sq3),
            "k={i}: {d:e}"
        );
    }
    let v = rod.positions_grid_vec::<8>(0.0, 1.0, 20).unwrap();
    assert_eq!(v.len(), 8);
    let ss = [0.1, 0.2];
    let mut o2 = [[0.0; 3]; 1];
    assert!(rod.positions_into(&ss, &mut o2).is_err());
}
