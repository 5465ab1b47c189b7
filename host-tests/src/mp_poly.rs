//! MPFR references for polynomial roots, independent of the kernel's method.
//!
//! Real roots are isolated by the critical points (the real roots of p', found recursively down to
//! degree 1) and the Cauchy bound; every sign change between consecutive points holds exactly one
//! root, found by bracketed Newton (bisection whenever a Newton step leaves the bracket). A critical
//! point where |p| is at the working-precision floor is a multiple root (multiplicity one more than
//! in p'). All arithmetic at [`crate::PREC`] bits.
// Host-side reference code: indexing into vectors it has just built is clearer than `get`.
#![allow(clippy::indexing_slicing, clippy::unwrap_used)]

use crate::rng::Rng;
use crate::PREC;
use rug::Float;

fn f(x: f64) -> Float {
    Float::with_val(PREC, x)
}

/// Coefficients (highest degree first) of `lead · Π (x − rᵢ)`, exact in MPFR.
pub fn poly_from_roots(lead: &Float, roots: &[Float]) -> Vec<Float> {
    let mut c = vec![lead.clone()];
    for r in roots {
        let mut n = vec![Float::with_val(PREC, 0); c.len() + 1];
        for (i, ci) in c.iter().enumerate() {
            n[i] += ci;
            n[i + 1] -= Float::with_val(PREC, ci * r);
        }
        c = n;
    }
    c
}

/// Coefficients of the given `f64`s, exactly.
pub fn exact(c: &[f64]) -> Vec<Float> {
    c.iter().map(|&x| f(x)).collect()
}

/// p(x) by Horner, and Σ|cᵢ||x|ⁱ (the scale of the rounding floor).
pub fn eval(c: &[Float], x: &Float) -> (Float, Float) {
    let mut p = Float::with_val(PREC, 0);
    let mut s = Float::with_val(PREC, 0);
    let ax = Float::with_val(PREC, x.abs_ref());
    for ci in c {
        p = p * x + ci;
        s = s * &ax + Float::with_val(PREC, ci.abs_ref());
    }
    (p, s)
}

fn derivative(c: &[Float]) -> Vec<Float> {
    let n = c.len() - 1;
    c.iter()
        .take(n)
        .enumerate()
        .map(|(i, ci)| Float::with_val(PREC, ci * ((n - i) as u32)))
        .collect()
}

/// Strip leading zero coefficients.
fn trim(c: &[Float]) -> Vec<Float> {
    let k = c.iter().position(|x| !x.is_zero()).unwrap_or(c.len());
    c[k..].to_vec()
}

/// The real roots of `c` (highest degree first, not all zero), ascending, with multiplicity.
pub fn real_roots(c: &[Float]) -> Vec<Float> {
    let c = trim(c);
    let deg = c.len().saturating_sub(1);
    if deg == 0 {
        return vec![];
    }
    if deg == 1 {
        return vec![-Float::with_val(PREC, &c[1] / &c[0])];
    }
    // Cauchy bound.
    let mut bound = Float::with_val(PREC, 0);
    for ci in &c[1..] {
        let q = Float::with_val(PREC, ci / &c[0]).abs();
        if q > bound {
            bound = q;
        }
    }
    bound += 1;
    let crit = real_roots(&derivative(&c));
    // Distinct critical points with their multiplicity in p'.
    let mut pts: Vec<(Float, usize)> = Vec::new();
    for x in crit {
        match pts.last_mut() {
            Some((y, m)) if *y == x => *m += 1,
            _ => pts.push((x, 1)),
        }
    }
    let tiny = Float::with_val(PREC, 1) >> (PREC - 48);
    let mut roots = Vec::new();
    // Points: -bound, crit..., +bound with their p values (zero if at the floor).
    let mut grid: Vec<(Float, Float, usize)> = Vec::new();
    grid.push((-bound.clone(), eval(&c, &-bound.clone()).0, 0));
    for (x, m) in pts {
        let (p, s) = eval(&c, &x);
        let z = Float::with_val(PREC, p.abs_ref()) <= Float::with_val(PREC, &s * &tiny);
        if z {
            for _ in 0..=m {
                roots.push(x.clone());
            }
            grid.push((x, Float::with_val(PREC, 0), m));
        } else {
            grid.push((x, p, m));
        }
    }
    grid.push((bound.clone(), eval(&c, &bound).0, 0));
    for w in grid.windows(2) {
        let (l, pl, _) = &w[0];
        let (r, pr, _) = &w[1];
        if pl.is_zero() || pr.is_zero() {
            continue;
        }
        if pl.is_sign_negative() != pr.is_sign_negative() {
            roots.push(bracketed(&c, l.clone(), r.clone(), pl.is_sign_negative()));
        }
    }
    roots.sort_by(|a, b| a.partial_cmp(b).unwrap());
    roots
}

/// One Newton step safeguarded by bisection on the bracket (lo, hi) of a sign change, at `prec`
/// bits: the end with the sign of f(x) moves to x (`neg_lo`: f(lo) < 0), then the iterate is
/// x − f(x)/f′(x), or the midpoint where f′(x) = 0 or the Newton iterate leaves (lo, hi).
pub fn bracketed_newton_step(
    x: &Float,
    fx: &Float,
    dfx: &Float,
    lo: &mut Float,
    hi: &mut Float,
    neg_lo: bool,
    prec: u32,
) -> Float {
    if fx.is_sign_negative() == neg_lo {
        lo.clone_from(x);
    } else {
        hi.clone_from(x);
    }
    let xn = if dfx.is_zero() {
        Float::with_val(prec, &*lo + &*hi) / 2u32
    } else {
        Float::with_val(prec, x - Float::with_val(prec, fx / dfx))
    };
    if xn > *lo && xn < *hi {
        xn
    } else {
        Float::with_val(prec, &*lo + &*hi) / 2u32
    }
}

/// Root in (l, r) where p(l) has sign `neg_left` and p(r) the other: bracketed Newton.
fn bracketed(c: &[Float], mut l: Float, mut r: Float, neg_left: bool) -> Float {
    let dc = derivative(c);
    let mut x = Float::with_val(PREC, &l + &r) / 2u32;
    for _ in 0..4000 {
        let (p, _) = eval(c, &x);
        if p.is_zero() {
            return x;
        }
        let (dp, _) = eval(&dc, &x);
        let nx = bracketed_newton_step(&x, &p, &dp, &mut l, &mut r, neg_left, PREC);
        let diff = Float::with_val(PREC, &nx - &x).abs();
        let scale = Float::with_val(PREC, nx.abs_ref()) >> (PREC - 4);
        x = nx;
        if diff <= scale || Float::with_val(PREC, &r - &l) <= scale {
            break;
        }
    }
    x
}

/// Complex roots of a real quartic or lower: not needed by the tests beyond the real ones.
/// The real roots of the elastica cubic p3 for exact (λ, tP, a): coefficients
/// ε3 = 1, ε2 = λ² − 2a, ε1 = 4λtP − 2λ²a + a² − 4, ε0 = (λa − 2tP)² (paper eq. 2.27) in MPFR.
pub fn elastica_eps(lambda: f64, tp: f64, a: f64) -> [Float; 4] {
    let l = f(lambda);
    let t = f(tp);
    let a = f(a);
    let l2 = Float::with_val(PREC, &l * &l);
    let e2 = Float::with_val(PREC, &l2 - Float::with_val(PREC, &a * 2u32));
    let e1 = Float::with_val(PREC, &l * &t) * 4u32 - Float::with_val(PREC, &l2 * &a) * 2u32
        + Float::with_val(PREC, &a * &a)
        - 4u32;
    let q = Float::with_val(PREC, &l * &a) - Float::with_val(PREC, &t * 2u32);
    let e0 = Float::with_val(PREC, &q * &q);
    [f(1.0), e2, e1, e0]
}

/// A random polynomial of degree `deg` from chosen roots, exact in MPFR: real roots of random
/// sign and log-uniform magnitude in [1e-3, 1e3], and (with probability 0.3 while two degrees
/// are left) complex pairs re ± i·im of such a re and a log-uniform im; the leading coefficient
/// log-uniform in [1e-3, 1e3] too. Draws from `rng` in that order.
pub fn random_from_roots(rng: &mut Rng, deg: usize) -> Vec<Float> {
    let mut real = vec![];
    let mut pairs = vec![];
    let mut left = deg;
    while left > 0 {
        let mag = rng.log_uniform(1e-3, 1e3);
        let sgn = if rng.unit() < 0.5 { -1.0 } else { 1.0 };
        if left >= 2 && rng.unit() < 0.3 {
            pairs.push((sgn * mag, rng.log_uniform(1e-3, 1e3)));
            left -= 2;
        } else {
            real.push(sgn * mag);
            left -= 1;
        }
    }
    let lead = rng.log_uniform(1e-3, 1e3);
    poly_from_factors(lead, &real, &pairs)
}

/// Coefficients of `lead · Π(x − rᵢ) · Π((x − re)² + im²)`, exact in MPFR.
pub fn poly_from_factors(lead: f64, real: &[f64], pairs: &[(f64, f64)]) -> Vec<Float> {
    let rr: Vec<Float> = real.iter().map(|&x| f(x)).collect();
    let mut c = poly_from_roots(&f(lead), &rr);
    for &(re, im) in pairs {
        let b = Float::with_val(PREC, f(re) * -2i32);
        let k = Float::with_val(PREC, f(re) * f(re)) + Float::with_val(PREC, f(im) * f(im));
        let q = [f(1.0), b, k];
        let mut n = vec![Float::with_val(PREC, 0); c.len() + 2];
        for (i, ci) in c.iter().enumerate() {
            for (j, qj) in q.iter().enumerate() {
                n[i + j] += Float::with_val(PREC, ci * qj);
            }
        }
        c = n;
    }
    c
}

/// Polynomial product (highest degree first).
pub fn mul(p: &[Float], q: &[Float]) -> Vec<Float> {
    let mut n = vec![Float::with_val(PREC, 0); p.len() + q.len() - 1];
    for (i, a) in p.iter().enumerate() {
        for (j, b) in q.iter().enumerate() {
            n[i + j] += Float::with_val(PREC, a * b);
        }
    }
    n
}

/// Polynomial sum (highest degree first, aligned at the constant term).
pub fn add(p: &[Float], q: &[Float]) -> Vec<Float> {
    let n = p.len().max(q.len());
    let mut out = vec![Float::with_val(PREC, 0); n];
    for (i, a) in p.iter().enumerate() {
        out[n - p.len() + i] += a;
    }
    for (i, b) in q.iter().enumerate() {
        out[n - q.len() + i] += b;
    }
    out
}

/// Δ(a) of the elastica cubic for fixed (λ, tP) as a polynomial in a (degree 4, Appendix D),
/// from D = ε2²ε1² − 4ε1³ − 4ε2³ε0 − 27ε0² + 18ε2ε1ε0 with εk polynomials in a.
pub fn elastica_delta_in_a(lambda: f64, tp: f64) -> Vec<Float> {
    let l = f(lambda);
    let t = f(tp);
    let l2 = Float::with_val(PREC, &l * &l);
    // ε2 = −2a + λ²
    let e2 = vec![f(-2.0), l2.clone()];
    // ε1 = a² − 2λ² a + 4λtP − 4
    let e1 = vec![
        f(1.0),
        Float::with_val(PREC, &l2 * -2i32),
        Float::with_val(PREC, &l * &t) * 4u32 - 4u32,
    ];
    // ε0 = (λa − 2tP)² = λ²a² − 4λtP a + 4tP²
    let e0 = vec![
        l2.clone(),
        Float::with_val(PREC, &l * &t) * -4i32,
        Float::with_val(PREC, &t * &t) * 4u32,
    ];
    let k = |c: i32, p: Vec<Float>| -> Vec<Float> {
        p.into_iter()
            .map(|x| Float::with_val(PREC, x * c))
            .collect()
    };
    let t1 = mul(&mul(&e2, &e2), &mul(&e1, &e1));
    let t2 = k(-4, mul(&mul(&e1, &e1), &e1));
    let t3 = k(-4, mul(&mul(&mul(&e2, &e2), &e2), &e0));
    let t4 = k(-27, mul(&e0, &e0));
    let t5 = k(18, mul(&mul(&e2, &e1), &e0));
    let s = add(&add(&add(&add(&t1, &t2), &t3), &t4), &t5);
    trim(&s)
}
