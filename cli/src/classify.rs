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
use std::process::ExitCode;

use serde::Serialize;

use crate::args::{json, number};
use elastica::Rod;
use elastica_real::Real;

/// `elastica classify`: the rod (λ, tP, a).
#[derive(clap::Args, Clone, Debug, PartialEq)]
#[command(args_override_self = true)]
pub struct ClassifyArgs {
    /// λ (dimensionless axial moment, eq. 2.21)
    #[arg(long, value_name = "L", allow_hyphen_values = true, value_parser = number)]
    lambda: f64,
    /// tP (dimensionless twist moment)
    #[arg(long, value_name = "T", allow_hyphen_values = true, value_parser = number)]
    tp: f64,
    /// a (dimensionless), a ≥ a_Min(λ, tP)
    #[arg(long, value_name = "A", allow_hyphen_values = true, value_parser = number)]
    a: f64,
    /// Compute in f32 (inputs rounded to f32)
    #[arg(long = "f32")]
    f32: bool,
}

/// `elastica envelope`: the envelope (ρH, ρG, a).
#[derive(clap::Args, Clone, Debug, PartialEq)]
#[command(args_override_self = true)]
pub struct EnvelopeArgs {
    /// ρH, the core helix radius (units of √(K0/F))
    #[arg(long = "rho-h", value_name = "H", allow_hyphen_values = true, value_parser = number)]
    rho_h: f64,
    /// ρG, the tube radius
    #[arg(long = "rho-g", value_name = "G", allow_hyphen_values = true, value_parser = number)]
    rho_g: f64,
    /// a (dimensionless)
    #[arg(long, value_name = "A", allow_hyphen_values = true, value_parser = number)]
    a: f64,
    /// Compute in f32 (inputs rounded to f32)
    #[arg(long = "f32")]
    f32: bool,
}

/// `elastica helix`: the helix of radius ρ0 and pitch p_z.
#[derive(clap::Args, Clone, Debug, PartialEq)]
#[command(args_override_self = true)]
pub struct HelixArgs {
    /// ρ0, the helix radius (units of √(K0/F))
    #[arg(long, value_name = "R", allow_hyphen_values = true, value_parser = number)]
    rho0: f64,
    /// p_z, the pitch
    #[arg(long, value_name = "P", allow_hyphen_values = true, value_parser = number)]
    pz: f64,
    /// The sign ±1
    #[arg(long, value_name = "S", allow_hyphen_values = true, value_parser = number)]
    sg: f64,
    /// Compute in f32 (inputs rounded to f32)
    #[arg(long = "f32")]
    f32: bool,
}

/// `elastica from-z`: Appendix C's (z1, z2, z3, sg1, sg2).
#[derive(clap::Args, Clone, Debug, PartialEq)]
#[command(args_override_self = true)]
pub struct FromZArgs {
    /// z1
    #[arg(long, value_name = "Z1", allow_hyphen_values = true, value_parser = number)]
    z1: f64,
    /// z2
    #[arg(long, value_name = "Z2", allow_hyphen_values = true, value_parser = number)]
    z2: f64,
    /// z3
    #[arg(long, value_name = "Z3", allow_hyphen_values = true, value_parser = number)]
    z3: f64,
    /// sg1 = ±1
    #[arg(long, value_name = "S", allow_hyphen_values = true, value_parser = number)]
    sg1: f64,
    /// sg2 = ±1
    #[arg(long, value_name = "S", allow_hyphen_values = true, value_parser = number)]
    sg2: f64,
    /// Compute in f32 (inputs rounded to f32)
    #[arg(long = "f32")]
    f32: bool,
}

/// The `classify` output of one rod.
#[derive(Serialize)]
struct Classified<T> {
    class: &'static str,
    closed: bool,
    a_min: T,
    a_low: T,
    rho_h: T,
    rho_g: T,
    c_phi: T,
    c_z: T,
    p_h: Option<T>,
    p_g: Option<T>,
    s_h: i8,
    s_g: i8,
    s_p: i8,
}

/// The `classify` JSON object of one rod.
pub fn classify_json<T: Real + Serialize>(rod: &Rod<T>) -> String {
    let k = rod.constants();
    let h = rod.core_helix();
    let c = rod.chirality();
    json(&Classified {
        class: rod.class().as_str(),
        closed: rod.is_closed(),
        a_min: k.a_min,
        a_low: k.a_low,
        rho_h: h.rho_h,
        rho_g: h.rho_g,
        c_phi: h.c_phi,
        c_z: h.c_z,
        p_h: h.p_h,
        p_g: rod.p_g(),
        s_h: c.s_h,
        s_g: c.s_g,
        s_p: c.s_p,
    })
}

/// (λ, tP, a) in the output.
#[derive(Serialize)]
struct Params<T> {
    lambda: T,
    tp: T,
    a: T,
}

fn params_json<T: Real + Serialize>(p: (T, T, T)) -> String {
    json(&Params {
        lambda: p.0,
        tp: p.1,
        a: p.2,
    })
}

/// One rod of an envelope in the output.
#[derive(Serialize)]
struct EnvelopeRod<T> {
    lambda: T,
    tp: T,
    a: T,
    p_h: Option<T>,
}

fn envelope_json<T: Real + Serialize>(h: T, g: T, a: T) -> Result<String, String> {
    // the domain errors are common to all branches; report those, null the absent branches
    elastica::envelope_params(h, g, a).map_err(|e| e.to_string())?;
    let items: Vec<Option<EnvelopeRod<T>>> = (1..=4u8)
        .map(|k| {
            Rod::from_envelope(h, g, a, k).ok().map(|rod| {
                let (lambda, tp, a) = rod.params();
                EnvelopeRod {
                    lambda,
                    tp,
                    a,
                    p_h: rod.core_helix().p_h,
                }
            })
        })
        .collect();
    Ok(json(&items))
}

/// Print the output, or the error (exit status 1: the inputs parsed but are outside the domain).
fn finish(cmd: &str, out: Result<String, String>) -> ExitCode {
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

/// The arguments of one subcommand of this file, evaluated in precision `T`.
trait Subcommand {
    fn output<T: Real + Serialize>(&self) -> Result<String, String>;
}

/// Run subcommand `cmd` in f32 or f64 (its `--f32` flag) and print the result.
fn run(cmd: &str, f32: bool, a: &impl Subcommand) -> ExitCode {
    let out = if f32 {
        a.output::<f32>()
    } else {
        a.output::<f64>()
    };
    finish(cmd, out)
}

impl Subcommand for ClassifyArgs {
    fn output<T: Real + Serialize>(&self) -> Result<String, String> {
        Rod::new(T::c(self.lambda), T::c(self.tp), T::c(self.a))
            .map(|r| classify_json(&r))
            .map_err(|e| e.to_string())
    }
}

impl Subcommand for EnvelopeArgs {
    fn output<T: Real + Serialize>(&self) -> Result<String, String> {
        envelope_json(T::c(self.rho_h), T::c(self.rho_g), T::c(self.a))
    }
}

impl Subcommand for HelixArgs {
    fn output<T: Real + Serialize>(&self) -> Result<String, String> {
        elastica::helix_params(T::c(self.rho0), T::c(self.pz), T::c(self.sg))
            .map(params_json)
            .map_err(|e| e.to_string())
    }
}

impl Subcommand for FromZArgs {
    fn output<T: Real + Serialize>(&self) -> Result<String, String> {
        let c = T::c;
        elastica::z_params(c(self.z1), c(self.z2), c(self.z3), c(self.sg1), c(self.sg2))
            .map(params_json)
            .map_err(|e| e.to_string())
    }
}

/// Entry point of `classify`.
pub fn run_classify(a: &ClassifyArgs) -> ExitCode {
    run("classify", a.f32, a)
}

/// Entry point of `envelope`.
pub fn run_envelope(a: &EnvelopeArgs) -> ExitCode {
    run("envelope", a.f32, a)
}

/// Entry point of `helix`.
pub fn run_helix(a: &HelixArgs) -> ExitCode {
    run("helix", a.f32, a)
}

/// Entry point of `from-z`.
pub fn run_from_z(a: &FromZArgs) -> ExitCode {
    run("from-z", a.f32, a)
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
        let h = HelixArgs {
            rho0: 1.0,
            pz: 0.0,
            sg: 1.0,
            f32: false,
        }
        .output::<f64>()
        .unwrap();
        assert_eq!(h, "{\"lambda\":1.0, \"tp\":1.0, \"a\":1.0}");
    }
}
