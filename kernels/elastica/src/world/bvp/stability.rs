//! Jacobi's test for the stability of a solved boundary-value problem (no conjugate point).
//!
//! Clamped–clamped: the Jacobi fields with the base pose held, δr(0) = 0, δθ(0) = 0, and base
//! load perturbations (δF, δM0) span a 6-dimensional space; σ is conjugate to 0 where the
//! 6 × 6 matrix J(σ) = ∂(r(σ)/L, θ(σ))/∂(F L²/K0, M0 L/K0) is singular. The equilibrium is
//! stable when no conjugate point lies in (0, L] (the second variation is then positive on
//! the admissible perturbations; Manning, Rogers & Maddocks 1998, Bretl & McCarthy 2014).
//! Clamped–pinned: the fields start at the free end instead (δr(L) = 0, δM(L) = 0, the tip's
//! rotation δθ(L) and δF free: the natural boundary condition), and stability means no focal
//! point on [0, L): the matrix ∂(r(σ)/L, θ(σ))/∂(θ(L), F L²/K0) is regular for σ ∈ [0, L).
//!
//! Computation: the columns of J(σ) by forward differences of whole world rods (the base or
//! tip state with one load or rotation perturbed by h = ε^(1/3) in scaled units: 6e-6 in f64,
//! 4.9e-3 in f32, larger than the Newton step so that the small entries of J near the clamped
//! end stay above the rods' rounding), evaluated at N samples σ_k (N = clamp(⌈8 L/ℓ⌉, 16, 64),
//! ℓ = min(L, μ̃ = √(K0/|F|), K0/|M|max): conjugate points are at least about πℓ apart).
//! A conjugate point is a sign change of det J between samples, or, at the far end, J closer
//! to the singular matrices than its difference error can resolve (a fold of the
//! boundary-value problem there, or a conjugate point too near the end to tell which side).
//! There J is taken by central differences too (6 more rods, one state each), which give its
//! sign, and it counts as regular where its conditioning ratio 1/(‖J‖_F ‖J⁻¹‖_F)
//! (∈ [σ_min/(6 σ_max), σ_min/σ_max]: the relative distance to the singular matrices) exceeds
//! η = 16 (64 ε/h + h e_f): the central columns' rounding (the rods' 64 ε over h) and
//! truncation (h² terms, estimated as h times e_f = ‖J_fwd − J_cen‖_F/‖J_cen‖_F, the measured
//! error of the forward columns). In f64 η ≈ 4e-8 while regular far-end matrices of bent rods
//! have ratios from about 1e-5 (their scaled columns differ in size); in f32 η ≈ 0.03, above
//! most bent rods' ratios, so f32 reports such rods unstable (unresolved). The Hadamard ratio
//! |det J| / Π|rows| is not that distance: it is the product of six such ratios. Samples closer than
//! ℓ/4 to the held end are skipped: no conjugate point lies there (the first one of a
//! compressed rod is at 2πμ̃, of a twisted one at 8.99 K0/|M|), and J's entries of order σ³h
//! are dominated by rounding.
//!
//! Degenerate configurations, where det J vanishes by symmetry and not by a conjugate point:
//! - A straight rod (F ∥ t0 ∥ M0, to 64 ε): its length cannot change to first order, so the
//!   axial row of J is zero. The axial-force and twist parts decouple (twist: δθ·t = σ δM·t/K3 > 0),
//!   and the lateral 4 × 4 block is the real form of a complex 2 × 2 matrix C(σ) (lateral
//!   position ρ = δr·(e1 + i e2), tangent τ = δt·(e1 + i e2) against the perturbations along e1,
//!   isotropy making the response to e2 equal to i times it), with det = |det C|² ≥ 0: double
//!   zeros. The linearized lateral equations τ' = i(m τ − μ)/K0, μ' = i f τ − i φ
//!   (m = M·t, f = F·t) have characteristic roots with λ1 + λ2 = i m/K0, so
//!   e^(−i m σ/(2K0)) det C(σ) stays on one line through 0 (checked in the unit tests and
//!   against mpmath); its signed projection on that line changes sign at each conjugate point.
//!   Clamped–clamped this gives the Euler load 4π² K0/L² and the twist 8.99 K0/L
//!   (tan(x/2) = x/2), clamped–pinned 20.19 K0/L² (tests in host-tests world_bvp).
//! - The tip on the base tangent's line with t(L) = t0 (clamped–clamped) or just on that line
//!   (pinned): turning the whole rod about that line and its sections back about their
//!   tangents (isotropic bending) is a family of equilibria, so J is singular at the far end;
//!   the far-end sample is left out (stable means stable up to that symmetry).
use super::geom::{rotate_frame, rotation_vector};
use super::linalg::{det, inv_ratio, ms, M6};
use super::solve::{Problem, Target};
use crate::vec3::{add, cross, dot, norm, scale, sub};
use crate::world::{WorldRod, WorldState};
use elastica_real::Real;

/// Stability of the solution x with rod `rod` (module docs).
pub(crate) fn stable<T: Real>(p: &Problem<T>, x: &[T; 6], rod: &WorldRod<T>) -> bool {
    test(p, x, rod).unwrap_or(false)
}

fn is_parallel<T: Real>(a: [T; 3], t: [T; 3], tol: T) -> bool {
    norm(cross(a, t)) <= tol * norm(a)
}

/// The tested sample count and the characteristic length ℓ.
fn samples<T: Real>(len: T, k0: T, force: [T; 3], mmax: T) -> (u32, T) {
    let f = norm(force);
    let mut ell = len;
    if f > T::ZERO {
        ell = ell.min((k0 / f).sqrt());
    }
    if mmax > T::ZERO {
        ell = ell.min(k0 / mmax);
    }
    let q = (T::c(8.0) * len / ell).min(T::c(64.0));
    let n = q.to_i32_sat().clamp(15, 63) + 1;
    (n.unsigned_abs(), ell)
}

/// One column of J(σ): pose difference of a perturbed state against the reference, per step.
fn column<T: Real>(j: &mut M6<T>, c: usize, a: &WorldState<T>, b: &WorldState<T>, len: T, h: T) {
    let [p0, p1, p2] = scale(T::ONE / (len * h), sub(a.position, b.position));
    let [w0, w1, w2] = scale(T::ONE / h, rotation_vector(&a.frame, &b.frame));
    for (i, v) in [p0, p1, p2, w0, w1, w2].into_iter().enumerate() {
        ms(j, i, c, v);
    }
}

/// The far-end matrix by central differences (the `plus` and `minus` rods, step h) and whether
/// it is regular beyond its error: its det, and 1/(‖J‖_F ‖J⁻¹‖_F) > η (module docs).
#[allow(clippy::too_many_arguments)]
fn far_end<T: Real>(
    jf: &M6<T>,
    plus: &[Option<WorldRod<T>>; 6],
    minus: &[Option<WorldRod<T>>; 6],
    at: T,
    len: T,
    h: T,
) -> Option<(T, bool)> {
    let mut jc = [[T::ZERO; 6]; 6];
    for (c, (a, b)) in plus.iter().zip(minus.iter()).enumerate() {
        let (a, b) = (a.as_ref()?, b.as_ref()?);
        column(
            &mut jc,
            c,
            &a.state(at).ok()?,
            &b.state(at).ok()?,
            len,
            T::TWO * h,
        );
    }
    let (mut diff, mut size) = (T::ZERO, T::ZERO);
    for (rf, rc) in jf.iter().zip(jc.iter()) {
        for (&x, &y) in rf.iter().zip(rc.iter()) {
            diff = diff + (x - y) * (x - y);
            size = size + y * y;
        }
    }
    let e_fwd = (diff / size).sqrt();
    let eta = T::c(16.0) * (T::c(64.0) * T::EPS / h + h * e_fwd);
    let (d, _) = det(&jc, 6);
    let ratio = inv_ratio(&jc, 6);
    Some((d, ratio > eta))
}

/// The lateral complex determinant of a straight rod at one sample, phase-corrected:
/// columns `cf` (the force along e1) and `cm` (moment or tip rotation along e1).
fn straight_value<T: Real>(
    st: &WorldState<T>,
    pf: &WorldState<T>,
    pm: &WorldState<T>,
    basis: ([T; 3], [T; 3]),
    phase: T,
) -> (T, T) {
    let (e1, e2) = basis;
    let cplx = |a: &WorldState<T>| {
        let dr = sub(a.position, st.position);
        let [_, _, ta] = a.frame;
        let [_, _, t0] = st.frame;
        let dt = sub(ta, t0);
        ((dot(dr, e1), dot(dr, e2)), (dot(dt, e1), dot(dt, e2)))
    };
    let ((rf_re, rf_im), (tf_re, tf_im)) = cplx(pf);
    let ((rm_re, rm_im), (tm_re, tm_im)) = cplx(pm);
    // det C = ρ_f τ_m − ρ_m τ_f
    let re = (rf_re * tm_re - rf_im * tm_im) - (rm_re * tf_re - rm_im * tf_im);
    let im = (rf_re * tm_im + rf_im * tm_re) - (rm_re * tf_im + rm_im * tf_re);
    let (s, c) = (-phase).sin_cos();
    (re * c - im * s, re * s + im * c)
}

/// Straight-rod test from the (re, im) samples: signed projection on the dominant direction.
fn straight_verdict<T: Real>(vals: &[(T, T)], count: usize) -> bool {
    let mut best = (T::ZERO, T::ZERO);
    let mut bn = T::ZERO;
    for &(re, im) in vals.iter().take(count) {
        let n = re.hypot(im);
        if n > bn {
            bn = n;
            best = (re, im);
        }
    }
    if !(bn > T::ZERO) {
        return false;
    }
    let u = (best.0 / bn, best.1 / bn);
    let mut sign = T::ZERO;
    for &(re, im) in vals.iter().take(count) {
        let v = re * u.0 + im * u.1;
        if sign == T::ZERO {
            sign = v;
        } else if v * sign <= T::ZERO {
            return false;
        }
    }
    true
}

/// add or sub: the side of a difference.
type Op<T> = fn([T; 3], [T; 3]) -> [T; 3];

/// The six perturbed rods, column c made by `rod` from its axis of `frame` (rows e1, e2, the
/// tangent: c mod 3).
fn six<T: Real>(
    frame: &[[T; 3]; 3],
    rod: impl Fn(usize, [T; 3]) -> Option<WorldRod<T>>,
) -> [Option<WorldRod<T>>; 6] {
    let [e1, e2, t] = *frame;
    core::array::from_fn(|c| {
        let e = match c % 3 {
            0 => e1,
            1 => e2,
            _ => t,
        };
        rod(c, e)
    })
}

/// One end's Jacobi fields and how to test them.
struct Fields<'a, T> {
    /// The solved rod, parametrized from the held end's side of the samples.
    reference: &'a WorldRod<T>,
    /// The forward-difference rods, one a column.
    plus: [Option<WorldRod<T>>; 6],
    /// The central-difference partners of `plus` (only where the far end is tested).
    minus: [Option<WorldRod<T>>; 6],
    straight: bool,
    on_axis: bool,
    /// The straight test's columns: the force along e1, the moment or rotation about e1.
    lateral: (usize, usize),
    basis: ([T; 3], [T; 3]),
}

impl<'a, T: Real> Fields<'a, T> {
    /// The fields of `rods` (`rods(false)` the forward rods, `rods(true)` their central
    /// partners, made only where the far end is tested: neither straight nor on the axis).
    fn new(
        reference: &'a WorldRod<T>,
        straight: bool,
        on_axis: bool,
        lateral: (usize, usize),
        basis: ([T; 3], [T; 3]),
        rods: impl Fn(bool) -> [Option<WorldRod<T>>; 6],
    ) -> Self {
        let plus = rods(false);
        let mut minus: [Option<WorldRod<T>>; 6] = [None; 6];
        if !straight && !on_axis {
            minus = rods(true);
        }
        Fields {
            reference,
            plus,
            minus,
            straight,
            on_axis,
            lateral,
            basis,
        }
    }

    /// The verdict over the samples, each `(far end, distance from the held end, the rods'
    /// parameter, phase)`: sign changes of det J, the far end's regularity, or the straight test.
    fn verdict(
        &self,
        samples: impl Iterator<Item = Option<(bool, T, T, T)>>,
        skip: T,
        len: T,
        h: T,
    ) -> Option<bool> {
        let (straight, on_axis) = (self.straight, self.on_axis);
        let mut signs_ok = true;
        let mut sign = T::ZERO;
        let mut vals = [(T::ZERO, T::ZERO); 64];
        let mut count = 0usize;
        let mut fold_ok = false;
        for sample in samples {
            let (end, dist, at, phase) = sample?;
            if !end && dist < skip {
                continue;
            }
            if end && on_axis && !straight {
                continue;
            }
            let st = self.reference.state(at).ok()?;
            if straight {
                let (cf, cm) = self.lateral;
                let (Some(rf), Some(rm)) = (self.plus.get(cf)?, self.plus.get(cm)?) else {
                    return None;
                };
                let v = straight_value(
                    &st,
                    &rf.state(at).ok()?,
                    &rm.state(at).ok()?,
                    self.basis,
                    phase,
                );
                if let Some(slot) = vals.get_mut(count) {
                    *slot = v;
                    count += 1;
                }
                continue;
            }
            let mut j = [[T::ZERO; 6]; 6];
            for (c, r) in self.plus.iter().enumerate() {
                let r = r.as_ref()?;
                column(&mut j, c, &r.state(at).ok()?, &st, len, h);
            }
            let (mut d, _) = det(&j, 6);
            if end {
                let (dc, regular) = far_end(&j, &self.plus, &self.minus, at, len, h)?;
                d = dc;
                fold_ok = regular;
            }
            if sign == T::ZERO {
                sign = d;
            } else if !(d * sign > T::ZERO) {
                signs_ok = false;
            }
        }
        if straight {
            return Some(straight_verdict(&vals, count));
        }
        let fold_ok = on_axis || fold_ok;
        Some(signs_ok && fold_ok && sign != T::ZERO)
    }
}

fn test<T: Real>(p: &Problem<T>, x: &[T; 6], rod: &WorldRod<T>) -> Option<bool> {
    let h = T::EPS.cbrt();
    let loads = p.loads(x);
    let len = p.len;
    let tip = rod.state(len).ok()?;
    let mmax = norm(loads.moment).max(norm(tip.moment));
    let (n, ell) = samples(len, p.k.k0, loads.force, mmax);
    let nf = T::from_i32(i32::try_from(n).ok()?);
    let skip = ell * T::c(0.25);
    let [e1, e2, t0] = p.frame0;
    let sym_tol = (T::c(64.0) * T::EPS.sqrt()).max(T::c(64.0) * T::EPS);
    let straight_tol = T::c(64.0) * T::EPS;
    let hf = h * p.fs;
    let hm = h * p.msc;
    let sigma = |k: u32| Some(len * T::from_i32(i32::try_from(k).ok()?) / nf);
    match p.target {
        Target::Clamped { .. } => {
            let straight = is_parallel(loads.force, t0, straight_tol)
                && is_parallel(loads.moment, t0, straight_tol)
                && is_parallel(sub(tip.position, p.r0), t0, straight_tol);
            let on_axis = norm(cross(t0, sub(tip.position, p.r0))) <= sym_tol * len
                && norm(sub(tip.frame[2], t0)) <= sym_tol;
            let phase_rate = dot(loads.moment, t0) / (T::TWO * p.k.k0);
            // the base state with F (columns 0-2) or M0 (3-5) moved along the base axes
            let fields = Fields::new(rod, straight, on_axis, (0, 3), (e1, e2), |minus| {
                let op: Op<T> = if minus { sub } else { add };
                six(&p.frame0, |c, e| {
                    let (f, m) = if c < 3 {
                        (op(loads.force, scale(hf, e)), loads.moment)
                    } else {
                        (loads.force, op(loads.moment, scale(hm, e)))
                    };
                    WorldRod::from_state(p.k, p.r0, t0, Some(e1), f, m).ok()
                })
            });
            // σ_k for k = 1..=n, the far end last
            let at = (1..=n).map(|k| {
                let sig = sigma(k)?;
                Some((k == n, sig, sig, phase_rate * sig))
            });
            fields.verdict(at, skip, len, h)
        }
        Target::Pinned { .. } => {
            // fields from the free end: the tip state with its frame turned (3) or F changed (3)
            let straight = is_parallel(loads.force, t0, straight_tol)
                && is_parallel(sub(tip.position, p.r0), t0, straight_tol)
                && norm(loads.moment) <= straight_tol * norm(loads.force) * len;
            let on_axis = norm(cross(t0, sub(tip.position, p.r0))) <= sym_tol * len;
            let [te1, te2, tt] = tip.frame;
            let zero = [T::ZERO; 3];
            let reference =
                WorldRod::from_state(p.k, tip.position, tt, Some(te1), tip.force, zero).ok()?;
            // columns: the tip turned about e1, e2, t, then F along them; straight test: F
            // along the tip's e1, the tip turned about e1
            let fields = Fields::new(&reference, straight, on_axis, (3, 0), (te1, te2), |minus| {
                let (h, op): (T, Op<T>) = if minus { (-h, sub) } else { (h, add) };
                six(&tip.frame, |c, e| {
                    if c < 3 {
                        let [a, _, t] = rotate_frame(&tip.frame, scale(h, e));
                        WorldRod::from_state(p.k, tip.position, t, Some(a), tip.force, zero).ok()
                    } else {
                        let f = op(tip.force, scale(hf, e));
                        WorldRod::from_state(p.k, tip.position, tt, Some(te1), f, zero).ok()
                    }
                })
            });
            // σ_k − L for k = 0..n from the free end, the far (base) end first
            let at = (0..n).map(|k| {
                let back = sigma(k)? - len;
                Some((k == 0, -back, back, T::ZERO))
            });
            fields.verdict(at, skip, len, h)
        }
    }
}
