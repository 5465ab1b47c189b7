//! Properties of the raw (unvalidated) kernels, `elastica_elliptic::raw`.
//!
//! The raw general kernels (`raw::carlson_rf`, `carlson_rd`, `carlson_rj`, `carlson_rc`,
//! `jacobi_sncndn_mc`) equal the validated ones bitwise where those give a finite value (the raw
//! preconditions: the poles, which the validated kernels answer with ±∞, are outside them), and
//! never panic elsewhere.

use crate::edge::Edge;
use arbitrary::Arbitrary;
use elastica_elliptic as el;
use elastica_elliptic::raw;
use elastica_real::Real;

/// One raw-kernel call chosen by the fuzzer.
#[derive(Arbitrary, Debug, Clone, Copy)]
pub struct RawCase {
    /// Which kernel (mod 10).
    pub func: u8,
    /// c, Δ (their absolute values for the rod kernels when `rod_domain`).
    pub cd: [Edge; 2],
    /// p values.
    pub p: [Edge; 3],
    /// Map c, Δ into [0, 1] with Δ ≥ c and take |p| instead of using them raw.
    pub rod_domain: bool,
}

const NFUNC: u8 = 5;

fn same<T: Real>(a: T, b: T) -> bool {
    Real::to_f64(a).to_bits() == Real::to_f64(b).to_bits() || (a.is_nan() && b.is_nan())
}

fn check_prec<T: Real>(case: &RawCase) -> Result<(), String> {
    let (c, d) = {
        let [a, b] = case.cd.map(|e| e.value());
        if case.rod_domain {
            // |cn| ≤ dn ≤ 1: c = min, Δ = max of |a|, |b| folded into [0, 1]
            let fold = |x: f64| {
                let x = x.abs();
                if !x.is_finite() {
                    0.5
                } else if x <= 1.0 {
                    x
                } else {
                    x.fract()
                }
            };
            let (a, b) = (fold(a), fold(b));
            (T::c(a.min(b)), T::c(a.max(b)))
        } else {
            (T::c(a), T::c(b))
        }
    };
    let ps = case.p.map(|e| {
        let v = e.value();
        if case.rod_domain {
            T::c(v.abs())
        } else {
            T::c(v)
        }
    });
    let [p1, p2, _] = ps;
    let f = case.func % NFUNC;
    // the raw general kernels against the validated ones (x, y, z = c, Δ, p1; p = p2): the
    // same bits wherever the validated one is `Ok` and finite
    let (xy, xyz, xyzp) = ((c, d), (c, d, p1), (c, d, p1, p2));
    let (name, args, r, v): (&str, &dyn core::fmt::Debug, T, _) = match f {
        0 => (
            "carlson_rf",
            &xyz,
            raw::carlson_rf(c, d, p1),
            el::carlson_rf(c, d, p1),
        ),
        1 => (
            "carlson_rd",
            &xyz,
            raw::carlson_rd(c, d, p1),
            el::carlson_rd(c, d, p1),
        ),
        2 => (
            "carlson_rj",
            &xyzp,
            raw::carlson_rj(c, d, p1, p2),
            el::carlson_rj(c, d, p1, p2),
        ),
        3 => (
            "carlson_rc",
            &xy,
            raw::carlson_rc(c, d),
            el::carlson_rc(c, d),
        ),
        _ => {
            let r = raw::jacobi_sncndn_mc(c, d);
            if let Ok(v) = el::jacobi_sncndn_mc(c, d) {
                if !(same(r.sn, v.sn) && same(r.cn, v.cn) && same(r.dn, v.dn)) {
                    return Err(format!(
                        "raw::jacobi_sncndn_mc{:?} = {r:?} ≠ jacobi_sncndn_mc = {v:?}",
                        (c, d)
                    ));
                }
            }
            return Ok(());
        }
    };
    if let Ok(v) = v {
        if v.is_finite() && !same(r, v) {
            return Err(format!("raw::{name}{args:?} = {r:e} ≠ {name} = {v:e}"));
        }
    }
    Ok(())
}

/// Every property, f64 and f32.
pub fn check(case: &RawCase) -> Result<(), String> {
    check_prec::<f64>(case).map_err(|m| format!("f64: {m}"))?;
    check_prec::<f32>(case).map_err(|m| format!("f32: {m}"))
}
