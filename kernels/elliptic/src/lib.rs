//! Elliptic integrals and Jacobi elliptic functions for `f32` and `f64`, `no_std`, no panics.
//!
//! Conventions: the parameter m (never the modulus k = √m); the characteristic n with
//! Π(n;φ|m) = ∫₀^φ dθ / ((1 − n sin²θ) √(1 − m sin²θ)). Functions that lose digits near m = 1
//! or n = 1 have `_mc` / `_c` variants that take the complementary parameters m_c = 1 − m and
//! n_c = 1 − n directly.
//!
//! Every public function validates its input and returns [`Error`] for NaN, infinities where
//! they are not meaningful, and points outside its real domain; a valid input never gives NaN.
//! Every real input with a real value is answered: m > 1 in the incomplete integrals (the
//! reciprocal-modulus domain m sin²φ ≤ 1), and the poles (n = 1 of Π, two zero arguments of
//! R_F, z = 0 of R_D, p = 0 of R_J, y = 0 of R_C) as ±∞ values, the C library's convention
//! (log(0) = −∞).
//! The [`raw`] module has the same kernels without validation, for callers that have already
//! checked their arguments (the rod kernels).
#![no_std]
#![forbid(unsafe_code)]

mod error;
pub use error::{Error, Result};

mod agm;
mod carlson_common;
mod carlson_legendre;
mod carlson_series;
mod compensated;
mod complete_entry;
mod complete_tables;
mod legendre_reduce;
mod legendre_rfrj;
pub use agm::agm;

mod carlson_rc;
mod carlson_rd;
mod carlson_rf;
mod carlson_rj;
pub use carlson_rc::carlson_rc;
pub use carlson_rd::carlson_rd;
pub use carlson_rf::carlson_rf;
pub use carlson_rj::carlson_rj;

mod ellip_e;
mod ellip_k;
mod ellip_pi;
pub use ellip_e::{ellip_e, ellip_e_mc};
pub use ellip_k::{ellip_k, ellip_k_mc};
pub use ellip_pi::{ellip_pi, ellip_pi_c};

mod ellip_einc;
mod ellip_f;
mod ellip_piinc;
pub use ellip_einc::{ellip_einc, ellip_einc_mc};
pub use ellip_f::{ellip_f, ellip_f_mc};
pub use ellip_piinc::{ellip_piinc, ellip_piinc_c};

mod jacobi;
pub use jacobi::{jacobi_am, jacobi_epsilon, jacobi_sncndn, jacobi_sncndn_mc, JacobiParam, SnCnDn};

/// The kernels without argument validation. Preconditions are stated per function; outside
/// them the result is unspecified (but never a panic).
pub mod raw {
    pub use crate::carlson_rc::rc as carlson_rc;
    pub use crate::carlson_rd::rd as carlson_rd;
    pub use crate::carlson_rf::rf as carlson_rf;
    pub use crate::carlson_rj::rj as carlson_rj;
    pub use crate::jacobi::sncndn_mc as jacobi_sncndn_mc;
}

#[cfg(test)]
mod tests;
