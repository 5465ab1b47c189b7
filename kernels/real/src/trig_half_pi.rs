//! sin and cos on |x| ≤ π/2 for the Legendre amplitudes: [`sin_cos_half_pi`].
use crate::{Format, Real};

/// π/2 − P0 − P1 for `f32` (P0 = fl32(π/2), P1 = `FRAC_PI_2_LO` of `f32`), an `f32` value.
const PIO2_TAIL_32: f64 = -1.715_124_510_005_881_9e-15;

/// S(z) for `f32` (each an `f32` value written as its `f64` literal), 2^−28.1 relative.
const SIN_32: [f64; 4] = [
    -0.166_666_671_633_720_4,
    0.008_333_331_905_305_386,
    -0.000_198_400_870_431_214_57,
    2.724_992_555_158_678_4e-6,
];
/// C(z) for `f32`, 2^−30.2 relative.
const COS_32: [f64; 3] = [
    0.041_666_664_183_139_8,
    -0.001_388_830_249_197_781,
    2.454_794_230_288_826e-5,
];

/// Σ c_k z^k by Estrin's scheme (pairs c_k + c_(k+1) z, then pairs of pairs with z², z⁴: a
/// dependency chain of three multiply-adds instead of N; the coefficients are `f32` values,
/// read exactly). 3 ≤ N ≤ 7.
#[inline(always)]
fn estrin<T: Real, const N: usize>(c: &[f64; N], z: T) -> T {
    // N is a constant: every test below is resolved at compile time, no zero terms are added
    let k = |i: usize| T::c(c.get(i).copied().unwrap_or(0.0));
    let z2 = z * z;
    let p01 = k(0) + k(1) * z;
    let p23 = if N > 3 { k(2) + k(3) * z } else { k(2) };
    let lo = p01 + p23 * z2;
    if N <= 4 {
        return lo;
    }
    let p45 = if N > 5 { k(4) + k(5) * z } else { k(4) };
    let hi = if N > 6 { p45 + k(6) * z2 } else { p45 };
    lo + hi * (z2 * z2)
}

/// sin x and cos x together for |x| ≤ π/2 (the amplitude range of the Legendre elliptic
/// integrals): for `f32` without the general argument reduction of [`crate::trig_f32`] and
/// with a cheaper cosine; for `f64` libm's `sincos` (libm's own reduction is already short
/// there, and on the host its latency measured below this kernel's in `f64`).
///
/// # Method (`f32`)
/// 1. a = |x|. For a > π/4 the complement r = π/2 − a, with π/2 = P0 + P1 + P2 (the format's
///    π/2 to about 3p bits): P0 − a is exact (Sterbenz: P0/2 ≤ a ≤ 2 P0 for a ∈ [π/4, 3π/4]),
///    rh = fl((P0 − a) + P1), and rl = (P1 − (rh − (P0 − a))) + P2 its exact rounding error
///    (Fast2Sum, |P0 − a| ≥ |P1| or P0 − a = 0) plus the tail, so rh + rl = π/2 − a to about
///    2^−(3p−2) absolute. Otherwise r = a, rl = 0.
/// 2. On |r| ≤ π/4 (z = rh²), with polynomials fitted here (mpmath `chebyfit` at 60 digits
///    on z ∈ [0, (π/4)²], the coefficients then rounded to `f32`; error = the maximum over
///    2000 points of the rounded polynomial against mpmath, relative to the function), both
///    by Estrin's scheme:
///    - sin r ≈ rh + (rh·z·S(z) + rl·(1 − z/2)), S of degree 3: relative error 2^−28.1;
///    - cos r ≈ w + (((1 − w) − z/2) + (z²·C(z) − rh·rl)) with w = 1 − z/2 (its rounding
///      recovered by the bracket, exact by Sterbenz), C of degree 2: relative error 2^−30.2.
/// 3. sin x = ±cos r, cos x = sin r for a > π/4 (sin x = ±sin r, cos x = cos r otherwise),
///    the sign of sin x that of x; the swap and the sign are exact products with 0, 1 and
///    ±1 (selections of constants, no branch on the result).
///
/// The last addition of each result rounds once (½ ulp); what is added to it is at most
/// 0.11 |sin r| resp. 0.31 |cos r| (before the compensation of 1 − z/2) and carries a few
/// roundings of its own, so both results stay within 1 ulp. Measured against MPFR by the
/// host test `trig_half_pi` (`cargo test -p host-tests --release --test trig_half_pi`):
/// uniform on [−π/2, π/2], next to the seam π/4, next to ±π/2 and small |x|, in `f32` and
/// `f64`; the test asserts ≤ 1 ulp and prints the figures (the `sin_cos_half_pi` rows of
/// `docs/accuracy.md`).
///
/// Domain: finite |x| ≤ π/2 (and up to 3π/4 with the same accuracy, where cos x < 0). NaN
/// gives NaN; other inputs give finite values without meaning (the callers reduce first).
///
/// ```
/// use elastica_real::sin_cos_half_pi;
/// let (s, c) = sin_cos_half_pi(1.2f64);
/// assert_eq!((s, c), libm::sincos(1.2));
/// let (s, c) = sin_cos_half_pi(-0.3f32);
/// assert!((s + 0.295_520_2).abs() <= 3e-8 && (c - 0.955_336_5).abs() <= 6e-8);
/// ```
#[inline(always)]
pub fn sin_cos_half_pi<T: Real>(x: T) -> (T, T) {
    if T::FORMAT == Format::Binary64 {
        return x.sin_cos();
    }
    let a = x.abs();
    let far = a > T::FRAC_PI_4;
    // the complement π/2 − a as ch + cl
    let t = T::FRAC_PI_2 - a;
    let ch = t + T::FRAC_PI_2_LO;
    let cl = (T::FRAC_PI_2_LO - (ch - t)) + T::c(PIO2_TAIL_32);
    let rh = if far { ch } else { a };
    let on = if far { T::ONE } else { T::ZERO };
    let off = T::ONE - on;
    let rl = cl * on;
    let z = rh * rh;
    let (sp, cp) = (estrin(&SIN_32, z), estrin(&COS_32, z));
    let hz = T::HALF * z;
    let sr = rh + (rh * z * sp + rl * (T::ONE - hz));
    let w = T::ONE - hz;
    let cr = w + (((T::ONE - w) - hz) + (z * z * cp - rh * rl));
    let sign = if x.is_sign_negative() {
        -T::ONE
    } else {
        T::ONE
    };
    ((cr * on + sr * off) * sign, sr * on + cr * off)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The tails complete P0 + P1 to π/2: P0 + P1 + tail against π/2 from the `f64` double
    /// word (π/2 − P0 in `f64` is exact for the `f32` P0).
    #[test]
    fn tails_complete_half_pi() {
        let p0 = f32::FRAC_PI_2 as f64;
        let p1 = <f32 as crate::Precision>::FRAC_PI_2_LO as f64;
        let rest = ((core::f64::consts::FRAC_PI_2 - p0) - p1) + 6.123_233_995_736_766e-17;
        assert_eq!(PIO2_TAIL_32 as f32 as f64, PIO2_TAIL_32);
        assert!((rest - PIO2_TAIL_32).abs() <= 1e-22);
    }

    /// The `f32` coefficients are `f32` values (so `T::c` reads them exactly).
    #[test]
    fn f32_coefficients_are_exact() {
        for c in SIN_32.iter().chain(COS_32.iter()) {
            assert_eq!(*c as f32 as f64, *c);
        }
    }

    /// Against libm on a grid (the host test measures ulps against MPFR): within 1 ulp of
    /// libm's (itself within 1 ulp) plus one ulp, sin² + cos² = 1, odd/even symmetry.
    #[test]
    fn matches_libm_on_a_grid() {
        for i in 0..=20_000 {
            let x = core::f64::consts::FRAC_PI_2 * (i as f64 / 20_000.0);
            let (s, c) = sin_cos_half_pi(x);
            let (ls, lc) = libm::sincos(x);
            assert!((s - ls).abs() <= 2.3e-16 * ls.abs(), "sin {x}: {s} {ls}");
            assert!(
                (c - lc).abs() <= 2.3e-16 * lc.abs().max(1e-300),
                "cos {x}: {c} {lc}"
            );
            assert_eq!(sin_cos_half_pi(-x), (-s, c));
            let xf = x as f32;
            let (s, c) = sin_cos_half_pi(xf);
            let (ls, lc) = libm::sincos(xf as f64);
            assert!(
                (s as f64 - ls).abs() <= 1.2e-7 * ls.abs(),
                "sinf {xf}: {s} {ls}"
            );
            assert!(
                (c as f64 - lc).abs() <= 1.2e-7 * lc.abs().max(1e-40),
                "cosf {xf}: {c} {lc}"
            );
        }
        let (s, c) = sin_cos_half_pi(f64::NAN);
        assert!(s.is_nan() && c.is_nan());
    }
}
