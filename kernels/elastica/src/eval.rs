//! Evaluation of r(s) (eq. 2.34), tangent (eq. 2.25) and curvature (eq. 2.48).
//!
//! Definition, with s = k s_per + s′, |s′| ≤ s_per/2, w = c_Ψ s′ and sn, cn, dn at w:
//!
//! - u = ρ² = u2 + (u3 − u2) cn²w (eq. 2.34a, written without cancellation),
//! - z = k z(s_per) + ½(a − u1) s′ − 2c_Ψ E(Ψ, m) (eq. 2.34c),
//! - φ = k φ(s_per) + (λ/2) s′ + (2tP − λa)/(2u3 c_Ψ) Π(n, Ψ, m) (eq. 2.34b, with the φ_cor
//!   staircase of eq. 2.35 where u2 = 0, ERRATA B12), n = (u3 − u2)/u3,
//! - ρ̇² = p3(u)/(4u), ρ²φ̇ = tP − λ(a − u)/2, ż = (a − u)/2 (eq. 2.25), κ² = u + λ² − tP²
//!   (eq. 2.48).
//!
//! Method (module `theta`): after the period reduction (an error-free k·s_per), one theta
//! basis at x = x_s s′ gives ξ = x + iy = C e^{iΩs′ + ik·per} θ2(v − iσb)/θ4(v) and
//! z = k z(s_per) + c s′ − 2x_s θ4′(v)/θ4(v) (the hyperbolic forms for m > ½), so E and Π
//! are never evaluated, no amplitude or asin is formed, and n → 1 has no 0·∞ (ERRATA C1).
//! The tangent is ξ′ (no division by ρ), sn and cn are ratios of the same theta series.
//!
//! Limiting forms: u3 = 0 (straight, r = (0, 0, a s/2), φ undefined); u1 = u2 (m = 1,
//! homoclinic: sn = tanh, cn = dn = sech, no reduction, ERRATA B18, C4); u2 = 0 with m ≠ 1
//! (n = 1: φ(s_per) carries the φ_cor staircase +π of eq. 2.35, ERRATA B12); u1 = 0 < u2
//! (2tP − λa = 0: φ = λs/2 exactly); u2 = u3 (helix: ξ turns at the constant rate φ̇(0)).
use crate::error::EvalError;
use crate::rod::Rod;
use crate::theta::{Basis, Cplx, Denominator};
use elastica_real::Real;

/// The reduced phase at s: s = k·s_per + s_red, w = c_Ψ s_red, and sn, cn, dn(w | m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Phase<T> {
    /// Whole periods removed (0 when the period is infinite).
    pub k: T,
    /// s − k s_per, |s_red| ≤ s_per/2.
    pub s_red: T,
    /// c_Ψ s_red.
    pub w: T,
    /// sn(w | m).
    pub sn: T,
    /// cn(w | m) (≥ 0 up to rounding, since |w| ≤ K).
    pub cn: T,
    /// dn(w | m).
    pub dn: T,
}

/// What a caller wants at each point, beyond the position ("model only what a scene needs").
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Want {
    /// The unit tangent r'(s).
    pub tangent: bool,
    /// The curvature κ(s).
    pub curvature: bool,
    /// The cylindrical coordinates (u, ρ, φ, z).
    pub cylindrical: bool,
}

impl Want {
    /// Positions only.
    pub const POSITION: Want = Want {
        tangent: false,
        curvature: false,
        cylindrical: false,
    };
    /// Positions and tangents.
    pub const TANGENT: Want = Want {
        tangent: true,
        curvature: false,
        cylindrical: false,
    };
    /// Positions and cylindrical coordinates.
    pub const CYLINDRICAL: Want = Want {
        tangent: false,
        curvature: false,
        cylindrical: true,
    };
    /// Everything this crate evaluates per point.
    pub const ALL: Want = Want {
        tangent: true,
        curvature: true,
        cylindrical: true,
    };
}

/// Cylindrical coordinates at s: u = ρ², ρ, φ (unwrapped; `None` on a straight rod), z.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cylindrical<T> {
    /// u = ρ² (eq. 2.34a).
    pub u: T,
    /// ρ = √u.
    pub rho: T,
    /// φ (eq. 2.34b with φ_cor), continuous where the rod does not cross the axis;
    /// `None` on a straight rod (u3 = 0), where it is undefined.
    pub phi: Option<T>,
    /// z (eq. 2.34c).
    pub z: T,
}

/// One evaluated point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample<T> {
    /// Arc length.
    pub s: T,
    /// Cartesian position (x, y, z) in (e_i, e_j, e_k).
    pub position: [T; 3],
    /// Cylindrical coordinates, if asked for.
    pub cyl: Option<Cylindrical<T>>,
    /// Unit tangent, if asked for.
    pub tangent: Option<[T; 3]>,
    /// Curvature κ = √(u + λ² − tP²) (eq. 2.48), if asked for.
    pub kappa: Option<T>,
}

impl<T: Real> Rod<T> {
    /// Reduce s by whole periods and evaluate sn cn dn there (the shared first step of every
    /// per-point quantity; exposed for the frame and geometry kernels).
    ///
    /// Errors: `NotFinite` for NaN or infinite s.
    pub fn phase(&self, s: T) -> Result<Phase<T>, EvalError> {
        if !s.is_finite() {
            return Err(EvalError::NotFinite);
        }
        Ok(self.phase_unchecked(s))
    }

    /// s = k s_per + s′ with |s′| ≤ s_per/2 (k = 0 where the period is infinite); s′ is
    /// formed with the error-free product k·s_per, so it is exact to one rounding.
    #[inline(always)]
    pub(crate) fn reduce(&self, s: T) -> (T, T) {
        if !self.per.s_per.is_finite() {
            return (T::ZERO, s);
        }
        // rint(s/s_per) without a division or a libm call: adding 1.5·2^(p−1) rounds to an
        // integer (ties to even) below 2^(p−2); larger quotients are integers already
        let x = s * self.per.inv_s_per;
        let big = T::c(1.5) * T::ONE / T::EPS;
        let k = if x.abs() < big * T::c(0.25) {
            (x + big) - big
        } else {
            x
        };
        if k == T::ZERO {
            return (T::ZERO, s);
        }
        let (p, e) = k.two_prod(self.per.s_per);
        (k, (s - p) - e)
    }

    /// The theta basis and denominator at the reduced arc length.
    #[inline(always)]
    pub(crate) fn theta_point(&self, s_red: T) -> (Basis<T>, Denominator<T>) {
        let b = self.per.nome.basis(self.per.nome.x_s * s_red);
        let den = self.per.nome.denominator(&b);
        (b, den)
    }

    /// ξ = x + iy (and dξ/ds if asked) and z at a reduced point (module `theta`); not for
    /// straight rods.
    #[inline(always)]
    pub(crate) fn xi_z(
        &self,
        k: T,
        s_red: T,
        b: &Basis<T>,
        den: &Denominator<T>,
        deriv: bool,
    ) -> (Cplx<T>, Option<Cplx<T>>, T) {
        let (xi, dxi) = if self.sing.phi_linear {
            self.xi_linear(k, s_red, b, den, deriv)
        } else {
            self.phi.xi.eval(&self.per.nome, b, den, s_red, k, deriv)
        };
        let zr =
            self.zt.rate * s_red - T::TWO * self.per.nome.x_s * self.per.nome.zeta_part(b, den);
        let z = if k != T::ZERO {
            k * self.zt.per + zr
        } else {
            zr
        };
        (xi, dxi, z)
    }

    /// ξ = ρ e^{iλs/2} where the φ term vanishes identically off the axis (u1 = 0, u2 > 0:
    /// 2tP − λa = 0, ERRATA B12), with ρ = √(u2 + (u3 − u2) cn²) and ρ′ = −(u3 − u2) sn cn dn
    /// c_Ψ/ρ: φ exactly linear (the quotient would give it only to rounding).
    fn xi_linear(
        &self,
        k: T,
        s_red: T,
        b: &Basis<T>,
        den: &Denominator<T>,
        deriv: bool,
    ) -> (Cplx<T>, Option<Cplx<T>>) {
        let r = &self.per.r;
        let (sn, cn) = self.sn_cn_theta(b, den);
        let rho = (r.u2 + r.d23 * cn * cn).sqrt();
        let s = if k != T::ZERO {
            k * self.per.s_per + s_red
        } else {
            s_red
        };
        let half_l = self.lambda * T::HALF;
        let (sp, cp) = (half_l * s).sin_cos();
        let xi = Cplx::new(rho * cp, rho * sp);
        let d = if deriv {
            let dn = (self.per.mc + self.per.m * cn * cn).max(T::ZERO).sqrt();
            let drho = -r.d23 * sn * cn * dn * self.per.c_psi / rho;
            Some(Cplx::new(
                drho * cp - half_l * rho * sp,
                drho * sp + half_l * rho * cp,
            ))
        } else {
            None
        };
        (xi, d)
    }

    /// sn and cn at a basis (the rod's m).
    #[inline(always)]
    pub(crate) fn sn_cn_theta(&self, b: &Basis<T>, den: &Denominator<T>) -> (T, T) {
        let (sn, cn) = self.per.nome.sn_cn_numerators(b);
        let inv = den.inv;
        (self.per.c_sn * sn * inv, self.per.c_cn * cn * inv)
    }

    /// The unwrapped φ at a reduced point: k φ(s_per) + Ω s′ + arg N(x), the argument on its
    /// continuous branch (Re N ≥ 0 on the reduced range).
    pub(crate) fn phi_theta(&self, k: T, s_red: T, b: &Basis<T>) -> T {
        if self.sing.phi_linear {
            let s = if k != T::ZERO {
                k * self.per.s_per + s_red
            } else {
                s_red
            };
            return self.lambda * T::HALF * s;
        }
        self.phi.xi.arg_unwrapped(&self.per.nome, b, s_red, k)
    }

    /// Position by the theta representation (module `theta`).
    #[inline(always)]
    pub(crate) fn position_theta(&self, s: T) -> [T; 3] {
        if self.sing.straight {
            return [T::ZERO, T::ZERO, self.a * T::HALF * s];
        }
        let (k, s_red) = self.reduce(s);
        let (b, den) = self.theta_point(s_red);
        let (xi, _, z) = self.xi_z(k, s_red, &b, &den, false);
        [xi.re, xi.im, z]
    }

    /// Position, unit tangent and the phase (sn, cn, dn) at s, from one theta basis (the
    /// frame sample's shared first step).
    pub(crate) fn position_tangent_phase(&self, s: T) -> ([T; 3], [T; 3], Phase<T>) {
        let z = T::ZERO;
        if self.sing.straight {
            return (
                [z, z, self.a * T::HALF * s],
                [z, z, self.a * T::HALF],
                self.phase_unchecked(s),
            );
        }
        let (k, s_red) = self.reduce(s);
        let (b, den) = self.theta_point(s_red);
        let (xi, dxi, zz) = self.xi_z(k, s_red, &b, &den, true);
        let (sn, cn) = self.sn_cn_theta(&b, &den);
        let zdot = (self.per.r.v1 + self.per.r.d23 * sn * sn) * T::HALF;
        let d = dxi.unwrap_or(Cplx::new(z, z));
        (
            [xi.re, xi.im, zz],
            [d.re, d.im, zdot],
            self.phase_from(k, s_red, sn, cn),
        )
    }

    pub(crate) fn phase_unchecked(&self, s: T) -> Phase<T> {
        let z = T::ZERO;
        if self.sing.straight {
            return Phase {
                k: z,
                s_red: s,
                w: z,
                sn: z,
                cn: T::ONE,
                dn: T::ONE,
            };
        }
        if self.sing.homoclinic {
            let w = self.per.c_psi * s;
            let sech = T::ONE / w.cosh();
            return Phase {
                k: z,
                s_red: s,
                w,
                sn: w.tanh(),
                cn: sech,
                dn: sech,
            };
        }
        let (k, s_red) = self.reduce(s);
        let (b, den) = self.theta_point(s_red);
        let (sn, cn) = self.sn_cn_theta(&b, &den);
        self.phase_from(k, s_red, sn, cn)
    }

    /// The phase from the reduced point and sn, cn (dn = √(m_c + m cn²) > 0 on the real line).
    #[inline(always)]
    pub(crate) fn phase_from(&self, k: T, s_red: T, sn: T, cn: T) -> Phase<T> {
        let dn2 = self.per.mc + self.per.m * cn * cn;
        Phase {
            k,
            s_red,
            w: self.per.c_psi * s_red,
            sn,
            cn,
            dn: if dn2 > T::ZERO { dn2.sqrt() } else { T::ZERO },
        }
    }

    /// Everything asked for at s.
    ///
    /// Cost (module `theta`): the period reduction, one `sin_cos` (m ≤ ½) or `expm1` (m > ½)
    /// for the theta basis, the quotient ξ = x + iy and its phase `sin_cos`, one division;
    /// the tangent adds the quotient's derivative and sn, the curvature cn, the cylindrical
    /// coordinates cn, a square root and an `atan2`.
    ///
    /// ```
    /// use elastica::{Rod, Want};
    /// let rod = Rod::new(0.3f64, 0.2, 1.5).unwrap();
    /// let p = rod.sample(2.0, Want::ALL).unwrap();
    /// let t = p.tangent.unwrap();
    /// assert!(((t[0]*t[0] + t[1]*t[1] + t[2]*t[2]).sqrt() - 1.0).abs() < 1e-14);
    /// let c = p.cyl.unwrap();
    /// assert!((c.rho * c.rho - c.u).abs() < 1e-15 && c.rho > 0.0);
    /// ```
    pub fn sample(&self, s: T, want: Want) -> Result<Sample<T>, EvalError> {
        if !s.is_finite() {
            return Err(EvalError::NotFinite);
        }
        Ok(self.sample_unchecked(s, want))
    }

    pub(crate) fn sample_unchecked(&self, s: T, want: Want) -> Sample<T> {
        let z = T::ZERO;
        let r = &self.per.r;
        if self.sing.straight {
            let zs = self.a * T::HALF * s;
            let k2 = (self.lambda - self.tp) * (self.lambda + self.tp);
            return Sample {
                s,
                position: [z, z, zs],
                cyl: if want.cylindrical {
                    Some(Cylindrical {
                        u: z,
                        rho: z,
                        phi: None,
                        z: zs,
                    })
                } else {
                    None
                },
                tangent: if want.tangent {
                    Some([z, z, self.a * T::HALF])
                } else {
                    None
                },
                kappa: if want.curvature {
                    Some(if k2 > z { k2.sqrt() } else { z })
                } else {
                    None
                },
            };
        }
        let (k, s_red) = self.reduce(s);
        let (b, den) = self.theta_point(s_red);
        let (xi, dxi, zz) = self.xi_z(k, s_red, &b, &den, want.tangent);
        let need_sn_cn = want.tangent || want.curvature || want.cylindrical;
        let (sn, cn) = if need_sn_cn {
            self.sn_cn_theta(&b, &den)
        } else {
            (z, z)
        };
        let u = r.u2 + r.d23 * cn * cn;
        let tangent = match (want.tangent, dxi) {
            (true, Some(d)) => Some([d.re, d.im, (r.v1 + r.d23 * sn * sn) * T::HALF]),
            _ => None,
        };
        let kappa = if want.curvature {
            let k2 = u + (self.lambda - self.tp) * (self.lambda + self.tp);
            Some(if k2 > z { k2.sqrt() } else { z })
        } else {
            None
        };
        let cyl = if want.cylindrical {
            Some(Cylindrical {
                u,
                rho: u.sqrt(),
                phi: Some(self.phi_theta(k, s_red, &b)),
                z: zz,
            })
        } else {
            None
        };
        Sample {
            s,
            position: [xi.re, xi.im, zz],
            cyl,
            tangent,
            kappa,
        }
    }

    /// Cartesian position r(s) = (ρ cos φ, ρ sin φ, z) in (e_i, e_j, e_k) (eq. 2.23–2.24, 2.34),
    /// evaluated as ξ = x + iy = C e^{iΩs} θ2(v − iσb)/θ4(v) and
    /// z = k z(s_per) + c s′ − 2x_s θ4′(v)/θ4(v) (module `theta`, and its hyperbolic form for
    /// m > ½).
    ///
    /// Accuracy: docs/accuracy.md, rows "rod position" (host-tests `rod_position`,
    /// `rod_singular`, `rod_reference`).
    ///
    /// ```
    /// let rod = elastica::Rod::new(0.0f64, 0.0, 0.5).unwrap(); // planar, inflexional
    /// let [_, y, _] = rod.position(1.0).unwrap();
    /// assert!(y.abs() < 1e-15); // λ = tP = 0: the rod stays in the plane y = 0
    /// ```
    pub fn position(&self, s: T) -> Result<[T; 3], EvalError> {
        if !s.is_finite() {
            return Err(EvalError::NotFinite);
        }
        Ok(self.position_theta(s))
    }

    /// Cylindrical (u, ρ, φ, z) at s: u = u2 + (u3 − u2) cn² (eq. 2.34a), φ unwrapped (with
    /// the φ_cor staircase where the rod meets the axis, eq. 2.35, ERRATA B12), z (eq. 2.34c).
    pub fn cylindrical(&self, s: T) -> Result<Cylindrical<T>, EvalError> {
        let p = self.sample(s, Want::CYLINDRICAL)?;
        p.cyl.ok_or(EvalError::NotFinite)
    }

    /// Unit tangent r'(s) = (Re ξ′, Im ξ′, ż) with ż = (a − u)/2 (eq. 2.25), ξ′ the derivative
    /// of the theta quotient (no division by ρ, so no special case at the axis).
    ///
    /// Accuracy: docs/accuracy.md, rows "rod tangent" (host-tests `rod_tangent`, budget
    /// 32 eps·max(1, |s|)).
    ///
    /// ```
    /// let rod = elastica::Rod::new(-4.0f64, -6.0, 21.31731).unwrap();
    /// let s = -3.9843735694885254;
    /// let t = rod.tangent(s).unwrap();
    /// let n = (t[0] * t[0] + t[1] * t[1] + t[2] * t[2]).sqrt();
    /// assert!((n - 1.0).abs() <= 32.0 * f64::EPSILON * s.abs().max(1.0));
    /// ```
    pub fn tangent(&self, s: T) -> Result<[T; 3], EvalError> {
        let p = self.sample(s, Want::TANGENT)?;
        p.tangent.ok_or(EvalError::NotFinite)
    }

    /// Curvature κ(s) = √(u + λ² − tP²) (eq. 2.48).
    pub fn curvature(&self, s: T) -> Result<T, EvalError> {
        let p = self.sample(
            s,
            Want {
                tangent: false,
                curvature: true,
                cylindrical: false,
            },
        )?;
        p.kappa.ok_or(EvalError::NotFinite)
    }

    /// Positions at the given arc lengths into `out` (`out.len() ≥ s.len()`; no allocation).
    pub fn positions_into(&self, s: &[T], out: &mut [[T; 3]]) -> Result<(), EvalError> {
        fill_at(s, out, |si| self.position_theta(si))
    }

    /// Samples at the given arc lengths into `out`.
    pub fn samples_into(
        &self,
        s: &[T],
        want: Want,
        out: &mut [Sample<T>],
    ) -> Result<(), EvalError> {
        fill_at(s, out, |si| self.sample_unchecked(si, want))
    }

    /// Positions on the uniform grid s_k = s0 + k·h, k = 0..out.len(), into `out`.
    ///
    /// Steps the theta basis and the phase by fixed rotations (m ≤ ½) or factors (m > ½) and
    /// resynchronises from the per-point path every 16 points and at period boundaries (module
    /// `grid`); straight rods and steps above s_per/8 use the per-point path. Accuracy:
    /// docs/accuracy.md, rows "rod grid" and "rod grid vs exact path".
    ///
    /// ```
    /// let rod = elastica::Rod::new(0.3f64, 0.2, 1.5).unwrap();
    /// let mut out = [[0.0; 3]; 100];
    /// rod.positions_grid(-2.0, 0.05, &mut out).unwrap();
    /// let p = rod.position(-2.0 + 77.0 * 0.05).unwrap();
    /// assert!((0..3).all(|i| (out[77][i] - p[i]).abs() < 1e-13));
    /// ```
    pub fn positions_grid(&self, s0: T, h: T, out: &mut [[T; 3]]) -> Result<(), EvalError> {
        if !(s0.is_finite() && h.is_finite()) {
            return Err(EvalError::NotFinite);
        }
        if self.grid_positions(s0, h, out).is_some() {
            return Ok(());
        }
        let mut kf = T::ZERO;
        for o in out.iter_mut() {
            let s = s0 + kf * h;
            if !s.is_finite() {
                return Err(EvalError::NotFinite);
            }
            *o = self.position_theta(s);
            kf = kf + T::ONE;
        }
        Ok(())
    }

    /// Positions on the uniform grid s0 + k·h for k < min(count, N) into a `heapless::Vec`.
    pub fn positions_grid_vec<const N: usize>(
        &self,
        s0: T,
        h: T,
        count: usize,
    ) -> Result<heapless::Vec<[T; 3], N>, EvalError> {
        let mut buf: heapless::Vec<[T; 3], N> = heapless::Vec::new();
        let n = count.min(N);
        for _ in 0..n {
            if buf.push([T::ZERO; 3]).is_err() {
                break;
            }
        }
        self.positions_grid(s0, h, buf.as_mut_slice())?;
        Ok(buf)
    }
}

/// `out[i] = at(s[i])` for every arc length of `s`, after the checks the slice methods share:
/// [`EvalError::LengthMismatch`] when `out` is shorter than `s`, [`EvalError::NotFinite`] when an
/// arc length is not finite (nothing written then).
#[inline(always)]
fn fill_at<T: Real, O>(s: &[T], out: &mut [O], at: impl Fn(T) -> O) -> Result<(), EvalError> {
    if out.len() < s.len() {
        return Err(EvalError::LengthMismatch);
    }
    if s.iter().any(|x| !x.is_finite()) {
        return Err(EvalError::NotFinite);
    }
    for (si, o) in s.iter().zip(out.iter_mut()) {
        *o = at(*si);
    }
    Ok(())
}
