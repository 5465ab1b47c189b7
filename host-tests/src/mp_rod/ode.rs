//! The equilibrium ODE r'' = M × r', M = e_k × r + λ e_k = (−y, x, λ) (eq. 2.22, ERRATA B20),
//! integrated by a Taylor-series method of order [`ORDER`] in MPFR, and the residual of eq. 2.22
//! from central differences of a reference rod.
//!
//! Taylor coefficients (x_k = x^(k)(s0)/k!) of the bilinear system r' = t, t' = M(r) × t:
//!   r_{k+1} = t_k/(k+1),
//!   t_{k+1} = (1/(k+1)) Σ_{j=0}^{k} M_j × t_{k−j},  M_j = (−y_j, x_j, λ δ_{j0}).
//! The step h is chosen from the last two coefficients so that |c_k| h^k ≤ 2^−(PREC+8) · scale.
//! tP does not appear: it is the conserved r'·M of the initial state.

use super::closed::RefRod;
use rug::Float;

/// Order of the Taylor method.
pub const ORDER: usize = 100;

const P: u32 = crate::PREC;

/// (r, r') at some s.
#[derive(Clone, Debug)]
pub struct OdeState {
    /// Position.
    pub r: [Float; 3],
    /// Tangent r'.
    pub t: [Float; 3],
}

fn z() -> Float {
    Float::with_val(P, 0)
}

/// max |vᵢ| of a 3-vector (at [`crate::PREC`]).
pub fn norm_inf(v: &[Float; 3]) -> Float {
    let mut m = z();
    for x in v {
        let a = Float::with_val(P, x.abs_ref());
        if a > m {
            m = a;
        }
    }
    m
}

/// The step of a Taylor method: `safety · hmax` (`hmax` the radius its last coefficients
/// allow) in the sign of `h_max` where that is below |h_max|, else `h_max` itself.
pub fn taylor_step(h_max: &Float, hmax: f64, safety: f64) -> Float {
    let hlim = Float::with_val(P, h_max.abs_ref());
    if Float::with_val(P, hmax * safety) < hlim {
        let hh = Float::with_val(P, hmax * safety);
        if h_max.is_sign_negative() {
            -hh
        } else {
            hh
        }
    } else {
        h_max.clone()
    }
}

/// One Taylor step of size h (signed) if it is admissible; returns the new state and the step
/// actually taken (≤ |h_max| in size, in the sign of h_max).
fn step(lambda: &Float, st: &OdeState, h_max: &Float) -> (OdeState, Float) {
    let n = ORDER;
    let mut r: Vec<[Float; 3]> = Vec::with_capacity(n + 1);
    let mut t: Vec<[Float; 3]> = Vec::with_capacity(n + 1);
    r.push(st.r.clone());
    t.push(st.t.clone());
    for k in 0..n {
        let kk = (k + 1) as u32;
        let rn = [
            Float::with_val(P, &t[k][0] / kk),
            Float::with_val(P, &t[k][1] / kk),
            Float::with_val(P, &t[k][2] / kk),
        ];
        // Σ_j M_j × t_{k−j}: (x_j tz − λδ ty, λδ tx + y_j tz, −y_j ty − x_j tx)
        let mut sx = z();
        let mut sy = z();
        let mut sz = z();
        for j in 0..=k {
            let (xj, yj) = (&r[j][0], &r[j][1]);
            let tk = &t[k - j];
            sx += Float::with_val(P, xj * &tk[2]);
            sy += Float::with_val(P, yj * &tk[2]);
            sz -= Float::with_val(P, yj * &tk[1]);
            sz -= Float::with_val(P, xj * &tk[0]);
        }
        sx -= Float::with_val(P, lambda * &t[k][1]);
        sy += Float::with_val(P, lambda * &t[k][0]);
        let tn = [sx / kk, sy / kk, sz / kk];
        r.push(rn);
        t.push(tn);
    }
    // Step size from the last two coefficients.
    let scale = {
        let a = norm_inf(&st.r);
        let b = norm_inf(&st.t);
        let m = if a > b { a } else { b };
        m.to_f64().max(1.0)
    };
    let ln_tol = -((P + 8) as f64) * std::f64::consts::LN_2 + scale.ln();
    let mut hmax = f64::INFINITY;
    for k in [n - 1, n] {
        let a = norm_inf(&r[k]);
        let b = norm_inf(&t[k]);
        let c = if a > b { a } else { b };
        if !c.is_zero() {
            let lc = c.ln().to_f64();
            let hk = ((ln_tol - lc) / k as f64).exp();
            hmax = hmax.min(hk);
        }
    }
    let h = taylor_step(h_max, hmax, 0.9);
    // Horner.
    let mut nr: [Float; 3] = std::array::from_fn(|_| z());
    let mut nt: [Float; 3] = std::array::from_fn(|_| z());
    for k in (0..=n).rev() {
        for i in 0..3 {
            nr[i] = Float::with_val(P, &nr[i] * &h) + &r[k][i];
            nt[i] = Float::with_val(P, &nt[i] * &h) + &t[k][i];
        }
    }
    (OdeState { r: nr, t: nt }, h)
}

/// Integrate from s0 to s1 (either direction). Returns the state at s1 and the number of steps.
pub fn integrate(lambda: &Float, st: &OdeState, s0: &Float, s1: &Float) -> (OdeState, usize) {
    let mut s = Float::with_val(P, s0);
    let mut cur = st.clone();
    let mut steps = 0usize;
    while s != *s1 && steps < 10_000_000 {
        let rem = Float::with_val(P, s1 - &s);
        let (nx, h) = step(lambda, &cur, &rem);
        cur = nx;
        if h == rem {
            s = Float::with_val(P, s1);
        } else {
            s += &h;
        }
        steps += 1;
    }
    (cur, steps)
}

/// Equilibrium residual of eq. 2.22 at s, from 6th-order central differences (h = 2^−40) of the
/// reference closed form: returns (|r' × r'' + tP r' − (e_k × r + λ e_k)|_∞, ||r'| − 1|,
/// |r'_fd − t_closed|_∞) where the last compares the differenced tangent with the rod's own.
pub fn residual(rod: &RefRod, s: &Float) -> (Float, Float, Float) {
    let h: Float = Float::with_val(P, 1) >> 40;
    let ss: Vec<Float> = (-3i32..=3)
        .map(|j| Float::with_val(P, s + Float::with_val(P, &h * j)))
        .collect();
    let pts = rod.eval_many(&ss);
    let rr: Vec<&[Float; 3]> = pts.iter().map(|p| &p.r).collect();
    let d1c = [-1i32, 9, -45, 0, 45, -9, 1];
    let d2c = [2i32, -27, 270, -490, 270, -27, 2];
    let comb = |c: &[i32; 7], i: usize| -> Float {
        let mut acc: Float = z();
        for (cj, pj) in c.iter().zip(rr.iter()) {
            acc += Float::with_val(P, &pj[i] * *cj);
        }
        acc
    };
    let h2 = Float::with_val(P, h.square_ref());
    let d1: [Float; 3] = std::array::from_fn(|i| comb(&d1c, i) / Float::with_val(P, &h * 60u32));
    let d2: [Float; 3] = std::array::from_fn(|i| comb(&d2c, i) / Float::with_val(P, &h2 * 180u32));
    let r0 = &pts[3].r;
    // r' × r''
    let cx = Float::with_val(P, &d1[1] * &d2[2]) - Float::with_val(P, &d1[2] * &d2[1]);
    let cy = Float::with_val(P, &d1[2] * &d2[0]) - Float::with_val(P, &d1[0] * &d2[2]);
    let cz = Float::with_val(P, &d1[0] * &d2[1]) - Float::with_val(P, &d1[1] * &d2[0]);
    let tp = &rod.tp;
    let res = [
        cx + Float::with_val(P, tp * &d1[0]) + &r0[1],
        cy + Float::with_val(P, tp * &d1[1]) - &r0[0],
        cz + Float::with_val(P, tp * &d1[2]) - &rod.lambda,
    ];
    let nrm2 = Float::with_val(P, d1[0].square_ref())
        + Float::with_val(P, d1[1].square_ref())
        + Float::with_val(P, d1[2].square_ref());
    let unit = (nrm2.sqrt() - 1u32).abs();
    let tdiff = [
        Float::with_val(P, &d1[0] - &pts[3].t[0]),
        Float::with_val(P, &d1[1] - &pts[3].t[1]),
        Float::with_val(P, &d1[2] - &pts[3].t[2]),
    ];
    (norm_inf(&res), unit, norm_inf(&tdiff))
}
