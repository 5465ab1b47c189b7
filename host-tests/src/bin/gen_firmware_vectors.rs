//! Generator of the firmware test vectors `host-tests/firmware/vectors/data.rs` (const arrays run
//! on the emulated Cortex-M4F by `host-tests/firmware/src/vectors.rs`).
//!
//! ```text
//! cargo run -p host-tests --release --bin gen_firmware_vectors
//! ```
//!
//! It takes an evenly strided subset (every point set kept) of the committed MPFR reference
//! vectors `host-tests/vectors/*.csv` (written by `gen_vectors` from the independent references
//! of `host_tests::mp_*`), runs the same kernel call on the host through the code the chip runs
//! (`host-tests/firmware/src/common.rs`, included by path), and stores per vector: inputs, the
//! reference `hi + lo`, the error unit of each output, the host's result bits, and the budget.
//!
//! Budgets are issue 2/3/4/5's: K, E ≤ 2 ulp; F, E(φ) ≤ 4; Π ≤ 4, Π(φ) ≤ 8, principal values
//! (n > 1, R_J p < 0) ≤ 32; R_F, R_C ≤ 2; R_D ≤ 3; R_J ≤ 4; sn cn dn ≤ 4 eps absolute; a real
//! root ≤ 4 ulp + its conditioning bound (unit scaled by (4 + cond)/4 so the budget reads 4);
//! rod positions ≤ 32 eps·max(1, |s|, √u3), tangents ≤ 32 eps·max(1, |s|), frame rows
//! ≤ 64 eps·max(1, |s|) (unit doubled so the budget reads 32). A vector with a non-finite
//! input expects the kernel's typed error.
//!
//! The generator fails (exit status 1, nothing written) where the host fails: a vector over its
//! issue budget that is not in the documented [`SHORTFALL`] list (or over the figure listed
//! there), a kernel error, NaN or wrong root count on a finite input, a result on a non-finite
//! one, and a `SHORTFALL` entry that no vector needs any more. Listed vectors assert the listed
//! figure and are marked `shortfall`.
//!
//! The vectors store the host's result bits, which the chip must reproduce
//! (`bash scripts/firmware.sh vectors` fails on any difference): regenerate them with every
//! kernel change, in the same commit.
#![allow(
    clippy::indexing_slicing,
    clippy::unwrap_used,
    clippy::expect_used,
    missing_docs,
    dead_code
)]

#[path = "../../firmware/src/common.rs"]
mod common;

use common::{bits, error, eval, Kind, Vector};
use elastica_real::Real;
use host_tests::PREC;
use rug::Float;
use std::collections::HashMap;
use std::fmt::Write as _;
use std::path::PathBuf;

const CMD: &str = "cargo run -p host-tests --release --bin gen_firmware_vectors";
/// Vectors per kernel and precision (at most).
const PER_KIND: usize = 32;

/// Where the host itself misses the issue budget on a firmware vector: (kernel, precision, set
/// of the MPFR vectors, the figure the vector asserts instead). Each entry is a shortfall the
/// host tests report too (README "Where a budget is missed"); the generator fails on any other
/// vector over budget, and on an entry here that no vector needs.
const SHORTFALL: &[(Kind, &str, &str, f64)] = &[
    // none: the R_J principal value next to a zero, (9.8924150, 2.6173389, 4.8520341,
    // −2.0236728) in f32, was 50.02 ulp with DLMF 19.20.14 alone and is within 32 with the
    // one-step duplication form
];

struct Table {
    cols: HashMap<String, usize>,
    rows: Vec<Vec<String>>,
}

impl Table {
    fn load(name: &str) -> Table {
        let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("vectors")
            .join(format!("{name}.csv"));
        let text = std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
        let mut lines = text.lines().filter(|l| !l.starts_with('#'));
        let header = lines.next().unwrap();
        let cols = header
            .split(',')
            .enumerate()
            .map(|(i, c)| (c.to_string(), i))
            .collect();
        let rows = lines
            .map(|l| l.split(',').map(str::to_string).collect())
            .collect();
        Table { cols, rows }
    }
    fn get(&self, r: usize, c: &str) -> f64 {
        let i = *self.cols.get(c).unwrap_or_else(|| panic!("no column {c}"));
        self.rows[r][i].parse().unwrap()
    }
    fn set(&self, r: usize) -> &str {
        &self.rows[r][0]
    }
    /// Every set kept, evenly strided, at most `max` rows in all.
    fn pick(&self, max: usize) -> Vec<usize> {
        let mut sets: Vec<(String, Vec<usize>)> = Vec::new();
        for r in 0..self.rows.len() {
            match sets.last_mut() {
                Some((s, v)) if s == self.set(r) => v.push(r),
                _ => sets.push((self.set(r).to_string(), vec![r])),
            }
        }
        if sets.len() > max / 2 {
            // many small sets (one per point): stride over all rows instead
            let n = self.rows.len();
            let keep = max.min(n);
            return (0..keep).map(|i| i * n / keep).collect();
        }
        let per = max.div_ceil(sets.len()).max(1);
        let mut out = Vec::new();
        for (_, v) in &sets {
            let keep = per.min(v.len());
            for i in 0..keep {
                out.push(v[i * v.len() / keep]);
            }
        }
        out
    }
}

/// The ulp of T at `hi` (host_tests::ulp::ulp_of at the f64 value `hi`), as f64 (a power of two).
fn ulp_of<T: Real>(hi: f64) -> f64 {
    host_tests::ulp::ulp_of::<T>(&Float::with_val(PREC, hi)).to_f64()
}

/// Conditioning bound (ulps of T at r) of the root r of the exact polynomial c (highest degree
/// first), as in host-tests/tests/polyroots.rs.
fn root_cond<T: Real>(c: &[f64], r: &Float) -> f64 {
    let u = T::EPS.to_f64() / 2.0;
    let deg = c.len() - 1;
    let mut sum = Float::with_val(PREC, 0);
    let mut d = [
        Float::with_val(PREC, 0),
        Float::with_val(PREC, 0),
        Float::with_val(PREC, 0),
    ];
    let ra = Float::with_val(PREC, r.abs_ref());
    for (i, ci) in c.iter().enumerate() {
        let k = (deg - i) as i32; // power
        sum += Float::with_val(PREC, ci.abs()) * Float::with_val(PREC, rug::ops::Pow::pow(&ra, k));
        for (order, dk) in d.iter_mut().enumerate() {
            let o = order as i32 + 1;
            if k >= o {
                let mut f = Float::with_val(PREC, *ci);
                for j in 0..o {
                    f *= k - j;
                }
                *dk += f * Float::with_val(PREC, rug::ops::Pow::pow(r, k - o));
            }
        }
    }
    let s = sum.to_f64();
    let b1 = u * s / d[0].to_f64().abs();
    let b2 = (2.0 * u * s / d[1].to_f64().abs()).sqrt();
    let b3 = (6.0 * u * s / d[2].to_f64().abs()).cbrt();
    let b = b1.min(b2).min(b3);
    b / ulp_of::<T>(r.to_f64())
}

/// One generated record, owned.
struct Rec {
    kind: Kind,
    x: Vec<f64>,
    hi: Vec<f64>,
    lo: Vec<f64>,
    unit: Vec<f64>,
    host: Vec<u64>,
    budget: f64,
    shortfall: bool,
    expect_error: bool,
    set: String,
}

fn kind_file(
    k: Kind,
) -> (
    &'static str,
    &'static [&'static str],
    &'static [&'static str],
) {
    match k {
        Kind::K => ("ellipk", &["m"], &["ref"]),
        Kind::E => ("ellipe", &["m"], &["ref"]),
        Kind::Pi => ("ellippi", &["n", "m"], &["ref"]),
        Kind::F => ("ellipf", &["phi", "m"], &["ref"]),
        Kind::Einc => ("ellipeinc", &["phi", "m"], &["ref"]),
        Kind::Piinc => ("ellippiinc", &["n", "phi", "m"], &["ref"]),
        Kind::Rf => ("elliprf", &["x", "y", "z"], &["ref"]),
        Kind::Rd => ("elliprd", &["x", "y", "z"], &["ref"]),
        Kind::Rj => ("elliprj", &["x", "y", "z", "p"], &["ref"]),
        Kind::Rc => ("elliprc", &["x", "y"], &["ref"]),
        Kind::Sncndn => ("sncndn", &["u", "m"], &["sn", "cn", "dn"]),
        Kind::Cubic => ("cubic", &["c3", "c2", "c1", "c0"], &["r1", "r2", "r3"]),
        Kind::Quartic => (
            "quartic",
            &["c4", "c3", "c2", "c1", "c0"],
            &["r1", "r2", "r3", "r4"],
        ),
        Kind::Rod => (
            "rod",
            &["lambda", "tp", "a", "s"],
            &["x", "y", "z", "tx", "ty", "tz"],
        ),
        Kind::Frame => (
            "frame",
            &["lambda", "tp", "a", "k0k3", "s"],
            &[
                "x", "y", "z", "d11", "d12", "d13", "d21", "d22", "d23", "d31", "d32", "d33",
            ],
        ),
    }
}

fn issue_budget(k: Kind, x: &[f64]) -> f64 {
    match k {
        Kind::K | Kind::E | Kind::Rf | Kind::Rc => 2.0,
        Kind::F | Kind::Einc | Kind::Sncndn | Kind::Cubic | Kind::Quartic => 4.0,
        Kind::Rd => 3.0,
        Kind::Pi if x[0] > 1.0 => 32.0,
        Kind::Pi => 4.0,
        Kind::Piinc if x[0] > 1.0 => 32.0,
        Kind::Piinc => 8.0,
        Kind::Rj if x[3] < 0.0 => 32.0,
        Kind::Rj => 4.0,
        Kind::Rod | Kind::Frame => 32.0,
    }
}

/// Generate the vectors of kind `k` in precision T into `out`; problems (see the module docs)
/// go to `bad`, the SHORTFALL entries used to `used`.
fn gen<T: Real>(k: Kind, out: &mut Vec<Rec>, bad: &mut Vec<String>, used: &mut Vec<usize>) {
    let (file, ins, refs) = kind_file(k);
    let p = if T::MANTISSA_DIGITS == 24 {
        "f32"
    } else {
        "f64"
    };
    let t = Table::load(&format!("{file}_{p}"));
    let eps = T::EPS.to_f64();
    for r in t.pick(PER_KIND) {
        let x: Vec<f64> = ins.iter().map(|c| t.get(r, c)).collect();
        let mut hi = Vec::new();
        let mut lo = Vec::new();
        for c in refs {
            let h = t.get(r, &format!("{c}_hi"));
            if h.is_nan() {
                continue; // fewer real roots
            }
            hi.push(h);
            lo.push(t.get(r, &format!("{c}_lo")));
        }
        let unit: Vec<f64> = match k {
            Kind::Sncndn => vec![eps; 3],
            Kind::Cubic | Kind::Quartic => hi
                .iter()
                .zip(&lo)
                .map(|(h, l)| {
                    let rr = Float::with_val(PREC, *h) + *l;
                    let cond = root_cond::<T>(&x, &rr);
                    ulp_of::<T>(*h) * (4.0 + cond) / 4.0
                })
                .collect(),
            Kind::Rod | Kind::Frame => {
                let s = *x.last().unwrap();
                let u3 = t.get(r, "u3");
                let sp = 1f64.max(s.abs());
                let mut u = vec![eps * sp.max(u3.max(0.0).sqrt()); 3];
                // tangent: 32 eps·max(1,|s|); frame rows: 64 eps·max(1,|s|)
                let f = if k == Kind::Frame { 2.0 } else { 1.0 };
                u.resize(hi.len(), f * eps * sp);
                u
            }
            _ => hi.iter().map(|h| ulp_of::<T>(*h)).collect(),
        };
        let mut o = [T::ZERO; 12];
        let n = eval::<T>(k, &x, &mut o);
        let host: Vec<u64> = (0..n.unwrap_or(0)).map(|j| bits(o[j])).collect();
        let expect_error = !x.iter().all(|v| v.is_finite());
        let mut rec = Rec {
            kind: k,
            x,
            hi,
            lo,
            unit,
            host,
            budget: 0.0,
            shortfall: false,
            expect_error,
            set: t.set(r).to_string(),
        };
        rec.budget = issue_budget(k, &rec.x);
        let e = {
            let v = as_vector(&rec);
            error::<T>(&v, n, &o)
        };
        let what = || format!("{} {p} set {} x={:?}", k.name(), rec.set, rec.x);
        if !e.is_finite() {
            bad.push(format!(
                "{}: the host fails (error {e}; {} outputs, y[0] = {:?}, {} references{})",
                what(),
                n.map_or("kernel error, no".to_string(), |n| n.to_string()),
                o[0].to_f64(),
                rec.hi.len(),
                if expect_error {
                    "; a typed error expected"
                } else {
                    ""
                }
            ));
            continue;
        }
        if e > rec.budget {
            let listed = SHORTFALL
                .iter()
                .position(|&(kk, pp, ss, _)| kk == k && pp == p && ss == rec.set);
            match listed {
                Some(i) if e <= SHORTFALL[i].3 => {
                    used.push(i);
                    rec.budget = SHORTFALL[i].3;
                    rec.shortfall = true;
                }
                Some(i) => bad.push(format!(
                    "{}: error {e:.3} > the SHORTFALL figure {}",
                    what(),
                    SHORTFALL[i].3
                )),
                None => bad.push(format!(
                    "{}: error {e:.3} > budget {} (not in the SHORTFALL list)",
                    what(),
                    rec.budget
                )),
            }
        }
        out.push(rec);
    }
}

/// A borrowed view for `error` (leaks nothing: the slices live as long as `rec`).
fn as_vector(rec: &Rec) -> Vector {
    // `Vector` holds 'static slices for the chip's const data; on the host, leak small copies.
    let l = |v: &Vec<f64>| -> &'static [f64] { Box::leak(v.clone().into_boxed_slice()) };
    Vector {
        kind: rec.kind,
        x: l(&rec.x),
        hi: l(&rec.hi),
        lo: l(&rec.lo),
        unit: l(&rec.unit),
        host: Box::leak(rec.host.clone().into_boxed_slice()),
        budget: rec.budget,
        shortfall: rec.shortfall,
        expect_error: rec.expect_error,
    }
}

fn lit(x: f64) -> String {
    if x.is_nan() {
        "f64::NAN".into()
    } else if x == f64::INFINITY {
        "f64::INFINITY".into()
    } else if x == f64::NEG_INFINITY {
        "f64::NEG_INFINITY".into()
    } else {
        format!("{x:?}")
    }
}

fn arr(v: &[f64]) -> String {
    let s: Vec<String> = v.iter().map(|x| lit(*x)).collect();
    format!("&[{}]", s.join(", "))
}

fn emit(name: &str, recs: &[Rec], s: &mut String) {
    writeln!(s, "pub static {name}: &[Vector] = &[").unwrap();
    for r in recs {
        let host: Vec<String> = r.host.iter().map(|b| format!("{b:#x}")).collect();
        writeln!(
            s,
            "    // {}\n    Vector {{ kind: Kind::{:?}, x: {}, hi: {}, lo: {}, unit: {}, host: &[{}], budget: {}, shortfall: {}, expect_error: {} }},",
            r.set.replace('\n', " "),
            r.kind,
            arr(&r.x),
            arr(&r.hi),
            arr(&r.lo),
            arr(&r.unit),
            host.join(", "),
            lit(r.budget),
            r.shortfall,
            r.expect_error
        )
        .unwrap();
    }
    writeln!(s, "];").unwrap();
}

fn main() {
    let out = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("firmware/vectors/data.rs")
        });
    let mut s = String::new();
    writeln!(s, "// @generated by: {CMD}").unwrap();
    writeln!(
        s,
        "// from the committed MPFR reference vectors host-tests/vectors/*.csv; see the generator's docs."
    )
    .unwrap();
    writeln!(s, "#![cfg_attr(rustfmt, rustfmt_skip)]").unwrap();
    writeln!(
        s,
        "#![allow(clippy::approx_constant, clippy::excessive_precision)]"
    )
    .unwrap();
    writeln!(s, "use crate::common::{{Kind, Vector}};").unwrap();
    let mut bad = Vec::new();
    let mut used = Vec::new();
    let mut n32 = Vec::new();
    let mut n64 = Vec::new();
    for k in common::KINDS {
        gen::<f32>(k, &mut n32, &mut bad, &mut used);
        gen::<f64>(k, &mut n64, &mut bad, &mut used);
    }
    for (i, (k, p, set, fig)) in SHORTFALL.iter().enumerate() {
        if !used.contains(&i) {
            bad.push(format!(
                "SHORTFALL entry ({}, {p}, {set}, {fig}) is not needed by any vector: remove it",
                k.name()
            ));
        }
    }
    if !bad.is_empty() {
        for b in &bad {
            eprintln!("FAIL {b}");
        }
        eprintln!(
            "gen_firmware_vectors: {} problems, {} not written",
            bad.len(),
            out.display()
        );
        std::process::exit(1);
    }
    emit("F32", &n32, &mut s);
    emit("F64", &n64, &mut s);
    std::fs::create_dir_all(out.parent().unwrap()).unwrap();
    std::fs::write(&out, &s).unwrap();
    let sf = n32.iter().chain(&n64).filter(|r| r.shortfall).count();
    let ee = n32.iter().chain(&n64).filter(|r| r.expect_error).count();
    eprintln!(
        "wrote {} ({} f32 + {} f64 vectors, {} at a SHORTFALL figure, {} expecting the typed error, {} bytes)",
        out.display(),
        n32.len(),
        n64.len(),
        sf,
        ee,
        s.len()
    );
    for r in n32.iter().chain(&n64).filter(|r| r.shortfall) {
        eprintln!(
            "shortfall: {} set {} x={:?} budget {}",
            r.kind.name(),
            r.set,
            r.x,
            r.budget
        );
    }
}
