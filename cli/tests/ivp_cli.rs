//! `elastica ivp`: JSON for an elastic and a force-free rod, the state at σ = 0 comes back,
//! exit status 2 with a one-line reason for invalid input.
#![allow(clippy::expect_used, clippy::unwrap_used, clippy::indexing_slicing)]

mod common;

/// `elastica ivp ARGS` (nothing on stdin).
fn ivp(args: &[&str]) -> std::process::Output {
    common::run(&[&["ivp"], args].concat(), "")
}

const BASE: [&str; 10] = [
    "--k0",
    "2",
    "--k3",
    "1.5",
    "--tangent",
    "0,0,1",
    "--moment",
    "0,0.3,0.1",
    "--sigma",
    "0,0.5,1",
];

#[test]
fn elastic_rod_json() {
    let mut a: Vec<&str> = BASE.to_vec();
    a.extend([
        "--force",
        "0.5,0,-1",
        "--position",
        "1,2,3",
        "--d1",
        "1,0,0",
    ]);
    let o = ivp(&a);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let j = String::from_utf8(o.stdout).unwrap();
    for key in [
        "\"lambda\":",
        "\"tp\":",
        "\"a\":",
        "\"unit_length\":",
        "\"points\":",
    ] {
        assert!(j.contains(key), "{key} missing: {j}");
    }
    assert!(!j.contains("\"lambda\":null"), "{j}");
    // σ = 0 reproduces the position, d1 and the moment
    assert!(
        j.contains("\"sigma\":0.0, \"x\":1.0, \"y\":2.0, \"z\":3.0"),
        "{j}"
    );
    assert!(j.contains("\"moment\":[0.0, 0.3, 0.1]"), "{j}");
    assert_eq!(j.matches("\"sigma\":").count(), 3);
}

#[test]
fn force_free_nulls() {
    let mut a: Vec<&str> = BASE.to_vec();
    a.extend(["--force", "0,0,0", "--f32"]);
    let o = ivp(&a);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let j = String::from_utf8(o.stdout).unwrap();
    assert!(
        j.starts_with("{\"lambda\":null, \"tp\":null, \"a\":null, \"unit_length\":null"),
        "{j}"
    );
}

#[test]
fn invalid_input_exit_2() {
    for extra in [
        ["--force", "0,0,1", "--d1", "0,0,1"],   // d1 along the tangent
        ["--force", "0,0,nan", "--d1", "1,0,0"], // not finite
        ["--force", "0,0,1", "--k0", "-1"],      // stiffness
        ["--force", "0,0", "--d1", "1,0,0"],     // usage
    ] {
        let mut a: Vec<&str> = BASE.to_vec();
        a.extend(extra);
        let o = ivp(&a);
        assert_eq!(o.status.code(), Some(2), "{extra:?}");
        let e = String::from_utf8_lossy(&o.stderr);
        assert!(
            !e.trim().is_empty() && o.stdout.is_empty(),
            "{extra:?}: {e}"
        );
    }
}
