//! Properties of world rods (`WorldRod::from_state`) on random states, including the degenerate
//! ones the initial-value map has separate paths for: F ∥ t (a straight rod under tension or a
//! rod whose tangent is the force's axis), M ∥ F (the state on the helix axis), t ∥ F ∥ M (the
//! straight twisted rod, stable or not), nearly force-free (|F| = ε|M|²/K0, ε = 2^-k), exactly
//! force-free (F = 0, a helix about M), M = 0, and non-finite or invalid inputs.
//!
//! Checked, in f64 and f32 (each rounding the f64 state): no panic; NaN / infinite
//! input gives `NotFinite`; a valid physical state builds a rod (any typed error on one is a
//! failure: every state has a rod), except `Domain(TooLarge)` where |M|/√(K0|F|) exceeds the
//! precision's `param_limit`; at σ (up to 2^10 of the rod's length scale L, both signs) the
//! position, tangent, frame and state are finite; the base state reads back exactly
//! (r(0) = r0, F, M(0) = M0); |d_i·d_j − δ_ij| and ||t| − 1| ≤ 64 eps·max(1, |σ|/L), the
//! frame budget of issue 9 (host-tests `world_ivp`), L = μ̃ = √(K0/|F|) (K0/|M| when F = 0);
//! continuity |r(σ + h) − r(σ)| ≤ h + 2·64 eps·max(L, |σ|) + eps·(|r(σ)| + |r(σ + h)|) for
//! h = L/1024 (two positions each within the position budget, each rounded to the output format;
//! for t ∥ F ∥ M (any kind whose F and M lie along ±t within 1e-3) with |M|² ≤ 4K0|F| the budget is world_ivp's
//! SHORTFALL of that set, 1.5e6 / 1.07e6 eps, the state's conditioning floor, or 4/√max(dc, ε)
//! eps at a distance dc = ||M|²/(4K0|F|) − 1| from the critical twist (the kernel's near-triple
//! root there, which a change δ splits by √δ: world_ivp's critical-twist SHORTFALL, not the
//! state's conditioning), if larger; above the critical twist, F̂ and M̂ within 1e-3 of t,
//! the budget, as world_ivp's set "t, F, M tilted, nearly force-free" now meets it). These
//! hold at any
//! conditioning: an orthonormal frame and a unit tangent are what the kernel forms, whatever
//! the rod. The frame's d3 is not compared with the tangent: near t ∥ F ∥ M both are at the
//! state's conditioning floor (world_ivp's aligned shortfall, 8.2e5 eps f32), not at 64 eps.
//! f32 and f64 are not compared: the degenerate states are ill-conditioned by up to 1e6
//! (world_ivp's conditioning floor of the aligned sets), and the comparison of random states
//! is world_ivp's, against MPFR.

use crate::edge::Edge;
use crate::vec3::{cross, dir, norm, perp, scale, unit};
use arbitrary::Arbitrary;
use elastica::{DomainError, Stiffness, WorldError, WorldRod};
use elastica_real::Real;

/// Which kind of state.
#[derive(Arbitrary, Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// t, F, M in random directions.
    Random,
    /// F = ±|F| t.
    ForceAlongTangent,
    /// M = ±|M| F/|F| (the state on the helix axis).
    MomentAlongForce,
    /// t ∥ F ∥ M (the straight twisted rod).
    Aligned,
    /// |F| = ε |M|²/K0, ε = 2^-k (nearly force-free).
    NearlyForceFree,
    /// F = 0.
    ForceFree,
    /// M = 0.
    NoMoment,
    /// One input replaced by an arbitrary bit pattern (NaN, infinities, subnormals).
    Raw,
}

/// A world-rod case chosen by the fuzzer.
#[derive(Arbitrary, Debug, Clone, Copy)]
pub struct WorldCase {
    /// The kind of state.
    pub kind: Kind,
    /// Directions: tangent (2 angles), force (2), moment (2), d1's angle about t.
    pub dirs: [u32; 7],
    /// Magnitudes |F|, |M| as 2^(e/8) with e in −128..128 (1e-5 to 6e4).
    pub mags: [i8; 2],
    /// K0, K3 as 2^(e/16) with e in −128..128.
    pub stiff: [i8; 2],
    /// Signs (bit 0: F along ±t or M along ±F; bit 1: give d1 or not).
    pub flags: u8,
    /// k of ε = 2^-k for the nearly force-free kind (mod 64).
    pub k: u8,
    /// σ: a value in [−4, 4) times 2^(j mod 11), times L.
    pub sigma: u32,
    /// Exponent j for σ.
    pub j: u8,
    /// For the `Raw` kind: which input (mod 17) and its value.
    pub raw: (u8, Edge),
}

/// The state of the case in f64: (K0, K3, r0, t, d1, F, M).
#[allow(clippy::type_complexity)]
fn state(
    c: &WorldCase,
) -> (
    f64,
    f64,
    [f64; 3],
    [f64; 3],
    Option<[f64; 3]>,
    [f64; 3],
    [f64; 3],
) {
    let [t1, t2, f1, f2, m1, m2, a] = c.dirs;
    let t = dir(t1, t2);
    let k0 = (f64::from(c.stiff[0]) / 16.0).exp2();
    let k3 = (f64::from(c.stiff[1]) / 16.0).exp2();
    let fm = (f64::from(c.mags[0]) / 8.0).exp2();
    let mm = (f64::from(c.mags[1]) / 8.0).exp2();
    let sgn = if c.flags & 1 == 0 { 1.0 } else { -1.0 };
    let fd = dir(f1, f2);
    let md = dir(m1, m2);
    let (f, m) = match c.kind {
        Kind::Random | Kind::Raw => (scale(fm, fd), scale(mm, md)),
        Kind::ForceAlongTangent => (scale(sgn * fm, t), scale(mm, md)),
        Kind::MomentAlongForce => (scale(fm, fd), scale(sgn * mm, fd)),
        Kind::Aligned => (scale(fm, t), scale(sgn * mm, t)),
        Kind::NearlyForceFree => {
            let e = (-f64::from(c.k % 64)).exp2();
            (scale(e * mm * mm / k0, fd), scale(mm, md))
        }
        Kind::ForceFree => ([0.0; 3], scale(mm, md)),
        Kind::NoMoment => (scale(fm, fd), [0.0; 3]),
    };
    // d1 ⟂ t at angle a about t
    let d1 = if c.flags & 2 == 0 {
        Some(perp(t, a))
    } else {
        None
    };
    let r0 = [0.25 * unit(a) - 0.1, 0.5, -0.75];
    (k0, k3, r0, t, d1, f, m)
}

/// All inputs of a state as 17 numbers (k0, k3, r0, t, d1, F, M), for the `Raw` kind.
fn flat(
    k0: f64,
    k3: f64,
    r0: [f64; 3],
    t: [f64; 3],
    d1: [f64; 3],
    f: [f64; 3],
    m: [f64; 3],
) -> [f64; 17] {
    let mut v = [0.0; 17];
    v[0] = k0;
    v[1] = k3;
    v[2..5].copy_from_slice(&r0);
    v[5..8].copy_from_slice(&t);
    v[8..11].copy_from_slice(&d1);
    v[11..14].copy_from_slice(&f);
    v[14..17].copy_from_slice(&m);
    v
}

fn t3<T: Real>(v: &[f64]) -> [T; 3] {
    [T::c(v[0]), T::c(v[1]), T::c(v[2])]
}

fn fin3<T: Real>(v: &[T; 3]) -> bool {
    v.iter().all(|x| x.is_finite())
}

fn dot<T: Real>(a: [T; 3], b: [T; 3]) -> f64 {
    (0..3)
        .map(|i| Real::to_f64(a[i]) * Real::to_f64(b[i]))
        .sum()
}

fn check_prec<T: Real>(c: &WorldCase) -> Result<(), String> {
    let (k0, k3, r0, t, d1, f, m) = state(c);
    // each precision rounds the f64 state itself (an f32-rounded unit tangent is not unit
    // within f64's √ε)
    let mut v = flat(k0, k3, r0, t, d1.unwrap_or([0.0; 3]), f, m);
    let mut d1_given = d1.is_some();
    let mut raw_input = false;
    if c.kind == Kind::Raw {
        let i = usize::from(c.raw.0 % 17);
        v[i] = c.raw.1.value();
        raw_input = true;
        if (8..11).contains(&i) {
            d1_given = true;
        }
    }
    let finite_in = v
        .iter()
        .enumerate()
        .all(|(i, x)| x.is_finite() || ((8..11).contains(&i) && !d1_given));
    let k = Stiffness {
        k0: T::c(v[0]),
        k3: T::c(v[1]),
    };
    let (r0t, tt, d1t, ft, mt) = (
        t3::<T>(&v[2..5]),
        t3::<T>(&v[5..8]),
        t3::<T>(&v[8..11]),
        t3::<T>(&v[11..14]),
        t3::<T>(&v[14..17]),
    );
    let rod = WorldRod::from_state(k, r0t, tt, d1_given.then_some(d1t), ft, mt);
    let rod = match rod {
        Err(WorldError::NotFinite) if !finite_in => return Ok(()),
        Err(e) if !finite_in => return Err(format!("non-finite input gave {e:?}, not NotFinite")),
        Ok(_) if !finite_in => return Err("non-finite input accepted".into()),
        Err(e) if raw_input => {
            // a raw value may make the state invalid (zero stiffness, non-unit t, …): any
            // typed error is an answer
            let _ = e;
            return Ok(());
        }
        Err(WorldError::Domain(DomainError::TooLarge { .. })) => return Ok(()),
        Err(e) => return Err(format!("valid state rejected: {e:?}")),
        Ok(r) => r,
    };
    if raw_input {
        // inputs outside the generator's ranges: finite or typed answers only
        let s = T::c(1.0);
        if let Ok(st) = rod.state(s) {
            if !(fin3(&st.position) && fin3(&st.moment) && st.frame.iter().all(fin3)) {
                return Err(format!("state(1) not finite: {st:?}"));
            }
        }
        return Ok(());
    }
    let eps = Real::to_f64(T::EPS);
    let mm2 = m.iter().map(|x| x * x).sum::<f64>();
    let fm = f.iter().map(|x| x * x).sum::<f64>().sqrt();
    // t ∥ F ∥ M or nearly: the aligned kind, or F and M along ±t within 1e-3 (|t × F̂|,
    // |t × M̂| ≤ 1e-3: aligned to rounding, and world_ivp's set "t, F, M tilted, nearly
    // force-free", F̂, M̂ within 1e-9 … 1e-3 of t)
    let along = |v: [f64; 3]| {
        let n = norm(v);
        n > 0.0 && norm(cross(t, scale(1.0 / n, v))) <= 1e-3
    };
    let tilted = c.kind == Kind::Aligned || (along(f) && along(m));
    let mu = rod.unit_length().map(|x| Real::to_f64(x));
    let mlen = {
        let mn = dot(mt, mt).sqrt();
        if mn > 0.0 {
            Some(Real::to_f64(k.k0) / mn)
        } else {
            None
        }
    };
    // the length unit of world_ivp's budgets: μ̃ = √(K0/|F|) for loaded rods, K0/|M| for
    // force-free ones
    let l = match (mu, mlen) {
        (Some(a), _) | (None, Some(a)) => a,
        (None, None) => 1.0,
    };
    let l = if l.is_finite() && l > 0.0 { l } else { 1.0 };
    // base state read back exactly
    let base = rod.state(T::ZERO).map_err(|e| format!("state(0): {e:?}"))?;
    if base.position != r0t || base.force != ft || base.moment != mt {
        return Err(format!("state(0) does not read back r0, F, M: {base:?}"));
    }
    let sv = (-4.0 + 8.0 * unit(c.sigma)) * f64::from(1u32 << (c.j % 11)) * l;
    for s in [sv, -sv / 3.0] {
        let st = T::c(s);
        let sf = Real::to_f64(st);
        let g = (sf.abs() / l).max(1.0);
        let tol = 64.0 * eps * g;
        let x = rod.state(st).map_err(|e| format!("state({sf:e}): {e:?}"))?;
        let tg = rod
            .tangent(st)
            .map_err(|e| format!("tangent({sf:e}): {e:?}"))?;
        let p = rod
            .position(st)
            .map_err(|e| format!("position({sf:e}): {e:?}"))?;
        if !(fin3(&x.position)
            && fin3(&x.moment)
            && x.frame.iter().all(fin3)
            && fin3(&tg)
            && fin3(&p))
        {
            return Err(format!("σ = {sf:e}: not finite: {x:?} t {tg:?}"));
        }
        if p != x.position {
            return Err(format!(
                "σ = {sf:e}: position {p:?} ≠ state's {:?}",
                x.position
            ));
        }
        let d = x.frame;
        for i in 0..3 {
            for j in 0..3 {
                let want = if i == j { 1.0 } else { 0.0 };
                let e = (dot(d[i], d[j]) - want).abs();
                if !(e <= tol) {
                    return Err(format!(
                        "σ = {sf:e} (L = {l:e}): |d{}·d{} − δ| = {e:e} = {:.1} eps > 64 eps·max(1, |σ|/L)",
                        i + 1,
                        j + 1,
                        e / eps
                    ));
                }
            }
        }
        let tn = (dot(tg, tg).sqrt() - 1.0).abs();
        if !(tn <= tol) {
            return Err(format!(
                "σ = {sf:e}: ||t| − 1| = {tn:e} = {:.1} eps > 64 eps·max(1, |σ|/L)",
                tn / eps
            ));
        }
        // continuity
        let h = T::c(l / 1024.0);
        let s2 = st + h;
        let hh = Real::to_f64(s2 - st).abs();
        let p2 = rod
            .position(s2)
            .map_err(|e| format!("position(σ + h): {e:?}"))?;
        let dr = (0..3)
            .map(|i| (Real::to_f64(p2[i]) - Real::to_f64(p[i])).powi(2))
            .sum::<f64>()
            .sqrt();
        // each of r(σ), r(σ + h) within the position budget 64 eps·max(L, |σ|) of a path with
        // |r'| = 1; for t ∥ F ∥ M with |M|² < 4 K0 |F| the budget is world_ivp's SHORTFALL of
        // that set (1.5e6 f64, 1.07e6 f32: the state's conditioning floor)
        // (the boundary |M|² = 4 K0 |F| included, to the rounding of the two sides: the
        // critical twist of the straight rod, where the conditioning is at its worst)
        // Aligned by the state itself, not by the generator's kind: a nearly force-free state
        // whose three directions coincide is the same straight twisted rod (fuzz finding
        // aligned-critical-twist-nearly-force-free-continuity-f64-1), and one whose F̂, M̂ lie
        // within 1e-3 of t is the tilted one next to it (tilted-critical-twist-continuity-
        // f64-1, 6e-6 off t at |M|² = 4 K0|F|): up to the critical twist the aligned floor,
        // above it the budget (world_ivp's tilted set is within it since 08c233b)
        let critical = mm2 <= 4.0 * k0 * fm * (1.0 + 8.0 * f64::EPSILON);
        // Next to the critical twist itself the kernel is further off: there (λ, tP, a) ≈
        // (2, 2, 2) put the roots of p3 at a near-triple root, which a relative change δ of
        // the kernel's intermediate quantities splits by √δ, moving the positions by about
        // √δ·max(L, |σ|), and by δ/(2√dc) at a distance dc = ||M|²/(4K0|F|) − 1| from it. This
        // is the kernel's shortfall, not the state's conditioning: host-tests world_ivp's set
        // "t, F, M tilted, critical twist" measures the reference's floor there at ≤ 4.8 eps
        // and the kernel at up to 1022 eps f64, 103 f32 (its SHORTFALL entries) since the rod
        // is built on the state's roots near the axis (it was 1.55e8 f64 before). Measured at
        // |M|² = 4K0|F| to the rounding (fuzz finding aligned-exact-critical-continuity-f64-1):
        // a change of ε in |F|, |M| or K0 moved r(σ) by 2^26 eps·max(L, |σ|) = √ε·max(L, |σ|)
        // in f64 for σ from L to 1024 L. The state reaches the kernel with δ up to 16ε (the
        // roundings of t, F, M, K0 and of the ratio as the kernel forms it), so the allowance
        // is 4/√max(dc, ε) eps (aligned-exact-critical-continuity-f64-2: r(σ + h) − r(σ)
        // exceeded h by 2.8 √ε·L, at least 1.4 √ε·L per point, where 1/√ε was taken), within
        // 1e-3 of t; past that tilt the budget (near-critical-twist-tilted-continuity-f64-1,
        // 4e-3 off t, within it since the state's roots).
        let dc = (mm2 / (4.0 * k0 * fm) - 1.0).abs().max(eps);
        let pos_budget = if tilted && critical {
            let table = if T::MANTISSA_DIGITS == 24 {
                1.07e6
            } else {
                1.5e6
            };
            f64::max(table, 4.0 / dc.sqrt())
        } else {
            64.0
        };
        // plus the rounding of each coordinate to the output format, up to eps·|r| per point:
        // with σ, L ≪ |r0| (the base at distance ~1, a stiff rod with L ~ 1e-4) that rounding is
        // larger than the position budget's absolute size
        let norm = |q: &[T; 3]| {
            q.iter()
                .map(|v| Real::to_f64(*v).powi(2))
                .sum::<f64>()
                .sqrt()
        };
        let round = eps * (norm(&p) + norm(&p2));
        let ctol = hh + 2.0 * pos_budget * eps * l.max(sf.abs()) + round;
        if !(dr <= ctol) {
            return Err(format!(
                "continuity at σ = {sf:e} (L = {l:e}): |r(σ + h) − r(σ)| = {dr:e} > h + 2·{pos_budget} eps·max(L, |σ|) + eps·(|r(σ)| + |r(σ + h)|) = {ctol:e}"
            ));
        }
    }
    Ok(())
}

/// Every property, f64 and f32.
pub fn check(c: &WorldCase) -> Result<(), String> {
    check_prec::<f64>(c).map_err(|m| format!("f64: {m} [{c:?}]"))?;
    check_prec::<f32>(c).map_err(|m| format!("f32: {m} [{c:?}]"))
}
