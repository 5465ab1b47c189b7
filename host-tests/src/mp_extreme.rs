//! MPFR references for the third-kind integrals at extreme magnitudes (|n|, |m| up to 1e308,
//! Carlson arguments from subnormal to near overflow), for `tests/elliptic_extremes.rs`.
//!
//! # Why a separate form
//!
//! [`crate::mp_elliptic::piinc_mp`] integrates `s R_F + (n s³/3) R_J` as one integrand
//! `t (s/2 + (n s³/2)/(t + p))/√(…)`. For n → −∞ the two parts cancel to a relative 1/√|n|
//! (Π(n;φ|m) ≈ π/(2√|n|) while F stays O(1)): at |n| = 1e171 that is 85 of the reference's 96
//! digits. Here the bracket is summed in closed form first,
//!
//! ```text
//! s/2 + (n s²)(s/2)/(t + p) = (s/2)(t + 1)/(t + p)        (p = 1 − n s²)
//! Π(n;φ|m) = (s/2) ∫₀^∞ √(t+1) dt / ((t+p) √((t+c²)(t+Δ²)))      (DLMF 19.25.14, 19.16.2)
//! Π(n|m)   = (1/2) ∫₀^∞ √(t+1) dt / ((t+n_c) √(t (t+m_c)))      (DLMF 19.25.2)
//! ```
//!
//! a positive integrand (no cancellation at any n, m) for p > 0, and a simple pole at t = −p
//! (Cauchy principal value, nodes placed symmetrically about it) for p < 0. It is evaluated by
//! the trapezoidal rule in u = ln t (step 0.18, error ≈ exp(−2π²/h) ≈ 1e-45 relative: every
//! singularity of the integrand in u lies on Im u = π), node by node until the terms beyond
//! every argument's scale fall below 2^-170 of the running sum. φ is reduced by π exactly in
//! MPFR ([`crate::mp_elliptic::reduce_phi`]). The method shares nothing with the kernel (which
//! uses R_F, R_J by duplication and the N-transformation for n < 0); the test cross-checks it
//! against `mp_elliptic` where both are accurate.
use crate::mp_elliptic::{fl, reduce_phi};
use crate::PREC;
use rug::Float;
use std::cmp::Ordering;

/// Step of the trapezoidal rule in u = ln t.
const H: f64 = 0.18;
/// Stop once beyond the scales and a term is below 2^-TAIL_BITS of the running sum of |terms|.
const TAIL_BITS: i32 = 170;
/// Node cap per side (the widest case, 1e-324..1e308 plus tails, needs about 10 000).
const MAX_NODES: usize = 100_000;

/// ∫₀^∞ g(t) dt as ∫ t g(t) du over u = ln t ∈ ℝ by the trapezoidal rule. `scales`: the
/// nonzero magnitudes of the integrand's arguments (the nodes cover their logarithms, then the
/// tails). `pole`: t₀ > 0 of a simple pole, taken as a Cauchy principal value. Returns the
/// value and h·Σ|terms| (≈ ∫|g|; its ratio to |value| is the cancellation factor κ).
pub fn log_trap_fn(
    g: &dyn Fn(&Float) -> Float,
    scales: &[&Float],
    pole: Option<&Float>,
) -> (Float, Float) {
    let logs: Vec<f64> = scales
        .iter()
        .filter(|v| !v.is_zero())
        .map(|v| Float::with_val(64, &*v.as_abs()).ln().to_f64())
        .collect();
    let lo = logs.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = logs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let (lo, hi) = if lo.is_finite() { (lo, hi) } else { (0.0, 0.0) };
    let u0 = match pole {
        Some(t0) => Float::with_val(PREC, t0.ln_ref()) + H / 2.0,
        None => Float::with_val(PREC, 0.5 * (lo + hi)),
    };
    let u0f = u0.to_f64();
    let mut sum = Float::new(PREC);
    let mut sabs = Float::new(PREC);
    for dir in [1i32, -1] {
        for k in 0..MAX_NODES {
            let off = if dir > 0 { k as f64 } else { -(k as f64) - 1.0 };
            // the node in MPFR (an f64 product off·H would jitter the nodes by 1e-17 and
            // break the symmetry about a principal value's pole)
            let u = Float::with_val(PREC, &u0 + Float::with_val(PREC, off) * H);
            let t = Float::with_val(PREC, u.exp_ref());
            let term = Float::with_val(PREC, &t * g(&t));
            sabs += Float::with_val(PREC, term.abs_ref());
            let small = {
                let thr = Float::with_val(PREC, &sabs >> TAIL_BITS);
                term.cmp_abs(&thr) != Some(Ordering::Greater)
            };
            sum += &term;
            let uf = u0f + off * H;
            let beyond = if dir > 0 {
                uf > hi + 1.0
            } else {
                uf < lo - 1.0
            };
            if beyond && small {
                break;
            }
        }
    }
    (sum * H, sabs * H)
}

/// Π(n; φ|m) for any finite n, φ (|φ| < 2^200), m ≤ 1 (principal value where n sin²θ = 1 is
/// crossed), with its cancellation factor κ (1 unless a principal value nearly cancels).
pub fn piinc_ext_cond(n: f64, phi: f64, m: f64) -> (Float, f64) {
    let (k, r) = reduce_phi(&fl(phi));
    let nf = fl(n);
    let mf = fl(m);
    let s = Float::with_val(PREC, r.sin_ref());
    let c = Float::with_val(PREC, r.cos_ref());
    let c2 = Float::with_val(PREC, c.square_ref());
    let s2 = Float::with_val(PREC, s.square_ref());
    let d2 = Float::with_val(PREC, 1u32 - Float::with_val(PREC, &mf * &s2));
    let p = Float::with_val(PREC, 1u32 - Float::with_val(PREC, &nf * &s2));
    let (mut v, mut abs) = if s.is_zero() {
        (fl(0.0), fl(0.0))
    } else {
        let half_s = Float::with_val(PREC, &s / 2u32);
        let one = fl(1.0);
        let g = |t: &Float| {
            let num = Float::with_val(PREC, t + 1u32).sqrt();
            let den = Float::with_val(PREC, t + &p)
                * Float::with_val(
                    PREC,
                    Float::with_val(PREC, t + &c2) * Float::with_val(PREC, t + &d2),
                )
                .sqrt();
            num / den * &half_s
        };
        let q = Float::with_val(PREC, -&p);
        let pole = if p.is_sign_negative() { Some(&q) } else { None };
        log_trap_fn(&g, &[&c2, &d2, &one, &p], pole)
    };
    if k != 0 {
        let (pc, kc) = pi_ext_cond(n, m);
        let part = pc * (2 * k);
        abs += Float::with_val(PREC, part.abs_ref()) * kc;
        v += part;
    }
    let kap = if v.is_zero() {
        f64::INFINITY
    } else {
        Float::with_val(64, &abs / &*v.as_abs()).to_f64()
    };
    (v, kap)
}

/// Π(n; φ|m) reference at extreme magnitudes (see [`piinc_ext_cond`]).
pub fn piinc_ext(n: f64, phi: f64, m: f64) -> Float {
    piinc_ext_cond(n, phi, m).0
}

/// Complete Π(n|m) for any finite n ≠ 1, m ≤ 1 (n > 1: principal value), with κ.
pub fn pi_ext_cond(n: f64, m: f64) -> (Float, f64) {
    let nc = Float::with_val(PREC, 1u32 - fl(n));
    let mc = Float::with_val(PREC, 1u32 - fl(m));
    let one = fl(1.0);
    let g = |t: &Float| {
        let num = Float::with_val(PREC, t + 1u32).sqrt();
        let den = Float::with_val(PREC, t + &nc)
            * Float::with_val(PREC, Float::with_val(PREC, t + &mc) * t).sqrt();
        num / den / 2u32
    };
    let q = Float::with_val(PREC, -&nc);
    let pole = if nc.is_sign_negative() {
        Some(&q)
    } else {
        None
    };
    let (v, abs) = log_trap_fn(&g, &[&mc, &one, &nc], pole);
    let kap = if v.is_zero() {
        f64::INFINITY
    } else {
        Float::with_val(64, &abs / &*v.as_abs()).to_f64()
    };
    (v, kap)
}

/// Complete Π(n|m) reference at extreme magnitudes.
pub fn pi_ext(n: f64, m: f64) -> Float {
    pi_ext_cond(n, m).0
}
