//! Quick in-crate checks: identities, m = 0 and m = 1 limits, the two series agreeing at
//! m = 1/2, periodicity, and the fixed-m path being the same code as the one-shot calls.
use super::*;
use elastica_real::Format;
use param::Kind;

fn ident<T: Real>(u: T, mc: T, tol: f64) {
    let p = JacobiParam::new(mc).unwrap();
    let j = p.sncndn(u);
    let m = p.m();
    let e1 = (j.sn * j.sn + j.cn * j.cn - T::ONE).abs().to_f64();
    let e2 = (j.dn * j.dn + m * j.sn * j.sn - T::ONE).abs().to_f64();
    let eps = T::EPS.to_f64();
    assert!(e1 <= tol * eps, "sn²+cn² u={u:?} mc={mc:?} err={e1:e}");
    assert!(e2 <= tol * eps, "dn²+m sn² u={u:?} mc={mc:?} err={e2:e}");
    assert!(
        j.dn >= T::ZERO && j.sn.abs() <= T::ONE && j.cn.abs() <= T::ONE,
        "range u={u:?} mc={mc:?} {j:?}"
    );
}

#[test]
fn identities() {
    let mcs = [
        1.0, 0.9, 0.7, 0.5, 0.4999, 0.3, 0.1, 1e-3, 1e-8, 1e-16, 1e-300, 0.0,
    ];
    let us = [
        0.0, 1e-300, 1e-8, 0.1, 0.7, 1.0, 1.7, 2.5, 3.3, 7.0, 19.9, -4.2, 50.0, 1234.5,
    ];
    for &mc in &mcs {
        for &u in &us {
            ident::<f64>(u, mc, 6.0);
            ident::<f32>(u as f32, mc as f32, 6.0);
        }
    }
}

#[test]
fn m_zero_is_sin_cos() {
    for i in 0..200 {
        let u = -30.0 + 0.3137 * i as f64;
        let j = jacobi_sncndn(u, 0.0).unwrap();
        let (s, c) = u.sin_cos();
        assert!(
            (j.sn - s).abs() <= 3e-16 && (j.cn - c).abs() <= 3e-16,
            "{u}"
        );
        assert_eq!(j.dn, 1.0);
        assert!((jacobi_am(u, 0.0).unwrap() - u).abs() <= 4e-15 * u.abs().max(1.0));
        assert!((jacobi_epsilon(u, 0.0).unwrap() - u).abs() <= 4e-15 * u.abs().max(1.0));
    }
}

#[test]
fn m_one_is_tanh_sech() {
    for i in 0..200 {
        let u = -40.0 + 0.41 * i as f64;
        let j = jacobi_sncndn(u, 1.0).unwrap();
        assert!((j.sn - u.tanh()).abs() <= 3e-16);
        let sech = 1.0 / u.cosh();
        assert!((j.cn - sech).abs() <= 4e-16 * sech && j.cn == j.dn, "{u}");
    }
}

/// Both series are valid at m = 1/2: forcing each on the same points must agree.
#[test]
fn branches_agree_at_half() {
    let mut t = JacobiParam::<f64>::new(0.5).unwrap();
    assert_eq!(t.kind, Kind::Trig);
    // m_c just below 1/2 takes the hyperbolic series; give the trigonometric one the same m.
    let h = JacobiParam::<f64>::new(0.5 - 1e-16).unwrap();
    assert_eq!(h.kind, Kind::Hyp);
    t.m = h.m;
    for i in 0..400 {
        let u = -10.0 + 0.05 * i as f64;
        let a = t.sncndn(u);
        let b = h.sncndn(u);
        assert!((a.sn - b.sn).abs() < 6e-16, "sn {u} {} {}", a.sn, b.sn);
        assert!((a.cn - b.cn).abs() < 6e-16, "cn {u} {} {}", a.cn, b.cn);
        assert!((a.dn - b.dn).abs() < 6e-16, "dn {u} {} {}", a.dn, b.dn);
        let ea = t.epsilon(u);
        let eb = h.epsilon(u);
        assert!(
            (ea - eb).abs() < 4e-15 * ea.abs().max(1.0),
            "eps {u} {ea} {eb}"
        );
        let aa = t.am(u);
        let ab = h.am(u);
        assert!(
            (aa - ab).abs() < 4e-15 * aa.abs().max(1.0),
            "am {u} {aa} {ab}"
        );
    }
}

#[test]
fn periodicity_and_parity() {
    for &mc in &[0.8f64, 0.2, 1e-6] {
        let p = JacobiParam::new(mc).unwrap();
        let k = p.quarter_period();
        for i in 0..50 {
            let u = -1.0 + 0.0731 * i as f64;
            let a = p.sncndn(u);
            let b = p.sncndn(u + 4.0 * k);
            let c = p.sncndn(-u);
            let d = p.sncndn(u + 2.0 * k);
            let tol = 1e-13;
            assert!((a.sn - b.sn).abs() < tol && (a.cn - b.cn).abs() < tol);
            assert!((a.sn + c.sn).abs() < 1e-16 && a.cn == c.cn && a.dn == c.dn);
            assert!((a.sn + d.sn).abs() < tol && (a.cn + d.cn).abs() < tol);
            assert!((a.dn - d.dn).abs() < tol);
            let e2k = p.epsilon(u + 2.0 * k) - p.epsilon(u);
            assert!((e2k - 2.0 * p.ellip_e()).abs() < 1e-13, "{mc} {u}");
        }
    }
}

#[test]
fn errors_and_raw() {
    assert_eq!(jacobi_sncndn(f64::NAN, 0.5), Err(Error::NotFinite));
    assert_eq!(jacobi_sncndn(f64::INFINITY, 0.5), Err(Error::NotFinite));
    assert_eq!(jacobi_sncndn(1.0, f64::NAN), Err(Error::NotFinite));
    assert_eq!(jacobi_sncndn(1.0, f64::NEG_INFINITY), Err(Error::NotFinite));
    assert_eq!(jacobi_am(1.0f32, f32::INFINITY), Err(Error::NotFinite));
    // The m_c forms and JacobiParam keep m ∈ [0, 1].
    assert_eq!(jacobi_sncndn_mc(1.0f32, -1e-30), Err(Error::Domain));
    assert_eq!(JacobiParam::from_m(2.0f64), Err(Error::Domain));
    assert_eq!(JacobiParam::new(1.5f32), Err(Error::Domain));
    assert_eq!(
        jacobi_epsilon(f32::NEG_INFINITY, 0.5),
        Err(Error::NotFinite)
    );
    // The fixed-m path and the one-shot calls are the same evaluation; for m > 1/2 the
    // one-shot takes π/(2K′) from the nome instead of the AGM: within a few ulps.
    let ulps = |a: f64, b: f64| ((a - b).abs() / (f64::EPSILON * a.abs().max(b.abs()))).round();
    for &mc in &[0.9f64, 0.3, 1e-12] {
        let p = JacobiParam::new(mc).unwrap();
        for i in 0..20 {
            let u = 0.77 * i as f64 - 5.0;
            let (a, b) = (p.sncndn(u), jacobi_sncndn_mc(u, mc).unwrap());
            assert_eq!(b, sncndn_mc(u, mc));
            if mc >= 0.5 {
                assert_eq!(a, b);
            }
            for (x, y) in [(a.sn, b.sn), (a.cn, b.cn), (a.dn, b.dn)] {
                assert!(
                    ulps(x, y) <= 4.0 || (x - y).abs() <= 4e-16,
                    "{mc} {u} {a:?} {b:?}"
                );
            }
        }
    }
    // Huge u: bounded, finite.
    let j = jacobi_sncndn(1e300f64, 0.7).unwrap();
    assert!(j.sn.abs() <= 1.0 && j.cn.abs() <= 1.0 && j.dn.is_finite());
}

/// m > 1 and m < 0 (DLMF 22.17): the identities sn² + cn² = 1, dn² + m sn² = 1, the signs and
/// ranges, and finite results out to |m| = 1e300 and |u| = 1e300.
fn outside_unit<T: Real>() {
    let ms = [
        1.0 + 1e-7,
        1.5,
        2.0,
        17.0,
        1e6,
        1e30,
        -1e-9,
        -0.5,
        -2.0,
        -300.0,
        -1e12,
        -2.266_886_125_671_319e23,
        -1e30,
    ];
    let us = [0.0, 1e-20, 0.3, 1.5, -2.7, 4.0, 11.0, 400.0, -1e6, 1e30];
    let eps = T::EPS.to_f64();
    for &m in &ms {
        let mt = T::c(m);
        for &u in &us {
            let ut = T::c(u);
            let j = jacobi_sncndn(ut, mt).unwrap();
            let a = jacobi_am(ut, mt).unwrap();
            let e = jacobi_epsilon(ut, mt).unwrap();
            assert!(
                j.sn.is_finite() && j.cn.is_finite() && j.dn.is_finite(),
                "{u} {m}"
            );
            // ε(1e30 | −1e12) ≈ 5e41 overflows f32: infinite then, never NaN.
            assert!(a.is_finite() && !e.is_nan(), "{u} {m} {a:?} {e:?}");
            // sn² + cn² = 1 at every point, also where √|m|·u has lost the phase (the
            // low-order correction turns (sn, cn) as a rotation: at m = −2.3e23, u = 4 the
            // first-order form was 400 eps off, with dn = 1.3e9)
            let (s, c, d) = (j.sn.to_f64(), j.cn.to_f64(), j.dn.to_f64());
            assert!((s * s + c * c - 1.0).abs() <= 8.0 * eps, "{u} {m} {j:?}");
            if u.abs() > 1e5 || m.abs() > 1e5 {
                continue;
            }
            let mm = mt.to_f64();
            assert!(
                (d * d + mm * s * s - 1.0).abs() <= 8.0 * eps * (1.0 - mm).max(1.0),
                "{u} {m} {j:?}"
            );
            if m > 1.0 {
                assert!(c >= 0.0 && a.to_f64().abs() <= core::f64::consts::FRAC_PI_2);
            } else {
                assert!(d >= 1.0 - 2.0 * eps);
            }
            // am′ = dn > 0 for m < 0, so am has the sign of u; ε grows with u.
            assert!(e.to_f64() * u >= 0.0, "{u} {m} {e:?}");
        }
    }
    // elastica ellip's probes: sn(0.5|2) and sn(1.5|−2) (mpmath `ellipfun` values).
    let j = jacobi_sncndn(T::c(0.5), T::c(2.0)).unwrap();
    assert!((j.sn.to_f64() - 0.444_984_963_168_363_7).abs() < 8.0 * eps);
    let j = jacobi_sncndn(T::c(1.5), T::c(-2.0)).unwrap();
    assert!((j.sn.to_f64() - 0.852_485_104_635_653_1).abs() < 8.0 * eps);
}

#[test]
fn outside_unit_f64() {
    outside_unit::<f64>();
}

#[test]
fn outside_unit_f32() {
    outside_unit::<f32>();
}

/// The largest difference (ulps of the full value) between `p.sncndn` and `full`, the same fast
/// path with all its terms, at 50 points of u over two periods.
fn ulps_from_full<T: Real>(p: &JacobiParam<T>, full: fn(&JacobiParam<T>, T) -> SnCnDn<T>) -> f64 {
    let k = p.quarter_period().to_f64();
    let mut worst = 0.0f64;
    for j in 0..50 {
        let u = T::c(-2.0 * k + 4.0 * k * j as f64 / 49.0 + 1e-3);
        let a = p.sncndn(u);
        let b = full(p, u);
        for (x, y) in [(a.sn, b.sn), (a.cn, b.cn), (a.dn, b.dn)] {
            let d = (x - y).abs().to_f64() / (y.abs().to_f64() * T::EPS.to_f64());
            worst = worst.max(d);
        }
    }
    worst
}

/// The per-m term count of the hyperbolic fast path drops only terms below ε/32: the
/// truncated evaluation agrees with all three terms to within a fraction of an ulp.
fn truncation_harmless<T: Real>() {
    let mut worst = 0.0f64;
    let mut levels = [false; 4];
    for i in 0..80 {
        // m_c from 0.49 down to 1e-30 (f64) / 1e-12 (f32): linear, then log-spaced.
        let lo = match T::FORMAT {
            Format::Binary32 => -12.0,
            Format::Binary64 => -30.0,
        };
        let mc = if i < 20 {
            T::c(0.49 - 0.02 * i as f64)
        } else {
            T::c(0.1 * 10f64.powf(lo * (i - 20) as f64 / 59.0))
        };
        let p = JacobiParam::new(mc).unwrap();
        if p.kind != Kind::Hyp {
            continue;
        }
        levels[usize::from(p.nterms)] = true;
        worst = worst.max(ulps_from_full(&p, fast::hyp::<T, 3>));
    }
    // f32 never needs the y³ terms (p^7.5 ≤ e^(−7.5π) is below its ε/32).
    let f64p = T::FORMAT == Format::Binary64;
    assert!(levels[1] && levels[2] && levels[3] == f64p, "{levels:?}");
    assert!(worst <= 1.0, "truncated vs full: {worst} ulp");
}

/// The same for the trigonometric fast path (m ≤ 1/2) against all six nome powers.
fn trig_truncation_harmless<T: Real>() {
    let mut worst = 0.0f64;
    let mut levels = [false; 7];
    for i in 0..60 {
        // m from 0.5 down to 1e-12, log-spaced.
        let m = 0.5 * 10f64.powf(-12.0 * i as f64 / 59.0);
        let p = JacobiParam::from_m(T::c(m)).unwrap();
        levels[usize::from(p.nterms)] = true;
        worst = worst.max(ulps_from_full(&p, fast::trig::<T, 6>));
    }
    assert!(levels[2] && levels[3], "{levels:?}");
    assert!(worst <= 1.0, "truncated vs full: {worst} ulp");
}

#[test]
fn trig_truncation_is_harmless() {
    trig_truncation_harmless::<f64>();
    trig_truncation_harmless::<f32>();
}

#[test]
fn hyp_truncation_harmless() {
    truncation_harmless::<f64>();
    truncation_harmless::<f32>();
}

/// Large |u| below the period-fraction guard (2^(p−2)·K): the low word of v = πu/(2K) is no
/// longer tiny there, and a first-order rotation by it broke sn² + cn² = 1 (fuzz: 3e-6 at
/// u = 48960 in f32, 7e-9 at u = 1e12 in f64).
#[test]
fn identities_at_large_u() {
    let mcs = [0.5, 0.7, 0.9, 1.0, 1e-3];
    for &mc in &mcs {
        for k in 0..40 {
            // u from 1e3 to 1e15 (f64), 1e3 to 1e6 (f32): 2^(p−2)·K is beyond both.
            let u64v =
                1e3 * 10f64.powf(12.0 * (k as f64) / 39.0) * if k % 2 == 0 { 1.0 } else { -1.0 };
            ident(u64v, mc, 8.0);
            let u32v = (1e3 * 10f64.powf(3.0 * (k as f64) / 39.0)) as f32;
            ident(u32v + 0.37, mc as f32, 8.0);
        }
    }
    ident(-1_002_007_458_816.0f64, 0.5, 8.0);
    ident(48960.0f32, 0.5, 8.0);
    ident(-266_400.0f32, 0.5, 8.0);
}

/// Random finite (u, m) over the whole exponent range, both signs: never NaN; sn, cn in
/// [−1, 1]; dn in [0, 1] for m ∈ [0, 1], in [−1, 1] for m > 1 (dn(u|m) = cn(√m u | 1/m)),
/// finite and ≥ 1 for m < 0; am finite, ε not NaN (it may overflow for m < 0).
fn no_nan_anywhere<T: Real>(bits_of: impl Fn(u64) -> T) {
    let mut s = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        s
    };
    let one = 1.0 + 4.0 * T::EPS.to_f64();
    for _ in 0..40_000 {
        let u = bits_of(next());
        let m = bits_of(next());
        if !u.is_finite() || !m.is_finite() {
            continue;
        }
        let j = jacobi_sncndn(u, m).unwrap();
        let (sn, cn, dn) = (j.sn.to_f64(), j.cn.to_f64(), j.dn.to_f64());
        assert!(sn.abs() <= one && cn.abs() <= one, "{u:?} {m:?} {j:?}");
        let mm = m.to_f64();
        let dn_ok = if mm < 0.0 {
            dn >= 1.0 - 4.0 * T::EPS.to_f64() && dn.is_finite()
        } else if mm > 1.0 {
            dn.abs() <= one
        } else {
            (0.0..=one).contains(&dn)
        };
        assert!(dn_ok, "{u:?} {m:?} {j:?}");
        assert!(jacobi_am(u, m).unwrap().is_finite(), "{u:?} {m:?}");
        assert!(!jacobi_epsilon(u, m).unwrap().is_nan(), "{u:?} {m:?}");
    }
}

#[test]
fn no_nan_anywhere_f64() {
    no_nan_anywhere::<f64>(f64::from_bits);
}

#[test]
fn no_nan_anywhere_f32() {
    no_nan_anywhere::<f32>(|b| f32::from_bits((b >> 32) as u32));
}
