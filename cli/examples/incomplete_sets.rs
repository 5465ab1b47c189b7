//! Per-set timing of the incomplete Legendre integrals F(φ|m), E(φ|m), Π(n;φ|m) against the
//! `ellip` crate on the report's vector sets (`host-tests/vectors/ellip{f,einc,piinc}_*.csv`):
//! where the time of the report's mix goes.
//!
//! `cargo run --release -p elastica-cli --example incomplete_sets [-- FUNC [PREC]]`
//! (FUNC: ellipf, ellipeinc, ellippiinc; PREC: f32, f64), or
//! `… -- count FUNC PREC SET REPS [peer]` for instruction counts under callgrind, or
//! `… -- acc [FUNC [PREC]]` for the ulp errors per set against the files' MPFR references. For every set, and for the mix of all
//! non-principal-value sets (the report's main row), ours and the peer are timed in alternation
//! (11 repetitions of ≥ 20 ms each); the table shows the fastest repetition in ns per call and
//! the ratio peer / ours.
use std::collections::BTreeMap;
use std::hint::black_box;
use std::time::Instant;

use elastica_elliptic::{ellip_einc, ellip_f, ellip_piinc};
use elastica_real::Real;

type Kernel<T> = fn(&[T; 3]) -> Option<T>;

/// The rows of a vector file: (set, [n, φ, m], reference as hi + lo).
fn load(file: &str) -> Vec<(String, [f64; 3])> {
    load_refs(file)
        .into_iter()
        .map(|(s, v, _)| (s, v))
        .collect()
}

fn load_refs(file: &str) -> Vec<(String, [f64; 3], (f64, f64))> {
    let path = format!(
        "{}/../host-tests/vectors/{file}.csv",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).unwrap_or_default();
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
    let hi = header.iter().position(|h| *h == "ref_hi");
    let lo = header.iter().position(|h| *h == "ref_lo");
    let cols: Vec<Option<usize>> = ["n", "phi", "m"]
        .iter()
        .map(|c| header.iter().position(|h| h == c))
        .collect();
    lines
        .filter_map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            let mut v = [0.0; 3];
            for (slot, c) in v.iter_mut().zip(&cols) {
                if let Some(c) = *c {
                    *slot = f.get(c)?.parse().ok()?;
                }
            }
            let r = (f.get(hi?)?.parse().ok()?, f.get(lo?)?.parse().ok()?);
            Some((f.first()?.to_string(), v, r))
        })
        .collect()
}

fn pass<T: Real>(pts: &[[T; 3]], k: Kernel<T>) {
    for p in pts {
        black_box(k(black_box(p)));
    }
}

fn best_ns<T: Real>(pts: &[[T; 3]], ours: Kernel<T>, peer: Kernel<T>) -> (f64, f64) {
    let once = |k: Kernel<T>| {
        let t = Instant::now();
        pass(pts, k);
        t.elapsed().as_nanos().max(1) as f64
    };
    once(ours);
    once(peer);
    let reps = (2e7 / once(ours).min(once(peer))).clamp(1.0, 1e6) as usize;
    let (mut a, mut b) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..11 {
        for (k, best) in [(ours, &mut a), (peer, &mut b)] {
            let t = Instant::now();
            for _ in 0..reps {
                pass(pts, k);
            }
            *best = best.min(t.elapsed().as_nanos() as f64 / (reps * pts.len()) as f64);
        }
    }
    (a, b)
}

/// `count` mode: `reps` passes of one kernel over one set (all non-p.v. sets for `MIX`), for
/// instruction counts under callgrind (run once with reps = 0 and subtract).
fn count<T: Real>(file: &str, k: Kernel<T>, set: &str, reps: usize) {
    let pts: Vec<[T; 3]> = load(file)
        .iter()
        .filter(|(s, _)| s == set || (set == "MIX" && !s.starts_with("pv:")))
        .map(|(_, v)| [T::c(v[0]), T::c(v[1]), T::c(v[2])])
        .collect();
    for _ in 0..reps {
        pass(&pts, k);
    }
    println!("{} points", pts.len());
}

/// `acc` mode: ulps of T against the references (|x − hi − lo| with an exact x − hi), per set:
/// max, P99 (the harness's rank), mean.
fn acc<T: Real>(file: &str, k: Kernel<T>) {
    let rows = load_refs(file);
    let mut sets: BTreeMap<String, Vec<f64>> = BTreeMap::new();
    for (s, v, (hi, lo)) in &rows {
        let x = k(&[T::c(v[0]), T::c(v[1]), T::c(v[2])]).map_or(f64::NAN, |x| x.to_f64());
        let ulp = {
            let e = if *hi == 0.0 {
                -1021
            } else {
                hi.abs().log2().floor() as i32 + 1
            };
            let emin = T::MIN_POSITIVE.to_f64().log2() as i32 + 1;
            2f64.powi(e.max(emin) - T::MANTISSA_DIGITS as i32)
        };
        let err = if x == *hi && x.is_infinite() {
            0.0
        } else {
            let (d, de) = x.two_sum(-*hi);
            ((d + (de - lo)).abs() / ulp).max(if x.is_nan() { f64::INFINITY } else { 0.0 })
        };
        sets.entry(s.clone()).or_default().push(err);
    }
    println!("{file}: set, n, max, P99, mean (ulp)");
    for (s, mut e) in sets {
        e.sort_by(|a, b| a.total_cmp(b));
        let n = e.len();
        let rank = ((n as f64 * 0.99).ceil() as usize).clamp(1, n) - 1;
        let mean = e.iter().sum::<f64>() / n as f64;
        println!(
            "  {s:<26} {n:>4} {:>8.3} {:>8.3} {:>6.3}",
            e[n - 1],
            e[rank],
            mean
        );
    }
}

fn run<T: Real>(file: &str, ours: Kernel<T>, peer: Kernel<T>) {
    let rows = load(file);
    let mut sets: BTreeMap<String, Vec<[T; 3]>> = BTreeMap::new();
    let mut mix = Vec::new();
    for (s, v) in &rows {
        let p = [T::c(v[0]), T::c(v[1]), T::c(v[2])];
        sets.entry(s.clone()).or_default().push(p);
        if !s.starts_with("pv:") {
            mix.push(p);
        }
    }
    println!("{file}: set, points, ours ns, ellip ns, ellip/ours");
    for (s, pts) in sets.iter().chain([(&"MIX(non-pv)".to_string(), &mix)]) {
        let (a, b) = best_ns(pts, ours, peer);
        println!(
            "  {s:<26} {:>4} {a:>8.1} {b:>8.1} {:>6.2}",
            pts.len(),
            b / a
        );
    }
}

macro_rules! kernels {
    ($t:ty, $what:expr, $prec:expr, $count:expr) => {{
        let f: (Kernel<$t>, Kernel<$t>) = match $what {
            "ellipf" => (
                |p| ellip_f(p[1], p[2]).ok(),
                |p| ::ellip::ellipf(p[1], p[2]).ok(),
            ),
            "ellipeinc" => (
                |p| ellip_einc(p[1], p[2]).ok(),
                |p| ::ellip::ellipeinc(p[1], p[2]).ok(),
            ),
            _ => (
                |p| ellip_piinc(p[0], p[1], p[2]).ok(),
                |p| ::ellip::ellippiinc(p[1], p[0], p[2]).ok(),
            ),
        };
        let file = format!("{}_{}", $what, $prec);
        match $count {
            Some(("ACC", _, _)) => acc::<$t>(&file, f.0),
            Some((set, reps, peer)) => count::<$t>(&file, if peer { f.1 } else { f.0 }, set, reps),
            None => run::<$t>(&file, f.0, f.1),
        }
    }};
}

fn main() {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    // count FUNC PREC SET REPS [peer]
    let accuracy = args.first().is_some_and(|a| a == "acc");
    let counting = accuracy || args.first().is_some_and(|a| a == "count");
    if counting {
        args.remove(0);
    }
    let set = if accuracy {
        "ACC".to_string()
    } else {
        args.get(2).cloned().unwrap_or_default()
    };
    let reps: usize = args.get(3).and_then(|r| r.parse().ok()).unwrap_or(0);
    let peer = args.get(4).is_some_and(|p| p == "peer");
    let cnt = counting.then_some((set.as_str(), reps, peer));
    let funcs: Vec<&str> = match args.first() {
        Some(f) => vec![f.as_str()],
        None => vec!["ellipf", "ellipeinc", "ellippiinc"],
    };
    let precs: Vec<&str> = match args.get(1) {
        Some(p) => vec![p.as_str()],
        None => vec!["f64", "f32"],
    };
    for f in &funcs {
        for p in &precs {
            if *p == "f32" {
                kernels!(f32, *f, "f32", cnt);
            } else {
                kernels!(f64, *f, "f64", cnt);
            }
        }
    }
}
