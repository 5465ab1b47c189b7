//! `elastica classify | envelope | helix | from-z` (issue 6): shape class, core helix, tube,
//! chirality and the inverse maps, as JSON.
//!
//! ```text
//! elastica classify --lambda L --tp T --a A [--f32]
//! elastica envelope --rho-h H --rho-g G --a A [--f32]
//! elastica helix --rho0 R --pz P --sg ±1 [--f32]
//! elastica from-z --z1 Z1 --z2 Z2 --z3 Z3 --sg1 ±1 --sg2 ±1 [--f32]
//! ```
//!
//! `classify` prints `{"class", "closed", "a_min", "a_low", "rho_h", "rho_g", "c_phi", "c_z",
//! "p_h", "p_g", "s_h", "s_g", "s_p"}`; `p_h` is `null` where c_φ = 0, `p_g` (eq. 5.12,
//! `Rod::p_g`) is `null` where undefined (straight rods, helices, homoclinics, rods that meet
//! their core helix), and `s_g` = sign(p_G) (sign(g) of eq. 5.14, verified). `envelope` prints the four rods k = 1..4 of (ρH, ρG, a) as
//! `[{"lambda", "tp", "a", "p_h"}, …]` with `null` for a branch that does not exist. `helix` and
//! `from-z` print `{"lambda", "tp", "a"}`.
use crate::args::{num, opt};
use elastica::Rod;
use elastica_real::Real;
use std::process::ExitCode;

/// Flags `--name value` into (name, value) pairs; `--f32` is a switch.
fn flags(args: &[String], names: &[&str]) -> Result<(Vec<Option<f64>>, bool), String> {
    let mut vals = vec![None; names.len()];
    let mut f32 = false;
    let mut it = args.iter();
    while let Some(flag) = it.next() {
        if flag == "--f32" {
            f32 = true;
            continue;
        }
        let name = flag.trim_start_matches("--");
        let Some(i) = names.iter().position(|n| *n == name) else {
            return Err(format!("unknown flag {flag}"));
        };
        let v = it.next().ok_or_else(|| format!("{flag} needs a value"))?;
        let x: f64 = v
            .parse()
            .map_err(|_| format!("{flag}: not a number: {v:?}"))?;
        vals[i] = Some(x);
    }
    for (n, v) in names.iter().zip(&vals) {
        if v.is_none() {
            return Err(format!("missing --{n}"));
        }
    }
    Ok((vals, f32))
}

fn get(v: &[Option<f64>], i: usize) -> f64 {
    v.get(i).copied().flatten().unwrap_or(f64::NAN)
}

/// The `classify` JSON object of one rod.
pub fn classify_json<T: Real>(rod: &Rod<T>) -> String {
    let k = rod.constants();
    let h = rod.core_helix();
    let c = rod.chirality();
    format!(
        "{{\"class\":\"{}\", \"closed\":{}, \"a_min\":{}, \"a_low\":{}, \"rho_h\":{}, \
         \"rho_g\":{}, \"c_phi\":{}, \"c_z\":{}, \"p_h\":{}, \"p_g\":{}, \"s_h\":{}, \
         \"s_g\":{}, \"s_p\":{}}}",
        rod.class().as_str(),
        rod.is_closed(),
        num(k.a_min),
        num(k.a_low),
        num(h.rho_h),
        num(h.rho_g),
        num(h.c_phi),
        num(h.c_z),
        opt(h.p_h),
        opt(rod.p_g()),
        c.s_h,
        c.s_g,
        c.s_p
    )
}

fn params_json<T: Real>(p: (T, T, T)) -> String {
    format!(
        "{{\"lambda\":{}, \"tp\":{}, \"a\":{}}}",
        num(p.0),
        num(p.1),
        num(p.2)
    )
}

fn envelope_json<T: Real>(h: T, g: T, a: T) -> Result<String, String> {
    // the domain errors are common to all branches; report those, null the absent branches
    elastica::envelope_params(h, g, a).map_err(|e| e.to_string())?;
    let items: Vec<String> = (1..=4u8)
        .map(|k| match Rod::from_envelope(h, g, a, k) {
            Ok(rod) => {
                let (l, t, a) = rod.params();
                format!(
                    "{{\"lambda\":{}, \"tp\":{}, \"a\":{}, \"p_h\":{}}}",
                    num(l),
                    num(t),
                    num(a),
                    opt(rod.core_helix().p_h)
                )
            }
            Err(_) => "null".to_string(),
        })
        .collect();
    Ok(format!("[{}]", items.join(", ")))
}

fn run_t<T: Real>(cmd: &str, v: &[Option<f64>]) -> Result<String, String> {
    let c = |i| T::c(get(v, i));
    match cmd {
        "classify" => Rod::new(c(0), c(1), c(2))
            .map(|r| classify_json(&r))
            .map_err(|e| e.to_string()),
        "envelope" => envelope_json(c(0), c(1), c(2)),
        "helix" => elastica::helix_params(c(0), c(1), c(2))
            .map(params_json)
            .map_err(|e| e.to_string()),
        _ => elastica::z_params(c(0), c(1), c(2), c(3), c(4))
            .map(params_json)
            .map_err(|e| e.to_string()),
    }
}

/// Entry point for `classify`, `envelope`, `helix` and `from-z`.
pub fn run(cmd: &str, args: &[String]) -> ExitCode {
    let names: &[&str] = match cmd {
        "classify" => &["lambda", "tp", "a"],
        "envelope" => &["rho-h", "rho-g", "a"],
        "helix" => &["rho0", "pz", "sg"],
        _ => &["z1", "z2", "z3", "sg1", "sg2"],
    };
    let (v, f32) = match flags(args, names) {
        Ok(x) => x,
        Err(e) => {
            eprintln!("elastica {cmd}: {e}");
            return ExitCode::from(2);
        }
    };
    let out = if f32 {
        run_t::<f32>(cmd, &v)
    } else {
        run_t::<f64>(cmd, &v)
    };
    match out {
        Ok(s) => {
            println!("{s}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("elastica {cmd}: {e}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn classify_circle_and_asymptote_envelope() {
        let j = classify_json(&Rod::new(1.0f64, 1.0, 1.0).unwrap());
        assert!(
            j.contains("\"class\":\"circle\"") && j.contains("\"closed\":true"),
            "{j}"
        );
        let e = envelope_json(1.2f64, 0.5, 1.5).unwrap();
        let n_obj = e.matches("\"lambda\"").count();
        let n_null = e.matches("[null").count() + e.matches(", null").count();
        assert!(n_obj >= 1 && n_obj + n_null == 4, "{e}");
        let h = run_t::<f64>("helix", &[Some(1.0), Some(0.0), Some(1.0)]).unwrap();
        assert_eq!(h, "{\"lambda\":1.0, \"tp\":1.0, \"a\":1.0}");
    }
}
