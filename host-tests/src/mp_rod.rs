#![allow(clippy::indexing_slicing)]
//! MPFR reference rods (issue 4), independent of the kernel's formulas.
//!
//! Everything here is computed in rug at [`crate::PREC`] bits (root finding at [`roots::WP`]):
//! - [`roots`]: the roots u1 ≤ u2 ≤ u3 of p3 (paper eq. 2.26–2.28) from the exact coefficients by
//!   bracketed Newton at 1024 bits, with exact discriminant tests for double and triple roots; the
//!   lower bound a_Min(λ, tP) (eq. 3.8) as a real root of the quartic Δ(a) (App. D, eq. D1–D2).
//! - [`jacobi`]: sn, cn, dn by the descending Gauss/AGM transformation (Bulirsch), K(m) by the AGM.
//! - [`quad`]: Gauss–Legendre panels graded toward the known complex singularities of the
//!   integrands (poles of sn², zeros of u).
//! - [`closed`]: the trajectory r(s) = (ρ cos φ, ρ sin φ, z) of eq. 2.32–2.37, with φ(s) and z(s)
//!   obtained by quadrature of the rates φ̇ = (tP − (a − u)λ/2)/u and ż = (a − u)/2 (eq. 2.25) along
//!   s, with u(s) = u3 − (u3 − u2) sn²(c_Ψ s | m); no Legendre/Carlson integrals are used.
//! - [`from_roots`]: rods given by their roots (as `Rod::from_roots`): the branches (λ, tP, a)
//!   from the quartic of eq. 2.28 read backwards, isolated in MPFR, then the quadrature of `closed`.
//! - [`ode`]: a Taylor-series integrator (order 100) of r'' = M × r', M = e_k × r + λ e_k
//!   (ERRATA B20), and the equilibrium residual of eq. 2.22 from 6th-order central differences.
//!
//! Singular sets are handled exactly: u3 = 0 (straight rod, r = (0, 0, a s/2)), m = 0 (helix or
//! circle, u ≡ u3), m = 1 (homoclinic, elementary sech/tanh form), u2 = 0 with m < 1 (axis
//! crossing: signed radius ρ = √u3 cn(c_Ψ s), φ = λ s/2, which is the paper's φ_cor staircase,
//! ERRATA B12, B15), and tP = aλ/2 with u1 = 0 (non-inflexional 2D elastica: φ = λ s/2, no
//! correction). Near them the generic path is used; its quadrature resolves the near-singular scale.

pub mod closed;
pub mod from_roots;
pub mod jacobi;
pub mod ode;
pub mod quad;
pub mod roots;

pub use closed::{RefPoint, RefRod, RodKind};
pub use from_roots::{roots_branches, RootsBranch};
pub use ode::{integrate, residual, OdeState};
pub use roots::{a_min, p3_roots, p3_roots_mp, random_params, P3Roots, RefError};

use rug::Float;

/// Internal precision of the reference rods: 64 bits above [`crate::PREC`], so that s_per, the
/// period reduction and the half-period integrals keep ~1e-100 even where 1/u reaches 1e30.
pub const RP: u32 = crate::PREC + 64;

/// Exact helices from the z-parametrisation (App. C) with z1 = z2: for each (p, q) with
/// q² − p² = 4, z3 = 1 + p²/2, so (λ − tP)² = p²(1 − z1)², (λ + tP)² = q²(1 + z1)² (C6, C7),
/// on z1 ∈ {−3/4, −1/2, 0, 1/4, 1/2, 7/8} and three sign pairs. Returns (λ, tP, a, u23, u1)
/// where u23 = u2 = u3 ≥ 0, all dyadic and exact in binary64 for dyadic p, q.
pub fn exact_helices(pq: &[(f64, f64)]) -> Vec<(f64, f64, f64, f64, f64)> {
    let mut out = Vec::new();
    for &(p, q) in pq {
        let z3: f64 = 1.0 + p * p / 2.0;
        for &z1 in &[-0.75, -0.5, 0.0, 0.25, 0.5, 0.875] {
            for &(s1, s2) in &[(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0)] {
                let lp: f64 = s1 * q * (1.0 + z1);
                let lm: f64 = s2 * p * (1.0 - z1);
                let l = (lp + lm) / 2.0;
                let t = (lp - lm) / 2.0;
                let a = 2.0 * (2.0 * z1 + z3) - l * l;
                let u23 = a - 2.0 * z1;
                let u1 = a - 2.0 * z3;
                if u23 >= 0.0 {
                    out.push((l, t, a, u23, u1));
                }
            }
        }
    }
    out
}

/// `x` exactly, at `prec` bits (f64 has 53 bits, so exact for prec ≥ 53).
pub fn fp(prec: u32, x: f64) -> Float {
    Float::with_val(prec, x)
}

/// `x` exactly at [`crate::PREC`].
pub fn f(x: f64) -> Float {
    Float::with_val(crate::PREC, x)
}

/// π at `prec` bits.
pub fn pi(prec: u32) -> Float {
    Float::with_val(prec, rug::float::Constant::Pi)
}
