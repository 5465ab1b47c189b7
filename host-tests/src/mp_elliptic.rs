//! MPFR references for the elliptic integrals, computed by methods independent of the kernel
//! (the kernel uses Carlson's duplication and the AGM).
//!
//! # Methods
//!
//! **Carlson integrals by the trapezoidal rule in a logarithmic variable.** With t = eᵘ,
//!
//! ```text
//! R_F(x,y,z)   = ½ ∫ t dt/t / √((t+x)(t+y)(t+z))            (DLMF 19.16.1)
//! R_D(x,y,z)   = 3/2 ∫ t / ((t+z) √((t+x)(t+y)(t+z))) du     (DLMF 19.16.5)
//! R_J(x,y,z,p) = 3/2 ∫ t / ((t+p) √((t+x)(t+y)(t+z))) du     (DLMF 19.16.2)
//! R_C(x,y)     = ½ ∫ t / ((t+y) √(t+x)) du                   (DLMF 19.16.6)
//! ```
//!
//! over u ∈ (−∞, ∞). The integrand in u is analytic in the strip |Im u| < π (its singularities
//! sit at u = ln a + iπ for each argument a > 0), and decays exponentially at both ends, so the
//! trapezoidal rule with step h converges like exp(−2π²/h): h = 0.18 gives ≈ 1e-45 relative.
//! The nodes follow the arguments' own scales, so no rescaling is needed: MPFR's exponent range
//! covers 1e-300 · 1e300 products, and the node range simply spans ln(min) … ln(max) plus the
//! decaying tails (cut when a term falls below 2^-170 of the running sum of |terms|, where the
//! geometric tail is provably below 1e-49).
//!
//! **Cauchy principal values** (R_J with p < 0, R_C with y < 0): the integrand has a simple real
//! pole at u₀ = ln(−p). Putting the nodes at u₀ + (k + ½)h, symmetric about the pole, makes the
//! trapezoidal sum converge to the principal value with the same exp(−2π²/h) rate (the pole's
//! contribution to the error is proportional to cot(π/2) = 0). The independent cross-checks
//! are DLMF 19.20.14 (R_J, transformed to p > 0) and the closed form 19.2.19 (R_C).
//!
//! **R_C** in closed form (DLMF 19.2.17–19.2.19: arctan / log), cross-checked by the quadrature.
//!
//! **Complete K, E** by the MPFR AGM (K = π / (2 AGM(1, √m_c)), E = K (1 − Σ 2ⁿ⁻¹ cₙ²),
//! DLMF 19.8.1, 19.8.6), cross-checked by the R_F/R_D quadrature.
//!
//! **Legendre integrals**: φ is reduced exactly (in MPFR) to φ = kπ + φᵣ with |φᵣ| ≤ π/2, then
//! `F = 2kK + s R_F(c², Δ², 1)`, `E(φ) = 2kE + s R_F − (m/3) s³ R_D(c², Δ², 1)`,
//! `Π(n;φ) = 2kΠ(n) + s R_F + (n/3) s³ R_J(c², Δ², 1, 1 − n s²)` (DLMF 19.25.5, 19.25.9,
//! 19.25.14; s = sin φᵣ, c = cos φᵣ, Δ² = m_c + m c²), each Carlson value by the quadrature
//! above. The cross-check is the **definition**: tanh-sinh quadrature over θ of
//! 1/Δ(θ), Δ(θ), 1/((1 − n sin²θ) Δ(θ)) split at multiples of π/2, with the Cauchy principal
//! value at sin²θ₀ = 1/n done by folding the integrand symmetrically about θ₀ ([`theta`]).
//!
//! All values are at [`crate::PREC`] = 320 bits; the tests in this module and in
//! `tests/elliptic_reference.rs` show that two methods agree to far better than 1e-35 relative.
#![allow(clippy::indexing_slicing)]

use crate::PREC;
use rug::float::Constant;
use rug::Assign;
use rug::Float;
use std::cmp::Ordering;

/// An `f64` as a rug value (exact).
pub fn fl(x: f64) -> Float {
    Float::with_val(PREC, x)
}

fn pi() -> Float {
    Float::with_val(PREC, Constant::Pi)
}

/// Step of the logarithmic trapezoidal rule: error ≈ exp(−2π²/h) ≈ 1e-45·(a constant that
/// grows with the order of the nearest singularity) for h = 0.18.
pub const LOG_TRAP_H: f64 = 0.18;
/// Tail cut of the plain rule (no extrapolation): stop once beyond all the arguments' scales
/// and a term is below 2^-TAIL_BITS of the running sum of |terms| (the remaining geometric
/// tail is then below ~2^-166 of the sum).
const TAIL_BITS: i32 = 170;
/// With tail extrapolation, the explicit nodes stop this far (in u = ln t) beyond the
/// arguments' scales; the rest of the trapezoidal sum is summed in closed form from the
/// integrand's convergent expansion there (ratio e^-16 per order, [`TAIL_TERMS`] orders).
const TAIL_D: f64 = 16.0;
/// Orders of the tail expansions: truncation error ≲ C(11,3)·e^(−16·8) ≈ 1e-53 of the tail.
const TAIL_TERMS: usize = 8;
/// Hard cap on nodes per side (the widest case, 1e-300..1e300 with tails, needs about 9000).
const MAX_NODES: usize = 200_000;

/// The integrand of [`log_trap`]: with t = eᵘ,
/// `t · (c0 + Σⱼ cⱼ/(t + bⱼ)) / √(∏ᵢ (t + aᵢ))` integrated over u ∈ ℝ.
pub struct Integrand<'a> {
    /// Arguments under the square root (≥ 0, at most one zero).
    pub a: &'a [&'a Float],
    /// Constant part of the bracket.
    pub c0: Float,
    /// (cⱼ, bⱼ) of the bracket; a negative bⱼ is a real pole, taken as a principal value.
    pub lin: &'a [(Float, &'a Float)],
}

/// Truncated power series helpers (coefficients of wᵏ, k < TAIL_TERMS).
fn series_mul(x: &[Float], y: &[Float]) -> Vec<Float> {
    let n = x.len().min(y.len());
    (0..n)
        .map(|k| {
            let mut s = Float::new(PREC);
            for i in 0..=k {
                s += Float::with_val(PREC, &x[i] * &y[k - i]);
            }
            s
        })
        .collect()
}

/// (1 + r w)^(-1/2) as a series in w.
fn series_inv_sqrt(r: &Float) -> Vec<Float> {
    let mut v = vec![Float::with_val(PREC, 1)];
    for k in 1..TAIL_TERMS {
        let prev = &v[k - 1];
        let c = Float::with_val(PREC, prev * r) * -((2 * k - 1) as i32) / ((2 * k) as u32);
        v.push(c);
    }
    v
}

/// (1 + r w)^(-1) as a series in w.
fn series_inv(r: &Float) -> Vec<Float> {
    let mut v = vec![Float::with_val(PREC, 1)];
    for k in 1..TAIL_TERMS {
        let c = -Float::with_val(PREC, &v[k - 1] * r);
        v.push(c);
    }
    v
}

/// Σ_{k≥0} g(t_K e^{±kh}) for the tail starting at node t_K, where the integrand there is
/// t^e0 · Σⱼ gⱼ t^(sign·j)·(scale) with exponent e0 + sign·j < 0 (right, sign −1) or > 0
/// (left, sign +1) for every nonzero gⱼ: Σⱼ gⱼ t_K^(e) / (1 − e^(∓e h)).
fn tail_sum(g: &[Float], tk: &Float, half_e0: i32, sign: i32, h: f64) -> Float {
    // t^(half_e0/2) by the square root.
    let st = Float::with_val(PREC, tk.sqrt_ref());
    let mut base = Float::with_val(PREC, 1);
    for _ in 0..half_e0.unsigned_abs() {
        base *= &st;
    }
    if half_e0 < 0 {
        base.recip_mut();
    }
    let mut sum = Float::new(PREC);
    let step = if sign < 0 {
        Float::with_val(PREC, tk.recip_ref())
    } else {
        tk.clone()
    };
    let mut pw = base; // t_K^(e0 + sign·j)
    for (j, gj) in g.iter().enumerate() {
        if !gj.is_zero() {
            let e = half_e0 as f64 / 2.0 + (sign * j as i32) as f64;
            // Right tail: nodes go up, t^e with e < 0 decays by e^(e h) per node.
            // Left tail: nodes go down, t^e with e > 0 decays by e^(−e h) per node.
            // (e·h in MPFR: the node ratio is exactly e^h with h the f64 step.)
            let eh = Float::with_val(PREC, h) * e;
            let ratio = if sign < 0 { eh.exp() } else { (-eh).exp() };
            let denom = Float::with_val(PREC, 1u32 - &ratio);
            sum += Float::with_val(PREC, gj * &pw) / denom;
        }
        pw *= &step;
    }
    sum
}

impl Integrand<'_> {
    fn scales(&self) -> (f64, f64) {
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        for v in self
            .a
            .iter()
            .copied()
            .chain(self.lin.iter().map(|(_, b)| *b))
        {
            if !v.is_zero() {
                let l = Float::with_val(64, &*v.as_abs()).ln().to_f64();
                lo = lo.min(l);
                hi = hi.max(l);
            }
        }
        if !lo.is_finite() {
            (0.0, 0.0)
        } else {
            (lo, hi)
        }
    }

    /// Right tail (t ≫ every argument): with w = 1/t the integrand is
    /// t^(1 − na/2) · [c0 + Σ cⱼ w/(1 + bⱼ w)] · ∏ (1 + aᵢ w)^(-1/2).
    fn right_tail(&self, tk: &Float, h: f64) -> Float {
        let mut g = self.bracket_series(true);
        for ai in self.a {
            g = series_mul(&g, &series_inv_sqrt(ai));
        }
        let half_e0 = 2 - self.a.len() as i32;
        tail_sum(&g, tk, half_e0, -1, h)
    }

    /// Left tail (t ≪ every nonzero argument): t^(1 − nz/2) ∏_{aᵢ≠0} aᵢ^(-1/2) ·
    /// [c0 + Σ (cⱼ/bⱼ)/(1 + t/bⱼ)] · ∏_{aᵢ≠0} (1 + t/aᵢ)^(-1/2).
    fn left_tail(&self, tk: &Float, h: f64) -> Float {
        let mut g = self.bracket_series(false);
        let mut scale = Float::with_val(PREC, 1);
        let mut nz = 0;
        for ai in self.a {
            if ai.is_zero() {
                nz += 1;
            } else {
                let r = Float::with_val(PREC, ai.recip_ref());
                g = series_mul(&g, &series_inv_sqrt(&r));
                scale *= Float::with_val(PREC, r.sqrt_ref());
            }
        }
        let half_e0 = 2 - nz;
        tail_sum(&g, tk, half_e0, 1, h) * scale
    }

    /// The bracket as a series: in w = 1/t (right) or in t (left).
    fn bracket_series(&self, right: bool) -> Vec<Float> {
        let mut g: Vec<Float> = (0..TAIL_TERMS).map(|_| Float::new(PREC)).collect();
        g[0] += &self.c0;
        for (c, b) in self.lin {
            if right {
                // c w/(1 + b w)
                let s = series_inv(b);
                for k in 1..TAIL_TERMS {
                    g[k] += Float::with_val(PREC, c * &s[k - 1]);
                }
            } else {
                // (c/b)/(1 + t/b)
                let r = Float::with_val(PREC, b.recip_ref());
                let cb = Float::with_val(PREC, c * &r);
                let s = series_inv(&r);
                for k in 0..TAIL_TERMS {
                    g[k] += Float::with_val(PREC, &cb * &s[k]);
                }
            }
        }
        g
    }
}

/// ∫_{−∞}^{∞} of an [`Integrand`] by the trapezoidal rule with step `h` in u = ln t. A
/// negative bⱼ is a pole at t = −bⱼ, taken as a Cauchy principal value (nodes placed
/// symmetrically about it). With `extrapolate`, the tails beyond the arguments' scales are
/// summed in closed form; without, they are summed node by node until negligible (slower,
/// kept as the cross-check of the extrapolation).
pub fn log_trap_with(f: &Integrand<'_>, h: f64, extrapolate: bool) -> Float {
    log_trap_abs(f, h, extrapolate).0
}

/// [`log_trap_with`], also returning h·Σ|terms| ≈ ∫|integrand|: the scale against which the
/// quadrature's absolute error (≈ 1e-42 of it) is measured. Its ratio to |value| is the
/// cancellation factor κ of a principal value; the reference's relative error is ≈ κ·1e-42.
pub fn log_trap_abs(f: &Integrand<'_>, h: f64, extrapolate: bool) -> (Float, Float) {
    let (lo, hi) = f.scales();
    // Anchor: at the pole (shifted by h/2) if there is one, else mid-range.
    let pole = f
        .lin
        .iter()
        .map(|(_, b)| *b)
        .find(|v| v.is_sign_negative() && !v.is_zero());
    let (u0, t0) = match pole {
        Some(q) => {
            let lq = Float::with_val(PREC, -q).ln();
            let u0 = Float::with_val(PREC, &lq + h / 2.0);
            let t0 = u0.clone().exp();
            (u0.to_f64(), t0)
        }
        None => {
            let c = 0.5 * (lo + hi);
            (c, Float::with_val(PREC, c).exp())
        }
    };
    let eh = Float::with_val(PREC, h).exp();
    let ehinv = Float::with_val(PREC, -h).exp();

    let mut sum = Float::new(PREC);
    let mut sabs = Float::new(PREC);
    let mut term = Float::new(PREC);
    let mut den = Float::new(PREC);
    let mut tmp = Float::new(PREC);
    let mut br = Float::new(PREC);
    let mut thr = Float::new(PREC);

    let mut eval = |t: &Float, term: &mut Float| {
        den.assign(1);
        for ai in f.a {
            tmp.assign(t + *ai);
            den *= &tmp;
        }
        den.sqrt_mut();
        br.assign(&f.c0);
        for (c, b) in f.lin {
            tmp.assign(t + *b);
            tmp.recip_mut();
            tmp *= c;
            br += &tmp;
        }
        term.assign(t * &br);
        *term /= &den;
    };

    // Right: k = 0, 1, 2, ...; left: k = -1, -2, ...
    for dir in [1i32, -1] {
        let mut t = t0.clone();
        if dir < 0 {
            t *= &ehinv;
        }
        let mut k: usize = 0;
        loop {
            let u = u0 + (dir as f64) * h * (k as f64 + if dir < 0 { 1.0 } else { 0.0 });
            if extrapolate {
                if dir > 0 && u > hi + TAIL_D {
                    let tail = f.right_tail(&t, h);
                    sabs += &*tail.as_abs();
                    sum += tail;
                    break;
                }
                if dir < 0 && u < lo - TAIL_D {
                    let tail = f.left_tail(&t, h);
                    sabs += &*tail.as_abs();
                    sum += tail;
                    break;
                }
            }
            eval(&t, &mut term);
            sum += &term;
            sabs += &*term.as_abs();
            k += 1;
            let beyond = if dir > 0 { u > hi + 1.0 } else { u < lo - 1.0 };
            if beyond && !extrapolate {
                thr.assign(&sabs >> TAIL_BITS);
                if term.cmp_abs(&thr) != Some(Ordering::Greater) {
                    break;
                }
            }
            if k >= MAX_NODES {
                break;
            }
            if dir > 0 {
                t *= &eh;
            } else {
                t *= &ehinv;
            }
        }
    }
    (sum * h, sabs * h)
}

/// `∫ t (c0 + Σ 1/(t + bⱼ)) / √∏(t + aᵢ) du` with c0 = 1 if `b` is empty, else 0: the
/// shape shared by R_F, R_D, R_J, R_C. Tails extrapolated.
pub fn log_trap(a: &[&Float], b: &[&Float], h: f64) -> Float {
    log_trap_opt(a, b, h, true)
}

/// [`log_trap`] with the tail extrapolation switched on or off.
pub fn log_trap_opt(a: &[&Float], b: &[&Float], h: f64, extrapolate: bool) -> Float {
    let lin: Vec<(Float, &Float)> = b.iter().map(|bj| (Float::with_val(PREC, 1), *bj)).collect();
    let c0 = Float::with_val(PREC, if b.is_empty() { 1 } else { 0 });
    log_trap_with(&Integrand { a, c0, lin: &lin }, h, extrapolate)
}

/// R_F(x, y, z) by the logarithmic trapezoidal rule (x, y, z ≥ 0, at most one zero).
pub fn rf_mp(x: &Float, y: &Float, z: &Float) -> Float {
    log_trap(&[x, y, z], &[], LOG_TRAP_H) / 2u32
}

/// R_D(x, y, z) by the logarithmic trapezoidal rule (x, y ≥ 0 not both zero, z > 0).
pub fn rd_mp(x: &Float, y: &Float, z: &Float) -> Float {
    log_trap(&[x, y, z], &[z], LOG_TRAP_H) * 3u32 / 2u32
}

/// R_J(x, y, z, p) by the logarithmic trapezoidal rule; p < 0 gives the Cauchy principal value.
pub fn rj_mp(x: &Float, y: &Float, z: &Float, p: &Float) -> Float {
    rj_cond_mp(x, y, z, p).0
}

/// [`rj_mp`] with its cancellation factor κ = ∫|integrand| / |R_J| (1 for p > 0; a principal
/// value close to zero has a large κ and a reference relative error ≈ κ·1e-42).
pub fn rj_cond_mp(x: &Float, y: &Float, z: &Float, p: &Float) -> (Float, f64) {
    let lin = [(Float::with_val(PREC, 1), p)];
    let f = Integrand {
        a: &[x, y, z],
        c0: Float::new(PREC),
        lin: &lin,
    };
    let (v, a) = log_trap_abs(&f, LOG_TRAP_H, true);
    let kappa = kappa(&a, &v);
    (v * 3u32 / 2u32, kappa)
}

fn kappa(abs: &Float, v: &Float) -> f64 {
    if v.is_zero() {
        return f64::INFINITY;
    }
    Float::with_val(64, abs / &*v.as_abs()).to_f64()
}

/// R_C(x, y) by the logarithmic trapezoidal rule (x ≥ 0, y ≠ 0; y < 0: principal value).
pub fn rc_quad_mp(x: &Float, y: &Float) -> Float {
    log_trap(&[x], &[y], LOG_TRAP_H) / 2u32
}

/// R_C(x, y) in closed form (DLMF 19.2.17, 19.2.18 in asinh form, 19.2.19 for y < 0).
pub fn rc_mp(x: &Float, y: &Float) -> Float {
    if y.is_sign_negative() {
        // 19.2.19: R_C(x, −q) = √(x/(x+q)) R_C(x+q, q); the difference of the new arguments
        // is x exactly (x + q itself may not be exact at 320 bits, e.g. 1e-300 + 3.7e-150).
        let q = Float::with_val(PREC, -y);
        let xq = Float::with_val(PREC, x + &q);
        let f = Float::with_val(PREC, x / &xq).sqrt();
        return f * rc_diff(&xq, &q, x);
    }
    let d = Float::with_val(PREC, x - y);
    rc_diff(x, y, &d)
}

/// R_C(x, y) for y > 0 given d = x − y (possibly more accurate than x − y rounded).
fn rc_diff(x: &Float, y: &Float, d: &Float) -> Float {
    if d.is_zero() {
        return Float::with_val(PREC, x.sqrt_ref()).recip();
    }
    if d.is_sign_negative() {
        // 19.2.17: (y−x)^(−1/2) arctan √((y−x)/x); x = 0 gives π/(2√y).
        let e = Float::with_val(PREC, -d);
        let s = Float::with_val(PREC, &e / x).sqrt();
        s.atan() / e.sqrt()
    } else {
        // 19.2.18: (x−y)^(−1/2) ln((√x + √(x−y))/√y) = (x−y)^(−1/2) asinh √((x−y)/y),
        // accurate for every ratio of d to y.
        let s = Float::with_val(PREC, d / y).sqrt();
        s.asinh() / Float::with_val(PREC, d.sqrt_ref())
    }
}

/// R_J(x, y, z, p) for p < 0 from DLMF 19.20.14 (Cauchy principal value from a p > 0 value),
/// the cross-check of [`rj_mp`]'s symmetric-node principal value.
pub fn rj_pv_transform_mp(x: &Float, y: &Float, z: &Float, p: &Float) -> Float {
    let mut v = [x.clone(), y.clone(), z.clone()];
    v.sort_by(|a, b| a.partial_cmp(b).unwrap_or(Ordering::Equal));
    let [x, y, z] = v;
    let q = Float::with_val(PREC, -p);
    // p' = (z(x + y + q) − xy)/(z + q) > 0 for x ≤ y ≤ z.
    let zq = Float::with_val(PREC, &z + &q);
    let xy = Float::with_val(PREC, &x * &y);
    let s = Float::with_val(PREC, &x + &y) + &q;
    let pp = (Float::with_val(PREC, &z * &s) - &xy) / &zq;
    let pq = Float::with_val(PREC, &pp * &q);
    let xypq = Float::with_val(PREC, &xy + &pq);
    let mut val = Float::with_val(PREC, &pp - &z) * rj_mp(&x, &y, &z, &pp);
    val -= rf_mp(&x, &y, &z) * 3u32;
    let xyz = Float::with_val(PREC, &xy * &z);
    let f = (xyz / &xypq).sqrt();
    val += f * rc_mp(&xypq, &pq) * 3u32;
    val / zq
}

/// R_F reference at `f64` arguments.
pub fn rf(x: f64, y: f64, z: f64) -> Float {
    rf_mp(&fl(x), &fl(y), &fl(z))
}
/// R_D reference at `f64` arguments.
pub fn rd(x: f64, y: f64, z: f64) -> Float {
    rd_mp(&fl(x), &fl(y), &fl(z))
}
/// R_J reference at `f64` arguments (p < 0: principal value).
pub fn rj(x: f64, y: f64, z: f64, p: f64) -> Float {
    rj_mp(&fl(x), &fl(y), &fl(z), &fl(p))
}
/// R_J reference with its cancellation factor κ (see [`rj_cond_mp`]).
pub fn rj_cond(x: f64, y: f64, z: f64, p: f64) -> (Float, f64) {
    rj_cond_mp(&fl(x), &fl(y), &fl(z), &fl(p))
}
/// R_C reference at `f64` arguments (closed form; y < 0: principal value).
pub fn rc(x: f64, y: f64) -> Float {
    rc_mp(&fl(x), &fl(y))
}

// ---------------------------------------------------------------------------------------------
// Complete integrals.

/// K from m_c = 1 − m (m_c ≥ 0; m_c = 0 gives +∞) by the MPFR AGM: K = π / (2 AGM(1, √m_c)).
pub fn k_agm_mp(mc: &Float) -> Float {
    if mc.is_zero() {
        return Float::with_val(PREC, rug::float::Special::Infinity);
    }
    let b = Float::with_val(PREC, mc.sqrt_ref());
    let g = Float::with_val(PREC, 1).agm(&b);
    pi() / (g * 2u32)
}

/// E from m_c = 1 − m (m_c ≥ 0) by the AGM with the sum of cₙ² (DLMF 19.8.6):
/// E = K (1 − Σₙ 2ⁿ⁻¹ cₙ²), c₀² = m, cₙ₊₁ = (aₙ − bₙ)/2.
pub fn e_agm_mp(mc: &Float) -> Float {
    if mc.is_zero() {
        return Float::with_val(PREC, 1);
    }
    let mut a = Float::with_val(PREC, 1);
    let mut b = Float::with_val(PREC, mc.sqrt_ref());
    let m = Float::with_val(PREC, 1 - mc);
    let mut sum = Float::with_val(PREC, &m / 2u32);
    let mut pow = Float::with_val(PREC, 0.5); // 2^(n−1)
    for _ in 0..64 {
        let c = Float::with_val(PREC, &a - &b) / 2u32;
        let an = Float::with_val(PREC, &a + &b) / 2u32;
        let bn = Float::with_val(PREC, &a * &b).sqrt();
        a = an;
        b = bn;
        pow *= 2u32;
        let c2 = Float::with_val(PREC, c.square_ref()) * &pow;
        let small = c2.is_zero() || c2.get_exp().unwrap_or(0) < -(PREC as i32) - 20;
        sum += c2;
        if small {
            break;
        }
    }
    let k = pi() / (a * 2u32);
    k * (1 - sum)
}

/// K(m) by quadrature: R_F(0, m_c, 1) (the cross-check of [`k_agm_mp`]).
pub fn k_quad_mp(mc: &Float) -> Float {
    rf_mp(&fl(0.0), mc, &fl(1.0))
}

/// E(m) by quadrature: R_F(0, m_c, 1) − (m/3) R_D(0, m_c, 1) (DLMF 19.25.1).
pub fn e_quad_mp(mc: &Float) -> Float {
    let m = Float::with_val(PREC, 1 - mc);
    let z = fl(0.0);
    let one = fl(1.0);
    rf_mp(&z, mc, &one) - m * rd_mp(&z, mc, &one) / 3u32
}

/// Π(n|m) from n_c = 1 − n and m_c: K + (n/3) R_J(0, m_c, 1, n_c) (DLMF 19.25.2); n_c < 0
/// (n > 1) gives the Cauchy principal value.
pub fn pi_complete_mp(nc: &Float, mc: &Float) -> Float {
    pi_complete_cond_mp(nc, mc).0
}

/// [`pi_complete_mp`] with its cancellation factor κ (≈ 1 for n < 1; large near a zero of
/// the principal value).
pub fn pi_complete_cond_mp(nc: &Float, mc: &Float) -> (Float, f64) {
    let n = Float::with_val(PREC, 1 - nc);
    let k = k_agm_mp(mc);
    if n.is_zero() {
        return (k, 1.0);
    }
    let (rj, krj) = rj_cond_mp(&fl(0.0), mc, &fl(1.0), nc);
    let part = n * rj / 3u32;
    let abs = Float::with_val(PREC, &*part.as_abs()) * krj + &k;
    let v = k + part;
    let kap = kappa(&abs, &v);
    (v, kap)
}

/// K(m) reference (`m` ≤ 1).
pub fn ellip_k(m: f64) -> Float {
    k_agm_mp(&Float::with_val(PREC, 1 - fl(m)))
}
/// K reference from m_c (exact).
pub fn ellip_k_mc(mc: f64) -> Float {
    k_agm_mp(&fl(mc))
}
/// E(m) reference.
pub fn ellip_e(m: f64) -> Float {
    e_agm_mp(&Float::with_val(PREC, 1 - fl(m)))
}
/// E reference from m_c (exact).
pub fn ellip_e_mc(mc: f64) -> Float {
    e_agm_mp(&fl(mc))
}
/// Π(n|m) reference (n ≠ 1; n > 1: principal value).
pub fn ellip_pi(n: f64, m: f64) -> Float {
    pi_complete_mp(
        &Float::with_val(PREC, 1 - fl(n)),
        &Float::with_val(PREC, 1 - fl(m)),
    )
}
/// [`ellip_pi`] with its cancellation factor κ.
pub fn ellip_pi_cond(n: f64, m: f64) -> (Float, f64) {
    pi_complete_cond_mp(
        &Float::with_val(PREC, 1 - fl(n)),
        &Float::with_val(PREC, 1 - fl(m)),
    )
}
/// Π reference from the complementary parameters, exact: n = 1 − n_c and m = 1 − m_c in MPFR
/// (the kernel's `ellip_pi_c(n, n_c, m_c)` is then given n = fl(1 − n_c)).
pub fn ellip_pi_c(nc: f64, mc: f64) -> Float {
    pi_complete_mp(&fl(nc), &fl(mc))
}
/// [`ellip_pi_c`] with its cancellation factor κ.
pub fn ellip_pi_c_cond(nc: f64, mc: f64) -> (Float, f64) {
    pi_complete_cond_mp(&fl(nc), &fl(mc))
}

// ---------------------------------------------------------------------------------------------
// Incomplete integrals.

/// φ = kπ + φᵣ with |φᵣ| ≤ π/2 (exact in MPFR for |φ| < 2^200). Returns (k, φᵣ).
pub fn reduce_phi(phi: &Float) -> (i64, Float) {
    let p = pi();
    // Round to the nearest integer in MPFR (rounding φ/π to f64 first could turn 0.49999… into
    // 0.5 and pick the wrong period).
    let k = Float::with_val(PREC, phi / &p).round().to_f64();
    let r = Float::with_val(PREC, phi - Float::with_val(PREC, &p * k));
    (k as i64, r)
}

struct Reduced {
    k: i64,
    s: Float,
    c2: Float,
    d2: Float,
}

fn reduce(phi: &Float, m: &Float, mc: &Float) -> Reduced {
    let (k, r) = reduce_phi(phi);
    let s = Float::with_val(PREC, r.sin_ref());
    let c = r.cos();
    let c2 = Float::with_val(PREC, c.square_ref());
    // Δ² = m_c + m c² (m ≤ 1: both terms ≥ 0) or c² + m_c s² (m > 1: both terms of size ≤ 1,
    // where m c² + m_c would cancel like m, e.g. 1e102 at m = 1e102)
    let d2 = if mc.is_sign_negative() && !mc.is_zero() {
        let s2 = Float::with_val(PREC, s.square_ref());
        Float::with_val(PREC, mc * &s2) + &c2
    } else {
        Float::with_val(PREC, m * &c2) + mc
    };
    Reduced { k, s, c2, d2 }
}

/// F(φ|m) with m and m_c = 1 − m both given (the value of m_c is the one used in Δ²).
pub fn f_mp(phi: &Float, m: &Float, mc: &Float) -> Float {
    let r = reduce(phi, m, mc);
    let mut v = r.s.clone() * rf_mp(&r.c2, &r.d2, &fl(1.0));
    if r.k != 0 {
        v += k_agm_mp(mc) * (2 * r.k);
    }
    v
}

/// The one pass of E(φ|m) and Π(n;φ|m) over the reduced amplitude `r` (s = sin φ_r,
/// c² = cos² φ_r, d² = Δ²): ∫ t (s/2 + c1/(t + p)) / √((t + c²)(t + d²)(t + 1)) du by
/// [`log_trap_abs`], with its h·Σ|terms|.
fn one_pass(r: &Reduced, c1: Float, p: &Float) -> (Float, Float) {
    let one = fl(1.0);
    let c0 = Float::with_val(PREC, &r.s / 2u32);
    let lin = [(c1, p)];
    let a = [&r.c2, &r.d2, &one];
    log_trap_abs(
        &Integrand {
            a: &a,
            c0,
            lin: &lin,
        },
        LOG_TRAP_H,
        true,
    )
}

/// E(φ|m) with m and m_c given.
pub fn einc_mp(phi: &Float, m: &Float, mc: &Float) -> Float {
    let r = reduce(phi, m, mc);
    let s3 = Float::with_val(PREC, r.s.square_ref()) * &r.s;
    // One pass: s R_F − (m s³/3) R_D = ∫ t (s/2 − (m s³/2)/(t + 1)) / √(…) du.
    let c1 = -Float::with_val(PREC, m * &s3) / 2u32;
    let (mut v, _) = one_pass(&r, c1, &fl(1.0));
    if r.k != 0 {
        v += e_agm_mp(mc) * (2 * r.k);
    }
    v
}

/// Π(n;φ|m) with n, m, m_c given (n sin²φ > 1 somewhere on the path: principal value).
pub fn piinc_mp(n: &Float, phi: &Float, m: &Float, mc: &Float) -> Float {
    piinc_cond_mp(n, phi, m, mc).0
}

/// [`piinc_mp`] with its cancellation factor κ.
pub fn piinc_cond_mp(n: &Float, phi: &Float, m: &Float, mc: &Float) -> (Float, f64) {
    let r = reduce(phi, m, mc);
    let s2 = Float::with_val(PREC, r.s.square_ref());
    let s3 = Float::with_val(PREC, &s2 * &r.s);
    let p = Float::with_val(PREC, 1u32 - Float::with_val(PREC, n * &s2));
    // One pass: s R_F + (n s³/3) R_J = ∫ t (s/2 + (n s³/2)/(t + p)) / √(…) du.
    let c1 = Float::with_val(PREC, n * &s3) / 2u32;
    let (mut v, mut abs) = one_pass(&r, c1, &p);
    if r.k != 0 {
        let nc = Float::with_val(PREC, 1 - n);
        let (pc, kc) = pi_complete_cond_mp(&nc, mc);
        let part = pc * (2 * r.k);
        abs += Float::with_val(PREC, &*part.as_abs()) * kc;
        v += part;
    }
    let kap = kappa(&abs, &v);
    (v, kap)
}

/// F(φ|m) reference at `f64` inputs.
pub fn ellip_f(phi: f64, m: f64) -> Float {
    let m = fl(m);
    f_mp(&fl(phi), &m, &Float::with_val(PREC, 1 - &m))
}
/// E(φ|m) reference at `f64` inputs.
pub fn ellip_einc(phi: f64, m: f64) -> Float {
    let m = fl(m);
    einc_mp(&fl(phi), &m, &Float::with_val(PREC, 1 - &m))
}
/// Π(n;φ|m) reference at `f64` inputs.
pub fn ellip_piinc(n: f64, phi: f64, m: f64) -> Float {
    ellip_piinc_cond(n, phi, m).0
}
/// [`ellip_piinc`] with its cancellation factor κ.
pub fn ellip_piinc_cond(n: f64, phi: f64, m: f64) -> (Float, f64) {
    let m = fl(m);
    piinc_cond_mp(&fl(n), &fl(phi), &m, &Float::with_val(PREC, 1 - &m))
}

// ---------------------------------------------------------------------------------------------
// The definitions, by tanh-sinh quadrature over θ (cross-checks).

/// Tanh-sinh (double-exponential) quadrature and the Legendre integrals from their definitions
/// as integrals over θ: the second, independent method for the cross-checks.
pub mod theta {
    use super::{fl, pi};
    use crate::PREC;
    use rug::Float;

    /// Nodes (distance to the nearer end as a fraction of the half-length, and weight) of the
    /// tanh-sinh rule with step 2^-level, cut where the distance falls below 2^-220.
    pub struct Rule {
        /// (d_k, w_k) for k ≥ 1; node at ±(1 − d_k).
        pub nodes: Vec<(Float, Float)>,
        /// Weight at the centre (π/2) times h.
        pub w0: Float,
        /// Step.
        pub h: f64,
    }

    impl Rule {
        /// The rule with step 2^-level.
        pub fn new(level: u32) -> Rule {
            let h = (0.5f64).powi(level as i32);
            let half_pi = pi() / 2u32;
            let mut nodes = Vec::new();
            let mut k = 1u32;
            loop {
                let t = Float::with_val(PREC, h * k as f64);
                let sh = Float::with_val(PREC, t.sinh_ref());
                let ch = t.cosh();
                let u = Float::with_val(PREC, &half_pi * &sh);
                // d = 1 − tanh u = 2/(e^{2u} + 1); w = (π/2) cosh t / cosh² u.
                let e2 = Float::with_val(PREC, &u * 2u32).exp();
                let ep1 = Float::with_val(PREC, &e2 + 1u32);
                let d = Float::with_val(PREC, 2u32 / &ep1);
                let w = Float::with_val(PREC, &half_pi * &ch) * 4u32 * &e2
                    / Float::with_val(PREC, ep1.square_ref())
                    * h;
                if d.get_exp().unwrap_or(i32::MIN) < -220 {
                    break;
                }
                nodes.push((d, w));
                k += 1;
            }
            Rule {
                nodes,
                w0: Float::with_val(PREC, &half_pi * h),
                h,
            }
        }

        /// ∫_a^b f.
        pub fn integrate(&self, a: &Float, b: &Float, f: &mut dyn FnMut(&Float) -> Float) -> Float {
            let half = Float::with_val(PREC, b - a) / 2u32;
            let mid = Float::with_val(PREC, a + &half);
            let mut s = f(&mid) * &self.w0;
            for (d, w) in &self.nodes {
                let off = Float::with_val(PREC, &half * d);
                let xl = Float::with_val(PREC, a + &off);
                let xr = Float::with_val(PREC, b - &off);
                s += (f(&xl) + f(&xr)) * w;
            }
            s * half
        }
    }

    fn delta(m: &Float, th: &Float) -> Float {
        let s = Float::with_val(PREC, th.sin_ref());
        let s2 = s.square();
        Float::with_val(PREC, 1u32 - Float::with_val(PREC, m * &s2)).sqrt()
    }

    /// ∫₀^φ g over pieces split at the multiples of π/2 between 0 and φ (φ ≥ 0).
    fn split(rule: &Rule, phi: &Float, g: &mut dyn FnMut(&Float) -> Float) -> Float {
        let hp = pi() / 2u32;
        let mut a = fl(0.0);
        let mut s = fl(0.0);
        loop {
            let next = Float::with_val(PREC, &a + &hp);
            if next >= *phi {
                s += rule.integrate(&a, phi, g);
                return s;
            }
            s += rule.integrate(&a, &next, g);
            a = next;
        }
    }

    fn odd(phi: &Float, mut v: impl FnMut(&Float) -> Float) -> Float {
        if phi.is_sign_negative() {
            -v(&Float::with_val(PREC, -phi))
        } else {
            v(phi)
        }
    }

    /// F(φ|m) = ∫₀^φ dθ/√(1 − m sin²θ).
    pub fn f(rule: &Rule, phi: f64, m: f64) -> Float {
        let m = fl(m);
        odd(&fl(phi), |p| {
            split(rule, p, &mut |th| delta(&m, th).recip())
        })
    }

    /// E(φ|m) = ∫₀^φ √(1 − m sin²θ) dθ.
    pub fn einc(rule: &Rule, phi: f64, m: f64) -> Float {
        let m = fl(m);
        odd(&fl(phi), |p| split(rule, p, &mut |th| delta(&m, th)))
    }

    fn pi_integrand(n: &Float, m: &Float, th: &Float) -> Float {
        let s = Float::with_val(PREC, th.sin_ref());
        let s2 = s.square();
        let one_ns2 = Float::with_val(PREC, 1u32 - Float::with_val(PREC, n * &s2));
        let d = Float::with_val(PREC, 1u32 - Float::with_val(PREC, m * &s2)).sqrt();
        (one_ns2 * d).recip()
    }

    /// Π(n;φ|m) = ∫₀^φ dθ/((1 − n sin²θ)√(1 − m sin²θ)) for any real φ. The path is split at
    /// the multiples of π/2; for n > 1 each piece holds at most one pole θₚ (sin²θₚ = 1/n),
    /// taken as a Cauchy principal value by folding about it:
    /// ∫_a^{θₚ−w} + ∫₀^w [g(θₚ+s) + g(θₚ−s)] ds + ∫_{θₚ+w}^b, w = min(θₚ − a, b − θₚ).
    pub fn piinc(rule: &Rule, n: f64, phi: f64, m: f64) -> Float {
        let n = fl(n);
        let m = fl(m);
        let th0 = if n > 1 {
            Some(Float::with_val(PREC, n.sqrt_ref()).recip().asin())
        } else {
            None
        };
        odd(&fl(phi), |p| {
            let hp = pi() / 2u32;
            let mut g = |th: &Float| pi_integrand(&n, &m, th);
            let mut v = fl(0.0);
            let mut j = 0u32;
            loop {
                let a = Float::with_val(PREC, &hp * j);
                if a >= *p {
                    return v;
                }
                let full = Float::with_val(PREC, &hp * (j + 1));
                let b = if full < *p { full } else { p.clone() };
                // The pole in this piece, if any: jπ/2 + θ₀ (j even) or (j+1)π/2 − θ₀ (j odd).
                let pole = th0.as_ref().and_then(|t0| {
                    let tp = if j.is_multiple_of(2) {
                        Float::with_val(PREC, &a + t0)
                    } else {
                        Float::with_val(PREC, &hp * (j + 1)) - t0
                    };
                    if tp > a && tp < b {
                        Some(tp)
                    } else {
                        None
                    }
                });
                match pole {
                    None => v += rule.integrate(&a, &b, &mut g),
                    Some(tp) => v += fold(rule, &a, &b, &tp, &mut g),
                }
                j += 1;
            }
        })
    }

    /// Principal value of ∫_a^b g with a simple pole at tp ∈ (a, b).
    fn fold(
        rule: &Rule,
        a: &Float,
        b: &Float,
        tp: &Float,
        g: &mut dyn FnMut(&Float) -> Float,
    ) -> Float {
        let wl = Float::with_val(PREC, tp - a);
        let wr = Float::with_val(PREC, b - tp);
        let w = if wl < wr { wl } else { wr };
        let mut v = fl(0.0);
        let l = Float::with_val(PREC, tp - &w);
        if l > *a {
            v += rule.integrate(a, &l, g);
        }
        let r = Float::with_val(PREC, tp + &w);
        if r < *b {
            v += rule.integrate(&r, b, g);
        }
        // The folded piece: the odd part of the pole cancels exactly. Nodes closer than
        // 2^-150 to the pole are skipped: there the fold has lost its digits to the rounding of
        // the pole's position, and their true contribution is below 2^-150.
        let tiny = Float::with_val(PREC, 1) >> 150;
        let zero = fl(0.0);
        v += rule.integrate(&zero, &w, &mut |s: &Float| {
            if *s < tiny {
                return fl(0.0);
            }
            let tpl = Float::with_val(PREC, tp + s);
            let tmi = Float::with_val(PREC, tp - s);
            g(&tpl) + g(&tmi)
        });
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(a: &Float, b: &Float) -> f64 {
        let d = Float::with_val(PREC, a - b).abs();
        (d / Float::with_val(PREC, &*b.as_abs())).to_f64()
    }

    #[test]
    fn special_values() {
        // R_F(x,x,x) = x^(-1/2), R_D(x,x,x) = R_J(x,x,x,x) = x^(-3/2), R_C(0, 1) = π/2.
        for x in [1e-300, 0.3, 1.0, 7.5, 1e300] {
            let r = Float::with_val(PREC, fl(x).sqrt().recip());
            assert!(rel(&rf(x, x, x), &r) < 1e-40, "rf {x}");
            let r3 = Float::with_val(PREC, r.square_ref()) * &r;
            assert!(rel(&rd(x, x, x), &r3) < 1e-40, "rd {x}");
            assert!(rel(&rj(x, x, x, x), &r3) < 1e-40, "rj {x}");
        }
        let half_pi = pi() / 2u32;
        assert!(rel(&rc(0.0, 1.0), &half_pi) < 1e-80);
        assert!(rel(&rc_quad_mp(&fl(0.0), &fl(1.0)), &half_pi) < 1e-40);
        // K(0) = E(0) = π/2; E(1) = 1.
        assert!(rel(&ellip_k(0.0), &half_pi) < 1e-80);
        assert!(rel(&ellip_e(0.0), &half_pi) < 1e-80);
        assert!(rel(&ellip_e(1.0), &fl(1.0)) < 1e-80);
    }
}
