//! `Rod<T>`: the per-rod precompute for positions (eq. 2.32–2.37).
use crate::domain::{a_low, a_min, check_inputs};
use crate::error::DomainError;
use crate::frame::FrameSets;
use crate::roots::{p3_roots, Coeffs, RootData, RootsOutcome};
use crate::theta::{Basis, Denominator, Kind as QKind, Nome, Quotient, Regime, Shift, Zero};
use elastica_real::Real;

/// Which singular set of the paper the rod lies on, by exact tests on its roots and inputs.
///
/// Evaluation picks its limiting form from these (ERRATA §C): `straight` (u3 = 0: ρ ≡ 0, φ
/// undefined), `homoclinic` (u1 = u2, m = 1: infinite period, tanh/sech forms), `axis`
/// (u2 = 0 with m ≠ 1: n = 1, the φ_cor staircase of eq. 2.35 with ERRATA B12), `helix`
/// (u2 = u3, m = 0). The others are for the frame ([`crate::RodFrame`]): `theta_pi` (u3 = a + 2 ⇔
/// λ = −tP), `theta_zero` (u2 = a − 2 ⇔ λ = tP with a − 2 the middle root), `kappa_zero`
/// (B = 2λ − (a + λ² − tP²)tP = 0 and u2 = tP² − λ², ERRATA B13).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Singular {
    /// u3 = 0: straight rod on the axis.
    pub straight: bool,
    /// u2 = u3 (m = 0): helix (or circle).
    pub helix: bool,
    /// u1 = u2 (m = 1): homoclinic, infinite period.
    pub homoclinic: bool,
    /// u2 = 0 < u3, m ≠ 1 (n = 1): the rod crosses the axis.
    pub axis: bool,
    /// θ reaches π (u3 = a + 2, λ = −tP).
    pub theta_pi: bool,
    /// θ reaches 0 (u2 = a − 2, λ = tP).
    pub theta_zero: bool,
    /// κ reaches 0 (ERRATA B13).
    pub kappa_zero: bool,
}

/// The shape class by the exact tests of [`Singular`] (Table II where it applies).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Kind {
    /// u3 = 0 (a = ±2, tP = aλ/2).
    Straight,
    /// u2 = u3 = a (z ≡ 0).
    Circle,
    /// u2 = u3 (a = a_Min).
    Helix,
    /// m = 1 (λ² < 4, tP = λ, a = 2).
    Homoclinic,
    /// Anything else (including the 2D elastica and axis crossings).
    General,
}

/// Everything that depends only on the parameters, as computed for this rod.
///
/// `s_per`, `k_m`, `z_per`, `phi_per` are `None` where the period is infinite (m = 1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Constants<T> {
    /// λ (eq. 2.15).
    pub lambda: T,
    /// tP (eq. 2.16).
    pub tp: T,
    /// a (eq. 2.17).
    pub a: T,
    /// Smallest root of p3, u1 ≤ 0.
    pub u1: T,
    /// Middle root, u2 = min ρ².
    pub u2: T,
    /// Largest root, u3 = max ρ².
    pub u3: T,
    /// u2 − u1 (computed directly, not by subtraction of rounded roots).
    pub d21: T,
    /// u3 − u2.
    pub d23: T,
    /// u3 − u1.
    pub d31: T,
    /// m = (u3 − u2)/(u3 − u1) (eq. 2.32).
    pub m: T,
    /// m_c = 1 − m = (u2 − u1)/(u3 − u1).
    pub mc: T,
    /// n = (u3 − u2)/u3 (eq. 2.32); 0 on straight rods.
    pub n: T,
    /// n_c = 1 − n = u2/u3; 0 on straight rods.
    pub nc: T,
    /// c_Ψ = ½√(u3 − u1) (eq. 2.33).
    pub c_psi: T,
    /// K(m); `None` when m = 1.
    pub k_m: Option<T>,
    /// s_per = 2K(m)/c_Ψ (eq. 2.36); `None` when infinite.
    pub s_per: Option<T>,
    /// z(s_per) (eq. 4.4a / c_Ψ).
    pub z_per: Option<T>,
    /// φ(s_per) including φ_cor (eq. 4.4b); `None` when infinite period or straight rod.
    pub phi_per: Option<T>,
    /// a_Min(λ, tP) (eq. 3.8).
    pub a_min: T,
    /// a_Low(λ, tP) (eq. 3.6).
    pub a_low: T,
    /// Exact singular-set tests.
    pub singular: Singular,
    /// Shape class.
    pub kind: Kind,
}

/// An ideal elastic rod in the paper's frame (e_i, e_j, e_k), e_k along the force, r(0) on
/// e_i (eq. 2.12), ready to evaluate r(s) for any real s.
///
/// `Rod::new` precomputes exactly what positions, tangents and curvature need, grouped by what
/// uses it: the roots of p3 and the periods (`Periods`: differences, m, m_c, n, n_c, c_Ψ,
/// K(m), s_per and the theta constants), the z term (`ZTerm`) and the φ term (`PhiTerm`).
/// The cross-section frame is a separate precompute built from a `&Rod` ([`Rod::with_frame`]).
///
/// ```
/// use elastica::Rod;
/// let rod = Rod::new(0.3f64, 0.2, 1.5).unwrap();
/// let [x, y, z] = rod.position(0.0).unwrap();
/// // r(0) lies on e_i at distance √u3 (eq. 2.12, 2.37)
/// assert!((x - rod.constants().u3.sqrt()).abs() < 1e-15 && y == 0.0 && z == 0.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rod<T> {
    pub(crate) lambda: T,
    pub(crate) tp: T,
    pub(crate) a: T,
    /// The singular sets that positions treat by their limiting forms.
    pub(crate) sing: Sets,
    /// Roots, moduli, periods and theta constants (every per-point quantity).
    pub(crate) per: Periods<T>,
    /// The z term (eq. 2.34c).
    pub(crate) zt: ZTerm<T>,
    /// The φ term, as the quotient ξ = x + iy (eq. 2.34b).
    pub(crate) phi: PhiTerm<T>,
}

/// The singular sets of the positions, by exact tests on the roots (ERRATA §C). The frame's own
/// sets (θ = π, θ = 0, κ = 0) belong to the frame (`frame::FrameSets`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub(crate) struct Sets {
    /// u3 = 0.
    pub(crate) straight: bool,
    /// u2 = u3 (m = 0).
    pub(crate) helix: bool,
    /// u1 = u2 (m = 1).
    pub(crate) homoclinic: bool,
    /// u2 = 0 < u3, m ≠ 1 (n = 1).
    pub(crate) axis: bool,
    /// u1 = 0 < u2 (2tP − λa = 0 off the axis): φ = λs/2 exactly (ERRATA B12).
    pub(crate) phi_linear: bool,
}

impl Sets {
    /// The sets of the roots `r` and q = 2tP − λa.
    fn of<T: Real>(r: &RootData<T>, q: T) -> Self {
        let z = T::ZERO;
        let straight = r.u3 == z;
        let homoclinic = !straight && r.d21 == z;
        let axis = !straight && !homoclinic && r.u2 == z;
        Sets {
            straight,
            helix: !straight && r.d23 == z,
            homoclinic,
            axis,
            phi_linear: q == z && !straight && !homoclinic && !axis,
        }
    }
}

/// Roots and periods: the roots of p3 and their differences, the moduli (eq. 2.32), c_Ψ
/// (eq. 2.33), K(m), s_per (eq. 2.36) and the theta constants that every per-point quantity
/// shares (module `theta`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Periods<T> {
    pub(crate) r: RootData<T>,
    /// m = (u3 − u2)/(u3 − u1), m_c = (u2 − u1)/(u3 − u1).
    pub(crate) m: T,
    pub(crate) mc: T,
    /// n = (u3 − u2)/u3, n_c = u2/u3 (0 on straight rods).
    pub(crate) n: T,
    pub(crate) nc: T,
    /// c_Ψ = ½√(u3 − u1).
    pub(crate) c_psi: T,
    /// K(m) and s_per = 2K(m)/c_Ψ (infinite where the period is).
    pub(crate) k_m: T,
    pub(crate) s_per: T,
    /// 1/s_per (0 where the period is infinite).
    pub(crate) inv_s_per: T,
    /// The theta constants of the rod (module `theta`).
    pub(crate) nome: Nome<T>,
    /// sn = c_sn S/D, cn = c_cn C/D (the numerators of `Nome::sn_cn_numerators`).
    pub(crate) c_sn: T,
    pub(crate) c_cn: T,
}

/// The z term: z = k z(s_per) + rate·s′ − 2x_s Z(x) on the reduced range (module `theta`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ZTerm<T> {
    /// The linear rate: c_z = z(s_per)/s_per for Trig, c_z + πc_Ψ²/(K K′) for Hyp,
    /// (a − u1)/2 at m = 1, a/2 on straight rods.
    pub(crate) rate: T,
    /// z(s_per) (infinite where the period is).
    pub(crate) per: T,
}

/// The φ term: ξ = x + iy = C e^{iΩs} θ2(v − iσb)/θ4(v) (module `theta`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct PhiTerm<T> {
    /// q = 2tP − λa = σ√(−u1 u2 u3); its sign σ is the direction of the φ turn.
    pub(crate) q: T,
    /// φ̇(0) = λ/2 + σ√(−u1 n_c)/2 (eq. 2.25b at u = u3), in the most accurate of its three
    /// forms (`PhiTerm::new`): the rate ξ is fitted to, and on a helix the rate it turns at.
    pub(crate) phidot0: T,
    /// The quotient ξ.
    pub(crate) xi: Quotient<T>,
    /// φ(s_per) including φ_cor (infinite where the period is).
    pub(crate) per: T,
}

/// The theta basis and denominator at s = 0, shared by the precompute of the z and φ terms
/// and the cn normalisation.
struct AtZero<T> {
    b0: Basis<T>,
    den0: Denominator<T>,
}

impl<T: Real> Periods<T> {
    fn new(r: RootData<T>, sing: Sets) -> (Self, AtZero<T>) {
        let z = T::ZERO;
        let one = T::ONE;
        let d31 = r.d31;
        let (m, mc) = if d31 > z {
            (r.d23 / d31, r.d21 / d31)
        } else {
            (z, one)
        };
        let (n, nc) = if sing.straight {
            (z, z)
        } else {
            (r.d23 / r.u3, r.u2 / r.u3)
        };
        let c_psi = d31.sqrt() * T::HALF;
        let nome = Nome::new(m, mc, c_psi);
        let periodic = !(sing.homoclinic || sing.straight || c_psi == z);
        let (k_m, s_per) = if periodic {
            (nome.k, T::TWO * nome.k / c_psi)
        } else {
            (T::infinity(), T::infinity())
        };
        let b0 = nome.basis_zero();
        let den0 = nome.denominator(&b0);
        let bk = nome.basis_k();
        let (sk, _) = nome.sn_cn_numerators(&bk);
        let (_, c0) = nome.sn_cn_numerators(&b0);
        let c_sn = if sk != z {
            nome.denominator(&bk).d / sk
        } else {
            one
        };
        let c_cn = if c0 != z { den0.d / c0 } else { one };
        let per = Periods {
            r,
            m,
            mc,
            n,
            nc,
            c_psi,
            k_m,
            s_per,
            inv_s_per: if s_per.is_finite() { one / s_per } else { z },
            nome,
            c_sn,
            c_cn,
        };
        (per, AtZero { b0, den0 })
    }
}

impl<T: Real> ZTerm<T> {
    /// z = k z(s_per) + rate·s′ − 2x_s Z-part (module theta). ż(0) = (a − u3)/2 fixes the rate:
    /// Trig, z = c_z s − 2x_s D′/D with D′(0) = 0: c_z = v1/2 + 2x_s² S2/D(0),
    /// S2 = −D″(0) = 2Σ(−1)ⁿ⁺¹n²qⁿ² (1 − E/K = (π/K)² S2/D(0), Z′(0) = 1 − E/K, DLMF 22.16.32
    /// with 20.2.4); Hyp, z = rate·s − 2x_s T(Y): rate = v1/2 + 2x_s² T′(0) with
    /// T′(0) = Σ(2n+1)² p^{n(n+1)}/Σ p^{n(n+1)} (θ2(iY)″/θ2 at 0), all terms positive;
    /// z(s_per) = c_z s_per (Trig) or rate·s_per − 4x_s (Hyp, T(Y_K) = 1).
    fn new(per: &Periods<T>, an: &AtZero<T>, a: T, sing: Sets) -> Self {
        let z = T::ZERO;
        if sing.straight {
            return ZTerm {
                rate: a * T::HALF,
                per: T::infinity(),
            };
        }
        let nome = &per.nome;
        let s_per = per.s_per;
        let periodic = !(sing.homoclinic || per.c_psi == z);
        let zdot0 = per.r.v1 * T::HALF;
        let xs2 = nome.x_s * nome.x_s;
        let (rate, zp) = match nome.regime {
            Regime::Trig => {
                let d0 = an.den0.d;
                let mut s2 = z;
                for (nn, &d1) in nome.d1.iter().enumerate().skip(1) {
                    let nf = T::from_i32(nn as i32);
                    s2 = s2 - nf * nf * d1;
                }
                let cz = zdot0 + T::TWO * xs2 * s2 / d0;
                (cz, if periodic { cz * s_per } else { T::infinity() })
            }
            Regime::Hyp => {
                let (mut num, mut den) = (z, z);
                for (nn, &d2) in nome.d2.iter().enumerate() {
                    let k = T::from_i32(2 * nn as i32 + 1);
                    num = num + k * k * d2;
                    den = den + d2;
                }
                let zl = zdot0 + T::TWO * xs2 * num / den;
                let zp = if periodic {
                    zl * s_per - T::c(4.0) * nome.x_s
                } else {
                    T::infinity()
                };
                (zl, zp)
            }
        };
        ZTerm { rate, per: zp }
    }
}

impl<T: Real> PhiTerm<T> {
    fn new(lambda: T, tp: T, q: T, per: &Periods<T>, an: &AtZero<T>, sing: Sets) -> Self {
        let z = T::ZERO;
        let one = T::ONE;
        let r = &per.r;
        let nome = &per.nome;
        let s_per = per.s_per;
        let sigma = if q > z {
            one
        } else if q < z {
            -one
        } else {
            z
        };
        // √(−u1 n_c) as a product of square roots: −u1·n_c underflows in f32 near m = 1 and
        // n = 1 at once (u1 = −1.7e−18, n_c = 2e−28 would lose the φ turn)
        let root = if r.u1 < z && per.nc > z {
            (-r.u1).sqrt() * per.nc.sqrt()
        } else {
            z
        };
        let phidot0 = (lambda + sigma * root) * T::HALF;
        // ξ: kind C with the shifted root c = 0 (u2 − c = u2, u3 − c = u3, c − u1 = −u1)
        let sig_q = if sigma < z { -one } else { one };
        let zr = Zero::new(
            QKind::C,
            &Shift {
                e1: r.u2,
                e2: r.u3,
                e3: -r.u1,
            },
            (r.d21, r.d23, r.d31),
            per.m,
            nome.kp,
        );
        let mut xi = Quotient::new(nome, QKind::C, zr, sig_q);
        let rate = if sing.straight {
            phidot0
        } else {
            // φ̇(0) = (λ + σ√(−u1 n_c))/2 (absolute error ≈ ε(|λ| + √(−u1 n_c))), or the same
            // rate from eq. 2.25b at u = u3, (tP − λ(a − u3)/2)/u3 (error ≈ ε(|tP| + |λ v1|)/u3),
            // whichever is the more accurate: the second where the first's terms nearly cancel
            // far from the axis (nearly force-free rods, u3 ≫ 1, a − u3 = v1 small and exact)
            //
            // A third form has no λ-sized terms where those two cancel (|λ|, |tP| ≫ 1 near a
            // helix: both lose ε|λ| against a rate of order 1). With q = 2tP − λa,
            // tP − λv1/2 = (q + λu3)/2. Where q and λu3 have the same sign that sum is exact to
            // rounding; where they have opposite signs, q² = −u1u2u3 (eq. 2.28c) and
            // u1 = 2a − λ² − u2 − u3 (eq. 2.28a) give
            // q + λu3 = (λ²u3² − q²)/(λu3 − q) = u3(λ²d23 + u2(2v1 + d23))/(λu3 − q),
            // from the root differences alone (error ≈ ε(λ²d23 + u2|2v1 + d23|)/|2(λu3 − q)|).
            // It is taken where its error estimate is a quarter of the other two's or less.
            let err_a = lambda.abs() + root;
            let err_b = (tp.abs() + (lambda * r.v1).abs()) / r.u3;
            let lu3 = lambda * r.u3;
            let w = r.v1 + r.v1 + r.d23;
            let (rate_c, err_c) = if (q > z && lu3 < z) || (q < z && lu3 > z) {
                let dq = lu3 - q;
                let num = lambda * lambda * r.d23 + r.u2 * w;
                (
                    num / (dq + dq),
                    (lambda * lambda * r.d23 + r.u2 * w.abs()) / dq.abs(),
                )
            } else {
                ((q + lu3) / (r.u3 + r.u3), (q.abs() + lu3.abs()) / r.u3)
            };
            let (rate0, err0) =
                if r.u3 > z && rate_c.is_finite() && T::c(4.0) * err_c < err_a.min(err_b) {
                    (rate_c, err_c)
                } else if r.u3 > z && err_b < err_a {
                    ((tp - lambda * r.v1 * T::HALF) / r.u3, err_b)
                } else {
                    (phidot0, err_a)
                };
            // On a helix the three forms agree to their rounding only if (λ, tP, a) and the
            // roots are consistent (q² = −u1 u3², eq. 2.28c). The helix clamp of ERRATA C6
            // builds the roots (u1, c, c) for an a that lies up to its rounding below a_Min, so
            // q disagrees with them: the q forms then turn at a rate that is not the helix's
            // (by ≈ f(c)/(8c²φ̇), which grows without bound as c → 0, e.g. 6 % at c = 6e−8 in
            // f32). There the roots' own form is taken, so that ρ, φ̇ and ż describe one helix
            // (|t|² = u3 φ̇² + ż² = 1) and the core helix (c_φ = φ̇(0)) is the rod itself.
            let rate0 =
                if sing.helix && (rate0 - phidot0).abs() > T::c(8.0) * T::EPS * (err0 + err_a) {
                    phidot0
                } else {
                    rate0
                };
            xi.fit(nome, &an.b0, r.u3.sqrt(), rate0, s_per);
            rate0
        };
        let phi_per = if !s_per.is_finite() {
            T::infinity()
        } else {
            match nome.regime {
                Regime::Trig => xi.omega * s_per,
                Regime::Hyp => xi.omega * s_per + sig_q * T::PI - T::TWO * xi.x_shift,
            }
        };
        PhiTerm {
            q,
            phidot0: rate,
            xi,
            per: phi_per,
        }
    }
}

impl<T: Real> Rod<T> {
    /// The rod with Landau parameters (λ, tP, a) (eq. 2.15–2.17).
    ///
    /// Domain: finite inputs, |a|, |tP|, λ² ≤ [`crate::param_limit`], and a ≥ a_Min(λ, tP)
    /// (eq. 3.2, 3.7). At a = fl(a_Min), where Δ may round below zero, the rod is clamped to
    /// the helix u2 = u3 (ERRATA C6). Errors: `NotFinite`, `TooLarge`, `BelowMinimum { a_min }`.
    ///
    /// ```
    /// use elastica::{Rod, DomainError};
    /// assert!(Rod::new(0.0f32, 0.0, 0.5).is_ok());               // inflexional 2D elastica
    /// assert!(matches!(Rod::new(0.0f64, 0.0, -3.0), Err(DomainError::BelowMinimum { .. })));
    /// ```
    pub fn new(lambda: T, tp: T, a: T) -> Result<Self, DomainError> {
        let (r, q) = Self::roots_of(lambda, tp, a)?;
        Ok(Self::from_parts(lambda, tp, a, r, q))
    }

    /// The roots of [`Rod::new`] and q = 2tP − λa, without the rest of the precompute (the
    /// world rods decide from them which roots to build on).
    pub(crate) fn roots_of(lambda: T, tp: T, a: T) -> Result<(RootData<T>, T), DomainError> {
        check_inputs(lambda, tp, a)?;
        let co = crate::roots::coeffs(lambda, tp, a);
        let r = match p3_roots(&co, a) {
            RootsOutcome::Ok(r) => r,
            RootsOutcome::ComplexPair { c } => {
                let am = a_min(lambda, tp)?;
                let tol = T::c(16.0) * T::EPS * am.abs().max(T::ONE);
                if a >= am - tol && c > T::ZERO && near_helix(&co, c) {
                    helix_roots(&co, a, c)
                } else {
                    return Err(DomainError::BelowMinimum { a_min: am.to_f64() });
                }
            }
            RootsOutcome::Outside => {
                let am = a_min(lambda, tp)?;
                return Err(DomainError::BelowMinimum { a_min: am.to_f64() });
            }
        };
        Ok((r, co.q.t()))
    }

    /// Precompute from roots already known (all constructors end here).
    pub(crate) fn from_parts(lambda: T, tp: T, a: T, r: RootData<T>, q: T) -> Self {
        let sing = Sets::of(&r, q);
        let (per, an) = Periods::new(r, sing);
        let zt = ZTerm::new(&per, &an, a, sing);
        let phi = PhiTerm::new(lambda, tp, q, &per, &an, sing);
        Rod {
            lambda,
            tp,
            a,
            sing,
            per,
            zt,
            phi,
        }
    }

    /// λ, tP, a.
    pub fn params(&self) -> (T, T, T) {
        (self.lambda, self.tp, self.a)
    }

    /// The roots and their differences.
    pub fn roots(&self) -> RootData<T> {
        self.per.r
    }

    /// Exact singular-set tests.
    pub fn singular(&self) -> Singular {
        let s = self.sing;
        let f = FrameSets::of(self);
        Singular {
            straight: s.straight,
            helix: s.helix,
            homoclinic: s.homoclinic,
            axis: s.axis,
            theta_pi: f.theta_pi,
            theta_zero: f.theta_zero,
            kappa_zero: f.kappa_zero,
        }
    }

    /// Shape class by the exact tests.
    pub fn kind(&self) -> Kind {
        let s = self.sing;
        if s.straight {
            Kind::Straight
        } else if s.homoclinic {
            Kind::Homoclinic
        } else if s.helix {
            if self.per.r.v1 == T::ZERO {
                Kind::Circle
            } else {
                Kind::Helix
            }
        } else {
            Kind::General
        }
    }

    /// All constants (computes a_Min and a_Low on demand; they are not part of the
    /// positions precompute).
    pub fn constants(&self) -> Constants<T> {
        let fin = |x: T| if x.is_finite() { Some(x) } else { None };
        let (p, r) = (&self.per, &self.per.r);
        let phi_per = if self.sing.straight {
            None
        } else {
            fin(self.phi.per)
        };
        Constants {
            lambda: self.lambda,
            tp: self.tp,
            a: self.a,
            u1: r.u1,
            u2: r.u2,
            u3: r.u3,
            d21: r.d21,
            d23: r.d23,
            d31: r.d31,
            m: p.m,
            mc: p.mc,
            n: p.n,
            nc: p.nc,
            c_psi: p.c_psi,
            k_m: fin(p.k_m),
            s_per: fin(p.s_per),
            z_per: fin(self.zt.per),
            phi_per,
            a_min: a_min(self.lambda, self.tp).unwrap_or(T::nan()),
            a_low: a_low(self.lambda, self.tp).unwrap_or(T::nan()),
            singular: self.singular(),
            kind: self.kind(),
        }
    }
}

/// Whether the helix that the clamp of ERRATA C6 would build at the critical point c of f is
/// consistent to the tangent budget. On a rod |t|² = ρ̇² + (ρφ̇)² + ż² with ρ̇² = p3(u)/(4u) and
/// p3 = −f; the clamp sets ρ̇ = 0 where f(c) > 0, so its tangent has |t|² − 1 = f(c)/(4c).
/// Accept only ||t| − 1| ≈ f(c)/(8c) ≤ 32 eps (the budget of [`Rod::tangent`] at |s| ≤ 1):
/// the clamp is for a = fl(a_Min); an inaccurate a_Min must not let a clearly lower a through
/// (e.g. f32: λ = −4, tP = 4.000004, a = −2.0000017 lies 140 ulps below a_Min = −1.99997;
/// with f32's a_Min at −2.000002 the clamped helix would have ||t| − 1| = 39 eps).
fn near_helix<T: Real>(co: &Coeffs<T>, c: T) -> bool {
    let g0 = crate::roots::f_dd(co, c).t();
    g0 <= T::c(256.0) * T::EPS * c
}

/// Δ rounded below zero at a = fl(a_Min): the helix with double root c (ERRATA C6).
fn helix_roots<T: Real>(co: &Coeffs<T>, a: T, c: T) -> RootData<T> {
    let e0 = co.e0.t();
    let e2 = co.e2.t();
    // u1 from the product u1 c² = −e0, or from the sum u1 + 2c = −e2 where c is tiny against e2:
    // there c carries an absolute rounding of order eps·|e2|, so c² has lost its digits, while
    // the sum cannot cancel (|u1| ≥ |e2|/2)
    let u1 = if c.abs() < T::EPS.sqrt() * e2.abs() {
        -e2 - T::TWO * c
    } else {
        -e0 / (c * c)
    };
    let (h, l) = a.two_sum(-c);
    RootData {
        u1,
        u2: c,
        u3: c,
        d21: c - u1,
        d23: T::ZERO,
        d31: c - u1,
        v1: h + l,
    }
}
