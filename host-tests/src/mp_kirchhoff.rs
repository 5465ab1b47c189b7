//! The Kirchhoff rod equations in the world frame, integrated in MPFR by a Taylor-series method:
//! the reference for the world rods of issue 9, independent of the closed form.
//!
//! From a state at σ = 0 (position r, section frame d1 d2 d3 = t, moment M) with a constant
//! internal force F and rigidities K0 (bending) and K3 (twisting), in physical units:
//!
//! ```text
//! r' = t,   M' = F × t,   d_i' = Ω × d_i,   Ω = M/K0 + (M·t)(1/K3 − 1/K0) t
//! ```
//!
//! (so t' = (M × t)/K0). The right-hand side is polynomial (cubic through (M·t) t), so the
//! Taylor coefficients of the solution follow exactly from the coefficients already known by
//! Cauchy products (y_{k+1} = [f(y)]_k / (k + 1)); nothing of the paper's closed form is used,
//! and M·t is not assumed constant (its conservation is a self-check).
//!
//! Step size (Jorba & Zou, Exp. Math. 14, 2005): with order N and tolerance τ,
//! h = 0.7 · min over k ∈ {N − 1, N} of (τ / max_i ‖d_i,k‖∞)^(1/k); the frame's coefficients carry
//! every scale of the problem (curvature, twist rate, the force's length √(K0/|F|)). With the
//! defaults (N = 24, τ = 2^-80 ≈ 8e-25; about 9 steps per μ̃) the solution differs from a run at
//! N = 40, τ = 2^-150 by 5e-29 over ±30 μ̃ (the step-halving self-test asserts < 1e-24, 1e-8 of
//! f64's eps), and the
//! arithmetic is done at [`crate::PREC`] bits. Values between steps are the Taylor polynomial of
//! the step (dense output), so sample points cost no extra steps.
//!
//! Self-checks (tests of this module): the invariants |d_i| = 1, d_i·d_j = 0, M·t, the
//! Hamiltonian H = |M|²/(2K0) + F·t + (M·t)²(1/K3 − 1/K0)/2, the vector M + r × F; a second run
//! at a much smaller tolerance and higher order (step-halving comparison); and the force-free
//! case, a helix in closed form: d_i(σ) = R(M̂, |M|σ/K0) R(t0, (M·t0)(1/K3 − 1/K0)σ) d_i(0).
#![allow(clippy::needless_range_loop)]

use crate::PREC;
use rug::{Assign, Float};

/// A vector of three MPFR numbers.
pub type V3 = [Float; 3];

fn zero() -> Float {
    Float::new(PREC)
}

fn fl(x: f64) -> Float {
    Float::with_val(PREC, x)
}

fn v3(x: [f64; 3]) -> V3 {
    [fl(x[0]), fl(x[1]), fl(x[2])]
}

fn v0() -> V3 {
    [zero(), zero(), zero()]
}

/// a · b.
pub fn dot(a: &V3, b: &V3) -> Float {
    let mut s = zero();
    for i in 0..3 {
        s += &a[i] * &b[i];
    }
    s
}

/// a × b.
pub fn cross(a: &V3, b: &V3) -> V3 {
    let mut c = v0();
    add_cross(&mut c, a, b, &mut zero());
    c
}

/// acc += a × b (allocation-free: products into the scratch `t`, then adds; MPFR's fma
/// allocates a double-length temporary on every call, which made it 2× slower here).
fn add_cross(acc: &mut V3, a: &V3, b: &V3, t: &mut Float) {
    addmul(&mut acc[0], &a[1], &b[2], t);
    submul(&mut acc[0], &a[2], &b[1], t);
    addmul(&mut acc[1], &a[2], &b[0], t);
    submul(&mut acc[1], &a[0], &b[2], t);
    addmul(&mut acc[2], &a[0], &b[1], t);
    submul(&mut acc[2], &a[1], &b[0], t);
}

/// acc += a b through the scratch `t`.
#[inline]
fn addmul(acc: &mut Float, a: &Float, b: &Float, t: &mut Float) {
    t.assign(a * b);
    *acc += &*t;
}

/// acc −= a b through the scratch `t`.
#[inline]
fn submul(acc: &mut Float, a: &Float, b: &Float, t: &mut Float) {
    t.assign(a * b);
    *acc -= &*t;
}

/// |a|.
pub fn norm(a: &V3) -> Float {
    dot(a, a).sqrt()
}

/// |a − b| with `b` given in f64 (exact conversion), as f64.
pub fn dist_f64(a: &V3, b: [f64; 3]) -> f64 {
    let d: V3 = [
        Float::with_val(PREC, &a[0] - b[0]),
        Float::with_val(PREC, &a[1] - b[1]),
        Float::with_val(PREC, &a[2] - b[2]),
    ];
    norm(&d).to_f64()
}

/// The state of the rod at one point.
#[derive(Clone, Debug)]
pub struct KState {
    /// Position r (m).
    pub r: V3,
    /// Section frame rows d1, d2, d3 = t.
    pub d: [V3; 3],
    /// Internal moment M (N·m).
    pub m: V3,
}

impl KState {
    /// A state from f64 inputs, each taken exactly: t = t0/|t0|, d1 = the normalized part of
    /// `d1` orthogonal to t (Gram–Schmidt), d2 = t × d1 (right-handed: d1 × d2 = d3). The
    /// kernel normalizes within its tolerance; an input frame orthonormal to rounding makes the
    /// two interpretations differ by O(eps), inside the budgets' scale.
    pub fn from_f64(r0: [f64; 3], t0: [f64; 3], d1: [f64; 3], m: [f64; 3]) -> KState {
        let t0 = v3(t0);
        let nt = norm(&t0);
        let t: V3 = t0.map(|x| x / &nt);
        let d1 = v3(d1);
        let p = dot(&d1, &t);
        let mut q: V3 = d1;
        for i in 0..3 {
            q[i] -= &p * &t[i];
        }
        let nq = norm(&q);
        let d1: V3 = q.map(|x| x / &nq);
        let d2 = cross(&t, &d1);
        KState {
            r: v3(r0),
            d: [d1, d2, t],
            m: v3(m),
        }
    }

    /// The tangent d3.
    pub fn t(&self) -> &V3 {
        &self.d[2]
    }
}

/// The equations' constants and the integrator's settings.
#[derive(Clone, Debug)]
pub struct Kirchhoff {
    /// Bending rigidity K0.
    pub k0: Float,
    /// Twisting rigidity K3.
    pub k3: Float,
    /// Internal force F (constant).
    pub f: V3,
    /// Taylor order N.
    pub order: usize,
    /// Local truncation tolerance τ (dimensionless: the frame's coefficients).
    pub tol: Float,
}

/// Taylor coefficients of one step.
struct Coeffs {
    r: Vec<V3>,
    d: [Vec<V3>; 3],
    m: Vec<V3>,
}

/// The result of a run: the states at the requested σ (input order) and the number of steps.
#[derive(Clone, Debug)]
pub struct Solution {
    /// States at the requested σ.
    pub states: Vec<KState>,
    /// Taylor steps taken (both directions).
    pub steps: usize,
}

impl Kirchhoff {
    /// The system with rigidities `k0`, `k3` and force `f`, order 24 and τ = 2^-80.
    pub fn new(k0: f64, k3: f64, f: [f64; 3]) -> Kirchhoff {
        Kirchhoff {
            k0: fl(k0),
            k3: fl(k3),
            f: v3(f),
            order: 24,
            tol: Float::with_val(PREC, Float::i_exp(1, -80)),
        }
    }

    /// The same system with another order and tolerance τ = 2^-`tol_bits`.
    pub fn with_settings(mut self, order: usize, tol_bits: i32) -> Kirchhoff {
        self.order = order;
        self.tol = Float::with_val(PREC, Float::i_exp(1, -tol_bits));
        self
    }

    /// The Taylor coefficients 0..=N of the solution through `y`.
    fn coeffs(&self, y: &KState) -> Coeffs {
        let n = self.order;
        let inv_k0 = Float::with_val(PREC, self.k0.recip_ref());
        let cp = Float::with_val(PREC, self.k3.recip_ref()) - &inv_k0;
        let mut r: Vec<V3> = Vec::with_capacity(n + 1);
        let mut m: Vec<V3> = Vec::with_capacity(n + 1);
        let mut d: [Vec<V3>; 3] = [
            Vec::with_capacity(n + 1),
            Vec::with_capacity(n + 1),
            Vec::with_capacity(n + 1),
        ];
        // Auxiliary series: w = M·t, Ω.
        let mut w: Vec<Float> = Vec::with_capacity(n + 1);
        let mut om: Vec<V3> = Vec::with_capacity(n + 1);
        r.push(y.r.clone());
        m.push(y.m.clone());
        for i in 0..3 {
            d[i].push(y.d[i].clone());
        }
        let mut tmp = zero();
        for k in 0..n {
            // w_k = Σ_j M_j · t_{k−j}
            let mut wk = zero();
            for j in 0..=k {
                for c in 0..3 {
                    addmul(&mut wk, &m[j][c], &d[2][k - j][c], &mut tmp);
                }
            }
            w.push(wk);
            // Ω_k = M_k / K0 + (1/K3 − 1/K0) Σ_j w_j t_{k−j}
            let mut wt = v0();
            for j in 0..=k {
                for c in 0..3 {
                    addmul(&mut wt[c], &w[j], &d[2][k - j][c], &mut tmp);
                }
            }
            let mut omk = v0();
            for c in 0..3 {
                omk[c] = Float::with_val(PREC, &m[k][c] * &inv_k0);
                omk[c] += &cp * &wt[c];
            }
            om.push(omk);
            let kp1 = (k + 1) as u32;
            // r_{k+1} = t_k/(k+1), M_{k+1} = (F × t_k)/(k+1)
            let rk: V3 = d[2][k].clone().map(|x| x / kp1);
            r.push(rk);
            let mk = cross(&self.f, &d[2][k]).map(|x| x / kp1);
            m.push(mk);
            // d_{i,k+1} = Σ_j Ω_j × d_{i,k−j} / (k+1)
            for i in 0..3 {
                let mut acc = v0();
                for j in 0..=k {
                    add_cross(&mut acc, &om[j], &d[i][k - j], &mut tmp);
                }
                d[i].push(acc.map(|x| x / kp1));
            }
        }
        Coeffs { r, d, m }
    }

    /// The step from the last two orders' frame coefficients (`None`: all zero, a straight
    /// untwisted line or a rigid translation, any step is exact).
    fn step(&self, c: &Coeffs) -> Option<Float> {
        let n = self.order;
        let mut h: Option<Float> = None;
        for k in [n - 1, n] {
            let mut a = zero();
            for i in 0..3 {
                for x in c.d[i][k].iter() {
                    let ax = Float::with_val(PREC, x.abs_ref());
                    if ax > a {
                        a = ax;
                    }
                }
            }
            if a.is_zero() {
                continue;
            }
            // (τ / a)^(1/k)
            let hk = (Float::with_val(PREC, &self.tol / &a).ln() / k as u32).exp();
            h = Some(match h {
                Some(h0) if h0 < hk => h0,
                _ => hk,
            });
        }
        h.map(|h| h * 0.7f64)
    }

    /// The Taylor polynomial of `c` at δ (Horner).
    fn eval(c: &Coeffs, delta: &Float) -> KState {
        fn horner(cs: &[V3], delta: &Float) -> V3 {
            let mut acc = v0();
            for ck in cs.iter().rev() {
                for i in 0..3 {
                    acc[i] *= delta;
                    acc[i] += &ck[i];
                }
            }
            acc
        }
        KState {
            r: horner(&c.r, delta),
            d: [
                horner(&c.d[0], delta),
                horner(&c.d[1], delta),
                horner(&c.d[2], delta),
            ],
            m: horner(&c.m, delta),
        }
    }

    /// The states at each σ of `sigmas` (metres from the point of `y0`, either sign), marching
    /// from 0 in each direction.
    pub fn solve(&self, y0: &KState, sigmas: &[f64]) -> Solution {
        let mut out: Vec<Option<KState>> = vec![None; sigmas.len()];
        let mut steps = 0;
        for dir in [1.0f64, -1.0] {
            let mut idx: Vec<usize> = (0..sigmas.len())
                .filter(|&i| {
                    let s = sigmas[i];
                    if dir > 0.0 {
                        s >= 0.0
                    } else {
                        s < 0.0
                    }
                })
                .collect();
            idx.sort_by(|&a, &b| (sigmas[a].abs()).total_cmp(&sigmas[b].abs()));
            let mut y = y0.clone();
            let mut s0 = zero();
            let mut next = 0;
            while next < idx.len() {
                let c = self.coeffs(&y);
                steps += 1;
                let h = self.step(&c);
                // Serve every target inside this step.
                let reach = h.as_ref().map(|h| Float::with_val(PREC, &s0 + h));
                while next < idx.len() {
                    let target = fl(sigmas[idx[next]].abs());
                    let inside = match &reach {
                        Some(r) => target <= *r,
                        None => true,
                    };
                    if !inside {
                        break;
                    }
                    let delta = Float::with_val(PREC, &target - &s0) * dir;
                    out[idx[next]] = Some(Self::eval(&c, &delta));
                    next += 1;
                }
                match h {
                    Some(h) => {
                        let delta = Float::with_val(PREC, &h * dir);
                        y = Self::eval(&c, &delta);
                        s0 += &h;
                    }
                    None => break,
                }
            }
        }
        Solution {
            states: out
                .into_iter()
                .map(|s| s.expect("every σ served"))
                .collect(),
            steps,
        }
    }

    /// Hamiltonian H = |M|²/(2K0) + F·t + (M·t)²(1/K3 − 1/K0)/2 (conserved).
    pub fn hamiltonian(&self, y: &KState) -> Float {
        let mt = dot(&y.m, y.t());
        let cp =
            Float::with_val(PREC, self.k3.recip_ref()) - Float::with_val(PREC, self.k0.recip_ref());
        dot(&y.m, &y.m) / Float::with_val(PREC, &self.k0 * 2u32)
            + dot(&self.f, y.t())
            + Float::with_val(PREC, &mt * &mt) * cp / 2u32
    }

    /// M + r × F (conserved: (F × t) + (t × F) = 0).
    pub fn angular(&self, y: &KState) -> V3 {
        let rxf = cross(&y.r, &self.f);
        [
            Float::with_val(PREC, &y.m[0] + &rxf[0]),
            Float::with_val(PREC, &y.m[1] + &rxf[1]),
            Float::with_val(PREC, &y.m[2] + &rxf[2]),
        ]
    }
}

/// max over i, j of |d_i · d_j − δ_ij| (0 for an orthonormal frame).
pub fn orthonormality_defect(y: &KState) -> f64 {
    let mut e: f64 = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            let mut p = dot(&y.d[i], &y.d[j]);
            if i == j {
                p -= 1u32;
            }
            e = e.max(p.to_f64().abs());
        }
    }
    e
}

/// Rotation of `v` about the unit axis `u` by `angle` (Rodrigues).
fn rotate(v: &V3, u: &V3, angle: &Float) -> V3 {
    let (s, c) = Float::with_val(PREC, angle).sin_cos(zero());
    let uv = dot(u, v);
    let uxv = cross(u, v);
    let one_c = Float::with_val(PREC, 1u32 - &c);
    let mut out = v0();
    for i in 0..3 {
        out[i] = Float::with_val(PREC, &v[i] * &c);
        out[i] += &uxv[i] * &s;
        out[i] += Float::with_val(PREC, &uv * &one_c) * &u[i];
    }
    out
}

/// The force-free solution (F = 0) in closed form, for the self-test: M is constant, the
/// tangent precesses about M̂ at the rate ω = |M|/K0 and the section spins about the tangent at
/// c = (M·t0)(1/K3 − 1/K0): d_i(σ) = R(M̂, ωσ) R(t0, cσ) d_i(0) (since R(M̂, ωσ) t0 = t(σ));
/// r(σ) = r0 + (t0·M̂) M̂ σ + sin(ωσ)/ω t⊥ + (1 − cos ωσ)/ω M̂ × t⊥, t⊥ = t0 − (t0·M̂) M̂.
/// Requires M ≠ 0.
pub fn force_free_helix(k0: &Float, k3: &Float, y0: &KState, sigma: f64) -> KState {
    let s = fl(sigma);
    let nm = norm(&y0.m);
    let mh: V3 = y0.m.clone().map(|x| x / &nm);
    let omega = Float::with_val(PREC, &nm / k0);
    let t0 = y0.t();
    let mt = dot(&y0.m, t0);
    let cp = Float::with_val(PREC, k3.recip_ref()) - Float::with_val(PREC, k0.recip_ref());
    let spin = Float::with_val(PREC, &mt * &cp) * &s;
    let prec_angle = Float::with_val(PREC, &omega * &s);
    let d: [V3; 3] = [0, 1, 2].map(|i| rotate(&rotate(&y0.d[i], t0, &spin), &mh, &prec_angle));
    let tm = dot(t0, &mh);
    let mut tperp = t0.clone();
    for i in 0..3 {
        tperp[i] -= &tm * &mh[i];
    }
    let mxt = cross(&mh, &tperp);
    let (sn, cs) = prec_angle.clone().sin_cos(zero());
    let a = Float::with_val(PREC, &sn / &omega);
    let b = Float::with_val(PREC, 1u32 - &cs) / &omega;
    let ts = Float::with_val(PREC, &tm * &s);
    let mut r = y0.r.clone();
    for i in 0..3 {
        r[i] += &ts * &mh[i];
        r[i] += &a * &tperp[i];
        r[i] += &b * &mxt[i];
    }
    KState {
        r,
        d,
        m: y0.m.clone(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn max_dist(a: &KState, b: &KState) -> (f64, f64, f64) {
        let d = |x: &V3, y: &V3| {
            let z: V3 = [
                Float::with_val(PREC, &x[0] - &y[0]),
                Float::with_val(PREC, &x[1] - &y[1]),
                Float::with_val(PREC, &x[2] - &y[2]),
            ];
            norm(&z).to_f64()
        };
        let fr = (0..3).map(|i| d(&a.d[i], &b.d[i])).fold(0.0, f64::max);
        (d(&a.r, &b.r), fr, d(&a.m, &b.m))
    }

    /// A generic loaded state: K0 = 2, K3 = 1.3, |F| = 3 (μ̃ ≈ 0.82), σ to ±25 (≈ 30 μ̃).
    fn generic() -> (Kirchhoff, KState) {
        let sys = Kirchhoff::new(2.0, 1.3, [0.6, -2.1, 2.05]);
        let y0 = KState::from_f64(
            [0.3, -0.2, 1.0],
            [0.48, 0.6, 0.64],
            [0.8, -0.6, 0.0],
            [1.1, 0.4, -2.3],
        );
        (sys, y0)
    }

    #[test]
    fn invariants_conserved() {
        let (sys, y0) = generic();
        let sig = [25.0, -25.0, 7.5, -3.25];
        let sol = sys.solve(&y0, &sig);
        let h0 = sys.hamiltonian(&y0);
        let l0 = sys.angular(&y0);
        let w0 = dot(&y0.m, y0.t());
        for y in &sol.states {
            assert!(
                orthonormality_defect(y) < 1e-24,
                "{}",
                orthonormality_defect(y)
            );
            let dh = Float::with_val(PREC, sys.hamiltonian(y) - &h0)
                .abs()
                .to_f64();
            assert!(dh < 1e-24, "H drift {dh}");
            let dw = Float::with_val(PREC, dot(&y.m, y.t()) - &w0).abs().to_f64();
            assert!(dw < 1e-24, "M·t drift {dw}");
            let l = sys.angular(y);
            let dl: V3 = [0, 1, 2].map(|i| Float::with_val(PREC, &l[i] - &l0[i]));
            assert!(norm(&dl).to_f64() < 1e-24);
        }
        println!("invariants: {} steps for σ ∈ ±25", sol.steps);
        assert!(sol.steps > 20, "steps {}", sol.steps);
    }

    #[test]
    fn step_halving_agrees() {
        // Default (N = 24, τ = 2^-80) against N = 40, τ = 2^-150 (steps about 0.7 as long
        // relative to the radius of convergence, truncation 2^-70 smaller): the default must be
        // right to far below f64's eps over ±30 μ̃.
        let (sys, y0) = generic();
        let fine = sys.clone().with_settings(40, 150);
        let sig = [25.0, -25.0, 1.0];
        let a = sys.solve(&y0, &sig);
        let b = fine.solve(&y0, &sig);
        assert!(b.steps > a.steps);
        for (x, y) in a.states.iter().zip(b.states.iter()) {
            let (dr, df, dm) = max_dist(x, y);
            println!("step halving: |Δr| {dr:e} |Δd| {df:e} |ΔM| {dm:e}");
            assert!(dr < 1e-24 && df < 1e-24 && dm < 1e-24, "{dr} {df} {dm}");
        }
    }

    #[test]
    fn force_free_is_the_helix() {
        let sys = Kirchhoff::new(1.5, 0.7, [0.0, 0.0, 0.0]);
        let y0 = KState::from_f64(
            [1.0, 2.0, -0.5],
            [0.0, 0.6, 0.8],
            [1.0, 0.0, 0.0],
            [0.9, -1.2, 0.35],
        );
        let sig = [40.0, -40.0, 3.3, -0.01];
        let sol = sys.solve(&y0, &sig);
        for (y, &s) in sol.states.iter().zip(sig.iter()) {
            let e = force_free_helix(&sys.k0, &sys.k3, &y0, s);
            let (dr, df, dm) = max_dist(y, &e);
            println!("helix σ={s}: |Δr| {dr:e} |Δd| {df:e} |ΔM| {dm:e}");
            assert!(
                dr < 1e-24 && df < 1e-24 && dm < 1e-24,
                "σ={s}: {dr} {df} {dm}"
            );
        }
        // A wrong twist term would be caught: the spin about t is visible in d1.
        let wrong = force_free_helix(&sys.k0, &sys.k0, &y0, 40.0);
        let (_, df, _) = max_dist(&sol.states[0], &wrong);
        assert!(df > 1e-3);
    }

    #[test]
    fn straight_untwisted_rod_is_exact() {
        // F along t, M = 0: the solution is the straight line, all higher coefficients vanish.
        let sys = Kirchhoff::new(1.0, 1.0, [0.0, 0.0, -2.0]);
        let y0 = KState::from_f64([0.0; 3], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0; 3]);
        let sol = sys.solve(&y0, &[5.0, -5.0]);
        assert_eq!(sol.states[0].r[2].to_f64(), 5.0);
        assert_eq!(sol.states[1].r[2].to_f64(), -5.0);
    }
}
