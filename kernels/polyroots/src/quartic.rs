//! Real (and complex) roots of a quartic.

use crate::eft::Dd;
use crate::quartic_core::quartic_core;
use crate::{Result, Roots};
use elastica_real::Real;

/// Real roots of `c4 x⁴ + c3 x³ + c2 x² + c1 x + c0`, ascending, multiple roots repeated.
///
/// Method (Orellana & De Michele, ACM TOMS Algorithm 1010, in outline; own implementation):
/// exact power-of-two balancing; factorization into two real quadratics from the LDLᵀ form of
/// the quartic with the largest root of the resolvent cubic, or a split at the dominant middle
/// coefficient for widely spread roots; Newton refinement of the factor coefficients to the
/// smallest componentwise backward error; cancellation-free quadratics with double-word
/// discriminants; Newton polish of each real root with compensated residuals; exact multiple
/// roots detected by the vanishing of the derivatives at the root of p^(m−1); a backward-error
/// acceptance test on every real root (|p(x)| ≤ 6 eps·Σ|cᵢ||x|ⁱ) and on the whole root set (the
/// rebuilt coefficients within 16 eps), and where it fails, the split
/// of a root isolated by the Newton polygon (coefficients spread beyond the resolvent's range;
/// close pairs of the cubic left get the exact real/complex decision),
/// the even part as a quadratic in x² (negligible odd terms), the two quadratics of a dominant
/// c2 (pairs far apart) and the Taylor shift to the centroid (wide clusters), whichever has the
/// smallest backward error. `c4 = 0` reduces to the cubic, `c0 = 0` to the root 0 and a cubic.
///
/// Domain: finite coefficients, not all zero; roots beyond `T::MAX` are omitted.
///
/// Accuracy: budget 4 ulp per root plus the conditioning bound for ill-conditioned roots
/// (crate docs), on random quartics, the hard cases after Algorithm 1010's Table 1 and the
/// elastica's Δ(a) (Appendix D); measured in the `quartic roots`, `public roots` and `elastica
/// roots` rows of `docs/accuracy.md`. A cluster below the precision's resolution may change its
/// number of real roots only where the returned roots are exact for a polynomial within 8u of
/// the input.
///
/// Errors: [`crate::Error::NotFinite`], [`crate::Error::AllZero`].
///
/// ```
/// use elastica_polyroots::quartic_roots;
/// // (x − 1)(x − 2)(x − 3)(x − 4)
/// let r = quartic_roots(1.0f64, -10.0, 35.0, -50.0, 24.0).unwrap();
/// assert_eq!(r.as_slice(), &[1.0, 2.0, 3.0, 4.0]);
/// // quadruple root at 1000
/// let r = quartic_roots(1.0f64, -4000.0, 6e6, -4e9, 1e12).unwrap();
/// assert_eq!(r.as_slice(), &[1000.0; 4]);
/// ```
pub fn quartic_roots<T: Real>(c4: T, c3: T, c2: T, c1: T, c0: T) -> Result<Roots<T, 4>> {
    let q = quartic_core([c4, c3, c2, c1, c0].map(Dd::new))?;
    Ok(Roots::from_parts(q.real, q.nr))
}

/// Real roots and complex-conjugate pairs of a quartic.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QuarticRoots<T> {
    /// Real roots, ascending.
    pub real: Roots<T, 4>,
    pairs: [(T, T); 2],
    npairs: usize,
}

impl<T: Copy> QuarticRoots<T> {
    /// The complex pairs `re ± i·im` as `(re, im)` with `im > 0` (`im = 0` only for a cubic's,
    /// `c4 = 0`, near-double pair that its deflated quadratic rounds onto the real axis).
    pub fn complex_pairs(&self) -> &[(T, T)] {
        self.pairs.get(..self.npairs).unwrap_or(&[])
    }
}

/// Like [`quartic_roots`], also returning the complex-conjugate pairs (from the quadratic
/// factors, so they cost nothing extra). For `c4 = 0` the cubic's pair comes from deflation by
/// its real root.
///
/// Domain and errors as [`quartic_roots`]. Accuracy: the real roots as [`quartic_roots`]; a
/// pair is as well conditioned as its quadratic factor (the test `quartic_complex_pairs` of
/// `host-tests/tests/polyroots.rs` checks the pairs of the hard cases against their exact
/// values; close pairs lose accuracy as multiple roots do).
///
/// ```
/// use elastica_polyroots::quartic_roots_complex;
/// // (x² + 1)(x − 2)(x − 3)
/// let r = quartic_roots_complex(1.0f64, -5.0, 7.0, -5.0, 6.0).unwrap();
/// assert_eq!(r.real.as_slice(), &[2.0, 3.0]);
/// let (re, im) = r.complex_pairs()[0];
/// assert!(re.abs() < 1e-15 && (im - 1.0).abs() < 1e-15);
/// ```
pub fn quartic_roots_complex<T: Real>(
    c4: T,
    c3: T,
    c2: T,
    c1: T,
    c0: T,
) -> Result<QuarticRoots<T>> {
    let q = quartic_core([c4, c3, c2, c1, c0].map(Dd::new))?;
    Ok(QuarticRoots {
        real: Roots::from_parts(q.real, q.nr),
        pairs: q.cplx,
        npairs: q.nc,
    })
}
