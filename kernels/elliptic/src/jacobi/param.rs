//! Everything the Jacobi kernel needs that depends on the parameter only: the quarter period
//! K (double word, for the argument reduction), the nome of the series that is used, the
//! theta-constant ratios, and the complete E(m) for the Jacobi epsilon.
//!
//! Two series cover m ∈ [0, 1) (DLMF 20.2, 22.2.4–22.2.6 with 20.7.30 for the imaginary
//! transformation), both with a nome ≤ e^(−π) ≈ 0.0432:
//! - m ≤ 1/2 (`Kind::Trig`): the nome q = q(m) and the trigonometric theta series at
//!   v = πu/(2K);
//! - m > 1/2 (`Kind::Hyp`): Jacobi's imaginary transformation; the nome p = q(m_c) of the
//!   complementary parameter and hyperbolic series at x = πu/(2K′), K′ = K(m_c). Here
//!   π/(2K′) = agm(1, √m) = 1 − δ with δ ≈ m_c/4, so x = u − uδ is formed exactly in double
//!   word: the argument is never scaled by an inexact constant near m = 1, which is what keeps
//!   cn and dn (≈ sech u there) accurate to a few ulps at u ≈ K/2 ≈ 20.
//!
//! m = 1 (`Kind::One`) is tanh / sech.

use crate::{Error, Result};
use elastica_real::Dd;
use elastica_real::Real;

/// Which series evaluates the reduced argument.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Kind {
    /// m ≤ 1/2: trigonometric theta series, nome q(m).
    Trig,
    /// 1/2 < m < 1: hyperbolic series (imaginary transformation), nome q(m_c).
    Hyp,
    /// m = 1: sn = tanh, cn = dn = sech; no period.
    One,
}

/// Precomputed parameter-dependent constants of sn, cn, dn, am and the Jacobi epsilon at one
/// parameter m = 1 − m_c.
///
/// Build it once with [`JacobiParam::new`] (from m_c) or [`JacobiParam::from_m`] and call
/// [`JacobiParam::sncndn`] for many arguments: this is the fast path for fixed m (the rod
/// kernel has one m per rod). One evaluation costs one `sin_cos` and one division (m ≤ 1/2)
/// or one `exp`/`expm1` and three divisions (m > 1/2), plus 30–80 flops depending on the
/// per-m term count fixed here (see the speed table in the module docs).
///
/// Construction: one AGM in double word (≤ `T::AGM_ITERS + 2` steps) for K, one AGM in the
/// complementary deficits for m > 1/2 (≤ `T::AGM_ITERS + 2` steps), the nome by its
/// λ-series (A&S 17.3.21, four terms). No other loops.
///
/// ```
/// use elastica_elliptic::JacobiParam;
/// let p = JacobiParam::new(0.25f64).unwrap(); // m = 0.75
/// let j = p.sncndn(0.5);
/// assert!((j.sn * j.sn + j.cn * j.cn - 1.0).abs() < 4e-16);
/// assert!((j.dn * j.dn + 0.75 * j.sn * j.sn - 1.0).abs() < 4e-16);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JacobiParam<T> {
    pub(crate) kind: Kind,
    /// m (rounded when built from m_c < 1/2; only used where its rounding is harmless).
    pub(crate) m: T,
    /// m_c (rounded when built from m < 1/2; K is built from the exact double word).
    pub(crate) mc: T,
    /// k′ = √m_c.
    pub(crate) kp: T,
    /// Quarter period K(m), double word.
    pub(crate) k: Dd<T>,
    /// 1 / K (rounded).
    pub(crate) inv_k: T,
    /// Trig: π/(2K) = agm(1, √m_c) as a double word. Hyp: A = agm(1, √m) = 1 − δ in `hi`
    /// (`lo` unused).
    pub(crate) scale: Dd<T>,
    /// Hyp: δ = 1 − agm(1, √m), to full relative precision.
    pub(crate) delta: T,
    /// 1 / scale.
    pub(crate) inv_scale: T,
    /// Trig: the nome q = q(m) and its powers 2, 4, 6, 9, 12. Hyp: with p = q(m_c),
    /// [p (for y = p/w), p, p², p⁴, p⁶, p⁹] as coefficients of the terms t1, u2, t2, u3, t3.
    /// Terms that cannot reach ε² are stored as 0.
    pub(crate) q: [T; 6],
    /// Theta-constant ratios minus one, for sn, cn, dn (see `eval.rs`).
    pub(crate) cf: T,
    pub(crate) cg: T,
    pub(crate) ch: T,
    /// Veltkamp halves of the constants multiplied error-free on the fast path:
    /// [scale.hi (Trig), K.hi, δ (Hyp)], each as (high half, low half).
    pub(crate) split: [T; 6],
    /// How many series terms the fast path evaluates (`fast.rs`): Trig, the nome powers
    /// q, q², q⁴, q⁶, q⁹, q¹² kept (1 ..= 6); Hyp, the powers of y = p/w (1 ..= 3).
    pub(crate) nterms: u8,
    /// Complete E(m).
    pub(crate) ell_e: T,
    /// Trig: E/K. Hyp: 1 − E′/K′ (E′ = E(m_c), K′ = K(m_c)). Coefficient of u in ε(u).
    pub(crate) e_coef: T,
    /// `e_coef` − m_c without cancellation: the coefficient of u in ε(u) − m_c u.
    pub(crate) e_coef_mc: T,
    /// E − m_c K without cancellation (= m B(m), DLMF 19.2.6): the quasi-period of ε − m_c u.
    pub(crate) ell_b: T,
}

impl<T: Real> JacobiParam<T> {
    /// The constants for parameter m = 1 − `mc`, `mc` ∈ [0, 1] given directly (so that
    /// m = 1 − 10⁻¹⁶ is represented exactly).
    ///
    /// Errors: [`Error::NotFinite`] for NaN or ±∞, [`Error::Domain`] for `mc` outside [0, 1]
    /// (m > 1 or m < 0: the constants here are those of m ∈ [0, 1]; the one-shot
    /// [`crate::jacobi_sncndn`], [`crate::jacobi_am`] and [`crate::jacobi_epsilon`] map other
    /// m onto this range, DLMF 22.17).
    pub fn new(mc: T) -> Result<Self> {
        if !mc.is_finite() {
            return Err(Error::NotFinite);
        }
        if !(T::ZERO..=T::ONE).contains(&mc) {
            return Err(Error::Domain);
        }
        Ok(Self::build(T::ONE - mc, Dd::new(mc)))
    }

    /// The constants for parameter `m` ∈ [0, 1] (m_c = 1 − m is formed exactly as a double
    /// word, so small m loses nothing in K).
    ///
    /// Errors as in [`JacobiParam::new`].
    pub fn from_m(m: T) -> Result<Self> {
        if !m.is_finite() {
            return Err(Error::NotFinite);
        }
        if !(T::ZERO..=T::ONE).contains(&m) {
            return Err(Error::Domain);
        }
        let (h, l) = T::ONE.two_sum(-m);
        Ok(Self::build(m, Dd { hi: h, lo: l }))
    }

    /// The parameter m.
    pub fn m(&self) -> T {
        self.m
    }
    /// The complementary parameter m_c = 1 − m.
    pub fn mc(&self) -> T {
        self.mc
    }
    /// The quarter period K(m) (+∞ at m = 1).
    pub fn quarter_period(&self) -> T {
        self.k.hi
    }
    /// The complete elliptic integral E(m) (1 at m = 1), as used by the Jacobi epsilon.
    pub fn ellip_e(&self) -> T {
        self.ell_e
    }

    /// Unvalidated constructor: `m + mc = 1` (mc as a double word), `0 ≤ m ≤ 1`.
    pub(crate) fn build(m: T, mc: Dd<T>) -> Self {
        Self::build_with::<false>(m, mc)
    }

    /// As [`JacobiParam::build`] for sn, cn, dn only (the one-shot functions): for m > 1/2
    /// π/(2K′) from the nome (1/θ3(p)², DLMF 20.9.2) instead of the AGM of the complementary
    /// parameter; the Jacobi epsilon's constants (E, E/K and their m_c forms) are left unset.
    /// sn, cn, dn agree with [`JacobiParam::sncndn`] of the full constants to within a few ulps
    /// (unit test `errors_and_raw`).
    pub(crate) fn build_sncndn(m: T, mc: Dd<T>) -> Self {
        Self::build_with::<true>(m, mc)
    }

    fn build_with<const LEAN: bool>(m: T, mc: Dd<T>) -> Self {
        let mc_r = mc.hi + mc.lo;
        let kp = mc_r.max(T::ZERO).sqrt();
        let mut par = JacobiParam {
            kind: Kind::One,
            m,
            mc: mc_r,
            kp,
            k: Dd::new(T::infinity()),
            inv_k: T::ZERO,
            scale: Dd::new(T::ONE),
            delta: T::ZERO,
            inv_scale: T::ONE,
            q: [T::ZERO; 6],
            cf: T::ZERO,
            cg: T::ZERO,
            ch: T::ZERO,
            split: [T::ZERO; 6],
            nterms: 3,
            ell_e: T::ONE,
            e_coef: T::ZERO,
            e_coef_mc: T::ZERO,
            ell_b: T::ONE,
        };
        if mc_r <= T::ZERO {
            return par;
        }
        let cap = T::AGM_ITERS + 2;
        let thr = T::AGM_TAIL;
        // K = π / (2 agm(1, √m_c)) in double word (DLMF 19.8.5), and Σ 2^(n−1) c_n² with
        // c_0² = m for E/K = 1 − Σ (DLMF 19.8.6). Once a − b ≤ 2^(−p/2)·a the AGM is finished
        // by its series agm(a, b) = A (1 − x²/4 − 5x⁴/64 − …), A = (a + b)/2,
        // x = (a − b)/(a + b) (`agm_tail`): 5x⁴/64 < 2^(−2p−2) there, and x²/4 < 2^(−p−1) only
        // needs working precision. That saves the last one or two double-word steps (each one
        // a square root, a division and ≈ 50 flops).
        let mut a = Dd::new(T::ONE);
        let mut b = mc.sqrt_in();
        let mut tail = T::ZERO;
        let mut pw = T::ONE;
        let mut first = true;
        for _ in 0..cap {
            // a − b; the first difference 1 − √m_c = m / (1 + √m_c) without cancellation.
            let d = if first {
                m / (T::ONE + b.hi)
            } else {
                (a.hi - b.hi) + (a.lo - b.lo)
            };
            let step0 = first;
            first = false;
            let c = d * T::HALF;
            // Σ over n ≥ 1 (the n = 0 term m/2 is added below, so that E/K − m_c =
            // m/2 − tail is formed without cancellation).
            tail = tail + pw * c * c;
            pw = pw + pw;
            let an = a.add(b).scale(T::HALF);
            if d <= thr * a.hi {
                let x = c / an.hi;
                a = an.add(Dd::new(-(an.hi * (x * x) * T::c(0.25))));
                break;
            }
            // b₁ = √(1·b₀): no product in the first step.
            let bn = if step0 { b } else { a.mul_in(b) }.sqrt_in();
            a = an;
            b = bn;
        }
        par.k = Dd::<T>::frac_pi_2().div(a);
        par.inv_k = T::ONE / par.k.hi;
        let s2;
        let lam_num;
        if m <= T::HALF {
            par.kind = Kind::Trig;
            par.scale = a;
            par.inv_scale = T::ONE / a.hi;
            par.e_coef = T::ONE - (m * T::HALF + tail);
            par.e_coef_mc = m * T::HALF - tail;
            par.ell_e = par.k.hi * par.e_coef;
            par.ell_b = par.k.hi * par.e_coef_mc;
            s2 = kp;
            lam_num = m;
        } else {
            par.kind = Kind::Hyp;
            let sm = m.sqrt();
            if !LEAN {
                // A = agm(1, √m) through the deficits da = 1 − a, db = 1 − b (both exact to
                // relative precision), and 1 − E′/K′ = Σ 2^(n−1) c_n′², c_0′² = m_c.
                let mut da = T::ZERO;
                let mut db = mc_r / (T::ONE + sm);
                let mut tail_c = T::ZERO;
                let mut pw = T::ONE;
                for _ in 0..cap {
                    let d = db - da;
                    let c = d * T::HALF;
                    tail_c = tail_c + pw * c * c;
                    pw = pw + pw;
                    let dan = (da + db) * T::HALF;
                    if d <= thr * (T::ONE - da) {
                        // The series tail as above: 1 − A(1 − x²/4) = δ_A + (1 − δ_A) x²/4.
                        let x = c / (T::ONE - dan);
                        da = dan + (T::ONE - dan) * (x * x) * T::c(0.25);
                        break;
                    }
                    let g = ((T::ONE - da) * (T::ONE - db)).sqrt();
                    let dbn = (da + db - da * db) / (T::ONE + g);
                    da = dan;
                    db = dbn;
                }
                let aa = T::ONE - da;
                par.delta = da;
                par.scale = Dd::new(aa);
                par.inv_scale = T::ONE / aa;
                par.e_coef = mc_r * T::HALF + tail_c;
                par.e_coef_mc = tail_c - mc_r * T::HALF;
                // Legendre's relation (DLMF 19.7.1): E = π/(2K′) + K (1 − E′/K′).
                par.ell_e = aa + par.k.hi * par.e_coef;
                par.ell_b = aa + par.k.hi * par.e_coef_mc;
            }
            s2 = sm;
            lam_num = mc_r;
        }
        // Nome by the λ-series (A&S 17.3.21), λ = (1 − √k′)/(2(1 + √k′)) written without
        // cancellation; here k′² is m_c (Trig) or m (Hyp) and λ ≤ 0.0433.
        let s4 = s2.sqrt();
        let op = T::ONE + s4;
        let lam = lam_num / ((T::TWO * (T::ONE + s2)) * (op * op));
        let l4 = (lam * lam) * (lam * lam);
        let q = lam * (T::ONE + l4 * (T::TWO + l4 * (T::c(15.0) + T::c(150.0) * l4)));
        let q2 = q * q;
        let q4 = q2 * q2;
        let q6 = q4 * q2;
        let q9 = q4 * q4 * q;
        let q12 = q6 * q6;
        // Drop every term whose largest contribution (relative to 1) is below ε²: it cannot
        // change a result, and keeping it would make the evaluation run through subnormal
        // numbers (slow on most FPUs) for small nomes. With what is kept, every product formed
        // during evaluation stays ≥ ε³·(argument-dependent factor), i.e. normal.
        let e2 = T::EPS * T::EPS;
        let keep = |v: T, bound: T| if bound >= e2 { v } else { T::ZERO };
        if par.kind == Kind::Trig {
            // Terms q^k times trigonometric polynomials bounded by 7.
            par.q = [
                keep(q, q),
                keep(q2, q2),
                keep(q4, q4),
                keep(q6, q6),
                keep(q9, q9),
                keep(q12, q12),
            ];
            // Term count of the evaluation (as for Hyp below: drop below ε/32 of a result).
            let tiny_term = |bound: T| T::c(9.0) * bound < T::EPS * T::c(1.0 / 32.0);
            par.nterms =
                [q2, q4, q6, q9, q12]
                    .iter()
                    .fold(1u8, |n, &v| if tiny_term(v) { n } else { n + 1 });
        } else {
            // y = p/w ∈ [p, √p] on the reduced range; the term maxima are
            // t1 = p y ≤ p^1.5, t2 = p⁴y² ≤ p⁵, t3 = p⁹y³ ≤ p^10.5,
            // u1 = y ≤ √p, u2 = p²y² ≤ p³, u3 = p⁶y³ ≤ p^7.5.
            let sp = q.sqrt();
            par.q = [
                keep(q, sp),
                keep(q, q * sp),
                keep(q2, q2 * q),
                keep(q4, q4 * q),
                keep(q6, q6 * q * sp),
                keep(q9, q9 * q * sp),
            ];
            // Term count of the evaluation: a power of y is dropped when its largest
            // contribution, times the largest w-polynomial factor (≤ 7) and 1/(1 − 0.2) for the
            // quotient, stays below ε/32, i.e. changes no result by more than 1/32 ulp.
            let tiny_term = |bound: T| T::c(9.0) * bound < T::EPS * T::c(1.0 / 32.0);
            par.nterms = if !tiny_term(q6 * q * sp) || !tiny_term(q9 * q * sp) {
                3
            } else if !tiny_term(q2 * q) || !tiny_term(q4 * q) {
                2
            } else {
                1
            };
        }
        // θ3(0) − 1, θ4(0) − 1, θ2(0)/(2 q^¼) − 1 (DLMF 20.2.1–4 at z = 0).
        let t3 = T::TWO * (q + q4 + q9);
        let t4 = T::TWO * (q4 - q - q9);
        let t2 = q2 + q6 + q12;
        if LEAN && par.kind == Kind::Hyp {
            // π/(2K′) = agm(1, √m) = 1/θ3(p)² (DLMF 20.9.2 at the nome p = q(m_c)), so
            // δ = 1 − 1/θ3² = t3 (2 + t3)/(1 + t3)² to relative precision without the second
            // AGM (a few ulps of δ ≤ 0.16 instead of one: ≤ 0.5 ulp more in x = r(1 − δ)).
            let th3 = T::ONE + t3;
            let da = t3 * (T::TWO + t3) / (th3 * th3);
            par.delta = da;
            par.scale = Dd::new(T::ONE - da);
            par.inv_scale = th3 * th3;
        }
        if par.kind == Kind::Trig {
            // sn = θ3/θ2 · θ1(v)/θ4(v), cn = θ4/θ2 · θ2(v)/θ4(v), dn = θ4/θ3 · θ3(v)/θ4(v)
            // (DLMF 22.2.4–6); constant ratios minus one.
            par.cf = (t3 - t2) / (T::ONE + t2);
            par.cg = (t4 - t2) / (T::ONE + t2);
            par.ch = (t4 - t3) / (T::ONE + t3);
        } else {
            // Imaginary transformation: sn = θ3/θ4 · S/C, cn = θ2/θ4 · T4/C, dn = θ2/θ3 · T3/C
            // with the theta constants of nome p (see `eval.rs`).
            par.cf = (t3 - t4) / (T::ONE + t4);
            par.cg = (t2 - t4) / (T::ONE + t4);
            par.ch = (t2 - t3) / (T::ONE + t3);
        }
        // The constant ratios are relative corrections: below ε² they are exactly negligible.
        let tiny = |v: T| if v.abs() < e2 { T::ZERO } else { v };
        par.cf = tiny(par.cf);
        par.cg = tiny(par.cg);
        par.ch = tiny(par.ch);
        let (s0, s1) = par.scale.hi.split();
        let (s2, s3) = par.k.hi.split();
        let (s4, s5) = par.delta.split();
        par.split = [s0, s1, s2, s3, s4, s5];
        par
    }
}

/// The reduced argument |u| − jK as a double word (rh, rl), given j (an integer) and the
/// error-free product jK_hi = ph + pl: (|u| − ph) − (pl + j K_lo) by 2Sum. Beyond j ≈ 2^p the
/// quotient is no longer exact, so the result is clamped to ±K/2 (1 + 1/1024) (NaN included):
/// the series then stay in range, with a bounded but inaccurate result, as documented.
#[inline(always)]
pub(super) fn minus_periods<T: Real>(au: T, j: T, ph: T, pl: T, k: Dd<T>) -> (T, T) {
    let r1 = au - ph;
    let t = pl + j * k.lo;
    let (rh, rl) = r1.two_sum(-t);
    let half = k.hi * T::HALF;
    let lim = half + half * T::c(1.0 / 1024.0);
    if rh.abs() > lim || rh.is_nan() {
        (half.copysign(rh), T::ZERO)
    } else {
        (rh, rl)
    }
}
