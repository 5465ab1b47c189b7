//! The projection of r(s) on the core helix, the winding angle φ_F and the second pitch p_G
//! (Sec. V A 3, eq. 5.10–5.12 with the corrected 5.10c of ERRATA B8; sign from 5.13–5.14,
//! ERRATA B9).
//!
//! # The projection s_H⊥(s)
//!
//! With the core helix r_H(s_H) = (ρH cos c_φ s_H, ρH sin c_φ s_H, c_z s_H) (eq. 5.2, ERRATA
//! B4), the orthogonal-projection condition (r(s) − r_H(s_H))·r_H'(s_H) = 0 is (ERRATA B8)
//!
//! ```text
//! f(s_H) = c_φ ρH ρ(s) sin(φ(s) − c_φ s_H) + (z(s) − c_z s_H) c_z = 0.
//! ```
//!
//! Structure used for the bracket:
//! - Quasi-periodicity: r(s + s_per) is r(s) turned by φ(s_per) = c_φ s_per about e_k and
//!   raised by z(s_per) = c_z s_per, a screw motion that maps the core helix onto itself with
//!   s_H → s_H + s_per. So s_H⊥(s + k s_per) = s_H⊥(s) + k s_per: the kernel solves at the
//!   period-reduced s' ∈ [−s_per/2, s_per/2] (the reduction of the position kernel) for the
//!   offset t = s_H − s', in terms of the bounded φ̃ = φ(s') − c_φ s' and z̃ = z(s') − c_z s'.
//!   (The mirror symmetry r(−s) = R_x r(s) gives s_H⊥(−s) = −s_H⊥(s), and s_H⊥(0) = 0,
//!   s_H⊥(±s_per/2) = ±s_per/2 exactly: φ̃ = z̃ = 0 there.)
//! - Branch: δ = φ(s) − c_φ s_H, the angle about e_k between the rod point and its
//!   projection, is kept in the window |δ| ≤ π/2 (branch k = 0: δ = 0 at s = 0). There
//!   f'(s_H) = −c_z² − ρH c_φ² ρ cos δ < 0 (unless c_z = 0 and ρ cos δ = 0), so the root is
//!   unique in the window and is a local minimum of |r − r_H| (the distance's second derivative
//!   is −2f' > 0). A root also satisfies |z̃ − c_z t| ≤ |c_φ| ρH ρ/|c_z|, which bounds t on
//!   the other side; the bracket is the intersection of both intervals. On the vertical bound
//!   the sign of f is guaranteed; on the window ends it is checked. Where it fails the
//!   vertical bound alone is used (always a valid bracket). That fallback was needed only at
//!   an exact axis crossing (u2 = 0) at s = s_per/2 + k s_per, where the φ_cor step puts the
//!   root on the window's edge with ρ ≈ 0; on 1186 rods × 5 points of host-tests
//!   `s_g_sign_rule` (186 of them within 1e-2…1e-5 of the crossing surface) and the `p_g_*`
//!   sets the window always held the root.
//! - This is the branch that is continuous in s with s_H⊥(0) = 0 (the paper's φ_F is
//!   continuous): it agrees with a continuation from s = 0 to 2.8e-15·s_per on those rods. It
//!   is the nearest point of the core helix except where the tube overlaps its next turn
//!   (|p_H| small against ρG), where a point of a neighbouring turn can be nearer (an ad-hoc
//!   brute-force scan found it on 91 of 2000 random rods at some s) and the nearest point jumps.
//! - Near an axis crossing (u2 → 0) the projection follows φ, which swings by about π as the
//!   rod passes the axis, until ρ is small enough for the vertical term to win (t → 0 at
//!   s_per/2): s_H⊥ is continuous but moves by up to about a quarter helix turn within a short
//!   s-interval there, and is ill-conditioned (|f'| down to 1e-5 of f's terms on the tests).
//!
//! Solver: Newton safeguarded by bisection inside the bracket (the iterate is kept inside and
//! the bracket shrinks by the sign of f at each step); fixed cap 4p + 64 steps, p the
//! significand bits (the bisection worst case to one ulp of any finite bracket); Newton
//! converges in 4–7 steps on the test sets. Exact forms: c_z = 0 → δ = 0 (t = φ̃/c_φ);
//! c_φ = 0 or ρ = 0 → t = z̃/c_z.
//!
//! # φ_F and p_G
//!
//! In the Frenet frame of the core helix at s_H⊥ (eq. 5.10, ERRATA B8) the rod point is
//! r_n = ρH − ρ cos δ, r_b = (−c_z ρ sin δ + (z − c_z s_H⊥) c_φ ρH)/L with L = √(c_z² + c_φ²ρH²),
//! and φ_F = arg(−r_n − i r_b) (eq. 5.11). r_b(±s_per/2) = 0 and r_n(±s_per/2) = ρG > 0, so
//! φ_F(s_per/2) = ±π and φ_F gains w·2π per period, w = ±1 (one turn per period, eq. 5.12).
//! The sign w is that of g = c_z φ(s0) − c_φ z(s0) (eq. 5.13–5.14, [`crate::Frontiers::g`]);
//! **verified** against the unwrapped φ_F of this projection, counted by an independent
//! continuation, on 1186 rods (host-tests `s_g_sign_rule`: 1000 random, 186 at 1e-2…1e-5 in a
//! from the crossing surface), all agree; including 62 with |g| > π|c_z|, where reducing g
//! modulo 2π c_z (the other reading of B9) gives the wrong sign in 49. The members k ≠ 0 of
//! B9's crossing set meet a neighbouring turn of the helix, not this branch's projection.
//!
//! Pointwise branch rule: on [0, s_per/2], w·φ_F stays in [−0.41, 3.56] over those rods (it
//! overshoots π, so the principal value alone is wrong on about 1% of rods); the kernel takes
//! the representative of w·φ_F(s') in [−π/2, 3π/2) for s' ≥ 0 (odd extension for s' < 0) and
//! adds 2πk·w. Kernel φ_F agrees with the continuation's unwrapped angle to 2.7e-14 rad.
//!
//! # Accuracy
//!
//! host-tests `rod_geometry` `p_g_f64` / `p_g_f32` (20 rods incl. near u2 = 0, near a helix,
//! c_z ≈ 0, c_φ ≈ 0; 10 s each up to 2.5 s_per), against the MPFR root of (r − r_H)·r_H' = 0 on
//! the MPFR reference rod and core helix: the rows `s_h_perp` (forward error in
//! eps·max(1, |s|, s_per)·|terms of f|/|f'|, the root's own conditioning), `phi_f`, `p_g` and
//! `s_h_perp_raw` (the same error without the conditioning factor, large at the near-axis
//! rods, where the root itself is that ill-conditioned) of docs/accuracy.md, written by
//! `bash scripts/accuracy.sh`.
use crate::geometry::SolveError;
use crate::rod::Rod;
use elastica_real::Real;

/// The period-reduced pieces of one projection.
struct Proj<T> {
    /// whole periods k of the reduction
    k: T,
    /// reduced arc length s'
    s_red: T,
    /// t = s_H⊥(s') − s'
    t: T,
    /// ρ(s)
    rho: T,
    /// δ = φ(s) − c_φ s_H⊥
    delta: T,
    /// z(s) − c_z s_H⊥ = z̃ − c_z t
    dz: T,
    /// ρ cos δ, ρ sin δ from the Cartesian point (well conditioned where ρ → 0 and φ is not)
    xd: T,
    yd: T,
}

impl<T: Real> Rod<T> {
    fn project(&self, s: T) -> Result<Proj<T>, SolveError> {
        if !s.is_finite() || self.sing.straight {
            return Err(SolveError::Undefined);
        }
        let h = self.core_helix();
        let (cphi, cz) = (h.c_phi, h.c_z);
        if cphi == T::ZERO && cz == T::ZERO {
            return Err(SolveError::Undefined);
        }
        let (k, sr) = self.reduce(s);
        let smp = self.sample_unchecked(sr, crate::Want::CYLINDRICAL);
        let c = smp.cyl.ok_or(SolveError::Undefined)?;
        let phi = c.phi.ok_or(SolveError::Undefined)?;
        let pt = phi - cphi * sr; // φ̃, bounded
        let zt = c.z - cz * sr; // z̃, bounded
        let rho = c.rho;
        let amp = cphi * h.rho_h * rho; // A = c_φ ρH ρ
                                        // ρ e^{iφ̃} from the Cartesian point turned by −c_φ s′: ρ sin(φ̃ − c_φ t) =
                                        // y′ cos c_φt − x′ sin c_φt stays well conditioned where ρ → 0 (the axis), where φ̃
                                        // itself is not
        let (sa, ca) = (cphi * sr).sin_cos();
        let [x, y, _] = smp.position;
        let (xp, yp) = (x * ca + y * sa, y * ca - x * sa);
        let ah = cphi * h.rho_h;
        let f = |t: T| {
            let (st, ct) = (cphi * t).sin_cos();
            ah * (yp * ct - xp * st) + (zt - cz * t) * cz
        };
        let t = if cz == T::ZERO {
            pt / cphi // δ = 0
        } else if amp == T::ZERO {
            zt / cz
        } else {
            // window |φ̃ − c_φ t| ≤ π/2
            let (w1, w2) = ((pt - T::FRAC_PI_2) / cphi, (pt + T::FRAC_PI_2) / cphi);
            let (wlo, whi) = if w1 < w2 { (w1, w2) } else { (w2, w1) };
            // vertical bound |z̃ − c_z t| ≤ |A|/|c_z|
            let c0 = zt / cz;
            let r = amp.abs() / (cz * cz);
            let lo = wlo.max(c0 - r);
            let hi = whi.min(c0 + r);
            // first guess: the root of f linearized about t = 0
            let (sp, cp) = pt.sin_cos();
            let den = amp * cphi * cp + cz * cz;
            let t0 = (amp * sp + zt * cz) / den;
            let df = |t: T| {
                let (st, ct) = (cphi * t).sin_cos();
                -ah * cphi * (yp * st + xp * ct) - cz * cz
            };
            match newton_bracketed(&f, &df, t0, lo, hi) {
                Ok(t) => t,
                // The window holds no sign change: seen only at an exact axis crossing
                // (u2 = 0) at s = s_per/2 + k s_per, where the φ_cor step puts φ̃ = ±π/2 on
                // the window's edge while ρ ≈ 0. The vertical bound alone always brackets a
                // root (f(c0 − r) ≥ 0 ≥ f(c0 + r)), and it is short there (r ∝ ρ). In
                // floating point its end values can miss the sign by the rounding of
                // z̃ − c_z c0 when r is that small; every root lies within r of c0, so c0 is
                // then the answer to within r.
                Err(_) => newton_bracketed(&f, &df, t0, c0 - r, c0 + r).unwrap_or(c0),
            }
        };
        let (st, ct) = (cphi * t).sin_cos();
        Ok(Proj {
            k,
            s_red: sr,
            t,
            rho,
            delta: pt - cphi * t,
            dz: zt - cz * t,
            xd: xp * ct + yp * st,
            yd: yp * ct - xp * st,
        })
    }

    /// s_H⊥(s): the abscissa of the orthogonal projection of r(s) on the core helix, root of
    /// c_φ ρH ρ(s) sin(φ(s) − c_φ s_H) + (z(s) − c_z s_H) c_z = 0 (eq. 5.10c corrected by
    /// ERRATA B8) on the branch |φ(s) − c_φ s_H| ≤ π/2 that is continuous with s_H⊥(0) = 0.
    ///
    /// s_H⊥(s + k s_per) = s_H⊥(s) + k s_per, s_H⊥(−s) = −s_H⊥(s), s_H⊥(s_per) = s_per (the
    /// paper's statement below eq. 5.11), solved at the period-reduced s' for t = s_H − s'.
    ///
    /// Bracket: in the window |δ| ≤ π/2, δ = φ − c_φ s_H, f' = −c_z² − ρH c_φ² ρ cos δ < 0, so
    /// the root there is unique (a local minimum of |r − r_H|); any root also has
    /// |z − c_z s_H| ≤ |c_φ| ρH ρ/|c_z| (where f's sign is guaranteed). The bracket is the
    /// intersection; where the window holds no sign change (seen only at an exact axis crossing
    /// at s = s_per/2 + k s_per) the vertical bound alone is used, and where rounding leaves even
    /// that without a sign change (its width r ∝ ρ ≈ 0), its centre z̃/c_z (within r of the root). Exact forms at c_z = 0
    /// (δ = 0) and c_φ = 0 or ρ = 0 (s_H = z/c_z). Safeguarded Newton, fixed cap 4p + 64 steps
    /// (p = significand bits: the bisection worst case), a few steps in practice. This branch
    /// agrees with a continuation from s = 0 to 2.8e-15·s_per over 1186 test rods; it is the
    /// nearest helix point except where the tube overlaps its next turn.
    ///
    /// Domain: finite s on a rod with a core helix (not straight; c_φ, c_z not both 0).
    /// Errors: `Undefined` for non-finite s, straight rods and a degenerate core helix
    /// (`NoBracket` is not returned: the vertical bracket's centre is the last resort).
    ///
    /// Accuracy (host-tests `rod_geometry` `p_g_f64`/`p_g_f32`, against an MPFR Newton solve
    /// of (r − r_H)·r_H' = 0 on the MPFR reference rod and core helix; max f64 / f32): forward
    /// error 1.04 / 0.58 in eps·max(1, |s|, s_per)·|terms of f|/|f'| (the root's own
    /// conditioning); raw error up to 3.2e3 / 1.6e4 eps·max(1, |s|, s_per) near axis
    /// crossings (u2 → 0), where |f'| falls to 1e-5 of f's terms.
    ///
    /// ```
    /// let rod = elastica::Rod::new(0.3f64, 0.2, 1.5)?;
    /// let sp = rod.constants().s_per.unwrap();
    /// assert_eq!(rod.s_h_perp(0.0)?, 0.0);
    /// assert!((rod.s_h_perp(sp)? - sp).abs() < 1e-13);
    /// # Ok::<(), Box<dyn core::error::Error>>(())
    /// ```
    pub fn s_h_perp(&self, s: T) -> Result<T, SolveError> {
        let p = self.project(s)?;
        let local = p.s_red + p.t;
        Ok(if p.k == T::ZERO {
            local
        } else {
            p.k * self.per.s_per + local
        })
    }

    /// The Frenet-frame coordinates (r_n⊥, r_b⊥) of r(s) about its projection on the core
    /// helix (eq. 5.10a–b): r_n = ρH − ρ cos δ, r_b = (−c_z ρ sin δ + (z − c_z s_H⊥) c_φ ρH)/L,
    /// δ = φ − c_φ s_H⊥, L = √(c_z² + c_φ²ρH²). r_t⊥ = 0 by construction (5.10c). Errors as
    /// [`Rod::s_h_perp`].
    ///
    /// ```
    /// let rod = elastica::Rod::new(0.3f64, 0.2, 1.5)?;
    /// let (rn, rb) = rod.core_frame_coords(0.0)?;
    /// assert!((rn + rod.core_helix().rho_g).abs() < 1e-15 && rb == 0.0); // r(0): ρ = √u3
    /// # Ok::<(), Box<dyn core::error::Error>>(())
    /// ```
    pub fn core_frame_coords(&self, s: T) -> Result<(T, T), SolveError> {
        let p = self.project(s)?;
        Ok(self.rn_rb(&p))
    }

    fn rn_rb(&self, p: &Proj<T>) -> (T, T) {
        let h = self.core_helix();
        let l = h.speed();
        // ρH − ρ cos δ = (ρH − ρ) + 2ρ sin²(δ/2) where ρ ≈ ρH can cancel; ρH − ρ cos δ from
        // the Cartesian point where ρ is small (there φ, hence δ, is ill-conditioned)
        let rn = if p.rho * T::TWO >= h.rho_h {
            let sh = (p.delta * T::HALF).sin();
            (h.rho_h - p.rho) + T::TWO * p.rho * sh * sh
        } else {
            h.rho_h - p.xd
        };
        let rb = (-h.c_z * p.yd + p.dz * h.c_phi * h.rho_h) / l;
        (rn, rb)
    }

    /// φ_F(s): the angle of the rod about its core helix, −r_n⊥ = ρ_F cos φ_F,
    /// −r_b⊥ = ρ_F sin φ_F (eq. 5.11), continuous with φ_F(0) = 0 and φ_F(s + s_per) =
    /// φ_F(s) + 2π·S_G: one turn per period (the paper's statement before eq. 5.12).
    ///
    /// Branch: the representative of S_G·φ_F(s') in [−π/2, 3π/2) at the reduced s' ≥ 0 (odd
    /// for s' < 0), plus 2πk·S_G. Measured: S_G·φ_F stays in [−0.41, 3.56] on [0, s_per/2]
    /// over 1186 test rods (it overshoots π, so the principal value alone would be wrong), and
    /// this φ_F agrees with an unwrapped continuation to 2.7e-14 rad. Accuracy (`p_g_*`): 4.9
    /// (f64) / 36.8 (f32) eps·max(1, |φ_F|)·max(1, √u3/ρ_F).
    ///
    /// Errors: as [`Rod::s_h_perp`], and `Undefined` where S_G is 0 (helices, where ρ_F ≡ 0,
    /// and rods that meet their core helix, g = 0).
    ///
    /// ```
    /// let rod = elastica::Rod::new(0.3f64, 0.2, 1.5)?;
    /// let sp = rod.constants().s_per.unwrap();
    /// let w = rod.chirality().s_g as f64;
    /// assert_eq!(rod.phi_f(0.0)?, 0.0);
    /// assert!((rod.phi_f(sp)? - w * core::f64::consts::TAU).abs() < 1e-12);
    /// # Ok::<(), Box<dyn core::error::Error>>(())
    /// ```
    pub fn phi_f(&self, s: T) -> Result<T, SolveError> {
        if self.sing.helix {
            return Err(SolveError::Undefined);
        }
        let w = self.winding_sign().ok_or(SolveError::Undefined)?;
        let p = self.project(s)?;
        let (rn, rb) = self.rn_rb(&p);
        let a = (-rb).atan2(-rn);
        let sig = if p.s_red < T::ZERO { -w } else { w };
        let mut b = sig * a;
        if b < -T::FRAC_PI_2 {
            b = b + T::TAU;
        }
        let local = sig * b;
        Ok(if p.k == T::ZERO {
            local
        } else {
            p.k * T::TAU * w + local
        })
    }

    /// sign(g) as ±1 (eq. 5.14), `None` where g is undefined or 0.
    pub(crate) fn winding_sign(&self) -> Option<T> {
        let g = self.frontiers().g?;
        if g > T::ZERO {
            Some(T::ONE)
        } else if g < T::ZERO {
            Some(-T::ONE)
        } else {
            None
        }
    }

    /// The second pitch p_G = S_G √(c_z² + c_φ²ρH²) s_per (eq. 5.12): the advance z_F of the
    /// rod along its core helix per turn of φ_F, one turn per period s_per.
    ///
    /// S_G = sign(c_z φ(s0) − c_φ z(s0)) (eq. 5.13–5.14, the k = 0 member of ERRATA B9's
    /// crossing set), verified against the winding of φ_F counted by an independent
    /// continuation on 1186 rods, 186 of them near the crossing surface and 62 with
    /// |g| > π|c_z|, where reducing g modulo 2π c_z would give the wrong sign in 49.
    ///
    /// `None` where undefined: straight rods (no core helix), helices (ρG = 0, the rod is its
    /// core helix and φ_F is undefined), homoclinics (infinite period), rods that meet their
    /// core helix (g = 0, transitional: φ_F never reaches 2π) and c_φ = c_z = 0. Defined on
    /// c_z = 0 (core circle) and c_φ = 0 (core line).
    ///
    /// Accuracy: the `p_g` rows of docs/accuracy.md (host-tests `rod_geometry` `p_g_*`, against
    /// L·s_per of the MPFR reference); the largest errors come from c_φ's cancellation near
    /// c_φ = 0.
    ///
    /// ```
    /// let rod = elastica::Rod::new(0.3f64, 0.2, 1.5)?;
    /// let h = rod.core_helix();
    /// let pg = rod.p_g().unwrap();
    /// assert!((pg.abs() - h.speed() * rod.constants().s_per.unwrap()).abs() < 1e-14);
    /// assert_eq!(pg.signum() as i8, rod.chirality().s_g);
    /// # Ok::<(), Box<dyn core::error::Error>>(())
    /// ```
    pub fn p_g(&self) -> Option<T> {
        let s = self.sing;
        if s.straight || s.helix || s.homoclinic || !self.per.s_per.is_finite() {
            return None;
        }
        let w = self.winding_sign()?;
        let l = self.core_helix().speed();
        if !(l > T::ZERO) {
            return None;
        }
        Some(w * l * self.per.s_per)
    }
}

/// Newton's method safeguarded by bisection for a decreasing-through-zero f on [lo, hi]
/// (f(lo) ≥ 0 ≥ f(hi)); fixed cap 4p + 64 steps.
fn newton_bracketed<T: Real, F: Fn(T) -> T, D: Fn(T) -> T>(
    f: &F,
    df: &D,
    x0: T,
    lo: T,
    hi: T,
) -> Result<T, SolveError> {
    if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
        return Err(SolveError::NoBracket);
    }
    let (mut lo, mut hi) = (lo, hi);
    let flo = f(lo);
    let fhi = f(hi);
    if flo == T::ZERO {
        return Ok(lo);
    }
    if fhi == T::ZERO {
        return Ok(hi);
    }
    if !(flo > T::ZERO && fhi < T::ZERO) {
        return Err(SolveError::NoBracket);
    }
    let mut x = if x0 > lo && x0 < hi {
        x0
    } else {
        lo + (hi - lo) * T::HALF
    };
    if !(x > lo && x < hi) {
        return Ok(x);
    }
    for _ in 0..T::BISECT_ITERS {
        let fx = f(x);
        if fx == T::ZERO {
            return Ok(x);
        }
        if fx > T::ZERO {
            lo = x;
        } else {
            hi = x;
        }
        let d = df(x);
        let step = if d < T::ZERO { fx / d } else { T::ZERO };
        let xn = x - step;
        let newton_ok = d < T::ZERO && xn > lo && xn < hi;
        let xn = if newton_ok {
            xn
        } else {
            lo + (hi - lo) * T::HALF
        };
        if newton_ok && (xn - x).abs() <= T::EPS * x.abs() {
            return Ok(xn);
        }
        if hi - lo <= T::EPS * lo.abs().max(hi.abs()) {
            return Ok(xn);
        }
        if !(xn > lo && xn < hi) || xn == x {
            return Ok(xn);
        }
        x = xn;
    }
    Ok(x)
}
