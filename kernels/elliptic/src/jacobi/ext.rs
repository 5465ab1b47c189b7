//! Parameters outside [0, 1]: the functions at m > 1 and m < 0 from those at a parameter
//! μ ∈ (0, 1) of the same kernel, in the m convention.
//!
//! - m > 1, reciprocal modulus (DLMF 22.17.2–4 with k = √m): μ = 1/m, μ_c = (m − 1)/m,
//!   v = k u: sn(u|m) = sn(v|μ)/k, cn(u|m) = dn(v|μ), dn(u|m) = cn(v|μ);
//!   am(u|m) = atan2(sn, cn) ∈ (−π/2, π/2) (cn > 0); ε(u|m) = ∫₀ᵘ cn²(kt|μ) dt =
//!   k (ε(v|μ) − μ_c v), the difference formed without cancellation (`eval.rs`, `MC`).
//! - m < 0, imaginary modulus (DLMF 22.17.5–7 with k′ = √μ_c = 1/√(1 − m)):
//!   μ = −m/(1 − m), μ_c = 1/(1 − m), v = u/k′: sn(u|m) = k′ sd(v|μ), cn(u|m) = cd(v|μ),
//!   dn(u|m) = nd(v|μ); am(u|m) = nπ + atan2(k′ sin φ′, cos φ′) with φ = am(v|μ) = nπ + φ′,
//!   |φ′| ≤ π/2 (continuous, am(u + 2K(m)) = am(u) + π); ε(u|m) = ∫₀ᵘ nd²(t/k′|μ) dt =
//!   (ε(v|μ) − μ sn(v|μ) cd(v|μ))/k′ (DLMF 19.7.5 in Jacobi's variables) for −1 ≤ m < 0,
//!   where the difference loses at most one bit; for m < −1 (it would lose log2(1 − m)
//!   bits) E(am u | m) by the incomplete integral [`crate::ellip_einc`].
//!
//! μ_c is formed in double word (m − 1 and 1 − m by `two_sum`, one double-word division), so
//! m = 1 ± 10⁻¹⁶ keeps its distance from 1. The scaled argument v = u·(k or 1/k′) is a double
//! word vh + vl: the functions are evaluated at vh and the original ones corrected to first
//! order by δu = vl/(k or 1/k′) with sn′ = cn dn, cn′ = −sn dn, dn′ = −m sn cn, am′ = dn,
//! ε′ = dn² (valid for every real m), so no inexact scale of u grows with u.
use super::param::JacobiParam;
use super::{eval, SnCnDn};
use elastica_real::Dd;
use elastica_real::Real;

/// The parameter μ ∈ (0, 1) and the scaled argument.
pub(crate) struct Mapped<T> {
    /// The constants at μ.
    pub p: JacobiParam<T>,
    /// vh: the scaled argument's high word.
    pub vh: T,
    /// δu: the original argument's rest (u = vh/scale + δu).
    pub du: T,
    /// m > 1: k = √m; m < 0: k′ = 1/√(1 − m).
    pub k: T,
    /// m > 1 (reciprocal) or m < 0 (imaginary).
    pub recip: bool,
}

/// Map (u, m) with m > 1 or m < 0 (finite) onto μ ∈ (0, 1).
#[inline(always)]
pub(crate) fn map<T: Real>(u: T, m: T) -> Mapped<T> {
    let one = Dd::new(T::ONE);
    let (h, l) = if m > T::ONE {
        m.two_sum(-T::ONE)
    } else {
        T::ONE.two_sum(-m)
    };
    let d = Dd { hi: h, lo: l }; // m − 1 (m > 1) or 1 − m (m < 0), exact
    let recip = m > T::ONE;
    // scale s = √m (m > 1) or √(1 − m) (m < 0), v = u s.
    let (mc, mu, s) = if recip {
        let md = Dd::new(m);
        (d.div(md), T::ONE / m, md.sqrt())
    } else {
        let mc = one.div(d);
        (mc, -m * mc.hi, d.sqrt())
    };
    let (ph, pl) = u.two_prod(s.hi);
    let pl = pl + u * s.lo;
    let vh = ph + pl;
    let vl = pl - (vh - ph);
    // |u s| beyond the range: a bounded, meaningless point (the period 4K(μ)/s is below
    // ulp(u) long before), never NaN.
    let (vh, vl) = if vh.is_finite() && vl.is_finite() {
        (vh, vl)
    } else {
        (T::MAX.copysign(u), T::ZERO)
    };
    let mu = mu.max(T::ZERO).min(T::ONE);
    // The first-order correction by vl only while it is small in units of the functions'
    // scale (|vl| ≤ 2^−10; in the accurate range |vl| ≤ ulp(vh)/2): beyond, where vh itself
    // has lost the phase, it would only add an unbounded term to a bounded result.
    let vl = if vl.abs() <= T::c(1.0 / 1024.0) {
        vl
    } else {
        T::ZERO
    };
    Mapped {
        p: JacobiParam::build(mu, mc),
        vh,
        du: vl / s.hi,
        k: if recip { s.hi } else { T::ONE / s.hi },
        recip,
    }
}

/// Correction of (sn, cn, dn) by δu at parameter m: the amplitude moves by θ = dn δu
/// (d am/du = dn), so (sn, cn) turn by θ, as a rotation with sin θ ≈ θ − θ³/6 and
/// cos θ ≈ 1 − θ²/2 + θ⁴/24. Its norm is 1 + O(θ⁶), so sn² + cn² = 1 holds to rounding
/// however large dn is (|θ| ≤ |v_l| ≤ 2⁻¹⁰, `map`); the first-order form sn + cn dn δu,
/// cn − sn dn δu was off by θ² (9e−14 at m = −2.3e23, u = 4, where dn = 1.3e9). dn to first
/// order, dn − m sn cn δu.
#[inline(always)]
fn correct<T: Real>(j: SnCnDn<T>, m: T, du: T) -> SnCnDn<T> {
    let th = j.dn * du;
    let t2 = th * th;
    let sin = th - th * t2 * T::c(1.0 / 6.0);
    let cos = T::ONE - t2 * T::HALF + t2 * t2 * T::c(1.0 / 24.0);
    SnCnDn {
        sn: j.sn * cos + j.cn * sin,
        cn: j.cn * cos - j.sn * sin,
        dn: j.dn - m * j.sn * j.cn * du,
    }
}

/// sn, cn, dn at m outside [0, 1] from those at μ and vh (`j`).
#[inline(always)]
fn from_mu<T: Real>(mp: &Mapped<T>, m: T, j: SnCnDn<T>) -> SnCnDn<T> {
    let f = if mp.recip {
        SnCnDn {
            sn: j.sn / mp.k,
            cn: j.dn,
            dn: j.cn,
        }
    } else {
        let id = T::ONE / j.dn;
        SnCnDn {
            sn: mp.k * j.sn * id,
            cn: j.cn * id,
            dn: id,
        }
    };
    correct(f, m, mp.du)
}

/// sn, cn, dn at m outside [0, 1] (finite u, m).
#[inline(always)]
pub(crate) fn sncndn<T: Real>(mp: &Mapped<T>, m: T) -> SnCnDn<T> {
    from_mu(mp, m, mp.p.sncndn(mp.vh))
}

/// am at m outside [0, 1].
#[inline(always)]
pub(crate) fn am<T: Real>(mp: &Mapped<T>, m: T) -> T {
    let j = mp.p.sncndn(mp.vh);
    let f = from_mu(mp, m, j);
    if mp.recip {
        return f.sn.atan2(f.cn);
    }
    // φ = am(v|μ) = nπ + φ′: am(u|m) = nπ + atan2(k′ sin φ′, cos φ′), sin φ′ = (−1)ⁿ sn(v|μ).
    let phi = mp.p.am(mp.vh);
    let pi = Dd::<T>::frac_pi_2().scale(T::TWO);
    let n = (phi / pi.hi).rint();
    let odd = (n * T::HALF).rint() != n * T::HALF;
    let (s, c) = if odd { (-j.sn, -j.cn) } else { (j.sn, j.cn) };
    let (ph, pl) = n.two_prod(pi.hi);
    ph + ((pl + n * pi.lo) + (mp.k * s).atan2(c) + f.dn * mp.du)
}

/// ε at m outside [0, 1].
#[inline(always)]
pub(crate) fn epsilon<T: Real>(mp: &Mapped<T>, m: T) -> T {
    if m < -T::ONE {
        // μ > 1/2: ε(v|μ) − μ sn cd loses about log2(1 − m) bits (both terms → tanh v as
        // μ → 1); E(am u | m) by the incomplete integral instead (its m < 0 path has no
        // cancellation, and am is monotone for m < 0, so E(am u|m) = ε(u|m) on the whole line).
        let a = am(mp, m);
        return crate::ellip_einc(a, m).unwrap_or(a);
    }
    let j = mp.p.sncndn(mp.vh);
    let f = from_mu(mp, m, j);
    let slope = f.dn * f.dn * mp.du;
    if mp.recip {
        if mp.p.q[0] == T::ZERO {
            // Nome below ε² (μ < 16ε², the theta series keeps no term): first order in μ,
            // ε(v|μ) − μ_c v = μ ∫₀ᵛ cos² t dt + O(μ²) = μ (v/2 + sin(2v)/4) + O(μ²), so
            // ε(u|m) = (v/2 + sin(2v)/4)/k to a relative O(μ) (DLMF 22.10.4: sn = sin + O(μ)).
            // Both terms have the sign of v for every v (|sin 2v|/4 ≤ |v|/2, equal only at
            // 0): no cancellation. The series with its q dropped would give only the μ v/2
            // part, and μ = 1/m can be subnormal here.
            // sin(2v)/4 as sin v cos v/2: 2v overflows at the clamped v = MAX (`map`).
            let v = mp.vh;
            let (s, c) = v.sin_cos();
            return (v * T::HALF + s * c * T::HALF) / mp.k + slope;
        }
        let g = eval::eval::<T, false, true, true>(&mp.p, mp.vh).eps;
        return mp.k * g + slope;
    }
    let e = eval::eval::<T, false, true, false>(&mp.p, mp.vh).eps;
    let cd = j.cn / j.dn;
    (e - mp.p.m * j.sn * cd) / mp.k + slope
}
