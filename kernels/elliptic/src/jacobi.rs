//! Jacobi elliptic functions sn, cn, dn, the amplitude am and the Jacobi epsilon
//! ε(u|m) = ∫₀ᵘ dn²(t|m) dt, for every real u and every real m (the `_mc` forms and
//! [`JacobiParam`] take m ∈ [0, 1], m_c = 1 − m given directly).
//!
//! # Method
//! - Argument reduction by the quarter period: u = jK + r, |r| ≤ K/2, with K = K_hi + K_lo in
//!   double word (K = π/(2 agm(1, √m_c)), DLMF 19.8.5, by an AGM in double word), then the
//!   quarter-period shifts of DLMF Table 22.4.3 (sn(u + K) = cd u, cn(u + K) = −k′ sd u,
//!   dn(u + K) = k′ nd u) and the real period 4K. The reduction is accurate to about
//!   2^(−2p)·jK, i.e. flat in u up to far beyond 10³ periods.
//! - On |r| ≤ K/2, theta-function quotients (DLMF 22.2.4–6, 20.2.1–4) whose nome never exceeds
//!   e^(−π) ≈ 0.0432, so four terms reach full precision:
//!   for m ≤ 1/2 the nome q(m) with sin, cos of v = πr/(2K);
//!   for m > 1/2 Jacobi's imaginary transformation (DLMF 22.6.iv) with the nome q(m_c) and
//!   exponentials of x = πr/(2K′) = r·agm(1, √m), where agm(1, √m) = 1 − δ and x = r − rδ
//!   is formed exactly. Near m = 1 this is tanh / sech of the (almost) unscaled argument with
//!   O(√q(m_c)) corrections, so there is no loss at scipy's failure point
//!   `ellipj(50, 0.99999999997**2)` and no sensitivity to the size of K.
//! - m = 1 exactly: sn = tanh u, cn = dn = sech u, am = gd u, ε = tanh u.
//! - The low word of the reduced argument is applied by a first-order correction with the
//!   derivatives sn′ = cn dn, cn′ = −sn dn, dn′ = −m sn cn.
//! - m > 1 and m < 0 (`jacobi/ext.rs`): the reciprocal-modulus transformation (DLMF
//!   22.17.2–4, μ = 1/m, argument √m·u) and the imaginary-modulus one (DLMF 22.17.5–7,
//!   μ = −m/(1 − m), argument √(1 − m)·u) onto μ ∈ (0, 1), in the m convention; μ_c and the
//!   scaled argument in double word, so both sides of the seams m = 1 and m = 0 keep their
//!   distance to them and the error stays flat in u.
//!
//! Loops: the two AGMs of the parameter precompute only (≤ `T::AGM_ITERS + 2` steps each,
//! worst case at the smallest m_c); evaluation itself is loop-free.
//!
//! # Domain and errors
//! u and m finite (±∞ and NaN give [`Error::NotFinite`]); every real m for [`jacobi_sncndn`],
//! [`jacobi_am`], [`jacobi_epsilon`]; m_c ∈ [0, 1] for [`jacobi_sncndn_mc`] and
//! [`JacobiParam`] (outside: [`Error::Domain`]). For |u| beyond about 2^p·K the period count
//! itself is not representable; results stay finite and bounded but lose accuracy (ε, which
//! grows like u, may then overflow to ±∞ for m < 0).
//!
//! # Accuracy
//! Measured against MPFR references at ≥ 320 bits (Landen / descending AGM in MPFR,
//! cross-checked by theta series), see `host-tests/tests/jacobi.rs`:
//! `cargo test -p host-tests --release --test jacobi`. The measured max / P99 / mean per
//! point set are the `sn`, `cn`, `dn`, `am` and `jacobi_epsilon` rows of `docs/accuracy.md`.
//!
//! # Speed
//! [`JacobiParam::sncndn`] (fixed m, parameter work done once) is the branch-light path of
//! `jacobi/fast.rs`: for m ≤ 1/2 no quarter-period reduction at all (the theta quotients hold
//! on the whole line; `sin_cos` reduces v = πu/(2K), formed in double word), one
//! division; for m > 1/2 the reduction above, one `exp`/`expm1`, one shared divisor for both
//! quarter cases, plus y = p/w. Both series are truncated at a per-m term count fixed in
//! [`JacobiParam`] (terms below ε/32 of a result dropped; f32 keeps fewer). The one-shot
//! functions add the parameter work: the AGM for K in double word (the reduction needs K to
//! about 2p bits for the near-zero and 10³-period sets) finished by its series tail, the nome
//! (two square roots) and, for m > 1/2, π/(2K′) = 1/θ3(p)² from it (the public
//! [`JacobiParam`] takes π/(2K′) and the ε constants from a second AGM). The double-word AGM
//! (a square root and a division per step) is most of the one-shot cost. Figures:
//! `JACOBI_PARAM_MIN=1 cargo bench -p benches --bench jacobi_param` (as multiples of one
//! `sin_cos` on the same u), the `sn,cn,dn` rows of `docs/report.md` and the Cortex-M4F counts
//! of `docs/firmware.md` (`bash scripts/firmware.sh counts`).
use crate::{Error, Result};
use elastica_real::{Dd, Real};

mod eval;
mod ext;
mod fast;
mod param;

pub use param::JacobiParam;

/// sn, cn, dn together.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SnCnDn<T> {
    /// sn u
    pub sn: T,
    /// cn u
    pub cn: T,
    /// dn u
    pub dn: T,
}

impl<T: Real> JacobiParam<T> {
    /// sn, cn, dn at `u` for this parameter: the fast path for many arguments at one m.
    ///
    /// Precondition: `u` finite (not checked; a non-finite `u` gives a non-finite result, never
    /// a panic). Accuracy as [`jacobi_sncndn`].
    ///
    /// ```
    /// use elastica_elliptic::JacobiParam;
    /// let p = JacobiParam::new(0.0f64).unwrap(); // m = 1
    /// let j = p.sncndn(1.0);
    /// assert!((j.sn - 1.0f64.tanh()).abs() < 2e-16);
    /// assert!((j.cn - 1.0 / 1.0f64.cosh()).abs() < 2e-16);
    /// ```
    #[inline]
    pub fn sncndn(&self, u: T) -> SnCnDn<T> {
        fast::sncndn(self, u)
    }
    /// am(u | m) for this parameter (precondition: `u` finite).
    #[inline]
    pub fn am(&self, u: T) -> T {
        eval::eval::<T, true, false, false>(self, u).am
    }
    /// The Jacobi epsilon ε(u | m) = E(am u | m) for this parameter (precondition: `u` finite).
    #[inline]
    pub fn epsilon(&self, u: T) -> T {
        eval::eval::<T, false, true, false>(self, u).eps
    }
}

/// sn, cn, dn of (u, m): one call returning all three.
///
/// Formula: sn u = sin φ, cn u = cos φ, dn u = √(1 − m sin²φ) with φ = am(u|m), the inverse of
/// u = F(φ|m) (DLMF 22.2, 22.16.1); evaluated by theta quotients after reduction by the
/// quarter period K (module docs). Periods: sn, cn have real period 4K, dn 2K.
///
/// Domain: u and m finite, any real m; m > 1 and m < 0 by DLMF 22.17.2–7 (module docs):
/// for m > 1, sn(u|m) = sn(√m u | 1/m)/√m, cn(u|m) = dn(√m u | 1/m), dn(u|m) = cn(√m u | 1/m);
/// for m < 0 with μ = −m/(1 − m), sn(u|m) = sd(√(1−m) u | μ)/√(1−m), cn = cd, dn = nd.
/// Errors: [`Error::NotFinite`] for NaN or ±∞ in either argument. For m close to 1 from
/// below use [`jacobi_sncndn_mc`] with m_c = 1 − m given exactly.
///
/// Accuracy (ulps of the precision; absolute errors in units of ε·max(1, |f|) near zeros)
/// against MPFR at ≥ 320 bits (`cargo test --release -p host-tests --test jacobi`, which asserts
/// the budgets): the `sn`, `cn`, `dn` rows of `docs/accuracy.md`, per point set (uniform,
/// 1 − m from 1e−1 to 1e−16, tiny m, tiny u, u to 10³ periods, near zeros, m = 1 + 1e−1 …
/// 1 + 1e−16, m = −1e−1 … −1e−16, m ∈ (1, 21], m ∈ [−20, 0), m outside [0, 1] with u to 10³
/// periods). Relative errors over points with |f| ≥ 2⁻⁴⁰ (f64) / 2⁻¹⁸ (f32); the near-zero set
/// is inside that range too, down to |cn| ≈ 1e−12. sn, cn, dn for m ∈ [0, 1] are those of the
/// fast path [`JacobiParam::sncndn`].
///
/// ```
/// use elastica_elliptic::jacobi_sncndn;
/// let j = jacobi_sncndn(0.3f64, 0.0).unwrap();
/// assert!((j.sn - 0.3f64.sin()).abs() < 1e-16 && (j.cn - 0.3f64.cos()).abs() < 1e-16);
/// // m > 1 and m < 0: sn(0.5 | 2) = 0.444984963…, sn(1.5 | −2) = 0.852485104…
/// assert!((jacobi_sncndn(0.5f64, 2.0).unwrap().sn - 0.444_984_963_168_363_7).abs() < 1e-15);
/// assert!((jacobi_sncndn(1.5f64, -2.0).unwrap().sn - 0.852_485_104_635_653_1).abs() < 1e-15);
/// assert_eq!(jacobi_sncndn(1.0f64, f64::NAN), Err(elastica_elliptic::Error::NotFinite));
/// ```
pub fn jacobi_sncndn<T: Real>(u: T, m: T) -> Result<SnCnDn<T>> {
    if !u.is_finite() || !m.is_finite() {
        return Err(Error::NotFinite);
    }
    if !(T::ZERO..=T::ONE).contains(&m) {
        return Ok(ext::sncndn(&ext::map(u, m), m));
    }
    let (h, l) = T::ONE.two_sum(-m);
    Ok(JacobiParam::build_sncndn(m, Dd { hi: h, lo: l }).sncndn(u))
}

/// sn, cn, dn of (u, m_c) with the complementary parameter m_c = 1 − m given directly, so
/// that m = 1 − 10⁻¹⁶ (m_c = 10⁻¹⁶) is exact.
///
/// Domain: u finite, m_c ∈ [0, 1]; errors as [`jacobi_sncndn`]. Accuracy as
/// [`jacobi_sncndn`].
///
/// ```
/// use elastica_elliptic::jacobi_sncndn_mc;
/// // scipy's ellipj(50, 0.99999999997**2) returns cn = −3.9e10 here.
/// let mc = 1.0 - 0.99999999997f64 * 0.99999999997;
/// let j = jacobi_sncndn_mc(50.0f64, mc).unwrap();
/// assert!(j.cn.abs() <= 1.0 && j.sn.abs() <= 1.0 && j.dn > 0.0);
/// assert!((j.sn * j.sn + j.cn * j.cn - 1.0).abs() < 1e-15);
/// ```
pub fn jacobi_sncndn_mc<T: Real>(u: T, mc: T) -> Result<SnCnDn<T>> {
    if !u.is_finite() || !mc.is_finite() {
        return Err(Error::NotFinite);
    }
    if !(T::ZERO..=T::ONE).contains(&mc) {
        return Err(Error::Domain);
    }
    Ok(JacobiParam::build_sncndn(T::ONE - mc, Dd::new(mc)).sncndn(u))
}

/// Unvalidated sn, cn, dn of (u, m_c) (the hot path of the rod kernel).
///
/// Preconditions: u finite, m_c ∈ [0, 1] (m_c is clamped into [0, 1]; a NaN or infinite
/// argument gives an unspecified result, never a panic). For many u at one m_c prefer
/// [`JacobiParam::sncndn`], which does the parameter work once. Method and accuracy as
/// [`jacobi_sncndn_mc`] (`elastica_elliptic::raw::jacobi_sncndn_mc`, the same kernel without
/// the argument checks).
///
/// ```
/// use elastica_elliptic::raw::jacobi_sncndn_mc;
/// let j = jacobi_sncndn_mc(0.4f64, 0.7);
/// assert_eq!(j, elastica_elliptic::jacobi_sncndn_mc(0.4f64, 0.7).unwrap());
/// ```
#[inline]
pub fn sncndn_mc<T: Real>(u: T, mc: T) -> SnCnDn<T> {
    let mc = mc.max(T::ZERO).min(T::ONE);
    JacobiParam::build_sncndn(T::ONE - mc, Dd::new(mc)).sncndn(u)
}

/// The amplitude am(u | m) = φ with F(φ|m) = u (DLMF 22.16.1), continuous and increasing in
/// u with am(u + 2K) = am(u) + π.
///
/// Computed as j·π/2 + atan2(κ sn r, cn r) after the quarter-period reduction u = jK + r
/// (κ = 1 for even j, k′ for odd j; DLMF 22.16.2), so there is no asin and no loss near
/// m = 1, where am → gd u. For m > 1, am = atan2(sn, cn) is bounded by asin(1/√m) (cn > 0
/// there); for m < 0 it is continuous and increasing, am(u + 2K(m)) = am(u) + π
/// (`jacobi/ext.rs`). Domain and errors as [`jacobi_sncndn`].
///
/// Accuracy: the `am` rows of `docs/accuracy.md` (host-tests `jacobi`, the point sets of
/// [`jacobi_sncndn`]).
///
/// ```
/// use elastica_elliptic::jacobi_am;
/// assert!((jacobi_am(0.5f64, 0.0).unwrap() - 0.5).abs() < 1e-16);
/// let gd = (1.0f64.sinh()).atan();
/// assert!((jacobi_am(1.0f64, 1.0).unwrap() - gd).abs() < 3e-16);
/// ```
pub fn jacobi_am<T: Real>(u: T, m: T) -> Result<T> {
    if !u.is_finite() || !m.is_finite() {
        return Err(Error::NotFinite);
    }
    if !(T::ZERO..=T::ONE).contains(&m) {
        return Ok(ext::am(&ext::map(u, m), m));
    }
    Ok(JacobiParam::from_m(m)?.am(u))
}

/// The Jacobi epsilon ε(u | m) = E(am u | m) = ∫₀ᵘ dn²(t | m) dt (DLMF 22.16.14), without
/// forming am.
///
/// Quasi-periodic: ε(u + 2K) = ε(u) + 2E(m); after u = jK + r, ε = jE + ε(r) for even j and
/// jE + ε(r) − m sn r cd r for odd j (addition formula DLMF 22.16.27). On |r| ≤ K/2:
/// m ≤ 1/2: ε(r) = r E/K + Z(r) with the theta series of Jacobi's Z (DLMF 22.16.32);
/// m > 1/2: ε(r) = r(1 − E′/K′) + dn sc + iZ(ir | m_c) (Jacobi's imaginary transformation,
/// DLMF 22.16.31), so the large cancelling terms of r − (m/3) sn³ R_D near m = 1 never appear.
/// m = 1: tanh u. m ∉ [0, 1] with |m| u² ≤ ε: u(1 − m u²/3). m > 1: ε(u|m) = ∫₀ᵘ cn²(√m t | 1/m) dt = √m (ε(v|μ) − μ_c v) with
/// v = √m u, the difference formed from the AGM sums without cancellation, and to first order in
/// μ = 1/m, (v/2 + sin 2v/4)/√m, where μ's nome is below ε² (for m > 1 the
/// integral, not E(am u | m), which stops growing with u once am turns back); m < 0: DLMF
/// 19.7.5 in Jacobi's variables for −1 ≤ m < 0, E(am u | m) by [`crate::ellip_einc`] below
/// (`jacobi/ext.rs`). Domain and errors as [`jacobi_sncndn`].
///
/// Accuracy: the `jacobi_epsilon` rows of `docs/accuracy.md` (host-tests `jacobi`, the point
/// sets of [`jacobi_sncndn`]).
///
/// ```
/// use elastica_elliptic::jacobi_epsilon;
/// // m = 0: ε(u) = u.
/// assert!((jacobi_epsilon(2.0f64, 0.0).unwrap() - 2.0).abs() < 1e-15);
/// // m = 1: ε(u) = tanh u.
/// assert!((jacobi_epsilon(0.7f64, 1.0).unwrap() - 0.7f64.tanh()).abs() < 4e-16);
/// ```
pub fn jacobi_epsilon<T: Real>(u: T, m: T) -> Result<T> {
    if !u.is_finite() || !m.is_finite() {
        return Err(Error::NotFinite);
    }
    if !(T::ZERO..=T::ONE).contains(&m) {
        // |m| u² ≤ ε: ε(u|m) = u − m u³/3 + O(m(1 + m)u⁵) (DLMF 22.16.27 with dn² = 1 − m sn²),
        // the next term below ε² relative. The transformations would form √m (ε(v|μ) − μ_c v)
        // ≈ u from a difference of order μ v = u/√m, which underflows for m ≫ 1 (f32 lost half
        // of ε(1.27e-27 | 4.85e24) to a subnormal).
        let t = (m * u) * u;
        if t.abs() <= T::EPS {
            return Ok(u * (T::ONE - t / T::THREE));
        }
        return Ok(ext::epsilon(&ext::map(u, m), m));
    }
    Ok(JacobiParam::from_m(m)?.epsilon(u))
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests;
