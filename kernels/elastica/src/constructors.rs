//! Constructors from the roots, from (z1, z2, z3, sg1, sg2) (Appendix C), from the envelope
//! (ρH, ρG, a) (eq. 5.20–5.26) and from a helix's radius and pitch (eq. 4.1, ERRATA B6).
//! They keep the root differences exact: the rod is built from the roots they define, not by
//! re-solving p3 from rounded (λ, tP, a).
use crate::domain::check_inputs;
use crate::error::DomainError;
use crate::rod::Rod;
use crate::roots::RootData;
use elastica_real::Dd;
use elastica_real::Real;

/// (λ, tP, a).
pub type Params<T> = (T, T, T);

fn sgn_ok<T: Real>(s: T) -> bool {
    s == T::ONE || s == -T::ONE
}

/// (λ, tP, a) from (z1, z2, z3, sg1, sg2) (Appendix C, eq. C1–C9):
/// M± = √((z1 ± 1)(z2 ± 1)(z3 ± 1)/2) (C8, with the sign inside each factor), λ = sg1 M+ + sg2 M−,
/// tP = sg1 M+ − sg2 M− (C3), a = 2(z1 + z2 + z3) − λ² (C9).
///
/// Domain: finite, −1 ≤ z1 ≤ z2 ≤ 1 ≤ z3, sg = ±1.
///
/// ```
/// // 2D inflexional elastica λ = tP = 0, a = 1: roots (−1, 0, 3), z = (−1, 0.5, 1)
/// // has M+ = 0 and M− = 0, so λ = tP = 0 and a = 2(−1 + 0.5 + 1) = 1.
/// let (l, t, a) = elastica::z_params(-1.0f64, 0.5, 1.0, 1.0, 1.0).unwrap();
/// assert_eq!((l, t, a), (0.0, 0.0, 1.0));
/// ```
pub fn z_params<T: Real>(z1: T, z2: T, z3: T, sg1: T, sg2: T) -> Result<(T, T, T), DomainError> {
    if !(z1.is_finite() && z2.is_finite() && z3.is_finite()) {
        return Err(DomainError::NotFinite);
    }
    let one = T::ONE;
    if !(sgn_ok(sg1) && sgn_ok(sg2) && -one <= z1 && z1 <= z2 && z2 <= one && one <= z3) {
        return Err(DomainError::InvalidZ);
    }
    let pp = (z1 + one) * (z2 + one) * (z3 + one) * T::HALF;
    let pm = (z1 - one) * (z2 - one) * (z3 - one) * T::HALF;
    let mp = pp.max(T::ZERO).sqrt();
    let mm = pm.max(T::ZERO).sqrt();
    // M+ − M− = (M+² − M−²)/(M+ + M−) = (1 + z1z2 + z3(z1 + z2))/(M+ + M−): the difference
    // without cancelling M+ against M− (λ for sg1 = −sg2, tP for sg1 = sg2)
    let sum = mp + mm;
    let diff = if sum > T::ZERO {
        ((one + z1 * z2) + z3 * (z1 + z2)) / sum
    } else {
        T::ZERO
    };
    let same = sg1 == sg2;
    let (lambda, tp) = if same {
        (sg1 * sum, sg1 * diff)
    } else {
        (sg1 * diff, sg1 * sum)
    };
    // a = 2(z1 + z2 + z3) − λ² = z1 + z2 + A − s B with A = z3(1 − z1z2),
    // B = √((1 − z1²)(1 − z2²)(z3² − 1)) = 2 M+ M−, s = sg1 sg2 (λ² = M+² + M−² + 2s M+M− and
    // M+² + M−² = z1z2z3 + z1 + z2 + z3); for s = +1, A − B = (A² − B²)/(A + B) with
    // A² − B² = z3²(z1 − z2)² + (1 − z1²)(1 − z2²) ≥ 0: no cancellation against λ² (a helix,
    // z1 = z2, lost a to rounding below a_Min)
    let big_a = z3 * (one - z1 * z2);
    let big_b = T::TWO * mp * mm;
    let rest = if same {
        let den = big_a + big_b;
        if den > T::ZERO {
            (z3 * z3 * (z1 - z2) * (z1 - z2) + (one - z1 * z1) * (one - z2 * z2)) / den
        } else {
            T::ZERO
        }
    } else {
        big_a + big_b
    };
    let a = (z1 + z2) + rest;
    Ok((lambda, tp, a))
}

/// Helix (λ, tP, a) from radius ρ0 > 0 and pitch p_z (eq. 4.1 corrected, ERRATA B6):
/// h = p_z/2π, l_t = √(ρ0² + h²), λ = h + sg/l_t, tP = sg l_t + h/l_t², a = ρ0² + 2 sg h/l_t.
///
/// ```
/// // the circle of radius 1: λ = tP = sg, a = 1
/// assert_eq!(elastica::helix_params(1.0f64, 0.0, 1.0).unwrap(), (1.0, 1.0, 1.0));
/// ```
pub fn helix_params<T: Real>(rho0: T, pz: T, sg: T) -> Result<(T, T, T), DomainError> {
    if !(rho0.is_finite() && pz.is_finite()) {
        return Err(DomainError::NotFinite);
    }
    if !(rho0 > T::ZERO && sgn_ok(sg)) {
        return Err(DomainError::InvalidHelix);
    }
    let h = pz / T::TAU;
    let lt = rho0.hypot(h);
    let lambda = h + sg / lt;
    let tp = sg * lt + h / (lt * lt);
    let a = rho0 * rho0 + T::TWO * sg * h / lt;
    Ok((lambda, tp, a))
}

/// The four rods with envelope (ρH, ρG) and parameter a (eq. 5.20–5.25 with ERRATA A's
/// λ = 0-safe tP): u2 = (ρH − ρG)², u3 = (ρH + ρG)², A_k = √((2 − a + u_k)(2 + a − u_k) u_k),
/// λ_{1,2} = ±(A2 − A3)/(u3 − u2), λ_{3,4} = ±(A2 + A3)/(u3 − u2), u1k = 2a − u2 − u3 − λk²,
/// 2tP = (a − u2)λ + s2 A2 with s2 = (−1, +1, −1, +1). `None` where the branch has u1k > 0.
///
/// Domain (eq. 5.26 with ERRATA B10): 0 < ρG ≤ ρH, ρH ρG ≤ 1,
/// (ρH + ρG)² − 2 ≤ a ≤ (ρH − ρG)² + 2.
pub fn envelope_params<T: Real>(
    rho_h: T,
    rho_g: T,
    a: T,
) -> Result<[Option<Params<T>>; 4], DomainError> {
    let mut out = [None; 4];
    for (k, o) in out.iter_mut().enumerate() {
        *o = envelope_branch(rho_h, rho_g, a, k as u8 + 1)
            .map(|(l, t, _, _)| (l, t, a))
            .ok();
    }
    // the domain errors are the same for every branch: report them
    match envelope_branch(rho_h, rho_g, a, 1) {
        Err(DomainError::NotFinite) => Err(DomainError::NotFinite),
        Err(_) if out.iter().all(|x| x.is_none()) && !envelope_domain(rho_h, rho_g, a) => {
            Err(DomainError::InvalidEnvelope)
        }
        _ => Ok(out),
    }
}

fn envelope_domain<T: Real>(rho_h: T, rho_g: T, a: T) -> bool {
    let u2 = (rho_h - rho_g) * (rho_h - rho_g);
    let u3 = (rho_h + rho_g) * (rho_h + rho_g);
    rho_g > T::ZERO
        && rho_g <= rho_h
        && rho_h * rho_g <= T::ONE
        && u3 - T::TWO <= a
        && a <= u2 + T::TWO
}

/// (λ, tP, RootData, q) of branch k.
fn envelope_branch<T: Real>(
    rho_h: T,
    rho_g: T,
    a: T,
    k: u8,
) -> Result<(T, T, RootData<T>, T), DomainError> {
    if !(rho_h.is_finite() && rho_g.is_finite() && a.is_finite()) {
        return Err(DomainError::NotFinite);
    }
    if !envelope_domain(rho_h, rho_g, a) || !(1..=4).contains(&k) {
        return Err(DomainError::InvalidEnvelope);
    }
    let two = T::TWO;
    let dm = rho_h - rho_g;
    let dp = rho_h + rho_g;
    let u2 = dm * dm;
    let u3 = dp * dp;
    let d23 = T::c(4.0) * rho_h * rho_g;
    let fac = |u: T| ((two - a + u).max(T::ZERO) * (two + a - u).max(T::ZERO) * u).sqrt();
    let a2 = fac(u2);
    let a3 = fac(u3);
    let (lambda, s2) = match k {
        1 => ((a2 - a3) / d23, -T::ONE),
        2 => (-(a2 - a3) / d23, T::ONE),
        3 => ((a2 + a3) / d23, -T::ONE),
        _ => (-(a2 + a3) / d23, T::ONE),
    };
    let u1 = two * a - u2 - u3 - lambda * lambda;
    if u1 > T::ZERO {
        return Err(DomainError::InvalidEnvelope);
    }
    // q = 2tP − λa = s2 A2 − λ u2
    let q = s2 * a2 - lambda * u2;
    let tp = (q + lambda * a) * T::HALF;
    check_inputs(lambda, tp, a)?;
    let (h, l) = a.two_sum(-u3);
    let r = RootData::from_sorted(u1, u2, u3, d23, h + l);
    Ok((lambda, tp, r, q))
}

/// The depressed quartic Q(x) = x⁴ + c2 x² + c1 x + c0 of [`roots_params`], its coefficients
/// in double-word (c2 and c0 are polynomials in the exact roots that cancel near the singular
/// sets; c1 = −8q' carries √P).
#[derive(Clone, Copy)]
struct Quartic<T> {
    c2: Dd<T>,
    c1: Dd<T>,
    c0: Dd<T>,
    /// S1² + 4|S2| + 16: the size of the terms that cancel in c0.
    c0_terms: T,
}

impl<T: Real> Quartic<T> {
    /// Q(x) in double-word.
    fn eval(&self, x: T) -> Dd<T> {
        Dd::prod(x, x)
            .add(self.c2)
            .mul_t(x)
            .add(self.c1)
            .mul_t(x)
            .add(self.c0)
    }
    /// Bound on the error of Q(x) against the Q of the exact roots: every coefficient is a
    /// double-word value (c1 = −8q' with q' = ±√(−u1)√u2√u3 to a few eps² relative; c0 to eps²
    /// of the terms S1², 4|S2|, 16 that cancel in it), so the error is a small multiple of eps²
    /// times the magnitude of the terms, c0's counted before its cancellation.
    fn tol(&self, x: T) -> T {
        let ax = x.abs();
        let mag = ((ax * ax + self.c2.hi.abs()) * ax + self.c1.hi.abs()) * ax + self.c0_terms;
        T::c(64.0) * T::EPS * T::EPS * mag
    }
}

/// Real roots of Q, ascending, by bisection (signs of the double-word Q) on the monotone pieces
/// between the critical points (roots of the cubic 4x³ + 2c2 x + c1). A critical point where
/// |Q| is within [`Quartic::tol`] of zero is a double root (one entry): the decision follows the
/// rounding of the inputs, not a fixed fraction of the coefficients' size, so roots that are
/// clearly not realisable are rejected in f32 as in f64 (f32 would otherwise accept
/// (−3.99963, 0, 1.0045), whose Q has its minimum 0.07 above zero, within a fixed tolerance of
/// 64 eps·bound⁴).
fn depressed_quartic_roots<T: Real>(qd: &Quartic<T>) -> heapless::Vec<T, 4> {
    let sign = |x: T| -> i8 {
        let v = qd.eval(x);
        if v.hi > T::ZERO {
            1
        } else if v.hi < T::ZERO {
            -1
        } else {
            0
        }
    };
    let mut out: heapless::Vec<T, 4> = heapless::Vec::new();
    let (c2, c1, c0) = (qd.c2.t(), qd.c1.t(), qd.c0.t());
    let bound = T::ONE + c2.abs().max(c1.abs()).max(c0.abs());
    let mut pts: heapless::Vec<T, 5> = heapless::Vec::new();
    let _ = pts.push(-bound);
    if let Ok(cr) = elastica_polyroots::cubic_roots(T::c(4.0), T::ZERO, T::TWO * c2, c1) {
        for &r in cr.as_slice() {
            if r > -bound && r < bound {
                let _ = pts.push(r);
            }
        }
    }
    let _ = pts.push(bound);
    let cap = T::BISECT_ITERS;
    for w in pts.windows(2) {
        let (mut lo, mut hi) = match w {
            [x, y] => (*x, *y),
            _ => continue,
        };
        if hi <= lo {
            continue;
        }
        let (slo, shi) = (sign(lo), sign(hi));
        if slo == 0 {
            if out.last() != Some(&lo) {
                let _ = out.push(lo);
            }
            continue;
        }
        if shi == 0 {
            let _ = out.push(hi);
            continue;
        }
        if slo == shi {
            // no sign change: a double root at a critical point if |Q| there is within the
            // rounding of the inputs (the outer ends ±bound are never critical points)
            let (flo, fhi) = (qd.eval(lo).t().abs(), qd.eval(hi).t().abs());
            let mid = if flo < fhi { lo } else { hi };
            let crit = mid != -bound && mid != bound;
            if crit && qd.eval(mid).t().abs() <= qd.tol(mid) && out.last() != Some(&mid) {
                let _ = out.push(mid);
            }
            continue;
        }
        for _ in 0..cap {
            let mid = lo + (hi - lo) * T::HALF;
            if mid <= lo || mid >= hi {
                break;
            }
            if sign(mid) == shi {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        let _ = out.push(lo + (hi - lo) * T::HALF);
    }
    out
}

/// √x in double-word for a working-precision x ≥ 0 (one correction step on the rounded root).
fn sqrt_dd<T: Real>(x: T) -> Dd<T> {
    let r = x.sqrt();
    if !(r > T::ZERO) || !r.is_finite() {
        return Dd::new(r);
    }
    let (p, e) = r.two_prod(r);
    let lo = ((x - p) - e) / (T::TWO * r);
    let (hi, lo) = r.two_sum(lo);
    Dd { hi, lo }
}

/// One branch of [`roots_params`]: (λ, tP, a) and q = 2tP − λa = −q', exact in sign and
/// accurate to 2 eps from the roots (q' = ±√(−u1)√u2√u3), never recomputed from the rounded
/// (λ, tP, a) (near m = 1 and n = 1 at once q is below the rounding of 2tP − λa and its sign
/// decides the direction of the φ turn, ERRATA C1, C4).
#[derive(Clone, Copy, Debug)]
struct Branch<T> {
    p: Params<T>,
    q: T,
}

/// Every branch, in the order documented at [`roots_params`].
fn roots_branches<T: Real>(
    u1: T,
    u2: T,
    u3: T,
) -> Result<heapless::Vec<Branch<T>, 8>, DomainError> {
    if !(u1.is_finite() && u2.is_finite() && u3.is_finite()) {
        return Err(DomainError::NotFinite);
    }
    if !(u1 <= T::ZERO && T::ZERO <= u2 && u2 <= u3 && u3 > T::ZERO) {
        return Err(DomainError::InvalidRoots);
    }
    // every rod has u3 ≤ a + 2 and −u1 ≤ λ² + 4 (z1 ≥ −1, z1 + z2 ≥ −2, Appendix C), so
    // larger roots belong to no accepted (λ, tP, a) and would only overflow the quartic
    let lim = crate::domain::param_limit::<T>() + T::c(4.0);
    if !(u3 <= lim && -u1 <= lim) {
        return Err(DomainError::TooLarge {
            limit: lim.to_f64(),
        });
    }
    // S1 = u1 + u2 + u3, S2 = u1u2 + u1u3 + u2u3 in double-word (exact inputs)
    let s1 = Dd::new(u1).add_t(u2).add_t(u3);
    let s2 = Dd::prod(u1, u2).add(Dd::prod(u1, u3)).add(Dd::prod(u2, u3));
    // √P = √(−u1 u2 u3) as a product of square roots in double-word (no underflow of the
    // product; q' to eps² so that close λ pairs are resolved in f32 too: fuzz, roots
    // (−3.9999998, 1.1920928e−7, 1.1920929e−7) have λ ≈ 1.19189e−7 and 1.19230e−7 straddling
    // a critical point, which a q' rounded to f32 merged into one double root)
    let qpd = sqrt_dd(-u1).mul(sqrt_dd(u2)).mul(sqrt_dd(u3));
    let qp = qpd.t();
    let four = T::c(4.0);
    // c0 = S1² − 4 S2 − 16 = (S1 − 4)(S1 + 4) − 4 S2: no cancellation against 16
    let c0 = s1.add_t(-four).mul(s1.add_t(four)).sub(s2.scale(four));
    let c0_terms = s1.hi * s1.hi + four * s2.hi.abs() + T::c(16.0);
    let mut out: heapless::Vec<Branch<T>, 8> = heapless::Vec::new();
    for sign in [T::ONE, -T::ONE] {
        let q = sign * qp;
        if sign < T::ZERO && qp == T::ZERO {
            break; // mirror set identical to the first when P = 0
        }
        let qd = Quartic {
            c2: s1.scale(T::TWO),
            c1: qpd.scale(T::c(-8.0) * sign),
            c0,
            c0_terms,
        };
        for lambda in depressed_quartic_roots(&qd) {
            let a = s1.add(Dd::prod(lambda, lambda)).t() * T::HALF;
            let tp = (lambda * a - q) * T::HALF;
            let _ = out.push(Branch {
                p: (lambda, tp, a),
                q: -q,
            });
        }
    }
    // Ascending in λ by repeated minimum extraction (≤ 8 entries, no indexing, no panics).
    // Near m = 1 or n = 1 (P → 0) each λ of the q' = +√P set has a twin in the −√P set:
    // with E(λ) = λ⁴ + 2S1λ² + c0, Q± = E ∓ 8√P λ, the twins sit at λ0 ± 8√P λ0/E'(λ0) and
    // E'(λ0) = 8 λ0 a, so λ(+√P) − λ(−√P) = 2√P/a to first order. Twins that agree within
    // their rounding (8 eps·max|λ|) are therefore put in their true order by the sign of a
    // (a > 0: the −√P twin first), not by the last bits of two bisections, which differ
    // between f32 and f64 (fuzz: branch 0 of (−1.56e−15, 5.55e−15, 1.99) had opposite φ turns).
    let plus = |b: &Branch<T>| b.q < T::ZERO; // q = −q'
    let before = |x: &Branch<T>, y: &Branch<T>| -> bool {
        let (lx, ly) = (x.p.0, y.p.0);
        let tie = (lx - ly).abs() <= T::c(8.0) * T::EPS * lx.abs().max(ly.abs());
        if tie && plus(x) != plus(y) {
            let plus_first = !(x.p.2 + y.p.2 > T::ZERO);
            plus(x) == plus_first
        } else {
            lx < ly
        }
    };
    let mut sorted: heapless::Vec<Branch<T>, 8> = heapless::Vec::new();
    let mut taken = [false; 8];
    for _ in 0..out.len() {
        let mut best: Option<(usize, Branch<T>)> = None;
        for (i, (b, &t)) in out.iter().zip(taken.iter()).enumerate() {
            if !t && best.is_none_or(|(_, c)| before(b, &c)) {
                best = Some((i, *b));
            }
        }
        if let Some((i, b)) = best {
            if let Some(t) = taken.get_mut(i) {
                *t = true;
            }
            let _ = sorted.push(b);
        }
    }
    Ok(sorted)
}

/// All (λ, tP, a) whose p3 has the roots (u1, u2, u3) (eq. 2.28 backwards), ascending in λ.
///
/// With S1 = u1 + u2 + u3, S2 = u1u2 + u1u3 + u2u3, P = −u1u2u3 ≥ 0 and q' = λa − 2tP = ±√P:
/// a = (S1 + λ²)/2, tP = (λa − q')/2, and λ solves λ⁴ + 2S1λ² − 8q'λ + S1² − 4S2 − 16 = 0.
/// The branches with q' = −√P are the mirror images λ → −λ, tP → −tP (Sec. II E).
///
/// Rounding-aware decisions: S1, S2 and the constant term (S1 − 4)(S1 + 4) − 4S2 are kept in
/// double-word and the quartic is evaluated in double-word, so the number of real λ is decided
/// by the inputs, not by the rounding of S1² − 16 (in f32 that rounding would give spurious
/// λ ≈ 0, a = −2 branches for the roots (−3.9999998, 1.1e−16, 2.2e−16)); a touching
/// (double) λ is accepted only within the rounding of q' (see `depressed_quartic_roots`).
/// Where P → 0 (m → 1, n → 1) the two sets give twin λ that differ by 2√P/a only; twins that
/// agree within 8 eps·|λ| are put in their true order from that first-order difference (the
/// −√P twin first when a > 0), so a branch index means the same rod in f32 and f64 instead of
/// following the last bit of λ.
///
/// Domain: finite, u1 ≤ 0 ≤ u2 ≤ u3, u3 > 0, u3 and −u1 ≤ [`crate::param_limit`].
///
/// ```
/// // the helix of the circle λ = tP = a = 1 has roots (−1, 1, 1)
/// let b = elastica::roots_params(-1.0f32, 1.0, 1.0).unwrap();
/// assert!(b.iter().any(|&(l, t, a)| (l - 1.0).abs() < 1e-5 && (t - 1.0).abs() < 1e-5 && (a - 1.0).abs() < 1e-5));
/// // roots no rod has: Q(λ) stays 0.07 above zero (rejected in f32 as in f64)
/// assert!(elastica::roots_params(-3.9996338f32, 0.0, 1.0045142).unwrap().is_empty());
/// ```
pub fn roots_params<T: Real>(
    u1: T,
    u2: T,
    u3: T,
) -> Result<heapless::Vec<Params<T>, 8>, DomainError> {
    let b = roots_branches(u1, u2, u3)?;
    let mut out: heapless::Vec<Params<T>, 8> = heapless::Vec::new();
    for x in b.iter() {
        let _ = out.push(x.p);
    }
    Ok(out)
}

impl<T: Real> Rod<T> {
    /// The rod of Appendix C's (z1, z2, z3, sg1, sg2), with root differences
    /// u3 − u2 = 2(z2 − z1), u2 − u1 = 2(z3 − z2), u3 − u1 = 2(z3 − z1) and a − u3 = 2 z1 exact.
    ///
    /// ```
    /// let rod = elastica::Rod::from_z(-0.5f64, 0.25, 1.5, 1.0, -1.0).unwrap();
    /// let c = rod.constants();
    /// assert_eq!(c.d23, 1.5);
    /// ```
    pub fn from_z(z1: T, z2: T, z3: T, sg1: T, sg2: T) -> Result<Self, DomainError> {
        let (lambda, tp, a) = z_params(z1, z2, z3, sg1, sg2)?;
        check_inputs(lambda, tp, a)?;
        let l2 = lambda * lambda;
        let two = T::TWO;
        let u3 = two * (z2 + z3) - l2;
        let u2 = two * (z1 + z3) - l2;
        let u1 = two * (z1 + z2) - l2;
        if !(u2 >= T::ZERO && u1 <= T::ZERO && u3 > T::ZERO) {
            return Err(DomainError::InvalidZ);
        }
        let r = RootData {
            u1,
            u2,
            u3,
            d21: two * (z3 - z2),
            d23: two * (z2 - z1),
            d31: two * (z3 - z1),
            v1: two * z1,
        };
        let q = crate::roots::coeffs(lambda, tp, a).q.t();
        Ok(Rod::from_parts(lambda, tp, a, r, q))
    }

    /// The rod of the helix with radius ρ0 and pitch p_z, sg = ±1 (eq. 4.1, ERRATA B6), with
    /// u2 = u3 = ρ0² exactly, u1 = −(h − sg/l_t)², a − u3 = 2 sg h/l_t, q = ρ0²(sg/l_t − h).
    ///
    /// ```
    /// let rod = elastica::Rod::from_helix(0.8f64, 1.3, 1.0).unwrap();
    /// let c = rod.constants();
    /// assert_eq!(c.m, 0.0);
    /// assert!((c.u3 - 0.64).abs() < 4e-16);
    /// ```
    pub fn from_helix(rho0: T, pz: T, sg: T) -> Result<Self, DomainError> {
        let (lambda, tp, a) = helix_params(rho0, pz, sg)?;
        check_inputs(lambda, tp, a)?;
        let h = pz / T::TAU;
        let lt = rho0.hypot(h);
        let w = h - sg / lt;
        let u = rho0 * rho0;
        let u1 = -(w * w);
        let r = RootData {
            u1,
            u2: u,
            u3: u,
            d21: u - u1,
            d23: T::ZERO,
            d31: u - u1,
            v1: T::TWO * sg * h / lt,
        };
        Ok(Rod::from_parts(lambda, tp, a, r, -u * w))
    }

    /// Rod k ∈ 1..=4 of the envelope (ρH, ρG, a) (see [`envelope_params`]); u3 − u2 = 4ρHρG.
    ///
    /// ```
    /// let rod = elastica::Rod::from_envelope(1.2f64, 0.5, 1.85, 3).unwrap();
    /// let c = rod.constants();
    /// assert!((c.u3.sqrt() + c.u2.sqrt() - 2.4).abs() < 1e-14); // 2ρH (eq. 5.3)
    /// ```
    pub fn from_envelope(rho_h: T, rho_g: T, a: T, k: u8) -> Result<Self, DomainError> {
        let (lambda, tp, r, q) = envelope_branch(rho_h, rho_g, a, k)?;
        Ok(Rod::from_parts(lambda, tp, a, r, q))
    }

    /// The rod on branch `branch` (index into [`roots_params`], ascending λ, mirror twins in
    /// their true order) with the roots (u1, u2, u3) kept as given and q = 2tP − λa taken from
    /// the branch, −q' = ∓√(−u1)√u2√u3, not recomputed from the rounded (λ, tP, a): its sign
    /// is the direction of the φ turn, and near m = n = 1 it lies below the rounding of
    /// 2tP − λa (ERRATA C1, C4; host-tests `rod_singular` checks these rods against MPFR).
    ///
    /// Conditioning: where the quartic of [`roots_params`] has a nearly double λ closer than
    /// the rounding bound of the precision in use, that precision merges the two (or drops a
    /// near-touching pair), so f32 and f64 can list a different number of branches and an
    /// index then names different rods in the two precisions.
    ///
    /// Errors: `NotFinite`, `InvalidRoots` (unordered roots, or no such branch), `TooLarge`.
    ///
    /// ```
    /// // roots of the circle λ = tP = a = 1 are (−1, 1, 1); it is one of the branches
    /// let b = elastica::roots_params(-1.0f64, 1.0, 1.0).unwrap();
    /// assert!(b.iter().any(|&(l, t, a)| (l - 1.0).abs() < 1e-12 && (t - 1.0).abs() < 1e-12 && (a - 1.0).abs() < 1e-12));
    /// ```
    pub fn from_roots(u1: T, u2: T, u3: T, branch: usize) -> Result<Self, DomainError> {
        let list = roots_branches(u1, u2, u3)?;
        let &Branch {
            p: (lambda, tp, a),
            q,
        } = list.get(branch).ok_or(DomainError::InvalidRoots)?;
        check_inputs(lambda, tp, a)?;
        let (h, l) = a.two_sum(-u3);
        let r = RootData::from_sorted(u1, u2, u3, u3 - u2, h + l);
        Ok(Rod::from_parts(lambda, tp, a, r, q))
    }
}
