//! The one float trait of the elastica kernels.
//!
//! Every kernel in this workspace is written once, generic over [`Real`], and instantiated for
//! `f32` and `f64`. The trait is sealed and built on [`num_traits::float::FloatCore`], which has
//! no transcendental functions of its own: every math method here calls `libm` directly
//! (`libm::sin` for `f64`, `libm::expf` for `f32`, ...), except `f32`'s sin, cos, sin_cos and
//! tan, which are the pure-`f32` ones of [`trig_f32`] (libm's compute in `f64`, soft-float on a
//! Cortex-M4F). That keeps the code that runs on the
//! host tests identical to the code that runs on the chip, even when another crate in the build
//! (criterion) switches on `num-traits`' `std` feature.
//!
//! The trait also carries what generic numeric code otherwise gets wrong:
//! - constants without panic paths ([`Real::c`] rounds an `f64` literal; never `T::from(..).unwrap()`),
//! - per-precision iteration caps, series degrees and thresholds of each algorithm: the table
//!   [`Precision`] (a supertrait of [`Real`], one file per precision),
//! - error-free transformations ([`Real::two_prod`], [`Real::two_sum`]) for compensated arithmetic.
//!
//! ```
//! use elastica_real::Real;
//! fn hyp<T: Real>(x: T, y: T) -> T { (x * x + y * y).sqrt() }
//! assert_eq!(hyp(3.0f32, 4.0), 5.0);
//! assert_eq!(hyp(3.0f64, 4.0), 5.0);
//! ```
#![no_std]
#![forbid(unsafe_code)]

use core::fmt::{Debug, Display, LowerExp};
use num_traits::float::FloatCore;

pub mod dd;
mod precision;
pub mod trig_f32;
mod trig_half_pi;

pub use dd::Dd;
pub use precision::{Format, Precision};
pub use trig_half_pi::sin_cos_half_pi;

mod sealed {
    pub trait Sealed {}
    impl Sealed for f32 {}
    impl Sealed for f64 {}
}

/// A real floating-point type the kernels compute in: `f32` or `f64`.
///
/// Math methods are the trait's own and call `libm`; they shadow nothing of `FloatCore`
/// (which only has exact operations such as `abs`, `floor`, `max`).
pub trait Real:
    FloatCore
    + Precision
    + Debug
    + Display
    + LowerExp
    + Default
    + Send
    + Sync
    + sealed::Sealed
    + 'static
{
    /// Machine epsilon, 2^(1−p).
    const EPS: Self;
    /// Number of significand bits p (24 or 53).
    const MANTISSA_DIGITS: u32;
    /// 0
    const ZERO: Self;
    /// 1
    const ONE: Self;
    /// 2
    const TWO: Self;
    /// 3
    const THREE: Self;
    /// 1/2
    const HALF: Self;
    /// π, correctly rounded.
    const PI: Self;
    /// π/2, correctly rounded.
    const FRAC_PI_2: Self;
    /// π/4, correctly rounded.
    const FRAC_PI_4: Self;
    /// 2π, correctly rounded.
    const TAU: Self;
    /// ln 2, correctly rounded.
    const LN_2: Self;
    /// Smallest positive normal number.
    const MIN_POSITIVE: Self;
    /// Largest finite number.
    const MAX: Self;

    /// The `f64` literal `x` rounded to this precision (exact for `f64`).
    fn c(x: f64) -> Self;
    /// The `f32` value `x` in this precision (exact; for `f32` the identity, so that tables
    /// of `f32` constants need no run-time conversion on a single-precision FPU).
    fn from_f32(x: f32) -> Self;
    /// This value widened to `f64` (exact).
    fn to_f64(self) -> f64;
    /// This value as `i32`, truncated toward zero and saturating (NaN gives 0).
    fn to_i32_sat(self) -> i32;
    /// `i32` to this precision (rounded).
    fn from_i32(i: i32) -> Self;

    /// √x (libm).
    fn sqrt(self) -> Self;
    /// ∛x (libm).
    fn cbrt(self) -> Self;
    /// sin x (libm for `f64`; pure `f32` in [`trig_f32`] for `f32`).
    fn sin(self) -> Self;
    /// cos x (as [`Real::sin`]).
    fn cos(self) -> Self;
    /// (sin x, cos x) (libm `sincos` for `f64`; [`trig_f32::sincosf`] for `f32`).
    fn sin_cos(self) -> (Self, Self);
    /// tan x (libm for `f64`; sin/cos of [`trig_f32`] for `f32`, ≤ 2 ulp).
    fn tan(self) -> Self;
    /// asin x (libm).
    fn asin(self) -> Self;
    /// acos x (libm).
    fn acos(self) -> Self;
    /// atan x (libm).
    fn atan(self) -> Self;
    /// atan2(self, x) (libm).
    fn atan2(self, x: Self) -> Self;
    /// eˣ (libm).
    fn exp(self) -> Self;
    /// eˣ − 1 (libm).
    fn exp_m1(self) -> Self;
    /// ln x (libm).
    fn ln(self) -> Self;
    /// ln(1 + x) (libm).
    fn ln_1p(self) -> Self;
    /// sinh x (libm).
    fn sinh(self) -> Self;
    /// cosh x (libm).
    fn cosh(self) -> Self;
    /// tanh x (libm).
    fn tanh(self) -> Self;
    /// asinh x (libm).
    fn asinh(self) -> Self;
    /// atanh x (libm).
    fn atanh(self) -> Self;
    /// √(x² + y²) without overflow (libm).
    fn hypot(self, y: Self) -> Self;
    /// x·y + z with one rounding (libm `fma`; software on targets without FMA).
    fn mul_add(self, y: Self, z: Self) -> Self;
    /// |x| with the sign of y (libm).
    fn copysign(self, y: Self) -> Self;
    /// x · 2ⁿ (libm `scalbn`), exact unless it over/underflows.
    fn scalbn(self, n: i32) -> Self;
    /// (mantissa in [0.5, 1), exponent) with x = mantissa · 2^exponent (libm `frexp`).
    fn frexp(self) -> (Self, i32);
    /// Round to nearest integer, ties to even (libm `rint`).
    fn rint(self) -> Self;

    /// Error-free product: `(p, e)` with `p = fl(a·b)` and `a·b = p + e` exactly
    /// (Dekker/Veltkamp splitting; no FMA needed; exact barring over/underflow). For operands
    /// beyond [`Precision::SPLIT_LIMIT`] (where the split would overflow) `e` is 0: the product is
    /// then only correctly rounded, never NaN.
    // Inlined at every call on hosts (about five calls per Π(n; φ|m), whose out-of-line calls
    // cost several per cent there); left to the inliner on bare-metal targets, where the f64
    // split is soft-float and inlining it everywhere grows a rod's f64 .text by about 14 %.
    #[cfg_attr(not(target_os = "none"), inline(always))]
    #[cfg_attr(target_os = "none", inline)]
    fn two_prod(self, b: Self) -> (Self, Self) {
        let p = self * b;
        if !(self.abs() < Self::SPLIT_LIMIT && b.abs() < Self::SPLIT_LIMIT) {
            return (p, Self::ZERO);
        }
        let (ah, al) = self.split();
        let (bh, bl) = b.split();
        let e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
        (p, e)
    }
    /// Error-free product as [`Real::two_prod`] for operands inside the split's range (`|a|,
    /// |b| <` [`Precision::SPLIT_LIMIT`], so no split overflows): Dekker's product without the range
    /// check, for values that an algorithm keeps in a known window.
    #[inline(always)]
    fn two_prod_in(self, b: Self) -> (Self, Self) {
        let p = self * b;
        let (ah, al) = self.split();
        let (bh, bl) = b.split();
        (p, ((ah * bh - p) + ah * bl + al * bh) + al * bl)
    }
    /// Error-free sum (Knuth): `(s, e)` with `s = fl(a+b)` and `a + b = s + e` exactly.
    #[inline]
    fn two_sum(self, b: Self) -> (Self, Self) {
        let s = self + b;
        let bb = s - self;
        let e = (self - (s - bb)) + (b - bb);
        (s, e)
    }
    /// Veltkamp split: `(hi, lo)` with `hi + lo = x` exactly and each half fitting in ⌈p/2⌉ bits.
    fn split(self) -> (Self, Self);
}

/// sin, cos, sin_cos, tan of `f64`: always libm's.
mod trig_f64 {
    pub(crate) use libm::{cos, sin, sincos, tan};
}

macro_rules! impl_real {
    ($t:ty, $m:ident, $eps:expr, $digits:expr, $split:expr,
     $trig:ident, $sqrt:ident, $cbrt:ident, $sin:ident, $cos:ident, $sincos:ident, $tan:ident,
     $asin:ident, $acos:ident, $atan:ident, $atan2:ident, $exp:ident, $expm1:ident,
     $ln:ident, $ln1p:ident, $sinh:ident, $cosh:ident, $tanh:ident, $asinh:ident,
     $atanh:ident, $hypot:ident, $fma:ident, $copysign:ident, $scalbn:ident, $frexp:ident,
     $rint:ident) => {
        impl Real for $t {
            const EPS: Self = $eps;
            const MANTISSA_DIGITS: u32 = $digits;
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const TWO: Self = 2.0;
            const THREE: Self = 3.0;
            const HALF: Self = 0.5;
            const PI: Self = core::$m::consts::PI;
            const FRAC_PI_2: Self = core::$m::consts::FRAC_PI_2;
            const FRAC_PI_4: Self = core::$m::consts::FRAC_PI_4;
            const TAU: Self = core::$m::consts::TAU;
            const LN_2: Self = core::$m::consts::LN_2;
            const MIN_POSITIVE: Self = <$t>::MIN_POSITIVE;
            const MAX: Self = <$t>::MAX;

            #[inline(always)]
            fn c(x: f64) -> Self {
                x as $t
            }
            #[inline(always)]
            fn from_f32(x: f32) -> Self {
                x as $t
            }
            #[inline(always)]
            fn to_f64(self) -> f64 {
                self as f64
            }
            #[inline(always)]
            fn to_i32_sat(self) -> i32 {
                self as i32
            }
            #[inline(always)]
            fn from_i32(i: i32) -> Self {
                i as $t
            }
            #[inline(always)]
            fn sqrt(self) -> Self {
                libm::$sqrt(self)
            }
            #[inline(always)]
            fn cbrt(self) -> Self {
                libm::$cbrt(self)
            }
            #[inline(always)]
            fn sin(self) -> Self {
                $trig::$sin(self)
            }
            #[inline(always)]
            fn cos(self) -> Self {
                $trig::$cos(self)
            }
            #[inline(always)]
            fn sin_cos(self) -> (Self, Self) {
                $trig::$sincos(self)
            }
            #[inline(always)]
            fn tan(self) -> Self {
                $trig::$tan(self)
            }
            #[inline(always)]
            fn asin(self) -> Self {
                libm::$asin(self)
            }
            #[inline(always)]
            fn acos(self) -> Self {
                libm::$acos(self)
            }
            #[inline(always)]
            fn atan(self) -> Self {
                libm::$atan(self)
            }
            #[inline(always)]
            fn atan2(self, x: Self) -> Self {
                libm::$atan2(self, x)
            }
            #[inline(always)]
            fn exp(self) -> Self {
                libm::$exp(self)
            }
            #[inline(always)]
            fn exp_m1(self) -> Self {
                libm::$expm1(self)
            }
            #[inline(always)]
            fn ln(self) -> Self {
                libm::$ln(self)
            }
            #[inline(always)]
            fn ln_1p(self) -> Self {
                libm::$ln1p(self)
            }
            #[inline(always)]
            fn sinh(self) -> Self {
                libm::$sinh(self)
            }
            #[inline(always)]
            fn cosh(self) -> Self {
                libm::$cosh(self)
            }
            #[inline(always)]
            fn tanh(self) -> Self {
                libm::$tanh(self)
            }
            #[inline(always)]
            fn asinh(self) -> Self {
                libm::$asinh(self)
            }
            #[inline(always)]
            fn atanh(self) -> Self {
                libm::$atanh(self)
            }
            #[inline(always)]
            fn hypot(self, y: Self) -> Self {
                libm::$hypot(self, y)
            }
            #[inline(always)]
            fn mul_add(self, y: Self, z: Self) -> Self {
                libm::$fma(self, y, z)
            }
            #[inline(always)]
            fn copysign(self, y: Self) -> Self {
                libm::$copysign(self, y)
            }
            #[inline(always)]
            fn scalbn(self, n: i32) -> Self {
                libm::$scalbn(self, n)
            }
            #[inline(always)]
            fn frexp(self) -> (Self, i32) {
                libm::$frexp(self)
            }
            #[inline(always)]
            fn rint(self) -> Self {
                libm::$rint(self)
            }
            #[inline(always)]
            fn split(self) -> (Self, Self) {
                let c = $split * self;
                let hi = c - (c - self);
                (hi, self - hi)
            }
        }
    };
}

impl_real!(
    f32,
    f32,
    f32::EPSILON,
    24,
    4097.0f32,
    trig_f32,
    sqrtf,
    cbrtf,
    sinf,
    cosf,
    sincosf,
    tanf,
    asinf,
    acosf,
    atanf,
    atan2f,
    expf,
    expm1f,
    logf,
    log1pf,
    sinhf,
    coshf,
    tanhf,
    asinhf,
    atanhf,
    hypotf,
    fmaf,
    copysignf,
    scalbnf,
    frexpf,
    rintf
);
impl_real!(
    f64,
    f64,
    f64::EPSILON,
    53,
    134217729.0f64,
    trig_f64,
    sqrt,
    cbrt,
    sin,
    cos,
    sincos,
    tan,
    asin,
    acos,
    atan,
    atan2,
    exp,
    expm1,
    log,
    log1p,
    sinh,
    cosh,
    tanh,
    asinh,
    atanh,
    hypot,
    fma,
    copysign,
    scalbn,
    frexp,
    rint
);

#[cfg(test)]
mod tests {
    use super::*;

    fn check_two_prod<T: Real>(a: T, b: T) {
        let (p, e) = a.two_prod(b);
        // (p + e) must equal a·b more exactly than p alone: check via fma.
        assert_eq!(e, a.mul_add(b, -p));
    }

    #[test]
    fn two_prod_matches_fma() {
        check_two_prod(0.1f64, 0.7f64);
        check_two_prod(1.0f64 / 3.0, 3.0f64.sqrt());
        check_two_prod(0.1f32, 0.7f32);
        check_two_prod(1.0f32 / 3.0, 3.0f32.sqrt());
    }

    #[test]
    fn two_prod_never_nan() {
        // Beyond the split limit the error term is 0 instead of inf − inf (fuzz finding:
        // jacobi_am(−8.99e307, 0.33) was NaN through the reduction's two_prod).
        let (p, e) = (-8.988465543512189e307f64).two_prod(0.58);
        assert!(p.is_finite() && e == 0.0);
        let (p, e) = 3e36f32.two_prod(0.5);
        assert!(p.is_finite() && e == 0.0);
        assert_eq!(f64::SPLIT_LIMIT, 2f64.powi(996));
        assert_eq!(f32::SPLIT_LIMIT, 2f32.powi(115));
    }

    #[test]
    fn two_sum_is_exact() {
        let (s, e) = 1.0f64.two_sum(1e-20);
        assert_eq!(s, 1.0);
        assert_eq!(e, 1e-20);
    }

    /// The table's constants agree with their definitions (precision/*.rs).
    fn check_table<T: Real>() {
        let p = T::MANTISSA_DIGITS as i32;
        let two = |e: i32| T::ONE.scalbn(e);
        assert_eq!(T::RINT_SHIFT, T::c(1.5) * two(p - 1));
        assert_eq!(T::BISECT_ITERS, 4 * T::MANTISSA_DIGITS + 64);
        assert_eq!(
            T::FRAC_PI_2_LO,
            T::c(
                (core::f64::consts::FRAC_PI_2 - T::FRAC_PI_2.to_f64()) + 6.123_233_995_736_766e-17
            )
        );
        assert_eq!(
            T::PI_LO,
            T::c((core::f64::consts::PI - T::PI.to_f64()) + 1.224_646_799_147_353_2e-16)
        );
        // k·LN_2_HI exact for every binary exponent k of a finite value of the format
        let kmax = T::MAX.frexp().1 + p;
        for k in -kmax..=kmax {
            assert_eq!(T::from_i32(k).two_prod(T::LN_2_HI).1, T::ZERO, "k = {k}");
        }
        let ln2 = T::LN_2_HI.to_f64() + T::LN_2_LO.to_f64();
        // the pair is ln 2 to the rounding of its low part
        let lo_ulp = T::LN_2_LO.to_f64().abs() * T::EPS.to_f64();
        assert!((ln2 - core::f64::consts::LN_2).abs() <= lo_ulp + f64::EPSILON);
        // the split limit: its Veltkamp split is finite and exact
        let (h, l) = T::SPLIT_LIMIT.split();
        assert!(h.is_finite() && l.is_finite() && h + l == T::SPLIT_LIMIT);
        assert_eq!(T::CARLSON_LO_SAFE * T::CARLSON_HI_SAFE, T::ONE);
        assert_eq!(T::BALANCE_LO * T::BALANCE_HI, T::ONE);
        // 2^(-p/2) rounded to a power of two
        assert_eq!(T::AGM_TAIL, two(-(p / 2)));
    }

    #[test]
    fn table() {
        check_table::<f32>();
        check_table::<f64>();
        assert_eq!(<f32 as Precision>::FORMAT, Format::Binary32);
        assert_eq!(<f64 as Precision>::FORMAT, Format::Binary64);
    }

    #[test]
    fn constants() {
        assert_eq!(<f32 as Real>::c(0.1), 0.1f32);
        assert_eq!(<f64 as Real>::PI, core::f64::consts::PI);
        assert_eq!(<f32 as Real>::EPS, f32::EPSILON);
    }
}
