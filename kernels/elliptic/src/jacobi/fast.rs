//! sn, cn, dn only (the fixed-parameter hot path [`JacobiParam::sncndn`]): the same theta
//! quotients as `eval.rs`, arranged so that the evaluation has no data-dependent branch and
//! as few divisions as the accuracy allows.
//!
//! - m ≤ 1/2 (trigonometric series, DLMF 22.2.4–6 with 20.2.1–4): no quarter-period
//!   reduction at all. The theta quotients hold for every v = πu/(2K); v = u·(π/2K) is formed
//!   in double word (the constant pre-split, so it is 6 flops) and libm's `sin_cos` reduces v.
//!   On the whole real line every series term stays ≤ 0.2 of the leading one (nome ≤ e^(−π)),
//!   so the "base · (1 + small)" form keeps about one rounding beyond `sin_cos`. The low word
//!   of v enters as sin(v_h + v_l) = s + c·v_l before the series. One division.
//! - 1/2 < m < 1 (hyperbolic series of Jacobi's imaginary transformation, DLMF 22.6.iv): the
//!   quarter-period reduction u = jK + r of `eval.rs` (DLMF Table 22.4.3), but both quarter
//!   cases evaluated by one formula: with the numerators F, G, H and the denominator 1 + b of
//!   the theta quotients, sn r ∝ F/(1+b) … for even j and cd r = G/H, sd r ∝ F/H, nd r ∝ (1+b)/H
//!   for odd j, so the odd case divides by H instead of 1 + b and selects its bases; the signs
//!   of r, of u and of j mod 4 are exact multiplications by ±1. Two divisions plus y = p/w.
//! - m = 1: tanh, sech.
use super::param::{minus_periods, JacobiParam, Kind};
use super::SnCnDn;
use elastica_real::Real;

/// Error-free product a·b with b pre-split into (bh, bl) (Dekker; exact barring
/// over/underflow).
#[inline(always)]
fn two_prod_c<T: Real>(a: T, b: T, bh: T, bl: T) -> (T, T) {
    let p = a * b;
    let (ah, al) = a.split();
    let e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
    (p, e)
}

/// sn, cn, dn at a finite u.
#[inline(always)]
pub(crate) fn sncndn<T: Real>(p: &JacobiParam<T>, u: T) -> SnCnDn<T> {
    // Beyond |u| ≈ 2^(p−2)·K the reduction by K is no longer exact (results documented as
    // bounded but inaccurate there). Keep only the fraction of a period, q − rint(q) with
    // q = u/(4K) (exact), so the split products below cannot overflow into NaN (fuzz: u ≈
    // 1e120…1e300 gave NaN and |sn| > 1). libm's fmod is avoided: it has a panic path.
    // 2^(p−2) = ½/ε exactly (ε = 2^(1−p)); a constant, no libm scalbn call per evaluation.
    let tame = T::HALF / T::EPS;
    let u = if !matches!(p.kind, Kind::One) && u.abs() * p.inv_k >= tame {
        let q = u * p.inv_k * T::c(0.25);
        (q - q.rint()) * (T::c(4.0) * p.k.hi)
    } else {
        u
    };
    // Feature `small`: one instantiation per series (all terms, whatever m), ≈ 4 KiB less
    // code on thumbv7em; the extra terms are below ε where the default build drops them, so
    // accuracy is the same and only the m-dependent early exit is lost.
    #[cfg(feature = "small")]
    match p.kind {
        Kind::Trig => trig::<T, 6>(p, u),
        Kind::Hyp => hyp::<T, 3>(p, u),
        Kind::One => one(u),
    }
    #[cfg(not(feature = "small"))]
    match p.kind {
        Kind::Trig => match p.nterms {
            0..=2 => trig::<T, 2>(p, u),
            3 => trig::<T, 3>(p, u),
            4 => trig::<T, 4>(p, u),
            5 => trig::<T, 5>(p, u),
            _ => trig::<T, 6>(p, u),
        },
        Kind::Hyp => match p.nterms {
            1 => hyp::<T, 1>(p, u),
            2 => hyp::<T, 2>(p, u),
            _ => hyp::<T, 3>(p, u),
        },
        Kind::One => one(u),
    }
}

/// m = 1: sn = tanh u, cn = dn = sech u.
#[inline(always)]
fn one<T: Real>(u: T) -> SnCnDn<T> {
    let e = (-u.abs()).exp();
    let t = u.tanh();
    let h = (e + e) / (T::ONE + e * e);
    SnCnDn {
        sn: t,
        cn: h,
        dn: h,
    }
}

/// m ≤ 1/2: theta quotients at v = πu/(2K) for every real u (module docs), with the N
/// leading nome powers (`JacobiParam::nterms`, fixed per m).
#[inline(never)]
pub(super) fn trig<T: Real, const N: usize>(p: &JacobiParam<T>, u: T) -> SnCnDn<T> {
    let [q, q2, q4, q6, q9, q12] = p.q;
    let (vh, ve) = two_prod_c(u, p.scale.hi, p.split[0], p.split[1]);
    let vl = ve + u * p.scale.lo;
    // Beyond |u| ≈ 2^(emax − p/2) the split overflows (the result is then bounded but not
    // accurate, as documented): drop the low word instead of propagating NaN.
    let vl = if vl.is_finite() { vl } else { T::ZERO };
    let (s0, c0) = vh.sin_cos();
    // sin, cos of v_h + v_l: to first order while v_l²/2 < ε/4 (v_l ≤ ulp(v_h), so for
    // |v| below ≈ 2^(p/2)); beyond, ulp(v_h) is no longer small and the rotation by v_l is
    // applied in full (fuzz: sn² + cn² − 1 = 3e-6 at u = 48960 in f32, 7e-9 at u = 1e12 in f64
    // from the dropped v_l²/2).
    let (s, c) = if vl * vl < T::EPS * T::HALF {
        (s0 + c0 * vl, c0 - s0 * vl)
    } else {
        let (sl, cl) = vl.sin_cos();
        (s0 * cl + c0 * sl, c0 * cl - s0 * sl)
    };
    let s2 = s * s;
    let c2 = c * c;
    let two = T::TWO;
    let c2v = T::ONE - two * s2;
    // θ3(v) − 1 = 2(q cos 2v + q⁴ cos 4v + q⁹ cos 6v), θ4(v) − 1 the same with signs
    // −, +, −; θ1(v)/(2q^¼ sin v) − 1 (pm) and θ2(v)/(2q^¼ cos v) − 1 (qm) as polynomials in
    // sin²v, cos²v (DLMF 20.2.1–4). N = number of the powers q, q², q⁴, q⁶, q⁹, q¹² kept.
    let mut th3 = q * c2v;
    let mut th4 = -th3;
    let mut pm = -(q2 * (T::THREE - T::c(4.0) * s2));
    let mut qm = q2 * (T::c(4.0) * c2 - T::THREE);
    if N >= 3 {
        let c4v = two * c2v * c2v - T::ONE;
        th3 = th3 + q4 * c4v;
        th4 = th4 + q4 * c4v;
        if N >= 4 {
            pm = pm + q6 * (T::c(5.0) + s2 * (T::c(16.0) * s2 - T::c(20.0)));
            qm = qm + q6 * (T::c(5.0) + c2 * (T::c(16.0) * c2 - T::c(20.0)));
        }
        if N >= 5 {
            let c6v = c2v * (two * c4v - T::ONE);
            th3 = th3 + q9 * c6v;
            th4 = th4 - q9 * c6v;
        }
        if N >= 6 {
            pm = pm - q12 * (T::c(7.0) + s2 * (T::c(-56.0) + s2 * (T::c(112.0) - T::c(64.0) * s2)));
            qm = qm + q12 * (T::c(-7.0) + c2 * (T::c(56.0) + c2 * (T::c(64.0) * c2 - T::c(112.0))));
        }
    }
    let th3 = th3 + th3;
    let th4 = th4 + th4;
    let inv = T::ONE / (T::ONE + th4);
    let fm1 = (p.cf * (T::ONE + pm) + (pm - th4)) * inv;
    let gm1 = (p.cg * (T::ONE + qm) + (qm - th4)) * inv;
    let hm1 = (p.ch * (T::ONE + th3) + (th3 - th4)) * inv;
    SnCnDn {
        sn: s + s * fm1,
        cn: c + c * gm1,
        dn: T::ONE + hm1,
    }
}

/// 1/2 < m < 1: hyperbolic series after the quarter-period reduction (module docs), with the
/// N leading powers of y = p/w (`JacobiParam::nterms`, fixed per m).
#[inline(never)]
pub(super) fn hyp<T: Real, const N: usize>(p: &JacobiParam<T>, u: T) -> SnCnDn<T> {
    let one = T::ONE;
    let zero = T::ZERO;
    let au = u.abs();
    // u = jK + r, |r| ≤ K/2, in double word (see `eval.rs`).
    let xk = au * p.inv_k;
    let big = T::RINT_SHIFT;
    let j = if xk < T::c(0.75) * big {
        (xk + big) - big
    } else {
        xk
    };
    let (ph, pl) = two_prod_c(j, p.k.hi, p.split[2], p.split[3]);
    let (rh, rl) = minus_periods(au, j, ph, pl, p.k);
    let quad = j.to_i32_sat() & 3;
    let odd = quad & 1 == 1;
    let neg_r = rh < zero;
    let ar = rh.abs();
    let ar_lo = if neg_r { -rl } else { rl };
    // x = π|r|/(2K′) = |r|(1 − δ) in double word.
    let (dh, dl) = two_prod_c(ar, p.delta, p.split[4], p.split[5]);
    let x = ar - dh;
    let xlo = (((ar - x) - dh) - dl) + ar_lo * p.scale.hi;
    // e = e^(−x), 1 − e, to relative precision, then the low word of x to first order.
    let (e0, omw0) = if x < T::LN_2 {
        let em = (-x).exp_m1();
        (one + em, -em)
    } else {
        let e = (-x).exp();
        (e, one - e)
    };
    let ex = e0 * xlo;
    let e = e0 - ex;
    let omw1 = omw0 + ex;
    let [py, pp, p2, p4, p6, p9] = p.q;
    let w = e * e;
    let omw = omw1 * (one + e);
    let opw = one + w;
    let e2 = e + e;
    let y = if py > zero { py / w } else { zero };
    let cut = |v: T| if v < T::EPS { zero } else { v };
    let w1 = cut(w);
    let w2 = cut(w1 * w1);
    // Level 1: the y terms; level 2 adds y², level 3 adds y³ (N is the per-m term count).
    let t1 = pp * y;
    let g1 = one + w1 + w2;
    let h1 = one - w1 + w2;
    let u1 = y * (one + w2);
    let (mut a, mut b) = (-(t1 * g1), t1 * h1);
    let (mut u2, mut u3) = (zero, zero);
    if N >= 2 {
        let w3 = cut(w2 * w1);
        let w4 = cut(w2 * w2);
        let y2 = y * y;
        let t2 = p4 * y2;
        let g2 = g1 + w3 + w4;
        let h2 = h1 - w3 + w4;
        a = a + t2 * g2;
        b = b + t2 * h2;
        u2 = p2 * y2 * (one + w4);
        if N >= 3 {
            let w6 = cut(w3 * w3);
            let y3 = y2 * y;
            let t3 = p9 * y3;
            let g3 = g2 + w4 * (w1 + w2);
            let h3 = h2 - w4 * (w1 - w2);
            a = a - t3 * g3;
            b = b + t3 * h3;
            u3 = p6 * y3 * (one + w6);
        }
    }
    let t4m = u2 - u1 - u3;
    let t3m = u1 + u2 + u3;
    // Numerators minus one: F − 1, G − 1, H − 1 (constant ratios folded in).
    let ff = p.cf * (one + a) + a;
    let gg = p.cg * (one + t4m) + t4m;
    let hh = p.ch * (one + t3m) + t3m;
    // Even j: sn r = tanh x · F/(1+b), cn r = sech x · G/(1+b), dn r = sech x · H/(1+b).
    // Odd j:  cd r = G/H, sd r = sinh x · F/H, nd r = cosh x · (1+b)/H.
    let (z, hz) = if odd { (hh, b) } else { (b, hh) };
    let iz = one / (one + z);
    let xf = (ff - z) * iz;
    let xg = (gg - z) * iz;
    let xh = (hz - z) * iz;
    // tanh x = (1−w)/(1+w), sech x = 2e/(1+w); sinh x ∝ (1−w)/(2e), cosh x ∝ (1+w)/(2e).
    let (den, num) = if odd { (e2, opw) } else { (opw, e2) };
    let ba = omw / den;
    let bc = num / den;
    let bb = if odd { one } else { bc };
    let sf = ba + ba * xf;
    let sg = bb + bb * xg;
    let sh = bc + bc * xh;
    // Quarter-period shift (DLMF Table 22.4.3) and the signs of r, j mod 4 and u, all exact.
    let kp = if odd { p.kp } else { one };
    let sr = if neg_r { -one } else { one };
    let sq = if quad & 2 == 2 { -one } else { one };
    let su = if u < zero { -one } else { one };
    let f = sr * sf;
    let (sn, cn) = if odd { (sg, -(kp * f)) } else { (f, sg) };
    SnCnDn {
        sn: sn * (sq * su),
        cn: cn * sq,
        dn: kp * sh,
    }
}
