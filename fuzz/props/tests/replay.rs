//! Replays the checked-in fuzz corpus and saved regressions through the fuzz targets' decoding and
//! properties, on stable Rust without libFuzzer. Add a crash: copy its artifact file into
//! `fuzz/regressions/<target>/`.

use elastica_fuzz_props::{decode, elliptic, polyroots, rod};
use std::path::Path;

fn files(target: &str) -> Vec<std::path::PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut out = Vec::new();
    for dir in ["corpus", "regressions"] {
        if let Ok(rd) = std::fs::read_dir(root.join(dir).join(target)) {
            out.extend(
                rd.filter_map(|e| e.ok())
                    .map(|e| e.path())
                    .filter(|p| p.is_file()),
            );
        }
    }
    out.sort();
    out
}

fn replay<T>(target: &str, check: impl Fn(&T) -> Result<(), String>)
where
    T: for<'a> arbitrary::Arbitrary<'a>,
{
    let paths = files(target);
    assert!(!paths.is_empty(), "no corpus for {target}");
    let mut failures = Vec::new();
    for p in &paths {
        let bytes = std::fs::read(p).unwrap_or_default();
        if let Some(case) = decode::<T>(&bytes) {
            if let Err(msg) = check(&case) {
                failures.push(format!("{}: {msg}", p.display()));
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} inputs fail:\n{}",
        failures.len(),
        paths.len(),
        failures.join("\n")
    );
}

#[test]
fn replay_elliptic() {
    replay::<elliptic::EllipticCase>("elliptic", elliptic::check);
}

#[test]
fn replay_polyroots() {
    replay::<polyroots::PolyCase>("polyroots", polyroots::check);
}

/// Every saved rod regression (fixed findings: exact homoclinic rods whose tangent and frame
/// blew up at large s, near-straight rods in f32). Open findings live in `fuzz/known/`.
#[test]
fn replay_rod() {
    replay::<rod::RodCase>("rod", rod::check);
}

/// The open findings of `fuzz/known/` (see its README); expected to fail until fixed.
#[test]
#[ignore = "open kernel findings, fuzz/known/README.md"]
fn replay_known() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../known");
    let read = |dir: &str| -> Vec<(std::path::PathBuf, Vec<u8>)> {
        std::fs::read_dir(root.join(dir))
            .into_iter()
            .flatten()
            .flatten()
            .map(|e| (e.path(), std::fs::read(e.path()).unwrap_or_default()))
            .collect()
    };
    let mut failures = 0;
    for (path, bytes) in read("rod") {
        if let Some(case) = decode::<rod::RodCase>(&bytes) {
            if let Err(msg) = rod::check(&case) {
                eprintln!("{}: {msg}", path.display());
                failures += 1;
            }
        }
    }
    for (path, bytes) in read("elliptic") {
        if let Some(case) = decode::<elliptic::EllipticCase>(&bytes) {
            if let Err(msg) = elliptic::check(&case) {
                eprintln!("{}: {msg}", path.display());
                failures += 1;
            }
        }
    }
    assert_eq!(failures, 0, "open findings still fail");
}

#[test]
fn replay_rod_corpus() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../corpus/rod");
    let mut n = 0;
    for e in std::fs::read_dir(root).unwrap().flatten() {
        let bytes = std::fs::read(e.path()).unwrap_or_default();
        if let Some(case) = decode::<rod::RodCase>(&bytes) {
            n += 1;
            if let Err(m) = rod::check(&case) {
                panic!("{}: {m}", e.path().display());
            }
        }
    }
    assert!(n > 0, "no rod corpus");
}

/// Triage helper: replay every file of the directory `$FUZZ_REPLAY_DIR` through the rod
/// properties and print one line per failing input (`FUZZ_REPLAY_DIR=fuzz/artifacts/rod cargo
/// test -p elastica-fuzz-props --test replay -- --ignored replay_rod_dir --nocapture`).
#[test]
#[ignore = "triage helper: needs FUZZ_REPLAY_DIR"]
fn replay_rod_dir() {
    let Ok(dir) = std::env::var("FUZZ_REPLAY_DIR") else {
        return;
    };
    let mut paths: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.is_file())
        .collect();
    paths.sort();
    let (mut n, mut bad) = (0, 0);
    for p in &paths {
        let bytes = std::fs::read(p).unwrap_or_default();
        if let Some(case) = decode::<rod::RodCase>(&bytes) {
            n += 1;
            if let Err(m) = rod::check(&case) {
                bad += 1;
                println!("FAIL {}: {m}", p.display());
            } else if std::env::var_os("FUZZ_REPLAY_ALL").is_some() {
                println!(
                    "PASS {}: [{:?}] {}",
                    p.display(),
                    case.set,
                    rod::describe(&case)
                );
            }
        }
    }
    println!("{bad} of {n} decoded inputs fail ({} files)", paths.len());
}
