//! Rods with large parameters: |λ|, |tP| from 10 to 1e4 (f64) and |λ| to 1e2, |tP| to 1e4
//! (f32, whose `param_limit` bounds λ², |tP|, |a| by 1.6e4), a = a_Min + [0.01, 5] ≤ 100. These are
//! the rods of world states whose moment is large against √(K0 |F|) (`WorldRod::from_state`):
//! tight, nearly helical rods with φ̇ of order 1 made of λ-sized terms. Positions and tangents
//! against the MPFR reference rods, at the budgets of `rod_position` and `rod_tangent`
//! (32 eps·max(1, |s|, √u3) and 32 eps·max(1, |s|)).
//!
//!   cargo test -p host-tests --release --test rod_large_params -- --nocapture
//!
//! |a| is kept to 100: u ∈ [a − 2, a + 2], so the window a − u that decides ż and φ̇ carries
//! the roots' absolute rounding ε|a|, and at |a| ≫ 1 with a − a_Min = O(1) the tangent's
//! condition number grows like |a| (measured with this file's generator and |a| up to 1e4:
//! 177 eps f64 at a = 7.5e7, 39 eps f32 at a = 1.6e4, against ≤ 26 eps for |a| ≤ 100).
mod rod_common;

use elastica::param_limit;
use elastica_real::Real;
use host_tests::mp_rod::a_min;
use host_tests::rng::Rng;
use rod_common::*;

/// λ, tP with magnitudes log-uniform in [10, 10^el] and [10, 10^et] and random signs,
/// a = a_Min + uniform [0.01, 5] ≤ 100, within the precision's parameter limit.
fn large_cases<T: Real>(seed: u64, n: usize, el: f64, et: f64) -> Vec<Case> {
    let lim = param_limit::<T>().to_f64();
    let mut rng = Rng::new(seed);
    let mut v = Vec::new();
    while v.len() < n {
        let sg = |r: &mut Rng| if r.uniform(0.0, 1.0) < 0.5 { -1.0 } else { 1.0 };
        let l = sg(&mut rng) * 10f64.powf(rng.uniform(1.0, el));
        let t = sg(&mut rng) * 10f64.powf(rng.uniform(1.0, et));
        let a = a_min(l, t).to_f64() + rng.uniform(0.01, 5.0);
        if l * l <= lim && t.abs() <= lim && a.abs() <= lim.min(100.0) {
            v.push(case("large", l, t, a));
        }
    }
    v
}

fn run<T: Real>(q: Quantity) {
    let mut rng = Rng::new(77);
    let (el, et, name) = if T::MANTISSA_DIGITS == 24 {
        (2.0, 4.0, "large λ (10 to 1e2), tP (10 to 1e4)")
    } else {
        (4.0, 4.0, "large λ, tP (10 to 1e4)")
    };
    let cases = large_cases::<T>(41, 48, el, et);
    let r = run_quantity::<T>(q, name, &cases, |rod| default_s(rod, &mut rng, 2));
    assert!(r.stats.n > 0, "no point measured");
    assert!(
        r.stats.max <= BUDGET && r.eval_errors.is_empty() && r.domain_mismatch.is_empty(),
        "{q:?} {name}: {} (worst {}) errors {:?} domain {:?}",
        r.stats,
        r.worst,
        r.eval_errors,
        r.domain_mismatch
    );
}

fn position<T: Real>() {
    run::<T>(Quantity::Position);
}

fn tangent<T: Real>() {
    run::<T>(Quantity::Tangent);
}

host_tests::both_precisions!(position, tangent);
