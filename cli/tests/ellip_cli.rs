//! `elastica ellip` follows the protocol of issue 2: one output line per data row, `nan` for
//! rejected or malformed rows, `inf` for infinite values, exit status 3 for an unsupported
//! FUNC, `--f32` output that is an exact f32, and `--time` printing one number.
//!
//! Only exact special values of the kernels are checked here (R_F(1,1,1) = 1, K(0) = π/2,
//! K(1) = +∞, sn(0|m) = 0); their accuracy is host-tests' job.
#![allow(clippy::expect_used, clippy::indexing_slicing)]

use std::process::Output;

mod common;

/// `elastica ellip ARGS` with `stdin`.
fn run(args: &[&str], stdin: &str) -> Output {
    common::run(&[&["ellip"], args].concat(), stdin)
}

fn lines(out: &Output) -> Vec<String> {
    String::from_utf8(out.stdout.clone())
        .expect("utf-8 stdout")
        .lines()
        .map(str::to_string)
        .collect()
}

/// Distance in ulps between two finite f64 of the same sign.
fn ulps64(a: f64, b: f64) -> u64 {
    (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs()
}

#[test]
fn one_line_per_row_and_nan_on_malformed_rows() {
    let csv = "x,y,z\n1,1,1\n1,abc,1\n1,1\n1,1,1,1\n\n  2 , 2 ,2 \n1,1,1\r\n";
    let out = run(&["elliprf"], csv);
    assert_eq!(out.status.code(), Some(0));
    let l = lines(&out);
    // 6 data rows (the blank line is not a row; CRLF is accepted).
    assert_eq!(l.len(), 6, "{l:?}");
    assert_eq!(l[0], "1.0");
    assert_eq!(l[1], "nan");
    assert_eq!(l[2], "nan");
    assert_eq!(l[3], "nan");
    // R_F(x,x,x) = x^(-1/2): R_F(2,2,2) = 1/√2, within a few ulps.
    let v: f64 = l[4].parse().expect("number");
    assert!(ulps64(v, std::f64::consts::FRAC_1_SQRT_2) <= 4, "{v}");
    assert_eq!(l[5], "1.0");
}

#[test]
fn header_only_gives_no_output() {
    let out = run(&["ellipk"], "m\n");
    assert_eq!(out.status.code(), Some(0));
    assert!(out.stdout.is_empty());
}

#[test]
fn every_func_accepts_its_arity_and_rejects_others() {
    let funcs: [(&str, usize); 13] = [
        ("ellipk", 1),
        ("ellipe", 1),
        ("ellippi", 2),
        ("ellipf", 2),
        ("ellipeinc", 2),
        ("ellippiinc", 3),
        ("elliprf", 3),
        ("elliprd", 3),
        ("elliprj", 4),
        ("elliprc", 2),
        ("sn", 2),
        ("cn", 2),
        ("dn", 2),
    ];
    for (f, arity) in funcs {
        // Rows: the right arity (0.25 is inside every domain), one too few, one too many, NaN.
        let ok = vec!["0.25"; arity].join(",");
        // (For one column the short row is "0.25,": an empty field, not an empty line.)
        let short = if arity == 1 {
            "0.25,".to_string()
        } else {
            vec!["0.25"; arity - 1].join(",")
        };
        let long = vec!["0.25"; arity + 1].join(",");
        let nan = vec!["nan"; arity].join(",");
        let csv = format!("header\n{ok}\n{short}\n{long}\n{nan}\n");
        for extra in [&[][..], &["--f32"][..]] {
            let mut args = vec![f];
            args.extend_from_slice(extra);
            let out = run(&args, &csv);
            assert_eq!(out.status.code(), Some(0), "{f} {extra:?}");
            let l = lines(&out);
            assert_eq!(l.len(), 4, "{f} {extra:?}: {l:?}");
            assert!(
                l[0].parse::<f64>().is_ok_and(f64::is_finite),
                "{f}: {}",
                l[0]
            );
            assert_eq!(l[1], "nan", "{f}");
            assert_eq!(l[2], "nan", "{f}");
            assert_eq!(l[3], "nan", "{f}: NaN input must be rejected");
        }
    }
}

#[test]
fn unsupported_func_exits_3_silently() {
    for f in ["ellipj", "ELLIPK", "sin", ""] {
        let out = run(&[f], "m\n0.5\n");
        assert_eq!(out.status.code(), Some(3), "{f:?}");
        assert!(out.stdout.is_empty(), "{f:?}");
        assert!(out.stderr.is_empty(), "{f:?}");
    }
    let out = run(&["nosuch", "--f32"], "m\n0.5\n");
    assert_eq!(out.status.code(), Some(3));
    assert!(out.stdout.is_empty());
}

#[test]
fn usage_errors_exit_2() {
    assert_eq!(run(&[], "").status.code(), Some(2));
    assert_eq!(run(&["ellipk", "--bogus"], "m\n0\n").status.code(), Some(2));
}

#[test]
fn special_values_and_infinities() {
    // K(0) = π/2, K(1) = +∞ (a value, not an error), K(2): m > 1 is outside the domain.
    let out = run(&["ellipk"], "m\n0\n1\n2\ninf\n");
    let l = lines(&out);
    assert_eq!(l.len(), 4);
    let k0: f64 = l[0].parse().expect("number");
    assert!(ulps64(k0, std::f64::consts::FRAC_PI_2) <= 2, "K(0) = {k0}");
    assert_eq!(l[1], "inf");
    assert_eq!(l[2], "nan");
    assert_eq!(l[3], "nan");
    // sn(0|m) = 0, cn(0|m) = dn(0|m) = 1.
    for (f, want) in [("sn", 0.0), ("cn", 1.0), ("dn", 1.0)] {
        let l = lines(&run(&[f], "u,m\n0,0.5\n"));
        assert_eq!(l.len(), 1);
        assert_eq!(l[0].parse::<f64>().ok(), Some(want), "{f}(0|0.5)");
    }
}

#[test]
fn f32_output_is_an_exact_f32() {
    // Values that are not f32-representable in f64: the f32 run must print strings that parse
    // to an f32 and whose f64 reading is that same f32 exactly (shortest f32 round-trip form).
    let csv = "phi,m\n0.1,0.3\n1.3,0.7\n2.5,-3\n0.7,0.999\n";
    let out = run(&["ellipf", "--f32"], csv);
    assert_eq!(out.status.code(), Some(0));
    let l32 = lines(&out);
    assert_eq!(l32.len(), 4);
    for s in &l32 {
        let v32: f32 = s.parse().expect("f32");
        assert!(v32.is_finite(), "{s}");
        assert_eq!(format!("{v32:?}"), *s, "not the round-trip form of an f32");
    }
    // The same rows in f64 print f64 round-trip strings.
    let l64 = lines(&run(&["ellipf"], csv));
    assert_eq!(l64.len(), 4);
    for s in &l64 {
        let v64: f64 = s.parse().expect("f64");
        assert_eq!(format!("{v64:?}"), *s);
    }
    // R_F(1,1,1) = 1 exactly in f32 too; 0.1 is read as f64 0.1 and rounded to f32.
    let l = lines(&run(&["elliprf", "--f32"], "x,y,z\n1,1,1\n0.1,0.1,0.1\n"));
    assert_eq!(l[0], "1.0");
    let v: f32 = l[1].parse().expect("f32");
    let want = 1.0f32 / (0.1f32).sqrt();
    assert!(
        (v.to_bits() as i32 - want.to_bits() as i32).unsigned_abs() <= 4,
        "{v}"
    );
}

#[test]
fn time_prints_one_positive_number() {
    for (args, csv) in [
        (
            &["--time", "elliprf"][..],
            "x,y,z\n1,2,3\n0.5,0.25,4\nbad\n",
        ),
        (&["elliprf", "--time", "--f32"][..], "x,y,z\n1,2,3\n"),
    ] {
        let out = run(args, csv);
        assert_eq!(out.status.code(), Some(0), "{args:?}");
        let l = lines(&out);
        assert_eq!(l.len(), 1, "{l:?}");
        let ns: f64 = l[0].parse().expect("ns per call");
        assert!(ns.is_finite() && ns > 0.0, "{ns}");
    }
    // No well-formed rows: an error, not a number.
    let out = run(&["--time", "elliprf"], "x,y,z\nbad\n");
    assert_ne!(out.status.code(), Some(0));
    assert!(out.stdout.is_empty());
}
