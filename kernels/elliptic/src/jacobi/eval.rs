//! Evaluation at one argument: reduction by the quarter period, the series on
//! |r| ≤ K/2, the quarter-period shift, and a first-order correction for the low word of the
//! reduced argument.
//!
//! Reduction: u = jK + r with j = rint(|u|/K), |r| ≤ K/2, computed in double word
//! (K = K_hi + K_lo, j·K_hi exact by `two_prod`), so the result does not degrade with the
//! number of periods until j ≈ 2^(p/2). Then (DLMF 22.4.3, Table 22.4.3)
//! - j ≡ 0, 2 (mod 4): sn = ±sn r, cn = ±cn r, dn = dn r;
//! - j ≡ 1, 3: sn = ±cd r, cn = ∓k′ sd r, dn = k′ nd r.
//!
//! On |r| ≤ K/2 every series term is ≤ 0.2 of the leading one, and the functions are written
//! as base · (1 + small) with the small parts formed directly, so each output carries about
//! one rounding beyond the libm base function.

use super::param::{minus_periods, JacobiParam, Kind};
use elastica_real::Real;

/// The series at |r|: sn = s0 (1 + fm1), cn = c0 (1 + gm1), dn = d0 (1 + hm1), plus the bases
/// of nd = 1/dn, cd = cn/dn (for am and ε in the odd quarter), and (when asked) ε(|r|).
struct Core<T> {
    s0: T,
    c0: T,
    d0: T,
    nd0: T,
    cd0: T,
    fm1: T,
    gm1: T,
    hm1: T,
    eps: T,
}

/// Reduced argument: quadrant j mod 4, j itself, sign σ of r, |r| (double word).
struct Reduced<T> {
    quad: i32,
    j: T,
    neg: bool,
    ar: T,
    ar_lo: T,
}

#[inline(always)]
fn reduce<T: Real>(p: &JacobiParam<T>, au: T) -> Reduced<T> {
    // rint without a libm call: adding 1.5·2^(p−1) rounds to an integer (ties to even) for
    // 0 ≤ x < 2^(p−1); larger x are integers already.
    let x = au * p.inv_k;
    let big = T::RINT_SHIFT;
    let j = if x < big * T::c(0.5) {
        (x + big) - big
    } else {
        x
    };
    let (ph, pl) = j.two_prod(p.k.hi);
    let (rh, rl) = minus_periods(au, j, ph, pl, p.k);
    // j mod 4 (j < 2^31 in the accurate range; beyond, `to_i32_sat` saturates and the result
    // is bounded but meaningless, as documented).
    let quad = j.to_i32_sat() & 3;
    let neg = rh < T::ZERO;
    let (ar, ar_lo) = if neg { (-rh, -rl) } else { (rh, rl) };
    Reduced {
        quad,
        j,
        neg,
        ar,
        ar_lo,
    }
}

/// e^(−x) and 1 − e^(−x) for x ≥ 0, both to relative precision.
#[inline(always)]
fn exp_pair<T: Real>(x: T) -> (T, T) {
    if x < T::LN_2 {
        let em = (-x).exp_m1();
        (T::ONE + em, -em)
    } else {
        let e = (-x).exp();
        (e, T::ONE - e)
    }
}

/// Trigonometric series (m ≤ 1/2) at v = π|r|/(2K) ∈ [0, π/4] (DLMF 20.2.1–4, 22.2.4–6),
/// multiple angles by Chebyshev polynomials of sin v, cos v.
#[inline(always)]
fn core_trig<T: Real, const EPS: bool, const MC: bool>(p: &JacobiParam<T>, v: T, ar: T) -> Core<T> {
    let [q, q2, q4, q6, q9, q12] = p.q;
    let (s, c) = v.sin_cos();
    let s2 = s * s;
    let c2 = c * c;
    let two = T::TWO;
    let c2v = T::ONE - two * s2;
    let c4v = two * c2v * c2v - T::ONE;
    let c6v = c2v * (two * c4v - T::ONE);
    // θ3(v) − 1, θ4(v) − 1.
    let th3 = two * (q * c2v + q4 * c4v + q9 * c6v);
    let th4 = two * (q4 * c4v - q * c2v - q9 * c6v);
    // θ1(v)/(2q^¼ sin v) − 1 and θ2(v)/(2q^¼ cos v) − 1:
    // sin(2n+1)v / sin v and cos(2n+1)v / cos v as polynomials in sin²v, cos²v.
    let pm = q6 * (T::c(5.0) + s2 * (T::c(16.0) * s2 - T::c(20.0)))
        - q2 * (T::THREE - T::c(4.0) * s2)
        - q12 * (T::c(7.0) + s2 * (T::c(-56.0) + s2 * (T::c(112.0) - T::c(64.0) * s2)));
    let qm = q2 * (T::c(4.0) * c2 - T::THREE)
        + q6 * (T::c(5.0) + c2 * (T::c(16.0) * c2 - T::c(20.0)))
        + q12 * (T::c(-7.0) + c2 * (T::c(56.0) + c2 * (T::c(64.0) * c2 - T::c(112.0))));
    let inv = T::ONE / (T::ONE + th4);
    let fm1 = (p.cf * (T::ONE + pm) + (pm - th4)) * inv;
    let gm1 = (p.cg * (T::ONE + qm) + (qm - th4)) * inv;
    let hm1 = (p.ch * (T::ONE + th3) + (th3 - th4)) * inv;
    let eps = if EPS {
        // ε(r) = r E/K + Z(r), Z = (π/2K) θ4′(v)/θ4(v) (DLMF 22.16.14, 22.16.32).
        let s2v = two * s * c;
        let s4v = two * s2v * c2v;
        let s6v = s2v * (T::c(4.0) * c2v * c2v - T::ONE);
        let z = p.scale.hi * T::c(4.0) * (q * s2v - two * q4 * s4v + T::THREE * q9 * s6v) * inv;
        ar * if MC { p.e_coef_mc } else { p.e_coef } + z
    } else {
        T::ZERO
    };
    Core {
        s0: s,
        c0: c,
        d0: T::ONE,
        nd0: T::ONE,
        cd0: c,
        fm1,
        gm1,
        hm1,
        eps,
    }
}

/// Hyperbolic series (m > 1/2) at x = π|r|/(2K′) ∈ [0, −ln(p)/4], p = q(m_c): Jacobi's
/// imaginary transformation (DLMF 22.6.iv) of the theta quotients, with all exponentials
/// scaled by e^(−x) so nothing overflows for m_c down to the smallest subnormal:
/// with w = e^(−2x), y = p/w,
///   2e^(−x) Σ (−1)ⁿ p^(n(n+1)) sinh(2n+1)x = (1 − w)(1 + a),
///   2e^(−x) Σ p^(n(n+1)) cosh(2n+1)x       = (1 + w)(1 + b),
///   θ4,3(ix) = 1 ∓ y(1 + w²) + p²y²(1 + w⁴) ∓ p⁶y³(1 + w⁶).
#[inline(always)]
fn core_hyp<T: Real, const EPS: bool, const MC: bool>(p: &JacobiParam<T>, x: T, ar: T) -> Core<T> {
    let [py, pp, p2, p4, p6, p9] = p.q;
    let (e, omw1) = exp_pair(x);
    let w = e * e;
    let omw = omw1 * (T::ONE + e);
    let opw = T::ONE + w;
    let e2 = e + e;
    let t = omw / opw;
    let h = e2 / opw;
    let zero = T::ZERO;
    let y = if py > zero { py / w } else { zero };
    // Powers of w only enter multiplied by terms ≤ 0.2; below ε they are dropped (and each
    // kept product of two factors ≥ ε stays normal).
    let cut = |v: T| if v < T::EPS { zero } else { v };
    let w1 = cut(w);
    let w2 = cut(w1 * w1);
    let w3 = cut(w2 * w1);
    let w4 = cut(w2 * w2);
    let w6 = cut(w3 * w3);
    let y2 = if p4 > zero || p2 > zero { y * y } else { zero };
    let y3 = if p9 > zero || p6 > zero { y2 * y } else { zero };
    let t1 = pp * y;
    let t2 = p4 * y2;
    let t3 = p9 * y3;
    let w = w1;
    let g1 = T::ONE + w + w2;
    let g2 = g1 + w3 + w4;
    let g3 = g2 + w4 * (w + w2);
    let h1 = T::ONE - w + w2;
    let h2 = h1 - w3 + w4;
    let h3 = h2 - w4 * (w - w2);
    let a = t2 * g2 - t1 * g1 - t3 * g3;
    let b = t1 * h1 + t2 * h2 + t3 * h3;
    let u1 = y * (T::ONE + w2);
    let u2 = p2 * y2 * (T::ONE + w4);
    let u3 = p6 * y3 * (T::ONE + w6);
    let t4m = u2 - u1 - u3;
    let t3m = u1 + u2 + u3;
    let inv = T::ONE / (T::ONE + b);
    let fm1 = (p.cf * (T::ONE + a) + (a - b)) * inv;
    let gm1 = (p.cg * (T::ONE + t4m) + (t4m - b)) * inv;
    let hm1 = (p.ch * (T::ONE + t3m) + (t3m - b)) * inv;
    let eps = if EPS {
        // ε(u|m) = u (1 − E′/K′) + dn sc + i Z(iu|m_c) (DLMF 22.16.31 with 22.16.32):
        // i Z(iu|m_c) = (π/2K′) · 4 Σ (−1)ⁿ n pⁿ² sinh(2nx) / θ4(ix).
        // The differences pⁿ²(w⁻ⁿ − wⁿ) (n = 1, 2, 3; pⁿ⁽ⁿ⁻¹⁾yⁿ = pⁿ² w⁻ⁿ) from 1 − w, not as
        // differences of two O(pⁿ²) terms: at small x they are ≈ 2n pⁿ² · 2x, and forming them
        // by subtraction left an absolute error ε pⁿ², i.e. a relative error ε p/x in ε(u)
        // (ε(1e-20 | 2/3) was 17 % off).
        let wf = e * e;
        let iw = T::ONE / wf;
        let d1 = omw * opw * iw;
        let d2 = d1 * (iw + wf);
        let d3 = d1 * (iw * iw + T::ONE + wf * wf);
        let _ = (p2, p6, y2, y3, w2, w3);
        let zt = p.scale.hi
            * (T::c(-2.0) * (py * d1) + T::c(4.0) * (p4 * d2) - T::c(6.0) * (p9 * d3))
            / (T::ONE + t4m);
        if MC {
            // ε(u) − m_c u for the reciprocal-modulus transformation (m = 1/μ in (1, 2]):
            // the coefficient term and Z are negative, dn sc is up to 2.3 times the result
            // (3.7 for the sum of the three magnitudes, at m = 1.88, u at 0.42 K), so dn sc's
            // rounding is what the difference amplifies. It is formed as tanh x (libm, ≤ 1 ulp)
            // plus tanh x·δ, δ = (1 + f)(1 + h)/(1 + g) − 1 (|δ| ≤ 0.53 for |r| ≤ K/2, by
            // mpmath; δ's roundings enter scaled by |δ|), with tanh x added last. The product
            // form (1 − w)/(1 + w)·(1 + f)(1 + h)/(1 + g) put all its roundings on dn sc:
            // ε(0.5 | 1.78125) was 12.7 ulp off in f32 (now 3.3), and host-tests `jacobi` set
            // "m in (1, 2]" measured 8.21 ulp in f64 (now 5.25).
            let del = (fm1 + hm1 + fm1 * hm1 - gm1) / (T::ONE + gm1);
            let th = x.tanh();
            th + ((ar * p.e_coef_mc + zt) + th * del)
        } else {
            let dnsc = t * ((T::ONE + fm1) * (T::ONE + hm1) / (T::ONE + gm1));
            ar * p.e_coef + dnsc + zt
        }
    } else {
        T::ZERO
    };
    Core {
        s0: t,
        c0: h,
        d0: h,
        nd0: opw / e2,
        cd0: T::ONE,
        fm1,
        gm1,
        hm1,
        eps,
    }
}

/// What one evaluation returns (sn, cn, dn alone come from `fast.rs`).
pub(crate) struct Full<T> {
    /// am(u) (only when `AM`).
    pub am: T,
    /// ε(u) (only when `EPS`).
    pub eps: T,
}

/// am and ε (when asked) at a finite u; with `MC`, ε(u) − m_c·u instead of ε(u), formed
/// without cancellation (coefficient E/K − m_c and quasi-period E − m_c K from the AGM sums,
/// `param.rs`), for the reciprocal-modulus transformation of ε.
#[inline(always)]
pub(crate) fn eval<T: Real, const AM: bool, const EPS: bool, const MC: bool>(
    p: &JacobiParam<T>,
    u: T,
) -> Full<T> {
    let au = u.abs();
    let neg_u = u < T::ZERO;
    if p.kind == Kind::One {
        let e = (-au).exp();
        let t = au.tanh();
        let h = (e + e) / (T::ONE + e * e);
        let sn = if neg_u { -t } else { t };
        return Full {
            // am = gd(u) (DLMF 22.5.ii, 4.23.39), ε = tanh u (m_c = 0: the same for `MC`).
            am: if AM { sn.atan2(h) } else { T::ZERO },
            eps: sn,
        };
    }
    let r = reduce(p, au);
    let (c, dlt) = if p.kind == Kind::Trig {
        let (v, ve) = r.ar.two_prod(p.scale.hi);
        let vlo = ve + r.ar * p.scale.lo + r.ar_lo * p.scale.hi;
        (core_trig::<T, EPS, MC>(p, v, r.ar), vlo * p.inv_scale)
    } else {
        let (ph, pl) = r.ar.two_prod(p.delta);
        let x = r.ar - ph;
        let xlo = (((r.ar - x) - ph) - pl) + r.ar_lo * p.scale.hi;
        (core_hyp::<T, EPS, MC>(p, x, r.ar), xlo * p.inv_scale)
    };
    // Correction of |r| by dlt, i.e. of u by σ·dlt.
    let dlt = if r.neg { -dlt } else { dlt };
    let one = T::ONE;
    let sg = |x: T| if r.neg { -x } else { x };
    let odd = r.quad & 1 == 1;
    let (dn, mut am, mut eps);
    if !odd {
        let sn = sg(c.s0 + c.s0 * c.fm1);
        let cn = c.c0 + c.c0 * c.gm1;
        dn = c.d0 + c.d0 * c.hm1;
        am = if AM { sn.atan2(cn) } else { T::ZERO };
        eps = if EPS { sg(c.eps) } else { T::ZERO };
    } else {
        let ihm = one / (one + c.hm1);
        let cd = c.cd0 + c.cd0 * ((c.gm1 - c.hm1) * ihm);
        dn = p.kp * (c.nd0 * ihm);
        if AM {
            // am(K + r) = π/2 + atan2(k′ sn r, cn r).
            let snr = sg(c.s0 + c.s0 * c.fm1);
            let cnr = c.c0 + c.c0 * c.gm1;
            am = (p.kp * snr).atan2(cnr);
        } else {
            am = T::ZERO;
        }
        eps = if EPS {
            // ε(K + r) = E + ε(r) − m sn r cd r (DLMF 22.16.27 with v = K).
            let snr = c.s0 + c.s0 * c.fm1;
            sg(c.eps - p.m * snr * cd)
        } else {
            T::ZERO
        };
    }
    if AM {
        // j·π/2 in double word.
        let h = elastica_real::Dd::<T>::frac_pi_2();
        let (ph, pl) = r.j.two_prod(h.hi);
        am = ph + ((pl + r.j * h.lo) + am + dn * dlt);
    }
    if EPS {
        let (per, slope) = if MC {
            (p.ell_b, dn * dn - p.mc)
        } else {
            (p.ell_e, dn * dn)
        };
        let (ph, pl) = r.j.two_prod(per);
        eps = ph + (pl + eps + slope * dlt);
    }
    if neg_u {
        am = -am;
        eps = -eps;
    }
    Full { am, eps }
}
