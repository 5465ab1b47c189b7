//! Properties of rods near the singular sets: a rod is built at a signed distance ε from one
//! singular set (n = 1 ⇔ u2 = 0; m = 1 ⇔ u1 = u2 = 0; straight u3 → 0; helix u2 = u3; λ = ±tP;
//! κ_min → 0 ⇔ λ = tP, a = 2 + ε), then evaluated at s over many periods.
//!
//! Checked: no panic; an invalid rod gives a typed error (never a panic); a valid rod never gives
//! NaN or infinity (position, tangent, frame); |tangent| = 1 within the tangent budget
//! 32 eps·max(1, |s|); continuity in s
//! (|r(s + h) − r(s)| ≤ h plus the position budget); f32 and f64 agree (the f32 rod built from
//! the same f32-exact parameters) within 64 eps_f32 · max(1, |s|, √u3).

use crate::edge::Edge;
use arbitrary::Arbitrary;
use elastica::Rod;
use elastica_real::Real;

/// The singular set the case sits next to.
#[derive(Arbitrary, Debug, Clone, Copy, PartialEq, Eq)]
pub enum Singular {
    /// u2 = ε·u3 (n → 1), roots (−b1, ε u3, u3).
    N1,
    /// u1 = −ε α, u2 = ε (1 − α) (m → 1, the homoclinic u1 = u2 = 0).
    M1,
    /// u3 = ε, u2 = ε β (straight rod u3 → 0).
    U3Zero,
    /// u2 = u3 (1 − ε) (helix).
    U2U3,
    /// tP = σ λ (1 + ε), a = a_min + b (λ = ±tP).
    LambdaTp,
    /// λ = tP, a = 2 + ε (κ_min² = u2 = a − 2 → 0).
    Kappa0,
}

/// A rod case chosen by the fuzzer.
#[derive(Arbitrary, Debug, Clone, Copy)]
pub struct RodCase {
    /// Which singular set.
    pub set: Singular,
    /// ε = sign · 2^−k (k < 64), or exactly 0 when `exact`.
    pub k: u8,
    /// Side of the set.
    pub negative: bool,
    /// ε = 0 exactly.
    pub exact: bool,
    /// Shape parameters in [−4, 4) (mapped per set).
    pub b: [u32; 3],
    /// Root branch for the roots constructors; sign σ for λ = ±tP.
    pub branch: u8,
    /// Evaluation point: a value in [−4, 4) times 2^(j mod 12) (up to ±8192).
    pub s: Edge,
    /// Exponent j for s.
    pub j: u8,
}

fn unit(u: u32) -> f64 {
    f64::from(u) / 4294967296.0
}

impl RodCase {
    /// Signed distance ε.
    pub fn eps(&self) -> f64 {
        if self.exact {
            return 0.0;
        }
        let d = f64::from_bits(((1023 - i64::from(self.k % 64)) as u64) << 52);
        if self.negative {
            -d
        } else {
            d
        }
    }
    /// The sign σ of λ = ±tP: + for an even branch.
    fn sign(&self) -> f64 {
        if self.branch.is_multiple_of(2) {
            1.0
        } else {
            -1.0
        }
    }
    /// The evaluation point.
    pub fn s(&self) -> f64 {
        let v = match self.s {
            Edge::Unit(_) | Edge::Near { .. } => self.s.value(),
            // keep s in a usable range for the other variants too
            _ => -4.0 + 8.0 * unit((self.s.value().to_bits() >> 20) as u32),
        };
        let v = if v.is_finite() { v } else { 0.5 };
        v * f64::from(1u32 << (self.j % 12))
    }
}

/// The f32-exact roots (u1, u2, u3) of a `from_roots` case (`None` for the (λ, tP, a) sets).
fn roots_of(c: &RodCase) -> Option<[f64; 3]> {
    let e = c.eps();
    let [b0, b1, b2] = c.b.map(unit);
    let t = |x: f64| x as f32 as f64;
    match c.set {
        Singular::N1 => {
            let u3 = 0.01 + 1.99 * b1;
            Some([t(-4.0 * b0), t(e * u3), t(u3)])
        }
        Singular::M1 => {
            let u3 = 0.01 + 1.99 * b1;
            Some([t(-e.abs() * b2), t(e * (1.0 - b2)), t(u3)])
        }
        Singular::U3Zero => Some([t(-4.0 * b0), t(e * b1), t(e)]),
        Singular::U2U3 => {
            let u3 = 0.01 + 1.99 * b1;
            Some([t(-4.0 * b0), t(u3 * (1.0 - e)), t(u3)])
        }
        Singular::LambdaTp | Singular::Kappa0 => None,
    }
}

/// Build the rod of `case` in precision T (parameters rounded to T first, so f32 and f64 see
/// the same exact values). `None`: not built (the typed error was returned).
pub(crate) fn build<T: Real>(c: &RodCase) -> Result<Rod<T>, String> {
    let e = c.eps();
    let [b0, b1, _] = c.b.map(unit);
    let t = |x: f64| T::c(T::c(x).to_f64() as f32 as f64); // exact in f32 (and so in T)
    let branch = usize::from(c.branch % 4);
    // t is exact on roots_of's f32-exact roots: the same T values as t of the unrounded ones
    let r = match roots_of(c) {
        Some([u1, u2, u3]) => Rod::from_roots(t(u1), t(u2), t(u3), branch),
        None if c.set == Singular::LambdaTp => {
            let l = t(-4.0 + 8.0 * b0);
            let sg = c.sign();
            let tp = t(sg * fl(l) * (1.0 + e));
            // a_Min in f32 for both precisions, so both rods get the same a
            let am = elastica::a_min(fl(l) as f32, fl(tp) as f32)
                .map_err(|e| format!("a_min: {e:?}"))?;
            Rod::new(l, tp, t(f64::from(am) + 4.0 * b1 * b1))
        }
        None => {
            // κ_min → 0
            let l = t(-4.0 + 8.0 * b0);
            Rod::new(l, l, t(2.0 + e))
        }
    };
    r.map_err(|e| format!("typed error {e:?}"))
}

/// A value of T as f64 (Real's, not num-traits').
fn fl<T: Real>(x: T) -> f64 {
    Real::to_f64(x)
}

fn finite3<T: Real>(v: &[T; 3]) -> bool {
    v.iter().all(|x| x.is_finite())
}

fn check_prec<T: Real>(c: &RodCase) -> Result<Option<([f64; 3], f64)>, String> {
    let Ok(rod) = build::<T>(c) else {
        return Ok(None); // a typed error is an acceptable answer near the domain's edge
    };
    let s = T::c(c.s() as f32 as f64);
    let eps = fl(T::EPS);
    let k = rod.constants();
    let scale = 1f64.max(fl(s).abs()).max(fl(k.u3).max(0.0).sqrt());
    let p = rod
        .position(s)
        .map_err(|e| format!("position({s:?}) error {e:?} on a valid rod"))?;
    if !finite3(&p) {
        return Err(format!("position({s:?}) = {p:?} not finite"));
    }
    let tg = rod
        .tangent(s)
        .map_err(|e| format!("tangent error {e:?} on a valid rod"))?;
    if !finite3(&tg) {
        return Err(format!("tangent({s:?}) = {tg:?} not finite"));
    }
    let n = tg.iter().map(|&x| fl(x) * fl(x)).sum::<f64>().sqrt();
    // The documented tangent budget (Rod::tangent, issue 4): |t − t_ref| ≤ 32 eps·max(1, |s|),
    // which bounds ||t| − 1| too. (This property used a flat 8 eps before, stricter than the
    // contract: large λ, a give ρφ̇ = q/2ρ + λρ/2 as a sum of terms ≫ 1.)
    let tb = 32.0 * eps * fl(s).abs().max(1.0);
    if (n - 1.0).abs() > tb {
        return Err(format!(
            "|tangent({s:?})| − 1 = {:e} = {:.1} eps (> 32 eps·max(1, |s|) = {tb:e})",
            n - 1.0,
            (n - 1.0) / eps
        ));
    }
    // continuity: a step h moves the position by at most h (|r'| = 1) plus rounding
    let h = T::c(1.0 / 1024.0);
    let s2 = s + h;
    let hh = (s2 - s).to_f64();
    let p2 = rod
        .position(s2)
        .map_err(|e| format!("position(s+h) error {e:?}"))?;
    let d = (0..3)
        .map(|i| (fl(p2[i]) - fl(p[i])).powi(2))
        .sum::<f64>()
        .sqrt();
    let tol = hh + 64.0 * eps * scale;
    if d > tol || d.is_nan() {
        return Err(format!(
            "continuity: |r(s+h) − r(s)| = {d:e} > h + 64 eps·scale = {tol:e} at s = {s:?}, h = {hh:e}"
        ));
    }
    if let Ok(fr) = rod.with_frame(T::c(1.3), T::ZERO) {
        if let Ok(o) = fr.orientation(s) {
            if !o.d.iter().all(finite3) {
                return Err(format!("frame at s = {s:?} not finite: {:?}", o.d));
            }
        }
    }
    Ok(Some((p.map(fl), scale)))
}

/// The exact inputs of the case (constructor and arguments, s), for reports.
pub fn describe(c: &RodCase) -> String {
    let e = c.eps();
    let [b0, b1, _] = c.b.map(unit);
    let t = |x: f64| x as f32;
    let br = c.branch % 4;
    let s = c.s() as f32;
    match roots_of(c) {
        Some([u1, u2, u3]) => {
            format!(
                "Rod::from_roots({:?}, {:?}, {:?}, {br}) s = {s:?}",
                t(u1),
                t(u2),
                t(u3)
            )
        }
        None if c.set == Singular::LambdaTp => {
            let l = t(-4.0 + 8.0 * b0);
            let sg = c.sign();
            let tp = t(sg * f64::from(l) * (1.0 + e));
            let am = elastica::a_min(l, tp).unwrap_or(f32::NAN);
            format!(
                "Rod::new({l:?}, {tp:?}, {:?}) s = {s:?}",
                t(f64::from(am) + 4.0 * b1 * b1)
            )
        }
        None => {
            // κ_min → 0
            let l = t(-4.0 + 8.0 * b0);
            format!("Rod::new({l:?}, {l:?}, {:?}) s = {s:?}", t(2.0 + e))
        }
    }
}

/// All properties, f64 and f32, and their agreement.
pub fn check(c: &RodCase) -> Result<(), String> {
    check_all(c).map_err(|m| format!("{m} [{:?}, eps = {:e}: {}]", c.set, c.eps(), describe(c)))
}

/// Whether a `from_roots` branch index names the same rod in f32 and f64. It does not where
/// the two precisions find a different number of branches: the quartic in λ of
/// `roots_params` has a nearly double root whose depth |Q(λc)| lies below f32's rounding bound
/// (64 eps_f32² times the terms of Q, c0's before their cancellation) but above f64's, so f32
/// merges two rods into one double root (or drops a near-touching pair) and every later index
/// shifts. That is the conditioning of the branch label in f32 inputs, not an evaluation error
/// (fuzz: roots (−3.9999998, 1.1920928e−7, 1.1920929e−7) have λ ≈ ±1.19189e−7, ±1.19230e−7,
/// 4e−11 apart around a critical point, depth 3e−21 against an f32 bound of 3e−11). The
/// f32-vs-f64 comparison is skipped there; every other property is still checked.
fn branch_labels_agree(c: &RodCase) -> bool {
    let Some([u1, u2, u3]) = roots_of(c) else {
        return true;
    };
    let n64 = elastica::roots_params(u1, u2, u3).map(|v| v.len());
    let n32 = elastica::roots_params(u1 as f32, u2 as f32, u3 as f32).map(|v| v.len());
    n64 == n32
}

fn check_all(c: &RodCase) -> Result<(), String> {
    let r64 = check_prec::<f64>(c).map_err(|m| format!("f64: {m}"))?;
    let r32 = check_prec::<f32>(c).map_err(|m| format!("f32: {m}"))?;
    if !branch_labels_agree(c) {
        return Ok(());
    }
    if let (Some((p64, _)), Some((p32, sc))) = (r64, r32) {
        let d = (0..3)
            .map(|i| (p32[i] - p64[i]).powi(2))
            .sum::<f64>()
            .sqrt();
        let tol = 64.0 * f64::from(f32::EPSILON) * sc;
        if d > tol || d.is_nan() {
            return Err(format!(
                "f32 vs f64: |Δr| = {d:e} = {:.1} eps_f32·scale (> 64); f32 {p32:?} f64 {p64:?}",
                d / (f64::from(f32::EPSILON) * sc)
            ));
        }
    }
    Ok(())
}
