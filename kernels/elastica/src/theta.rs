//! The rod as quotients of Jacobi theta functions at its fixed nome.
//!
//! # The representation
//!
//! With w = c_Ψ s and the root-difference parameter m = (u3 − u2)/(u3 − u1), the complex
//! coordinate ξ = x + iy of a rod satisfies ξ'' − iλξ' − ½(a − u)ξ = 0 (from r'' = M × r′,
//! M = e_k × r + λe_k, ERRATA B20, with ż = (a − u)/2), and u = u2 + (u3 − u2) cn²w. After
//! ξ = e^{iλs/2}η this is Lamé's equation d²η/dw² = (h + 2m sn²w)η of index 1, whose Floquet
//! solutions are Hermite's η = H(w + α)/Θ(w)·e^{−wZ(α)} (Whittaker–Watson §23.71). ξ rotates
//! by φ(s_per) over a period, so it is one of them:
//!
//!   ξ(s) = C e^{iΩs} θ2(v − iσb | q) / θ4(v | q),   v = πw/(2K), b = πy/(2K),
//!
//! with C real, Ω real, σ = sign(2tP − λa) and y ∈ [0, K′] the place of the complex zero of
//! |ξ|² = u at w = K + iy: cn²(K + iy|m) = −u2/(u3 − u2), i.e. sn²(y | m_c) =
//! u2(u3 − u1)/(u3(u2 − u1)), and sn²(K′ − y | m_c) = −u1/(u2 − u1) for its complement.
//! The same holds for the two Cayley–Klein parameters of the section frame (Klein's solution
//! of the heavy top, by Kirchhoff's kinetic analogy): A = cos(θ/2) e^{i(ψ+φE)/2} has
//! |A|² = (2 + a − u)/4, a zero at w = iy⁺ and the θ1 quotient; B = sin(θ/2) e^{i(ψ−φE)/2} has
//! |B|² = (u − a + 2)/4, a zero at w = K + iy⁻ and the θ2 quotient (eq. 2.41–2.43 with
//! ERRATA B2, B5). Each is C e^{iΩs} N(x)/D(x) with its own C, Ω and zero; checked at 40
//! digits against eq. 2.34 and 2.41–2.43 (the constant modulus and the linear phase of
//! quotient/closed form).
//!
//! # Two series
//!
//! - m ≤ ½ (`Trig`): the nome q = q(m) ≤ e^−π and x = v. D = θ4(v) = 1 + 2Σ(−1)ⁿqⁿ² cos 2nv,
//!   and the shifted numerators normalised by cosh b: kind C (θ2)
//!   N = Σ αₙ cos(2n+1)v + iσβₙ sin(2n+1)v, kind S (θ1)
//!   N = Σ (−1)ⁿ[αₙ sin(2n+1)v − iσβₙ cos(2n+1)v], with
//!   αₙ, βₙ = qⁿ²hⁿ(1 ± E^{2n+1})/(1 + E), E = e^{−πy/K}, h = q e^{2b} = e^{−π(K′−y)/K}.
//!   Every coefficient is ≤ qⁿ², so four terms reach 2⁻⁵³ (q⁹ < 5·10⁻¹³, q¹⁶ < 2·10⁻²²), and
//!   the helix limit y → K′ → ∞ is regular (E → 0, h finite).
//! - m > ½ (`Hyp`): Jacobi's imaginary transformation (DLMF 20.7.30) with the nome p = q(m_c)
//!   and x = Y = πw/(2K′). θ2(v − iσb|q) and θ1 become θ4(X + iY|p) and θ1(X + iY|p) with
//!   X = σπy/(2K′), θ4(v|q) becomes θ2(iY|p); the Gaussian factors are a constant and a
//!   linear phase, absorbed in C and Ω. On |w| ≤ K (|Y| ≤ Y_K = πK/(2K′), e^{2Y_K} = 1/p)
//!   the series are written in t = e^{−|Y|} and g = p/t² ∈ [p, 1]:
//!   D = Σ pⁿ²gⁿ + p^{n(n+1)}t^{2n+2}, kind C N = t[1 + Σ(−1)ⁿ((p^{n(n−1)}gⁿ + pⁿ²t²ⁿ) cos 2nX
//!   − i(p^{n(n−1)}gⁿ − pⁿ²t²ⁿ) sin 2nX)], kind S N = Σ(−1)ⁿ[(pⁿ²gⁿ + p^{n(n+1)}t^{2n+2})
//!   sin(2n+1)X + i(pⁿ²gⁿ − p^{n(n+1)}t^{2n+2}) cos(2n+1)X] (D and N multiplied by 2t), and
//!   N(−Y) = conj N(Y). The largest dropped term is p¹²g⁴ < 5·10⁻¹⁷. At m = 1 (p = 0, K′ = π/2)
//!   these are the homoclinic's sech and tanh forms; near it p ≈ m_c/16 is taken from m_c
//!   (no 1 − m), so there is no loss as m → 1.
//!
//! Over a period (v → v + π, resp. Y → Y + 2Y_K) every quotient changes by −1 (Trig) or
//! −e^{−2iX} (Hyp): the per-period phase is P = Ωs_per + π (− 2X), and after the reduction
//! s = k s_per + s′ a point costs one sin_cos (Trig) or one expm1 (Hyp) for the basis, a
//! few dozen flops per quotient, one division for 1/D, and one sin_cos of Ωs′ + kP per
//! quotient.
use elastica_real::Real;

/// A complex number (the quotients' values; no_std, no dependency).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Cplx<T> {
    pub(crate) re: T,
    pub(crate) im: T,
}

impl<T: Real> Cplx<T> {
    #[inline(always)]
    pub(crate) fn new(re: T, im: T) -> Self {
        Cplx { re, im }
    }
    #[inline(always)]
    pub(crate) fn conj(self) -> Self {
        Cplx::new(self.re, -self.im)
    }
    #[inline(always)]
    pub(crate) fn mul(self, o: Self) -> Self {
        Cplx::new(
            self.re * o.re - self.im * o.im,
            self.re * o.im + self.im * o.re,
        )
    }
    #[inline(always)]
    pub(crate) fn add(self, o: Self) -> Self {
        Cplx::new(self.re + o.re, self.im + o.im)
    }
    #[inline(always)]
    pub(crate) fn scale(self, k: T) -> Self {
        Cplx::new(self.re * k, self.im * k)
    }
    /// |z|².
    #[inline(always)]
    pub(crate) fn norm2(self) -> T {
        self.re * self.re + self.im * self.im
    }
    /// arg z (atan2).
    #[inline(always)]
    pub(crate) fn arg(self) -> T {
        self.im.atan2(self.re)
    }
}

/// Number of series terms kept (the fifth is for the g⁴ term of the kind-C hyperbolic series).
pub(crate) const NT: usize = 5;

/// Series terms evaluated per precision for the trigonometric series, the denominators and the
/// odd parts: [`Precision::THETA_NQ`](elastica_real::Precision::THETA_NQ).
#[inline(always)]
pub(crate) fn nq<T: Real>() -> usize {
    T::THETA_NQ
}

/// The gⁿ terms of the hyperbolic kind-C numerator, whose coefficients p^{n(n−1)} decay
/// slowest: [`Precision::THETA_NC`](elastica_real::Precision::THETA_NC).
#[inline(always)]
pub(crate) fn nc<T: Real>() -> usize {
    T::THETA_NC
}

/// `a[i]`, 0 beyond the end (the loops run over fixed, in-range indices; no panic path).
#[inline(always)]
pub(crate) fn rd<T: Real>(a: &[T; NT], i: usize) -> T {
    a.get(i).copied().unwrap_or(T::ZERO)
}

/// `a[i] = v`, nothing beyond the end.
#[inline(always)]
pub(crate) fn wr<T: Real>(a: &mut [T; NT], i: usize, v: T) {
    if let Some(x) = a.get_mut(i) {
        *x = v;
    }
}

/// Which series represents the rod.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Regime {
    /// m ≤ ½: trigonometric series in v = πw/(2K), nome q(m).
    Trig,
    /// m > ½ (and m = 1): hyperbolic series in Y = πw/(2K′), nome q(m_c).
    Hyp,
}

/// Which theta function is shifted in a quotient.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Kind {
    /// θ2(v − iσb) (zero at w = K + iy): ξ and B.
    C,
    /// θ1(v − iσb) (zero at w = iy): A.
    S,
}

/// The per-rod theta constants: regime, nome, argument scale and the denominator D.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Nome<T> {
    pub(crate) regime: Regime,
    /// q (Trig) or p (Hyp).
    pub(crate) q: T,
    /// K(m) (+∞ at m = 1).
    pub(crate) k: T,
    /// K(m_c) (+∞ at m = 0).
    pub(crate) kp: T,
    /// dx/ds: πc_Ψ/K (Trig, x = 2v = πw/K) or πc_Ψ/(2K′) (Hyp, x = Y).
    pub(crate) x_s: T,
    /// Hyp: Y at w = K, πK/(2K′) = −½ ln p (+∞ at m = 1).
    pub(crate) y_k: T,
    /// Trig: 2(−1)ⁿqⁿ² (the cos nx coefficients of D, n = 1..4; index 0 unused).
    /// Hyp: pⁿ² (the gⁿ coefficients of D).
    pub(crate) d1: [T; NT],
    /// Hyp: p^{n(n+1)} (the t^{2n+2} coefficients of D). Trig: qⁿ⁽ⁿ⁺¹⁾ (θ1(v), θ2(v) for sn, cn).
    pub(crate) d2: [T; NT],
}

/// The basis of one point: what every quotient at that point is a dot product with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Basis<T> {
    /// Trig: cos nx (x = 2v). Hyp: gⁿ.
    pub(crate) a: [T; NT],
    /// Trig: sin nx. Hyp: t²ⁿ.
    pub(crate) b: [T; NT],
    /// Hyp: gⁿ(1 − t⁴ⁿ) and gⁿ(1 − t⁴ⁿ⁺²), the odd parts of the series (each an exact zero
    /// at Y = 0 and accurate near it: 1 − t^{2j} = (1 − t²)(1 + t² + … )). Trig: unused.
    pub(crate) c: [T; NT],
    pub(crate) d: [T; NT],
    /// Trig: sin v, cos v (for the odd harmonics of sn and cn). Hyp: unused.
    pub(crate) s1: T,
    pub(crate) c1: T,
    /// Hyp: t = e^{−|Y|}; 1 − t² (to relative precision).
    pub(crate) t: T,
    pub(crate) omt2: T,
    /// Hyp: Y < 0 (the quotients are the conjugates of those at |Y|).
    pub(crate) neg: bool,
}

/// D, dD/dx and 1/D at a point (the one division of a point, shared by every quotient).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Denominator<T> {
    pub(crate) d: T,
    pub(crate) dx: T,
    pub(crate) inv: T,
}

/// One quotient C e^{iΩs} N(x)/D(x): its kind, series coefficients, constant and rates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Quotient<T> {
    pub(crate) kind: Kind,
    pub(crate) regime: Regime,
    /// Trig: αₙ and σβₙ (kind S with the signs (−1)ⁿ folded in). Hyp kind C: the gⁿ and t²ⁿ
    /// coefficients of Re and of Im (n = 0 holds the constant 1). Hyp kind S: the gⁿ and
    /// t^{2n+2} coefficients.
    pub(crate) ra: [T; NT],
    pub(crate) rb: [T; NT],
    pub(crate) ia: [T; NT],
    pub(crate) ib: [T; NT],
    /// The constant C (complex; real for ξ).
    pub(crate) c: Cplx<T>,
    /// Ω (phase rate).
    pub(crate) omega: T,
    /// The per-period phase P = Ωs_per + π (− 2X), reduced to [−π, π].
    pub(crate) per: T,
    /// X = σπy/(2K′) (Hyp), 0 (Trig): the extra phase per period is −2X.
    pub(crate) x_shift: T,
    /// σ (±1).
    pub(crate) sigma: T,
    /// arg C.
    pub(crate) arg_c: T,
    /// The unwrapped increment of arg(C e^{iΩs} N/D) over a period: Ωs_per (Trig, where Ñ does
    /// not wind), Ωs_per + σπ − 2X (Hyp).
    pub(crate) per_unwrapped: T,
}

/// The zero of a quotient: y and its complement d = K′ − y, both to relative precision.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Zero<T> {
    pub(crate) y: T,
    pub(crate) d: T,
}

/// sn²φ of an amplitude and its complement: (S, 1 − S, 1 − m_c S) with each to relative
/// precision, for F(φ | m_c) = √S R_F(1 − S, 1 − m_c S, 1) (DLMF 19.25.5).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Amplitude<T> {
    pub(crate) s: T,
    pub(crate) cs: T,
    pub(crate) ds: T,
}

/// The shifted root c of a quotient's |N|² ∝ ±(u − c), by its differences from the roots:
/// kind C (u1 ≤ c ≤ u2): (u2 − c, u3 − c, c − u1); kind S (c ≥ u3): (c − u3, c − u2, c − u1).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Shift<T> {
    pub(crate) e1: T,
    pub(crate) e2: T,
    pub(crate) e3: T,
}

/// F(φ | m_c) from the amplitude's three accurate arguments.
fn f_of<T: Real>(a: &Amplitude<T>) -> T {
    if a.s <= T::ZERO {
        return T::ZERO;
    }
    if a.cs <= T::ZERO && a.ds <= T::ZERO {
        return T::infinity();
    }
    a.s.sqrt() * elastica_elliptic::raw::carlson_rf(a.cs.max(T::ZERO), a.ds.max(T::ZERO), T::ONE)
}

impl<T: Real> Nome<T> {
    /// The constants of a rod with parameter m = d23/d31, m_c = d21/d31 (both exact to their
    /// rounding) and c_Ψ.
    pub(crate) fn new(m: T, mc: T, c_psi: T) -> Self {
        let z = T::ZERO;
        let one = T::ONE;
        let k = if mc > z {
            elastica_elliptic::ellip_k_mc(mc)
                .unwrap_or_else(|_| elastica_elliptic::raw::carlson_rf(z, mc, one))
        } else {
            T::infinity()
        };
        let kp = if m > z {
            elastica_elliptic::ellip_k_mc(m)
                .unwrap_or_else(|_| elastica_elliptic::raw::carlson_rf(z, m, one))
        } else {
            T::infinity()
        };
        let regime = if m <= T::HALF {
            Regime::Trig
        } else {
            Regime::Hyp
        };
        // The nome by its λ-series (A&S 17.3.21): λ = (1 − √k′)/(2(1 + √k′)) with k′² the
        // complement of the nome's parameter, written as x/(2(1+k′)(1+√k′)²) without
        // cancellation (x = m for q(m), m_c for q(m_c)); λ ≤ 0.0433, the truncation λ¹⁷ < ε².
        let (num, comp) = match regime {
            Regime::Trig => (m, mc),
            Regime::Hyp => (mc, m),
        };
        let s2 = comp.sqrt();
        let s4 = s2.sqrt();
        let op = one + s4;
        let lam = num / ((T::TWO * (one + s2)) * (op * op));
        let l4 = (lam * lam) * (lam * lam);
        let q = lam * (one + l4 * (T::TWO + l4 * (T::c(15.0) + T::c(150.0) * l4)));
        let tiny = T::EPS * T::EPS;
        let keep = |v: T| if v.abs() < tiny { z } else { v };
        let mut d1 = [z; NT];
        let mut d2 = [z; NT];
        // qⁿ² and q^{n(n+1)} by products (q⁰ = 1 also for q = 0)
        let q2 = q * q;
        let mut qn2 = one; // q^{n²}
        let mut qnn = one; // q^{n(n+1)}
        let mut qodd = q; // q^{2n+1}
        let mut qeven = one; // q^{2n}
        for n in 0..NT {
            let sign = if n % 2 == 1 { -one } else { one };
            match regime {
                Regime::Trig => {
                    if n > 0 {
                        wr(&mut d1, n, keep(T::TWO * sign * qn2));
                    }
                    wr(&mut d2, n, keep(qnn));
                }
                Regime::Hyp => {
                    wr(&mut d1, n, keep(qn2));
                    wr(&mut d2, n, keep(qnn));
                }
            }
            qn2 = qn2 * qodd; // q^{(n+1)²} = q^{n²} q^{2n+1}
            qeven = qeven * q2;
            qnn = qnn * qeven; // q^{(n+1)(n+2)} = q^{n(n+1)} q^{2n+2}
            qodd = qodd * q2;
        }
        let x_s = match regime {
            Regime::Trig => T::PI * c_psi / k,
            Regime::Hyp => T::FRAC_PI_2 * c_psi / kp,
        };
        Nome {
            regime,
            q,
            k,
            kp,
            x_s,
            y_k: T::FRAC_PI_2 * k / kp,
            d1,
            d2,
        }
    }

    /// The basis at x (v or Y).
    #[inline(always)]
    pub(crate) fn basis(&self, x: T) -> Basis<T> {
        match self.regime {
            Regime::Trig => {
                let (s1, c1) = (x * T::HALF).sin_cos();
                trig_basis(s1, c1)
            }
            Regime::Hyp => {
                // t = e^{−|Y|} and 1 − t², each to relative precision: by expm1 where t is
                // near 1, by exp where 1 + expm1 would lose t's digits (t < ½); g = p/t² as
                // e^{2(|Y| − Y_K)} (e^{−2Y_K} = p), an exp independent of the first instead of
                // a division after it
                let ax = x.abs();
                let (t, omt2) = if ax < T::LN_2 {
                    let em = (-ax).exp_m1();
                    (T::ONE + em, -em * (T::TWO + em))
                } else {
                    let t = (-ax).exp();
                    (t, T::ONE - t * t)
                };
                let gh = (ax - self.y_k).exp();
                self.hyp_basis_g(t, gh * gh, omt2, x < T::ZERO)
            }
        }
    }

    /// The basis at w = 0.
    pub(crate) fn basis_zero(&self) -> Basis<T> {
        match self.regime {
            Regime::Trig => trig_basis(T::ZERO, T::ONE),
            Regime::Hyp => self.hyp_basis(T::ONE, T::ZERO, false),
        }
    }

    /// The basis at w = K (v = π/2 exactly, resp. t = √p, g = 1; t = g = 0 at m = 1).
    pub(crate) fn basis_k(&self) -> Basis<T> {
        match self.regime {
            Regime::Trig => trig_basis(T::ONE, T::ZERO),
            Regime::Hyp => {
                let t = self.q.sqrt();
                let mut b = self.hyp_basis(t, T::ONE - self.q, false);
                if self.q > T::ZERO {
                    b.a = [T::ONE; NT];
                }
                b
            }
        }
    }

    /// The hyperbolic basis from t and g (the stepped grid; 1 − t² formed plainly).
    #[inline(always)]
    pub(crate) fn hyp_basis_tg(&self, t: T, g: T, neg: bool) -> Basis<T> {
        self.hyp_basis_g(t, g, T::ONE - t * t, neg)
    }

    /// The Trig denominator's non-constant part Σ dₙ cos nx and its x-derivative at a basis
    /// (for differences of D over basis differences).
    #[inline(always)]
    pub(crate) fn denominator_linear(&self, b: &Basis<T>) -> Denominator<T> {
        let mut d = T::ZERO;
        let mut dx = T::ZERO;
        for n in 1..nq::<T>() {
            let nf = T::from_i32(n as i32);
            d = d + rd(&self.d1, n) * rd(&b.a, n);
            dx = dx - nf * rd(&self.d1, n) * rd(&b.b, n);
        }
        Denominator {
            d,
            dx,
            inv: T::ZERO,
        }
    }

    #[inline(always)]
    fn hyp_basis(&self, t: T, omt2: T, neg: bool) -> Basis<T> {
        let t2 = t * t;
        let g = if self.q > T::ZERO && t2 > T::ZERO {
            self.q / t2
        } else {
            T::ZERO
        };
        self.hyp_basis_g(t, g, omt2, neg)
    }

    #[inline(always)]
    fn hyp_basis_g(&self, t: T, g: T, omt2: T, neg: bool) -> Basis<T> {
        let z = T::ZERO;
        let one = T::ONE;
        // gⁿ, τⁿ (τ = t²) by a short tree of products
        let (g2, t2) = (g * g, t * t);
        let (g3, g4) = (g2 * g, g2 * g2);
        let (t4, t6, t8) = (t2 * t2, t2 * t2 * t2, (t2 * t2) * (t2 * t2));
        let (t10, t12, t14, t16, t18) = (t8 * t2, t8 * t4, t8 * t6, t8 * t8, t8 * t8 * t2);
        // the odd parts gⁿ(1 − t⁴ⁿ), gⁿ(1 − t^{4n+2}): exact zeros at Y = 0 (t = 1); only the
        // n = 0 one, 1 − t², is needed to relative precision near it (the others carry a
        // factor pⁿ or smaller)
        Basis {
            a: [one, g, g2, g3, g4],
            b: [one, t2, t4, t6, t8],
            c: [
                z,
                g * (one - t4),
                g2 * (one - t8),
                g3 * (one - t12),
                g4 * (one - t16),
            ],
            d: [
                omt2,
                g * (one - t6),
                g2 * (one - t10),
                g3 * (one - t14),
                g4 * (one - t18),
            ],
            s1: z,
            c1: z,
            t,
            omt2,
            neg,
        }
    }

    /// D and dD/dx at a basis.
    #[inline(always)]
    pub(crate) fn denominator(&self, b: &Basis<T>) -> Denominator<T> {
        let z = T::ZERO;
        match self.regime {
            Regime::Trig => {
                let mut d = T::ONE;
                let mut dx = z;
                for n in 1..nq::<T>() {
                    let nf = T::from_i32(n as i32);
                    d = d + rd(&self.d1, n) * rd(&b.a, n);
                    dx = dx - nf * rd(&self.d1, n) * rd(&b.b, n);
                }
                Denominator {
                    d,
                    dx,
                    inv: T::ONE / d,
                }
            }
            Regime::Hyp => {
                let mut d = z;
                let mut dx = z;
                for n in 0..nq::<T>() {
                    let two_n = T::from_i32(2 * n as i32);
                    let ga = rd(&self.d1, n) * rd(&b.a, n);
                    let tb = rd(&self.d2, n) * tnext(b, n);
                    d = d + ga + tb;
                    dx = dx + two_n * ga - (two_n + T::TWO) * tb;
                }
                let dx = if b.neg { -dx } else { dx };
                Denominator {
                    d,
                    dx,
                    inv: T::ONE / d,
                }
            }
        }
    }

    /// The z-term's bounded part at a basis: D′/D (Trig; Jacobi's zeta is Z(w) = (π/2K) D′/D,
    /// DLMF 22.16.32 with θ4′/θ4) or T(Y) = d/dY ln θ2(iY | p) (Hyp, odd in Y; there
    /// ε(w) = (1 − E′/K′)w + (π/2K′)T(Y), Jacobi's imaginary transformation of Z, DLMF 22.16.31).
    /// With the first term of T's numerator as 1 − t² (to relative precision at Y → 0).
    #[inline(always)]
    pub(crate) fn zeta_part(&self, b: &Basis<T>, den: &Denominator<T>) -> T {
        match self.regime {
            Regime::Trig => den.dx * den.inv,
            Regime::Hyp => {
                // Σ(2n+1) pⁿ² gⁿ(1 − t^{4n+2}) = Σ(2n+1)(pⁿ² gⁿ − p^{n(n+1)} t^{2n+2})
                let mut num = T::ZERO;
                for n in 0..nq::<T>() {
                    let k = T::from_i32(2 * n as i32 + 1);
                    num = num + k * rd(&self.d1, n) * rd(&b.d, n);
                }
                let t = num * den.inv;
                if b.neg {
                    -t
                } else {
                    t
                }
            }
        }
    }

    /// The Jacobi functions' numerators at a basis, each over D: sn = c_sn·S/D,
    /// cn = c_cn·C/D (θ1(v), θ2(v), resp. the transformed θ1(iY), θ4(iY) over θ2(iY)).
    /// Hyp S is written with its first term as 1 − t² (to relative precision near Y = 0).
    #[inline(always)]
    pub(crate) fn sn_cn_numerators(&self, b: &Basis<T>) -> (T, T) {
        let z = T::ZERO;
        match self.regime {
            Regime::Trig => {
                let (mut s, mut c) = (z, z);
                // sin(2n+1)v = sin(nx + v), cos(2n+1)v = cos(nx + v)
                for n in 0..nq::<T>() {
                    let sign = if n % 2 == 1 { -T::ONE } else { T::ONE };
                    let so = rd(&b.b, n) * b.c1 + rd(&b.a, n) * b.s1;
                    let co = rd(&b.a, n) * b.c1 - rd(&b.b, n) * b.s1;
                    s = s + sign * rd(&self.d2, n) * so;
                    c = c + rd(&self.d2, n) * co;
                }
                (s, c)
            }
            Regime::Hyp => {
                // S: Σ(−1)ⁿ pⁿ² gⁿ(1 − t^{4n+2}); C: t[1 + Σ(−1)ⁿ(p^{n(n−1)} gⁿ + pⁿ² t²ⁿ)]
                let mut s = T::ZERO;
                let mut c = T::ONE;
                let mut pnn1 = T::ONE; // p^{n(n−1)} for n ≥ 1: p⁰, p², p⁶, p¹²
                for n in 0..nc::<T>() {
                    let sign = if n % 2 == 1 { -T::ONE } else { T::ONE };
                    s = s + sign * rd(&self.d1, n) * rd(&b.d, n);
                    if n > 0 {
                        c = c + sign * (pnn1 * rd(&b.a, n) + rd(&self.d1, n) * rd(&b.b, n));
                        pnn1 = rd(&self.d2, n);
                    }
                }
                let s = if b.neg { -s } else { s };
                (s, b.t * c)
            }
        }
    }
}

/// t^{2n+2} from the basis (t²ⁿ held in `b`).
#[inline(always)]
fn tnext<T: Real>(b: &Basis<T>, n: usize) -> T {
    match b.b.get(n + 1) {
        Some(&v) => v,
        None => b.b.get(n).copied().unwrap_or(T::ZERO) * b.t * b.t,
    }
}

/// cos nx, sin nx (x = 2v) from sin v, cos v: the double angle, then angle addition.
#[inline(always)]
fn trig_basis<T: Real>(s1: T, c1: T) -> Basis<T> {
    let z = T::ZERO;
    // z = e^{ix} = cos 2v + i sin 2v, then z², z³ = z² z, z⁴ = (z²)² (a short dependency tree)
    let z1 = Cplx::new(T::ONE - T::TWO * s1 * s1, T::TWO * s1 * c1);
    let z2 = z1.mul(z1);
    let z3 = z2.mul(z1);
    let z4 = z2.mul(z2);
    Basis {
        a: [T::ONE, z1.re, z2.re, z3.re, z4.re],
        b: [z, z1.im, z2.im, z3.im, z4.im],
        c: [z; NT],
        d: [z; NT],
        s1,
        c1,
        t: T::ONE,
        omt2: z,
        neg: false,
    }
}

impl<T: Real> Zero<T> {
    /// The zero from the shifted root (see [`Shift`]) of a quotient of `kind` on a rod with
    /// root differences d21, d23, d31 and parameter m = d23/d31, m_c = d21/d31.
    pub(crate) fn new(kind: Kind, e: &Shift<T>, r: (T, T, T), m: T, kp: T) -> Self {
        let z = T::ZERO;
        let one = T::ONE;
        let (d21, d23, d31) = r;
        // sn²(y | m_c) and sn²(K′ − y | m_c) with 1 − S and 1 − m_c S, each as a product of
        // accurate differences (module docs; kind C with c = u2 − e1 etc.):
        // C: S_y = e1 d31/(e2 d21), 1 − S_y = d23 e3/(e2 d21), 1 − m_c S_y = d23/e2;
        //    S_d = e3/d21, 1 − S_d = e1/d21, 1 − m_c S_d = e2/d31.
        // S: S_y = e1/e2, 1 − S_y = d23/e2, 1 − m_c S_y = d23 e3/(d31 e2);
        //    S_d = d31/e3, 1 − S_d = e1/e3, 1 − m_c S_d = e2/e3.
        if !kp.is_finite() {
            // m = 0 (helix): y = K′ = ∞, only the complement is finite
            let d = match kind {
                Kind::C if d21 > z => f_of(&Amplitude {
                    s: e.e3 / d21,
                    cs: e.e1 / d21,
                    ds: e.e2 / d31,
                }),
                Kind::S => f_of(&Amplitude {
                    s: d31 / e.e3,
                    cs: e.e1 / e.e3,
                    ds: e.e2 / e.e3,
                }),
                _ => z,
            };
            return Zero {
                y: T::infinity(),
                d,
            };
        }
        let (ay, ad) = match kind {
            Kind::C => {
                if !(d21 > z) {
                    // m = 1: the zero is on the real axis (u1 = u2 = c)
                    return Zero { y: z, d: kp };
                }
                let den = e.e2 * d21;
                (
                    Amplitude {
                        s: e.e1 * d31 / den,
                        cs: d23 * e.e3 / den,
                        ds: d23 / e.e2,
                    },
                    Amplitude {
                        s: e.e3 / d21,
                        cs: e.e1 / d21,
                        ds: e.e2 / d31,
                    },
                )
            }
            Kind::S => (
                Amplitude {
                    s: e.e1 / e.e2,
                    cs: d23 / e.e2,
                    ds: d23 * e.e3 / (d31 * e.e2),
                },
                Amplitude {
                    s: d31 / e.e3,
                    cs: e.e1 / e.e3,
                    ds: e.e2 / e.e3,
                },
            ),
        };
        // the smaller of y, K′ − y by F (at y = K′/2, sn² = 1/(1 + √m)); the other as K′ − it
        // both kept in [0, K′]: rounded shifted roots may put an amplitude a few ulps past
        // its edge, and a negative distance would be a pole of the series' weights
        let mid = one / (one + m.sqrt());
        let clamp = |v: T| if v > z { v.min(kp) } else { z };
        if ay.s <= mid {
            let y = clamp(f_of(&ay));
            Zero { y, d: kp - y }
        } else {
            let d = clamp(f_of(&ad));
            Zero { y: kp - d, d }
        }
    }
}

impl<T: Real> Quotient<T> {
    /// A quotient with no terms (a placeholder until one is made by [`Quotient::new`]).
    pub(crate) fn blank() -> Self {
        let z = T::ZERO;
        Quotient {
            kind: Kind::C,
            regime: Regime::Trig,
            ra: [z; NT],
            rb: [z; NT],
            ia: [z; NT],
            ib: [z; NT],
            c: Cplx::new(z, z),
            omega: z,
            per: z,
            x_shift: z,
            sigma: z,
            arg_c: z,
            per_unwrapped: z,
        }
    }

    /// The series coefficients of a quotient of `kind` with zero `zr` and sign σ (C, Ω and the
    /// per-period phase are set by the caller with [`Quotient::fit`]).
    pub(crate) fn new(nome: &Nome<T>, kind: Kind, zr: Zero<T>, sigma: T) -> Self {
        let mut qt = Self::blank();
        qt.init(nome, kind, zr, sigma);
        qt
    }

    /// [`Quotient::new`] made in place (a field of a frame: no move of the value into it).
    #[inline(always)]
    pub(crate) fn init(&mut self, nome: &Nome<T>, kind: Kind, zr: Zero<T>, sigma: T) {
        let z = T::ZERO;
        let one = T::ONE;
        let qt = self;
        *qt = Quotient {
            kind,
            regime: nome.regime,
            c: Cplx::new(one, z),
            sigma,
            ..Self::blank()
        };
        let tiny = T::EPS * T::EPS;
        let keep = |v: T| if v.abs() < tiny { z } else { v };
        match nome.regime {
            Regime::Trig => {
                // N = κ e^{iσv} Ñ with Ñ = Σ Aₙ zⁿ + Bₙ z^{−(n+1)}, z = e^{ix} (σ = −1: the
                // conjugate), κ = 1 (kind C) or −iσ (kind S), absorbed in C:
                // Aₙ = cₙ/(1 + E), Bₙ = cₙ E^{2n+1}/(1 + E), cₙ = qⁿ² hⁿ (kind S: (−1)ⁿAₙ, −(−1)ⁿBₙ)
                let e = (-T::PI * zr.y / nome.k).exp();
                let h = if zr.d.is_finite() {
                    (-T::PI * zr.d / nome.k).exp()
                } else {
                    z
                };
                let q = nome.q;
                let inv = one / (one + e);
                let e2 = e * e;
                let mut qn2 = one;
                let mut qodd = q;
                let mut hn = one;
                let mut ek = e; // E^{2n+1}
                for n in 0..NT - 1 {
                    let cn = qn2 * hn * inv;
                    let (a, bb) = match kind {
                        Kind::C => (cn, cn * ek),
                        Kind::S => {
                            let sign = if n % 2 == 1 { -one } else { one };
                            (sign * cn, -sign * cn * ek)
                        }
                    };
                    wr(&mut qt.ra, n, keep(a));
                    wr(&mut qt.rb, n, keep(bb));
                    wr(&mut qt.ia, n, keep(sigma * a));
                    wr(&mut qt.ib, n, keep(-sigma * bb));
                    qn2 = qn2 * qodd;
                    qodd = qodd * q * q;
                    hn = hn * h;
                    ek = ek * e2;
                }
            }
            Regime::Hyp => {
                let x = sigma * T::FRAC_PI_2 * zr.y / nome.kp;
                qt.x_shift = x;
                let (s1, c1) = x.sin_cos();
                let (s2, c2) = (T::TWO * s1 * c1, T::ONE - T::TWO * s1 * s1);
                // cos, sin of 2nX and (2n+1)X by angle addition
                let (mut ce, mut se) = (one, z);
                let (mut co, mut so) = (c1, s1);
                let mut pnn1 = one; // p^{n(n−1)} (n ≥ 1)
                for n in 0..NT {
                    let sign = if n % 2 == 1 { -one } else { one };
                    match kind {
                        Kind::C => {
                            if n == 0 {
                                wr(&mut qt.ra, 0, one);
                            } else {
                                // Re: (p^{n(n−1)} gⁿ + pⁿ² t²ⁿ) cos 2nX,
                                // Im: −(p^{n(n−1)} gⁿ − pⁿ² t²ⁿ) sin 2nX = −p^{n(n−1)} sin 2nX · gⁿ(1 − t⁴ⁿ)
                                wr(&mut qt.ra, n, keep(sign * pnn1 * ce));
                                wr(&mut qt.rb, n, keep(sign * rd(&nome.d1, n) * ce));
                                wr(&mut qt.ia, n, keep(-sign * pnn1 * se));
                                pnn1 = rd(&nome.d2, n);
                            }
                        }
                        Kind::S => {
                            // Re: (pⁿ² gⁿ + p^{n(n+1)} t^{2n+2}) sin(2n+1)X,
                            // Im: (pⁿ² gⁿ − p^{n(n+1)} t^{2n+2}) cos(2n+1)X = pⁿ² cos(2n+1)X · gⁿ(1 − t^{4n+2})
                            wr(&mut qt.ra, n, keep(sign * rd(&nome.d1, n) * so));
                            wr(&mut qt.rb, n, keep(sign * rd(&nome.d2, n) * so));
                            wr(&mut qt.ia, n, keep(sign * rd(&nome.d1, n) * co));
                        }
                    }
                    let ce_n = ce * c2 - se * s2;
                    se = se * c2 + ce * s2;
                    ce = ce_n;
                    let co_n = co * c2 - so * s2;
                    so = so * c2 + co * s2;
                    co = co_n;
                }
            }
        }
    }

    /// N at a basis (the derivative slot is zero).
    #[inline(always)]
    pub(crate) fn numerator_value(&self, nome: &Nome<T>, b: &Basis<T>) -> (Cplx<T>, Cplx<T>) {
        self.numerator_impl::<false>(nome, b)
    }

    /// N and dN/dx at a basis.
    #[inline(always)]
    pub(crate) fn numerator(&self, nome: &Nome<T>, b: &Basis<T>) -> (Cplx<T>, Cplx<T>) {
        self.numerator_impl::<true>(nome, b)
    }

    #[inline(always)]
    fn numerator_impl<const D: bool>(&self, nome: &Nome<T>, b: &Basis<T>) -> (Cplx<T>, Cplx<T>) {
        let z = T::ZERO;
        let (mut re, mut im, mut dre, mut dim) = (z, z, z, z);
        match (nome.regime, self.kind) {
            (Regime::Trig, _) => {
                for n in 0..nq::<T>() {
                    let (nf, n1) = (T::from_i32(n as i32), T::from_i32(n as i32 + 1));
                    let (a0, a1, b0, b1) =
                        (rd(&b.a, n), rd(&b.a, n + 1), rd(&b.b, n), rd(&b.b, n + 1));
                    re = re + rd(&self.ra, n) * a0 + rd(&self.rb, n) * a1;
                    im = im + rd(&self.ia, n) * b0 + rd(&self.ib, n) * b1;
                    if D {
                        dre = dre - nf * rd(&self.ra, n) * b0 - n1 * rd(&self.rb, n) * b1;
                        dim = dim + nf * rd(&self.ia, n) * a0 + n1 * rd(&self.ib, n) * a1;
                    }
                }
                (Cplx::new(re, im), Cplx::new(dre, dim))
            }
            (Regime::Hyp, kind) => {
                // Re on gⁿ and t^{2n} (kind C) or t^{2n+2} (kind S); Im on the odd parts
                // gⁿ(1 − t⁴ⁿ) (C) or gⁿ(1 − t^{4n+2}) (S)
                let shift = match kind {
                    Kind::C => 0,
                    Kind::S => 1,
                };
                let count = match kind {
                    Kind::C => nc::<T>(),
                    Kind::S => nq::<T>(),
                };
                for n in 0..count {
                    let two_n = T::from_i32(2 * n as i32);
                    let tj = T::from_i32(2 * (n + shift) as i32);
                    let ga = rd(&b.a, n);
                    let tb = if shift == 0 { rd(&b.b, n) } else { tnext(b, n) };
                    let od = if shift == 0 { rd(&b.c, n) } else { rd(&b.d, n) };
                    re = re + rd(&self.ra, n) * ga + rd(&self.rb, n) * tb;
                    im = im + rd(&self.ia, n) * od;
                    if D {
                        dre = dre + two_n * rd(&self.ra, n) * ga - tj * rd(&self.rb, n) * tb;
                        // d/dY gⁿ(1 − t⁴ⁿ) = 2n gⁿ(1 + t⁴ⁿ);
                        // d/dY gⁿ(1 − t^{4n+2}) = 2n gⁿ + (2n + 2) gⁿ t^{4n+2}
                        let dod = if shift == 0 {
                            two_n * (ga + ga - od)
                        } else {
                            two_n * ga + (two_n + T::TWO) * (ga - od)
                        };
                        dim = dim + rd(&self.ia, n) * dod;
                    }
                }
                let (n, dn) = if kind == Kind::C {
                    // N = t·M: N′ = t(M′ − M)
                    let t = b.t;
                    (
                        Cplx::new(t * re, t * im),
                        Cplx::new(t * (dre - re), t * (dim - im)),
                    )
                } else {
                    (Cplx::new(re, im), Cplx::new(dre, dim))
                };
                if b.neg {
                    // N(−Y) = conj N(Y), dN/dY(−Y) = −conj dN/dY(Y)
                    (n.conj(), Cplx::new(-dn.re, dn.im))
                } else {
                    (n, dn)
                }
            }
        }
    }

    /// Set Ω and the modulus of C (C real and positive) from the quotient's modulus
    /// `modulus` and phase rate `rate` at the point of basis `b0` (taken where the modulus is
    /// largest), and the per-period phase for the rod's `s_per`. [`Quotient::set_phase`]
    /// then turns C. Returns N and dN/dx at `b0` (the series coefficients are not changed by
    /// the fit).
    pub(crate) fn fit(
        &mut self,
        nome: &Nome<T>,
        b0: &Basis<T>,
        modulus: T,
        rate: T,
        s_per: T,
    ) -> (Cplx<T>, Cplx<T>) {
        let (n, dn) = self.numerator(nome, b0);
        let den = nome.denominator(b0);
        // arg rate of N/D at x0: Im(N′/N) − Im(D′/D) = Im(N′ N̄)/|N|² (D is real)
        let n2 = n.norm2();
        let argrate = if n2 > T::ZERO {
            (dn.im * n.re - dn.re * n.im) / n2
        } else {
            T::ZERO
        };
        self.omega = rate - nome.x_s * argrate;
        let nabs = n2.sqrt();
        let cm = if nabs > T::ZERO {
            modulus * den.d / nabs
        } else {
            T::ZERO
        };
        self.c = Cplx::new(cm, T::ZERO);
        self.set_period(s_per);
        (n, dn)
    }

    /// Give C the argument `phase` (C = |C| e^{i phase}).
    pub(crate) fn set_phase(&mut self, phase: T) {
        let (s, c) = phase.sin_cos();
        self.c = Cplx::new(self.c.re * c, self.c.re * s);
        self.arg_c = phase;
    }

    /// The unwrapped argument of the quotient at a reduced point (k whole periods, s′, basis
    /// b): arg C + Ωs′ + k·(increment per period) + arg N(x), the last on its continuous
    /// branch over the reduced range (Re N > 0 there, or Re N < 0 for the hyperbolic θ1
    /// quotient with σ < 0, which is turned by π first).
    pub(crate) fn arg_unwrapped(&self, nome: &Nome<T>, b: &Basis<T>, s_red: T, k: T) -> T {
        let an = match self.regime {
            Regime::Trig => self.arg_trig(b, nome.x_s * s_red * T::HALF),
            Regime::Hyp => {
                let (n, _) = self.numerator_value(nome, b);
                if self.kind == Kind::S && self.x_shift < T::ZERO {
                    Cplx::new(-n.re, -n.im).arg() + T::PI
                } else {
                    n.arg()
                }
            }
        };
        let base = self.arg_c + self.omega * s_red + an;
        if k != T::ZERO {
            base + k * self.per_unwrapped
        } else {
            base
        }
    }

    /// arg Ñ on its branch (−π/2, π/2] (Trig), from the odd harmonics of v: Ñ = e^{−iσv} N
    /// (kind C) or iσ e^{−iσv} N (kind S) with N = Σ αₙ cos(2n+1)v + iσβₙ sin(2n+1)v, resp.
    /// Σ αₙ′ sin(2n+1)v − iσβₙ′ cos(2n+1)v (αₙ = Aₙ + Bₙ, …): near a zero of Ñ (the rod near
    /// the axis, θ near 0 or π) cos(2n+1)v keeps its relative precision where 1 + cos 2nv does
    /// not, so the argument there is as accurate as its conditioning allows.
    fn arg_trig(&self, b: &Basis<T>, v: T) -> T {
        let (mut re, mut im) = (T::ZERO, T::ZERO);
        for n in 0..nq::<T>() {
            // cos, sin (2n+1)v = cos, sin (2nv + v)
            let co = rd(&b.a, n) * b.c1 - rd(&b.b, n) * b.s1;
            let so = rd(&b.b, n) * b.c1 + rd(&b.a, n) * b.s1;
            match self.kind {
                Kind::C => {
                    re = re + (rd(&self.ra, n) + rd(&self.rb, n)) * co;
                    im = im + (rd(&self.ia, n) + rd(&self.ib, n)) * so;
                }
                Kind::S => {
                    re = re + (rd(&self.ra, n) - rd(&self.rb, n)) * so;
                    im = im - (rd(&self.ia, n) - rd(&self.ib, n)) * co;
                }
            }
        }
        let shift = match self.kind {
            Kind::C => -self.sigma * v,
            Kind::S => self.sigma * (T::FRAC_PI_2 - v),
        };
        let a = Cplx::new(re, im).arg() + shift;
        // onto (−π, π]: Re Ñ > 0 on the reduced range, so the branch is the one nearest 0
        let k = (a / T::TAU).rint();
        a - k * T::TAU
    }

    /// The per-period phase from Ω and s_per (0 where the period is infinite).
    pub(crate) fn set_period(&mut self, s_per: T) {
        if !s_per.is_finite() {
            self.per = T::ZERO;
            self.per_unwrapped = T::ZERO;
            return;
        }
        let (p, pu) = match self.regime {
            Regime::Trig => (self.omega * s_per, self.omega * s_per),
            Regime::Hyp => {
                let base = self.omega * s_per - T::TWO * self.x_shift;
                (base + T::PI, base + self.sigma * T::PI)
            }
        };
        self.per_unwrapped = pu;
        let k = (p / T::TAU).rint();
        self.per = p - k * T::TAU;
    }

    /// The quotient's value and its s-derivative at a point: basis b, denominator den,
    /// reduced arc length s_red and whole periods k.
    #[inline(always)]
    pub(crate) fn eval(
        &self,
        nome: &Nome<T>,
        b: &Basis<T>,
        den: &Denominator<T>,
        s_red: T,
        k: T,
        deriv: bool,
    ) -> (Cplx<T>, Option<Cplx<T>>) {
        let (n, dn) = if deriv {
            self.numerator(nome, b)
        } else {
            self.numerator_value(nome, b)
        };
        let ang = self.omega * s_red + k * self.per;
        let (sa, ca) = ang.sin_cos();
        let rot = self.c.mul(Cplx::new(ca, sa));
        let inv = den.inv;
        let val = rot.mul(n).scale(inv);
        let d = if deriv {
            // d/ds [rot N/D] = rot [iΩ N/D + x_s (N′ D − N D′)/D²]
            let a = Cplx::new(-self.omega * n.im, self.omega * n.re);
            let bpart =
                Cplx::new(dn.re - n.re * den.dx * inv, dn.im - n.im * den.dx * inv).scale(nome.x_s);
            Some(rot.mul(a.add(bpart)).scale(inv))
        } else {
            None
        };
        (val, d)
    }
}
