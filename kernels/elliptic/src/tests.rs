//! In-crate unit tests: special values, identities, symmetry, homogeneity, iteration caps.
//! (The precision tests against MPFR are in `host-tests/tests/elliptic_*.rs`.)
#![allow(
    clippy::unwrap_used,
    clippy::indexing_slicing,
    clippy::needless_range_loop
)]
extern crate std;
use crate::*;
use elastica_real::{Precision, Real};

fn rel<T: Real>(a: T, b: T) -> f64 {
    let (a, b) = (a.to_f64(), b.to_f64());
    if a == b {
        0.0
    } else {
        ((a - b) / b).abs()
    }
}
#[track_caller]
fn close64(a: f64, b: f64, ulps: f64) {
    let r = rel(a, b) / f64::EPSILON;
    assert!(
        r <= ulps,
        "{a:e} vs {b:e}: {r} eps ({})",
        std::panic::Location::caller()
    );
}
#[track_caller]
fn close32(a: f32, b: f64, ulps: f64) {
    let r = ((a as f64 - b) / b).abs() / (f32::EPSILON as f64);
    assert!(r <= ulps, "{a:e} vs {b:e}: {r} eps32");
}

// Carlson (1995) Table 1-style reference values (from MPFR / DLMF examples).
#[test]
fn carlson_special_values() {
    use core::f64::consts::{FRAC_PI_2, LN_2, PI};
    // (value, reference, budget in ulps)
    let f64_cases: [(Result<f64>, f64, f64); 14] = [
        (carlson_rf(1.0, 2.0, 0.0), 1.3110287771460599052, 2.0),
        (carlson_rf(2.0, 3.0, 4.0), 0.58408284167715170570, 2.0),
        (carlson_rf(0.0, 1.0, 1.0), FRAC_PI_2, 2.0),
        (carlson_rc(0.0, 0.25), PI, 2.0),
        (carlson_rc(2.25, 2.0), LN_2, 2.0),
        (carlson_rc(0.25, -2.0), LN_2 / 3.0, 2.0),
        (carlson_rd(0.0, 2.0, 1.0), 1.7972103521033883112, 3.0),
        (carlson_rd(2.0, 3.0, 4.0), 0.16510527294261053349, 3.0),
        (carlson_rj(0.0, 1.0, 2.0, 3.0), 0.77688623778582332014, 4.0),
        (carlson_rj(2.0, 3.0, 4.0, 5.0), 0.14297579667156753833, 4.0),
        (carlson_rj(2.0, 3.0, 4.0, -0.5), 0.24723819703051564902, 8.0),
        (carlson_rj(1.0, 2.0, 3.0, -0.5), 0.20722001115871859006, 8.0),
        (
            carlson_rj(0.2, 1.3, 4.0, -7.0),
            -0.25547769588562164470,
            8.0,
        ),
        (carlson_rf(0.5, 0.5, 0.5), core::f64::consts::SQRT_2, 2.0),
    ];
    for (got, want, ulps) in f64_cases {
        close64(got.unwrap(), want, ulps);
    }
    let f32_cases: [(Result<f32>, f64, f64); 3] = [
        (carlson_rf(2.0f32, 3.0, 4.0), 0.58408284167715170570, 2.0),
        (
            carlson_rj(2.0f32, 3.0, 4.0, 5.0),
            0.14297579667156753833,
            4.0,
        ),
        (carlson_rd(2.0f32, 3.0, 4.0), 0.16510527294261053349, 3.0),
    ];
    for (got, want, ulps) in f32_cases {
        close32(got.unwrap(), want, ulps);
    }
}

#[test]
fn carlson_errors() {
    assert_eq!(carlson_rf(f64::NAN, 1.0, 1.0), Err(Error::NotFinite));
    assert_eq!(carlson_rf(0.0, 0.0, 1.0), Ok(f64::INFINITY));
    assert_eq!(carlson_rf(-1.0, 0.0, 1.0), Err(Error::Domain));
    assert_eq!(carlson_rd(1.0, 1.0, 0.0), Ok(f64::INFINITY));
    assert_eq!(carlson_rj(1.0, 1.0, 1.0, 0.0), Ok(f64::INFINITY));
    assert_eq!(carlson_rc(1.0, 0.0), Ok(f64::INFINITY));
    assert_eq!(carlson_rc(f32::INFINITY, 1.0), Err(Error::NotFinite));
}

#[test]
fn carlson_symmetry_homogeneity() {
    let (x, y, z, p) = (0.3f64, 1.7, 4.1, 0.9);
    let r = carlson_rf(x, y, z).unwrap();
    for (a, b, c) in [(y, z, x), (z, x, y), (y, x, z)] {
        close64(carlson_rf(a, b, c).unwrap(), r, 2.0);
    }
    let j = carlson_rj(x, y, z, p).unwrap();
    close64(carlson_rj(z, x, y, p).unwrap(), j, 4.0);
    // exact power-of-4 scaling path vs. unscaled: bit-identical homogeneity
    for k in [-250, -100, -30, 30, 300, 480] {
        let l = 4f64.powi(k);
        assert_eq!(carlson_rf(l * x, l * y, l * z).unwrap(), r * 2f64.powi(-k));
        close64(
            carlson_rj(l * x, l * y, l * z, l * p).unwrap(),
            j * 8f64.powi(-k),
            4.0,
        );
        close64(
            carlson_rd(l * x, l * y, l * z).unwrap(),
            carlson_rd(x, y, z).unwrap() * 8f64.powi(-k),
            4.0,
        );
    }
    // non-power-of-4 λ: R_F(λx) = λ^(-1/2) R_F(x)
    let l = 3.7f64;
    close64(carlson_rf(l * x, l * y, l * z).unwrap() * l.sqrt(), r, 4.0);
    // DLMF 19.21.7: R_D(x,y,z) + R_D(y,z,x) + R_D(z,x,y) = 3/√(xyz)
    let s =
        carlson_rd(x, y, z).unwrap() + carlson_rd(y, z, x).unwrap() + carlson_rd(z, x, y).unwrap();
    close64(s, 3.0 / (x * y * z).sqrt(), 6.0);
    // R_J(x,y,z,z) = R_D(x,y,z); R_F(x,y,y) = R_C(x,y)
    close64(
        carlson_rj(x, y, z, z).unwrap(),
        carlson_rd(x, y, z).unwrap(),
        4.0,
    );
    close64(carlson_rf(x, y, y).unwrap(), carlson_rc(x, y).unwrap(), 3.0);
    close64(carlson_rf(z, y, y).unwrap(), carlson_rc(z, y).unwrap(), 3.0);
}

/// The triples (a, b, c) of `set`, in order, with at most one zero and c ≠ 0 (the arguments
/// of finite R_F, R_D).
fn carlson_triples<T: Real>(set: &[T]) -> std::vec::Vec<(T, T, T)> {
    let mut v = std::vec::Vec::new();
    for &a in set {
        for &b in set {
            for &c in set {
                let zeros = [a, b, c].iter().filter(|&&x| x == T::ZERO).count();
                if zeros <= 1 && c != T::ZERO {
                    v.push((a, b, c));
                }
            }
        }
    }
    v
}

#[test]
fn carlson_extremes_and_iteration_caps() {
    // widely different magnitudes: R_F(0, y, z), z ≫ y: ln(16 z/y)/(2√z)
    let v = carlson_rf(1e-300, 1.0, 1e300).unwrap();
    let asym = (16e300f64.ln()) / (2.0 * 1e150);
    close64(v, asym, 4.0);
    assert!(carlson_rf(1e-300f64, 1e-300, 1e300).unwrap().is_finite());
    assert!(carlson_rf(5e-324f64, 1.0, f64::MAX).unwrap().is_finite());
    assert!(carlson_rf(0.0f32, 1e-45, f32::MAX).unwrap().is_finite());
    assert!(carlson_rd(1e300f64, 1e300, 1e-300).unwrap().is_finite());
    // R_D(x,y,z) ≈ 3/√(xyz) for z ≪ x, y
    close64(carlson_rd(1.0f64, 1.0, 1e-200).unwrap(), 3e100, 1e6);
    let j = carlson_rj(1.0f64, 2.0, 3.0, 1e-290).unwrap();
    assert!(j.is_finite() && j > 0.0);
    // R_J(x,y,z,p) for p → 0: ≈ 3/(2√(xyz)) (ln(1/p) + const); check the slope in ln p
    let j2 = carlson_rj(1.0f64, 2.0, 3.0, 1e-280).unwrap();
    close64((j - j2) / (10f64.ln() * 10.0), 1.5 / 6f64.sqrt(), 1e3);
    // iteration caps are never hit with room to spare
    let big = [
        0.0,
        5e-324,
        1e-300,
        1e-150,
        1.0,
        1e150,
        1e300,
        f64::MAX / 8.0,
    ];
    let mut worst = [0u32; 3];
    for (a, b, c) in carlson_triples(&big) {
        let w = [
            crate::carlson_rf::rf_n(a, b, c).1,
            crate::carlson_rd::rd_n(a, b, c).1,
            crate::carlson_rj::rj_pos_n(a, b, c, b.max(1e-300))
                .1
                .max(crate::carlson_rj::rj_pos_n(b, c, 1.0, a.max(1e-300)).1),
        ];
        // R_D, R_J with two arguments ≪ 2^-2000 × the largest are outside the
        // documented range (no scaling holds them); only R_F has a limit form there.
        let hopeless = (a == 0.0 || a == 5e-324 || b == 0.0 || b == 5e-324)
            && (c == 0.0 || c == 5e-324 || a == 5e-324 || b == 5e-324)
            && (a.max(b).max(c) > 1e200);
        let w = if hopeless { [w[0], 0, 0] } else { w };
        if w.iter().any(|&v| v > 16) {
            std::println!("slow: {a:e} {b:e} {c:e}: {w:?}");
        }
        for i in 0..3 {
            worst[i] = worst[i].max(w[i]);
        }
        let v = crate::raw::carlson_rf(a, b, c);
        assert!(!v.is_nan(), "rf({a:e},{b:e},{c:e})");
        assert!(
            !crate::raw::carlson_rd(a, b, c).is_nan(),
            "rd({a:e},{b:e},{c:e})"
        );
    }
    let lin64 = crate::carlson_rj::rj_pos_n(1.0f64, 1.0, 1.0, 1.15e18).1;
    let lin64b = crate::carlson_rj::rj_pos_n(0.0f64, 1e-300, 1.0, 1.15e18).1;
    worst[2] = worst[2].max(lin64).max(lin64b);
    std::println!("worst duplication counts f64 (rf, rd, rj): {worst:?}");
    assert!(worst.iter().all(|&w| w < f64::CARLSON_ITERS), "{worst:?}");
    let big32 = [0.0f32, 1e-45, 1e-38, 1e-20, 1.0, 1e20, f32::MAX / 8.0];
    let mut worst = [0u32; 3];
    for (a, b, c) in carlson_triples(&big32) {
        worst[0] = worst[0].max(crate::carlson_rf::rf_n(a, b, c).1);
        let tiny = |v: f32| v == 0.0 || v == 1e-45;
        let hopeless =
            (tiny(a) as u8 + tiny(b) as u8 + tiny(c) as u8) >= 2 && a.max(b).max(c) >= 1e20;
        if hopeless {
            continue;
        }
        worst[1] = worst[1].max(crate::carlson_rd::rd_n(a, b, c).1);
        worst[2] = worst[2].max(
            crate::carlson_rj::rj_pos_n(a, b, c, b.max(1e-38))
                .1
                .max(crate::carlson_rj::rj_pos_n(b, c, 1.0, a.max(1e-38)).1),
        );
    }
    // p ≫ x, y, z just below the asymptotic threshold: the linear worst case of R_J
    let lin32 = crate::carlson_rj::rj_pos_n(1.0f32, 1.0, 1.0, 2.6e8).1;
    worst[2] = worst[2].max(lin32);
    std::println!("worst duplication counts f32 (rf, rd, rj): {worst:?}");
    assert!(worst.iter().all(|&w| w < f32::CARLSON_ITERS), "{worst:?}");
}

#[test]
fn complete_special_values_and_legendre_relation() {
    close64(ellip_k(0.0).unwrap(), core::f64::consts::FRAC_PI_2, 1.0);
    close64(ellip_e(0.0).unwrap(), core::f64::consts::FRAC_PI_2, 1.0);
    assert_eq!(ellip_k(1.0f64).unwrap(), f64::INFINITY);
    assert_eq!(ellip_k(1.0f32).unwrap(), f32::INFINITY);
    assert_eq!(ellip_e(1.0f64).unwrap(), 1.0);
    assert_eq!(ellip_k(1.5f64), Err(Error::Domain));
    assert_eq!(ellip_e(f64::NAN), Err(Error::NotFinite));
    close64(ellip_k(0.5).unwrap(), 1.8540746773013719184, 2.0);
    close64(ellip_e(0.5).unwrap(), 1.3506438810476755025, 2.0);
    close64(ellip_k(-1.0).unwrap(), 1.3110287771460599052, 2.0);
    close64(ellip_e(-1.0).unwrap(), 1.9100988945138560089, 2.0);
    close64(ellip_k(0.99).unwrap(), 3.6956373629898742386, 2.0);
    close64(ellip_e(0.99).unwrap(), 1.0159935450252239278, 2.0);
    close64(ellip_k_mc(1e-20).unwrap(), 24.412145291060347, 2.0);
    // Legendre's relation E K' + E' K − K K' = π/2 (DLMF 19.7.1)
    for &m in &[0.01f64, 0.1, 0.3, 0.5, 0.7, 0.9, 0.999] {
        let (k, e) = (ellip_k(m).unwrap(), ellip_e(m).unwrap());
        let (kp, ep) = (ellip_k_mc(m).unwrap(), ellip_e_mc(m).unwrap());
        close64(e * kp + ep * k - k * kp, core::f64::consts::FRAC_PI_2, 16.0);
    }
    // imaginary modulus transformation K(m) = K(-m/(1-m))/√(1-m)
    for &m in &[-0.5f64, -3.0, -1e3, -1e10, -1e300] {
        let mc = 1.0 - m;
        close64(
            ellip_k(m).unwrap(),
            ellip_k_mc(1.0 / mc).unwrap() / mc.sqrt(),
            4.0,
        );
        close64(
            ellip_e(m).unwrap(),
            ellip_e_mc(1.0 / mc).unwrap() * mc.sqrt(),
            4.0,
        );
    }
    // AGM
    close64(agm(1.0, 2.0).unwrap(), 1.4567910310469068692, 2.0);
    close64(
        agm(1.0, 1e-10).unwrap() * 2.0 * ellip_k_mc(1e-20).unwrap(),
        core::f64::consts::PI,
        4.0,
    );
    close64(
        agm(1.0, 0.01).unwrap() * 2.0 * ellip_k_mc(1e-4).unwrap(),
        core::f64::consts::PI,
        4.0,
    );
    close64(
        agm(1.0f64, 1e-300).unwrap(),
        core::f64::consts::PI / (2.0 * (4e300f64).ln()),
        4.0,
    );
    assert!(agm(1.0f64, 1e-320).unwrap() > 0.0);
    // f32
    close32(ellip_k(0.5f32).unwrap(), 1.8540746773013719184, 2.0);
    close32(ellip_e(0.5f32).unwrap(), 1.3506438810476755025, 2.0);
    close32(ellip_e(0.99f32).unwrap(), 1.0159935450252239278, 2.0);
}

/// Composite Gauss–Legendre quadrature in f64 (independent of Carlson), for moderate
/// parameters where the integrands are smooth.
fn quad(f: impl Fn(f64) -> f64, a: f64, b: f64) -> f64 {
    const X: [f64; 5] = [
        0.0,
        0.5384693101056831,
        -0.5384693101056831,
        0.9061798459386640,
        -0.9061798459386640,
    ];
    const W: [f64; 5] = [
        0.5688888888888889,
        0.4786286704993665,
        0.4786286704993665,
        0.2369268850561891,
        0.2369268850561891,
    ];
    let n = 400;
    let h = (b - a) / n as f64;
    // Kahan-compensated sum so the reference carries ~1 ulp, not √N ulps
    let (mut s, mut comp) = (0.0f64, 0.0f64);
    for i in 0..n {
        let c = a + (i as f64 + 0.5) * h;
        for (x, w) in X.iter().zip(W.iter()) {
            let y = w * f(c + 0.5 * h * x) - comp;
            let t = s + y;
            comp = (t - s) - y;
            s = t;
        }
    }
    s * 0.5 * h
}

#[test]
fn legendre_vs_quadrature() {
    for &m in &[-5.0f64, -0.5, 0.0, 0.3, 0.8, 0.95] {
        for &phi in &[0.2f64, 0.9, 1.4, 1.5, 2.5, -4.0, 10.0] {
            let d = |t: f64| (1.0 - m * t.sin().powi(2)).sqrt();
            close64(
                ellip_f(phi, m).unwrap(),
                quad(|t| 1.0 / d(t), 0.0, phi),
                8.0,
            );
            close64(ellip_einc(phi, m).unwrap(), quad(d, 0.0, phi), 8.0);
            for &n in &[-30.0f64, -2.0, -0.3, 0.4, 0.9] {
                let q = quad(|t| 1.0 / ((1.0 - n * t.sin().powi(2)) * d(t)), 0.0, phi);
                close64(ellip_piinc(n, phi, m).unwrap(), q, 16.0);
            }
        }
    }
}

#[test]
fn legendre_identities() {
    let pi = core::f64::consts::PI;
    for &m in &[-2.0f64, 0.0, 0.5, 0.9, 1.0] {
        let e = ellip_e(m).unwrap();
        // E(kπ) = 2kE
        for k in [1.0f64, 2.0, 7.0, -3.0, 1000.0] {
            close64(ellip_einc(k * pi, m).unwrap(), 2.0 * k * e, 4.0);
        }
        if m < 1.0 {
            let kk = ellip_k(m).unwrap();
            close64(
                ellip_f(5.0 * pi + 0.3, m).unwrap(),
                10.0 * kk + ellip_f(0.3, m).unwrap(),
                4.0,
            );
        }
    }
    // F(φ|1) = atanh(sin φ), E(φ|1) = sin φ
    close64(ellip_f(1.2f64, 1.0).unwrap(), 1.2f64.sin().atanh(), 4.0);
    close64(ellip_einc(1.2f64, 1.0).unwrap(), 1.2f64.sin(), 2.0);
    assert_eq!(ellip_f(2.0f64, 1.0).unwrap(), f64::INFINITY);
    // Π(0) = F, diagonal Π(m|m) = E/m_c, Π(n>1) = K − Π(m/n)
    for &m in &[0.1f64, 0.5, 0.9] {
        close64(
            ellip_pi(m, m).unwrap(),
            ellip_e(m).unwrap() / (1.0 - m),
            4.0,
        );
        for &n in &[1.5f64, 3.0, 100.0, 1e8] {
            // the right side cancels: compare in units of ε·K
            let kk = ellip_k(m).unwrap();
            let d = ellip_pi(n, m).unwrap() - (kk - ellip_pi(m / n, m).unwrap());
            assert!(d.abs() <= 8.0 * f64::EPSILON * kk, "n={n} m={m} d={d:e}");
        }
        for &n in &[-1e6f64, -50.0, -2.0, -0.7] {
            // complete limit of the incomplete transformation
            let a = ellip_pi(n, m).unwrap();
            let b = ellip_piinc(n, core::f64::consts::FRAC_PI_2, m).unwrap();
            close64(a, b, 8.0);
        }
    }
    // principal value of the incomplete Π matches reduction by π
    let (n, m) = (2.5f64, 0.4);
    let c = ellip_pi(n, m).unwrap();
    close64(
        ellip_piinc(n, 1.3 + pi, m).unwrap(),
        2.0 * c + ellip_piinc(n, 1.3, m).unwrap(),
        64.0,
    );
    // pv: Π(n; φ|m) for n sin²φ > 1 vs. the direct form on the other side of the singularity
    // (continuity of the pv away from the pole)
    let a = ellip_piinc(2.0f64, 1.2, 0.3).unwrap();
    close64(a, 0.33371544757141202, 64.0); // mpmath re(ellippi(2, 1.2, 0.3))
    assert_eq!(ellip_pi(1.0f64, 0.5), Ok(f64::INFINITY));
    assert_eq!(ellip_piinc(1.0f64, 2.0, 0.5), Ok(f64::INFINITY));
    // f32 sanity
    close32(ellip_f(1.0f32, 0.5).unwrap(), 1.0832167728451688, 4.0);
    close32(ellip_einc(1.0f32, 0.5).unwrap(), 0.92732988362444007, 4.0);
    close32(
        ellip_piinc(0.3f32, 1.0, 0.5).unwrap(),
        1.1923254369345582,
        8.0,
    );
}

/// Π(n; φ|m) next to its pole with a tiny φ: 1 − n sin²φ = nφ⁴/3 (n φ² = 1 exactly) is formed
/// from the sine's low word, whose product with sin φ alone underflows (f32: 9e-56): the value
/// stays finite and agrees with f64 (the fuzz finding Π(2^90; 2^-45 | 1.07e-14), which was +∞
/// in f32).
#[test]
fn piinc_pole_tiny_phi() {
    for j in [45i32, 40, 30] {
        let (n, phi) = (2f64.powi(2 * j), 2f64.powi(-j));
        let v64 = ellip_piinc(n, phi, 1.07e-14).unwrap();
        let v32 = ellip_piinc(n as f32, phi as f32, 1.07e-14).unwrap();
        assert!(v32.is_finite() && v64.is_finite(), "{j}: {v32} {v64}");
        assert!(rel(f64::from(v32), v64) < 1e-4, "{j}: {v32} {v64}");
    }
}

/// R_D with two tiny arguments against one at the top of the scaling's range, where the scaling
/// exponent comes out 0 (the largest argument at its cap): the limit 3/(√l √z (√s + √z)),
/// relative error O(√(max(s, z)/l)) < ε^1.5 (the fuzz finding R_D(6.7e-313, 1.4e193, 5e-324),
/// which was NaN).
fn rd_two_tiny<T: Real>(ls: &[f64], smalls: &[f64]) {
    for &l in ls {
        for &s in smalls {
            for &z in smalls.iter().filter(|&&z| z > 0.0) {
                let (lt, st, zt) = (T::c(l), T::c(s), T::c(z));
                let v = carlson_rd(st, lt, zt).unwrap();
                let lim = ((T::THREE / lt.sqrt()) / zt.sqrt()) / (st.sqrt() + zt.sqrt());
                assert!(v.is_finite() && v > T::ZERO, "{s:e} {l:e} {z:e}: {v:?}");
                assert!(
                    rel(v, lim) < 8.0 * T::EPS.to_f64(),
                    "{s:e} {l:e} {z:e}: {v:?} {lim:?}"
                );
            }
        }
    }
}

#[test]
fn rd_two_tiny_at_the_cap() {
    rd_two_tiny::<f64>(
        &[1.434189034522293e193, 2f64.powi(641), 2f64.powi(643), 1e250],
        &[0.0, 5e-324, 1e-320, 6.74659157834e-313, 1e-300],
    );
    rd_two_tiny::<f32>(
        &[2f32.powi(70) as f64, 2f32.powi(75) as f64, 1e30],
        &[0.0, 1.4e-45, 1e-42, 1e-39],
    );
}

/// R_J principal values whose z + q overflows, with one argument zero and one subnormal: the
/// 1/4 scaling must not flush the subnormal into a second zero (the pole), which gave NaN (the
/// fuzz finding f32 R_J(3e-45, 0, 2.6e38, −2.5e38)); the true value underflows to −0 there.
#[test]
fn rj_pv_overflow_with_zero_and_subnormal() {
    let f32s = [
        (3e-45f32, 0.0f32, 2.561_139_6e38f32, -2.542_178_6e38f32),
        (0.0, 1.4e-45, 3.0e38, -3.0e38),
        (1.4e-45, 0.0, 3.0e38, -1.0e38),
    ];
    for (x, y, z, p) in f32s {
        let v = carlson_rj(x, y, z, p).unwrap();
        assert!(!v.is_nan() && v <= 0.0, "{x:e} {y:e} {z:e} {p:e}: {v}");
    }
    for (x, y, z, p) in [
        (5e-324f64, 0.0, 1.7e308, -1.7e308),
        (0.0, 1e-320, 1.0e308, -1.5e308),
    ] {
        let v = carlson_rj(x, y, z, p).unwrap();
        assert!(!v.is_nan() && v <= 0.0, "{x:e} {y:e} {z:e} {p:e}: {v}");
    }
}

/// R_J with p next to the largest finite value and p/max(x, y, z) above the far-p pivot's
/// threshold: the pivot's R_C(ab/c, pq/c) has pq/c > p, which overflowed and made NaN (the
/// fuzz finding f32 R_J(1, −0, 7.07e36, 3.39e38)). 0 ≤ R_J ≤ 3R_F(x, y, z)/p, as
/// 1/(t + p) ≤ 1/p under the integral (DLMF 19.16.2); the values underflow to 0 here.
fn rj_huge_p<T: Real>() {
    for pf in [1.0, 0.999, 0.5] {
        let p = T::MAX * T::c(pf);
        for ratio in [17.0, 47.9, 1e3, 1e6] {
            let c = p / T::c(ratio);
            for (x, y) in [(1.0, 0.0), (0.0, 0.0), (1.0, 1.0), (0.5, 1e-3)] {
                let (x, y) = (c * T::c(x), T::c(y));
                let v = carlson_rj(x, y, c, p).unwrap();
                let f = carlson_rf(x, y, c).unwrap();
                let bound = T::THREE * (f / p) * (T::ONE + T::c(4.0) * T::EPS);
                assert!(v >= T::ZERO && v <= bound, "{x:e} {y:e} {c:e} {p:e}: {v:e}");
                let v = carlson_rj(T::ONE, -T::ZERO, c, p).unwrap();
                assert!(v >= T::ZERO && !v.is_nan(), "1 -0 {c:e} {p:e}: {v:e}");
            }
        }
    }
}

#[test]
fn rj_huge_p_f32_f64() {
    rj_huge_p::<f32>();
    rj_huge_p::<f64>();
}

/// Π(n; φ|m) for n < −1/2 at the edge m sin²φ = 1 of the m > 1 domain, where Δ² may round to
/// 0 and X = sin φ cos φ/Δ is infinite (the fuzz finding f32 Π(−2; −1.14e-13 | 7.7e25) was
/// NaN): finite, with φ's sign, and |Π| ≤ |F(φ|m)| (1/(1 − n sin²θ) ≤ 1 under the integral).
fn piinc_negative_n_domain_edge<T: Real>() {
    for phi in [-1.136_868_4e-13, 1e-13, 3e-7, 1e-3, -0.3] {
        let phi = T::c(phi);
        let s = phi.sin();
        let m0 = T::ONE / (s * s);
        for j in -4i32..=4 {
            let m = m0 * (T::ONE + T::from_i32(j) * T::EPS);
            for n in [-0.75, -2.0, -1e3, -1e30] {
                let n = T::c(n);
                let (Ok(v), Ok(f)) = (ellip_piinc(n, phi, m), ellip_f(phi, m)) else {
                    continue;
                };
                let bound = f.abs() * (T::ONE + T::c(4.0) * T::EPS);
                assert!(
                    v.is_finite() && v.signum() == phi.signum() && v.abs() <= bound,
                    "{n:e} {phi:e} {m:e}: {v:e} (F {f:e})"
                );
            }
        }
    }
}

#[test]
fn piinc_negative_n_domain_edge_f32_f64() {
    piinc_negative_n_domain_edge::<f32>();
    piinc_negative_n_domain_edge::<f64>();
}

/// Π(n; ±0|m) = ±0 for any n and m, also where n and m are near the largest finite values and
/// the transformations' quotients overflow (the fuzz finding f32 Π(−2.6e38; −0 | 2.6e38),
/// which was NaN).
#[test]
fn piinc_zero_amplitude() {
    for (n, m) in [
        (-2.559_791_2e38f32, 2.562_126_1e38f32),
        (3e38, -3e38),
        (0.5, 0.5),
    ] {
        for phi in [0.0f32, -0.0] {
            let v = ellip_piinc(n, phi, m).unwrap();
            assert!(
                v == 0.0 && v.is_sign_negative() == phi.is_sign_negative(),
                "{n} {m} {v}"
            );
        }
    }
    for (n, m) in [(-1e308f64, 1e308), (1e308, -1e308)] {
        let v = ellip_piinc(n, -0.0, m).unwrap();
        assert!(v == 0.0 && v.is_sign_negative(), "{n} {m} {v}");
    }
}

/// Π(n; φ|1) for |φ| > π/2 passes the pole of K(1) at π/2: ±∞ with the sign of (1 − n)φ, for
/// n on both sides of 1 and amplitudes up to the largest reductions (the fuzz finding f64
/// Π(1.000122; −5.06e14 | 1) was NaN: 2kΠ(n|1) + Π(n; r|1) formed ∞ − ∞). Below π/2 the value
/// stays finite.
fn piinc_unit_m_past_the_pole<T: Real>() {
    let one = T::ONE;
    for n in [1.0001220703125, 1.5, 3.0, 0.5, 0.0, -2.0, 0.999] {
        let n = T::c(n);
        let sign = if n < one { one } else { -one };
        for phi in [1.6, 2.0, 3.2, 10.0, 1e6, -5.064_499_918_860_507e14, 1e30] {
            for phi in [T::c(phi), -T::c(phi)] {
                let v = ellip_piinc(n, phi, one).unwrap();
                assert!(
                    v.is_infinite() && v.signum() == sign * phi.signum(),
                    "Π({n:e}; {phi:e} | 1) = {v:e}"
                );
            }
        }
        let v = ellip_piinc(n, T::c(1.0), one).unwrap();
        assert!(v.is_finite(), "Π({n:e}; 1 | 1) = {v:e}");
    }
}

#[test]
fn piinc_unit_m_past_the_pole_f32_f64() {
    piinc_unit_m_past_the_pole::<f32>();
    piinc_unit_m_past_the_pole::<f64>();
}
