//! Host-side precision harness: rug (MPFR) references computed by methods independent of the
//! kernels, deterministic point generators, and ulp statistics.
//!
//! Shared pieces: [`ulp`] (error of a kernel value in ulps of its own precision against a rug
//! reference), [`stats`] (max / P99 / mean over a point set), [`rng`] (a seeded generator, so every
//! point set is reproducible).

pub mod rng;
pub mod stats;
pub mod ulp;
pub mod vec3;

/// Working precision (bits) of every rug reference in this crate.
pub const PREC: u32 = 320;

pub mod mp_elliptic;
pub mod mp_extreme;
pub mod mp_frame;
pub mod mp_jacobi;
pub mod mp_kirchhoff;
pub mod mp_poly;
pub mod mp_rod;
pub mod points_elliptic;

use elastica_real::Real;

/// "f32" or "f64": the name of precision `T` in printed statistics.
pub fn prec_name<T: Real>() -> &'static str {
    if T::MANTISSA_DIGITS == 24 {
        "f32"
    } else {
        "f64"
    }
}

/// `x` rounded to `T`, as `f64` (exact): the input value a kernel in precision `T` sees.
pub fn rt<T: Real>(x: f64) -> f64 {
    T::c(x).to_f64()
}

/// The f32 and f64 tests of generic test bodies `fn name<T: Real>()`:
/// `both_precisions!(a, #[ignore = "why"] b)` writes `mod f32 { #[test] fn a() { super::a::<f32>() } … }`
/// and the same `mod f64`, so that each body is written once and `cargo test f64::a` runs one.
#[macro_export]
macro_rules! both_precisions {
    ($($(#[$m:meta])* $name:ident),* $(,)?) => {
        mod f32 { $( #[test] $(#[$m])* fn $name() { super::$name::<f32>(); } )* }
        mod f64 { $( #[test] $(#[$m])* fn $name() { super::$name::<f64>(); } )* }
    };
}
