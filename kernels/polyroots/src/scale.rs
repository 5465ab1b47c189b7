//! Exact power-of-two scaling of coefficients and of the variable.
//!
//! A polynomial Σ cᵢ xⁱ is replaced by 2^(−E) Σ cᵢ 2^(i·s) yⁱ with x = 2^s y. Both exponents are
//! integers computed from the binary exponents of the coefficients only, so
//! - scaling every coefficient by 2^k shifts E by k and leaves the scaled polynomial, hence the
//!   computed roots, bit-identical;
//! - scaling x by 2^k (cᵢ → cᵢ 2^(−ik)) shifts s by k, so the roots scale by exactly 2^k.
//!
//! Barring over/underflow of the scaled coefficients both properties are exact.

use crate::eft::Dd;
use elastica_real::Real;

/// Binary exponent `e` with `|x| ∈ [2^(e−1), 2^e)`; `None` for zero.
#[inline]
pub(crate) fn expo<T: Real>(x: T) -> Option<i32> {
    if x == T::ZERO {
        None
    } else {
        Some(x.frexp().1)
    }
}

/// Scale `c` (highest degree first, degree `N − 1`) in place: `c[j] ← c[j]·2^(deg_j·s − E)`.
/// `s = ⌊(e_low − e_high)/deg⌋` balances the leading and constant coefficients (geometric mean
/// of the roots' magnitudes near 1); `E` makes the largest scaled coefficient lie in [½, 1).
/// Both `c[0]` and `c[N−1]` must be nonzero. Returns `s`.
#[inline]
pub(crate) fn balance<T: Real, const N: usize>(c: &mut [Dd<T>; N]) -> i32 {
    let deg = N as i32 - 1;
    let (first, last) = match (c.first(), c.last()) {
        (Some(f), Some(l)) => (f.hi, l.hi),
        _ => return 0,
    };
    let (eh, el) = match (expo(first), expo(last)) {
        (Some(a), Some(b)) => (a, b),
        _ => return 0,
    };
    if deg <= 0 {
        return 0;
    }
    let s = (el - eh).div_euclid(deg);
    let mut emax = i32::MIN;
    for (j, cj) in c.iter().enumerate() {
        let dj = deg - j as i32;
        if let Some(e) = expo(cj.hi) {
            emax = emax.max(e + dj * s);
        }
    }
    for (j, cj) in c.iter_mut().enumerate() {
        let dj = deg - j as i32;
        *cj = cj.scalbn(dj * s - emax);
    }
    s
}

/// Whether `c` must be balanced explicitly: some nonzero coefficient outside
/// [2^-B, 2^B] (B = 100 in f64, 10 in f32), where the solvers' products of up to eight
/// coefficient-sized factors could over- or underflow. Inside that range the solvers run on the
/// coefficients as given; every operation they perform is exactly covariant under power-of-two
/// scalings (homogeneous comparisons, √ of even powers, ∛ of powers of 8, atan2 of equally scaled
/// arguments), so the roots are bit-identical to those of the balanced polynomial, and the
/// invariance properties hold either way (checked in `host-tests/tests/polyroots.rs`).
#[inline]
pub(crate) fn needs_balance<T: Real, const N: usize>(c: &[Dd<T>; N]) -> bool {
    let (lo, hi) = (T::BALANCE_LO, T::BALANCE_HI);
    c.iter().any(|x| {
        let a = x.hi.abs();
        a != T::ZERO && (a < lo || a > hi)
    })
}

/// The coefficients the solvers take: `coef` balanced where [`needs_balance`] asks for it
/// ([`balance`], whose exponent s is returned; 0 otherwise), then negated where the leading
/// coefficient is negative (same roots, leading coefficient ≥ 0).
#[inline(always)]
pub(crate) fn normalized<T: Real, const N: usize>(coef: [Dd<T>; N]) -> ([Dd<T>; N], i32) {
    let mut cs = coef;
    let s = if needs_balance(&cs) {
        balance(&mut cs)
    } else {
        0
    };
    if cs.first().is_some_and(|c| c.hi < T::ZERO) {
        for x in cs.iter_mut() {
            *x = x.neg();
        }
    }
    (cs, s)
}
