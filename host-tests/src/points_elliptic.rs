//! Deterministic point sets for the elliptic-integral precision tests, and the harness that
//! measures a kernel on them against the `mp_elliptic` references.
//!
//! Every set is generated for one precision `T`: each input is representable in `T` (generated
//! in `f64`, then rounded to `T`), and the reference is computed at exactly those inputs. Seeds
//! are fixed per set, so every run measures the same points. The sets cover each function's
//! domain uniformly and then its hard corners: m → 1 (1 − m from 1e-1 to 1e-16, as exact m_c
//! where the function takes m_c), n → 1, φ → π/2 and kπ, tiny m, φ over 1e3 periods, negative m
//! and n, the diagonal n = m, Carlson arguments over 1e-300..1e300 (f32: 1e-37..1e37), one zero
//! argument, p ≈ x, y, z, p down to 1e-290, and the peers' published failures.
#![allow(clippy::indexing_slicing)]

use crate::rng::{log_space, Rng};
use crate::stats::Stats;
use crate::ulp::ulp_error;
use elastica_real::Real;
use rug::Float;
use std::f64::consts::{FRAC_PI_2, PI};
use std::fmt::Debug;

/// Points per set in f64 in the elliptic precision tests (`elliptic_carlson`,
/// `elliptic_complete`, `elliptic_legendre`); their long sweeps take 20× as many.
pub const N64: usize = 300;
/// Points per set in f32 in the same tests (see [`N64`]).
pub const N32: usize = 150;

/// A named point set. `pv` marks sets whose budget is the principal-value one (n > 1).
#[derive(Clone, Debug)]
pub struct Set<P> {
    /// Short name printed in the report line.
    pub name: &'static str,
    /// The points (inputs representable in the precision the set was made for).
    pub pts: Vec<P>,
    /// Principal-value (or n > 1) set: measured against the principal-value budget.
    pub pv: bool,
}

/// A set measured against the ordinary budget.
pub fn set<P>(name: &'static str, pts: Vec<P>) -> Set<P> {
    Set {
        name,
        pts,
        pv: false,
    }
}

/// A set measured against the principal-value budget.
pub fn pv_set<P>(name: &'static str, pts: Vec<P>) -> Set<P> {
    Set {
        name,
        pts,
        pv: true,
    }
}

pub use crate::{prec_name, rt};

fn is_f32<T: Real>() -> bool {
    T::MANTISSA_DIGITS == 24
}

/// Extreme magnitudes for Carlson arguments in `T`: (1e-300, 1e300) in f64, (1e-37, 1e37) in f32.
pub fn wide<T: Real>() -> (f64, f64) {
    if is_f32::<T>() {
        (1e-37, 1e37)
    } else {
        (1e-300, 1e300)
    }
}

/// Smallest 1 − m reachable as an input m in `T` (1e-16 in f64, 1.2e-7 in f32).
fn min_delta<T: Real>() -> f64 {
    if is_f32::<T>() {
        1.2e-7
    } else {
        1e-16
    }
}

/// δ values log-spaced from 1e-1 to `lo`, deterministic.
fn deltas(n: usize, lo: f64) -> Vec<f64> {
    log_space(1e-1, lo, n)
}

fn signed(r: &mut Rng) -> f64 {
    if r.unit() < 0.5 {
        -1.0
    } else {
        1.0
    }
}

/// The points `point(x, r)` for each x of `xs`, drawing from the generator seeded with `seed`.
fn drawn<X, P>(
    seed: u64,
    xs: impl IntoIterator<Item = X>,
    mut point: impl FnMut(X, &mut Rng) -> P,
) -> Vec<P> {
    let mut r = Rng::new(seed);
    xs.into_iter().map(|x| point(x, &mut r)).collect()
}

/// A parameter m near 1 (1 − m ∈ [lo, 1e-1] log-uniform) or uniform in [−1, 1), mixed.
fn m_near1<T: Real>(r: &mut Rng) -> f64 {
    rt::<T>(1.0 - r.log_uniform(min_delta::<T>(), 1e-1))
}

// ---------------------------------------------------------------------------------------------
// Complete integrals.

/// Sets of m for K(m), E(m).
pub fn complete_m<T: Real>(n: usize) -> Vec<Set<f64>> {
    let uniform = drawn(0x4b01, 0..n, |_, r| rt::<T>(r.uniform(-1.0, 1.0)));
    let near1 = deltas(n, min_delta::<T>())
        .into_iter()
        .map(|d| rt::<T>(1.0 - d))
        .collect();
    let (tiny, _) = wide::<T>();
    let tiny_m = drawn(0x4b02, 0..n, |_, r| {
        rt::<T>(signed(r) * r.log_uniform(tiny, 1e-3))
    });
    let big = if is_f32::<T>() { 1e30 } else { 1e300 };
    let neg_m = drawn(0x4b03, 0..n, |_, r| rt::<T>(-r.log_uniform(1.0, big)));
    vec![
        set("uniform", uniform),
        set("m->1", near1),
        set("tiny_m", tiny_m),
        set("neg_m", neg_m),
    ]
}

/// Sets of m_c (exact binary inputs) for K, E from m_c.
pub fn complete_mc<T: Real>(n: usize) -> Vec<Set<f64>> {
    let (tiny, _) = wide::<T>();
    let mc_1e16 = log_space(1e-1, 1e-16, n).into_iter().map(rt::<T>).collect();
    let mc_tiny = drawn(0x4c01, 0..n, |_, r| rt::<T>(r.log_uniform(tiny, 1e-16)));
    let mc_uniform = drawn(0x4c02, 0..n, |_, r| rt::<T>(r.uniform(0.0, 2.0)));
    vec![
        set("mc:1e-1..1e-16", mc_1e16),
        set("mc:tiny", mc_tiny),
        set("mc:uniform", mc_uniform),
    ]
}

/// Sets of (n, m) for Π(n|m). n > 1 sets are principal values.
pub fn complete_pi<T: Real>(npts: usize) -> Vec<Set<(f64, f64)>> {
    let uniform = drawn(0x5001, 0..npts, |_, r| {
        (rt::<T>(r.uniform(-1.0, 1.0)), rt::<T>(r.uniform(-1.0, 1.0)))
    });
    let n1 = drawn(0x5002, deltas(npts, min_delta::<T>()), |d, r| {
        (rt::<T>(1.0 - d), rt::<T>(r.uniform(-1.0, 1.0)))
    });
    let m1 = drawn(0x5003, 0..npts, |_, r| {
        (rt::<T>(r.uniform(-1.0, 1.0)), m_near1::<T>(r))
    });
    let diag = drawn(0x5004, 0..npts, |i, r| {
        let m = if i % 2 == 0 {
            rt::<T>(r.uniform(-1.0, 1.0))
        } else {
            m_near1::<T>(r)
        };
        (m, m)
    });
    let neg_n = drawn(0x5005, 0..npts, |_, r| {
        (
            rt::<T>(-r.log_uniform(1e-3, 1e10)),
            rt::<T>(r.uniform(-1.0, 1.0)),
        )
    });
    let pv = drawn(0x5006, 0..npts, |_, r| {
        (
            rt::<T>(r.log_uniform(1.001, 1e6)),
            rt::<T>(r.uniform(-1.0, 1.0)),
        )
    });
    let pv_n1 = drawn(0x5007, deltas(npts, min_delta::<T>() * 2.0), |d, r| {
        (rt::<T>(1.0 + d), rt::<T>(r.uniform(-1.0, 1.0)))
    });
    vec![
        set("uniform", uniform),
        set("n->1", n1),
        set("m->1", m1),
        set("n=m", diag),
        set("neg_n", neg_n),
        pv_set("pv:n>1", pv),
        pv_set("pv:n->1+", pv_n1),
    ]
}

/// Sets of (n_c, m_c) (exact binary inputs) for Π from complementary parameters; n_c < 0 is a
/// principal value.
pub fn complete_pi_c<T: Real>(npts: usize) -> Vec<Set<(f64, f64)>> {
    let nc0 = drawn(0x5101, log_space(1e-1, 1e-16, npts), |nc, r| {
        (rt::<T>(nc), rt::<T>(r.uniform(0.0, 2.0)))
    });
    let mc0 = drawn(0x5102, log_space(1e-1, 1e-16, npts), |mc, r| {
        (rt::<T>(r.uniform(0.0, 2.0)), rt::<T>(mc))
    });
    let both = drawn(0x5103, 0..npts, |_, r| {
        (
            rt::<T>(r.log_uniform(1e-16, 1e-1)),
            rt::<T>(r.log_uniform(1e-16, 1e-1)),
        )
    });
    let diag = drawn(0x5104, 0..npts, |_, r| {
        let mc = rt::<T>(r.log_uniform(1e-16, 1.0));
        (mc, mc)
    });
    let pv = drawn(0x5105, 0..npts, |_, r| {
        (
            rt::<T>(-r.log_uniform(1e-16, 1e3)),
            rt::<T>(r.log_uniform(1e-16, 2.0)),
        )
    });
    vec![
        set("nc:1e-1..1e-16", nc0),
        set("mc:1e-1..1e-16", mc0),
        set("nc,mc->0", both),
        set("nc=mc", diag),
        pv_set("pv:nc<0", pv),
    ]
}

// ---------------------------------------------------------------------------------------------
// Incomplete integrals.

/// Sets of (φ, m) for F(φ|m) and E(φ|m).
pub fn incomplete_phi_m<T: Real>(n: usize) -> Vec<Set<(f64, f64)>> {
    let uniform = drawn(0x6001, 0..n, |_, r| {
        (
            rt::<T>(r.uniform(-2.0 * PI, 2.0 * PI)),
            rt::<T>(r.uniform(-1.0, 1.0)),
        )
    });
    let m1 = drawn(0x6002, deltas(n, min_delta::<T>()), |d, r| {
        (rt::<T>(r.uniform(0.0, FRAC_PI_2)), rt::<T>(1.0 - d))
    });
    // φ → π/2 (and odd multiples), from below and above, with m in [0.5, 1) and m → 1.
    let half = drawn(0x6003, 0..n, |i, r| {
        let k = (2 * (i % 4) + 1) as f64;
        let e = signed(r) * r.log_uniform(min_delta::<T>(), 1e-1);
        let m = if i % 2 == 0 {
            rt::<T>(r.uniform(0.5, 1.0))
        } else {
            m_near1::<T>(r)
        };
        (rt::<T>(rt::<T>(k * FRAC_PI_2) + e), m)
    });
    // φ = kπ (as rounded) and kπ ± δ: E(φ) at kπ, where peers lose the period term.
    let kpi = drawn(0x6004, 0..n, |i, r| {
        let k = (1 + i % 50) as f64 * signed(r);
        let base = rt::<T>(k * PI);
        let phi = if i % 3 == 0 {
            base
        } else {
            rt::<T>(base + signed(r) * r.log_uniform(1e-16, 1e-2))
        };
        (phi, rt::<T>(r.uniform(-1.0, 1.0)))
    });
    let (tiny, _) = wide::<T>();
    let tiny_m = drawn(0x6005, 0..n, |_, r| {
        (
            rt::<T>(r.uniform(-2.0 * PI, 2.0 * PI)),
            rt::<T>(signed(r) * r.log_uniform(tiny, 1e-3)),
        )
    });
    let large = drawn(0x6006, 0..n, |_, r| {
        (
            rt::<T>(signed(r) * r.uniform(0.0, 1e3 * PI)),
            rt::<T>(r.uniform(-1.0, 1.0)),
        )
    });
    let neg = drawn(0x6007, 0..n, |_, r| {
        (
            rt::<T>(r.uniform(-PI, PI)),
            rt::<T>(-r.log_uniform(1e-2, 1e10)),
        )
    });
    // Peers' failure: scipy's ellipeinc jumps under a 1e-14 change of φ near multiples of π/2.
    let mut jumps = Vec::new();
    let step = if is_f32::<T>() { 2e-7 } else { 1e-14 };
    for k in 1..=4 {
        for m in [0.5, 0.9, 0.99, 1.0 - 1e-6, 1.0 - 1e-10] {
            for j in -3i32..=3 {
                let phi = rt::<T>(k as f64 * FRAC_PI_2) + j as f64 * step;
                jumps.push((rt::<T>(phi), rt::<T>(m)));
            }
        }
    }
    vec![
        set("uniform", uniform),
        set("m->1", m1),
        set("phi->(2k+1)pi/2", half),
        set("phi=kpi", kpi),
        set("tiny_m", tiny_m),
        set("large_phi", large),
        set("neg_m", neg),
        set("peer:ellipeinc_jumps", jumps),
    ]
}

/// Sets of (n, φ, m) for Π(n;φ|m). `pv` sets have n > 1 (principal value when n sin²φ > 1).
pub fn incomplete_pi<T: Real>(npts: usize) -> Vec<Set<(f64, f64, f64)>> {
    let uniform = drawn(0x7001, 0..npts, |_, r| {
        (
            rt::<T>(r.uniform(-1.0, 1.0)),
            rt::<T>(r.uniform(-PI, PI)),
            rt::<T>(r.uniform(-1.0, 1.0)),
        )
    });
    let n1 = drawn(0x7002, deltas(npts, min_delta::<T>()), |d, r| {
        (
            rt::<T>(1.0 - d),
            rt::<T>(r.uniform(0.0, PI)),
            rt::<T>(r.uniform(-1.0, 1.0)),
        )
    });
    let m1 = drawn(0x7003, 0..npts, |_, r| {
        (
            rt::<T>(r.uniform(-1.0, 1.0)),
            rt::<T>(r.uniform(0.0, FRAC_PI_2)),
            m_near1::<T>(r),
        )
    });
    // The hardest corner: n → 1 and m → 1 with φ → π/2.
    let corner = drawn(0x7004, 0..npts, |_, r| {
        let e = r.log_uniform(min_delta::<T>(), 1e-1);
        (
            rt::<T>(1.0 - r.log_uniform(min_delta::<T>(), 1e-1)),
            rt::<T>(FRAC_PI_2 - e),
            m_near1::<T>(r),
        )
    });
    let diag = drawn(0x7005, 0..npts, |i, r| {
        let m = if i % 2 == 0 {
            rt::<T>(r.uniform(-1.0, 1.0))
        } else {
            m_near1::<T>(r)
        };
        (m, rt::<T>(r.uniform(-PI, PI)), m)
    });
    let neg_n = drawn(0x7006, 0..npts, |_, r| {
        (
            rt::<T>(-r.log_uniform(1e-3, 1e10)),
            rt::<T>(r.uniform(-PI, PI)),
            rt::<T>(r.uniform(-1.0, 1.0)),
        )
    });
    let large = drawn(0x7007, 0..npts, |_, r| {
        (
            rt::<T>(r.uniform(-1.0, 0.99)),
            rt::<T>(signed(r) * r.uniform(0.0, 1e3 * PI)),
            rt::<T>(r.uniform(-1.0, 1.0)),
        )
    });
    let (tiny, _) = wide::<T>();
    let tiny_m = drawn(0x7008, 0..npts, |_, r| {
        (
            rt::<T>(r.uniform(-1.0, 1.0)),
            rt::<T>(r.uniform(-PI, PI)),
            rt::<T>(signed(r) * r.log_uniform(tiny, 1e-3)),
        )
    });
    // Principal values: n sin²φ > 1 on the path (|φ| ≤ π/2 beyond the pole, or |φ| > π/2).
    let pv = drawn(0x7009, 0..npts, |_, r| {
        let n = r.log_uniform(1.01, 1e4);
        let th0 = (1.0 / n.sqrt()).asin();
        let phi = signed(r) * r.uniform(th0 + 1e-3, FRAC_PI_2);
        (rt::<T>(n), rt::<T>(phi), rt::<T>(r.uniform(-1.0, 1.0)))
    });
    let pv_large = drawn(0x700a, 0..npts, |_, r| {
        (
            rt::<T>(r.log_uniform(1.01, 1e4)),
            rt::<T>(signed(r) * r.uniform(FRAC_PI_2, 1e2 * PI)),
            rt::<T>(r.uniform(-1.0, 1.0)),
        )
    });
    // n > 1 but before the pole (an ordinary integral with a large integrand near its end).
    let below = drawn(0x700b, 0..npts, |_, r| {
        let n = r.log_uniform(1.01, 1e4);
        let th0 = (1.0 / n.sqrt()).asin();
        let phi = signed(r) * r.uniform(0.0, th0 * (1.0 - 1e-3));
        (rt::<T>(n), rt::<T>(phi), rt::<T>(r.uniform(-1.0, 1.0)))
    });
    vec![
        set("uniform", uniform),
        set("n->1", n1),
        set("m->1", m1),
        set("n,m->1,phi->pi/2", corner),
        set("n=m", diag),
        set("neg_n", neg_n),
        set("large_phi", large),
        set("tiny_m", tiny_m),
        pv_set("pv:n*sin2>1", pv),
        pv_set("pv:large_phi", pv_large),
        pv_set("n>1:before_pole", below),
    ]
}

/// Whether 1 − m sin²φ ≥ 0 and |φ| ≤ π/2 at the exact inputs (MPFR): the reciprocal-modulus
/// domain of m > 1.
pub fn in_big_m_domain(phi: f64, m: f64) -> bool {
    let p = Float::with_val(crate::PREC, phi);
    let s = Float::with_val(crate::PREC, p.sin_ref());
    let d2 = Float::with_val(crate::PREC, 1) - Float::with_val(crate::PREC, s.square_ref()) * m;
    phi.abs() <= FRAC_PI_2 && !d2.is_sign_negative()
}

/// arcsin(1/√m), the end of the reciprocal-modulus domain (m ≥ 1).
fn theta0(m: f64) -> f64 {
    (1.0 / m.sqrt()).min(1.0).asin()
}

/// Sets of (φ, m) with m > 1, m sin²φ ≤ 1 for F(φ|m), E(φ|m) (the reciprocal-modulus
/// transformation, DLMF 19.7.4): uniform, the seam m = 1 from above (m = 1 + δ, δ down to the
/// smallest step of `T`, with φ uniform and φ → the end of the domain), the seam m sin²φ = 1
/// from below (φ = θ₀(1 − u), u log-uniform down to 1e-16 / 1e-7), and m up to 1e300 / 1e30.
/// Points whose rounding leaves the domain are dropped (checked in MPFR).
pub fn incomplete_big_m<T: Real>(n: usize) -> Vec<Set<(f64, f64)>> {
    let keep = |v: Vec<(f64, f64)>| -> Vec<(f64, f64)> {
        v.into_iter()
            .filter(|&(phi, m)| m > 1.0 && in_big_m_domain(phi, m))
            .collect()
    };
    let uniform = drawn(0x6101, 0..n, |_, r| {
        let m = rt::<T>(r.uniform(1.0, 10.0));
        (rt::<T>(r.uniform(-1.0, 1.0) * theta0(m)), m)
    });
    let m1 = drawn(0x6102, 0..n, |i, r| {
        let m = rt::<T>(1.0 + r.log_uniform(2.0 * min_delta::<T>(), 1e-1));
        let t0 = theta0(m);
        let phi = if i % 2 == 0 {
            r.uniform(0.0, t0)
        } else {
            t0 * (1.0 - r.log_uniform(min_delta::<T>(), 1e-1))
        };
        (rt::<T>(phi), m)
    });
    let seam = drawn(0x6103, 0..n, |_, r| {
        let m = rt::<T>(r.log_uniform(1.0001, 1e4));
        let u = r.log_uniform(min_delta::<T>(), 1e-1);
        (rt::<T>(signed(r) * theta0(m) * (1.0 - u)), m)
    });
    let big = if is_f32::<T>() { 1e30 } else { 1e300 };
    let large = drawn(0x6104, 0..n, |_, r| {
        let m = rt::<T>(r.log_uniform(10.0, big));
        (rt::<T>(r.unit() * theta0(m)), m)
    });
    vec![
        set("m>1:uniform", keep(uniform)),
        set("m->1+", keep(m1)),
        set("m*sin2phi->1-", keep(seam)),
        set("m>>1", keep(large)),
    ]
}

/// Sets of (n, φ, m) with m > 1, m sin²φ ≤ 1 for Π(n; φ|m): n ∈ (−1, 1); n < −1/2 (the
/// N-transformation, n down to −1e6); n > 1 before its pole; principal values n sin²φ > 1
/// (n > m); and the corner m → 1+, φ → the end of the domain.
pub fn incomplete_pi_big_m<T: Real>(npts: usize) -> Vec<Set<(f64, f64, f64)>> {
    let keep = |v: Vec<(f64, f64, f64)>| -> Vec<(f64, f64, f64)> {
        v.into_iter()
            .filter(|&(n, phi, m)| {
                let s2 = phi.sin().powi(2);
                m > 1.0 && in_big_m_domain(phi, m) && (n * s2 - 1.0).abs() > 1e-6
            })
            .collect()
    };
    let uniform = drawn(0x7101, 0..npts, |_, r| {
        let m = rt::<T>(r.uniform(1.0, 10.0));
        let phi = rt::<T>(r.uniform(-1.0, 1.0) * theta0(m));
        (rt::<T>(r.uniform(-1.0, 1.0)), phi, m)
    });
    let neg = drawn(0x7102, 0..npts, |_, r| {
        let m = rt::<T>(r.log_uniform(1.0001, 1e3));
        let phi = rt::<T>(r.uniform(-1.0, 1.0) * theta0(m));
        (rt::<T>(-r.log_uniform(0.5, 1e6)), phi, m)
    });
    let below = drawn(0x7103, 0..npts, |_, r| {
        let m = rt::<T>(r.uniform(1.0, 10.0));
        let t0 = theta0(m);
        let n = r.log_uniform(1.01, 1e4);
        let tn = theta0(n).min(t0);
        (
            rt::<T>(n),
            rt::<T>(signed(r) * r.uniform(0.0, tn * (1.0 - 1e-3))),
            m,
        )
    });
    let pv = drawn(0x7104, 0..npts, |_, r| {
        let m = rt::<T>(r.uniform(1.0, 10.0));
        let t0 = theta0(m);
        let n = m * r.log_uniform(1.01, 1e4);
        let tn = theta0(n);
        let phi = signed(r) * r.uniform(tn * (1.0 + 1e-3), t0);
        (rt::<T>(n), rt::<T>(phi), m)
    });
    let corner = drawn(0x7105, 0..npts, |_, r| {
        let m = rt::<T>(1.0 + r.log_uniform(2.0 * min_delta::<T>(), 1e-1));
        let phi = theta0(m) * (1.0 - r.log_uniform(min_delta::<T>(), 1e-1));
        (rt::<T>(r.uniform(-1.0, 1.0)), rt::<T>(phi), m)
    });
    vec![
        set("m>1:uniform", keep(uniform)),
        set("m>1:n<-1/2", keep(neg)),
        pv_set("m>1:n>1:before_pole", keep(below)),
        pv_set("m>1:pv", keep(pv)),
        set("m->1+,phi->end", keep(corner)),
    ]
}

// ---------------------------------------------------------------------------------------------
// Carlson.

fn wide_val<T: Real>(r: &mut Rng) -> f64 {
    let (lo, hi) = wide::<T>();
    rt::<T>(r.log_uniform(lo, hi))
}

/// `n` points of K coordinates uniform in [0, 10) (seed `seed`).
fn uniform_k<T: Real, const K: usize>(seed: u64, n: usize) -> Vec<[f64; K]> {
    drawn(seed, 0..n, |_, r| {
        [0; K].map(|_| rt::<T>(r.uniform(0.0, 10.0)))
    })
}

/// `n` points of K coordinates log-uniform over [`wide`] (seed `seed`); with `zero_mod = Some(k)`
/// coordinate `i % k` of point i is 0.
fn wide_k<T: Real, const K: usize>(seed: u64, n: usize, zero_mod: Option<usize>) -> Vec<[f64; K]> {
    drawn(seed, 0..n, |i, r| {
        let mut v = [0; K].map(|_| wide_val::<T>(r));
        if let Some(k) = zero_mod {
            if let Some(x) = v.get_mut(i % k) {
                *x = 0.0;
            }
        }
        v
    })
}

/// Two values of an external suite's range, 1e-33..1e31 (exact binary inputs): x log-uniform
/// there, then y log-uniform there too or, where `near`, x(1 ± d) with d log-uniform in
/// [1e-7, 1e-1].
fn suite_pair<T: Real>(r: &mut Rng, near: bool) -> (f64, f64) {
    let x = rt::<T>(r.log_uniform(1e-33, 1e31));
    let y = if near {
        rt::<T>(x * (1.0 + signed(r) * r.log_uniform(1e-7, 1e-1)))
    } else {
        rt::<T>(r.log_uniform(1e-33, 1e31))
    };
    (x, y)
}

/// Sets of (x, y, z) for R_F.
pub fn carlson_rf<T: Real>(n: usize) -> Vec<Set<[f64; 3]>> {
    let uniform = uniform_k::<T, 3>(0x8001, n);
    let widev = wide_k::<T, 3>(0x8002, n, None);
    let zero = wide_k::<T, 3>(0x8003, n, Some(3));
    let near = drawn(0x8004, 0..n, |i, r| {
        let x = rt::<T>(r.log_uniform(1e-3, 1e3));
        let e = r.log_uniform(1e-16, 1e-1);
        let y = rt::<T>(x * (1.0 + signed(r) * e));
        let z = if i % 2 == 0 {
            rt::<T>(x * (1.0 - e))
        } else {
            rt::<T>(r.log_uniform(1e-3, 1e3))
        };
        [x, y, z]
    });
    let (lo, hi) = wide::<T>();
    let peer = vec![
        [lo, 1.0, hi],
        [1.0, lo, hi],
        [hi, 1.0, lo],
        [0.0, lo, hi],
        [lo, lo, hi],
        [lo, hi, hi],
        [0.0, 1.0, hi],
        [0.0, lo, 1.0],
    ];
    // Two equal arguments, R_F(x, y, y) = R_C(x, y), in every position (held-out misses of an
    // external suite with exact binary inputs from 1e-33 to 1e31): x, y log-uniform there,
    // every fourth pair near equal.
    let two_eq = drawn(0x8005, 0..n, |i, r| {
        let (x, y) = suite_pair::<T>(r, i % 4 == 3);
        match i % 3 {
            0 => [x, y, y],
            1 => [y, x, y],
            _ => [y, y, x],
        }
    });
    // One argument far above two equal or close ones (x/y up to 1e31, y, z within 1e±3 and
    // y = z or z/y ∈ (1, 2)): the duplication's longest spread phase, where each step's
    // rounding reaches the result with weight up to 1/2 (2.8 ulp in f64 before its steps
    // carried double words). The worst points are rare: 8× the points of the other sets.
    let one_big = drawn(0x8006, 0..8 * n, |i, r| {
        let y = r.log_uniform(1e-3, 1e3);
        let x = y * 10f64.powf(r.uniform(1.0, 31.0));
        let z = if i % 2 == 0 { y } else { y * (1.0 + r.unit()) };
        let v = [x, y, z].map(rt::<T>);
        [v[i % 3], v[(i + 1) % 3], v[(i + 2) % 3]]
    });
    vec![
        set("uniform", uniform),
        set("wide", widev),
        set("one_zero", zero),
        set("near_equal", near),
        set("peer:rf(1e-300,1,1e300)", peer),
        set("x,y,y", two_eq),
        set("x>>y~z", one_big),
    ]
}

/// Sets of (x, y, z) for R_D (x, y ≥ 0 not both zero, z > 0).
pub fn carlson_rd<T: Real>(n: usize) -> Vec<Set<[f64; 3]>> {
    let uniform = uniform_k::<T, 3>(0x8101, n);
    let widev = wide_k::<T, 3>(0x8102, n, None);
    let zero = wide_k::<T, 3>(0x8103, n, Some(2));
    let zext = drawn(0x8104, 0..n, |_, r| {
        let x = rt::<T>(r.uniform(0.1, 10.0));
        let y = rt::<T>(r.uniform(0.1, 10.0));
        [x, y, wide_val::<T>(r)]
    });
    let near = drawn(0x8105, 0..n, |_, r| {
        let x = rt::<T>(r.log_uniform(1e-3, 1e3));
        let e = r.log_uniform(1e-16, 1e-1);
        [
            x,
            rt::<T>(x * (1.0 + signed(r) * e)),
            rt::<T>(x * (1.0 + signed(r) * e)),
        ]
    });
    // x = y (R_D(x, x, z), an external suite's miss): x, z log-uniform in 1e-33..1e31, every
    // fourth z near x.
    let xx = drawn(0x8106, 0..n, |i, r| {
        let (x, z) = suite_pair::<T>(r, i % 4 == 3);
        [x, x, z]
    });
    // z ≫ x, y: z/x ≈ 1e12..1e20 (held-out miss at z/x ≈ 1e16), x, y within a factor 100.
    let zbig = drawn(0x8107, 0..n, |_, r| {
        let x = rt::<T>(r.log_uniform(1e-3, 1e3));
        let y = rt::<T>(x * r.log_uniform(1e-2, 1e2));
        [x, y, rt::<T>(x * r.log_uniform(1e12, 1e20))]
    });
    vec![
        set("uniform", uniform),
        set("wide", widev),
        set("one_zero", zero),
        set("z_extreme", zext),
        set("near_equal", near),
        set("x=y", xx),
        set("z/x:1e12..1e20", zbig),
    ]
}

/// Sets of (x, y, z, p) for R_J; p < 0 sets are principal values.
pub fn carlson_rj<T: Real>(n: usize) -> Vec<Set<[f64; 4]>> {
    let uniform = uniform_k::<T, 4>(0x8201, n)
        .into_iter()
        .map(|mut v| {
            if v[3] == 0.0 {
                v[3] = 1.0;
            }
            v
        })
        .collect();
    let widev = wide_k::<T, 4>(0x8202, n, None);
    let zero = wide_k::<T, 4>(0x8203, n, Some(3));
    // p ≈ one of x, y, z (and x ≈ y ≈ z ≈ p).
    let near = drawn(0x8204, 0..n, |i, r| {
        let mut v = [0; 3].map(|_| rt::<T>(r.log_uniform(1e-3, 1e3)));
        let e = r.log_uniform(1e-16, 1e-1);
        if i % 4 == 3 {
            v = [v[0]; 3].map(|x| rt::<T>(x * (1.0 + signed(r) * e)));
        }
        let p = rt::<T>(v[i % 3] * (1.0 + signed(r) * e));
        [v[0], v[1], v[2], p]
    });
    // Peers' failure: p down to 1e-290 (f32: 1e-37).
    let (lo, _) = wide::<T>();
    let plo = if is_f32::<T>() { lo } else { 1e-290 };
    let ptiny = drawn(0x8205, 0..n, |_, r| {
        let v = [0; 3].map(|_| rt::<T>(r.uniform(0.1, 10.0)));
        [v[0], v[1], v[2], rt::<T>(r.log_uniform(plo, 1e-10))]
    });
    let pv = drawn(0x8206, 0..n, |_, r| {
        let v = [0; 3].map(|_| rt::<T>(r.uniform(0.0, 10.0)));
        [v[0], v[1], v[2], rt::<T>(-r.uniform(1e-3, 10.0))]
    });
    let pv_wide = drawn(0x8207, 0..n, |_, r| {
        let v = [0; 4].map(|_| wide_val::<T>(r));
        [v[0], v[1], v[2], -v[3]]
    });
    // x, y, z log-uniform within 1e±2 and p/max(x, y, z) log-uniform in [lo, hi]
    let p_over_max = |seed: u64, lo: f64, hi: f64| -> Vec<[f64; 4]> {
        drawn(seed, 0..n, |_, r| {
            let v = [0; 3].map(|_| rt::<T>(r.log_uniform(1e-2, 1e2)));
            let mx = v[0].max(v[1]).max(v[2]);
            [v[0], v[1], v[2], rt::<T>(mx * r.log_uniform(lo, hi))]
        })
    };
    // p ≫ x, y, z: p/max ≈ 1e9..1e14 (held-out misses)
    let pbig = p_over_max(0x8208, 1e9, 1e14);
    // p between and beyond: p/max ≈ 1e1..1e9 (the p-phase of duplication and the threshold of
    // its replacement)
    let pmid = p_over_max(0x820a, 1e1, 1e9);
    // Spreads max/min of 1e30 and more (p > 0; held-out misses of an external suite whose
    // exact binary inputs run from 1e-33 to 1e31): the four values log-uniform there, drawn
    // until their spread is at least 1e30.
    let spread = drawn(0x8209, 0..n, |_, r| loop {
        let v = [0; 4].map(|_| rt::<T>(r.log_uniform(1e-33, 1e31)));
        let (lo, hi) = v
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(a, b), &x| (a.min(x), b.max(x)));
        if hi >= 1e30 * lo {
            break v;
        }
    });
    // A principal value an external suite found at 228 ulp (its reference 2.864929363974283e-08;
    // a long-double implementation is within 1 ulp), with its neighbours in p.
    let pv_point = (0..8)
        .map(|i| {
            let p = -93.752189636230469 * (1.0 + f64::from(i) * 1e-3);
            [11603544.0, 31.327535629272461, 290.06631469726562, p].map(rt::<T>)
        })
        .collect();
    // Principal values with one tiny argument (down to the smallest subnormal) against two
    // large ones and a small p < 0: spreads where the scaling cannot keep both the smallest
    // argument and the result normal (the f32 fuzz finding R_J(2.8e-45, 6.4e19, 7.5e20,
    // −0.032) at 145 ulp).
    let (xlo, xhi, ylo, yhi) = if is_f32::<T>() {
        (1.5e-45, 1e-36, 1e15, 1e25)
    } else {
        (5e-324, 1e-300, 1e15, 1e25)
    };
    let pv_tiny = drawn(0x820b, 0..n, |_, r| {
        let x = rt::<T>(r.log_uniform(xlo, xhi));
        let (y, z) = (r.log_uniform(ylo, yhi), r.log_uniform(ylo, yhi));
        [
            x,
            rt::<T>(y),
            rt::<T>(z),
            rt::<T>(-r.log_uniform(1e-3, 1e2)),
        ]
    });
    vec![
        set("uniform", uniform),
        set("wide", widev),
        set("one_zero", zero),
        set("p~x,y,z", near),
        set("peer:p_tiny", ptiny),
        pv_set("pv:p<0", pv),
        pv_set("pv:wide", pv_wide),
        pv_set("pv:tiny_x", pv_tiny),
        set("p/max:1e9..1e14", pbig),
        set("p/max:1e1..1e9", pmid),
        set("spread>=1e30", spread),
        pv_set("pv:x>>y,z,-p", pv_point),
    ]
}

/// Sets of (x, y) for R_C; y < 0 sets are principal values.
pub fn carlson_rc<T: Real>(n: usize) -> Vec<Set<[f64; 2]>> {
    let uniform = drawn(0x8301, 0..n, |_, r| {
        [
            rt::<T>(r.uniform(0.0, 10.0)),
            rt::<T>(r.uniform(1e-3, 10.0)),
        ]
    });
    let widev = drawn(0x8302, 0..n, |_, r| [0; 2].map(|_| wide_val::<T>(r)));
    let x0 = drawn(0x8303, 0..n, |_, r| [0.0, wide_val::<T>(r)]);
    let near = drawn(0x8304, 0..n, |_, r| {
        let x = rt::<T>(r.log_uniform(1e-3, 1e3));
        let e = r.log_uniform(1e-16, 1e-1);
        [x, rt::<T>(x * (1.0 + signed(r) * e))]
    });
    let pv = drawn(0x8305, 0..n, |_, r| {
        [
            rt::<T>(r.uniform(0.0, 10.0)),
            rt::<T>(-r.uniform(1e-3, 10.0)),
        ]
    });
    let pv_wide = drawn(0x8306, 0..n, |_, r| [wide_val::<T>(r), -wide_val::<T>(r)]);
    // Moderate arguments (held-out misses): x < y in [3, 7] (the arctangent branch), and
    // x, y in [1, 8] on both branches.
    let mut r = Rng::new(0x8307);
    let mid_lt = (0..n)
        .map(|_| {
            let a = rt::<T>(r.uniform(3.0, 7.0));
            let b = rt::<T>(r.uniform(3.0, 7.0));
            if a < b {
                [a, b]
            } else {
                [b, a]
            }
        })
        .filter(|v| v[0] < v[1])
        .collect();
    let mid = drawn(0x8308, 0..n, |_, r| {
        [rt::<T>(r.uniform(1.0, 8.0)), rt::<T>(r.uniform(1.0, 8.0))]
    });
    // Held-out misses of a dense sweep (400,000 points a region): principal values at
    // moderate ratios x/(−y) (the rounding of log1p and of the sum after it), −y ≪ x and
    // y ≪ x beyond ε^−2 (the logarithmic limit; with y below the window in f32). Fixed sizes
    // (a few thousand points: a point over 2 ulp was rare there).
    let mut pv_dense = drawn(0x8309, 0..3000, |_, r| {
        let ny = rt::<T>(r.log_uniform(1e-10, 1e10));
        [rt::<T>(ny * r.log_uniform(1e-3, 1e1)), -ny]
    });
    // the sweep's worst points (f64, f32), exact in their precision
    pv_dense.extend(if is_f32::<T>() {
        [
            [0.020606866106390953, -1.153361439704895],
            [2117622144.0, -4751218176.0],
        ]
    } else {
        [
            [1.1175762259942466, -3.811815702580218],
            [2.464419716588773e-7, -8.801539559228031e-7],
        ]
    });
    let eps2 = T::EPS.to_f64() * T::EPS.to_f64();
    let (lo, hi) = wide::<T>();
    // x log-uniform in [1, max], −y/x log-uniform from ε² down to the range's end
    let mut pv_log = drawn(0x830a, 0..2000, |_, r| {
        let x = rt::<T>(r.log_uniform(1.0, hi));
        let q = r.log_uniform((lo / x).max(1e-300), eps2);
        [x, -rt::<T>(x * q)]
    });
    // y below the window (2^−300 / 2^−56, subnormal y included), x log-uniform from
    // max(1, y/ε²) to the largest finite value
    let lo_safe = T::CARLSON_LO_SAFE.to_f64();
    let mut edge_log = drawn(0x830b, 0..2000, |_, r| {
        let y = rt::<T>(r.log_uniform(T::MIN_POSITIVE.to_f64() * 1e-3, lo_safe));
        [
            rt::<T>(r.log_uniform((y / eps2).max(1.0), T::MAX.to_f64())),
            y,
        ]
    });
    // the sweep's worst f32 points of the two limits
    if is_f32::<T>() {
        pv_log.push([6.395540368955225e30, -4.103309302313669e-28]);
        edge_log.push([1.591099912191943e30, 3.970069011286382e-31]);
    }
    vec![
        set("uniform", uniform),
        set("wide", widev),
        set("x=0", x0),
        set("x~y", near),
        pv_set("pv:y<0", pv),
        pv_set("pv:wide", pv_wide),
        set("[3,7]:x<y", mid_lt),
        set("[1,8]^2", mid),
        pv_set("pv:dense", pv_dense),
        pv_set("pv:-y<<x", pv_log),
        set("edge:y<<x", edge_log),
    ]
}

// ---------------------------------------------------------------------------------------------
// The harness.

/// Outcome of one (function, precision, set) measurement.
#[derive(Clone, Debug)]
pub struct Outcome {
    /// Function name as printed.
    pub func: String,
    /// "f32" or "f64".
    pub prec: &'static str,
    /// Set name.
    pub set: &'static str,
    /// ulp statistics over the measured points.
    pub stats: Stats,
    /// Points skipped: reference outside T's normal range (overflow / underflow of the true
    /// value), or a principal value so close to zero that the reference is not trustworthy to
    /// 1e-24 relative (cancellation factor κ > 1e18).
    pub skipped: usize,
    /// The worst point, its kernel value and the reference, for the report.
    pub worst: String,
    /// Principal-value sets: the largest error in ulps of the cancelling terms' scale (ulps/κ,
    /// κ = ∫|integrand| / |value|), asserted by [`assert_kappa_bounds`]. `None` otherwise.
    pub kappa_max: Option<f64>,
}

/// The report line: `FUNC PREC SET: n= max= p99= mean=` (plus skipped points if any).
pub fn report_line(func: &str, prec: &str, set: &str, s: &Stats, skipped: usize) -> String {
    let mut l = format!(
        "{func} {prec} {set}: n={} max={:.3} p99={:.3} mean={:.3}",
        s.n, s.max, s.p99, s.mean
    );
    if skipped > 0 {
        l.push_str(&format!(" skipped={skipped}"));
    }
    l
}

/// Whether the true value `r` is representable as a normal number of `T` (else the point
/// tests overflow/underflow behaviour, not accuracy, and is skipped).
pub fn in_normal_range<T: Real>(r: &Float) -> bool {
    if r.is_zero() {
        return true;
    }
    if !r.is_finite() {
        return true;
    }
    let a = Float::with_val(64, &*r.as_abs());
    a >= T::MIN_POSITIVE.to_f64() && a <= T::MAX.to_f64()
}

/// Largest cancellation factor accepted for a principal-value reference (relative error of
/// the reference ≈ κ·1e-42 ≤ 1e-24).
pub const KAPPA_MAX: f64 = 1e18;

/// Measure `kernel` against `reference` on `pts`: ulps of `T`, summarized; prints the
/// `ACCURACY|…` line of [`crate::stats::report`] (stdout) and [`report_line`] with the worst
/// point (stderr); `--nocapture` shows both.
pub fn measure<T: Real, P: Debug, E: Debug>(
    func: &str,
    set: &Set<P>,
    reference: impl Fn(&P) -> (Float, f64),
    kernel: impl Fn(&P) -> Result<T, E>,
) -> Outcome {
    let mut errs = Vec::with_capacity(set.pts.len());
    // ulps divided by the cancellation factor κ of a principal value: the error measured
    // against the integral of |integrand| (a diagnostic, printed for principal-value sets).
    let mut scaled = Vec::with_capacity(set.pts.len());
    let mut skipped = 0;
    let mut worst = String::new();
    let mut wmax = -1.0;
    for p in &set.pts {
        let (r, kappa) = reference(p);
        if !in_normal_range::<T>(&r) || kappa > KAPPA_MAX {
            skipped += 1;
            continue;
        }
        let got = kernel(p);
        let e = match &got {
            Ok(v) => ulp_error(*v, &r),
            Err(_) => f64::INFINITY,
        };
        if e > wmax || (e.is_nan() && wmax >= 0.0) {
            wmax = e;
            worst = format!("{p:?}: got {got:?}, want {:.20e}", r);
        }
        errs.push(e);
        scaled.push(e / kappa.max(1.0));
    }
    let prec = prec_name::<T>();
    // The README's harvested line (`ACCURACY|…`, stdout) and the human one (stderr).
    let stats = crate::stats::report(func, prec, set.name, "ulp", &errs);
    eprintln!("{}", report_line(func, prec, set.name, &stats, skipped));
    if stats.max > 0.0 {
        eprintln!("    worst {func} {prec} {}: {worst}", set.name);
    }
    let mut kappa_max = None;
    if set.pv {
        let sc = Stats::of(&scaled);
        eprintln!(
            "    {func} {prec} {} in ulps/kappa: max={:.3} p99={:.3}",
            set.name, sc.max, sc.p99
        );
        kappa_max = Some(sc.max);
    }
    Outcome {
        func: func.to_string(),
        prec,
        set: set.name,
        stats,
        skipped,
        worst,
        kappa_max,
    }
}

/// [`measure`] on every set of `sets`, each paired with its budget: `budget`, or `pv_budget`
/// on the principal-value sets.
pub fn measure_sets<T: Real, P: Debug, E: Debug>(
    func: &str,
    sets: &[Set<P>],
    (budget, pv_budget): (f64, f64),
    reference: impl Fn(&P) -> (Float, f64),
    kernel: impl Fn(&P) -> Result<T, E>,
) -> Vec<(Outcome, f64)> {
    sets.iter()
        .map(|s| {
            let b = if s.pv { pv_budget } else { budget };
            (measure(func, s, &reference, &kernel), b)
        })
        .collect()
}

/// A measured shortfall against an issue budget: (function, precision, set, asserted max).
/// The test then asserts the measured figure (so a regression still fails) instead of the
/// issue's budget, and says so in its output; every entry is listed in the issue note.
pub type Shortfall = (&'static str, &'static str, &'static str, f64);

/// Where a principal value misses its budget because its terms cancel (a [`Shortfall`]
/// justified by conditioning), the bound on its error in ulps of the cancelling terms' scale:
/// (function, precision, set, max ulps/κ). Asserted by [`assert_kappa_bounds`].
pub type KappaBound = (&'static str, &'static str, &'static str, f64);

/// Assert the ulps/κ bound of every listed set among `outcomes` whose function and precision
/// were measured here; a listed set that is missing from them (renamed, or no longer a
/// principal-value set) fails too, so the justification cannot silently disappear.
pub fn assert_kappa_bounds(outcomes: &[(Outcome, f64)], bounds: &[KappaBound]) {
    let mut bad = Vec::new();
    for &(f, p, set, bound) in bounds {
        if !outcomes.iter().any(|(o, _)| o.func == f && o.prec == p) {
            continue; // measured by another test
        }
        match outcomes
            .iter()
            .find(|(o, _)| o.func == f && o.prec == p && o.set == set)
            .map(|(o, _)| o.kappa_max)
        {
            Some(Some(k)) if k <= bound => {
                eprintln!("KAPPA {f} {p} {set}: max {k:.3} ulps/kappa <= {bound}");
            }
            Some(Some(k)) => bad.push(format!("{f} {p} {set}: {k:.3} ulps/kappa > {bound}")),
            Some(None) => bad.push(format!("{f} {p} {set}: not a principal-value set")),
            None => bad.push(format!("{f} {p} {set}: set not measured")),
        }
    }
    assert!(bad.is_empty(), "ulps/kappa bounds:\n{}", bad.join("\n"));
}

/// Assert every outcome's max against its budget, after all were printed; the failure message
/// lists each set over budget with its worst point.
pub fn assert_budgets(outcomes: &[(Outcome, f64)]) {
    assert_budgets_with(outcomes, &[]);
}

/// The f64 and f32 tests of one budget check, from one generic runner: `#[test] fn $f64()`
/// asserts [`assert_budgets_with`]`(&$run::<f64>(N64, args…), SHORTFALLS)` and `fn $f32()` the
/// same with `f32` and `N32` (`N64`, `N32`, `SHORTFALLS` are the calling test file's). An entry
/// ending in `+ BOUNDS` asserts [`assert_kappa_bounds`]`(…, BOUNDS)` on the same outcomes too.
#[macro_export]
macro_rules! elliptic_budget_tests {
    ($($f64:ident, $f32:ident: $run:ident($($arg:expr),*) $(+ $kappa:ident)?;)*) => {$(
        #[test]
        fn $f64() {
            let o = $run::<f64>(N64 $(, $arg)*);
            $crate::points_elliptic::assert_budgets_with(&o, SHORTFALLS);
            $($crate::points_elliptic::assert_kappa_bounds(&o, $kappa);)?
        }
        #[test]
        fn $f32() {
            let o = $run::<f32>(N32 $(, $arg)*);
            $crate::points_elliptic::assert_budgets_with(&o, SHORTFALLS);
            $($crate::points_elliptic::assert_kappa_bounds(&o, $kappa);)?
        }
    )*};
}

/// The ignored long sweep `$name` of a test file: every runner on 20× the points, all in f64
/// then all in f32, then [`assert_budgets_with`]`(…, SHORTFALLS)` on them all (and
/// [`assert_kappa_bounds`]`(…, BOUNDS)` after `+ BOUNDS`), with the calling file's `N64`, `N32`
/// and `SHORTFALLS`.
#[macro_export]
macro_rules! elliptic_long_sweep {
    ($(#[$doc:meta])* $name:ident: $($run:ident($($arg:expr),*)),* $(+ $kappa:ident)?) => {
        $(#[$doc])*
        #[test]
        #[ignore]
        fn $name() {
            let mut all = Vec::new();
            $(all.extend($run::<f64>(20 * N64 $(, $arg)*));)*
            $(all.extend($run::<f32>(20 * N32 $(, $arg)*));)*
            $crate::points_elliptic::assert_budgets_with(&all, SHORTFALLS);
            $($crate::points_elliptic::assert_kappa_bounds(&all, $kappa);)?
        }
    };
}

/// [`assert_budgets`] where the listed sets assert their measured shortfall instead of the
/// issue budget (printed as `SHORTFALL …` lines).
pub fn assert_budgets_with(outcomes: &[(Outcome, f64)], shortfalls: &[Shortfall]) {
    let mut over = Vec::new();
    for (o, issue) in outcomes {
        let sf = shortfalls
            .iter()
            .find(|(f, p, s, _)| *f == o.func && *p == o.prec && *s == o.set);
        let budget = match sf {
            Some(&(_, _, _, measured)) => {
                eprintln!(
                    "SHORTFALL {} {} {}: issue budget {issue} ulp, asserting the measured {measured} ulp (now {:.3})",
                    o.func, o.prec, o.set, o.stats.max
                );
                measured
            }
            None => *issue,
        };
        if o.stats.n == 0 {
            over.push(format!(
                "{} {} {}: no point measured ({} skipped): the set checks nothing",
                o.func, o.prec, o.set, o.skipped
            ));
            continue;
        }
        // NaN-safe: a NaN max counts as over budget.
        if o.stats.max.partial_cmp(&budget) == Some(std::cmp::Ordering::Greater)
            || o.stats.max.is_nan()
        {
            over.push(format!(
                "{} {} {}: max {:.3} ulp > budget {budget} (worst {})",
                o.func, o.prec, o.set, o.stats.max, o.worst
            ));
        }
    }
    assert!(over.is_empty(), "over budget:\n{}", over.join("\n"));
}
