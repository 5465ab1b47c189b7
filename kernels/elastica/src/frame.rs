//! Orientation of the cross sections (paper Sec. II D, Appendix B, ERRATA B5, B12–B16, B19,
//! B20, C2, C3, C7, C8): the Euler angles ψ, θ, φE (eq. 2.41–2.44, B1–B5), the angle ζ from
//! the Frenet normal to d1 (eq. 2.45–2.51), and the Darboux frame d1, d2, d3 (eq. 2.2–2.3).
//!
//! "Model only what a scene needs": none of this is computed by [`Rod::new`]. A
//! [`RodFrame`] is built from a `&Rod` plus K0/K3 and φE(0) ([`Rod::with_frame`]); its
//! constants are δ⁺, δ⁻, δ⁻', κ²_min, κ²(0) and B (below), the frame's exact singular sets
//! (`FrameSets`), and three theta quotients on the rod's nome (module `theta`): the
//! Cayley–Klein parameters A = cos(θ/2) e^{i(ψ+φE)/2} (zero at u = a + 2) and
//! B = sin(θ/2) e^{i(ψ−φE)/2} (zero at u = a − 2), and ζ's quotient (zero at u = tP² − λ²).
//! Evaluation at s reuses the rod's theta basis (one period reduction) and evaluates the
//! quotients there; ψ ± φE and ζ are their unwrapped arguments. The closed forms below are
//! what the quotients reproduce.
//!
//! # Closed forms (w = c_Ψ s', s = k s_per + s', |s'| ≤ s_per/2; sn, cn, dn at w)
//!
//! - z_θ = cos θ = (a − u)/2 (B1c); 1 + z_θ = (δ⁺ + (u3 − u2) sn²)/2 with δ⁺ = 2 + a − u3,
//!   1 − z_θ = (δ⁻' + (u3 − u2) cn²)/2 with δ⁻' = 2 − a + u2, so sin θ = √((1+z_θ)(1−z_θ))
//!   and θ = atan2(sin θ, z_θ) never cancel. δ⁺ and δ⁻' are refined through the exact
//!   identities p3(a ± 2) = −4(λ ± tP)² (ERRATA B14):
//!   δ⁺ (δ⁺ + u3 − u2)(δ⁺ + u3 − u1) = 4(λ + tP)², δ⁻' (δ⁻' + u3 − u2)(u2 − u1 − δ⁻') = 4(λ − tP)²,
//!   so they keep full relative accuracy as λ → ∓tP. The direct estimate of δ⁻' is
//!   (2 − a) + u2 with the exact 2 − a, or (2 − (a − u3)) − (u3 − u2) from the root differences
//!   where those terms are the smaller (a ≈ u2 ≫ 1, nearly force-free rods, where the first
//!   form's absolute error ε u2 in sin θ would turn the frame by ε |m|²).
//!   Nowhere else does the frame use a or u2 themselves: cos θ, δ⁺, δ⁻, the ψ± coefficients and
//!   characteristics come from a − u3, u3 − u2, u3 − u1 and λ ± tP.
//! - ψ⁻ = (λ − tP)/δ⁻ · s' + (λ − tP) n⁻/(3 δ⁻ c_Ψ) · sn³ R_J(cn², dn², 1, n⁻_c + n⁻ cn²)
//!   (B5a with Π(n,Ψ,m) = w + (n/3) sn³ R_J(cn², dn², 1, 1 − n sn²), DLMF 19.25.14),
//!   δ⁻ = 2 − a + u3, n⁻ = (u3 − u2)/δ⁻, n⁻_c = δ⁻'/δ⁻. The coefficient (∝ √n⁻_c as λ → tP) is
//!   folded into the Carlson form, so the ψ⁻ staircase of ERRATA C2 (n⁻ → 1) is reached
//!   continuously at s' = ±s_per/2 with no 0·∞.
//! - ψ⁺ for −1 ≤ n⁺ ≤ 0: the same form with n⁺ = −(u3 − u2)/δ⁺ (B2). For n⁺ < −1 (N = −n⁺ > 1,
//!   λ → −tP, ERRATA C3) the transformation of the characteristic (DLMF 19.21.12 with p q pairs
//!   (1 + N sn², 1 + (m/N) sn²) about z = 1) gives the exact, cancellation-free split
//!   Π(−N, Ψ, m) = sn R_C(cn² dn², (1 + N sn²)(1 + (m/N) sn²)) + (m/(3N)) sn³ R_J(cn², dn², 1, 1 + (m/N) sn²),
//!   whose first term is ERRATA C3's atan part and whose second, multiplied by
//!   C⁺ = (λ + tP)/(δ⁺ c_Ψ), has the bounded coefficient (λ + tP)/(3 c_Ψ (u3 − u1)).
//! - ψ = ψ(0) + ψ⁺ + ψ⁻ + ψ_cor, φE = φE(0) + (K0/K3 − 1) tP s + ψ⁺ − ψ⁻ + ψ_cor (2.41, B4),
//!   ψ(0) = sign(tP − (a − u3)λ/2) π/2, or 0 when sin θ(0) = 0 (2.44, B16).
//!   ψ_cor (B5b, ERRATA B14–B15) only on the exact sets: u3 = a + 2 (λ = −tP): the ψ⁺ term is
//!   dropped and (⌊s/s_per⌋ + 1)π added; u2 = a − 2 (λ = tP, a − 2 the middle root): ψ⁻
//!   dropped, (⌊s/s_per − ½⌋ + 1)π added; both add up; m = 1 keeps only the θ = π step at s = 0.
//! - ζ = ζ(0) + (K0/K3 − ½) tP s + B/(2κ²(0)) s' + B n_ζ/(6 c_Ψ κ²(0)) sn³ R_J(cn², dn², 1,
//!   n_ζc + n_ζ cn²) (+ k·ζ(s_per)), B = 2λ − (a + λ² − tP²) tP (2.49–2.50),
//!   n_ζ = (u3 − u2)/κ²(0), n_ζc = κ²_min/κ²(0), κ²_min = u2 + λ² − tP² refined by
//!   B² = (u2 − u1 − κ²_min) κ²_min κ²(0) (from p3(tP² − λ²) = −B², ERRATA B13). On the exact
//!   set B = 0 and u2 = tP² − λ² (the inflexion family, m ≠ 1), the term is dropped and
//!   ζ_cor = (⌊s/s_per − ½⌋ + 1)π added (ERRATA B13). ζ(0) is derived from φE(0): the angle
//!   from n(0) = r''(0)/κ(0) to d1(0) about t(0).
//! - Straight rods (u3 = 0, a = ±2): θ ≡ 0 or π, the frame turns about e_k at the rate
//!   (K0/K3) λ (Ω = M + (K0/K3 − 1) tP t, ERRATA B20); ψ, φE, ζ undefined (`None`).
//!
//! Angles are unreduced and continuous in s wherever they are defined; unreduced ψ, φE, ζ jump
//! by 2π between the exact sets and their neighbourhoods (ERRATA B15), the frame does not.
//! On the exact set u3 = a + 2 the paper's convention ψ(0) = 0 (sin θ(0) = 0) is used; the
//! φE(0)-parametrised frame is itself discontinuous across that set (from λ + tP → 0± it
//! tends to frames turned by ±π/2 about t(0) relative to ψ(0) = 0), because φE is measured
//! from a line of nodes that is undefined at θ = π.
//!
//! # Accuracy
//!
//! docs/accuracy.md, rows "frame", "d3_vs_tangent", "zeta", "kappa", "t_g", "energy"
//! (against an MPFR Taylor integration of d_μ' = Ω × d_μ, r'' = M × r' from the closed-form
//! state at s = 0, host-tests `mp_frame`; regenerated by `bash scripts/accuracy.sh`). Budget:
//! 64 eps · max(1, |s|) for the rows of d1, d2, d3.
use crate::eval::Phase;
use crate::rod::Rod;
use crate::theta::{Cplx, Kind as QKind, Quotient, Shift, Zero};
use elastica_real::Dd;
use elastica_real::Real;

/// Why [`Rod::with_frame`] refused its inputs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum FrameError {
    /// K0/K3 or φE(0) is NaN or infinite.
    NotFinite,
    /// K0/K3 ≤ 0 (a stiffness ratio is positive).
    NonPositiveStiffness,
}

impl core::fmt::Display for FrameError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            FrameError::NotFinite => f.write_str("K0/K3 or phi_E(0) is NaN or infinite"),
            FrameError::NonPositiveStiffness => f.write_str("K0/K3 must be > 0"),
        }
    }
}

impl core::error::Error for FrameError {}

/// The Darboux frame's constants for one rod (see the module docs for the formulas).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameConstants<T> {
    /// K0/K3 (bending over twisting rigidity).
    pub k0k3: T,
    /// φE(0).
    pub phi_e0: T,
    /// ψ(0) (eq. 2.44, ERRATA B16); `None` on a straight rod.
    pub psi0: Option<T>,
    /// ζ(0), derived from φE(0) (angle from n(0) to d1(0)); `None` on a straight rod.
    pub zeta0: Option<T>,
    /// θ(0) = arccos((a − u3)/2).
    pub theta0: T,
    /// n⁺ = −(u3 − u2)/(2 + a − u3) (B2); `None` where 2 + a − u3 = 0 (λ = −tP) or straight.
    pub n_plus: Option<T>,
    /// n⁻ = (u3 − u2)/(2 − a + u3) (B2); `None` on a straight rod.
    pub n_minus: Option<T>,
    /// n_ζ = (u3 − u2)/κ²(0) (2.50); `None` on a straight rod.
    pub n_zeta: Option<T>,
    /// Twist density Ω_t = (K0/K3) tP (ERRATA B19).
    pub twist: T,
    /// ψ(s + s_per) − ψ(s) (None for infinite period or straight rods).
    pub psi_per: Option<T>,
    /// φE(s + s_per) − φE(s).
    pub phi_e_per: Option<T>,
    /// ζ(s + s_per) − ζ(s).
    pub zeta_per: Option<T>,
}

/// A rod together with its cross-section orientation: K0/K3, φE(0), and the frame constants.
///
/// Built by [`Rod::with_frame`]; a positions-only [`Rod`] never computes any of this.
///
/// ```
/// use elastica::Rod;
/// let rod = Rod::new(0.3f64, 0.2, 1.5).unwrap();
/// let fr = rod.with_frame(1.3, 0.0).unwrap();
/// let o = fr.orientation(2.0).unwrap();
/// let t = rod.tangent(2.0).unwrap();
/// // d3 is the unit tangent (eq. 2.1)
/// for i in 0..3 { assert!((o.d[2][i] - t[i]).abs() < 1e-14); }
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RodFrame<T> {
    pub(crate) rod: Rod<T>,
    pub(crate) k0k3: T,
    pub(crate) phi_e0: T,
    /// ψ(0) (0 when sin θ(0) = 0).
    pub(crate) psi0: T,
    /// B = 2λ − (a + λ² − tP²)tP (eq. 2.50; 0 on a straight rod), for the torsion and ζ; 0 on
    /// the frames for positions and orientations only ([`Rod::frame_unfitted`]).
    pub(crate) b: T,
    /// δ⁺ = 2 + a − u3 (refined).
    pub(crate) dplus: T,
    /// δ⁻' = 2 − a + u2 (refined).
    pub(crate) dminus_p: T,
    /// (K0/K3 − ½) tP: the linear rate of ζ beyond its quotient's argument.
    pub(crate) zeta_rate: T,
    /// δ⁻ = 2 − a + u3 (from the roots, or from a world state).
    pub(crate) dminus: T,
    /// λ − tP (from the parameters, or from a world state, where θ ≈ 0 makes the frame's
    /// rate (λ − tP)/δ⁻ a ratio of two small numbers).
    pub(crate) lam_minus_tp: T,
    /// The Cayley–Klein parameters as theta quotients (module `theta`):
    /// A = cos(θ/2) e^{i(ψ+φE)/2} (kind S, zero at u = a + 2), B = sin(θ/2) e^{i(ψ−φE)/2}
    /// (kind C, zero at u = a − 2).
    pub(crate) qa: Quotient<T>,
    pub(crate) qb: Quotient<T>,
    /// ζ's constants; `None` on a frame made for positions and orientations only (the world
    /// rods' frames, which never ask for ζ, κ or the frame constants): they are then made
    /// from the frame's other constants where asked ([`RodFrame::zeta_setup`]).
    pub(crate) zeta: Option<Zeta<T>>,
}

/// ζ's constants (eq. 2.47–2.51, ERRATA B13): ζ(0), κ²_min, κ²(0) and ζ's quotient.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Zeta<T> {
    pub(crate) zeta0: T,
    /// κ²_min = u2 + λ² − tP² (refined).
    pub(crate) k2min: T,
    /// κ²(0) = κ²_min + u3 − u2.
    pub(crate) k20: T,
    /// ζ's quotient (kind C, zero at u = tP² − λ², where κ² = 0): ζ = ζ(0) + (K0/K3 − ½)tP s
    /// + (its unwrapped argument from s = 0) (eq. 2.49–2.50).
    pub(crate) qz: Quotient<T>,
    /// B = 0 off the κ = 0 set: ζ = ζ(0) + (K0/K3 − ½)tP s exactly.
    pub(crate) zeta_linear: bool,
}

/// The orientation at one s.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Orientation<T> {
    /// Arc length.
    pub s: T,
    /// Precession ψ (unreduced); `None` where θ is 0 or π (only ψ ± φE is defined there) and on
    /// straight rods.
    pub psi: Option<T>,
    /// Nutation θ ∈ [0, π] (2.41b).
    pub theta: T,
    /// Proper rotation φE (unreduced); `None` where ψ is.
    pub phi_e: Option<T>,
    /// Rows d1, d2, d3 in (e_i, e_j, e_k): the matrix E of eq. 2.3 (d3 = unit tangent).
    pub d: [[T; 3]; 3],
}

/// The frame's exact singular sets: θ reaches π (u3 = a + 2 ⇔ λ = −tP), θ reaches 0
/// (u2 = a − 2 ⇔ λ = tP with a − 2 the middle root), κ reaches 0 (B = 2λ − (a + λ² − tP²)tP = 0
/// and u2 = tP² − λ², ERRATA B13). Exact tests on the rod's inputs and roots, made only when a
/// frame (or [`Rod::singular`]) asks.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub(crate) struct FrameSets {
    pub(crate) theta_pi: bool,
    pub(crate) theta_zero: bool,
    pub(crate) kappa_zero: bool,
}

impl FrameSets {
    /// The sets of `rod`.
    pub(crate) fn of<T: Real>(rod: &Rod<T>) -> Self {
        Self::with_b(rod, b_dd(rod.lambda, rod.tp, rod.a))
    }

    /// The sets of `rod`, with B = 2λ − (a + λ² − tP²)tP already in double-word.
    fn with_b<T: Real>(rod: &Rod<T>, b: Dd<T>) -> Self {
        let (theta_pi, theta_zero) = Self::theta(rod);
        FrameSets {
            theta_pi,
            theta_zero,
            kappa_zero: Self::kappa_zero(rod, b),
        }
    }

    /// θ = π and θ = 0 (the sets δ⁺ and δ⁻' need; no B).
    fn theta<T: Real>(rod: &Rod<T>) -> (bool, bool) {
        let (lambda, tp, a) = (rod.lambda, rod.tp, rod.a);
        let r = &rod.per.r;
        let straight = rod.sing.straight;
        let theta_pi = !straight && lambda == -tp;
        let theta_zero = !straight && lambda == tp && {
            let am2 = a - T::TWO;
            (am2 - r.u2).abs() <= (am2 - r.u1).abs()
        };
        (theta_pi, theta_zero)
    }

    /// κ = 0: B = 0 and u2 = tP² − λ² (to rounding).
    fn kappa_zero<T: Real>(rod: &Rod<T>, b: Dd<T>) -> bool {
        let (lambda, tp) = (rod.lambda, rod.tp);
        let r = &rod.per.r;
        let k2min = r.u2 + (lambda - tp) * (lambda + tp);
        b.is_zero() && k2min.abs() <= T::c(8.0) * T::EPS * (r.u2 + lambda * lambda + tp * tp)
    }
}

/// B = 2λ − (a + λ² − tP²)tP (eq. 2.50) in double-word: exactly zero on the inflexion family.
fn b_dd<T: Real>(lambda: T, tp: T, a: T) -> Dd<T> {
    Dd::new(a)
        .add(Dd::prod(lambda, lambda))
        .add(Dd::prod(tp, tp).neg())
        .mul_t(tp)
        .neg()
        .add_t(T::TWO * lambda)
}

/// Refine a small positive root δ of δ (δ + g1)(g2 ∓ δ) = c4 (c4 = 4c²) from a direct
/// estimate: two fixed-point steps δ ← c4/((δ + g1)(g2 + sgn·δ)), contracting where δ is small
/// against g1 and g2 (used only there).
fn refine<T: Real>(direct: T, c4: T, g1: T, g2: T, plus: bool) -> T {
    let z = T::ZERO;
    let quarter = T::c(0.25);
    let mut d = if direct > z { direct } else { z };
    let limit = quarter * g1.min(g2);
    if !(d < limit && g1 > z && g2 > z) {
        return d;
    }
    // the fixed point contracts by d/(d + g1) < 1 near the root; an iterate that leaves
    // [0, limit) (a `direct` far from the root, e.g. 0 where g1 = d23 underflows towards 0
    // on near-straight helices) is not trusted and the last accepted value is kept
    for _ in 0..2 {
        let den = if plus {
            (d + g1) * (g2 + d)
        } else {
            (d + g1) * (g2 - d)
        };
        if !(den > z) {
            break;
        }
        let next = c4 / den;
        if !(next >= z && next < limit) {
            break;
        }
        d = next;
    }
    d
}

impl<T: Real> Rod<T> {
    /// The rod with its cross-section orientation: stiffness ratio K0/K3 (bending over
    /// twisting rigidity, > 0) and the reference angle φE(0) of the Darboux frame (paper
    /// Sec. II D; ζ(0) follows from it).
    ///
    /// Cost: a few divisions and square roots, three theta quotients fitted (one R_F for each
    /// quotient's zero, module `theta`), one sin_cos; nothing for rods that never ask.
    ///
    /// Errors: [`FrameError::NotFinite`], [`FrameError::NonPositiveStiffness`].
    ///
    /// ```
    /// let rod = elastica::Rod::new(0.25f64, 0.5, 1.1875).unwrap(); // 3D inflexion family
    /// let fr = rod.with_frame(1.0, 0.0).unwrap();
    /// assert!(fr.zeta(0.0).unwrap().is_some());
    /// assert!(rod.with_frame(-1.0, 0.0).is_err());
    /// ```
    pub fn with_frame(&self, k0k3: T, phi_e0: T) -> Result<RodFrame<T>, FrameError> {
        Self::frame_inputs(k0k3, phi_e0)?;
        let mut fr = RodFrame::build(self, k0k3, phi_e0);
        fr.fit_quotients();
        let (zt, b) = fr.zeta_and_b();
        fr.b = b;
        fr.zeta = Some(zt);
        Ok(fr)
    }

    /// The frame for positions and orientations only (the world rods; inputs checked by
    /// [`Rod::frame_inputs`]): the constants of
    /// [`Rod::with_frame`] without ζ's (made where asked, [`RodFrame::zeta_setup`]) and with the
    /// A and B quotients not yet fitted: the caller may replace δ⁻, δ⁻', λ − tP and ψ(0) first,
    /// then calls [`RodFrame::fit_quotients`].
    /// K0/K3 and φE(0) as [`Rod::with_frame`] checks them.
    pub(crate) fn frame_inputs(k0k3: T, phi_e0: T) -> Result<(), FrameError> {
        if !(k0k3.is_finite() && phi_e0.is_finite()) {
            return Err(FrameError::NotFinite);
        }
        if !(k0k3 > T::ZERO) {
            return Err(FrameError::NonPositiveStiffness);
        }
        Ok(())
    }

    /// [`Rod::frame_unfitted`] on inputs that passed [`Rod::frame_inputs`].
    pub(crate) fn frame_unfitted(&self, k0k3: T, phi_e0: T) -> RodFrame<T> {
        RodFrame::build(self, k0k3, phi_e0)
    }
}

/// The shift of a C-kind quotient's zero c ∈ [u1, u2] (ζ's and B's) from its gaps
/// e1 = u2 − c and e2 = u3 − c: c − u1 = prod/(e1 e2), with prod = (c − u1) e1 e2 known
/// exactly, where c is nearer u1 than u2 (e1 > (u2 − u1)/2, so the difference would cancel),
/// else (u2 − u1) − e1.
fn c_shift<T: Real>(e1: T, e2: T, prod: T, d21: T) -> Shift<T> {
    let z = T::ZERO;
    let e3 = if e1 > d21 * T::HALF && e1 > z && e2 > z {
        prod / (e1 * e2)
    } else {
        d21 - e1
    };
    Shift { e1, e2, e3 }
}

impl<T: Real> RodFrame<T> {
    /// The constants δ⁺, δ⁻', δ⁻, λ − tP and ψ(0); the quotients A and B are left to
    /// [`RodFrame::fit_quotients`] (until then blank), ζ's constants to
    /// [`RodFrame::zeta_setup`].
    /// (The rod by reference: its one copy is the one into the frame.)
    fn build(rod: &Rod<T>, k0k3: T, phi_e0: T) -> Self {
        let z = T::ZERO;
        let one = T::ONE;
        let two = T::TWO;
        let four = T::c(4.0);
        let (lambda, tp, a) = (rod.lambda, rod.tp, rod.a);
        let r = rod.per.r;
        let straight = rod.sing.straight;
        let mut fr = RodFrame {
            rod: *rod,
            k0k3,
            phi_e0,
            psi0: z,
            b: z,
            dplus: z,
            dminus_p: z,
            zeta_rate: (k0k3 - T::HALF) * tp,
            dminus: T::TWO - r.v1,
            lam_minus_tp: lambda - tp,
            qa: Quotient::blank(),
            qb: Quotient::blank(),
            zeta: None,
        };
        if straight {
            return fr;
        }
        let (theta_pi, theta_zero) = FrameSets::theta(&fr.rod);
        // δ⁺ = 2 + a − u3 (c − u3 of the A quotient), refined through
        // δ⁺(δ⁺ + d23)(δ⁺ + d31) = 4(λ + tP)² (p3(a + 2) = −4(λ + tP)², ERRATA B14)
        let cp = lambda + tp;
        let dplus = if theta_pi || cp == z {
            z
        } else {
            refine(two + r.v1, four * cp * cp, r.d23, r.d31, true)
        };
        fr.dplus = dplus;
        // δ⁻′ = 2 − a + u2 (u2 − c of the B quotient), refined through
        // δ⁻′(δ⁻′ + d23)(d21 − δ⁻′) = 4(λ − tP)² (p3(a − 2) = −4(λ − tP)²)
        let cm = lambda - tp;
        let dminus = two - r.v1; // 2 − a + u3 ≥ 2 − a + u2 ≥ 0
        let dminus_p = if theta_zero {
            z
        } else if cm == z {
            // λ = tP: a − 2 is a root; not the middle one, so it is u1 and δ⁻' = u2 − u1
            r.d21
        } else {
            // 2 − a + u2 from the smaller terms: with the exact 2 − a (terms |a| + u2), or as
            // (2 − (a − u3)) − (u3 − u2) from the root differences (terms 2 + |a − u3| + u3 − u2)
            // where u2 ≈ a ≫ 1 (nearly force-free rods: 2 − a + u2 = O(1) from a ≈ u2 ≈ |m|²);
            // where the second form cancels (δ⁻' ≪ u3 − u2) the refinement restores it
            let by_roots = two + r.v1.abs() + r.d23;
            let direct = if by_roots < a.abs() + r.u2 {
                dminus - r.d23
            } else {
                Dd::new(two).add_t(-a).add_t(r.u2).t()
            };
            refine(direct, four * cm * cm, r.d23, r.d21, false)
        };
        fr.dminus_p = dminus_p;
        // ψ(0) (2.44, B16)
        let sin_theta0 = Self::sin_theta(dplus, dminus_p, r.d23, z, one);
        fr.psi0 = if sin_theta0 == z {
            z
        } else {
            let g = cp - dplus * lambda * T::HALF; // tP − (a − u3)λ/2
            if g < z {
                -T::FRAC_PI_2
            } else {
                T::FRAC_PI_2
            }
        };
        // δ⁻ = δ⁻′ + d23 (both ≥ 0: no cancellation; 2 − (a − u3) loses δ⁻ near θ(0) = 0)
        fr.dminus = fr.dminus_p + r.d23;
        fr
    }

    /// ζ's constants (2.47–2.51; ERRATA B13) from the rod, δ⁺, δ⁻', ψ(0) and φE(0): B, κ²_min
    /// (refined), κ²(0), ζ(0) from the frame at s = 0, and ζ's quotient. On a straight rod the
    /// zeros of [`Rod::with_frame`] (ζ is undefined there).
    pub(crate) fn zeta_setup(&self) -> Zeta<T> {
        self.zeta_and_b().0
    }

    /// [`RodFrame::zeta_setup`] and B (0 on a straight rod).
    fn zeta_and_b(&self) -> (Zeta<T>, T) {
        let z = T::ZERO;
        let one = T::ONE;
        let rod = &self.rod;
        let (lambda, tp, a) = (rod.lambda, rod.tp, rod.a);
        let r = rod.per.r;
        let mut zt = Zeta {
            zeta0: z,
            k2min: z,
            k20: z,
            qz: rod.phi.xi,
            zeta_linear: false,
        };
        if rod.sing.straight {
            return (zt, z);
        }
        // B = 2λ − (a + λ² − tP²)tP and κ²_min = u2 + λ² − tP² (u2 − c of the ζ quotient,
        // c = tP² − λ²), refined through B² = (d21 − κ²_min) κ²_min (κ²_min + d23)
        // (p3(tP² − λ²) = −B²)
        let bdd = b_dd(lambda, tp, a);
        let kappa_zero = FrameSets::kappa_zero(rod, bdd);
        let b = bdd.t();
        let k2min = if kappa_zero {
            z
        } else {
            let direct = Dd::prod(lambda, lambda)
                .sub(Dd::prod(tp, tp))
                .add_t(r.u2)
                .t();
            if b == z {
                // tP² − λ² is a root other than u2: u1 (κ²_min = u2 − u1) or u3 = u2
                if (direct - r.d21).abs() <= direct.abs() {
                    r.d21
                } else {
                    direct.max(z)
                }
            } else {
                refine(direct, b * b, r.d23, r.d21, false)
            }
        };
        zt.k2min = k2min;
        zt.k20 = k2min + r.d23;
        // B = 0 off the κ = 0 set: no Π term, ζ is exactly linear (ERRATA B12, B13)
        zt.zeta_linear = b == z && !kappa_zero;
        // ζ(0) from the frame at s = 0
        let sin_theta0 = Self::sin_theta(self.dplus, self.dminus_p, r.d23, z, one);
        let zt0 = r.v1 * T::HALF;
        let d = Self::euler_matrix(self.psi0, zt0, sin_theta0, self.phi_e0);
        let [d1, _, t0] = d;
        // r''(0) = M(0) × t(0), M(0) = (0, √u3, λ), t(0) = (0, t_y, t_z): along e_i
        let [_, ty, tz] = t0;
        let rx = r.u3.sqrt() * tz - lambda * ty;
        let nx = if rx > z { one } else { -one };
        // n = (nx, 0, 0), b = t × n = (0, tz nx, −ty nx)
        let [d1x, d1y, d1z] = d1;
        let dn = d1x * nx;
        let db = (d1y * tz - d1z * ty) * nx;
        zt.zeta0 = db.atan2(dn);
        // ζ: c = tP² − λ² ∈ [u1, u2] (u2 − c = κ²_min, u3 − c = κ²(0), c − u1 from
        // (c − u1) κ²_min κ²(0) = B² where c is nearer u1 than u2); the rate of its argument at
        // s = 0 is the Π term's, B/(2κ²(0)) (eq. 2.49); its argument is counted from s = 0
        let nome = &rod.per.nome;
        let b0 = nome.basis_zero();
        let gaps = (r.d21, r.d23, r.d31);
        let sgn = |x: T| if x < z { -one } else { one };
        let (k2m, k20) = (zt.k2min, zt.k20);
        let bq = b;
        let zz = Zero::new(
            QKind::C,
            &c_shift(k2m, k20, bq * bq, r.d21),
            gaps,
            rod.per.m,
            nome.kp,
        );
        let mut qz = Quotient::new(nome, QKind::C, zz, sgn(bq));
        let rate_z = if k20 > z { bq / (T::TWO * k20) } else { z };
        let (nz, _) = qz.fit(nome, &b0, one, rate_z, rod.per.s_per);
        qz.set_phase(-nz.arg());
        zt.qz = qz;
        (zt, b)
    }

    /// ζ's constants: the stored ones, or made now ([`RodFrame::zeta_setup`]).
    fn with_zeta<R>(&self, f: impl FnOnce(&Zeta<T>) -> R) -> R {
        match &self.zeta {
            Some(zt) => f(zt),
            None => f(&self.zeta_setup()),
        }
    }

    /// The theta quotients A and B from δ⁺, δ⁻, δ⁻′, ψ(0) and φE(0) (the world rods may
    /// replace those from a state first).
    pub(crate) fn fit_quotients(&mut self) {
        let z = T::ZERO;
        let one = T::ONE;
        let rod = &self.rod;
        if rod.sing.straight {
            return;
        }
        let r = rod.per.r;
        let nome = &rod.per.nome;
        let (lambda, tp) = (rod.lambda, rod.tp);
        let gaps = (r.d21, r.d23, r.d31);
        let half_rate = (self.k0k3 - one) * tp * T::HALF;
        let sgn = |x: T| if x < z { -one } else { one };
        let (b0, bk) = (nome.basis_zero(), nome.basis_k());
        // A: c = a + 2 ≥ u3 (c − u3 = δ⁺, c − u2 = δ⁺ + d23, c − u1 = δ⁺ + d31)
        let dp = self.dplus;
        let za = Zero::new(
            QKind::S,
            &Shift {
                e1: dp,
                e2: dp + r.d23,
                e3: dp + r.d31,
            },
            gaps,
            rod.per.m,
            nome.kp,
        );
        let cp = lambda + tp;
        self.qa.init(nome, QKind::S, za, sgn(cp));
        let qa = &mut self.qa;
        // |A| is largest at w = K: cos²(θ/2) = (δ⁺ + d23)/4, (ψ + φE)′/2 = ½(K0/K3 − 1)tP
        // + (λ + tP)/(δ⁺ + d23) (B1a with 1 + z_θ = (δ⁺ + d23)/2)
        let ek = dp + r.d23;
        let rate_a = if ek > z {
            half_rate + cp / ek
        } else {
            half_rate
        };
        qa.fit(
            nome,
            &bk,
            (ek * T::c(0.25)).max(z).sqrt(),
            rate_a,
            rod.per.s_per,
        );
        let chi_a = (self.psi0 + self.phi_e0) * T::HALF;
        let (na, dna) = qa.numerator(nome, &b0);
        // N_A(0) is real (a θ1 quotient on the imaginary axis): its rounding noise in Im must
        // not pick the phase; on the exact set (y = 0) it is 0 itself
        let pa = if za.y > z {
            chi_a - Cplx::new(na.re, z).arg()
        } else {
            // θ(0) = π exactly: A leaves 0 along N′(0), with the phase of the ψ_cor
            // staircase (ψ + φE jumps by 2π at s = 0⁺, ERRATA B5b, B15)
            chi_a + T::PI - dna.arg()
        };
        qa.set_phase(pa);
        // B: c = a − 2 ∈ [u1, u2] (u2 − c = δ⁻′, u3 − c = δ⁻, c − u1 from
        // (c − u1) δ⁻′ δ⁻ = 4(λ − tP)² where c is nearer u1 than u2, p3(a − 2) = −4(λ − tP)²)
        let dmp = self.dminus_p;
        let dm = self.dminus;
        let cm = self.lam_minus_tp;
        let zb = Zero::new(
            QKind::C,
            &c_shift(dmp, dm, T::c(4.0) * cm * cm, r.d21),
            gaps,
            rod.per.m,
            nome.kp,
        );
        self.qb.init(nome, QKind::C, zb, sgn(cm));
        let qb = &mut self.qb;
        // |B| is largest at s = 0: sin²(θ0/2) = δ⁻/4, (ψ − φE)′/2 = −½(K0/K3 − 1)tP + (λ − tP)/δ⁻
        let rate_b = if dm > z {
            -half_rate + cm / dm
        } else {
            -half_rate
        };
        let (nb, _) = qb.fit(
            nome,
            &b0,
            (dm * T::c(0.25)).max(z).sqrt(),
            rate_b,
            rod.per.s_per,
        );
        let chi_b = (self.psi0 - self.phi_e0) * T::HALF;
        qb.set_phase(chi_b - nb.arg());
    }

    /// Position and section frame (rows d1, d2, d3) at s from one theta basis.
    ///
    /// Errors: `NotFinite` for NaN or infinite s.
    ///
    /// ```
    /// let rod = elastica::Rod::new(0.3f64, 0.2, 1.5).unwrap();
    /// let fr = rod.with_frame(1.3, 0.0).unwrap();
    /// let (p, d) = fr.position_frame(2.0).unwrap();
    /// assert_eq!(p, rod.position(2.0).unwrap());
    /// assert_eq!(d, fr.frame(2.0).unwrap());
    /// ```
    pub fn position_frame(&self, s: T) -> Result<([T; 3], [[T; 3]; 3]), crate::EvalError> {
        if !s.is_finite() {
            return Err(crate::EvalError::NotFinite);
        }
        let rod = &self.rod;
        if rod.sing.straight {
            return Ok((rod.position_theta(s), self.orientation_straight(s).d));
        }
        let (k, s_red) = rod.reduce(s);
        let (b, den) = rod.theta_point(s_red);
        let (xi, _, z) = rod.xi_z(k, s_red, &b, &den, false);
        let (a, _) = self.qa.eval(&rod.per.nome, &b, &den, s_red, k, false);
        let (bq, _) = self.qb.eval(&rod.per.nome, &b, &den, s_red, k, false);
        Ok(([xi.re, xi.im, z], Self::frame_from_ck(a, bq)))
    }

    /// d1, d2, d3 (rows, in (e_i, e_j, e_k)) from the unit quaternion (w, x, y, z) =
    /// (Re A, −Im B, Re B, Im A) of R = R_z(ψ) R_y(θ) R_z(φE) (eq. 2.3), normalised.
    #[inline]
    pub(crate) fn frame_from_ck(a: Cplx<T>, b: Cplx<T>) -> [[T; 3]; 3] {
        let (w, x, y, z) = (a.re, -b.im, b.re, a.im);
        let n2 = w * w + x * x + y * y + z * z;
        let s2 = T::TWO / n2;
        let (xx, yy, zz) = (x * x * s2, y * y * s2, z * z * s2);
        let (xy, xz, yz) = (x * y * s2, x * z * s2, y * z * s2);
        let (wx, wy, wz) = (w * x * s2, w * y * s2, w * z * s2);
        let one = T::ONE;
        [
            [one - (yy + zz), xy + wz, xz - wy],
            [xy - wz, one - (xx + zz), yz + wx],
            [xz + wy, yz - wx, one - (xx + yy)],
        ]
    }

    /// sin θ = √((1 + z_θ)(1 − z_θ)), 2(1 + z_θ) = δ⁺ + d23 sn², 2(1 − z_θ) = δ⁻' + d23 cn².
    #[inline]
    fn sin_theta(dplus: T, dminus_p: T, d23: T, sn2: T, cn2: T) -> T {
        let p = (dplus + d23 * sn2) * T::HALF;
        let m = (dminus_p + d23 * cn2) * T::HALF;
        let q = p * m;
        if q > T::ZERO {
            q.sqrt()
        } else {
            T::ZERO
        }
    }

    /// E(ψ, θ, φ) of eq. 2.3 from ψ, cos θ, sin θ, φ.
    pub(crate) fn euler_matrix(psi: T, ct: T, st: T, phi: T) -> [[T; 3]; 3] {
        let (sp, cp) = psi.sin_cos();
        let (sf, cf) = phi.sin_cos();
        [
            [cp * ct * cf - sp * sf, sp * ct * cf + cp * sf, -st * cf],
            [-cp * ct * sf - sp * cf, -sp * ct * sf + cp * cf, st * sf],
            [cp * st, sp * st, ct],
        ]
    }

    /// The rod.
    pub fn rod(&self) -> &Rod<T> {
        &self.rod
    }

    /// K0/K3.
    pub fn k0k3(&self) -> T {
        self.k0k3
    }

    /// The frame constants.
    pub fn constants(&self) -> FrameConstants<T> {
        let rod = &self.rod;
        let straight = rod.sing.straight;
        let periodic = !straight && !rod.sing.homoclinic && rod.per.s_per.is_finite();
        let opt = |b: bool, x: T| if b { Some(x) } else { None };
        let dminus = T::TWO - rod.per.r.v1;
        let st = Self::sin_theta(self.dplus, self.dminus_p, rod.per.r.d23, T::ZERO, T::ONE);
        let ct = rod.per.r.v1 * T::HALF;
        let (zeta0, k20, zeta_q) = self.with_zeta(|zt| {
            let q = if zt.zeta_linear {
                T::ZERO
            } else {
                zt.qz.per_unwrapped
            };
            (zt.zeta0, zt.k20, q)
        });
        FrameConstants {
            k0k3: self.k0k3,
            phi_e0: self.phi_e0,
            psi0: opt(!straight, self.psi0),
            zeta0: opt(!straight, zeta0),
            theta0: if straight {
                if rod.a > T::ZERO {
                    T::ZERO
                } else {
                    T::PI
                }
            } else {
                st.atan2(ct)
            },
            n_plus: opt(
                !straight && self.dplus > T::ZERO,
                -rod.per.r.d23 / self.dplus,
            ),
            n_minus: opt(!straight && dminus > T::ZERO, rod.per.r.d23 / dminus),
            n_zeta: opt(!straight && k20 > T::ZERO, rod.per.r.d23 / k20),
            twist: self.k0k3 * rod.tp,
            psi_per: opt(periodic, self.qa.per_unwrapped + self.qb.per_unwrapped),
            phi_e_per: opt(periodic, self.qa.per_unwrapped - self.qb.per_unwrapped),
            zeta_per: opt(periodic, self.zeta_rate * rod.per.s_per + zeta_q),
        }
    }

    /// Orientation (ψ, θ, φE and the matrix with rows d1, d2, d3) at s.
    ///
    /// The frame comes from the Cayley–Klein parameters A = cos(θ/2) e^{i(ψ+φE)/2} and
    /// B = sin(θ/2) e^{i(ψ−φE)/2}, each a theta quotient C e^{iΩs} N/D (module `theta`);
    /// ψ ± φE are their unwrapped arguments (eq. 2.41 with ψ_cor, ERRATA B5b, B15).
    ///
    /// Errors: `NotFinite` for NaN or infinite s.
    pub fn orientation(&self, s: T) -> Result<Orientation<T>, crate::EvalError> {
        if !s.is_finite() {
            return Err(crate::EvalError::NotFinite);
        }
        Ok(self.orientation_theta(s, true))
    }

    /// The section frame at s: rows d1, d2, d3 in (e_i, e_j, e_k) (eq. 2.2–2.3), without the
    /// Euler angles (the fast path: one basis, two quotients, no `atan2`).
    ///
    /// ```
    /// let rod = elastica::Rod::new(0.3f64, 0.2, 1.5).unwrap();
    /// let fr = rod.with_frame(1.3, 0.0).unwrap();
    /// let d = fr.frame(2.0).unwrap();
    /// let t = rod.tangent(2.0).unwrap();
    /// for i in 0..3 { assert!((d[2][i] - t[i]).abs() < 1e-14); }
    /// ```
    pub fn frame(&self, s: T) -> Result<[[T; 3]; 3], crate::EvalError> {
        if !s.is_finite() {
            return Err(crate::EvalError::NotFinite);
        }
        Ok(self.orientation_theta(s, false).d)
    }

    /// Orientation from a phase already computed by [`Rod::phase`] at the same s (the phase
    /// is not needed by the theta path; kept for callers that have one).
    pub fn orientation_phase(&self, s: T, _ph: &Phase<T>) -> Orientation<T> {
        self.orientation_theta(s, true)
    }

    /// The straight rod's frame: θ ≡ 0 (a = 2) or π (a = −2), turning about e_k at (K0/K3)λ.
    fn orientation_straight(&self, s: T) -> Orientation<T> {
        let rod = &self.rod;
        let z = T::ZERO;
        let up = rod.a > z;
        let alpha = self.k0k3 * rod.lambda * s;
        let (ct, phi) = if up {
            (T::ONE, self.phi_e0 + alpha)
        } else {
            (-T::ONE, self.phi_e0 - alpha)
        };
        Orientation {
            s,
            psi: None,
            theta: if up { z } else { T::PI },
            phi_e: None,
            d: Self::euler_matrix(z, ct, z, phi),
        }
    }

    /// The orientation by the theta quotients; `angles`: also ψ and φE (two `atan2`).
    pub(crate) fn orientation_theta(&self, s: T, angles: bool) -> Orientation<T> {
        let rod = &self.rod;
        let z = T::ZERO;
        if rod.sing.straight {
            return self.orientation_straight(s);
        }
        let (k, s_red) = rod.reduce(s);
        let (b, den) = rod.theta_point(s_red);
        let (a, _) = self.qa.eval(&rod.per.nome, &b, &den, s_red, k, false);
        let (bq, _) = self.qb.eval(&rod.per.nome, &b, &den, s_red, k, false);
        let d = Self::frame_from_ck(a, bq);
        let (a2, b2) = (a.norm2(), bq.norm2());
        let st = T::TWO * (a2 * b2).sqrt();
        let theta = st.atan2(a2 - b2);
        let (psi, phi_e) = if angles && st > z {
            let pa = self.qa.arg_unwrapped(&rod.per.nome, &b, s_red, k);
            let pb = self.qb.arg_unwrapped(&rod.per.nome, &b, s_red, k);
            (Some(pa + pb), Some(pa - pb))
        } else {
            (None, None)
        };
        Orientation {
            s,
            psi,
            theta,
            phi_e,
            d,
        }
    }

    /// Orientations at the given arc lengths into `out` (`out.len() ≥ s.len()`; no
    /// allocation). Errors: `LengthMismatch`, `NotFinite` (nothing is written then).
    pub fn orientations_into(
        &self,
        s: &[T],
        out: &mut [Orientation<T>],
    ) -> Result<(), crate::EvalError> {
        if out.len() < s.len() {
            return Err(crate::EvalError::LengthMismatch);
        }
        if s.iter().any(|x| !x.is_finite()) {
            return Err(crate::EvalError::NotFinite);
        }
        for (si, o) in s.iter().zip(out.iter_mut()) {
            let ph = self.rod.phase_unchecked(*si);
            *o = self.orientation_phase(*si, &ph);
        }
        Ok(())
    }

    /// ζ(s), the angle from the Frenet normal n to d1 about t (eq. 2.49 with ERRATA B13);
    /// `None` where κ(s) = 0 (inflexion point, straight rod).
    pub fn zeta(&self, s: T) -> Result<Option<T>, crate::EvalError> {
        let ph = self.rod.phase(s)?;
        Ok(self.zeta_phase(&ph))
    }

    /// κ²(s) = κ²_min + (u3 − u2) cn² (2.48 without cancellation).
    pub(crate) fn kappa2_phase(&self, ph: &Phase<T>) -> T {
        if self.rod.sing.straight {
            return T::ZERO;
        }
        self.with_zeta(|zt| self.kappa2_zeta(zt, ph))
    }

    /// κ²(s) from ζ's constants.
    fn kappa2_zeta(&self, zt: &Zeta<T>, ph: &Phase<T>) -> T {
        zt.k2min + self.rod.per.r.d23 * ph.cn * ph.cn
    }

    /// ζ from a phase.
    pub fn zeta_phase(&self, ph: &Phase<T>) -> Option<T> {
        if self.rod.sing.straight {
            return None;
        }
        self.with_zeta(|zt| {
            if !(self.kappa2_zeta(zt, ph) > T::ZERO) {
                return None;
            }
            let s = if ph.k != T::ZERO {
                ph.k * self.rod.per.s_per + ph.s_red
            } else {
                ph.s_red
            };
            let lin = zt.zeta0 + self.zeta_rate * s;
            if zt.zeta_linear {
                return Some(lin);
            }
            let rod = &self.rod;
            let (b, _) = rod.theta_point(ph.s_red);
            Some(lin + zt.qz.arg_unwrapped(&rod.per.nome, &b, ph.s_red, ph.k))
        })
    }
}

impl<T: crate::GlamReal> RodFrame<T> {
    /// The frame at s as a glam rotation matrix whose columns are d1, d2, d3 (so it maps the
    /// body axes to (e_i, e_j, e_k)): `Mat3` for f32, `DMat3` for f64.
    ///
    /// ```
    /// let fr = elastica::Rod::new(0.3f32, 0.2, 1.5).unwrap().with_frame(1.0, 0.0).unwrap();
    /// let m: glam::Mat3 = fr.frame_mat3(1.0).unwrap();
    /// assert!((m.determinant() - 1.0).abs() < 1e-5);
    /// ```
    pub fn frame_mat3(&self, s: T) -> Result<T::Mat3, crate::EvalError> {
        Ok(T::mat3_cols(self.orientation(s)?.d))
    }

    /// The frame at s as a unit quaternion (body → global, the rotation of
    /// [`RodFrame::frame_mat3`]): `Quat` for f32, `DQuat` for f64.
    pub fn frame_quat(&self, s: T) -> Result<T::Quat, crate::EvalError> {
        Ok(T::quat_from_rows(self.orientation(s)?.d))
    }
}
