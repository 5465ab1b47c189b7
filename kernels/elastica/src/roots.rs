//! The roots u1 ≤ u2 ≤ u3 of p3 (eq. 2.26–2.31) and their differences, accurate near double roots.
//!
//! p3(u) = −f(u), f(u) = u³ + ε2 u² + ε1 u + ε0 with (eq. 2.27)
//! ε0 = (λa − 2tP)², ε1 = 4λtP − 2λ²a + a² − 4, ε2 = λ² − 2a.
//!
//! Method (ERRATA C5, C6, C10):
//! 1. ε0, ε1, ε2 in double-word arithmetic from the exact binary inputs, so the digits that
//!    cancel near the singular sets are kept (ε0 = 0 and ε1 = 0 come out exactly zero).
//! 2. ε0 = 0 exactly: f = u (u² + ε2 u + ε1), the quadratic with a double-word discriminant.
//! 3. Otherwise trigonometric first approximations (eq. 2.31) only to decide which pair of
//!    roots is close: (u2, u3) (helices, straight rods) or (u1, u2) (homoclinics, n → 1).
//!    The close pair is re-solved from the Taylor coefficients of f at a centre c between the
//!    two (the critical point of f, or 0), computed in double-word: the two small roots t of
//!    g(t) = f(c + t) come from a straddling quadratic (no cancellation) and Newton on g, so
//!    their difference is exact to a few ulps of itself. The isolated root is polished by
//!    Newton with a double-word residual. The root of smallest magnitude is taken from
//!    u1 u2 u3 = −ε0 (eq. 2.28c), so u2 and n_c = u2/u3 keep relative accuracy as u2 → 0.
//! 4. v1 = a − u3 = 2 z1 (Appendix C) is polished separately (Newton in v = a − u with a
//!    double-word residual), since ż(0) = v1/2 sets the z-drift.
use elastica_real::Dd;
use elastica_real::Real;

/// ε0, ε1, ε2 of eq. 2.27 in double-word, and q = 2tP − λa (so ε0 = q²).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Coeffs<T> {
    pub e0: Dd<T>,
    pub e1: Dd<T>,
    pub e2: Dd<T>,
    pub q: Dd<T>,
}

pub(crate) fn coeffs<T: Real>(lambda: T, tp: T, a: T) -> Coeffs<T> {
    let two = T::TWO;
    let four = T::c(4.0);
    // q = 2tP − λa
    let q = Dd::prod(lambda, a).neg().add_t(two * tp);
    let e0 = q.mul(q);
    let l2 = Dd::prod(lambda, lambda);
    let e1 = Dd::prod(lambda, tp)
        .scale(four)
        .add(l2.mul_t(a).scale(-two))
        .add(Dd::prod(a, a))
        .add_t(-four);
    let e2 = l2.add_t(-two * a);
    Coeffs { e0, e1, e2, q }
}

/// Discriminant of the monic cubic, division-free (ERRATA C10):
/// Δ = ε2²ε1² − 4ε1³ − 4ε2³ε0 − 27ε0² + 18ε2ε1ε0, in double-word.
pub(crate) fn discriminant<T: Real>(c: &Coeffs<T>) -> Dd<T> {
    let (e0, e1, e2) = (c.e0, c.e1, c.e2);
    let e1s = e1.mul(e1);
    let e2s = e2.mul(e2);
    let t1 = e2s.mul(e1s);
    let t2 = e1s.mul(e1).scale(T::c(-4.0));
    let t3 = e2s.mul(e2).mul(e0).scale(T::c(-4.0));
    let t4 = e0.mul(e0).mul_t(T::c(-27.0));
    let t5 = e2.mul(e1).mul(e0).mul_t(T::c(18.0));
    t1.add(t2).add(t3).add(t4).add(t5)
}

/// f(u) in double-word at a working-precision u.
#[inline]
pub(crate) fn f_dd<T: Real>(c: &Coeffs<T>, u: T) -> Dd<T> {
    c.e2.add_t(u).mul_t(u).add(c.e1).mul_t(u).add(c.e0)
}

/// f(u) at a double-word u.
#[inline]
fn f_dd2<T: Real>(c: &Coeffs<T>, u: Dd<T>) -> Dd<T> {
    c.e2.add(u).mul(u).add(c.e1).mul(u).add(c.e0)
}

/// f'(u) in double-word.
#[inline]
fn f1_dd<T: Real>(c: &Coeffs<T>, u: T) -> Dd<T> {
    // 3u² + 2ε2 u + ε1
    Dd::prod(u, u)
        .mul_t(T::THREE)
        .add(c.e2.mul_t(u).scale(T::TWO))
        .add(c.e1)
}

/// Roots and their differences. Invariants: u1 ≤ 0 ≤ u2 ≤ u3, d21 = u2 − u1, d23 = u3 − u2,
/// d31 = u3 − u1, each ≥ 0 and accurate to a few ulps of itself; v1 ≈ a − u3.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RootData<T> {
    /// Smallest root u1 ≤ 0.
    pub u1: T,
    /// Middle root u2 ≥ 0 (minimum of u = ρ²).
    pub u2: T,
    /// Largest root u3 ≥ u2 (maximum of u = ρ²).
    pub u3: T,
    /// u2 − u1.
    pub d21: T,
    /// u3 − u2.
    pub d23: T,
    /// u3 − u1.
    pub d31: T,
    /// a − u3 = 2 z1 = 2 ż(0).
    pub v1: T,
}

impl<T: Real> RootData<T> {
    /// The roots u1 ≤ 0 ≤ u2 ≤ u3 with d21 = u2 − u1 and d31 = u3 − u1 by subtraction (no
    /// cancellation: u1 ≤ 0 ≤ u2), the gap d23 = u3 − u2 as the caller has it (direct or by
    /// subtraction), and v1 = a − u3.
    #[inline(always)]
    pub(crate) fn from_sorted(u1: T, u2: T, u3: T, d23: T, v1: T) -> Self {
        RootData {
            u1,
            u2,
            u3,
            d21: u2 - u1,
            d23,
            d31: u3 - u1,
            v1,
        }
    }
}

/// Outcome of the root stage.
#[derive(Clone, Copy, Debug)]
pub(crate) enum RootsOutcome<T> {
    Ok(RootData<T>),
    /// Δ < 0 near a double root at c (a slightly below a_Min: clamp to a helix if a = fl(a_Min)).
    ComplexPair {
        c: T,
    },
    /// Out of the domain by a clear margin (one real root, or u3 < 0).
    Outside,
}

fn sort3<T: Real>(a: T, b: T, c: T) -> (T, T, T) {
    let (a, b) = if a <= b { (a, b) } else { (b, a) };
    let (b, c) = if b <= c { (b, c) } else { (c, b) };
    let (a, b) = if a <= b { (a, b) } else { (b, a) };
    (a, b, c)
}

/// Newton on f with a double-word residual, from u0 (isolated simple root).
fn polish_dd<T: Real>(c: &Coeffs<T>, u0: T) -> T {
    let e2 = c.e2.t();
    let e1 = c.e1.t();
    let mut u = u0;
    let mut last = T::infinity();
    for _ in 0..T::NEWTON_ITERS {
        let fv = f_dd(c, u).t();
        let d = (T::THREE * u + T::TWO * e2) * u + e1;
        if fv == T::ZERO || d == T::ZERO || !d.is_finite() {
            break;
        }
        let step = fv / d;
        if !(step.abs() < last) {
            break; // not contracting: keep the best iterate
        }
        last = step.abs();
        u = u - step;
        // done when this step or the next is below ε|u|/4: Newton's next error is
        // ≈ |f″/(2f′)|·step², f″ = 6u + 2ε2 (the root is simple and isolated here)
        let f2 = (T::c(6.0) * u + T::TWO * e2).abs();
        if step.abs() <= T::EPS * u.abs() * T::c(0.25)
            || step * step * f2 <= T::EPS * u.abs() * d.abs() * T::HALF
        {
            break;
        }
    }
    u
}

/// Newton in v = a − u on f(a − v) with a double-word residual: v1 = a − u3 to a few ulps of v1.
fn polish_v<T: Real>(c: &Coeffs<T>, a: T, v0: T) -> T {
    let e2 = c.e2.t();
    let e1 = c.e1.t();
    let mut v = v0;
    let mut last = T::infinity();
    for _ in 0..T::NEWTON_ITERS {
        let (uh, ul) = a.two_sum(-v);
        let fv = f_dd2(c, Dd { hi: uh, lo: ul }).t();
        let u = uh;
        let d = (T::THREE * u + T::TWO * e2) * u + e1;
        if fv == T::ZERO || d == T::ZERO || !d.is_finite() {
            break;
        }
        let step = fv / d; // dv = +f/f'
        if !(step.abs() < last) {
            break;
        }
        last = step.abs();
        v = v + step;
        // as in `polish_dd`: the next Newton error ≈ |f″/(2f′)|·step² against ε|v|/4
        let f2 = (T::c(6.0) * u + T::TWO * e2).abs();
        if step.abs() <= T::EPS * v.abs() * T::c(0.25)
            || step * step * f2 <= T::EPS * v.abs() * d.abs() * T::HALF
        {
            break;
        }
    }
    v
}

/// Two roots of g(t) = t³ + g2 t² + g1 t + g0 on either side of 0 (g0·g2 ≤ 0), from the
/// straddling quadratic g2 t² + g1 t + g0 (tight pair) or from the given starts, then Newton
/// on the cubic in working precision (relative accuracy: the coefficients are accurate to an
/// ulp of themselves and the roots are well conditioned in them).
fn straddle<T: Real>(g0: T, g1: T, g2: T, start: Option<(T, T)>) -> (T, T) {
    let (mut lo, mut hi) = match start {
        Some(s) => s,
        None => {
            let disc = g1 * g1 - T::c(4.0) * g2 * g0;
            let sq = if disc > T::ZERO { disc.sqrt() } else { T::ZERO };
            let qq = -(g1 + sq.copysign(g1)) * T::HALF;
            if qq == T::ZERO || g2 == T::ZERO {
                (T::ZERO, T::ZERO)
            } else {
                let r1 = qq / g2;
                let r2 = g0 / qq;
                if r1 <= r2 {
                    (r1, r2)
                } else {
                    (r2, r1)
                }
            }
        }
    };
    let newton = |t0: T| -> T {
        let mut t = t0;
        let mut last = T::infinity();
        for _ in 0..T::NEWTON_ITERS {
            let g = ((t + g2) * t + g1) * t + g0;
            let d = (T::THREE * t + T::TWO * g2) * t + g1;
            if g == T::ZERO || d == T::ZERO || !d.is_finite() {
                break;
            }
            let step = g / d;
            if !(step.abs() < last) {
                break;
            }
            last = step.abs();
            t = t - step;
            if step.abs() <= T::EPS * t.abs() * T::c(0.25) {
                break;
            }
        }
        t
    };
    let nlo = newton(lo);
    let nhi = newton(hi);
    if nlo <= T::ZERO && nlo.is_finite() {
        lo = nlo;
    }
    if nhi >= T::ZERO && nhi.is_finite() {
        hi = nhi;
    }
    (lo.min(T::ZERO), hi.max(T::ZERO))
}

/// Larger critical point of f: root of 3c² + 2ε2 c + ε1 = 0; None when f is monotone.
fn critical_hi<T: Real>(e2: T, e1: T) -> Option<T> {
    let dp = e2 * e2 - T::THREE * e1;
    if dp < T::ZERO {
        return None;
    }
    let r = dp.sqrt();
    Some(if e2 <= T::ZERO {
        (r - e2) / T::THREE
    } else {
        -e1 / (e2 + r)
    })
}

/// Roots of p3 for (λ, tP, a) with its coefficients `c` (from [`coeffs`]); the inputs are
/// finite and in range (checked by the caller).
pub(crate) fn p3_roots<T: Real>(c: &Coeffs<T>, a: T) -> RootsOutcome<T> {
    let c = *c;
    let e2 = c.e2.t();
    let e1 = c.e1.t();
    let e0 = c.e0.t();
    if c.e0.is_zero() {
        return roots_e0_zero(&c, a);
    }
    // First approximations (eq. 2.31, depressed cubic t³ + p t + qq).
    let third = T::ONE / T::THREE;
    let shift = -e2 * third;
    let p = e1 - e2 * e2 * third;
    let qq = T::TWO * e2 * e2 * e2 / T::c(27.0) - e1 * e2 * third + e0;
    let (a1, a2, a3) = if p >= T::ZERO {
        (shift, shift, shift)
    } else {
        let r = T::TWO * (-p * third).sqrt();
        let arg = (T::c(1.5) * qq / p) * (-T::THREE / p).sqrt();
        let arg = arg.max(-T::ONE).min(T::ONE);
        let th = arg.acos() * third;
        // cos(θ ∓ 2π/3) = −½ cos θ ± (√3/2) sin θ: one sin_cos for the three first guesses
        let (st, ct) = th.sin_cos();
        let h3 = T::c(0.866_025_403_784_438_6) * st;
        let hc = -ct * T::HALF;
        sort3(shift + r * ct, shift + r * (hc + h3), shift + r * (hc - h3))
    };
    let gap21 = a2 - a1;
    let gap32 = a3 - a2;
    let tight = T::c(1e-3);
    if gap32 <= gap21 {
        // Pair (u2, u3) about the critical point c (helices, straight rods); u1 isolated.
        let cc = match critical_hi(e2, e1) {
            Some(x) => x,
            None => return RootsOutcome::Outside,
        };
        // The local minimum of f lies in [u2, u3] ⊂ [0, ∞) on every rod (ε0 = −u1u2u3 ≥ 0
        // forbids u1 ≤ u2 < 0 < u3), so a clearly negative cc means no rod: all three roots
        // are negative or complex. Without this test a near-triple negative root (fuzz:
        // λ = tP = −2.90934, a = 1, roots ≈ −2.15 three times, a < a_Min = 2) sent the
        // straddle's degenerate quadratic (g2 ≈ g1 ≈ 0) to a spurious u3 = 14.2.
        if cc < -T::c(8.0) * T::EPS * (e2.abs() + e1.abs().sqrt() + T::ONE) {
            return RootsOutcome::Outside;
        }
        let g0 = f_dd(&c, cc).t();
        if g0 > T::ZERO {
            // local minimum of f above zero: complex pair (Δ < 0)
            return RootsOutcome::ComplexPair { c: cc };
        }
        let g1 = f1_dd(&c, cc).t();
        let g2 = c.e2.add_t(T::THREE * cc).t();
        let start = if gap32 > tight * gap21 {
            Some((a2 - cc, a3 - cc))
        } else {
            None
        };
        let (t2, t3) = straddle(g0, g1, g2, start);
        let u3 = cc + t3;
        if !(u3 > T::ZERO) {
            return RootsOutcome::Outside;
        }
        let mut u1 = polish_dd(&c, a1);
        let u2;
        let u2c = cc + t2;
        // The pair must not straddle 0 by more than its rounding (ε0 ≥ 0 forbids
        // u1 ≤ u2 < 0 < u3): such roots belong to no rod. Fuzz: f32 (λ, tP, a) =
        // (−3.9999995, 4.0000014, −2.000001), where f32's a_Min rounds to a but f64's is
        // −1.99998 (a double root of Δ at tP = −λ), gave u2c = −1.9e−7 and then u2 > u3.
        if u2c < -T::c(8.0) * T::EPS * (cc.abs() + t2.abs() + t3.abs()) {
            return RootsOutcome::Outside;
        }
        if -u1 >= u2c {
            u2 = e0 / (-u1 * u3);
        } else {
            u2 = u2c;
            u1 = -e0 / (u2 * u3);
        }
        if !(u1 < T::ZERO) || !(u2 >= T::ZERO) || !u1.is_finite() || !u2.is_finite() || u2 > u3 {
            return RootsOutcome::Outside;
        }
        let d23 = t3 - t2;
        let v1 = if gap32 > tight * gap21 {
            polish_v(&c, a, a - u3)
        } else {
            let (h, l) = a.two_sum(-cc);
            Dd { hi: h, lo: l }.add_t(-t3).t()
        };
        RootsOutcome::Ok(RootData::from_sorted(u1, u2, u3, d23, v1))
    } else {
        // Pair (u1, u2) about 0 (homoclinics, n → 1); u3 isolated. Same test on the local
        // minimum as above: Newton from a3 near a negative triple root jumps far right.
        if let Some(cc) = critical_hi(e2, e1) {
            if cc < -T::c(8.0) * T::EPS * (e2.abs() + e1.abs().sqrt() + T::ONE) {
                return RootsOutcome::Outside;
            }
        }
        let u3 = polish_dd(&c, a3);
        if !(u3 > T::ZERO) {
            return RootsOutcome::Outside;
        }
        let start = if gap21 > tight * gap32 || e2 >= T::ZERO {
            Some((a1.min(T::ZERO), a2.max(T::ZERO)))
        } else {
            None
        };
        let (mut u1, mut u2) = straddle(e0, e1, e2, start);
        // smallest magnitude from the product u1 u2 u3 = −ε0
        if -u1 <= u2 {
            if u2 > T::ZERO {
                u1 = -e0 / (u2 * u3);
            }
        } else {
            u2 = e0 / (-u1 * u3);
        }
        if !(u1 < T::ZERO) || !(u2 >= T::ZERO) || !u1.is_finite() || !u2.is_finite() || u2 > u3 {
            return RootsOutcome::Outside;
        }
        let v1 = polish_v(&c, a, a - u3);
        RootsOutcome::Ok(RootData::from_sorted(u1, u2, u3, u3 - u2, v1))
    }
}

/// ε0 = 0 exactly (tP = aλ/2): f = u (u² + ε2 u + ε1) (ERRATA C5).
fn roots_e0_zero<T: Real>(c: &Coeffs<T>, a: T) -> RootsOutcome<T> {
    let disc = c.e2.mul(c.e2).sub(c.e1.scale(T::c(4.0)));
    if disc.hi < T::ZERO {
        return RootsOutcome::Outside; // only u = 0: not a rod (Sec. III A)
    }
    let e2 = c.e2.t();
    let e1 = c.e1.t();
    let dh = disc.t();
    let sq = if dh > T::ZERO {
        // √(hi + lo) to double-word-informed working precision
        let s = disc.hi.sqrt();
        s + disc.lo / (T::TWO * s)
    } else {
        T::ZERO
    };
    // r± = (−ε2 ± sq)/2 without cancellation
    let (rm, rp) = if e2 >= T::ZERO {
        let rm = (-e2 - sq) * T::HALF;
        let rp = if rm != T::ZERO { e1 / rm } else { T::ZERO };
        (rm, rp)
    } else {
        let rp = (sq - e2) * T::HALF;
        let rm = if rp != T::ZERO { e1 / rp } else { T::ZERO };
        (rm, rp)
    };
    let (rm, rp) = if rm <= rp { (rm, rp) } else { (rp, rm) };
    // Order {0, rm, rp}; rp − rm = sq exactly-ish.
    let z = T::ZERO;
    let (u1, u2, u3, d21, d23, d31);
    if rp <= z {
        // 0 is the largest: u3 = 0 (straight rod if rp = 0 too; all ≤ 0)
        if rp < z {
            // u2 = rp < 0 ≤ ... u2 must be ≥ 0: u3 = 0, u2 = rp < 0 → outside
            return RootsOutcome::Outside;
        }
        u1 = rm;
        u2 = z;
        u3 = z;
        d21 = -rm;
        d23 = z;
        d31 = -rm;
    } else if rm >= z {
        // 0 smallest: u1 = 0 (non-inflexional side)
        u1 = z;
        u2 = rm;
        u3 = rp;
        d21 = rm;
        d23 = sq;
        d31 = rp;
    } else {
        // rm < 0 < rp: u2 = 0 (axis crossing)
        u1 = rm;
        u2 = z;
        u3 = rp;
        d21 = -rm;
        d23 = rp;
        d31 = sq;
    }
    let v1 = if u3 > z && d23 > T::c(1e-3) * d31 {
        polish_v(c, a, a - u3)
    } else {
        let (h, l) = a.two_sum(-u3);
        h + l
    };
    RootsOutcome::Ok(RootData {
        u1,
        u2,
        u3,
        d21,
        d23,
        d31,
        v1,
    })
}
