//! MPFR references for the Jacobi elliptic functions, computed by methods independent of the
//! kernel (which uses theta quotients after a quarter-period reduction):
//!
//! - [`landen`]: the descending Landen / AGM scheme of DLMF 22.20.ii in MPFR
//!   (φ_N = 2^N a_N u, φ_(n−1) = (φ_n + asin(c_n sin φ_n / a_n))/2), giving am = φ₀,
//!   sn = sin φ₀, cn = cos φ₀ and dn = √(m_c + m cn²) (no cancellation). No argument
//!   reduction at all: the large argument goes straight into MPFR's sin.
//! - [`theta`]: the plain (trigonometric) theta quotients DLMF 22.2.4–6 with the nome
//!   q = exp(−πK′/K) in MPFR, summed until the terms are below the working precision; used to
//!   cross-check [`landen`].
//! - [`epsilon`]: E(am u | m) by Carlson's R_F and R_D (DLMF 19.25.9 form
//!   E(φ) = sin φ R_F − (m/3) sin³φ R_D) after reducing φ by multiples of π with the complete
//!   E(m) = R_F(0, m_c, 1) − (m/3) R_D(0, m_c, 1); duplication in MPFR.
//!
//! The working precision grows with −log₂ m_c, so cn and dn near m = 1 keep ≥ 320 correct
//! bits.

use crate::PREC;
use rug::float::Constant;
use rug::ops::Pow;
use rug::Float;

/// A reference triple plus the amplitude.
#[derive(Clone, Debug)]
pub struct JacRef {
    /// sn u
    pub sn: Float,
    /// cn u
    pub cn: Float,
    /// dn u
    pub dn: Float,
    /// am u
    pub am: Float,
}

/// The working precision for parameter m_c: 320 bits plus what cn and dn lose near m = 1.
pub fn work_prec(mc: &Float) -> u32 {
    let extra = if mc.is_zero() {
        0
    } else {
        (-mc.get_exp().unwrap_or(0)).max(0) as u32
    };
    PREC + extra + 64
}

/// (m, m_c) exactly (at the working precision) from an `f64` parameter `m`.
pub fn from_m(m: f64) -> (Float, Float) {
    let mf = Float::with_val(4096, m);
    let mc = Float::with_val(4096, 1 - &mf);
    let p = work_prec(&mc);
    (Float::with_val(p, &mf), Float::with_val(p, &mc))
}

/// (m, m_c) from an `f64` complementary parameter `mc` (m_c exact, m = 1 − m_c).
pub fn from_mc(mc: f64) -> (Float, Float) {
    let mcf = Float::with_val(4096, mc);
    let p = work_prec(&mcf);
    let m = Float::with_val(p, 1 - &mcf);
    (m, Float::with_val(p, mcf))
}

/// sn, cn, dn, am by descending Landen (DLMF 22.20.ii) at the working precision of `m`.
pub fn landen(u: f64, m: &Float, mc: &Float) -> JacRef {
    let p = m.prec().max(mc.prec());
    landen_mp(&Float::with_val(p, u), m, mc)
}

/// [`landen`] at an MPFR argument (m ∈ [0, 1]).
pub fn landen_mp(u: &Float, m: &Float, mc: &Float) -> JacRef {
    let p = m.prec().max(mc.prec()).max(u.prec());
    let u = Float::with_val(p, u);
    if mc.is_zero() {
        // m = 1: tanh, sech, gd.
        let sn = Float::with_val(p, u.tanh_ref());
        let cn = Float::with_val(p, u.cosh_ref()).recip();
        let am = Float::with_val(p, u.sinh_ref()).atan();
        return JacRef {
            sn,
            dn: cn.clone(),
            cn,
            am,
        };
    }
    let mut a = vec![Float::with_val(p, 1)];
    let mut c = vec![Float::with_val(p, m.sqrt_ref())];
    let mut b = Float::with_val(p, mc.sqrt_ref());
    let tiny = Float::with_val(p, 1) >> (p as i32 + 8);
    for _ in 0..400 {
        let last_c = c.last().cloned().unwrap_or_else(|| Float::with_val(p, 0));
        if last_c.clone().abs() <= tiny {
            break;
        }
        let an = a.last().cloned().unwrap_or_else(|| Float::with_val(p, 1));
        let na = Float::with_val(p, &an + &b) / 2u32;
        let nc = Float::with_val(p, &an - &b) / 2u32;
        let nb = Float::with_val(p, &an * &b).sqrt();
        a.push(na);
        c.push(nc);
        b = nb;
    }
    let n = a.len() - 1;
    let mut phi = Float::with_val(p, &u * a.last().unwrap_or(&Float::with_val(p, 1))) << (n as i32);
    for (ak, ck) in a.iter().zip(c.iter()).skip(1).rev() {
        let s = Float::with_val(p, phi.sin_ref());
        let r = Float::with_val(p, ck * s) / ak;
        phi = (phi + r.asin()) / 2u32;
    }
    let sn = Float::with_val(p, phi.sin_ref());
    let cn = Float::with_val(p, phi.cos_ref());
    let dn = Float::with_val(
        p,
        mc + Float::with_val(p, m * Float::with_val(p, &cn * &cn)),
    )
    .sqrt();
    JacRef {
        sn,
        cn,
        dn,
        am: phi,
    }
}

/// sn, cn, dn, am for any real `m` and the exact parameter pair (m, m_c) at the working
/// precision: [`landen`] for m ∈ [0, 1]; outside, the transformations DLMF 22.17.2–4 (m > 1,
/// μ = 1/m, argument √m u) and 22.17.5–7 (m < 0, μ = −m/(1 − m), argument √(1 − m) u) of
/// [`landen_mp`] at μ, all in MPFR (≥ 320 bits), with am(u|m) = atan2(sn, cn) for m > 1 and
/// am(u|m) = nπ + atan2(sin φ′/√(1 − m), cos φ′), φ = am(√(1−m) u | μ) = nπ + φ′, for m < 0.
/// Checked against the defining equations (sn′ = cn dn, cn′ = −sn dn, dn′ = −m sn cn, am′ = dn
/// by central differences in MPFR) by the jacobi host test `references_outside_unit`.
pub fn general(u: f64, m: f64) -> (JacRef, Float, Float) {
    if (0.0..=1.0).contains(&m) {
        let (mm, mmc) = from_m(m);
        return (landen(u, &mm, &mmc), mm, mmc);
    }
    let big = Float::with_val(4096, m);
    let recip = m > 1.0;
    // μ_c exactly enough: (m − 1)/m or 1/(1 − m), its precision grown like `work_prec`.
    let muc0 = if recip {
        Float::with_val(4096, &big - 1u32) / &big
    } else {
        Float::with_val(4096, 1u32) / Float::with_val(4096, 1u32 - &big)
    };
    let p = work_prec(&muc0) + 64;
    let muc = Float::with_val(p, &muc0);
    let mu = Float::with_val(p, 1u32 - &muc0);
    let mf = Float::with_val(p, m);
    let s = if recip {
        Float::with_val(p, mf.sqrt_ref())
    } else {
        Float::with_val(p, Float::with_val(p, 1u32 - &mf).sqrt())
    };
    let v = Float::with_val(p, &s * Float::with_val(p, u));
    let r = landen_mp(&v, &mu, &muc);
    let out = if recip {
        let sn = Float::with_val(p, &r.sn / &s);
        let am = sn.clone().atan2(&r.dn);
        JacRef {
            sn,
            cn: r.dn.clone(),
            dn: r.cn.clone(),
            am,
        }
    } else {
        let sn = Float::with_val(p, &r.sn / &s) / &r.dn;
        let cn = Float::with_val(p, &r.cn / &r.dn);
        let dn = Float::with_val(p, r.dn.recip_ref());
        let pi = Float::with_val(p, Constant::Pi);
        let n = Float::with_val(p, &r.am / &pi).round();
        let ph = Float::with_val(p, &r.am - Float::with_val(p, &n * &pi));
        let sp = Float::with_val(p, ph.sin_ref()) / &s;
        let cp = Float::with_val(p, ph.cos_ref());
        let am = Float::with_val(p, &n * &pi) + sp.atan2(&cp);
        JacRef { sn, cn, dn, am }
    };
    let mcf = Float::with_val(p, 1u32 - &mf);
    (out, mf, mcf)
}

/// The Jacobi epsilon ε(u|m) = ∫₀ᵘ dn²(t|m) dt for any real m: [`epsilon`] of the amplitude
/// for m ≤ 1 (E(am u | m), Carlson in MPFR); for m > 1, where am is bounded and
/// E(am u|m) stops being the integral after the first quarter period, the integral itself,
/// ∫₀ᵘ cn²(√m t|μ) dt = (ε(v|μ) − μ_c v)/(√m μ) with v = √m u and ε(v|μ) by [`epsilon`].
pub fn epsilon_general(u: f64, m: f64) -> Float {
    if m <= 1.0 {
        let (r, mm, mmc) = general(u, m);
        return epsilon(&r.am, &mm, &mmc);
    }
    let big = Float::with_val(4096, m);
    let muc0 = Float::with_val(4096, &big - 1u32) / &big;
    // ε(v|μ) − μ_c v is of order μ v: the difference cancels log2(m) bits, added here.
    let p = work_prec(&muc0) + 64 + big.get_exp().unwrap_or(0).max(0) as u32;
    let muc = Float::with_val(p, &muc0);
    let mu = Float::with_val(p, 1u32 - &muc0);
    let s = Float::with_val(p, Float::with_val(p, m).sqrt());
    let v = Float::with_val(p, &s * Float::with_val(p, u));
    let r = landen_mp(&v, &mu, &muc);
    let e = epsilon(&r.am, &mu, &muc);
    Float::with_val(p, e - Float::with_val(p, &muc * &v)) / Float::with_val(p, &s * &mu)
}

/// K(m) = π / (2 agm(1, √m_c)) in MPFR.
pub fn ellip_k(mc: &Float) -> Float {
    let p = mc.prec();
    let one = Float::with_val(p, 1);
    let g = Float::with_val(p, one.agm_ref(&Float::with_val(p, mc.sqrt_ref())));
    Float::with_val(p, Constant::Pi) / (g * 2u32)
}

/// sn, cn, dn by the plain theta quotients (DLMF 22.2.4–6, 20.2.1–4) with q = exp(−πK′/K).
/// Independent of [`landen`] except for K and K′ (MPFR's own AGM). Needs m_c > 0.
pub fn theta(u: f64, m: &Float, mc: &Float) -> (Float, Float, Float) {
    let p = m.prec().max(mc.prec()) + 64;
    let m = Float::with_val(p, m);
    let mc = Float::with_val(p, mc);
    let k = ellip_k(&mc);
    let kp = ellip_k(&m);
    let pi = Float::with_val(p, Constant::Pi);
    let q = Float::with_val(p, -Float::with_val(p, &pi * &kp) / &k).exp();
    let v = Float::with_val(
        p,
        Float::with_val(p, &pi * Float::with_val(p, u)) / (k * 2u32),
    );
    let tiny = Float::with_val(p, 1) >> (p as i32 + 8);
    // Σ over n ≥ 0 of q^(n(n+1)) (±)ⁿ sin/cos((2n+1)v), and n ≥ 1 of q^(n²) cos(2nv).
    let (mut t1, mut t2, mut t20) = (
        Float::with_val(p, 0),
        Float::with_val(p, 0),
        Float::with_val(p, 0),
    );
    let (mut t3, mut t4, mut t30, mut t40) = (
        Float::with_val(p, 1),
        Float::with_val(p, 1),
        Float::with_val(p, 1),
        Float::with_val(p, 1),
    );
    for n in 0u32..4000 {
        let e_odd = Float::with_val(p, (&q).pow(n * (n + 1)));
        let arg = Float::with_val(p, &v * (2 * n + 1));
        let (s, c) = (
            Float::with_val(p, arg.sin_ref()),
            Float::with_val(p, arg.cos_ref()),
        );
        let sg = if n % 2 == 0 { 1 } else { -1 };
        t1 += Float::with_val(p, &e_odd * &s) * sg;
        t2 += Float::with_val(p, &e_odd * &c);
        t20 += &e_odd;
        if n >= 1 {
            let e_ev = Float::with_val(p, (&q).pow(n * n)) * 2u32;
            let arg2 = Float::with_val(p, &v * (2 * n));
            let c2 = Float::with_val(p, arg2.cos_ref());
            t3 += Float::with_val(p, &e_ev * &c2);
            t4 += Float::with_val(p, &e_ev * &c2) * sg;
            t30 += &e_ev;
            t40 += Float::with_val(p, &e_ev * sg);
        }
        if e_odd < tiny {
            break;
        }
    }
    let sn = Float::with_val(p, &t30 / &t20) * &t1 / &t4;
    let cn = Float::with_val(p, &t40 / &t20) * &t2 / &t4;
    let dn = Float::with_val(p, &t40 / &t30) * &t3 / &t4;
    (sn, cn, dn)
}

/// max |t − a| over t ∈ {x, y, z}: the duplication's distance from convergence.
fn max_dev(xyz: [&Float; 3], a: &Float, p: u32) -> Float {
    xyz.iter()
        .map(|t| Float::with_val(p, *t - a).abs())
        .fold(Float::with_val(p, 0), |m, d| if d > m { d } else { m })
}

/// One duplication step's λ = √x√y + √y√z + √z√x (DLMF 19.36.1–2), with √z.
fn dup_lambda(x: &Float, y: &Float, z: &Float, p: u32) -> (Float, Float) {
    let (sx, sy, sz) = (x.clone().sqrt(), y.clone().sqrt(), z.clone().sqrt());
    let lam = Float::with_val(p, &sx * &sy)
        + Float::with_val(p, &sy * &sz)
        + Float::with_val(p, &sz * &sx);
    (lam, sz)
}

/// Carlson R_F by duplication (DLMF 19.36.1 series) in MPFR.
pub fn rf(x: &Float, y: &Float, z: &Float) -> Float {
    let p = x.prec();
    let (mut x, mut y, mut z) = (x.clone(), y.clone(), z.clone());
    let tol = Float::with_val(p, 1) >> (p as i32 / 4 + 6);
    for _ in 0..4000 {
        let a = (Float::with_val(p, &x + &y) + &z) / 3u32;
        if max_dev([&x, &y, &z], &a, p) <= Float::with_val(p, &a * &tol) {
            let xx = Float::with_val(p, &a - &x) / &a;
            let yy = Float::with_val(p, &a - &y) / &a;
            let zz = Float::with_val(p, -Float::with_val(p, &xx + &yy));
            let e2 = Float::with_val(p, &xx * &yy) - Float::with_val(p, &zz * &zz);
            let e3 = Float::with_val(p, &xx * &yy) * &zz;
            let s = Float::with_val(p, 1) - Float::with_val(p, &e2 / 10u32)
                + Float::with_val(p, &e3 / 14u32)
                + Float::with_val(p, &e2 * &e2) / 24u32
                - Float::with_val(p, &e2 * &e3) * 3u32 / 44u32;
            return s / a.sqrt();
        }
        let (lam, _) = dup_lambda(&x, &y, &z, p);
        x = (x + &lam) / 4u32;
        y = (y + &lam) / 4u32;
        z = (z + &lam) / 4u32;
    }
    Float::with_val(p, f64::NAN)
}

/// Carlson R_D by duplication (DLMF 19.36.2 series) in MPFR.
pub fn rd(x: &Float, y: &Float, z: &Float) -> Float {
    let p = x.prec();
    let (mut x, mut y, mut z) = (x.clone(), y.clone(), z.clone());
    let mut sum = Float::with_val(p, 0);
    let mut fac = Float::with_val(p, 1);
    let tol = Float::with_val(p, 1) >> (p as i32 / 4 + 6);
    for _ in 0..4000 {
        let a = (Float::with_val(p, &x + &y) + Float::with_val(p, &z * 3u32)) / 5u32;
        if max_dev([&x, &y, &z], &a, p) <= Float::with_val(p, &a * &tol) {
            let xx = Float::with_val(p, &a - &x) / &a;
            let yy = Float::with_val(p, &a - &y) / &a;
            let zz = Float::with_val(p, -Float::with_val(p, &xx + &yy)) / 3u32;
            let xy = Float::with_val(p, &xx * &yy);
            let z2 = Float::with_val(p, &zz * &zz);
            let e2 = Float::with_val(p, &xy - Float::with_val(p, &z2 * 6u32));
            let e3 = Float::with_val(
                p,
                Float::with_val(p, &xy * 3u32) - Float::with_val(p, &z2 * 8u32),
            ) * &zz;
            let e4 = Float::with_val(p, &xy - &z2) * &z2 * 3u32;
            let e5 = Float::with_val(p, &xy * &z2) * &zz;
            let s = Float::with_val(p, 1) - Float::with_val(p, &e2 * 3u32) / 14u32
                + Float::with_val(p, &e3 / 6u32)
                + Float::with_val(p, &e2 * &e2) * 9u32 / 88u32
                - Float::with_val(p, &e4 * 3u32) / 22u32
                - Float::with_val(p, &e2 * &e3) * 9u32 / 52u32
                + Float::with_val(p, &e5 * 3u32) / 26u32;
            let a32 = Float::with_val(p, &a * Float::with_val(p, a.sqrt_ref()));
            return sum * 3u32 + fac * s / a32;
        }
        let (lam, sz) = dup_lambda(&x, &y, &z, p);
        sum += Float::with_val(
            p,
            &fac / Float::with_val(p, &sz * Float::with_val(p, &z + &lam)),
        );
        fac /= 4u32;
        x = (x + &lam) / 4u32;
        y = (y + &lam) / 4u32;
        z = (z + &lam) / 4u32;
    }
    Float::with_val(p, f64::NAN)
}

/// The Jacobi epsilon E(am u | m) from the amplitude `am` (e.g. [`landen`]'s) by Carlson
/// integrals, with φ reduced by multiples of π using the complete E(m).
pub fn epsilon(am: &Float, m: &Float, mc: &Float) -> Float {
    let p = am.prec().max(m.prec());
    if mc.is_zero() {
        // E(φ | 1) = sin φ on |φ| ≤ π/2, and am(u | 1) = gd(u) stays there.
        return Float::with_val(p, am.sin_ref());
    }
    let pi = Float::with_val(p, Constant::Pi);
    let k = Float::with_val(p, am / &pi).round();
    let psi = Float::with_val(p, am - Float::with_val(p, &k * &pi));
    if k.is_zero() {
        // |am| ≤ π/2 (always for m > 1, where the complete E(m) is not real): no period.
        let s = Float::with_val(p, psi.sin_ref());
        let c = Float::with_val(p, psi.cos_ref());
        let c2 = Float::with_val(p, &c * &c);
        let d2 = Float::with_val(p, mc + Float::with_val(p, m * &c2));
        let one = Float::with_val(p, 1);
        let s3 = Float::with_val(p, &s * &s) * &s;
        return Float::with_val(p, &s * rf(&c2, &d2, &one))
            - Float::with_val(p, m * s3) * rd(&c2, &d2, &one) / 3u32;
    }
    let s = Float::with_val(p, psi.sin_ref());
    let c = Float::with_val(p, psi.cos_ref());
    let c2 = Float::with_val(p, &c * &c);
    let d2 = Float::with_val(p, mc + Float::with_val(p, m * &c2));
    let one = Float::with_val(p, 1);
    let zero = Float::with_val(p, 0);
    let s3 = Float::with_val(p, &s * &s) * &s;
    let inc = Float::with_val(p, &s * rf(&c2, &d2, &one))
        - Float::with_val(p, m * s3) * rd(&c2, &d2, &one) / 3u32;
    let mcp = Float::with_val(p, mc);
    let comp = rf(&zero, &mcp, &one) - Float::with_val(p, m * rd(&zero, &mcp, &one)) / 3u32;
    Float::with_val(p, &k * comp) * 2u32 + inc
}
