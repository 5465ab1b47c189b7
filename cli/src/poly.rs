//! `elastica poly cubic|quartic [--f32] < coefficients.csv`: the real roots of one polynomial per
//! CSV row, for comparison with other solvers.
//!
//! Protocol (issue 3):
//! - stdin: one header line (ignored), then one row per polynomial: the coefficients as
//!   comma-separated decimals (`%.17g`), highest degree first (4 for `cubic`, 5 for `quartic`).
//!   Blank lines are not rows and produce no output.
//! - stdout: exactly one line per row: the real roots in ascending order, multiple roots
//!   repeated, comma-separated in round-trip form (`{:?}`); an empty line when there is no real
//!   root; `nan` for a rejected row (a field that is not a number, the wrong number of fields, a
//!   non-finite coefficient, or all coefficients zero).
//! - stderr: one line per malformed row (a field that is not a number, the wrong number of
//!   fields), for a person at the terminal; stdout and the exit status do not change.
//! - `--f32`: every coefficient is read as the `f64` it denotes and rounded to `f32`, the kernel
//!   computes in `f32` only, and the roots are printed as exact `f32` values.
//! - An unsupported variant exits with status 3 and prints nothing; a usage error (missing
//!   variant, unknown flag) exits with status 2 and a message on stderr (clap).
use std::io::{Read, Write};
use std::process::ExitCode;

use elastica_polyroots::{cubic_roots, quartic_roots};
use elastica_real::Real;

/// Polynomial degree of a variant name.
fn degree(name: &str) -> Option<usize> {
    match name {
        "cubic" => Some(3),
        "quartic" => Some(4),
        _ => None,
    }
}

/// Parse exactly `n` coefficients (read as `f64`, rounded to `T`) into a fixed array; the
/// reason when a field is not a number or the field count is wrong.
fn parse_row<T: Real>(line: &str, n: usize) -> Result<[T; 5], String> {
    crate::args::csv_row(line, n, |count| {
        format!("{count} coefficients, the polynomial has {n}")
    })
}

/// The output line for one row: roots joined by commas, or `nan` when rejected (with the
/// reason for a malformed row).
fn solve_line<T: Real>(line: &str, deg: usize) -> (String, Option<String>) {
    let c = match parse_row::<T>(line, deg + 1) {
        Ok(c) => c,
        Err(why) => return ("nan".to_string(), Some(why)),
    };
    let [c0, c1, c2, c3, c4] = c;
    let roots: Option<Vec<T>> = match deg {
        3 => cubic_roots(c0, c1, c2, c3)
            .ok()
            .map(|r| r.as_slice().to_vec()),
        _ => quartic_roots(c0, c1, c2, c3, c4)
            .ok()
            .map(|r| r.as_slice().to_vec()),
    };
    let out = match roots {
        Some(r) => r
            .iter()
            .map(|x| format!("{x:?}"))
            .collect::<Vec<_>>()
            .join(","),
        None => "nan".to_string(),
    };
    (out, None)
}

fn print_all<T: Real>(deg: usize, input: &str) -> std::io::Result<()> {
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    let rows = input
        .lines()
        .enumerate()
        .skip(1)
        .filter(|(_, l)| !l.trim().is_empty());
    for (i, line) in rows {
        let (v, why) = solve_line::<T>(line, deg);
        if let Some(why) = why {
            eprintln!(
                "elastica poly: line {}: malformed row {:?} ({why}): nan",
                i + 1,
                line.trim_end()
            );
        }
        writeln!(out, "{v}")?;
    }
    out.flush()
}

/// `elastica poly cubic|quartic [--f32] < coefficients.csv`
#[derive(clap::Args, Debug)]
#[command(
    after_help = "stdin: a header line, then one row of coefficients per line, highest degree \
                  first (4 for cubic, 5 for quartic); stdout: the real roots of each row, \
                  ascending, comma-separated (an empty line: none; nan: a rejected row). An \
                  unsupported variant exits with status 3 and prints nothing."
)]
pub struct Args {
    /// `cubic` or `quartic`
    #[arg(value_name = "VARIANT")]
    variant: String,
    /// Round every coefficient to f32 and compute in f32 only
    #[arg(long = "f32")]
    f32: bool,
}

/// Run the subcommand.
pub fn run(a: &Args) -> ExitCode {
    let Some(deg) = degree(&a.variant) else {
        // Protocol: an unsupported variant prints nothing and exits with status 3.
        return ExitCode::from(3);
    };
    let mut input = String::new();
    if let Err(e) = std::io::stdin().read_to_string(&mut input) {
        eprintln!("elastica poly: reading stdin: {e}");
        return ExitCode::from(1);
    }
    let r = if a.f32 {
        print_all::<f32>(deg, &input)
    } else {
        print_all::<f64>(deg, &input)
    };
    match r {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("elastica poly: writing stdout: {e}");
            ExitCode::from(1)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows() {
        for (row, degree, roots) in [
            ("1,-6,11,-6", 3, "1.0,2.0,3.0"),
            ("1, -6, 9, -4", 3, "1.0,1.0,4.0"),
            ("1,0,1,0", 3, "0.0"),
            ("1,0,0,0,1", 4, ""),
            ("1,-10,35,-50,24", 4, "1.0,2.0,3.0,4.0"),
        ] {
            assert_eq!(solve_line::<f64>(row, degree).0, roots, "{row}");
        }
        assert_eq!(solve_line::<f32>("1,-6,11,-6", 3).0, "1.0,2.0,3.0");
    }

    #[test]
    fn rejected_rows() {
        for (row, degree) in [
            ("0,0,0,0", 3),
            ("1,2,3", 3),
            ("1,2,3,4,5", 3),
            ("1,x,3,4", 3),
            ("1,inf,3,4", 3),
            ("nan,1,3,4,5", 4),
        ] {
            assert_eq!(solve_line::<f64>(row, degree).0, "nan", "{row}");
        }
        // malformed rows carry a reason, rejected coefficients do not
        assert!(solve_line::<f64>("1,x,3,4", 3).1.is_some());
        assert!(solve_line::<f64>("1,2,3", 3).1.is_some());
        assert!(solve_line::<f64>("0,0,0,0", 3).1.is_none());
    }

    #[test]
    fn f32_rounds_inputs() {
        // 0.1 rounded to f32 first: the root is −(f32)0.1 exactly.
        assert_eq!(
            solve_line::<f32>("0,0,1,0.1", 3).0,
            format!("{:?}", -0.1f32)
        );
    }
}
