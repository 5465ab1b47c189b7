//! The closed-form trajectory r(s) (eq. 2.32–2.37) in MPFR, with φ(s) and z(s) by quadrature of
//! their rates (eq. 2.25) instead of the Legendre integrals Π and E.
//!
//! u(s) = u3 cn² + u2 sn² (= u3 − (u3 − u2) sn², eq. 2.34a) at w = c_Ψ s, c_Ψ = √(u3 − u1)/2,
//! φ(s) = λ s/2 + c0 ∫0^s dt/u(t), c0 = tP − aλ/2,      (φ̇ of eq. 2.25b)
//! z(s) = a s/2 − ½ ∫0^s u(t) dt,                       (ż of eq. 2.25a)
//! reduced by whole periods: s = k s_per + r, |r| ≤ s_per/2, with the half-period integrals
//! computed once (u is even about 0 and about s_per/2). The integrands are analytic on the real
//! line; their nearest singularities are the double poles of sn² at s = j s_per ± i K'/c_Ψ and the
//! zeros of u at s = s_per/2 + j s_per ± i v*/c_Ψ, with sn²(v* | m_c) = n_c/m_c (u = 0 ⇔
//! sn(K + iv | m) = 1/dn(v | m_c) = 1/√n). The quadrature grades its panels toward both.

use super::jacobi::{ellip_k_mc, sncndn};
use super::quad;
use super::roots::{p3_roots, P3Roots, RefError};
use rug::Float;

/// Which exact form the reference uses (decided by exact tests on the roots).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RodKind {
    /// u3 = 0 (so u2 = 0): the straight rod on the axis, r = (0, 0, a s/2).
    Straight,
    /// u2 = u3 > 0 (m = 0): helix or circle, u ≡ u3.
    Uniform,
    /// u1 = u2 = 0 < u3 (m = 1): homoclinic, u = u3 sech²(c_Ψ s), φ = λ s/2.
    Homoclinic,
    /// u2 = 0 < u3, u1 < 0 (n = 1, m < 1): crosses the axis; signed ρ = √u3 cn, φ = λ s/2.
    AxisCrossing,
    /// Everything else (0 < u2 < u3; includes u1 = 0 with c0 = 0, where φ = λ s/2).
    Generic,
}

/// One evaluated point of a reference rod.
#[derive(Clone, Debug)]
pub struct RefPoint {
    /// Position (x, y, z) in the frame e_i, e_j, e_k.
    pub r: [Float; 3],
    /// Unit tangent r'(s).
    pub t: [Float; 3],
    /// u = ρ².
    pub u: Float,
    /// Unwrapped φ (None on the straight rod). For [`RodKind::AxisCrossing`] this is λ s/2 and the
    /// radius carries the sign (φ + π where cn < 0).
    pub phi: Option<Float>,
}

/// A reference rod, computed at [`super::RP`] bits.
#[derive(Clone, Debug)]
pub struct RefRod {
    /// λ (exact).
    pub lambda: Float,
    /// tP (exact).
    pub tp: Float,
    /// a (exact).
    pub a: Float,
    /// Roots and differences.
    pub roots: P3Roots,
    /// m = (u3 − u2)/(u3 − u1).
    pub m: Float,
    /// m_c = (u2 − u1)/(u3 − u1).
    pub mc: Float,
    /// n = (u3 − u2)/u3 (NaN on the straight rod).
    pub n: Float,
    /// n_c = u2/u3 (NaN on the straight rod).
    pub nc: Float,
    /// c_Ψ = √(u3 − u1)/2.
    pub c_psi: Float,
    /// c0 = tP − aλ/2 (so φ̇ = λ/2 + c0/u).
    pub c0: Float,
    /// The form used.
    pub kind: RodKind,
    /// K(m) (+∞ for m = 1).
    pub k_m: Float,
    /// s_per = 2K/c_Ψ (None when infinite or undefined: homoclinic, straight rod).
    pub s_per: Option<Float>,
    /// φ(s_per) − λ s_per/2 (the quadrature part of the period increment of φ).
    pub phi_per_q: Float,
    /// z(s_per).
    pub z_per: Float,
    /// Quadrature panels used for the half period.
    pub panels_half: usize,
    i_half: Float,
    j_half: Float,
    y_pole: f64,
    y_zero: f64,
}

const P: u32 = super::RP;

fn fl(x: &Float) -> Float {
    Float::with_val(P, x)
}

/// |x − off − j·per| minimised over integers j, as f64.
fn lattice_dist(x: &Float, off: &Float, per: &Float) -> f64 {
    let d = Float::with_val(P, x - off);
    let t = Float::with_val(P, &d / per);
    let fr = Float::with_val(P, &t - Float::with_val(P, t.round_ref()));
    Float::with_val(P, fr * per).abs().to_f64()
}

impl RefRod {
    /// Build the reference rod for binary64 (λ, tP, a). Err outside the domain of eq. 3.2.
    pub fn new(lambda: f64, tp: f64, a: f64) -> Result<RefRod, RefError> {
        let roots = p3_roots(lambda, tp, a)?;
        let (l, t, aa) = (
            Float::with_val(P, lambda),
            Float::with_val(P, tp),
            Float::with_val(P, a),
        );
        Ok(Self::from_parts(l, t, aa, roots))
    }

    /// The reference rod for parameters given in MPFR together with their roots (which the
    /// caller guarantees are the roots of p3 for (λ, tP, a) to [`super::RP`] bits; used by
    /// [`super::from_roots`], where the roots are the exact inputs and (λ, tP, a) follow).
    pub fn from_parts(l: Float, t: Float, aa: Float, roots: P3Roots) -> RefRod {
        let [u1, u2, u3] = &roots.u;
        let c0 = Float::with_val(P, &t - Float::with_val(P, &aa * &l) / 2u32);
        let nan = Float::with_val(P, f64::NAN);
        let kind = if u3.is_zero() {
            RodKind::Straight
        } else if roots.d32.is_zero() {
            RodKind::Uniform
        } else if roots.d21.is_zero() {
            RodKind::Homoclinic
        } else if u2.is_zero() {
            RodKind::AxisCrossing
        } else {
            RodKind::Generic
        };
        let (m, mc) = if roots.d31.is_zero() {
            (Float::with_val(P, 0), Float::with_val(P, 1))
        } else {
            (
                Float::with_val(P, &roots.d32 / &roots.d31),
                Float::with_val(P, &roots.d21 / &roots.d31),
            )
        };
        let (n, nc) = if u3.is_zero() {
            (nan.clone(), nan.clone())
        } else {
            (
                Float::with_val(P, &roots.d32 / u3),
                Float::with_val(P, u2 / u3),
            )
        };
        let c_psi = Float::with_val(P, roots.d31.sqrt_ref()) / 2u32;
        let k_m = ellip_k_mc(&mc, P);
        let s_per = match kind {
            RodKind::Straight | RodKind::Homoclinic => None,
            _ => Some(Float::with_val(P, 2 * &k_m) / &c_psi),
        };
        let kp = ellip_k_mc(&m, P);
        let y_pole = Float::with_val(P, &kp / &c_psi).to_f64();
        let y_zero = if kind == RodKind::Generic && !c0.is_zero() {
            let x = Float::with_val(P, &nc / &mc).to_f64().clamp(0.0, 1.0);
            let v = x.sqrt().asin();
            (v / c_psi.to_f64()).max(f64::MIN_POSITIVE)
        } else {
            f64::INFINITY
        };
        let _ = u1;
        let mut rod = RefRod {
            lambda: l,
            tp: t,
            a: aa,
            roots,
            m,
            mc,
            n,
            nc,
            c_psi,
            c0,
            kind,
            k_m,
            s_per,
            phi_per_q: Float::with_val(P, 0),
            z_per: Float::with_val(P, 0),
            panels_half: 0,
            i_half: Float::with_val(P, 0),
            j_half: Float::with_val(P, 0),
            y_pole,
            y_zero,
        };
        match rod.kind {
            RodKind::Generic | RodKind::AxisCrossing => {
                let sp = rod.s_per.clone().unwrap_or_else(|| Float::with_val(P, 0));
                let sh = Float::with_val(P, &sp / 2u32);
                let zero = Float::with_val(P, 0);
                let ([i, j], np) = rod.integrals(&zero, &sh);
                rod.i_half = i;
                rod.j_half = j;
                rod.panels_half = np;
                rod.phi_per_q = Float::with_val(P, &rod.c0 * &rod.i_half) * 2u32;
                rod.z_per = Float::with_val(P, &rod.a * &sp) / 2u32 - &rod.j_half;
            }
            RodKind::Uniform => {
                let sp = rod.s_per.clone().unwrap_or_else(|| Float::with_val(P, 0));
                let u3 = &rod.roots.u[2];
                rod.phi_per_q = Float::with_val(P, &rod.c0 / u3) * &sp;
                rod.z_per = Float::with_val(P, Float::with_val(P, &rod.a - u3) * &sp) / 2u32;
            }
            _ => {}
        }
        rod
    }

    /// u3 (the rod's squared maximal radius).
    pub fn u3(&self) -> &Float {
        &self.roots.u[2]
    }

    /// Lower bound of the distance from the real point x to the nearest singularity of the
    /// integrands 1/u and u.
    pub fn sing_dist(&self, x: &Float) -> f64 {
        let Some(sp) = &self.s_per else {
            return f64::INFINITY;
        };
        let zero = Float::with_val(P, 0);
        let sh = Float::with_val(P, sp / 2u32);
        let dp = lattice_dist(x, &zero, sp).hypot(self.y_pole);
        let dz = if self.y_zero.is_finite() {
            lattice_dist(x, &sh, sp).hypot(self.y_zero)
        } else {
            f64::INFINITY
        };
        dp.min(dz).min(sh.to_f64())
    }

    /// (sn, cn, dn)(c_Ψ s | m) and u(s).
    fn sn_u(&self, s: &Float) -> (Float, Float, Float, Float) {
        let wv = Float::with_val(P + 32, &self.c_psi * s);
        let (sn, cn, dn) = sncndn(&wv, &self.mc, P + 32);
        let u = Float::with_val(
            P + 32,
            &self.roots.u[2] * Float::with_val(P + 32, cn.square_ref()),
        ) + Float::with_val(
            P + 32,
            &self.roots.u[1] * Float::with_val(P + 32, sn.square_ref()),
        );
        (sn, cn, dn, u)
    }

    /// [∫ ds/u, ∫ u ds] over [x0, x1] (x0 ≤ x1), with the number of panels. The first is 0 when
    /// c0 = 0 (not needed).
    fn integrals(&self, x0: &Float, x1: &Float) -> ([Float; 2], usize) {
        let need_i = !self.c0.is_zero() && self.kind == RodKind::Generic;
        let dist = |x: &Float| self.sing_dist(x);
        let mut f = |s: &Float| -> [Float; 2] {
            let (_, _, _, u) = self.sn_u(s);
            let inv = if need_i {
                Float::with_val(P + 32, u.recip_ref())
            } else {
                Float::with_val(P + 32, 0)
            };
            [inv, u]
        };
        quad::integrate(x0, x1, &dist, &mut f)
    }

    /// Evaluate at one s.
    pub fn eval(&self, s: &Float) -> RefPoint {
        self.eval_many(std::slice::from_ref(s))
            .pop()
            .unwrap_or_else(|| self.eval_direct(s, None))
    }

    /// Evaluate at one binary64 s.
    pub fn eval_f64(&self, s: f64) -> RefPoint {
        self.eval(&Float::with_val(P, s))
    }

    /// Evaluate at many s, sharing the quadrature (the reduced |r| are integrated cumulatively).
    pub fn eval_many(&self, ss: &[Float]) -> Vec<RefPoint> {
        match self.kind {
            RodKind::Generic | RodKind::AxisCrossing => {}
            _ => return ss.iter().map(|s| self.eval_direct(s, None)).collect(),
        }
        let Some(sp) = &self.s_per else {
            return ss.iter().map(|s| self.eval_direct(s, None)).collect();
        };
        // Reduce: s = k s_per + r, |r| ≤ s_per/2.
        let red: Vec<(i64, Float)> = ss
            .iter()
            .map(|s| {
                let q = Float::with_val(P, s / sp);
                let k = q.round().to_f64() as i64;
                let r = Float::with_val(P, s - Float::with_val(P, sp * k));
                (k, r)
            })
            .collect();
        let mut order: Vec<usize> = (0..ss.len()).collect();
        order.sort_by(|&i, &j| {
            let (a, b) = (red[i].1.clone().abs(), red[j].1.clone().abs());
            a.partial_cmp(&b).unwrap_or(std::cmp::Ordering::Equal)
        });
        let mut cum_i = Float::with_val(P, 0);
        let mut cum_j = Float::with_val(P, 0);
        let mut x = Float::with_val(P, 0);
        let mut ints: Vec<(Float, Float)> = vec![(Float::new(P), Float::new(P)); ss.len()];
        for &idx in &order {
            let ar = Float::with_val(P, red[idx].1.abs_ref());
            if ar > x {
                let ([di, dj], _) = self.integrals(&x, &ar);
                cum_i += &di;
                cum_j += &dj;
                x = ar;
            }
            ints[idx] = (cum_i.clone(), cum_j.clone());
        }
        ss.iter()
            .enumerate()
            .map(|(i, s)| {
                let (k, r) = &red[i];
                let sg = if r.is_sign_negative() { -1i32 } else { 1 };
                let (ii, jj) = &ints[i];
                let itot = Float::with_val(P, &self.i_half * (2 * k)) + Float::with_val(P, ii * sg);
                let jtot = Float::with_val(P, &self.j_half * (2 * k)) + Float::with_val(P, jj * sg);
                self.eval_direct(s, Some((*k, r.clone(), itot, jtot)))
            })
            .collect()
    }

    /// Evaluate with the integrals supplied (Generic, AxisCrossing) or closed (other kinds).
    fn eval_direct(&self, s: &Float, ints: Option<(i64, Float, Float, Float)>) -> RefPoint {
        let half = |x: Float| x / 2u32;
        let l = &self.lambda;
        let a = &self.a;
        let zero = Float::with_val(P, 0);
        let lam_s = half(Float::with_val(P, l * s));
        match self.kind {
            RodKind::Straight => RefPoint {
                r: [zero.clone(), zero.clone(), half(Float::with_val(P, a * s))],
                t: [zero.clone(), zero.clone(), half(fl(a))],
                u: zero,
                phi: None,
            },
            RodKind::Uniform => {
                let u3 = self.u3();
                let rho = Float::with_val(P, u3.sqrt_ref());
                let phid = Float::with_val(P, l / 2u32) + Float::with_val(P, &self.c0 / u3);
                let phi = Float::with_val(P, &phid * s);
                let zd = half(Float::with_val(P, a - u3));
                let z = Float::with_val(P, &zd * s);
                let (sp, cp) = phi.clone().sin_cos(Float::new(P));
                let rp = Float::with_val(P, &rho * &phid);
                RefPoint {
                    r: [
                        Float::with_val(P, &rho * &cp),
                        Float::with_val(P, &rho * &sp),
                        z,
                    ],
                    t: [
                        -Float::with_val(P, &rp * &sp),
                        Float::with_val(P, &rp * &cp),
                        zd,
                    ],
                    u: fl(u3),
                    phi: Some(phi),
                }
            }
            RodKind::Homoclinic => {
                let u3 = self.u3();
                let wv = Float::with_val(P, &self.c_psi * s);
                let th = Float::with_val(P, wv.tanh_ref());
                let sech = Float::with_val(P, wv.cosh_ref()).recip();
                let r3 = Float::with_val(P, u3.sqrt_ref());
                let rho = Float::with_val(P, &r3 * &sech);
                let u = Float::with_val(P, rho.square_ref());
                let rhod = -Float::with_val(P, &r3 * &self.c_psi) * &sech * &th;
                let z = half(Float::with_val(P, a * s))
                    - Float::with_val(P, u3 / Float::with_val(P, 2 * &self.c_psi)) * &th;
                self.assemble(rho, rhod, Float::with_val(P, l / 2u32), lam_s, z, u)
            }
            RodKind::AxisCrossing | RodKind::Generic => {
                let Some((k, r, itot, jtot)) = ints else {
                    return self
                        .eval_many(std::slice::from_ref(s))
                        .pop()
                        .unwrap_or_else(|| RefPoint {
                            r: [zero.clone(), zero.clone(), zero.clone()],
                            t: [zero.clone(), zero.clone(), zero.clone()],
                            u: zero.clone(),
                            phi: None,
                        });
                };
                let (sn, cn, dn, u) = self.sn_u(&r);
                let u = fl(&u);
                let z = half(Float::with_val(P, a * s)) - half(jtot);
                if self.kind == RodKind::AxisCrossing {
                    // cn(w + 2kK) = (−1)^k cn(w), sn likewise: the signed radius flips each period.
                    let mut r3 = Float::with_val(P, self.u3().sqrt_ref());
                    if k % 2 != 0 {
                        r3 = -r3;
                    }
                    let rho = Float::with_val(P, &r3 * &cn);
                    let rhod = -Float::with_val(P, &r3 * &sn) * &dn * &self.c_psi;
                    return self.assemble(rho, rhod, Float::with_val(P, l / 2u32), lam_s, z, u);
                }
                let rho = Float::with_val(P, u.sqrt_ref());
                let ud =
                    -Float::with_val(P, &self.roots.d32 * &sn) * &cn * &dn * &self.c_psi * 2u32;
                let rhod = Float::with_val(P, &ud / Float::with_val(P, 2 * &rho));
                let phid = Float::with_val(P, l / 2u32) + Float::with_val(P, &self.c0 / &u);
                let phi = lam_s + Float::with_val(P, &self.c0 * &itot);
                self.assemble(rho, rhod, phid, phi, z, u)
            }
        }
    }

    fn assemble(
        &self,
        rho: Float,
        rhod: Float,
        phid: Float,
        phi: Float,
        z: Float,
        u: Float,
    ) -> RefPoint {
        let (sp, cp) = phi.clone().sin_cos(Float::new(P));
        let rp = Float::with_val(P, &rho * &phid);
        let zd = Float::with_val(P, &self.a - &u) / 2u32;
        RefPoint {
            r: [
                Float::with_val(P, &rho * &cp),
                Float::with_val(P, &rho * &sp),
                z,
            ],
            t: [
                Float::with_val(P, &rhod * &cp) - Float::with_val(P, &rp * &sp),
                Float::with_val(P, &rhod * &sp) + Float::with_val(P, &rp * &cp),
                zd,
            ],
            u,
            phi: Some(phi),
        }
    }

    /// The ODE state (r, r') at s = 0 from the closed form: r = (√u3, 0, 0),
    /// r' = (0, √u3 φ̇(0), (a − u3)/2).
    pub fn state0(&self) -> super::ode::OdeState {
        let p = self.eval(&Float::with_val(P, 0));
        super::ode::OdeState { r: p.r, t: p.t }
    }
}
