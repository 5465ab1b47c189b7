//! The Newton iteration (dogleg or damped steps in a trust region), the Jacobian and the
//! continuation in the tip pose (method: module docs of `bvp`).
use super::geom::{rotate_frame, rotation_vector};
use super::linalg::{
    broyden, dogleg, impose_images, mat_vec, norm2, project_out_pair, vg, vs, M6, V6,
};
use super::{BvpError, BvpKind, BvpOptions, BvpSolution, Guess, Loads};
use crate::vec3::{add, cross, dot, norm, scale, sub};
use crate::world::{Stiffness, WorldError, WorldRod, WorldState};
use elastica_real::Real;

/// The tip condition.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Target<T> {
    /// Tip pose: position and frame rows.
    Clamped {
        position: [T; 3],
        frame: [[T; 3]; 3],
    },
    /// Tip position, zero tip moment.
    Pinned { position: [T; 3] },
}

impl<T: Real> Target<T> {
    pub(crate) fn position(&self) -> [T; 3] {
        match self {
            Target::Clamped { position, .. } | Target::Pinned { position } => *position,
        }
    }
}

/// One boundary-value problem (validated inputs).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Problem<T> {
    pub(crate) k: Stiffness<T>,
    pub(crate) len: T,
    /// Force scale K0/L², moment scale K0/L.
    pub(crate) fs: T,
    pub(crate) msc: T,
    pub(crate) r0: [T; 3],
    pub(crate) frame0: [[T; 3]; 3],
    pub(crate) target: Target<T>,
    /// Unknowns: 6 (clamped) or 3 (pinned).
    pub(crate) n: usize,
}

/// A point of the iteration: unknowns, residual, the rod.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Point<T> {
    pub(crate) x: V6<T>,
    pub(crate) r: V6<T>,
    pub(crate) rod: WorldRod<T>,
    /// The tip state (clamped problems; the exact Jacobi directions need it).
    tip: Option<WorldState<T>>,
}

/// How one Newton solve ended.
struct Run<T> {
    pt: Point<T>,
    jac: M6<T>,
    converged: bool,
    best: T,
}

/// Iteration and evaluation counters of a whole solve.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Counters {
    pub(crate) iterations: u32,
    pub(crate) evaluations: u32,
}

impl Counters {
    /// The error of a solve that did not converge: its best residual, the iterations spent.
    fn no_convergence<T: Real>(&self, residual: T) -> BvpError {
        BvpError::NoConvergence {
            residual: residual.to_f64(),
            iterations: self.iterations,
        }
    }
}

/// A load direction (δF, δM0) and its tip image (δr, δθ).
type Direction<T> = ([T; 3], [T; 3], [T; 3], [T; 3]);

/// The step of the Newton iteration.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Step {
    /// Powell's dogleg in a trust region: the full Newton step whenever it fits (fast from a
    /// rough start; it may move far along a nearly singular direction).
    Dogleg,
    /// Levenberg–Marquardt with damping μ from 1e-10 |J|², ÷10 after a good step, ×4 after a
    /// rejected one (stays near its start along nearly singular directions: continuation
    /// steps).
    Damped,
    /// `Damped` from a start the caller puts near the solution (a warm start or a guess of
    /// loads): the first trust radius ½ max(1, |x|) instead of 2 max(1, |x|).
    DampedNear,
}

/// Central differences (step ε^(1/3)) where the working precision is too coarse for forward
/// ones: f32, whose forward-difference error √(64 ε) ≈ 3e-3 is above the weak singular values
/// of nearly straight rods.
fn central_differences<T: Real>() -> bool {
    T::EPS > T::c(1e-10)
}

/// Difference step h = √(64 ε) (module docs of `bvp`).
pub(crate) fn fd_step<T: Real>() -> T {
    (T::c(64.0) * T::EPS).sqrt()
}

impl<T: Real> Problem<T> {
    pub(crate) fn new(
        k: Stiffness<T>,
        len: T,
        r0: [T; 3],
        frame0: [[T; 3]; 3],
        target: Target<T>,
    ) -> Self {
        let msc = k.k0 / len;
        let fs = msc / len;
        let n = match target {
            Target::Clamped { .. } => 6,
            Target::Pinned { .. } => 3,
        };
        Problem {
            k,
            len,
            fs,
            msc,
            r0,
            frame0,
            target,
            n,
        }
    }

    fn kind(&self) -> BvpKind {
        match self.target {
            Target::Clamped { .. } => BvpKind::Clamped,
            Target::Pinned { .. } => BvpKind::Pinned,
        }
    }

    /// Base loads of the scaled unknowns for the real target (pinned: M0 = F × (r0 − r1)).
    pub(crate) fn loads(&self, x: &V6<T>) -> Loads<T> {
        self.loads_for(x, &self.target)
    }

    /// Base loads of the scaled unknowns for the target `tg` (pinned: M0 = F × (r0 − r1(tg)),
    /// so that every continuation pose is solved with its own zero tip moment).
    fn loads_for(&self, x: &V6<T>, tg: &Target<T>) -> Loads<T> {
        let force = [self.fs * vg(x, 0), self.fs * vg(x, 1), self.fs * vg(x, 2)];
        let moment = match tg {
            Target::Clamped { .. } => [
                self.msc * vg(x, 3),
                self.msc * vg(x, 4),
                self.msc * vg(x, 5),
            ],
            Target::Pinned { position } => cross(force, sub(self.r0, *position)),
        };
        Loads { force, moment }
    }

    /// Scaled unknowns of base loads.
    pub(crate) fn unknowns(&self, l: &Loads<T>) -> V6<T> {
        let [f0, f1, f2] = l.force;
        let [m0, m1, m2] = l.moment;
        let mut x = [
            f0 / self.fs,
            f1 / self.fs,
            f2 / self.fs,
            m0 / self.msc,
            m1 / self.msc,
            m2 / self.msc,
        ];
        if self.n == 3 {
            for v in x.iter_mut().skip(3) {
                *v = T::ZERO;
            }
        }
        x
    }

    /// The rod of the unknowns x for the target `tg`.
    fn rod(&self, x: &V6<T>, tg: &Target<T>) -> Result<WorldRod<T>, WorldError> {
        let l = self.loads_for(x, tg);
        let [d1, _, t0] = self.frame0;
        WorldRod::from_state(self.k, self.r0, t0, Some(d1), l.force, l.moment)
    }

    /// The convergence measure of a residual vector: max(|Δr|/L, |ω|) (clamped), |Δr|/L
    /// (pinned; its tip moment F × (r(L) − r1) is then |F| L²/K0 times that in units K0/L).
    pub(crate) fn metric(&self, x: &V6<T>, r: &V6<T>) -> T {
        let [a, b, c, d, e, f] = *r;
        let p = norm([a, b, c]);
        match self.target {
            Target::Clamped { .. } => p.max(norm([d, e, f])),
            Target::Pinned { .. } => {
                let _ = x;
                p
            }
        }
    }

    /// Residual of x against the target `tg` (a continuation pose or the real target).
    fn eval(&self, x: &V6<T>, tg: &Target<T>, c: &mut Counters) -> Result<Point<T>, WorldError> {
        c.evaluations = c.evaluations.saturating_add(1);
        let rod = self.rod(x, tg)?;
        self.point(x, rod, tg)
    }

    /// The residual of x alone (difference columns: the rod is not kept, nor moved).
    fn eval_residual(
        &self,
        x: &V6<T>,
        tg: &Target<T>,
        c: &mut Counters,
    ) -> Result<V6<T>, WorldError> {
        c.evaluations = c.evaluations.saturating_add(1);
        let rod = self.rod(x, tg)?;
        self.residual(&rod, tg).map(|(r, _)| r)
    }

    /// The residual of `rod` (built from the unknowns `x`) against the target `tg`.
    fn point(&self, x: &V6<T>, rod: WorldRod<T>, tg: &Target<T>) -> Result<Point<T>, WorldError> {
        let (r, tip) = self.residual(&rod, tg)?;
        Ok(Point { x: *x, r, rod, tip })
    }

    /// The residual of `rod` against the target `tg`, and its tip state (clamped targets).
    fn residual(
        &self,
        rod: &WorldRod<T>,
        tg: &Target<T>,
    ) -> Result<(V6<T>, Option<WorldState<T>>), WorldError> {
        let inv = T::ONE / self.len;
        let mut r = [T::ZERO; 6];
        let mut tip = None;
        match tg {
            Target::Clamped { position, frame } => {
                let st = rod.state(self.len)?;
                tip = Some(st);
                let [a, b, cc] = scale(inv, sub(st.position, *position));
                let [w0, w1, w2] = rotation_vector(&st.frame, frame);
                r = [a, b, cc, w0, w1, w2];
            }
            Target::Pinned { position } => {
                let p = rod.position(self.len)?;
                let [a, b, cc] = scale(inv, sub(p, *position));
                vs(&mut r, 0, a);
                vs(&mut r, 1, b);
                vs(&mut r, 2, cc);
            }
        }
        if !r.iter().all(|v| v.is_finite()) {
            return Err(WorldError::NotFinite);
        }
        Ok((r, tip))
    }

    /// Difference Jacobian at `pt`: along the directions the closed-form Jacobi fields leave
    /// open ([`Problem::exact_pairs`]: the orthonormal complement of their q_i, by Gram–Schmidt
    /// of the unit vectors), so a clamped Jacobian costs 3 rods instead of 6 where those fields
    /// exist. Forward differences with step `fd_step` · max(1, |x|∞) along a unit direction (a
    /// backward one where the forward point is refused); central ones with step
    /// ε^(1/3) · max(1, |x|∞) where [`central_differences`] (f32), one-sided where a side is
    /// refused.
    fn jacobian(
        &self,
        pt: &Point<T>,
        tg: &Target<T>,
        c: &mut Counters,
    ) -> Result<M6<T>, WorldError> {
        let n = self.n;
        let (qs, bs, nq) = self.exact_pairs(pt);
        let mut basis = [[T::ZERO; 6]; 6];
        let mut nb = 0usize;
        for (q, slot) in qs.iter().zip(basis.iter_mut()).take(nq) {
            *slot = *q;
            nb += 1;
        }
        let first_fd = nb;
        for e in 0..n {
            if nb >= n {
                break;
            }
            let mut v = [T::ZERO; 6];
            vs(&mut v, e, T::ONE);
            for b in basis.iter().take(nb) {
                let p = v
                    .iter()
                    .zip(b.iter())
                    .fold(T::ZERO, |a, (&x, &y)| a + x * y);
                for (ve, &be) in v.iter_mut().zip(b.iter()) {
                    *ve = *ve - p * be;
                }
            }
            let nn = norm2(&v).sqrt();
            if nn > T::c(0.1) {
                if let Some(slot) = basis.get_mut(nb) {
                    *slot = v.map(|x| x / nn);
                    nb += 1;
                }
            }
        }
        let xmax = pt.x.iter().fold(T::ONE, |a, &v| a.max(v.abs()));
        let central = central_differences::<T>();
        let h = if central {
            T::EPS.cbrt() * xmax
        } else {
            fd_step::<T>() * xmax
        };
        let mut j = [[T::ZERO; 6]; 6];
        for (k, w) in basis.iter().enumerate().take(nb) {
            let image = if k < first_fd {
                bs.get(k).copied()
            } else {
                let at = |sgn: T, c: &mut Counters| {
                    let x: V6<T> = core::array::from_fn(|i| vg(&pt.x, i) + sgn * h * vg(w, i));
                    self.eval_residual(&x, tg, c).ok()
                };
                let plus = at(T::ONE, c);
                let minus = if central || plus.is_none() {
                    at(-T::ONE, c)
                } else {
                    None
                };
                let diff = |a: &V6<T>, b: &V6<T>, den: T| -> V6<T> {
                    core::array::from_fn(|i| (vg(a, i) - vg(b, i)) / den)
                };
                match (plus, minus) {
                    (Some(p), Some(m)) => Some(diff(&p, &m, T::TWO * h)),
                    (Some(p), None) => Some(diff(&p, &pt.r, h)),
                    (None, Some(m)) => Some(diff(&pt.r, &m, h)),
                    (None, None) => None,
                }
            };
            let Some(b) = image else {
                return Err(WorldError::NotFinite);
            };
            // J += b wᵀ
            for (row, &bi) in j.iter_mut().zip(b.iter()) {
                for (e, &we) in row.iter_mut().zip(w.iter()) {
                    *e = *e + bi * we;
                }
            }
        }
        Ok(j)
    }

    /// Three directions of the clamped Jacobian in closed form, from the symmetries of the
    /// Kirchhoff equations (each a Jacobi field with the base pose held):
    /// - scaling r ↦ c r(σ/c): (δF, δM0) = (−2F, −M0), tip (δr, δθ) = (Δr − L t(L), −L Ω(L));
    /// - a turn of the whole rod about the base tangent's line, its sections turned back about
    ///   their tangents (isotropic bending): (t0 × F, t0 × M0), tip (t0 × Δr, t0 − t(L));
    /// - a shift of the base along the rod, undone by a rigid motion:
    ///   (−Ω0 × F, F × t0 − Ω0 × M0), tip (t(L) − t0 − Ω0 × Δr, Ω(L) − Ω0);
    ///
    /// with Δr = r(L) − r0 and the Darboux vector Ω = M/K0 + (M·t)(1/K3 − 1/K0) t (ERRATA
    /// B20). In residual coordinates δω = J_l⁻¹(ω) δθ (the inverse left Jacobian of SO(3) at
    /// the residual rotation ω); directions shorter than 1e-3 of their input are dropped
    /// (F = 0, or F ∥ t0 ∥ M0, where they vanish).
    ///
    /// After an accepted step d with residual change Δr (`secant`), Broyden's secant
    /// J d = Δr and the exact directions hold together: the set is u = d/|d| (image Δr/|d|)
    /// and the q_i taken ⟂ u and orthonormalized, their images b_i corrected by the same
    /// combinations of Δr/|d| (q_i below 0.1 after that are dropped: nearly along d). The
    /// update J ← J + Σ (c_k − J u_k) u_kᵀ over that orthonormal set makes J reproduce every
    /// c_k at no rod construction. Applied one after the other instead, each would undo part
    /// of the other where d is not ⟂ the q_i: the exact directions broke the secant and warm
    /// starts fell back to linear convergence.
    fn secant_and_exact(&self, j: &mut M6<T>, pt: &Point<T>, secant: Option<(&V6<T>, &V6<T>)>) {
        let (qs, bs, nq) = self.exact_pairs(pt);
        let mut us = [[T::ZERO; 6]; 4];
        let mut cs = [[T::ZERO; 6]; 4];
        let mut nu = 0usize;
        if let (Some((d, dr)), Some(u0), Some(c0)) = (secant, us.first_mut(), cs.first_mut()) {
            let dn = norm2(d).sqrt();
            if dn > T::ZERO {
                *u0 = d.map(|v| v / dn);
                *c0 = dr.map(|v| v / dn);
                nu = 1;
            }
        }
        for (q, b) in qs.iter().zip(bs.iter()).take(nq) {
            let (mut q, mut b) = (*q, *b);
            project_out_pair(
                &mut q,
                &mut b,
                us.get(..nu).unwrap_or(&[]),
                cs.get(..nu).unwrap_or(&[]),
            );
            let nn = norm2(&q).sqrt();
            if nn > T::c(0.1) {
                if let (Some(u), Some(cu)) = (us.get_mut(nu), cs.get_mut(nu)) {
                    *u = q.map(|v| v / nn);
                    *cu = b.map(|v| v / nn);
                    nu += 1;
                }
            }
        }
        impose_images(j, us.get(..nu).unwrap_or(&[]), cs.get(..nu).unwrap_or(&[]));
    }

    /// The orthonormalized exact directions q_i and their images b_i = J q_i
    /// ([`Problem::exact_directions`]), and how many there are.
    fn exact_pairs(&self, pt: &Point<T>) -> ([V6<T>; 3], [V6<T>; 3], usize) {
        let mut qs = [[T::ZERO; 6]; 3];
        let mut bs = [[T::ZERO; 6]; 3];
        let mut nq = 0usize;
        let Some(st) = pt.tip else {
            return (qs, bs, 0);
        };
        if self.n != 6 {
            return (qs, bs, 0);
        }
        let l = self.loads(&pt.x);
        let (k0, k3) = (self.k.k0, self.k.k3);
        let darboux = |m: [T; 3], t: [T; 3]| {
            add(
                scale(T::ONE / k0, m),
                scale(dot(m, t) * (T::ONE / k3 - T::ONE / k0), t),
            )
        };
        let [_, _, t0] = self.frame0;
        let [_, _, tl] = st.frame;
        let om0 = darboux(l.moment, t0);
        let oml = darboux(st.moment, tl);
        let dr = sub(st.position, self.r0);
        let (f, m0) = (l.force, l.moment);
        let lens = self.len;
        // the magnitudes of the terms each direction and image is formed from (scaled as q
        // and b): both are differences that vanish on symmetric rods (the shift direction of a
        // circle: Ω0 ∥ M0, F = 0, and its image t(L) − t0 − Ω0 × Δr = 0), where only their
        // rounding is left
        let (nf, nm) = (norm(f) / self.fs, norm(m0) / self.msc);
        let (no0, nol, ndr) = (norm(om0), norm(oml), norm(dr) / lens);
        let dirs: [(Direction<T>, T, T); 3] = [
            (
                (
                    scale(-T::TWO, f),
                    scale(-T::ONE, m0),
                    sub(dr, scale(lens, tl)),
                    scale(-lens, oml),
                ),
                T::TWO * nf + nm,
                ndr + T::ONE + lens * nol,
            ),
            (
                (cross(t0, f), cross(t0, m0), cross(t0, dr), sub(t0, tl)),
                nf + nm,
                ndr + T::TWO,
            ),
            (
                (
                    scale(-T::ONE, cross(om0, f)),
                    sub(cross(f, t0), cross(om0, m0)),
                    sub(sub(tl, t0), cross(om0, dr)),
                    sub(oml, om0),
                ),
                no0 * nf + (nf / lens + no0 * nm),
                (T::TWO / lens + no0 * ndr) + nol + no0,
            ),
        ];
        let [_, _, _, w0, w1, w2] = pt.r;
        let w = [w0, w1, w2];
        let sq_eps = T::EPS.sqrt();
        for ((df, dm, dpos, dth), q_terms, b_terms) in dirs {
            let [a0, a1, a2] = scale(T::ONE / self.fs, df);
            let [a3, a4, a5] = scale(T::ONE / self.msc, dm);
            let mut q = [a0, a1, a2, a3, a4, a5];
            let [b0, b1, b2] = scale(T::ONE / lens, dpos);
            let [b3, b4, b5] = super::geom::inv_left_jacobian(w, dth);
            let mut b = [b0, b1, b2, b3, b4, b5];
            project_out_pair(
                &mut q,
                &mut b,
                qs.get(..nq).unwrap_or(&[]),
                bs.get(..nq).unwrap_or(&[]),
            );
            let nn = norm2(&q).sqrt();
            // kept where q stands out of its terms by 1e3 and the image's rounding
            // (ε · its terms) is below √ε of it
            let ok = nn > T::c(1e-3) * q_terms
                && nn > sq_eps * b_terms
                && nn > T::ZERO
                && b.iter().all(|v| v.is_finite());
            if !ok {
                continue;
            }
            let inv = T::ONE / nn;
            if let (Some(qs_i), Some(bs_i)) = (qs.get_mut(nq), bs.get_mut(nq)) {
                *qs_i = q.map(|v| v * inv);
                *bs_i = b.map(|v| v * inv);
                nq += 1;
            }
        }
        (qs, bs, nq)
    }

    /// Trust-region Newton (Powell's dogleg) from `pt` towards `tg` until the metric is ≤ tol
    /// or `max_it` iterations (method: module docs of `bvp`).
    fn lm(
        &self,
        mut pt: Point<T>,
        jac: Option<M6<T>>,
        tg: &Target<T>,
        tol: T,
        max_it: u32,
        step: Step,
        c: &mut Counters,
    ) -> Result<Run<T>, WorldError> {
        let n = self.n;
        let start = self.metric(&pt.x, &pt.r);
        let (mut j, mut fresh) = match jac {
            Some(j) => (j, false),
            None => match self.jacobian(&pt, tg, c) {
                Ok(j) => (j, true),
                // a start that already meets the tolerance is the answer even where the
                // Jacobian cannot be formed there (a difference step leaves the domain)
                Err(_) if start <= tol => {
                    return Ok(Run {
                        pt,
                        jac: [[T::ZERO; 6]; 6],
                        converged: true,
                        best: start,
                    })
                }
                Err(e) => return Err(e),
            },
        };
        let mut best = start;
        // the first trust radius: 2 max(1, |x|), and ½ max(1, |x|) from a start near the
        // solution (warm starts, guesses: a longer first move is no local correction there,
        // and each of its rejections costs a difference Jacobian)
        let radius = match step {
            Step::Dogleg | Step::Damped => T::TWO,
            Step::DampedNear => T::HALF,
        };
        let mut delta = radius * norm2(&pt.x).sqrt().max(T::ONE);
        let scale0 = super::linalg::max_col2(&j).max(T::EPS);
        let mut mu = T::c(1e-10) * scale0;
        for _ in 0..max_it {
            let rn = self.metric(&pt.x, &pt.r);
            best = best.min(rn);
            if rn <= tol {
                return Ok(Run {
                    pt,
                    jac: j,
                    converged: true,
                    best,
                });
            }
            c.iterations = c.iterations.saturating_add(1);
            let used_fresh = fresh;
            let d = if step != Step::Dogleg {
                let mut d = [T::ZERO; 6];
                for _ in 0..4 {
                    if let Some(x) = super::linalg::lm_step(&j, &pt.r, n, mu) {
                        d = x;
                        break;
                    }
                    mu = (mu * T::c(10.0)).max(T::c(1e-12) * scale0);
                }
                let dn = norm2(&d).sqrt();
                if dn > delta {
                    d.map(|v| v * (delta / dn))
                } else {
                    d
                }
            } else {
                dogleg(&j, &pt.r, n, delta)
            };
            let dn = norm2(&d).sqrt();
            // the step reaches the trust region's edge: slow progress is then the radius's,
            // not the model's
            let at_edge = dn >= T::c(0.999) * delta;
            let mut accepted = false;
            if dn > T::ZERO {
                let x: V6<T> = core::array::from_fn(|i| vg(&pt.x, i) + vg(&d, i));
                let f0 = norm2(&pt.r);
                let jd = mat_vec(&j, &d);
                let lin: V6<T> = core::array::from_fn(|i| vg(&pt.r, i) + vg(&jd, i));
                let pred = f0 - norm2(&lin);
                if let Ok(np) = self.eval(&x, tg, c) {
                    let dr: V6<T> = core::array::from_fn(|i| vg(&np.r, i) - vg(&pt.r, i));
                    let f1 = norm2(&np.r);
                    let rho = if pred > T::ZERO {
                        (f0 - f1) / pred
                    } else {
                        -T::ONE
                    };
                    // the secant holds whether or not the step is taken; one shorter than the
                    // difference step is dominated by the residual's rounding
                    let secant = dn >= fd_step::<T>();
                    if rho > T::c(1e-4) && f1 < f0 {
                        pt = np;
                        accepted = true;
                        // the secant along d and the exact directions at the new point
                        // together (the latter taken ⟂ d, so neither undoes the other)
                        self.secant_and_exact(&mut j, &pt, secant.then_some((&d, &dr)));
                        fresh = fresh && !secant;
                        if rho < T::c(0.25) {
                            mu = mu * T::TWO;
                        } else if rho > T::c(0.75) {
                            mu = mu * T::c(0.1);
                        }
                        if rho < T::c(0.25) {
                            delta = delta * T::HALF;
                        } else if rho > T::c(0.75) || dn < T::HALF * delta {
                            delta = delta.max(T::TWO * dn);
                        }
                        // slow progress (|r| down by less than 4) on a step inside the trust
                        // region: the secant model is not in its superlinear range, a fresh
                        // difference Jacobian
                        if f1 > T::c(0.0625) * f0 && !at_edge && self.metric(&pt.x, &pt.r) > tol {
                            j = self.jacobian(&pt, tg, c)?;
                            fresh = true;
                        }
                    } else if secant {
                        broyden(&mut j, &d, &dr);
                        fresh = false;
                    }
                }
            }
            if !accepted {
                mu = (mu * T::c(4.0)).max(T::c(1e-12) * scale0);
                if used_fresh {
                    delta = delta.min(dn) * T::c(0.25);
                } else {
                    // the secant model misled: a fresh difference Jacobian at the current
                    // point, the radius kept (the model is blamed, not the radius)
                    j = self.jacobian(&pt, tg, c)?;
                    fresh = true;
                }
                if !(delta > T::EPS * norm2(&pt.x).sqrt().max(T::ONE)) {
                    break;
                }
            }
        }
        let rn = self.metric(&pt.x, &pt.r);
        best = best.min(rn);
        Ok(Run {
            pt,
            jac: j,
            converged: rn <= tol,
            best,
        })
    }

    /// The pinned start without a guess: a lateral tip force towards the target of the size
    /// that deflects a linear cantilever by the target's offset ⟂ t0 (F L²/K0 = 3 δ⊥/L, at
    /// most 3).
    fn start_cantilever(&self) -> V6<T> {
        let [_, _, t0] = self.frame0;
        let dv = sub(self.target.position(), self.r0);
        let [d1, _, _] = self.frame0;
        let mut perp = sub(dv, scale(dot(dv, t0), t0));
        let mut d = norm(perp) / self.len;
        // on the base tangent's line (end-shortening): bend towards d1 by the offset of an
        // arc of the same chord, √(1 − |r1 − r0|/L)/2 (breaks the rotational symmetry)
        let short = (T::ONE - norm(dv) / self.len).max(T::ZERO);
        let d_sym = short.sqrt() * T::HALF;
        if !(d > T::c(1e-3) * d_sym) {
            perp = scale(self.len, d1);
            d = T::ONE;
        }
        let mag = (T::THREE * d.max(d_sym)).min(T::THREE);
        let [a, b, cc] = scale(mag / (d * self.len), perp);
        [a, b, cc, T::ZERO, T::ZERO, T::ZERO]
    }

    /// The small-deflection start (clamped): the loads of the linear cantilever (Euler–Bernoulli
    /// beam along t0, load-free in its axis) with the target's lateral offset D⊥ and tip
    /// rotation ω (D1 = exp([ω]×) D0): lateral tangent change τ = ω × t0, then
    /// F⊥ L²/K0 = 12 (D⊥/L − τ/2), M0⊥ L/K0 = t0 × (6 D⊥/L − 2 τ) (from
    /// τ = (L M0 × t0 − L² F⊥/2)/K0 and D⊥ = (L² M0 × t0/2 − L³ F⊥/6)/K0) and the twist
    /// M0·t0 = K3 (ω·t0)/L; no axial force.
    fn start_linear(&self) -> V6<T> {
        let Target::Clamped { position, frame } = self.target else {
            return self.start_cantilever();
        };
        let [_, _, t0] = self.frame0;
        let dv = scale(T::ONE / self.len, sub(position, self.r0));
        let dp = sub(dv, scale(dot(dv, t0), t0));
        let w = rotation_vector(&frame, &self.frame0);
        let tau = cross(w, t0);
        let [a0, a1, a2] = scale(T::c(12.0), sub(dp, scale(T::HALF, tau)));
        let mb = cross(t0, sub(scale(T::c(6.0), dp), scale(T::TWO, tau)));
        let [a3, a4, a5] = add(mb, scale(self.k.k3 / self.k.k0 * dot(w, t0), t0));
        [a0, a1, a2, a3, a4, a5]
    }

    /// The start rod without a guess: the force-free circle whose chord matches
    /// |r1 − r0| (module docs of `bvp`), or the straight rod.
    fn start_circle(&self) -> V6<T> {
        let [d1, _, t0] = self.frame0;
        let dv = sub(self.target.position(), self.r0);
        let c = norm(dv) / self.len;
        // n̂: the part of r1 − r0 ⟂ t0, else the tip tangent's, else d1
        let perp = |v: [T; 3]| sub(v, scale(dot(v, t0), t0));
        let mut nv = perp(dv);
        if !(norm(nv) > T::c(1e-3) * norm(dv)) {
            nv = match self.target {
                Target::Clamped {
                    frame: [_, _, t1], ..
                } => perp(t1),
                Target::Pinned { .. } => d1,
            };
        }
        if !(norm(nv) > T::c(1e-3)) {
            nv = d1;
        }
        let nn = norm(nv);
        let nhat = scale(T::ONE / nn, nv);
        // sin(x)/x = c, x = κL/2 ∈ (0, π): bisection (60 halvings, f64's resolution)
        let (mut lo, mut hi) = (T::ZERO, T::PI);
        for _ in 0..60 {
            let mid = (lo + hi) * T::HALF;
            let s = if mid > T::ZERO {
                mid.sin() / mid
            } else {
                T::ONE
            };
            if s > c {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let xh = (lo + hi) * T::HALF;
        let kappa_l = T::TWO * xh; // κ L
        let b = cross(t0, nhat);
        let m = scale(kappa_l, b); // M0 L/K0
        let [a0, a1, a2] = m;
        [T::ZERO, T::ZERO, T::ZERO, a0, a1, a2]
    }

    /// The target at s ∈ [0, 1] on the path from the pose `from` (a rod's own tip pose) to the
    /// real target: positions on the segment, the frame on the geodesic exp(s ω01).
    fn along(&self, from: &Target<T>, w01: [T; 3], s: T) -> Target<T> {
        let p0 = from.position();
        let p1 = self.target.position();
        let p = add(p0, scale(s, sub(p1, p0)));
        match (from, self.target) {
            (Target::Clamped { frame, .. }, Target::Clamped { .. }) => Target::Clamped {
                position: p,
                frame: rotate_frame(frame, scale(s, w01)),
            },
            _ => Target::Pinned { position: p },
        }
    }

    /// The pose a rod reaches at σ = L, as a target of this problem's kind.
    fn reached(&self, rod: &WorldRod<T>) -> Result<Target<T>, WorldError> {
        let st = rod.state(self.len)?;
        Ok(match self.target {
            Target::Clamped { .. } => Target::Clamped {
                position: st.position,
                frame: st.frame,
            },
            Target::Pinned { .. } => Target::Pinned {
                position: st.position,
            },
        })
    }

    /// Continuation from the point `pt` (its own tip pose) to the target.
    fn continuation(
        &self,
        start: Point<T>,
        jac: Option<M6<T>>,
        first: T,
        opts: &BvpOptions<T>,
        c: &mut Counters,
        overall: &mut T,
    ) -> Result<Run<T>, BvpError> {
        let from = self.reached(&start.rod)?;
        let w01 = match (from, self.target) {
            (Target::Clamped { frame: f0, .. }, Target::Clamped { frame: f1, .. }) => {
                rotation_vector(&f1, &f0)
            }
            _ => [T::ZERO; 3],
        };
        let mid_tol = opts.tol.sqrt().max(opts.tol);
        let mut s = T::ZERO;
        let mut ds = first;
        let mut cur = start;
        let mut prev: Option<(V6<T>, T)> = None; // (x at the previous s, its step)
        let mut j = jac;
        let mut best = T::MAX;
        let min_ds = T::c(1.0 / 4096.0);
        for _ in 0..opts.max_steps {
            if c.iterations >= opts.max_iterations {
                break;
            }
            let s1 = (s + ds).min(T::ONE);
            let last = s1 >= T::ONE;
            let tg = if last {
                self.target
            } else {
                self.along(&from, w01, s1)
            };
            let tol = if last { opts.tol } else { mid_tol };
            // secant predictor on the loads
            let mut x = cur.x;
            if let Some((xp, dsp)) = prev {
                if dsp > T::ZERO {
                    let f = (s1 - s) / dsp;
                    for (xi, (&a, &b)) in x.iter_mut().zip(cur.x.iter().zip(xp.iter())) {
                        *xi = a + f * (a - b);
                    }
                }
            }
            let left = opts.max_iterations - c.iterations;
            let budget = left.min(16);
            // the predictor only where it beats the last solution at the new pose
            let trial = match (self.eval(&x, &tg, c), prev.is_some()) {
                (Ok(p), false) => Ok(p),
                (Ok(p), true) => match self.eval(&cur.x, &tg, c) {
                    Ok(q) if self.metric(&q.x, &q.r) < self.metric(&p.x, &p.r) => Ok(q),
                    _ => Ok(p),
                },
                (Err(_), _) => self.eval(&cur.x, &tg, c),
            };
            let run = match trial {
                Ok(p) => self.lm(p, j, &tg, tol, budget, Step::Damped, c).ok(),
                Err(_) => None,
            };
            match run {
                Some(run) if run.converged => {
                    if last {
                        return Ok(run);
                    }
                    prev = Some((cur.x, s1 - s));
                    s = s1;
                    cur = run.pt;
                    j = Some(run.jac);
                    ds = (ds * T::TWO).min(T::ONE);
                }
                other => {
                    if let Some(r) = other {
                        if last {
                            best = best.min(r.best);
                        }
                    }
                    ds = ds * T::HALF;
                    prev = None;
                    j = None; // a fresh Jacobian at the last good point
                    if ds < min_ds {
                        break;
                    }
                }
            }
        }
        if best == T::MAX {
            best = match self.eval(&cur.x, &self.target, c) {
                Ok(p) => self.metric(&p.x, &p.r),
                Err(_) => T::MAX,
            };
        }
        *overall = overall.min(best);
        Err(c.no_convergence(*overall))
    }

    /// Solve from the guess.
    pub(crate) fn solve(
        &self,
        guess: Guess<'_, T>,
        opts: &BvpOptions<T>,
    ) -> Result<BvpSolution<T>, BvpError> {
        if !(opts.tol.is_finite() && opts.tol > T::ZERO) {
            return Err(BvpError::NotFinite);
        }
        let mut c = Counters::default();
        let mut best = T::MAX;
        let direct_budget = opts.max_iterations.min(32);
        // a dogleg direct solve from a cold start
        let dogleg = |p, c: &mut Counters, best: &mut T| {
            self.attempt(p, None, direct_budget, Step::Dogleg, opts, c, best)
        };
        // a damped direct solve from a start, continuation from it where that does not converge
        let damped = |start, jac, c: &mut Counters, best: &mut T| {
            let r = self.attempt(start, jac, direct_budget, Step::DampedNear, opts, c, best);
            match r {
                Some(r) => Ok(r),
                None => self.continuation(start, jac, T::HALF, opts, c, best),
            }
        };
        let run = match guess {
            Guess::None if self.n == 3 => {
                // the linear cantilever directly, then continuation from the cantilever's own
                // tip (M0 = F × (r0 − r(L)) by a fixed-point iteration: its tip moment then
                // nearly vanishes)
                let x0 = self.start_cantilever();
                let first = self.eval(&x0, &self.target, &mut c);
                let mut r = first.ok().and_then(|p| dogleg(p, &mut c, &mut best));
                if r.is_none() {
                    let [_, _, t0] = self.frame0;
                    let mut tg = Target::Pinned {
                        position: add(self.r0, scale(self.len, t0)),
                    };
                    for _ in 0..6 {
                        let p = self.eval(&x0, &tg, &mut c)?;
                        tg = self.reached(&p.rod)?;
                    }
                    let start = self.eval(&x0, &tg, &mut c)?;
                    r = self
                        .continuation(start, None, T::c(0.25), opts, &mut c, &mut best)
                        .ok();
                }
                r.ok_or(c.no_convergence(best))
            }
            Guess::None => {
                // the small-deflection rod directly, then continuation from the circle, then
                // from the small-deflection rod's own tip pose
                let lin = self.eval(&self.start_linear(), &self.target, &mut c);
                let mut r = lin.ok().and_then(|p| dogleg(p, &mut c, &mut best));
                if r.is_none() {
                    if let Ok(circle) = self.eval(&self.start_circle(), &self.target, &mut c) {
                        r = self
                            .continuation(circle, None, T::c(0.25), opts, &mut c, &mut best)
                            .ok();
                    }
                }
                if r.is_none() {
                    if let Ok(p) = lin {
                        r = self
                            .continuation(p, None, T::HALF, opts, &mut c, &mut best)
                            .ok();
                    }
                }
                r.ok_or(c.no_convergence(best))
            }
            Guess::Loads(l) => {
                if !(crate::vec3::finite(l.force) && crate::vec3::finite(l.moment)) {
                    return Err(BvpError::NotFinite);
                }
                let start = self.eval(&self.unknowns(&l), &self.target, &mut c)?;
                damped(start, None, &mut c, &mut best)
            }
            Guess::Warm(s) => {
                let same = s.kind == self.kind() && s.scale == (self.k.k0, self.len);
                let jac = if same { Some(s.jac) } else { None };
                // A clamped solution of the same rod and base already holds the rod of its
                // loads: its residual against the new target needs no rod construction (a
                // pinned rod's base moment depends on the target, so it is rebuilt).
                let x0 = self.unknowns(&s.base);
                let reuse = same
                    && matches!(self.target, Target::Clamped { .. })
                    && s.origin == (self.k, self.r0, self.frame0);
                let start = if reuse {
                    self.point(&x0, s.rod, &self.target)?
                } else {
                    self.eval(&x0, &self.target, &mut c)?
                };
                damped(start, jac, &mut c, &mut best)
            }
        }?;
        self.finish(run, opts, c)
    }

    /// One direct solve towards the target; `None` (the best residual noted) if it does not
    /// converge within `budget` iterations.
    fn attempt(
        &self,
        start: Point<T>,
        jac: Option<M6<T>>,
        budget: u32,
        step: Step,
        opts: &BvpOptions<T>,
        c: &mut Counters,
        best: &mut T,
    ) -> Option<Run<T>> {
        let left = opts.max_iterations.saturating_sub(c.iterations);
        match self.lm(
            start,
            jac,
            &self.target,
            opts.tol,
            budget.min(left),
            step,
            c,
        ) {
            Ok(r) if r.converged => Some(r),
            Ok(r) => {
                *best = best.min(r.best);
                None
            }
            Err(_) => None,
        }
    }

    /// The solution record: tip loads, residual in the reported form, stability.
    fn finish(
        &self,
        run: Run<T>,
        opts: &BvpOptions<T>,
        c: Counters,
    ) -> Result<BvpSolution<T>, BvpError> {
        let rod = run.pt.rod;
        let base = self.loads(&run.pt.x);
        let tip = rod.state(self.len)?;
        // the rod returned must evaluate where the caller starts: its base state (the
        // iteration only evaluated the tip); a rod that cannot is an error, never `Ok`
        rod.state(T::ZERO)?;
        let pos_res = norm(sub(tip.position, self.target.position())) / self.len;
        let residual = match self.target {
            Target::Clamped { .. } => {
                let [_, _, _, a, b, cc] = run.pt.r;
                pos_res.max(norm([a, b, cc]))
            }
            Target::Pinned { .. } => pos_res.max(norm(tip.moment) / self.msc),
        };
        let [x0, x1, x2, _, _, _] = run.pt.x;
        let allowed = match self.target {
            Target::Clamped { .. } => opts.tol,
            Target::Pinned { .. } => opts.tol * norm([x0, x1, x2]).max(T::ONE),
        };
        if !(residual <= allowed) {
            return Err(c.no_convergence(residual));
        }
        let stable = if opts.stability {
            Some(super::stability::stable(self, &run.pt.x, &rod))
        } else {
            None
        };
        Ok(BvpSolution {
            rod,
            base,
            tip: Loads {
                force: tip.force,
                moment: tip.moment,
            },
            residual,
            iterations: c.iterations,
            evaluations: c.evaluations,
            stable,
            kind: self.kind(),
            length: self.len,
            jac: run.jac,
            scale: (self.k.k0, self.len),
            origin: (self.k, self.r0, self.frame0),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The `n` exact Jacobi directions at x against central differences of the residual
    /// (step h), to 1e-8.
    fn directions_match(p: &Problem<f64>, x: &V6<f64>, n: usize, h: f64) {
        let mut c = Counters::default();
        let pt = p.eval(x, &p.target, &mut c).unwrap();
        let (qs, bs, nq) = p.exact_pairs(&pt);
        assert_eq!(nq, n);
        for (q, b) in qs.iter().zip(bs.iter()).take(nq) {
            let xp: V6<f64> = core::array::from_fn(|i| x[i] + h * q[i]);
            let xm: V6<f64> = core::array::from_fn(|i| x[i] - h * q[i]);
            let rp = p.eval(&xp, &p.target, &mut c).unwrap().r;
            let rm = p.eval(&xm, &p.target, &mut c).unwrap().r;
            for i in 0..6 {
                let fd = (rp[i] - rm[i]) / (2.0 * h);
                assert!((fd - b[i]).abs() < 1e-8, "row {i}: fd {fd} exact {}", b[i]);
            }
        }
    }

    /// On a force-free circle (F = 0, M0 ⟂ t0) the shift direction and its image both vanish
    /// by symmetry: only their rounding is left, and the direction must be dropped (kept, its
    /// normalized rounding was a wrong Jacobian column that stalled every continuation from
    /// the circle). The other two match central differences.
    #[test]
    fn exact_directions_on_a_circle() {
        // a random case of host-tests world_bvp's cold set (its circle has M0·t0 ≈ 1e-17)
        let k = Stiffness {
            k0: 2.019374596801268f64,
            k3: 1.1145231605796235,
        };
        let t0 = [
            -0.054557224807510386,
            -0.5288840970801194,
            -0.8469386761017881,
        ];
        let d1 = [
            -0.8386415178183578,
            -0.43609330332468277,
            0.3263480280110282,
        ];
        let t1 = [0.8956970525423604, 0.15535253240394603, -0.4166441896182022];
        let d11 = [0.21484081742145597, 0.6691716053143683, 0.7113738720326128];
        let fr = crate::world::unit_frame(t0, Some(d1)).unwrap();
        let tip = crate::world::unit_frame(t1, Some(d11)).unwrap();
        let p = Problem::new(
            k,
            0.2232152519185319,
            [
                0.0015102376664253292,
                0.16288612462399898,
                -0.5927307639100798,
            ],
            fr,
            Target::Clamped {
                position: [0.08574896864937763, 0.15216682722925323, -0.777696517932817],
                frame: tip,
            },
        );
        directions_match(&p, &p.start_circle(), 2, 1e-6);
    }

    /// The closed-form Jacobi directions against central differences of the residual
    /// (h = 1e-5: truncation ~1e-10, rounding ~1e-11).
    #[test]
    fn exact_directions_match_differences() {
        let k = Stiffness {
            k0: 1.3f64,
            k3: 0.9,
        };
        let r0 = [0.1, -0.2, 0.3];
        let fr = crate::world::unit_frame([0.0, 0.6, 0.8], Some([1.0, 0.0, 0.0])).unwrap();
        for (x, wt) in [
            ([1.5, -2.0, 0.7, 0.4, 1.1, -0.3], [0.02, -0.01, 0.03]),
            ([-3.0, 0.5, 2.0, -1.0, 0.2, 0.9], [0.3, 0.2, -0.4]),
        ] {
            let p0 = Problem::new(k, 1.7, r0, fr, Target::Pinned { position: [0.0; 3] });
            let rod = p0.rod(&x, &p0.target).unwrap();
            let st = rod.state(1.7).unwrap();
            // a target turned away from the tip by wt: ω ≠ 0 exercises J_l⁻¹
            let frame = rotate_frame(&st.frame, [-wt[0], -wt[1], -wt[2]]);
            let p = Problem::new(
                k,
                1.7,
                r0,
                fr,
                Target::Clamped {
                    position: [0.5, 0.5, 0.5],
                    frame,
                },
            );
            directions_match(&p, &x, 3, 1e-5);
        }
    }
}
