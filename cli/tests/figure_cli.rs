//! `elastica figure`: a known NAME writes an SVG file, an unknown NAME exits non-zero and
//! writes nothing.
#![allow(clippy::expect_used)]

mod common;

/// `elastica figure ARGS` (nothing on stdin).
fn figure(args: &[&str]) -> std::process::Output {
    common::run(&[&["figure"], args].concat(), "")
}

#[test]
fn domain_writes_svg() {
    let dir = std::env::temp_dir().join(format!("elastica-figure-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("tmp dir");
    let out = dir.join("domain.svg");
    let _ = std::fs::remove_file(&out);
    let o = figure(&["domain", "--out", out.to_str().expect("utf-8 path")]);
    assert!(
        o.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let svg = std::fs::read_to_string(&out).expect("svg written");
    assert!(svg.contains("<svg"), "no <svg element");
    assert!(svg.contains("a_Min"), "legend text missing");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn unknown_name_fails() {
    let dir = std::env::temp_dir().join(format!("elastica-figure-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("tmp dir");
    let out = dir.join("x.svg");
    let o = figure(&["no-such-figure", "--out", out.to_str().expect("utf-8 path")]);
    assert!(!o.status.success());
    assert!(!out.exists());
    let o = figure(&["domain"]); // missing --out
    assert!(!o.status.success());
    let _ = std::fs::remove_dir_all(&dir);
}
