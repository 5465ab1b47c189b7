//! K(m) and E(m) at the seams of their piecewise polynomials (kernels/elliptic/src/
//! complete_tables.rs): every multiple of 1/64 in [−1, 1) and the m_c switch at 6/64, each
//! approached within a few ulps from both sides, from m and from m_c (m_c = 1 − s, which for
//! the negative side s = −k/64 is 1 + k/64), in f64 and f32, against the MPFR AGM references
//! (`host_tests::mp_elliptic`). Budget: 2 ulps (issue 2).
//!
//! `cargo test -p host-tests --test elliptic_complete_pieces -- --nocapture`
use elastica_elliptic as ell;
use elastica_real::Real;
use host_tests::mp_elliptic as mp;
use host_tests::stats::Stats;
use host_tests::ulp::ulp_error;

const BUDGET: f64 = 2.0;

/// Points of precision T at and within 4 ulps of each seam: the multiples s = k/64 of [0, 1)
/// (read as m, and as m_c for the seams 1 − s), the negative side s = −k/64, k = 1..=64 (as m),
/// and its m_c = 1 + k/64 (as m_c). Returns (points read as m, points read as m_c).
fn seam_points<T: Real>() -> (Vec<f64>, Vec<f64>) {
    let mut pos = Vec::new();
    let mut neg = Vec::new();
    let mut neg_mc = Vec::new();
    for k in 0..64u32 {
        around::<T>(k as f64 / 64.0, &mut pos);
        around::<T>(-((k + 1) as f64) / 64.0, &mut neg);
        around::<T>(1.0 + (k + 1) as f64 / 64.0, &mut neg_mc);
    }
    let m_pts = pos
        .iter()
        .copied()
        .filter(|&x| (0.0..1.0).contains(&x))
        .chain(neg.iter().copied().filter(|&x| x < 0.0))
        .collect();
    let mc_pts = pos
        .iter()
        .copied()
        .filter(|&x| x >= 0.0)
        .chain(neg_mc.iter().copied().filter(|&x| x > 1.0))
        .collect();
    (m_pts, mc_pts)
}

/// s (rounded to T) and the 4 points of T above and below it.
fn around<T: Real>(s: f64, out: &mut Vec<f64>) {
    let s = T::c(s);
    let mut up = s;
    let mut dn = s;
    out.push(s.to_f64());
    for _ in 0..4 {
        up = next_up(up);
        dn = next_dn(dn);
        out.push(up.to_f64());
        out.push(dn.to_f64());
    }
}

/// The next point of T above x (x ≥ 0), or above by at most one ulp (x < 0).
fn next_up<T: Real>(x: T) -> T {
    if x == T::ZERO {
        return T::MIN_POSITIVE;
    }
    if x < T::ZERO {
        return -next_dn(-x);
    }
    x + x.abs() * T::EPS * T::c(0.5) * T::c(1.0 + 1e-3)
}

/// The next point of T below x (x > 0; at or below the smallest normal: −1, filtered out), or
/// below by at most one ulp (x < 0).
fn next_dn<T: Real>(x: T) -> T {
    if x < T::ZERO {
        return -next_up(-x);
    }
    if x <= T::MIN_POSITIVE {
        return -T::ONE;
    }
    x - x.abs() * T::EPS * T::c(0.25) * T::c(1.0 + 1e-3)
}

fn seams<T: Real>() {
    let (m_pts, mc_pts) = seam_points::<T>();
    let mut worst = Vec::new();
    for (name, use_mc, is_e) in [
        ("ellip_k(m)", false, false),
        ("ellip_e(m)", false, true),
        ("ellip_k_mc(m_c)", true, false),
        ("ellip_e_mc(m_c)", true, true),
    ] {
        let mut errs = Vec::new();
        let mut bad = (0.0f64, 0.0f64);
        for &x in if use_mc { &mc_pts } else { &m_pts } {
            let xt = T::c(x);
            let (got, r) = match (use_mc, is_e) {
                (false, false) => (ell::ellip_k(xt), mp::ellip_k(x)),
                (false, true) => (ell::ellip_e(xt), mp::ellip_e(x)),
                (true, false) => (ell::ellip_k_mc(xt), mp::ellip_k_mc(x)),
                (true, true) => (ell::ellip_e_mc(xt), mp::ellip_e_mc(x)),
            };
            let e = ulp_error::<T>(got.unwrap_or(T::nan()), &r);
            if e > bad.0 {
                bad = (e, x);
            }
            errs.push(e);
        }
        let st = Stats::of(&errs);
        st.nonempty(name);
        println!(
            "{name} {} seams: n={} max={:.3} p99={:.3} mean={:.3} (worst at {:e})",
            if T::MANTISSA_DIGITS > 24 {
                "f64"
            } else {
                "f32"
            },
            errs.len(),
            st.max,
            st.p99,
            st.mean,
            bad.1
        );
        worst.push((name, st.max, bad.1));
    }
    for (name, max, at) in worst {
        assert!(max <= BUDGET, "{name}: {max} ulp at {at:e} > {BUDGET}");
    }
}

host_tests::both_precisions!(seams);
