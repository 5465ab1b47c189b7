//! Reduction of the amplitude φ by multiples of π for the Legendre integrals:
//! F(φ + kπ) = F(φ) + 2kK, E(φ + kπ) = E(φ) + 2kE, Π(φ + kπ) = Π(φ) + 2kΠ (DLMF 19.2.10),
//! with what F, E and Π share around it: Δ² = 1 − m sin²φ, the arguments of m > 1, the input
//! check and the test for the two-term forms of a tiny reduced amplitude.
use crate::{Error, Result};
use elastica_real::{sin_cos_half_pi, Dd, Real};

/// φ = kπ + r with |r| ≤ π/2, as (k, sin r, cos r) with cos r ≥ 0.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Reduced<T> {
    /// number of half-periods (an integer-valued float)
    pub k: T,
    /// sin r
    pub s: T,
    /// cos r ≥ 0
    pub c: T,
}

/// Reduce a finite φ. For |φ| ≤ π/2 this is one [`sin_cos_half_pi`] (libm's `sincos` in
/// `f64`, a pure-`f32` kernel without argument reduction in `f32`), as are the sines and
/// cosines of the reduced r and of π/2 − |r| below; otherwise
/// k = rint(φ/π), r = (φ − k·fl(π)) − k·(π − fl(π)) with the first difference by one fused
/// multiply-add (exact for |k| < 2^(p−2)), so r carries a relative error of a few ulps even at
/// φ = kπ. Beyond that, r comes from libm's exactly reduced sin φ and cos φ.
#[inline]
pub(crate) fn reduce<T: Real>(phi: T) -> Reduced<T> {
    let (k, s, c) = if phi.abs() <= T::FRAC_PI_2 {
        let (s, c) = sin_cos_half_pi(phi);
        (T::ZERO, s, c)
    } else {
        let k = (phi / T::PI).rint();
        if k.abs() >= T::HALF / T::EPS {
            // |k| ≥ 2^(p−2): k·fl(π) is no longer exact, and one ulp of φ may span many
            // periods. libm's sin_cos reduces φ exactly (Payne–Hanek), so r comes from
            // (sin φ, cos φ) themselves; k then carries its own rounding, a relative error
            // of ε in the 2kK-type term, as φ/π does.
            let (s, c) = phi.sin_cos();
            return if c < T::ZERO {
                Reduced { k, s: -s, c: -c }
            } else {
                Reduced { k, s, c }
            };
        }
        // r = r_hi + r_lo exactly enough: r_hi = φ − k·fl(π) (one rounding, exact for
        // |k| < 2^(p−2) near the half-periods), r_lo = −k·(π − fl(π)).
        let r_hi = (-k).mul_add(T::PI, phi);
        let r_lo = -k * T::PI_LO;
        if r_hi.abs() > T::FRAC_PI_4 {
            // near ±π/2 the integrands are steep (1/Δ ~ 1/√m_c): form the distance
            // d = π/2 − |r| in two parts so cos r = sin d keeps its relative accuracy
            let sg = if r_hi > T::ZERO { T::ONE } else { -T::ONE };
            let d = (T::FRAC_PI_2 - r_hi.abs()) + (T::HALF * T::PI_LO - sg * r_lo);
            let (sd, cd) = sin_cos_half_pi(d);
            (k, sg * cd, sd)
        } else {
            let (s, c) = sin_cos_half_pi(r_hi + r_lo);
            (k, s, c)
        }
    };
    if c < T::ZERO {
        // |r| exceeded π/2 by rounding: shift by one more half-period (sin, cos change sign)
        let dk = if s > T::ZERO { T::ONE } else { -T::ONE };
        Reduced {
            k: k + dk,
            s: -s,
            c: -c,
        }
    } else {
        Reduced { k, s, c }
    }
}

/// 1 − m sin²φ without cancellation: m_c + m cos²φ for m ≥ 0, 1 + |m| sin²φ for m < 0.
#[inline(always)]
pub(crate) fn delta2<T: Real>(s: T, c: T, m: T, mc: T) -> T {
    if m >= T::ZERO {
        mc + m * (c * c)
    } else {
        T::ONE - m * (s * s)
    }
}

/// φ = kπ + r as in [`reduce`], with sin r and cos r as double words (h, l), h + l accurate
/// to about 2^-56 (`f64`; 2^-25 in `f32`: the leading terms exact, the tails in working
/// precision), a small fraction of an ulp:
/// for the third-kind integral near its pole, where 1 − n sin²φ cancels and the rounding of a
/// libm sin φ alone would set the error (dΠ/dφ = 1/((1 − n sin²φ)Δ)).
#[derive(Clone, Copy, Debug)]
pub(crate) struct ReducedDw<T> {
    /// number of half-periods (an integer-valued float)
    pub k: T,
    /// sin r
    pub s: Dd<T>,
    /// cos r ≥ 0
    pub c: Dd<T>,
}

/// [`reduce`] with double-word sin r, cos r (see [`ReducedDw`]).
#[inline(never)]
pub(crate) fn reduce_dw<T: Real>(phi: T) -> ReducedDw<T> {
    let (k, rh, rl) = if phi.abs() <= T::FRAC_PI_2 {
        (T::ZERO, phi, T::ZERO)
    } else {
        let k = (phi / T::PI).rint();
        if k.abs() >= T::ONE / (T::c(16.0) * T::EPS) {
            // beyond 2^(p−5) half-periods the two-term reduction is not exact: the plain
            // reduction (documented as inaccurate there), low parts zero
            let r = reduce(phi);
            return ReducedDw {
                k: r.k,
                s: Dd::new(r.s),
                c: Dd::new(r.c),
            };
        }
        (k, (-k).mul_add(T::PI, phi), -k * T::PI_LO)
    };
    let (s, c) = if rh.abs() <= T::FRAC_PI_4 {
        sin_cos_dw(rh, rl)
    } else {
        // d = π/2 − |r| in two parts (the first exact by Sterbenz), sin r = ±cos d, cos r = sin d
        let sg = if rh > T::ZERO { T::ONE } else { -T::ONE };
        let dh = T::FRAC_PI_2 - rh.abs();
        let dl = T::HALF * T::PI_LO - sg * rl;
        let (sd, cd) = sin_cos_dw(dh, dl);
        (cd.scale(sg), sd)
    };
    if c.hi < T::ZERO {
        let dk = if s.hi > T::ZERO { T::ONE } else { -T::ONE };
        ReducedDw {
            k: k + dk,
            s: s.neg(),
            c: c.neg(),
        }
    } else {
        ReducedDw { k, s, c }
    }
}

/// sin and cos of x + xl (|x| ≤ π/4 plus rounding, |xl| ≤ 2^-50 |x|) as double words:
/// sin x = x − x³/6 + x⁵ P(x²), cos x = 1 − x²/2 + x⁴ Q(x²) (Taylor to x¹⁹ / x¹⁸, truncation
/// below 1e-19 at π/4; the rounding of the tails, ≤ 2^-52 of x⁵/120, sets the accuracy), with x², x³/6 and 1 − x²/2 as exact double words (`two_prod`,
/// `two_sum`, an FMA remainder for the division by 6) and only the small tails in plain
/// arithmetic; the low part xl enters to first order (sin += cos·xl, cos −= sin·xl).
#[inline]
fn sin_cos_dw<T: Real>(x: T, xl: T) -> (Dd<T>, Dd<T>) {
    let (a2, b2) = x.two_prod(x);
    // sin
    let (a3, e3) = x.two_prod(a2);
    let b3 = e3 + x * b2;
    let six = T::c(6.0);
    let q = a3 / six;
    let rq = (-six).mul_add(q, a3);
    let ql = (rq + b3) / six;
    let f = |k: f64| T::c(1.0 / k);
    let p = f(121645100408832000.0); // 1/19!
    let p = f(355687428096000.0) - a2 * p; // 1/17!
    let p = f(1307674368000.0) - a2 * p; // 1/15!
    let p = f(6227020800.0) - a2 * p; // 1/13!
    let p = f(39916800.0) - a2 * p; // 1/11!
    let p = f(362880.0) - a2 * p; // 1/9!
    let p = f(5040.0) - a2 * p; // 1/7!
    let p = f(120.0) - a2 * p; // 1/5!
    let tail_s = a3 * a2 * p;
    let (sh, l1) = x.two_sum(-q);
    let sl = (l1 - ql) + tail_s;
    let (sh, sl) = sh.two_sum(sl);
    // cos
    let qc = f(6402373705728000.0); // 1/18!
    let qc = f(20922789888000.0) - a2 * qc; // 1/16!
    let qc = f(87178291200.0) - a2 * qc; // 1/14!
    let qc = f(479001600.0) - a2 * qc; // 1/12!
    let qc = f(3628800.0) - a2 * qc; // 1/10!
    let qc = f(40320.0) - a2 * qc; // 1/8!
    let qc = f(720.0) - a2 * qc; // 1/6!
    let qc = f(24.0) - a2 * qc; // 1/4!
    let tail_c = a2 * a2 * qc;
    let (ch, l2) = T::ONE.two_sum(-(T::HALF * a2));
    let cl = (l2 - T::HALF * b2) + tail_c;
    let (ch, cl) = ch.two_sum(cl);
    // the low part of the argument, to first order
    let sl = sl + ch * xl;
    let cl = cl - sh * xl;
    (Dd::sum(sh, sl), Dd::sum(ch, cl))
}

/// 1/(2k+1)! as (hi, lo) `f64` pairs (MPFR), k = 0…13: the coefficients of sin x / x in x².
const SINC: [(f64, f64); 14] = [
    (1.0, 0.0),
    (0.16666666666666666, 9.25185853854297e-18),
    (0.008333333333333333, 1.1564823173178714e-19),
    (0.0001984126984126984, 1.7209558293420705e-22),
    (2.7557319223985893e-06, -1.858393274046472e-22),
    (2.505210838544172e-08, -1.448814070935912e-24),
    (1.6059043836821613e-10, 1.2585294588752098e-26),
    (7.647163731819816e-13, 7.03872877733453e-30),
    (2.8114572543455206e-15, 1.6508842730861433e-31),
    (8.22063524662433e-18, 2.2141894119604265e-34),
    (1.9572941063391263e-20, -1.3643503830087908e-36),
    (3.868170170630684e-23, -8.843177655482344e-40),
    (6.446950284384474e-26, -1.9330404233703465e-42),
    (9.183689863795546e-29, 1.4303150396787322e-45),
];

/// sin²x for a double word x (|x| ≤ π/4 + rounding) as a double word accurate to about
/// 2^-100 (`f64`) / 2^-46 (`f32`) relative: x² (sin x / x)² with sin x / x = Σ (−x²)^k/(2k+1)!
/// in double-word arithmetic through k = 7 (`f64`) / 4 (`f32`) and the rest, below 2^-53 /
/// 2^-24 of the sum at π/4, in working precision.
fn sin2_dd<T: Real>(x: Dd<T>) -> Dd<T> {
    let y = x.mul(x);
    let (head, last) = (T::SIN2_DD_HEAD, T::SIN2_LAST);
    let coef = |k: usize| {
        let (h, l) = SINC.get(k).copied().unwrap_or((0.0, 0.0));
        let hi = T::c(h);
        let lo = T::c((h - hi.to_f64()) + l);
        let c = Dd { hi, lo };
        if k.is_multiple_of(2) {
            c
        } else {
            c.neg()
        }
    };
    // tail in working precision: Σ_{k>head} c_k y^(k−head−1)
    let mut t = T::ZERO;
    let mut k = last;
    while k > head {
        t = coef(k).hi + y.hi * t;
        k -= 1;
    }
    let mut sc = coef(head).add(y.mul(Dd::new(t)));
    let mut k = head;
    while k > 0 {
        k -= 1;
        sc = coef(k).add(y.mul(sc));
    }
    y.mul(sc.mul(sc))
}

/// Δ² = 1 − m sin²φ = cos²φ + m_c sin²φ for m > 1 (m_c = 1 − m < 0, given as an exact
/// double word) and |φ| ≤ π/2, as a double word accurate to about ε² in absolute terms: the
/// reciprocal-modulus domain (DLMF 19.7.4), where the difference cancels as m sin²φ → 1 and
/// F(φ|m), Π(n; φ|m) depend on it like 1/Δ (dF/dφ = 1/Δ), so that the rounding of a
/// working-precision sin φ (ε/Δ² relative in Δ²) would set their error. sin²φ by [`sin2_dd`]
/// for |φ| ≤ π/4, Δ² = (1 − s²) + m_c s²; beyond, with d = π/2 − |φ| in two parts (the first
/// exact by Sterbenz) and q = sin²d = cos²φ, Δ² = (q + m_c) − m_c q.
pub(crate) fn delta2_big_m<T: Real>(phi: T, mc: Dd<T>) -> Dd<T> {
    let a = phi.abs();
    // m_c · q as a double word; a huge |m_c| (with q ≤ 1/|m_c| tiny there) exchanges an exact
    // power of two with q first, so that neither factor is beyond the Veltkamp split's range
    let mul = |q: Dd<T>| {
        let k = T::MAX.frexp().1 / 2; // 64 (f32) or 512 (f64)
        if mc.hi.abs() > T::ONE.scalbn(k) {
            mc.scalbn(-k).mul(q.scalbn(k))
        } else {
            mc.mul(q)
        }
    };
    if a <= T::FRAC_PI_4 {
        let s2 = sin2_dd(Dd::new(a));
        Dd::new(T::ONE).add(s2.neg()).add(mul(s2))
    } else {
        // normalized (the low part of π/2 is not small beside π/2 − |φ| → 0)
        let q = sin2_dd(Dd::sum(T::FRAC_PI_2 - a, T::HALF * T::PI_LO));
        let p = mul(q);
        q.add(mc).add(p.neg())
    }
}

/// sin φ, cos φ and Δ² = 1 − m sin²φ (accurate, [`delta2_big_m`]) for m > 1, or `None` where
/// the integrals of the reciprocal-modulus domain are not real: |φ| > π/2 (the path crosses
/// m sin²θ = 1) or m sin²φ > 1.
#[inline]
pub(crate) fn big_m_args<T: Real>(phi: T, mc: Dd<T>) -> Option<(T, T, T)> {
    if phi.abs() > T::FRAC_PI_2 {
        return None;
    }
    let d2 = delta2_big_m(phi, mc).t();
    if d2 < T::ZERO || d2.is_nan() {
        return None;
    }
    let (s, c) = sin_cos_half_pi(phi);
    Some((s, c.abs(), d2))
}

/// Both arguments finite, else [`Error::NotFinite`] (the domain checks are the callers').
#[inline]
pub(crate) fn check<T: Real>(phi: T, m: T) -> Result<()> {
    if !(phi.is_finite() && m.is_finite()) {
        return Err(Error::NotFinite);
    }
    Ok(())
}

/// An incomplete integral of (φ, m) from its two kernels: for m > 1, `big(φ, m_c)` with
/// m_c = 1 − m as an exact double word (2Sum of m and −1: the reciprocal-modulus forms need
/// m_c to more than working precision as m sin²φ → 1); otherwise `small(φ, m, 1 − m)`.
/// [`Error::NotFinite`] first (the domain checks are the kernels').
#[inline(always)]
pub(crate) fn by_parameter<T: Real>(
    phi: T,
    m: T,
    big: impl FnOnce(T, Dd<T>) -> Result<T>,
    small: impl FnOnce(T, T, T) -> T,
) -> Result<T> {
    check(phi, m)?;
    if m > T::ONE {
        let (h, l) = m.two_sum(-T::ONE);
        return big(phi, Dd { hi: -h, lo: -l });
    }
    Ok(small(phi, m, T::ONE - m))
}

/// [`by_parameter`] from the complementary parameter m_c = 1 − m itself (exact near m = 1):
/// `big(φ, m_c)` for m_c < 0, otherwise `small(φ, 1 − m_c, m_c)`.
#[inline(always)]
pub(crate) fn by_complement<T: Real>(
    phi: T,
    mc: T,
    big: impl FnOnce(T, Dd<T>) -> Result<T>,
    small: impl FnOnce(T, T, T) -> T,
) -> Result<T> {
    check(phi, mc)?;
    if mc < T::ZERO {
        return big(phi, Dd::new(mc));
    }
    Ok(small(phi, T::ONE - mc, mc))
}

/// Whether the reduced amplitude is small enough for the two-term forms F(r) = s (1 +
/// (1 + m) s²/6), E(r) = s (1 + m_c s²/6) (s = sin r): s² (1 + |m|) ≤ 2^-30 (`f64`) / 2^-14
/// (`f32`), where the next terms, below s⁵ (1 + |m|)² (the degree-2 terms of the R_F and
/// R_D series about 1, coefficients < 1), stay under ε/64 of the value. φ = kπ (the
/// reduction leaves r = O(kε)) and tiny φ take it.
#[inline(always)]
pub(crate) fn tiny_r<T: Real>(s2: T, m: T) -> bool {
    s2 * (T::ONE + m.abs()) <= T::FE_TINY_R
}

/// Where F's and E's complementary-amplitude forms near m = 1, φ = π/2 apply (0 < m < 1, the
/// spread test √m_c (1 + |s|) ≥ 4 (c + Δ) Δ in squares, r not tiny, the roots √m_c |s|, √m_c,
/// Δ within the closed-form first step's range): those two roots (√m_c |s|, √m_c), else `None`.
/// The spread test implies m_c ≤ 1/4 ((1 + |s|)² ≤ 4, (c + Δ)² ≥ Δ² ≥ m_c give
/// 4 m_c ≥ 16 m_c²), so m_c ≤ 0.3 (room for the roundings) screens it with one comparison.
#[inline(always)]
pub(crate) fn corner_roots<T: Real>(s: T, c: T, d2: T, d: T, m: T, mc: T) -> Option<(T, T)> {
    if !(m > T::ZERO && mc > T::ZERO && mc <= T::c(0.3)) {
        return None;
    }
    let s1 = T::ONE + s.abs();
    let w = c + d;
    if mc * (s1 * s1) < T::c(16.0) * (w * w) * d2 {
        return None;
    }
    let sm = mc.sqrt();
    let u = sm * s.abs();
    if tiny_r(s * s, m) || !crate::carlson_legendre::roots_ok(u, sm, d) {
        return None;
    }
    Some((u, sm))
}

/// Test support shared by F and E (`ellip_f`, `ellip_einc` tests): their tiny-m and tiny-r
/// forms against the Carlson paths, in both precisions.
#[cfg(test)]
pub(crate) mod tiny_checks {
    use elastica_real::Real;

    /// The complementary-amplitude form near m = 1, φ = π/2 against the direct one on both
    /// sides of its seams: `red(s, c, m, m_c)` (which takes the corner form where it applies)
    /// against `general(φ, m, m_c)` within 3 ulps, for m_c = 1e-3 … 1e-15 and π/2 − φ =
    /// 10^(−j/4); `taken(s, c, m, m_c)` says whether the corner form applied, which must
    /// happen at more than 20 of the points.
    pub(crate) fn corner_matches_direct(
        name: &str,
        red: fn(f64, f64, f64, f64) -> f64,
        general: fn(f64, f64, f64) -> f64,
        taken: fn(f64, f64, f64, f64) -> bool,
    ) {
        let mut n = 0;
        for &mc in &[1e-3, 1e-6, 1e-9, 1e-12, 1e-15] {
            let m = 1.0 - mc;
            for j in 0..60 {
                let delta = 10f64.powf(-0.25 * f64::from(j));
                let phi = core::f64::consts::FRAC_PI_2 - delta;
                let (s, c) = phi.sin_cos();
                let want = red(s, c, m, 1.0 - m);
                let got = general(phi, m, 1.0 - m);
                assert!(
                    (got - want).abs() <= 3.0 * f64::EPSILON * want.abs(),
                    "{name}({phi}|{m}): {got} vs {want}"
                );
                if taken(s, c, m, 1.0 - m) {
                    n += 1;
                }
            }
        }
        assert!(n > 20, "{n}");
    }

    /// `first(φ, m, m_c)` (the first-order form for |m| ≤ `T::FE_TINY_M`) against
    /// `general(φ, m, m_c)` (the Carlson path) for m = ±tiny_m and smaller, φ up to 1e4:
    /// within 2 ulps of the value.
    pub(crate) fn tiny_m<T: Real>(name: &str, first: fn(T, T, T) -> T, general: fn(T, T, T) -> T) {
        let t = T::FE_TINY_M;
        for &m in &[t, -t, t * T::c(0.01), -t * T::c(1e-9), T::ZERO] {
            for i in -200i32..=200 {
                let phi = T::c(f64::from(i) * 0.0731 + f64::from(i.signum()) * 1e-6);
                for phi in [phi, phi * T::c(50.0), T::c(1e-5) * phi] {
                    let a = first(phi, m, T::ONE - m);
                    let b = general(phi, m, T::ONE - m);
                    let tol = T::c(2.0) * T::EPS * b.abs();
                    assert!(
                        (a - b).abs() <= tol,
                        "{name}({}|{}): {} vs {}",
                        phi.to_f64(),
                        m.to_f64(),
                        a.to_f64(),
                        b.to_f64()
                    );
                }
            }
        }
    }

    /// `red(s, c, m, m_c)` (taking the two-term form for s²(1 + |m|) ≤ `T::FE_TINY_R`) against
    /// `carlson(s, c, m, m_c)` at and below the threshold, m from −1e9 to 1: within 1.5 ulps.
    pub(crate) fn tiny_r<T: Real>(red: fn(T, T, T, T) -> T, carlson: fn(T, T, T, T) -> T) {
        let lim = T::FE_TINY_R.to_f64();
        for &m in &[-1e9, -3.0, -0.5, 0.0, 0.3, 0.99, 1.0] {
            for &f in &[1.0, 0.5, 1e-3, 1e-9] {
                let s = T::c(libm::sqrt(lim * f / (1.0 + libm::fabs(m))));
                let (m, mc) = (T::c(m), T::ONE - T::c(m));
                let c = (T::ONE - s * s).sqrt();
                let (a, b) = (red(s, c, m, mc), carlson(s, c, m, mc));
                assert!(
                    (a - b).abs() <= T::c(1.5) * T::EPS * b.abs(),
                    "{} {}",
                    s.to_f64(),
                    m.to_f64()
                );
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{reduce, reduce_dw};
    use elastica_real::Real;

    /// The double words agree with the plain reduction to within its rounding, and satisfy
    /// sin² + cos² = 1 far below one ulp (1e-17 in f64, 2e-8 in f32; evaluated with error-free
    /// products).
    fn check<T: Real>(phi: T, tol_id: f64) {
        let d = reduce_dw(phi);
        let r = reduce(phi);
        assert!(d.k == r.k, "k at {}", phi.to_f64());
        let e = T::c(4.0) * T::EPS;
        assert!((d.s.hi - r.s).abs() <= e, "sin at {}", phi.to_f64());
        assert!((d.c.hi - r.c).abs() <= e, "cos at {}", phi.to_f64());
        let (a, al) = d.s.hi.two_prod(d.s.hi);
        let (b, bl) = d.c.hi.two_prod(d.c.hi);
        let (h, hl) = a.two_sum(b);
        let low = hl + al + bl + T::TWO * (d.s.hi * d.s.lo + d.c.hi * d.c.lo);
        let id = ((h - T::ONE) + low).to_f64().abs();
        assert!(id <= tol_id, "identity {id:e} at {}", phi.to_f64());
    }

    #[test]
    fn double_word_sin_cos() {
        for i in -4000i32..=4000 {
            let phi = f64::from(i) * 2.5e-3 + 1e-7 * f64::from(i % 7);
            check::<f64>(phi, 1e-17);
            check::<f32>(phi as f32, 2e-8);
        }
        use core::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};
        for phi in [1e-300, FRAC_PI_4, FRAC_PI_2, PI, 1e5] {
            check::<f64>(phi, 1e-17);
        }
    }
}
