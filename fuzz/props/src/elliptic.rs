//! Properties of the elliptic and Jacobi kernels: no panic (implicit), NaN input gives the typed
//! `NotFinite` error, an accepted input never gives NaN, Jacobi identities hold, and f32 agrees
//! with f64 where both accept the input ([`agree`]).
//!
//! # f32 against f64
//!
//! Both precisions evaluate the same inputs, the case's values rounded to f32 (exact in f64).
//! The f64 result stands for the exact value y (its own error is ~2^-29 of f32's). A kernel
//! within its budget B (ulps of f32, the issue budgets: K, E, R_F, R_C 2; R_D 3; R_J, Π,
//! F, E(φ), am 4; ε, Π(φ) 8; principal values 32; sn cn dn 4 eps absolute) on its test sets
//! behaves, on any input,
//! like the exact function of inputs that its internal roundings perturbed: each derived
//! argument (1 − m, u reduced by the period, the spread of R_J's arguments, …) carries a relative
//! error of a few ε/2. So the tolerance is the budget plus the conditioning of f at x:
//!
//! |y32 − y64| ≤ B·ulp32(y64) + C·ε32·Σ_i |x_i ∂f/∂x_i|(x),  C = 4,
//!
//! C = 4: eight roundings of half an ulp per argument (the same allowance as the classifier's
//! η). The relative condition numbers are estimated from the f64 kernel by one-sided
//! differences, |x_i ∂f/∂x_i| ≈ max_± |f(x_i(1 ± δ)) − f(x)|/δ with δ = 2^-26 (f64 rounding
//! noise ≤ 2^-26 |f|, well below ε32 |f|); a side that leaves the domain is not used, a variable
//! with no usable side skips the comparison. For sn, cn, dn the unit is absolute (B·ε32 + …).
//! The Jacobi functions (sn, cn, dn, am, ε) depend on u through the phase u/K: their u-term is
//! the analytic |u ∂/∂u| (∂am = dn, ∂ε = dn²; a secant across many periods saturates) plus
//! the second-order Taylor term of the perturbation, |u|·2 L2 ε32|u| with L2 = 2 max(1,
//! |m|)^(3/2) ≥ sup |f″| (a steep stretch within the rounding of u, as for m ≪ −1), and
//! where ε32|u| ≥ K (the quarter period: K(m), or K(1/m)/√m for m > 1) the rounding of u spans
//! a quarter period and they are not compared (f32 am(−1 | 5.96e28) is then 0, f64 4e−15). An
//! input in f32's subnormal range is rounded absolutely (u_min = 2^-149), not relatively: its term is
//! |x_i ∂f/∂x_i|·(1 + u_min/(ε32 |x_i|)).
//! For Π(n; φ|m) the φ-term is at least the analytic |φ|/(|1 − n sin²φ| √|1 − m sin²φ|) (a
//! secant across δ misses the pole's 1/(1 − n sin²φ)).
//! Not compared either: Π(n; φ|m) beyond the first half-period where the complete Π(n|m) is
//! below f32's normal range (|n| ≳ 2^84): the 2kΠ(n|m) term then carries Π's subnormal
//! rounding times 2|k| (the kernel's documented range).
//! Not compared: inputs beyond 2^100 and results beyond 2^±100 in magnitude (f32's range less
//! a margin for its intermediates such as n sin²φ, φ/π, x·y; below it ulp32 is at least 2^-149
//! absolute), and inputs where either precision returns an error.

use crate::edge::Edge;
use arbitrary::Arbitrary;
use elastica_elliptic as el;
use elastica_real::Real;

/// One elliptic-kernel call chosen by the fuzzer.
#[derive(Arbitrary, Debug, Clone, Copy)]
pub struct EllipticCase {
    /// Which function (mod the number of functions).
    pub func: u8,
    /// Up to four arguments.
    pub args: [Edge; 4],
}

const NFUNC: u8 = 17;

/// Evaluate function `f` on `a`; `Ok(values)` (up to 3 outputs) or the kernel's error.
fn eval<T: Real>(f: u8, a: [T; 4]) -> Result<[T; 3], el::Error> {
    let [x, y, z, p] = a;
    let one = |r: el::Result<T>| r.map(|v| [v, T::ZERO, T::ZERO]);
    match f % NFUNC {
        0 => one(el::agm(x, y)),
        1 => one(el::ellip_k(x)),
        2 => one(el::ellip_k_mc(x)),
        3 => one(el::ellip_e(x)),
        4 => one(el::ellip_e_mc(x)),
        5 => one(el::ellip_pi(x, y)),
        6 => one(el::ellip_f(x, y)),
        7 => one(el::ellip_einc(x, y)),
        8 => one(el::ellip_piinc(x, y, z)),
        9 => one(el::carlson_rf(x, y, z)),
        10 => one(el::carlson_rd(x, y, z)),
        11 => one(el::carlson_rj(x, y, z, p)),
        12 => one(el::carlson_rc(x, y)),
        13 => el::jacobi_sncndn(x, y).map(|j| [j.sn, j.cn, j.dn]),
        14 => el::jacobi_sncndn_mc(x, y).map(|j| [j.sn, j.cn, j.dn]),
        15 => one(el::jacobi_am(x, y)),
        _ => one(el::jacobi_epsilon(x, y)),
    }
}

fn arity(f: u8) -> usize {
    match f % NFUNC {
        1..=4 => 1,
        8..=10 => 3,
        11 => 4,
        _ => 2,
    }
}

fn check_prec<T: Real>(case: &EllipticCase) -> Result<(), String> {
    let v = case.args.map(|e| T::c(e.value()));
    let used = v.get(..arity(case.func)).unwrap_or(&[]);
    let any_nan = used.iter().any(|x| x.is_nan());
    let r = eval(case.func, v);
    match r {
        Ok(out) => {
            if any_nan {
                return Err(format!(
                    "func {} accepted NaN input {:?}: {:?}",
                    case.func % NFUNC,
                    used,
                    out
                ));
            }
            if out.iter().any(|o| o.is_nan()) {
                return Err(format!(
                    "func {} gave NaN for {:?}: {:?}",
                    case.func % NFUNC,
                    used,
                    out
                ));
            }
            let f = case.func % NFUNC;
            if f == 13 || f == 14 {
                let [sn, cn, dn] = out;
                let tol = T::c(16.0) * T::EPS;
                let s2c2 = sn * sn + cn * cn - T::ONE;
                // dn(u|m) = cn(√m u | 1/m) changes sign for m > 1 (jacobi_sncndn, f == 13).
                let m_above_one = f == 13 && used.get(1).is_some_and(|m| *m > T::ONE);
                if s2c2.abs() > tol || sn.abs() > T::ONE + tol || (dn < T::ZERO && !m_above_one) {
                    return Err(format!("jacobi identity fails at {:?}: {:?}", used, out));
                }
            }
            Ok(())
        }
        Err(e) => {
            if any_nan && e != el::Error::NotFinite {
                return Err(format!(
                    "func {}: NaN input gave {:?}, not NotFinite",
                    case.func % NFUNC,
                    e
                ));
            }
            Ok(())
        }
    }
}

/// The issue budget of function `f` at `x` in f32 ulps (sn, cn, dn: eps absolute). Principal
/// values (Π(n|m) with n > 1, Π(n; φ|m) across n sin²φ = 1, R_J with p < 0, R_C with y < 0)
/// have the documented principal-value budget 32 (README, host-tests `elliptic_carlson`
/// `PV_BUDGET`): their formulas' terms cancel inside the kernel, which the inputs' condition
/// numbers do not see (R_J(2.8e-45, 6.4e19, 6.4e19, −2) in f32: 25 ulp at an input condition
/// of 1.5).
fn budget(f: u8, x: &[f64; 4]) -> f64 {
    let pv = match f % NFUNC {
        5 => x[0] > 1.0,
        8 => {
            x[0] > 1.0
                && (x[1].abs() >= core::f64::consts::FRAC_PI_2 || x[0] * x[1].sin().powi(2) > 1.0)
        }
        11 => x[3] < 0.0,
        12 => x[1] < 0.0,
        _ => false,
    };
    if pv {
        return 32.0;
    }
    match f % NFUNC {
        0..=4 | 9 | 12 => 2.0, // agm, K, E, R_F, R_C
        10 => 3.0,             // R_D
        8 => 8.0,              // Π(φ)
        // ε: host-tests `jacobi` has asserted ε ≤ 8 since ε was written (a sum r·coef +
        // dn·sc + Z whose terms reach 3.7 times the value for m in (1, 2]; the m ∈ [0, 1]
        // uniform set itself measures 4.63 ulp in f32); 4 was sn, cn, dn's budget
        16 => 8.0,
        _ => 4.0, // Π, F, E(φ), R_J, sn cn dn, am
    }
}

/// Multiplier C of the conditioning term (see the module docs).
const COND_C: f64 = 4.0;
/// Relative step of the condition-number estimate.
const DELTA: f64 = 1.0 / 67_108_864.0; // 2^-26
/// Largest magnitude compared (2^100).
const RANGE: f64 = 1.2676506002282294e30;

/// The quarter period in u of the Jacobi functions at parameter m: K(m) for m ≤ 1 (also m < 0,
/// where K(m) = K(μ)/√(1 − m); +∞ at m = 1, no period), K(1/m)/√m for m > 1 (DLMF 22.17.2);
/// `None` where K is not available.
fn quarter_period(m: f64) -> Option<f64> {
    let k = if m > 1.0 {
        el::ellip_k(1.0 / m).ok()? / m.sqrt()
    } else {
        el::ellip_k(m).ok()?
    };
    (!k.is_nan()).then_some(k)
}

/// f32 ulp of a value given in f64 (2^-149 floor).
fn ulp32(y: f64) -> f64 {
    let a = y.abs() as f32;
    if !a.is_finite() {
        return f64::INFINITY;
    }
    let next = f32::from_bits(a.to_bits() + 1);
    f64::from(next) - f64::from(a)
}

/// f32 against f64 on the same (f32-exact) inputs: `Err` when they disagree beyond the budget
/// and the conditioning (module docs).
pub fn agree(case: &EllipticCase) -> Result<(), String> {
    let f = case.func % NFUNC;
    let n = arity(f);
    let x32: [f32; 4] = case.args.map(|e| e.value() as f32);
    let x: [f64; 4] = x32.map(f64::from);
    if x[..n].iter().any(|v| !(v.abs() <= RANGE)) {
        return Ok(()); // f32 intermediates (n sin²φ, φ/π, x·y, …) overflow: no budget there
    }
    let (Ok(y32), Ok(y64)) = (eval::<f32>(f, x32), eval::<f64>(f, x)) else {
        return Ok(());
    };
    let outs = if f == 13 || f == 14 { 3 } else { 1 };
    if f == 8 && x[1].abs() > std::f64::consts::FRAC_PI_2 {
        // Π(n; φ|m) = Π(n; r|m) + 2kΠ(n|m): a subnormal f32 Π(n|m) is rounded absolutely
        if !el::ellip_pi(x[0], x[2])
            .is_ok_and(|p| p == 0.0 || p.abs() >= f64::from(f32::MIN_POSITIVE))
        {
            return Ok(());
        }
    }
    // the Jacobi functions' parameter m (f 14 takes m_c)
    let jac_m = match f {
        13 | 15 | 16 => Some(x[1]),
        14 => Some(1.0 - x[1]),
        _ => None,
    };
    if let Some(m) = jac_m {
        // sn, cn, dn (period 4K), am and ε (am − πu/(2K) and ε − E u/K periodic) are
        // functions of the phase u/K: once the rounding of u in f32 spans a quarter period
        // (ε32 |u| ≥ K), no digit of their periodic part is determined by the f32 input
        if !quarter_period(m).is_some_and(|k| f64::from(f32::EPSILON) * x[0].abs() < k) {
            return Ok(());
        }
    }
    // condition numbers Σ_i |x_i ∂f/∂x_i| per output, from f64 one-sided differences
    let mut cond = [0.0f64; 3];
    for i in 0..n {
        let xi = x[i];
        if xi == 0.0 {
            continue; // 0 is exact: no rounding to propagate
        }
        let mut best: Option<[f64; 3]> = None;
        for side in [1.0, -1.0] {
            let mut xp = x;
            xp[i] = xi * (1.0 + side * DELTA);
            if let Ok(yp) = eval::<f64>(f, xp) {
                let d = [0, 1, 2].map(|k| (yp[k] - y64[k]).abs() / DELTA);
                if d.iter().all(|v| v.is_finite()) {
                    best = Some(match best {
                        Some(b) => [0, 1, 2].map(|k| b[k].max(d[k])),
                        None => d,
                    });
                }
            }
        }
        let Some(mut b) = best else {
            return Ok(()); // no usable side: the conditioning is unknown here
        };
        if f == 8 && i == 1 {
            // Π(n; φ|m) next to its pole n sin²φ = 1: the secant across δ = 2^-26 leaves the
            // region where the integrand's 1/(1 − n sin²φ) is linear (f32 Π(2^90; 2^-45 | m),
            // 1 − n sin²φ = 2.7e-28: secant 8.7e-5, analytic 1e26), so the analytic
            // |φ ∂Π/∂φ| = |φ|/(|1 − n sin²φ| √|1 − m sin²φ|) (∞ where f64 rounds onto the pole)
            let s2 = xi.sin().powi(2);
            let d = (1.0 - x[0] * s2).abs() * (1.0 - x[2] * s2).abs().sqrt();
            b[0] = b[0].max(xi.abs() / d);
        }
        if let (Some(m), 0) = (jac_m, i) {
            // periodic in u: a secant across many periods saturates at 2/δ, so the u-term is
            // the analytic |u ∂/∂u| (∂sn = cn dn, ∂cn = −sn dn, ∂dn = −m sn cn, ∂am = dn,
            // ∂ε = dn²) plus the second-order Taylor term of the perturbation C ε32 |u|:
            // |Δf| ≤ |f′| δ + ½ L2 δ² with L2 = 2 max(1, |m|)^(3/2) ≥ sup |f″| (for m < 0,
            // 1 ≤ dn ≤ √(1 − m): |sn″|, |cn″| ≤ 1 + 2|m|, |dn″| ≤ |m|√(1 − m), |ε″| ≤
            // 2|m|√(1 − m); m > 1 and m ∈ [0, 1] lower), i.e. |u|·(|f′| + 2 L2 ε32 |u|) for C = 4.
            // Where the rounding of u moves the phase across a steep stretch (dn up to √(1 − m)
            // for m ≪ −1) the first-order term alone is not a bound: sn(−3.97 | −5.5e14) has
            // |f′| = 9.9 at the f64 point and up to 2.4e7 within ε32|u| of it
            let Ok(j) = el::jacobi_sncndn(xi, m) else {
                return Ok(());
            };
            let an = match f {
                15 => [j.dn.abs(), 0.0, 0.0],
                16 => [j.dn * j.dn, 0.0, 0.0],
                _ => [
                    (j.cn * j.dn).abs(),
                    (j.sn * j.dn).abs(),
                    (m * j.sn * j.cn).abs(),
                ],
            };
            let l2 = 2.0 * m.abs().max(1.0).powf(1.5);
            let second = 2.0 * l2 * f64::from(f32::EPSILON) * xi.abs();
            for k in 0..3 {
                b[k] = b[k].max(xi.abs() * (an[k] + second));
            }
        }
        // the rounding of an input is ε relative in the normal range, u_min absolute below it
        // (the f32 kernel computes with the subnormal as given): |x ∂f/∂x|·(ε + u_min/|x|)/ε
        let sub = 1.0 + f64::from(f32::from_bits(1)) / (f64::from(f32::EPSILON) * xi.abs());
        for k in 0..3 {
            cond[k] += b[k] * sub;
        }
    }
    let eps = f64::from(f32::EPSILON);
    for k in 0..outs {
        let (a, b) = (f64::from(y32[k]), y64[k]);
        if !(b.abs() <= RANGE) || (b != 0.0 && b.abs() < 1.0 / RANGE) {
            continue;
        }
        let unit = if outs == 3 { eps } else { ulp32(b) };
        let tol = budget(f, &x) * unit + COND_C * eps * cond[k];
        let d = (a - b).abs();
        if !(d <= tol) {
            return Err(format!(
                "func {f}: f32 vs f64 at {:?} (output {k}): f32 {a:e}, f64 {b:e}, |Δ| = {d:e} > \
                 {} ulp32 + {COND_C} eps32·cond (cond {:e}) = {tol:e}",
                &x[..n],
                budget(f, &x),
                cond[k]
            ));
        }
    }
    Ok(())
}

/// Check every property for `case`, in f64 and f32, and their agreement.
pub fn check(case: &EllipticCase) -> Result<(), String> {
    check_prec::<f64>(case)?;
    check_prec::<f32>(case)?;
    agree(case)
}
