//! Host-side precision harness: rug (MPFR) references computed by methods independent of the
//! kernels, deterministic point generators, and ulp statistics.
//!
//! Shared pieces: [`ulp`] (error of a kernel value in ulps of its own precision against a rug
//! reference), [`stats`] (max / P99 / mean over a point set), [`rng`] (a seeded generator, so every
//! point set is reproducible).

pub mod rng;
pub mod stats;
pub mod ulp;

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
