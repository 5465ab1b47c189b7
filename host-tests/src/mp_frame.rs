#![allow(clippy::indexing_slicing, clippy::needless_range_loop)]
//! MPFR reference for the cross-section orientation (issue 5), independent of the kernel's
//! ψ±, ζ formulas.
//!
//! The frame is *integrated*, not evaluated: from the closed-form state of
//! [`crate::mp_rod::RefRod`] at s = 0 (r(0), t(0)) and d1(0), d2(0) built from the Euler
//! matrix (eq. 2.3) at (ψ(0), θ(0), φE(0)) — ψ(0) = sign(t_y(0))·π/2, or 0 when λ = −tP
//! (sin θ(0) = 0, eq. 2.44 / ERRATA B16), cos θ(0) = (a − u3)/2 — the system
//!
//!   r' = t,  t' = M × t,  d_μ' = Ω × d_μ  (μ = 1, 2; d3 = t),
//!   M = e_k × r + λ e_k = (−y, x, λ),  Ω = M + (K0/K3 − 1) tP t   (eq. 2.22, ERRATA B20)
//!
//! is integrated by a Taylor-series method (order [`ORDER`], arithmetic at [`crate::PREC`]
//! bits, local tolerance 2^−[`TOL_BITS`]) through the requested arc lengths. Everything else is
//! derived from the integrated state by elementary geometry: κ = |r''| with r'' = M × t, the
//! Frenet frame n = r''/κ, b = t × n, ζ = atan2(d1·b, d1·n), t_G = (r' × r'')·r'''/κ² with
//! r''' = M' × t + M × r'', M' = e_k × t, and the Euler angles θ = acos(t_z),
//! ψ = atan2(t_y, t_x), φE = atan2(d2_z, −d1_z).
use crate::mp_rod::ode::{norm_inf, taylor_step};
use crate::mp_rod::RefRod;
use rug::Float;

/// Order of the Taylor method.
pub const ORDER: usize = 48;
/// Local truncation tolerance of a step (bits); far below f64's 2^−53, so the reference is
/// exact for the comparison (self-checked against the closed-form positions in the tests).
pub const TOL_BITS: u32 = 150;

const P: u32 = crate::PREC;

fn z() -> Float {
    Float::with_val(P, 0)
}

fn fl(x: &Float) -> Float {
    Float::with_val(P, x)
}

/// a × b.
pub fn cross(a: &[Float; 3], b: &[Float; 3]) -> [Float; 3] {
    [
        Float::with_val(P, &a[1] * &b[2]) - Float::with_val(P, &a[2] * &b[1]),
        Float::with_val(P, &a[2] * &b[0]) - Float::with_val(P, &a[0] * &b[2]),
        Float::with_val(P, &a[0] * &b[1]) - Float::with_val(P, &a[1] * &b[0]),
    ]
}

/// a · b.
pub fn dot(a: &[Float; 3], b: &[Float; 3]) -> Float {
    Float::with_val(P, &a[0] * &b[0])
        + Float::with_val(P, &a[1] * &b[1])
        + Float::with_val(P, &a[2] * &b[2])
}

fn norm(a: &[Float; 3]) -> Float {
    dot(a, a).sqrt()
}

/// Position, tangent and the first two directors at some s (d3 = t).
#[derive(Clone, Debug)]
pub struct FrameState {
    /// r.
    pub r: [Float; 3],
    /// t = r' = d3.
    pub t: [Float; 3],
    /// d1.
    pub d1: [Float; 3],
    /// d2.
    pub d2: [Float; 3],
}

impl FrameState {
    /// Rows d1, d2, d3.
    pub fn rows(&self) -> [&[Float; 3]; 3] {
        [&self.d1, &self.d2, &self.t]
    }
}

/// The frame problem of one reference rod.
#[derive(Clone, Debug)]
pub struct FrameRef {
    /// λ.
    pub lambda: Float,
    /// tP.
    pub tp: Float,
    /// (K0/K3 − 1) tP.
    pub c: Float,
    /// State at s = 0.
    pub s0: FrameState,
    /// ψ(0) used (0 or ±π/2).
    pub psi0: Float,
}

impl FrameRef {
    /// Initial frame from the closed form at s = 0 and the Euler angles (ψ(0), θ(0), φE(0)).
    pub fn new(rod: &RefRod, k0k3: f64, phi_e0: f64) -> FrameRef {
        let st = rod.state0();
        let lambda = fl(&rod.lambda);
        let tp = fl(&rod.tp);
        let c = Float::with_val(P, Float::with_val(P, k0k3) - 1u32) * &tp;
        let pi = Float::with_val(P, rug::float::Constant::Pi);
        let half_pi = Float::with_val(P, &pi / 2u32);
        let theta_pi = Float::with_val(P, &rod.lambda + &rod.tp).is_zero();
        let straight = rod.u3().is_zero();
        let t = [fl(&st.t[0]), fl(&st.t[1]), fl(&st.t[2])];
        let psi0 = if theta_pi || straight {
            z()
        } else if t[1].is_sign_negative() {
            -half_pi.clone()
        } else {
            half_pi.clone()
        };
        // cos θ(0) = (a − u3)/2 = t_z(0); sin θ(0) = √(1 − cos²) ≥ 0
        let ct = fl(&t[2]);
        let st2 = Float::with_val(P, 1u32 - Float::with_val(P, ct.square_ref()));
        let sth = if st2.is_sign_negative() || straight {
            z()
        } else {
            st2.sqrt()
        };
        let phi = Float::with_val(P, phi_e0);
        let (sp, cp) = psi0.clone().sin_cos(Float::new(P));
        let (sf, cf) = phi.sin_cos(Float::new(P));
        let m = |a: &Float, b: &Float| Float::with_val(P, a * b);
        let d1 = [
            m(&m(&cp, &ct), &cf) - m(&sp, &sf),
            m(&m(&sp, &ct), &cf) + m(&cp, &sf),
            -m(&sth, &cf),
        ];
        let d2 = [
            -m(&m(&cp, &ct), &sf) - m(&sp, &cf),
            -m(&m(&sp, &ct), &sf) + m(&cp, &cf),
            m(&sth, &sf),
        ];
        // d3 from the Euler angles (cos ψ sin θ, sin ψ sin θ, cos θ) is t(0) by construction;
        // use the closed form's t(0) itself so that |t| = 1 exactly as the ODE expects.
        let s0 = FrameState {
            r: [fl(&st.r[0]), fl(&st.r[1]), fl(&st.r[2])],
            t,
            d1,
            d2,
        };
        FrameRef {
            lambda,
            tp,
            c,
            s0,
            psi0,
        }
    }

    /// One Taylor step of at most |h_max| (sign of h_max); returns the state and the step.
    fn step(&self, st: &FrameState, h_max: &Float) -> (FrameState, Float) {
        let n = ORDER;
        let lam = &self.lambda;
        let mut r: Vec<[Float; 3]> = Vec::with_capacity(n + 1);
        let mut t: Vec<[Float; 3]> = Vec::with_capacity(n + 1);
        let mut d1: Vec<[Float; 3]> = Vec::with_capacity(n + 1);
        let mut d2: Vec<[Float; 3]> = Vec::with_capacity(n + 1);
        let mut om: Vec<[Float; 3]> = Vec::with_capacity(n + 1);
        r.push(st.r.clone());
        t.push(st.t.clone());
        d1.push(st.d1.clone());
        d2.push(st.d2.clone());
        for k in 0..n {
            // Ω_k = M_k + c t_k, M_k = (−y_k, x_k, λ δ_k0)
            let mk = [
                -fl(&r[k][1]),
                fl(&r[k][0]),
                if k == 0 { fl(lam) } else { z() },
            ];
            om.push([
                Float::with_val(P, &mk[0] + Float::with_val(P, &self.c * &t[k][0])),
                Float::with_val(P, &mk[1] + Float::with_val(P, &self.c * &t[k][1])),
                Float::with_val(P, &mk[2] + Float::with_val(P, &self.c * &t[k][2])),
            ]);
            let kk = (k + 1) as u32;
            let mut st_ = [z(), z(), z()];
            let mut s1 = [z(), z(), z()];
            let mut s2 = [z(), z(), z()];
            for j in 0..=k {
                let mj = [
                    -fl(&r[j][1]),
                    fl(&r[j][0]),
                    if j == 0 { fl(lam) } else { z() },
                ];
                let a = cross(&mj, &t[k - j]);
                let b = cross(&om[j], &d1[k - j]);
                let c = cross(&om[j], &d2[k - j]);
                for i in 0..3 {
                    st_[i] += &a[i];
                    s1[i] += &b[i];
                    s2[i] += &c[i];
                }
            }
            r.push([
                Float::with_val(P, &t[k][0] / kk),
                Float::with_val(P, &t[k][1] / kk),
                Float::with_val(P, &t[k][2] / kk),
            ]);
            let dv = |v: [Float; 3]| v.map(|x| x / kk);
            t.push(dv(st_));
            d1.push(dv(s1));
            d2.push(dv(s2));
        }
        let scale = {
            let a = norm_inf(&st.r).to_f64().max(1.0);
            let b = norm_inf(&st.t).to_f64().max(1.0);
            a.max(b)
        };
        let ln_tol = -(TOL_BITS as f64) * std::f64::consts::LN_2 + scale.ln();
        let mut hmax = f64::INFINITY;
        for k in [n - 1, n] {
            let mut c = norm_inf(&r[k]);
            for v in [&t[k], &d1[k], &d2[k]] {
                let x = norm_inf(v);
                if x > c {
                    c = x;
                }
            }
            if !c.is_zero() {
                let lc = c.ln().to_f64();
                hmax = hmax.min(((ln_tol - lc) / k as f64).exp());
            }
        }
        // (h_max is at P, so its clone is fl(h_max))
        let h = taylor_step(h_max, hmax, 0.8);
        let horner = |c: &Vec<[Float; 3]>| -> [Float; 3] {
            let mut acc = [z(), z(), z()];
            for k in (0..=n).rev() {
                for i in 0..3 {
                    acc[i] = Float::with_val(P, &acc[i] * &h) + &c[k][i];
                }
            }
            acc
        };
        (
            FrameState {
                r: horner(&r),
                t: horner(&t),
                d1: horner(&d1),
                d2: horner(&d2),
            },
            h,
        )
    }

    /// Integrate from (s_a, st) to s_b.
    pub fn integrate(&self, st: &FrameState, s_a: &Float, s_b: &Float) -> (FrameState, usize) {
        let mut s = fl(s_a);
        let mut cur = st.clone();
        let mut steps = 0usize;
        while s != *s_b && steps < 1_000_000 {
            let rem = Float::with_val(P, s_b - &s);
            let (nx, h) = self.step(&cur, &rem);
            cur = nx;
            if h == rem {
                s = fl(s_b);
            } else {
                s += &h;
            }
            steps += 1;
        }
        (cur, steps)
    }

    /// States at the given arc lengths (any order), integrating outward from s = 0 through
    /// the sorted positive and negative values. Returns the states and the total step count.
    pub fn states_at(&self, ss: &[f64]) -> (Vec<FrameState>, usize) {
        let mut out: Vec<Option<FrameState>> = vec![None; ss.len()];
        let mut steps = 0;
        for sign in [1.0f64, -1.0] {
            let mut idx: Vec<usize> = (0..ss.len())
                .filter(|&i| {
                    if sign > 0.0 {
                        ss[i] >= 0.0
                    } else {
                        ss[i] < 0.0
                    }
                })
                .collect();
            idx.sort_by(|&i, &j| (ss[i].abs()).total_cmp(&ss[j].abs()));
            let mut cur = self.s0.clone();
            let mut s = z();
            for i in idx {
                let target = Float::with_val(P, ss[i]);
                let (nx, k) = self.integrate(&cur, &s, &target);
                steps += k;
                cur = nx;
                s = target;
                out[i] = Some(cur.clone());
            }
        }
        (
            out.into_iter()
                .map(|x| x.unwrap_or_else(|| self.s0.clone()))
                .collect(),
            steps,
        )
    }

    /// M = (−y, x, λ).
    pub fn moment(&self, st: &FrameState) -> [Float; 3] {
        [-fl(&st.r[1]), fl(&st.r[0]), fl(&self.lambda)]
    }

    /// r'' = M × t.
    pub fn r2(&self, st: &FrameState) -> [Float; 3] {
        cross(&self.moment(st), &st.t)
    }

    /// κ = |r''|.
    pub fn kappa(&self, st: &FrameState) -> Float {
        norm(&self.r2(st))
    }

    /// Frenet (n, b) where κ > 0.
    pub fn frenet(&self, st: &FrameState) -> Option<([Float; 3], [Float; 3])> {
        let r2 = self.r2(st);
        let k = norm(&r2);
        if k.is_zero() {
            return None;
        }
        let n = r2.map(|x| x / &k);
        let b = cross(&st.t, &n);
        Some((n, b))
    }

    /// ζ = atan2(d1·b, d1·n) ∈ (−π, π].
    pub fn zeta(&self, st: &FrameState) -> Option<Float> {
        let (n, b) = self.frenet(st)?;
        Some(dot(&st.d1, &b).atan2(&dot(&st.d1, &n)))
    }

    /// t_G = (r' × r'')·r'''/κ², r''' = (e_k × t) × t + M × r''.
    pub fn torsion(&self, st: &FrameState) -> Option<Float> {
        let m = self.moment(st);
        let r2 = cross(&m, &st.t);
        let k2 = dot(&r2, &r2);
        if k2.is_zero() {
            return None;
        }
        let mp = [-fl(&st.t[1]), fl(&st.t[0]), z()];
        let a = cross(&mp, &st.t);
        let b = cross(&m, &r2);
        let r3 = [
            Float::with_val(P, &a[0] + &b[0]),
            Float::with_val(P, &a[1] + &b[1]),
            Float::with_val(P, &a[2] + &b[2]),
        ];
        let tr = cross(&st.t, &r2);
        Some(dot(&tr, &r3) / k2)
    }

    /// Darboux vector Ω = M + (K0/K3 − 1) tP t.
    pub fn darboux(&self, st: &FrameState) -> [Float; 3] {
        let m = self.moment(st);
        [
            Float::with_val(P, &m[0] + Float::with_val(P, &self.c * &st.t[0])),
            Float::with_val(P, &m[1] + Float::with_val(P, &self.c * &st.t[1])),
            Float::with_val(P, &m[2] + Float::with_val(P, &self.c * &st.t[2])),
        ]
    }

    /// (ψ, θ, φE) from the frame, ψ and φE in (−π, π]; ψ, φE `None` where sin θ = 0.
    pub fn euler(&self, st: &FrameState) -> (Option<Float>, Float, Option<Float>) {
        let th = Float::with_val(P, st.t[2].clone().clamp(&-1i32, &1i32)).acos();
        let s2 =
            Float::with_val(P, st.t[0].square_ref()) + Float::with_val(P, st.t[1].square_ref());
        if s2.is_zero() {
            return (None, th, None);
        }
        let psi = fl(&st.t[1]).atan2(&st.t[0]);
        let phi = fl(&st.d2[2]).atan2(&Float::with_val(P, -&st.d1[2]));
        (Some(psi), th, Some(phi))
    }

    /// Orthonormality defect max |d_μ·d_ν − δ_μν| (a self-check of the integration).
    pub fn ortho_defect(st: &FrameState) -> f64 {
        let rows = st.rows();
        let mut m = 0.0f64;
        for i in 0..3 {
            for j in 0..3 {
                let d = dot(rows[i], rows[j]).to_f64() - if i == j { 1.0 } else { 0.0 };
                m = m.max(d.abs());
            }
        }
        m
    }
}

/// |x − y| reduced mod 2π into [0, π], as f64.
pub fn angle_diff(x: &Float, y: &Float) -> f64 {
    let tau = Float::with_val(P, rug::float::Constant::Pi) * 2u32;
    let d = Float::with_val(P, x - y);
    let q = Float::with_val(P, &d / &tau).round();
    let r = d - q * tau;
    r.abs().to_f64()
}
