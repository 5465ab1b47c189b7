//! Report rows for the scalar kernels: elliptic integrals, Carlson, Jacobi, cubic and quartic
//! roots, with their peers (`ellip` crate, `roots` crate) on the same points, and the libm
//! `sin_cos` baseline.
use std::hint::black_box;

use elastica_elliptic::{
    carlson_rc, carlson_rd, carlson_rf, carlson_rj, ellip_e, ellip_einc, ellip_f, ellip_k,
    ellip_pi, ellip_piinc, jacobi_sncndn,
};
use elastica_polyroots::{cubic_roots, quartic_roots};
use elastica_real::Real;

use super::timing::Timing;
use super::vectors::{prec_name, ulp_err, Ref, Stats, Table};
use super::{rejected_note, Ctx, Row};

/// The peers at precision T: the `ellip` crate (Boost-derived Carlson/Legendre) and the
/// `roots` crate (closed-form cubic/quartic), called through one trait so the measurement code
/// is written once for f32 and f64.
pub trait Peer: Real {
    /// ::ellip::ellipk.
    fn p_k(m: Self) -> Option<Self>;
    /// ::ellip::ellipe.
    fn p_e(m: Self) -> Option<Self>;
    /// ::ellip::ellippi(n, m).
    fn p_pi(n: Self, m: Self) -> Option<Self>;
    /// ::ellip::ellipf(φ, m).
    fn p_f(phi: Self, m: Self) -> Option<Self>;
    /// ::ellip::ellipeinc(φ, m).
    fn p_einc(phi: Self, m: Self) -> Option<Self>;
    /// ::ellip::ellippiinc(φ, n, m).
    fn p_piinc(n: Self, phi: Self, m: Self) -> Option<Self>;
    /// ::ellip::elliprf.
    fn p_rf(x: Self, y: Self, z: Self) -> Option<Self>;
    /// ::ellip::elliprd.
    fn p_rd(x: Self, y: Self, z: Self) -> Option<Self>;
    /// ::ellip::elliprj.
    fn p_rj(x: Self, y: Self, z: Self, p: Self) -> Option<Self>;
    /// ::ellip::elliprc.
    fn p_rc(x: Self, y: Self) -> Option<Self>;
    /// ::roots::find_roots_cubic, ascending, into `out`; returns the count.
    fn p_cubic(c: [Self; 4], out: &mut [Self; 4]) -> usize;
    /// ::roots::find_roots_quartic, ascending, into `out`; returns the count.
    fn p_quartic(c: [Self; 5], out: &mut [Self; 4]) -> usize;
}

macro_rules! impl_peer {
    ($t:ty) => {
        impl Peer for $t {
            fn p_k(m: $t) -> Option<$t> {
                ::ellip::ellipk(m).ok()
            }
            fn p_e(m: $t) -> Option<$t> {
                ::ellip::ellipe(m).ok()
            }
            fn p_pi(n: $t, m: $t) -> Option<$t> {
                ::ellip::ellippi(n, m).ok()
            }
            fn p_f(phi: $t, m: $t) -> Option<$t> {
                ::ellip::ellipf(phi, m).ok()
            }
            fn p_einc(phi: $t, m: $t) -> Option<$t> {
                ::ellip::ellipeinc(phi, m).ok()
            }
            fn p_piinc(n: $t, phi: $t, m: $t) -> Option<$t> {
                ::ellip::ellippiinc(phi, n, m).ok()
            }
            fn p_rf(x: $t, y: $t, z: $t) -> Option<$t> {
                ::ellip::elliprf(x, y, z).ok()
            }
            fn p_rd(x: $t, y: $t, z: $t) -> Option<$t> {
                ::ellip::elliprd(x, y, z).ok()
            }
            fn p_rj(x: $t, y: $t, z: $t, p: $t) -> Option<$t> {
                ::ellip::elliprj(x, y, z, p).ok()
            }
            fn p_rc(x: $t, y: $t) -> Option<$t> {
                ::ellip::elliprc(x, y).ok()
            }
            fn p_cubic(c: [$t; 4], out: &mut [$t; 4]) -> usize {
                let r = ::roots::find_roots_cubic(c[0], c[1], c[2], c[3]);
                copy_sorted(r.as_ref(), out)
            }
            fn p_quartic(c: [$t; 5], out: &mut [$t; 4]) -> usize {
                let r = ::roots::find_roots_quartic(c[0], c[1], c[2], c[3], c[4]);
                copy_sorted(r.as_ref(), out)
            }
        }
    };
}
impl_peer!(f32);
impl_peer!(f64);

fn copy_sorted<T: Real>(r: &[T], out: &mut [T; 4]) -> usize {
    let mut n = 0;
    for (o, x) in out.iter_mut().zip(r.iter()) {
        *o = *x;
        n += 1;
    }
    if let Some(s) = out.get_mut(..n) {
        s.sort_by(|a, b| a.partial_cmp(b).unwrap_or(core::cmp::Ordering::Equal));
    }
    n
}

/// Inputs of a scalar file as fixed arrays (unused slots zero).
fn inputs<T: Real>(t: &Table, cols: &[&str]) -> Result<Vec<[T; 4]>, String> {
    let mut out = vec![[T::ZERO; 4]; t.len()];
    for (j, c) in cols.iter().enumerate() {
        for (o, x) in out.iter_mut().zip(t.f64s(c)?) {
            if let Some(slot) = o.get_mut(j) {
                *slot = T::c(x);
            }
        }
    }
    Ok(out)
}

/// Errors (ulps) of `f` over the points; rejected points (None) are counted, not measured.
fn ulp_errors<T: Real>(
    pts: &[[T; 4]],
    refs: &[Ref],
    f: &impl Fn(&[T; 4]) -> Option<T>,
) -> (Stats, usize) {
    let mut errs = Vec::with_capacity(pts.len());
    let mut rejected = 0;
    for (p, r) in pts.iter().zip(refs) {
        match f(p) {
            Some(x) => {
                let e = ulp_err(x, *r);
                if std::env::var_os("ELASTICA_REPORT_DEBUG").is_some()
                    && e.partial_cmp(&1e3) != Some(std::cmp::Ordering::Less)
                {
                    let inp: Vec<f64> = p.iter().map(|v| Real::to_f64(*v)).collect();
                    eprintln!(
                        "  large error {e:e} at {inp:?}: got {:e}, ref {:?}",
                        Real::to_f64(x),
                        r
                    );
                }
                errs.push(e)
            }
            None => rejected += 1,
        }
    }
    (Stats::of(&errs), rejected)
}

/// A row label and the predicate on a point's set name that puts the point into that row.
type Group = (&'static str, fn(&str) -> bool);

/// A kernel call on a point (inputs in the first slots).
type Call<T> = fn(&[T; 4]) -> Option<T>;

/// One scalar kernel at precision T: ours and the `ellip` peer on the same points. Points of
/// principal-value sets (set name `pv:…`, where the value is a cancelling sum) get their own
/// rows under `pv_label`, so the main row shows the ordinary domain.
#[allow(clippy::too_many_arguments)]
fn scalar<T: Peer>(
    ctx: &Ctx,
    rows: &mut Vec<Row>,
    file: &str,
    label: &'static str,
    pv_label: &'static str,
    cols: &[&str],
    ours: impl Fn(&[T; 4]) -> Option<T>,
    peer: impl Fn(&[T; 4]) -> Option<T>,
) -> Result<(), String> {
    let split: [Group; 2] = [
        (label, |s| !s.starts_with("pv:")),
        (pv_label, |s| s.starts_with("pv:")),
    ];
    scalar_sets(ctx, rows, file, &split, cols, ours, peer)
}

/// [`scalar`] with the file's points grouped into rows by a predicate on their set name.
fn scalar_sets<T: Peer>(
    ctx: &Ctx,
    rows: &mut Vec<Row>,
    file: &str,
    groups: &[Group],
    cols: &[&str],
    ours: impl Fn(&[T; 4]) -> Option<T>,
    peer: impl Fn(&[T; 4]) -> Option<T>,
) -> Result<(), String> {
    let prec = prec_name::<T>();
    let t = Table::load(&ctx.vectors, &format!("{file}_{prec}"))?;
    let all = inputs::<T>(&t, cols)?;
    let all_refs = t.refs("ref")?;
    let sets = t.strs("set")?;
    for &(lab, keep) in groups {
        let (pts, refs): (Vec<[T; 4]>, Vec<Ref>) = all
            .iter()
            .zip(&all_refs)
            .zip(&sets)
            .filter(|(_, s)| keep(s))
            .map(|((p, r), _)| (*p, *r))
            .unzip();
        if pts.is_empty() {
            continue;
        }
        let (err, rej) = ulp_errors(&pts, &refs, &ours);
        let timing = ctx.time::<T>(pts.len(), || {
            for p in &pts {
                black_box(ours(black_box(p)));
            }
        });
        rows.push(
            Row::ours(lab, prec, timing)
                .with_err(err, "ulp")
                .with_note(rejected_note(rej, pts.len())),
        );
        let (err, rej) = ulp_errors(&pts, &refs, &peer);
        let timing = ctx.time::<T>(pts.len(), || {
            for p in &pts {
                black_box(peer(black_box(p)));
            }
        });
        rows.push(
            Row::new(lab, prec, "ellip", false, timing)
                .with_err(err, "ulp")
                .with_note(rejected_note(rej, pts.len())),
        );
    }
    Ok(())
}

/// The held-out kernels (`host-tests/vectors/heldout_*.csv`, written by
/// `cargo run -p host-tests --release --bin gen_vectors -- heldout`; no precision test uses
/// these points): (file, uniform row label, hard row label, input columns).
pub const HELDOUT: [(&str, &str, &str, &[&str]); 8] = [
    (
        "heldout_elliprf",
        "R_F held-out uniform",
        "R_F held-out hard",
        &["x", "y", "z"],
    ),
    (
        "heldout_elliprd",
        "R_D held-out uniform",
        "R_D held-out hard",
        &["x", "y", "z"],
    ),
    (
        "heldout_elliprj",
        "R_J held-out uniform",
        "R_J held-out hard",
        &["x", "y", "z", "p"],
    ),
    (
        "heldout_elliprc",
        "R_C held-out uniform",
        "R_C held-out hard",
        &["x", "y"],
    ),
    (
        "heldout_ellippi",
        "Π(n|m) held-out uniform",
        "Π(n|m) held-out hard",
        &["n", "m"],
    ),
    (
        "heldout_ellipf",
        "F(φ|m) held-out uniform",
        "F(φ|m) held-out hard",
        &["phi", "m"],
    ),
    (
        "heldout_ellipeinc",
        "E(φ|m) held-out uniform",
        "E(φ|m) held-out hard",
        &["phi", "m"],
    ),
    (
        "heldout_ellippiinc",
        "Π(n;φ|m) held-out uniform",
        "Π(n;φ|m) held-out hard",
        &["n", "phi", "m"],
    ),
];

fn heldout_t<T: Peer>(ctx: &Ctx, rows: &mut Vec<Row>) -> Result<(), String> {
    for &(file, lu, lh, cols) in &HELDOUT {
        let groups: [Group; 2] = [(lu, |s| s == "uniform"), (lh, |s| s == "hard")];
        let kernel = file.trim_start_matches("heldout_");
        let (o, p) = calls::<T>(kernel).ok_or_else(|| format!("no calls for {kernel}"))?;
        scalar_sets::<T>(ctx, rows, file, &groups, cols, o, p)?;
    }
    Ok(())
}

/// The elliptic kernels on the held-out sets beside `ellip` (the speed goals of the Carlson
/// kernels, Π(n|m), F, E(φ), Π(φ) are stated on these), f32 then f64.
pub fn heldout(ctx: &Ctx, rows: &mut Vec<Row>) -> Result<(), String> {
    heldout_t::<f32>(ctx, rows)?;
    heldout_t::<f64>(ctx, rows)
}

/// Our kernel and the peer's on a point, by the kernel's vector file ("ellipk" … "elliprc").
fn calls<T: Peer>(file: &str) -> Option<(Call<T>, Call<T>)> {
    Some(match file {
        "ellipk" => (|p| ellip_k(p[0]).ok(), |p| T::p_k(p[0])),
        "ellipe" => (|p| ellip_e(p[0]).ok(), |p| T::p_e(p[0])),
        "ellippi" => (|p| ellip_pi(p[0], p[1]).ok(), |p| T::p_pi(p[0], p[1])),
        "ellipf" => (|p| ellip_f(p[0], p[1]).ok(), |p| T::p_f(p[0], p[1])),
        "ellipeinc" => (|p| ellip_einc(p[0], p[1]).ok(), |p| T::p_einc(p[0], p[1])),
        "ellippiinc" => (
            |p| ellip_piinc(p[0], p[1], p[2]).ok(),
            |p| T::p_piinc(p[0], p[1], p[2]),
        ),
        "elliprf" => (
            |p| carlson_rf(p[0], p[1], p[2]).ok(),
            |p| T::p_rf(p[0], p[1], p[2]),
        ),
        "elliprd" => (
            |p| carlson_rd(p[0], p[1], p[2]).ok(),
            |p| T::p_rd(p[0], p[1], p[2]),
        ),
        "elliprj" => (
            |p| carlson_rj(p[0], p[1], p[2], p[3]).ok(),
            |p| T::p_rj(p[0], p[1], p[2], p[3]),
        ),
        "elliprc" => (|p| carlson_rc(p[0], p[1]).ok(), |p| T::p_rc(p[0], p[1])),
        _ => return None,
    })
}

/// The elliptic-integral and Carlson kernels of [`elliptic`]: (name, vector file, row label,
/// principal-value row label, input columns).
const SCALARS: [(&str, &str, &str, &str, &[&str]); 10] = [
    ("K", "ellipk", "K(m)", "K(m)", &["m"]),
    ("E", "ellipe", "E(m)", "E(m)", &["m"]),
    ("Pi", "ellippi", "Π(n|m)", "Π(n|m) p.v.", &["n", "m"]),
    ("F", "ellipf", "F(φ|m)", "F(φ|m)", &["phi", "m"]),
    ("Einc", "ellipeinc", "E(φ|m)", "E(φ|m)", &["phi", "m"]),
    (
        "Piinc",
        "ellippiinc",
        "Π(n;φ|m)",
        "Π(n;φ|m) p.v.",
        &["n", "phi", "m"],
    ),
    ("RF", "elliprf", "R_F", "R_F", &["x", "y", "z"]),
    ("RD", "elliprd", "R_D", "R_D", &["x", "y", "z"]),
    ("RJ", "elliprj", "R_J", "R_J p.v.", &["x", "y", "z", "p"]),
    ("RC", "elliprc", "R_C", "R_C p.v.", &["x", "y"]),
];

fn all_scalar<T: Peer>(ctx: &Ctx, rows: &mut Vec<Row>, which: &str) -> Result<(), String> {
    let unknown = || format!("unknown scalar kernel {which}");
    let &(_, file, label, pv_label, cols) =
        SCALARS.iter().find(|k| k.0 == which).ok_or_else(unknown)?;
    let (ours, peer) = calls::<T>(file).ok_or_else(unknown)?;
    scalar::<T>(ctx, rows, file, label, pv_label, cols, ours, peer)
}

/// The elliptic-integral and Carlson rows, f32 then f64 for each kernel.
pub fn elliptic(ctx: &Ctx, rows: &mut Vec<Row>) -> Result<(), String> {
    for k in ["K", "E", "Pi", "F", "Einc", "Piinc", "RF", "RD", "RJ", "RC"] {
        all_scalar::<f32>(ctx, rows, k)?;
        all_scalar::<f64>(ctx, rows, k)?;
    }
    Ok(())
}

/// Jacobi sn, cn, dn (one call): absolute error in eps, max over the three values.
fn jacobi_t<T: Real>(ctx: &Ctx, rows: &mut Vec<Row>) -> Result<(), String> {
    let prec = prec_name::<T>();
    let t = Table::load(&ctx.vectors, &format!("sncndn_{prec}"))?;
    let pts = inputs::<T>(&t, &["u", "m"])?;
    let (rs, rc, rd) = (t.refs("sn")?, t.refs("cn")?, t.refs("dn")?);
    let eps = T::EPS.to_f64();
    let mut errs = Vec::new();
    let mut rej = 0;
    for (i, p) in pts.iter().enumerate() {
        match jacobi_sncndn(p[0], p[1]) {
            Ok(v) => {
                let e = [(v.sn, rs.get(i)), (v.cn, rc.get(i)), (v.dn, rd.get(i))]
                    .iter()
                    .map(|(x, r)| match r {
                        Some(r) => super::vectors::diff(Real::to_f64(*x), **r).abs() / eps,
                        None => f64::INFINITY,
                    })
                    .fold(0.0, f64::max);
                errs.push(e);
            }
            Err(_) => rej += 1,
        }
    }
    let timing = ctx.time::<T>(pts.len(), || {
        for p in &pts {
            let _ = black_box(jacobi_sncndn(black_box(p[0]), black_box(p[1])));
        }
    });
    rows.push(
        Row::ours("sn,cn,dn", prec, timing)
            .with_err(Stats::of(&errs), "eps abs")
            .with_note(rejected_note(rej, pts.len())),
    );
    Ok(())
}

/// GSL's gsl_sf_elljac_e through the C shim `cli/gsl/shim.c` (cargo feature `gsl`, off by
/// default: GSL is GPL).
#[cfg(feature = "gsl")]
#[allow(unsafe_code)]
mod gsl {
    /// What the shim returns by value.
    #[repr(C)]
    pub struct SnCnDn {
        pub sn: f64,
        pub cn: f64,
        pub dn: f64,
        pub status: i32,
    }
    unsafe extern "C" {
        /// gsl_set_error_handler_off (errors come back as a status).
        pub safe fn elastica_gsl_init();
        /// gsl_sf_elljac_e(u, m, &sn, &cn, &dn) with its status.
        pub safe fn elastica_gsl_elljac(u: f64, m: f64) -> SnCnDn;
    }
}

/// The GSL peer row of sn,cn,dn (f64 only: GSL has no single precision), on the same points
/// and with the same error measure as ours; without the feature, our f64 row's note says that
/// the peer is not built.
#[allow(clippy::ptr_arg)] // pushes a row with the feature, edits one without it
fn jacobi_gsl(ctx: &Ctx, rows: &mut Vec<Row>) -> Result<(), String> {
    #[cfg(feature = "gsl")]
    {
        let t = Table::load(&ctx.vectors, "sncndn_f64")?;
        let pts = inputs::<f64>(&t, &["u", "m"])?;
        let (rs, rc, rd) = (t.refs("sn")?, t.refs("cn")?, t.refs("dn")?);
        gsl::elastica_gsl_init();
        let mut errs = Vec::new();
        let mut rej = 0;
        for (i, p) in pts.iter().enumerate() {
            let v = gsl::elastica_gsl_elljac(p[0], p[1]);
            if v.status != 0 {
                rej += 1;
                continue;
            }
            let e = [(v.sn, rs.get(i)), (v.cn, rc.get(i)), (v.dn, rd.get(i))]
                .iter()
                .map(|(x, r)| match r {
                    Some(r) => super::vectors::diff(*x, **r).abs() / f64::EPSILON,
                    None => f64::INFINITY,
                })
                .fold(0.0, f64::max);
            errs.push(e);
        }
        let timing = ctx.time::<f64>(pts.len(), || {
            for p in &pts {
                let v = gsl::elastica_gsl_elljac(black_box(p[0]), black_box(p[1]));
                black_box((v.sn, v.cn, v.dn, v.status));
            }
        });
        rows.push(
            Row::new("sn,cn,dn", "f64", "GSL gsl_sf_elljac_e", false, timing)
                .with_err(Stats::of(&errs), "eps abs")
                .with_note(rejected_note(rej, pts.len())),
        );
    }
    #[cfg(not(feature = "gsl"))]
    {
        // No row of its own (every row is a timing); our f64 row says why there is no peer.
        let _ = ctx;
        if let Some(r) = rows
            .iter_mut()
            .rev()
            .find(|r| r.kernel == "sn,cn,dn" && r.prec == "f64" && r.ours)
        {
            let msg = "GSL peer not built (GPL, off by default: apt-get install -y libgsl-dev, \
                       then cargo run --release --features gsl -- report)";
            r.note = if r.note.is_empty() {
                msg.to_string()
            } else {
                format!("{}; {msg}", r.note)
            };
        }
    }
    Ok(())
}

/// Jacobi rows, with GSL as the f64 peer when the `gsl` feature is on (`ellip` has no Jacobi
/// functions).
pub fn jacobi(ctx: &Ctx, rows: &mut Vec<Row>) -> Result<(), String> {
    jacobi_t::<f32>(ctx, rows)?;
    jacobi_t::<f64>(ctx, rows)?;
    jacobi_gsl(ctx, rows)
}

/// The sin_cos baseline (time only) on the baseline's 1024 arguments in [−4, 4]: `Real::sin_cos`,
/// libm's `sincos` for f64 and the pure-f32 `elastica_real::trig_f32::sincosf` for f32.
fn sincos_t<T: Real>(ctx: &Ctx, rows: &mut Vec<Row>) {
    let pts = super::sincos_args::<T>();
    let timing = ctx.time::<T>(pts.len(), || {
        for p in &pts {
            black_box(black_box(*p).sin_cos());
        }
    });
    let imp = if T::MANTISSA_DIGITS == 24 {
        "trig_f32 (baseline)"
    } else {
        "libm (baseline)"
    };
    rows.push(Row::new("sin_cos", prec_name::<T>(), imp, false, timing));
}

/// sin_cos baseline rows.
pub fn sincos(ctx: &Ctx, rows: &mut Vec<Row>) {
    sincos_t::<f32>(ctx, rows);
    sincos_t::<f64>(ctx, rows);
}

/// Per-root relative errors (ulps) of a solver against the reference roots; polynomials whose
/// real-root count differs from the reference are counted, not measured.
fn root_errors<T: Real, const D: usize>(
    coeffs: &[[T; 5]],
    nref: &[f64],
    refs: &[Vec<Ref>],
    solve: &impl Fn(&[T; 5], &mut [T; 4]) -> usize,
) -> (Stats, usize) {
    let mut errs = Vec::new();
    let mut wrong = 0;
    for ((c, n), r) in coeffs.iter().zip(nref).zip(refs) {
        let mut out = [T::ZERO; 4];
        let k = solve(c, &mut out);
        if k as f64 != *n {
            wrong += 1;
            continue;
        }
        for (x, rr) in out.iter().take(k).zip(r.iter()) {
            errs.push(ulp_err(*x, *rr));
        }
    }
    (Stats::of(&errs), wrong)
}

fn poly_t<T: Peer, const D: usize>(ctx: &Ctx, rows: &mut Vec<Row>) -> Result<(), String> {
    let prec = prec_name::<T>();
    let (file, label, cols): (&str, &'static str, &[&str]) = if D == 3 {
        ("cubic", "cubic roots", &["c3", "c2", "c1", "c0"])
    } else {
        ("quartic", "quartic roots", &["c4", "c3", "c2", "c1", "c0"])
    };
    let t = Table::load(&ctx.vectors, &format!("{file}_{prec}"))?;
    let mut coeffs = vec![[T::ZERO; 5]; t.len()];
    for (j, c) in cols.iter().enumerate() {
        for (o, x) in coeffs.iter_mut().zip(t.f64s(c)?) {
            if let Some(s) = o.get_mut(j) {
                *s = T::c(x);
            }
        }
    }
    let nref = t.f64s("nroots")?;
    let mut refs: Vec<Vec<Ref>> = vec![Vec::new(); t.len()];
    for i in 1..=D {
        for (r, v) in refs.iter_mut().zip(t.refs(&format!("r{i}"))?) {
            if v.hi.is_finite() {
                r.push(v);
            }
        }
    }
    let ours = |c: &[T; 5], out: &mut [T; 4]| -> usize {
        let r = if D == 3 {
            cubic_roots(c[0], c[1], c[2], c[3]).map(|r| copy_sorted(r.as_slice(), out))
        } else {
            quartic_roots(c[0], c[1], c[2], c[3], c[4]).map(|r| copy_sorted(r.as_slice(), out))
        };
        r.unwrap_or(usize::MAX)
    };
    let peer = |c: &[T; 5], out: &mut [T; 4]| -> usize {
        if D == 3 {
            T::p_cubic([c[0], c[1], c[2], c[3]], out)
        } else {
            T::p_quartic(*c, out)
        }
    };
    let ours_row = |time| Row::ours(label, prec, time);
    rows.push(solver_row::<T, D>(
        ctx, &coeffs, &nref, &refs, ours, ours_row,
    ));
    let peer_row = |time| Row::new(label, prec, "roots", false, time);
    rows.push(solver_row::<T, D>(
        ctx, &coeffs, &nref, &refs, peer, peer_row,
    ));
    Ok(())
}

/// The row (`row` of the timing) of `solve` on `coeffs`: its timing, errors and wrong root counts.
fn solver_row<T: Real, const D: usize>(
    ctx: &Ctx,
    coeffs: &[[T; 5]],
    nref: &[f64],
    refs: &[Vec<Ref>],
    solve: impl Fn(&[T; 5], &mut [T; 4]) -> usize,
    row: impl FnOnce(Timing) -> Row,
) -> Row {
    let n = coeffs.len();
    let (e, w) = root_errors::<T, D>(coeffs, nref, refs, &solve);
    let time = ctx.time::<T>(n, || {
        for c in coeffs {
            let mut out = [T::ZERO; 4];
            black_box(solve(black_box(c), &mut out));
            black_box(out);
        }
    });
    let note = if w == 0 {
        String::new()
    } else {
        format!("{w}/{n} wrong root count")
    };
    row(time).with_err(e, "ulp rel/root").with_note(note)
}

/// Cubic and quartic rows with the `roots` peer.
pub fn polys(ctx: &Ctx, rows: &mut Vec<Row>) -> Result<(), String> {
    poly_t::<f32, 3>(ctx, rows)?;
    poly_t::<f64, 3>(ctx, rows)?;
    poly_t::<f32, 4>(ctx, rows)?;
    poly_t::<f64, 4>(ctx, rows)
}
