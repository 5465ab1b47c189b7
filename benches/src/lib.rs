//! Shared, deterministic point sets for the benches.
//!
//! Every set is drawn from a fixed-seed SplitMix64 stream, so two runs (and two libraries in
//! one benchmark group) see exactly the same inputs. Sets are built in `f64` and rounded to the
//! precision under test with [`cast`]; the rounding keeps every point inside its domain (the
//! bounds below stay clear of the domain edges by more than an f32 ulp).
//!
//! ```
//! let a = benches::elliptic::phi_m(8);
//! assert_eq!(a, benches::elliptic::phi_m(8));
//! let a32: Vec<[f32; 2]> = benches::cast(&a);
//! assert_eq!(a32.len(), 8);
//! ```

use elastica::{Pose, Stiffness, WorldRod};
use elastica_real::Real;

/// Number of points per benchmark set: large enough to defeat branch-predictor memorisation
/// of a single input, small enough to stay in L1.
pub const N_POINTS: usize = 256;

/// The seeded generator of every set (shared with host-tests).
pub use host_rng::Rng as SplitMix64;

/// Round a set of `f64` points to the precision `T` (via [`Real::c`]).
pub fn cast<T: Real, const K: usize>(pts: &[[f64; K]]) -> Vec<[T; K]> {
    pts.iter().map(|p| p.map(T::c)).collect()
}

/// Point sets of the elliptic and Jacobi benches (parameter m, never the modulus k).
/// The rows of one held-out file `host-tests/vectors/NAME.csv` (written by
/// `cargo run -p host-tests --release --bin gen_vectors -- heldout`): (set name, inputs), the
/// reference columns left out. Panics if the file is missing or malformed (bench setup only).
pub fn heldout_rows(name: &str) -> Vec<(String, Vec<f64>)> {
    let path = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../host-tests/vectors")
        .join(format!("{name}.csv"));
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let nin = header
        .iter()
        .filter(|c| !c.starts_with("ref") && **c != "set")
        .count();
    lines
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            let v = f[1..=nin]
                .iter()
                .map(|x| x.parse().expect("number"))
                .collect();
            (f[0].to_string(), v)
        })
        .collect()
}

/// The inputs of the set `set` (`uniform` or `hard`) of the held-out file `NAME_PREC.csv`
/// ([`heldout_rows`]), as arrays of K (missing inputs 0).
pub fn heldout_set<const K: usize>(name: &str, prec: &str, set: &str) -> Vec<[f64; K]> {
    heldout_rows(&format!("{name}_{prec}"))
        .into_iter()
        .filter(|(s, _)| s == set)
        .map(|(_, v)| core::array::from_fn(|i| v.get(i).copied().unwrap_or(0.0)))
        .collect()
}

/// One target of [`BVP_TARGETS`]: (K0, K3, L, F L²/K0, M L/K0).
pub type BvpTarget = (f64, f64, f64, [f64; 3], [f64; 3]);

/// The boundary-value benches' generated targets (benches/benches/bvp.rs, and the
/// `world_tip` / `bvp_clamped_warm` cases of `callgrind_calls`): (K0, K3, L, F L²/K0,
/// M L/K0), the base at the origin along z with d1 = x; the tip pose is the rod's own at σ = L.
pub const BVP_TARGETS: [BvpTarget; 8] = [
    (1.0, 0.8, 1.0, [0.5, -0.3, 2.0], [0.4, 1.1, -0.2]),
    (0.02, 0.015, 0.3, [-3.0, 1.0, -1.5], [0.2, -0.7, 0.9]),
    (2.0, 2.5, 0.7, [6.0, 2.0, 4.0], [-1.5, 0.3, 0.8]),
    (0.5, 0.4, 1.5, [-0.2, 0.1, -8.0], [0.1, 0.2, 1.2]),
    (1.0, 1.0, 1.0, [0.0, 4.0, -5.0], [2.5, 0.0, 0.3]),
    (5.0, 3.0, 2.0, [1.0, 1.0, 1.0], [-0.3, -0.3, 2.8]),
    (0.1, 0.12, 0.5, [9.0, -1.0, 2.0], [0.0, 1.0, 0.0]),
    (1.0, 0.6, 0.4, [-2.0, -2.0, 0.5], [1.0, -2.0, -1.0]),
];

/// The base pose of [`BVP_TARGETS`]: origin, tangent z, d1 = x.
pub fn bvp_base<T: Real>() -> Pose<T> {
    Pose {
        position: [T::ZERO; 3],
        tangent: [T::ZERO, T::ZERO, T::ONE],
        d1: [T::ONE, T::ZERO, T::ZERO],
    }
}

/// A base state of [`BVP_TARGETS`] in physical units: stiffness, length, base force and moment.
pub type BvpBaseState<T> = (Stiffness<T>, T, [T; 3], [T; 3]);

/// [`BVP_TARGETS`] in physical units (F = f K0/L², M = m K0/L, formed in f64): each base state
/// and its rod's tip pose at σ = L (targets whose closed form fails are skipped).
pub fn bvp_cases<T: Real>() -> Vec<(BvpBaseState<T>, Pose<T>)> {
    let base = bvp_base::<T>();
    BVP_TARGETS
        .iter()
        .filter_map(|&(k0, k3, l, f, m)| {
            let k = Stiffness {
                k0: T::c(k0),
                k3: T::c(k3),
            };
            let f = f.map(|x| T::c(x * k0 / (l * l)));
            let m = m.map(|x| T::c(x * k0 / l));
            let rod =
                WorldRod::from_state(k, base.position, base.tangent, Some(base.d1), f, m).ok()?;
            let st = rod.state(T::c(l)).ok()?;
            let tip = Pose {
                position: st.position,
                tangent: st.frame[2],
                d1: st.frame[0],
            };
            Some(((k, T::c(l), f, m), tip))
        })
        .collect()
}

pub mod elliptic {
    use super::SplitMix64;
    use core::f64::consts::FRAC_PI_2;

    fn make<const K: usize>(
        n: usize,
        seed: u64,
        f: impl Fn(&mut SplitMix64) -> [f64; K],
    ) -> Vec<[f64; K]> {
        let mut rng = SplitMix64::new(seed);
        (0..n).map(|_| f(&mut rng)).collect()
    }

    /// m uniform in [0, 0.999): complete K(m), E(m).
    pub fn m(n: usize) -> Vec<[f64; 1]> {
        make(n, 0x6b, |r| [r.uniform(0.0, 0.999)])
    }

    /// (n, m): n uniform in [−2, 0.95), m uniform in [0, 0.999): complete Π(n|m), circular and
    /// hyperbolic cases, no principal values.
    pub fn n_m(n: usize) -> Vec<[f64; 2]> {
        make(n, 0x70, |r| [r.uniform(-2.0, 0.95), r.uniform(0.0, 0.999)])
    }

    /// (φ, m): φ uniform in [0, π/2), m uniform in [0, 0.999): F(φ|m), E(φ|m).
    pub fn phi_m(n: usize) -> Vec<[f64; 2]> {
        make(n, 0x66, |r| {
            [r.uniform(0.0, FRAC_PI_2), r.uniform(0.0, 0.999)]
        })
    }

    /// (n, φ, m) for Π(n; φ|m): as [`n_m`] and [`phi_m`] (so n sin²φ < 1).
    pub fn n_phi_m(n: usize) -> Vec<[f64; 3]> {
        make(n, 0x50, |r| {
            [
                r.uniform(-2.0, 0.95),
                r.uniform(0.0, FRAC_PI_2),
                r.uniform(0.0, 0.999),
            ]
        })
    }

    /// (x, y, z) log-uniform in [1e-3, 1e3): R_F, R_D.
    pub fn xyz(n: usize) -> Vec<[f64; 3]> {
        make(n, 0x78, |r| {
            [
                r.log_uniform(1e-3, 1e3),
                r.log_uniform(1e-3, 1e3),
                r.log_uniform(1e-3, 1e3),
            ]
        })
    }

    /// (x, y, z, p) log-uniform in [1e-3, 1e3): R_J (p > 0, no principal values).
    pub fn xyzp(n: usize) -> Vec<[f64; 4]> {
        make(n, 0x4a, |r| {
            [
                r.log_uniform(1e-3, 1e3),
                r.log_uniform(1e-3, 1e3),
                r.log_uniform(1e-3, 1e3),
                r.log_uniform(1e-3, 1e3),
            ]
        })
    }

    /// (x, y) log-uniform in [1e-3, 1e3): R_C (y > 0, no principal values).
    pub fn xy(n: usize) -> Vec<[f64; 2]> {
        make(n, 0x43, |r| {
            [r.log_uniform(1e-3, 1e3), r.log_uniform(1e-3, 1e3)]
        })
    }

    /// (u, m): u uniform in [−20, 20) (a few real periods), m uniform in [0, 0.999): sn cn dn;
    /// the libm sin_cos baseline takes the same u.
    pub fn u_m(n: usize) -> Vec<[f64; 2]> {
        make(n, 0x4a6, |r| {
            [r.uniform(-20.0, 20.0), r.uniform(0.0, 0.999)]
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sets_are_deterministic_and_in_domain() {
        assert_eq!(elliptic::xyzp(N_POINTS), elliptic::xyzp(N_POINTS));
        for [phi, m] in cast::<f32, 2>(&elliptic::phi_m(N_POINTS)) {
            assert!((0.0..1.0).contains(&m) && (0.0..=core::f32::consts::FRAC_PI_2).contains(&phi));
        }
        for [n, phi, _] in elliptic::n_phi_m(N_POINTS) {
            assert!(n * phi.sin().powi(2) < 1.0);
        }
        for p in elliptic::xyz(N_POINTS) {
            assert!(p.iter().all(|&v| (1e-3..1e3).contains(&v)));
        }
    }

    /// Both libraries accept every point of every set (so no bench times an error path).
    /// A macro, not a generic fn: `ellip` bounds on `num_traits::Float`, which this crate does
    /// not depend on.
    macro_rules! all_accepted {
        ($t:ty) => {{
            type T = $t;
            let e = N_POINTS;
            for [m] in cast::<T, 1>(&elliptic::m(e)) {
                assert!(ellip::ellipk(m).is_ok() && ellip::ellipe(m).is_ok());
                assert!(
                    elastica_elliptic::ellip_k(m).is_ok() && elastica_elliptic::ellip_e(m).is_ok()
                );
            }
            for [n, m] in cast::<T, 2>(&elliptic::n_m(e)) {
                assert!(ellip::ellippi(n, m).is_ok() && elastica_elliptic::ellip_pi(n, m).is_ok());
            }
            for [p, m] in cast::<T, 2>(&elliptic::phi_m(e)) {
                assert!(ellip::ellipf(p, m).is_ok() && ellip::ellipeinc(p, m).is_ok());
                assert!(elastica_elliptic::ellip_f(p, m).is_ok());
                assert!(elastica_elliptic::ellip_einc(p, m).is_ok());
            }
            for [n, p, m] in cast::<T, 3>(&elliptic::n_phi_m(e)) {
                assert!(ellip::ellippiinc(p, n, m).is_ok());
                assert!(elastica_elliptic::ellip_piinc(n, p, m).is_ok());
            }
            for [x, y, z] in cast::<T, 3>(&elliptic::xyz(e)) {
                assert!(ellip::elliprf(x, y, z).is_ok() && ellip::elliprd(x, y, z).is_ok());
                assert!(elastica_elliptic::carlson_rf(x, y, z).is_ok());
                assert!(elastica_elliptic::carlson_rd(x, y, z).is_ok());
            }
            for [x, y, z, p] in cast::<T, 4>(&elliptic::xyzp(e)) {
                assert!(ellip::elliprj(x, y, z, p).is_ok());
                assert!(elastica_elliptic::carlson_rj(x, y, z, p).is_ok());
            }
            for [x, y] in cast::<T, 2>(&elliptic::xy(e)) {
                assert!(
                    ellip::elliprc(x, y).is_ok() && elastica_elliptic::carlson_rc(x, y).is_ok()
                );
            }
            for [u, m] in cast::<T, 2>(&elliptic::u_m(e)) {
                assert!(elastica_elliptic::jacobi_sncndn(u, m).is_ok());
            }
        }};
    }

    #[test]
    fn both_libraries_accept_every_point() {
        all_accepted!(f64);
        all_accepted!(f32);
    }
}

/// Point sets of the polynomial benches (and of the callgrind counts, same seeds).
pub mod polyroots {
    use super::{SplitMix64, N_POINTS};

    /// Coefficients (highest first) of lead·∏(x − r)·∏(x² − 2re x + re² + im²).
    pub fn coeffs(lead: f64, real: &[f64], pairs: &[(f64, f64)]) -> Vec<f64> {
        let mut c = vec![lead];
        let mut mul = |q: &[f64]| {
            let mut n = vec![0.0; c.len() + q.len() - 1];
            for (i, a) in c.iter().enumerate() {
                for (j, b) in q.iter().enumerate() {
                    n[i + j] += a * b;
                }
            }
            c = n;
        };
        for &r in real {
            mul(&[1.0, -r]);
        }
        for &(re, im) in pairs {
            mul(&[1.0, -2.0 * re, re * re + im * im]);
        }
        c
    }

    /// The `random` set of degree `deg` (N_POINTS polynomials): half from random roots with
    /// magnitudes 1e-3…1e3 (some complex pairs), half with coefficients uniform in [−1, 1].
    pub fn random_set(deg: usize, seed: u64) -> Vec<Vec<f64>> {
        let mut g = SplitMix64::new(seed);
        (0..N_POINTS)
            .map(|i| {
                if i % 2 == 0 {
                    let mut real = vec![];
                    let mut pairs = vec![];
                    let mut left = deg;
                    while left > 0 {
                        let s = if g.unit() < 0.5 { -1.0 } else { 1.0 };
                        let mag = g.log_uniform(1e-3, 1e3);
                        if left >= 2 && g.unit() < 0.3 {
                            pairs.push((s * mag, g.log_uniform(1e-3, 1e3)));
                            left -= 2;
                        } else {
                            real.push(s * mag);
                            left -= 1;
                        }
                    }
                    coeffs(g.log_uniform(1e-3, 1e3), &real, &pairs)
                } else {
                    (0..=deg).map(|_| g.uniform(-1.0, 1.0)).collect()
                }
            })
            .collect()
    }
}
