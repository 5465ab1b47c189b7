//! Positions on a uniform grid s_k = s0 + k·h by the addition theorems of sn cn dn, of the
//! z-term and of the φ-term (issue 8: batch sampling at a few flops per point).
//!
//! With u = c_Ψ s and the fixed step v = c_Ψ h, every point after an anchor is reached from the
//! one before by exact identities:
//!
//! - Jacobi functions (DLMF 22.8.1–22.8.3), with the denominator written without cancellation
//!   as 1 − m sn²u sn²v = dn²u + m cn²v sn²u:
//!   sn(u+v) = (sn u cn v dn v + sn v cn u dn u)/δ, cn(u+v) = (cn u cn v − sn u sn v dn u dn v)/δ,
//!   dn(u+v) = (dn u dn v − m sn u sn v cn u cn v)/δ.
//! - The z-term. z(s) = ż(0) s + k_z sn³ R_D(cn², dn², 1) and (1/3) sn³ R_D = (w − E(am w|m))/m
//!   = ∫₀ʷ sn² (DLMF 19.25.9); the addition theorem of Jacobi's epsilon function (DLMF 22.16.27,
//!   E(u+v) = E(u) + E(v) − m sn u sn v sn(u+v)) gives
//!   z(s + h) − z(s) = z(h) + 3k_z · sn u sn v sn(u+v).
//! - The φ-term. φ(s) = φ̇(0) s + k_φ sn³ R_J(cn², dn², 1, n_c + n cn²) with (1/3) sn³ R_J =
//!   P(w) = ∫₀ʷ sn²/(1 − n sn²) (DLMF 19.25.14, Π(n; am w|m) = w + nP). For m < n < 1 (always
//!   m ≤ n on a rod, since u1 ≤ 0) the addition theorem of the third kind (the Jacobi-form
//!   counterpart of DLMF 19.11.4; Byrd–Friedman 116.03 in the circular case) reads
//!   n[P(u+v) − P(u) − P(v)] = p·atan(n S/(p D)), p = √(n/((1 − n)(n − m))),
//!   S = sn u sn v sn(u+v), D = n_c + n cn u cn v cn(u+v)
//!   (derived here and checked at 40 digits against quadrature of P). Multiplied by the folded
//!   coefficient 3k_φ/n = σ√(−u1 n_c)/(2c_Ψ) the constant p cancels exactly
//!   (n − m = n(−u1)/(u3 − u1), 2c_Ψ = √(u3 − u1)):
//!   φ(s + h) − φ(s) = φ(h) + θ, θ = atan2(3k_φ S, D).
//!   No 1/n_c appears: the form stays bounded as n → 1. The pair (3k_φ S, D) is a positive
//!   multiple of (sin θ, cos θ) (D > 0 wherever S = 0), so atan2 gives θ itself for |θ| < π,
//!   increments beyond π/2 included (checked at 30 digits to θ = 2.76 at n_c = 4e-4).
//!
//! Quantities are shift-invariant by whole periods (S, D, cn² do not change under u → u + 2K),
//! so the anchors use the kernel's own period-reduced phase and the unreduced φ(s_a), z(s_a)
//! of the exact path; the increments after the anchor are summed in compensated form
//! (two_sum) relative to the anchor, so rounding does not grow with |φ| or |z|.
//!
//! Keeping the recursion on its orbit (both measured in host-tests `rod_grid`): after each
//! step (sn, cn) is put back on sn² + cn² = 1 by one Newton step of 1/√r (no division) and dn
//! is taken from cn, dn = √(m_c + m cn²) (dn > 0 on the real line). Without that the state
//! drifts to neighbouring orbits of another period: 400 eps after 10³ steps on generic rods,
//! 10¹² eps near m = 1. The step is v = c_Ψ·h exactly (two_prod), with sn cn dn (v), φ(h), z(h)
//! corrected to first order for the rounding of fl(c_Ψ h); otherwise the phase drifts by
//! eps·v per step (18 eps on a grid passing s = 0).
//!
//! Branch of θ: |θ| ≤ |v| n √(−u1)/√(n_c (u3 − u1)) (f = sn²/(1 − n sn²) ∈ [0, 1/n_c]), and
//! |θ| < 3|k_φ| P(2K) = |φ(s_per) − φ̇(0) s_per|, the φ-turn per half period (both
//! P-differences lie in [0, P(2K)) for |v| < 2K). The grid runs where either bound is below π
//! (θ → ±π only where u, u + v straddle the peak at K, where S ≈ sn v keeps its sign).
//!
//! Resynchronisation: every [`GRID_RESYNC`] points the state is rebuilt from the exact path
//! (one full point: Jacobi, R_D, R_J); its cost is spread over the segment.
//!
//! Fallbacks to the exact per-point path: straight rods (u3 = 0), helices (u2 = u3),
//! homoclinics (m = 1, no period), axis crossings (u2 = 0: n = 1 and the φ_cor staircase),
//! near-separatrix rods m_c < 0.05 (phase held in small cn and dn: the recursion amplified
//! rounding to 20–500 eps there), a step not small against the period (|h| > s_per/8), a
//! φ-turn bound ≥ π, a rod without a Jacobi precompute. f32 uses the same path (it pays).
//!
//! Measured accuracy (`cargo test -p host-tests --test rod_grid -- --nocapture
//! --test-threads 2`; |Δr| in eps·max(1, |s|, √u3), the budget 32 of [`Rod::position`]; long
//! grids of ≥ 10 periods and ≥ 1000 points, 12–120 points per period):
//!
//! | set | f64 vs MPFR max / p99 / mean | f32 vs MPFR |
//! |---|---|---|
//! | generic | 4.5 / 4.0 / 1.1 | 4.7 / 3.8 / 1.4 |
//! | n near 1 (ε = 1e-1 … 1e-4, bench rod) | 18.9 / 2.8 / 0.83 | 16.1 / 3.2 / 0.91 |
//! | n → 1 (ε to 1e-15) | 8.8 / 3.4 / 0.86 | 9.4 / 2.6 / 0.69 |
//! | u2 → u3 | 3.3 / 1.7 / 0.51 | 2.1 / 1.3 / 0.29 |
//! | far out (10³ periods) | 3.3 / 2.5 / 0.98 | 1.7 / 1.3 / 0.64 |
//!
//! Against the per-point path on all singular sets (≈ 900 rods): ≤ 18.2 (f64), 10.5 (f32).
//!
//! Cost: per point one division, two square roots (dn, ρ), one atan2 and one sin_cos plus about
//! 40 flops; anchors add one exact point per [`GRID_RESYNC`]. The criterion bench
//! `cargo bench -p benches --bench rod -- "grid|libm_sin_cos"` measured about 4.4× one libm
//! sin_cos per point (f32 and f64; 4.1–4.6× over runs on a loaded 2-core host) at 64 points per
//! anchor, against about 28× for the per-point path. The goal of 3× is not met: atan2 and
//! sin_cos alone cost about 2.5 sin_cos; stepping (cos φ, sin φ) by the rotation
//! (D + i·3k_φS)/|·| · e^{iφ(h)} instead would remove both (to do, with its phase drift measured).
use crate::rod::Rod;
use elastica_real::Real;

/// Points between exact anchors of the incremental grid (f32 and f64). Measured in
/// host-tests `rod_grid`: 64 gives max 18.9 eps·scale (n near 1, f64), 256 gave 26.6 (f32) of
/// the budget 32 for a speed gain within the bench's noise (one anchor ≈ 37 sin_cos, i.e.
/// 0.6 sin_cos per point at 64).
pub(crate) const GRID_RESYNC: u32 = 64;

/// Per-grid constants of one step v = c_Ψ h.
const GRID_MC_MIN: f64 = 0.05;

struct Step<T> {
    m: T,
    mc: T,
    snv: T,
    cnv: T,
    cvdv: T,
    svdv: T,
    m_cv2: T,
    n_cv: T,
    nc: T,
    kphi3: T,
    kz3: T,
    phi_v: T,
    z_v: T,
}

/// The running state after an anchor.
struct Seg<T> {
    sn: T,
    cn: T,
    dn: T,
    phi_a: T,
    z_a: T,
    /// points since the anchor
    jf: T,
    /// compensated Σ atan(3k_φ S/D)
    a_hi: T,
    a_lo: T,
    /// compensated Σ S
    b_hi: T,
    b_lo: T,
}

impl<T: Real> Rod<T> {
    /// Whether the addition-theorem grid applies to step h (see the module docs).
    fn grid_step(&self, h: T) -> Option<Step<T>> {
        let s = &self.sing;
        if s.straight || s.helix || s.homoclinic || s.axis || self.jac.is_none() {
            return None;
        }
        if !(h.abs() <= self.s_per * T::c(0.125)) {
            return None;
        }
        // near the separatrix (m → 1) the phase sits in small cn, dn: the recursion amplifies
        // rounding there (measured), so the exact path is used below m_c = GRID_MC_MIN
        if !(self.mc >= T::c(GRID_MC_MIN)) {
            return None;
        }
        let r = &self.r;
        let v = self.c_psi * h;
        // atan2 branch: |θ| < π for the increment θ = 3k_φ(P(u+v) − P(u) − P(v)). Two bounds:
        // |θ| ≤ |v| n √(−u1)/√(n_c (u3 − u1)) (f = sn²/(1 − n sn²) ∈ [0, 1/n_c]), and
        // |θ| < 3|k_φ| P(2K) = |φ(s_per) − φ̇(0) s_per| (both P-differences lie in
        // [0, P(2K)) for |v| < 2K). Accept below π (with the rounding slack of the turn):
        // θ → ±π only where u, u + v straddle the peak at K, where S ≈ sn v keeps its sign,
        // so atan2 cannot jump by 2π.
        let vn = v * self.n;
        let bound_v = T::c(9.0) * self.nc * r.d31;
        let lin = self.phidot0 * self.s_per;
        let turn =
            (self.phi_per - lin).abs() + T::c(8.0) * T::EPS * (self.phi_per.abs() + lin.abs());
        if !(vn * vn * (-r.u1) <= bound_v || turn < T::PI) {
            return None;
        }
        let ph = self.phase_unchecked(h);
        if ph.k != T::ZERO {
            return None;
        }
        let cyl = self.cyl_at(&ph);
        let phi_v = cyl.phi?;
        // The step is v = c_Ψ·h exactly (two_prod), not its rounding w = fl(c_Ψ h) at which
        // sn cn dn were evaluated: the rounding would accumulate as a phase drift j·eps·v
        // (eps·s_per per period stepped, measured 18 eps on a grid through s = 0). First-order
        // correction by the derivatives sn' = cn dn, cn' = −sn dn, dn' = −m sn cn, and
        // (sn³R_J/3)' = sn²/(1 − n sn²), (sn³R_D/3)' = sn².
        let (_, vl) = self.c_psi.two_prod(h);
        let (sn0, cn0, dn0) = (ph.sn, ph.cn, ph.dn);
        let snv = sn0 + cn0 * dn0 * vl;
        let cnv = cn0 - sn0 * dn0 * vl;
        let dnv = dn0 - self.m * sn0 * cn0 * vl;
        let s2 = sn0 * sn0;
        let kphi3 = T::THREE * self.kphi;
        let kz3 = T::THREE * self.kz;
        let phi_v = phi_v + kphi3 * s2 / (self.nc + self.n * (cn0 * cn0)) * vl;
        let z_v = cyl.z + kz3 * s2 * vl;
        Some(Step {
            m: self.m,
            mc: self.mc,
            snv,
            cnv,
            cvdv: cnv * dnv,
            svdv: snv * dnv,
            m_cv2: self.m * cnv * cnv,
            n_cv: self.n * cnv,
            nc: self.nc,
            kphi3,
            kz3,
            phi_v,
            z_v,
        })
    }

    /// An anchor: the exact path at s (its position, and the state to step from).
    fn grid_anchor(&self, s: T) -> ([T; 3], Seg<T>) {
        let ph = self.phase_unchecked(s);
        let cyl = self.cyl_at(&ph);
        let phi = cyl.phi.unwrap_or(T::ZERO);
        let (sp, cp) = phi.sin_cos();
        let z = T::ZERO;
        (
            [cyl.rho * cp, cyl.rho * sp, cyl.z],
            Seg {
                sn: ph.sn,
                cn: ph.cn,
                dn: ph.dn,
                phi_a: phi,
                z_a: cyl.z,
                jf: z,
                a_hi: z,
                a_lo: z,
                b_hi: z,
                b_lo: z,
            },
        )
    }

    /// Positions on s0 + k·h by the addition theorems (module docs); `None` where a fallback
    /// applies (the caller then uses the exact path). Inputs are finite (checked by the caller).
    pub(crate) fn grid_positions(&self, s0: T, h: T, out: &mut [[T; 3]]) -> Option<()> {
        let st = self.grid_step(h)?;
        // every s_k finite (monotone in k): else the exact path reports the first bad point
        let last = T::c(out.len().saturating_sub(1) as f64);
        if !(s0 + last * h).is_finite() {
            return None;
        }
        let r = &self.r;
        let resync = GRID_RESYNC;
        let mut kf = T::ZERO;
        let mut since = resync;
        let mut seg: Option<Seg<T>> = None;
        for o in out.iter_mut() {
            match seg.as_mut() {
                Some(g) if since < resync => {
                    // step u → u + v (DLMF 22.8.1–3)
                    let (sn, cn, dn) = (g.sn, g.cn, g.dn);
                    let den = dn * dn + st.m_cv2 * (sn * sn);
                    let inv = T::ONE / den;
                    let sn1 = (sn * st.cvdv + st.snv * (cn * dn)) * inv;
                    let cn1 = (cn * st.cnv - (sn * dn) * st.svdv) * inv;
                    // back onto sn² + cn² = 1 (one Newton step of 1/√r, r = 1 + O(eps)),
                    // and dn from cn on its own orbit, dn² = m_c + m cn² (dn > 0 for real u):
                    // without both the recursion drifts to neighbouring orbits, whose
                    // period differs (measured: 400 eps after 10³ steps, far worse near m = 1)
                    let rr = sn1 * sn1 + cn1 * cn1;
                    let f = (T::THREE - rr) * T::HALF;
                    let (sn1, cn1) = (sn1 * f, cn1 * f);
                    let dn1 = (st.mc + st.m * (cn1 * cn1)).sqrt();
                    // z: Σ sn u sn v sn(u+v) (DLMF 22.16.27); φ: atan2(3k_φ S, D) (the pair is a
                    // positive multiple of (sin θ, cos θ): D > 0 wherever S = 0)
                    let sprod = sn * st.snv * sn1;
                    let d = st.nc + st.n_cv * (cn * cn1);
                    let at = (st.kphi3 * sprod).atan2(d);
                    let (ah, ae) = g.a_hi.two_sum(at);
                    g.a_hi = ah;
                    g.a_lo = g.a_lo + ae;
                    let (bh, be) = g.b_hi.two_sum(sprod);
                    g.b_hi = bh;
                    g.b_lo = g.b_lo + be;
                    g.jf = g.jf + T::ONE;
                    g.sn = sn1;
                    g.cn = cn1;
                    g.dn = dn1;
                    let phi = g.phi_a + (g.jf * st.phi_v + (g.a_hi + g.a_lo));
                    let z = g.z_a + (g.jf * st.z_v + st.kz3 * (g.b_hi + g.b_lo));
                    let u = r.u2 + r.d23 * (cn1 * cn1);
                    let rho = u.sqrt();
                    let (sp, cp) = phi.sin_cos();
                    *o = [rho * cp, rho * sp, z];
                    since += 1;
                }
                _ => {
                    let s = s0 + kf * h;
                    let (p, g) = self.grid_anchor(s);
                    *o = p;
                    seg = Some(g);
                    since = 1;
                }
            }
            kf = kf + T::ONE;
        }
        Some(())
    }
}

impl<T: Real> Rod<T> {
    /// r(s0 + Δ) − r(s0) in the canonical frame without the cancellation of two far points
    /// (issue 9, nearly force-free world rods: the axis is at √u0 ≫ |r(s0 + Δ) − r(s0)|).
    /// `None` where a fallback of the grid applies (straight, helix, homoclinic, axis, no
    /// Jacobi precompute, φ-turn bound ≥ π); the caller then differences the exact path.
    ///
    /// Δ = k s_per + δ (|δ| ≤ s_per/2, δ by two_prod), u = c_Ψ s0' (reduced), v = c_Ψ δ;
    /// sn cn dn (u + v) by DLMF 22.8.1–3; Δz = k z(s_per) + z(δ) + 3k_z S (DLMF 22.16.27),
    /// Δφ = k φ(s_per) + φ(δ) + atan2(3k_φ S, D) (module docs), S = sn u sn v sn(u+v),
    /// D = n_c + n cn u cn v cn(u+v). In the plane
    /// ρ e^{iφ} − ρ0 e^{iφ0} = e^{iφ0}[(ρ − ρ0) cos Δφ − 2ρ0 sin²(Δφ/2) + iρ sin Δφ],
    /// ρ − ρ0 = (u − u0)/(ρ + ρ0), u − u0 = −(u3 − u2)(sn1 − sn0)(sn1 + sn0) with
    /// sn1 − sn0 = [snv cn0 dn0 + sn0 snv²(m sn0² − dnv/(1 + cnv) − m/(1 + dnv))]/δ_den
    /// (cn v dn v − 1 written through sn²v: no cancellation as v → 0).
    /// φ̇(0) = (λ + σ√(−u1 n_c))/2 (the rod's form) where its terms do not cancel, else the
    /// same rate from eq. 2.25b at s = 0 (u = u3): φ̇(0) = (tP − λ(a − u3)/2)/u3 = (tP − λ v1/2)/u3,
    /// whose terms do not cancel there (a − u3 = v1 is kept small and exact by the roots).
    pub(crate) fn phidot0_stable(&self) -> T {
        let lam = self.lambda;
        if self.r.u3 > T::ZERO && self.phidot0.abs() * T::c(4.0) < lam.abs() {
            (self.tp - lam * self.r.v1 * T::HALF) / self.r.u3
        } else {
            self.phidot0
        }
    }

    /// What [`Rod::displacement_from`] needs of the anchor s0 (sn cn dn, ρ, sin φ, cos φ there),
    /// computed once per anchor (a world rod keeps the one of its s*). `None` on the rods
    /// where the addition form does not apply (straight, helix, homoclinic, axis crossing, no
    /// Jacobi precompute) or for a non-finite s0.
    pub(crate) fn displacement_anchor(&self, s0: T) -> Option<Anchor<T>> {
        let sg = &self.sing;
        if sg.straight || sg.helix || sg.homoclinic || sg.axis || self.jac.is_none() {
            return None;
        }
        if !(s0.is_finite() && self.s_per > T::ZERO) {
            return None;
        }
        let p0 = self.phase_unchecked(s0);
        let c0 = self.cyl_at(&p0);
        let (sin_phi, cos_phi) = c0.phi?.sin_cos();
        Some(Anchor {
            sn: p0.sn,
            cn: p0.cn,
            dn: p0.dn,
            rho: c0.rho,
            sin_phi,
            cos_phi,
        })
    }

    /// r(s0 + δ) − r(s0) without differencing two points (see the module docs); the one-shot
    /// form of [`Rod::displacement_anchor`] + [`Rod::displacement_from`], for the tests.
    #[cfg(test)]
    pub(crate) fn displacement_between(&self, s0: T, delta: T) -> Option<[T; 3]> {
        let a = self.displacement_anchor(s0)?;
        self.displacement_from(&a, delta)
    }

    /// r(s0 + δ) − r(s0) from the anchor of s0 ([`Rod::displacement_anchor`]).
    pub(crate) fn displacement_from(&self, a: &Anchor<T>, delta: T) -> Option<[T; 3]> {
        if !delta.is_finite() {
            return None;
        }
        let one = T::ONE;
        let r = &self.r;
        let k = (delta / self.s_per).rint();
        let dl = if k == T::ZERO {
            delta
        } else {
            let (p, e) = k.two_prod(self.s_per);
            (delta - p) - e
        };
        let v = self.c_psi * dl;
        // φ-turn bound (as in `grid_step`)
        let vn = v * self.n;
        let bound_v = T::c(9.0) * self.nc * r.d31;
        let lin = self.phidot0 * self.s_per;
        let turn =
            (self.phi_per - lin).abs() + T::c(8.0) * T::EPS * (self.phi_per.abs() + lin.abs());
        if !(vn * vn * (-r.u1) <= bound_v || turn < T::PI) {
            return None;
        }
        let pv = self.phase_unchecked(dl);
        if pv.k != T::ZERO {
            return None;
        }
        let cv = self.cyl_at(&pv);
        // φ(δ) with the stable φ̇(0) (see `phidot0_stable`): the rod's φ̇(0) = (λ + σ√(−u1 n_c))/2
        // cancels where the two terms are large and nearly opposite (|m| ≫ 1)
        let pd = self.phidot0_stable();
        let phi_v = cv.phi? + (pd - self.phidot0) * dl;
        let (m, n) = (self.m, self.n);
        let (sn0, cn0, dn0) = (a.sn, a.cn, a.dn);
        let (snv, cnv, dnv) = (pv.sn, pv.cn, pv.dn);
        // δ_den = 1 − m sn0² snv² = dn0² + m cnv² sn0² (DLMF 22.8, no cancellation)
        let den = dn0 * dn0 + m * (cnv * cnv) * (sn0 * sn0);
        if !(den > T::ZERO) {
            return None;
        }
        let inv = one / den;
        let sn1 = (sn0 * (cnv * dnv) + snv * (cn0 * dn0)) * inv;
        let cn1 = (cn0 * cnv - (sn0 * snv) * (dn0 * dnv)) * inv;
        let snv2 = snv * snv;
        let br = m * (sn0 * sn0) - dnv / (one + cnv) - m / (one + dnv);
        let dsn = (snv * (cn0 * dn0) + sn0 * snv2 * br) * inv;
        let du = -r.d23 * dsn * (sn1 + sn0);
        let rho1 = (r.u2 + r.d23 * (cn1 * cn1)).max(T::ZERO).sqrt();
        let rho0 = a.rho;
        let rs = rho1 + rho0;
        let drho = if rs > T::ZERO { du / rs } else { T::ZERO };
        // increments (module docs)
        let sprod = sn0 * snv * sn1;
        let d = self.nc + n * (cn0 * cnv * cn1);
        let th = (T::THREE * self.kphi * sprod).atan2(d);
        let dz_red = cv.z + T::THREE * self.kz * sprod;
        let dphi_red = phi_v + th;
        let (dz, dphi) = if k == T::ZERO {
            (dz_red, dphi_red)
        } else {
            let phi_per = self.phi_per + (pd - self.phidot0) * self.s_per;
            (k * self.z_per + dz_red, k * phi_per + dphi_red)
        };
        let (sd, cd) = dphi.sin_cos();
        let sh = (dphi * T::HALF).sin();
        let px = drho * cd - T::TWO * rho0 * (sh * sh);
        let py = rho1 * sd;
        let (s0p, c0p) = (a.sin_phi, a.cos_phi);
        let out = [px * c0p - py * s0p, px * s0p + py * c0p, dz];
        if out.iter().all(|x| x.is_finite()) {
            Some(out)
        } else {
            None
        }
    }
}

/// The anchor of [`Rod::displacement_from`]: the s0-dependent values, computed once.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Anchor<T> {
    sn: T,
    cn: T,
    dn: T,
    rho: T,
    sin_phi: T,
    cos_phi: T,
}
