//! `elastica eval`: evaluate one rod at given arc lengths and print one JSON object; and the
//! bare `elastica` demo.
//!
//! ```text
//! elastica eval --lambda L --tp T --a A [--k0k3 R] [--phi-e0 P] [--f32] --s s1,s2,...
//! elastica eval --from-roots U1,U2,U3 [--branch K] [--f32] --s ...
//! elastica eval --from-z Z1,Z2,Z3,SG1,SG2 [--f32] --s ...
//! elastica eval --from-envelope RHOH,RHOG,A,K [--f32] --s ...
//! elastica eval --helix RHO0,PZ,SG [--f32] --s ...
//! ```
//!
//! Output (issue 4):
//! `{"constants":{"u1":…, "u2":…, "u3":…, "m":…, "n":…, "s_per":…, "a_min":…, "lambda":…,
//! "tp":…, "a":…, …}, "points":[{"s":…, "x":…, "y":…, "z":…, "rho":…, "phi":…, "kappa":…}, …]}`
//! (serde_json, `args::json`).
//! Numbers are in round-trip form (`{:?}` of the `f64`, or of the `f32` with `--f32`), `null`
//! where a value is undefined (φ on a straight rod) or infinite (`s_per` of a homoclinic).
//! `lambda`, `tp`, `a` are the rod's parameters (useful with the constructor forms).
//! Issue 5 adds per point `psi`, `theta`, `phi_e`, `zeta`, `t_g` and `frame` (row-major 3×3,
//! rows d1, d2, d3 in e_i, e_j, e_k), with `--k0k3 R` (K0/K3, default 1) and `--phi-e0 P`
//! (φE(0), default 0); `null` where an angle is undefined (ψ, φE where θ ∈ {0, π}; ζ where
//! κ = 0; all three and t_G on straight rods).
//!
//! Exit status: 0 on success; 2 for a usage error (clap: a missing or conflicting form, a value
//! out of range) or out-of-domain parameters, with the reason on stderr (and a_Min for `a`
//! below the domain).
//! `--branch K` selects among the (λ, tP, a) that share the roots (ascending λ, from 0).
use std::process::ExitCode;

use clap::ArgGroup;
use serde::Serialize;

use crate::args::{finite, fixed, json, list, number, positive, Floats};
use elastica::{DomainError, FrameWant, Rod, Want};
use elastica_real::Real;

/// How the rod is specified.
#[derive(Clone, Debug, PartialEq)]
enum Spec {
    Params(f64, f64, f64),
    Roots([f64; 3], usize),
    Z([f64; 5]),
    Envelope([f64; 3], u8),
    Helix([f64; 3]),
}

/// An envelope (ρH, ρG, a) and its branch K.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnvelopeArg([f64; 3], u8);

fn envelope_arg(v: &str) -> Result<EnvelopeArg, String> {
    let [h, g, a, k] = fixed::<4>(v)?;
    if k == 1.0 || k == 2.0 || k == 3.0 || k == 4.0 {
        Ok(EnvelopeArg([h, g, a], k as u8))
    } else {
        Err("K must be 1, 2, 3 or 4".into())
    }
}

/// `elastica eval`: one rod, given by its parameters or one constructor form.
#[derive(clap::Args, Clone, Debug, PartialEq)]
#[command(
    args_override_self = true,
    group(ArgGroup::new("form").required(true)
        .args(["lambda", "from_roots", "from_z", "from_envelope", "helix"])),
    after_help = "Output: {\"constants\": {u1, u2, u3, m, n, s_per, a_min, lambda, tp, a, rho_h, \
                  rho_g, c_phi, c_z, p_h}, \"points\": [{s, x, y, z, rho, phi, kappa, psi, theta, \
                  phi_e, zeta, t_g, frame}]} (numbers in round-trip form, null where undefined). \
                  Exit status 2 for out-of-domain parameters."
)]
pub struct Args {
    /// λ (dimensionless axial moment, eq. 2.21); with --tp and --a
    #[arg(long, value_name = "L", allow_hyphen_values = true, value_parser = number,
          requires_all = ["tp", "a"])]
    lambda: Option<f64>,
    /// tP (dimensionless twist moment)
    #[arg(long, value_name = "T", allow_hyphen_values = true, value_parser = number,
          requires = "lambda")]
    tp: Option<f64>,
    /// a (dimensionless, eq. 2.21), a ≥ a_Min(λ, tP)
    #[arg(long, value_name = "A", allow_hyphen_values = true, value_parser = number,
          requires = "lambda")]
    a: Option<f64>,
    /// The rod from the roots u1 ≤ u2 ≤ u3 of its cubic
    #[arg(long, value_name = "U1,U2,U3", allow_hyphen_values = true, value_parser = fixed::<3>)]
    from_roots: Option<[f64; 3]>,
    /// With --from-roots: which of the (λ, tP, a) sharing the roots (ascending λ, from 0)
    #[arg(long, value_name = "K", default_value_t = 0)]
    branch: usize,
    /// Appendix C's (z1, z2, z3, sg1, sg2)
    #[arg(long, value_name = "Z1,Z2,Z3,SG1,SG2", allow_hyphen_values = true,
          value_parser = fixed::<5>)]
    from_z: Option<[f64; 5]>,
    /// The envelope (ρH, ρG, a) and its branch K ∈ {1, 2, 3, 4}
    #[arg(long, value_name = "RHOH,RHOG,A,K", allow_hyphen_values = true,
          value_parser = envelope_arg)]
    from_envelope: Option<EnvelopeArg>,
    /// The helix of radius ρ0, pitch p_z and sign sg
    #[arg(long, value_name = "RHO0,PZ,SG", allow_hyphen_values = true, value_parser = fixed::<3>)]
    helix: Option<[f64; 3]>,
    /// K0/K3, bending over twisting stiffness [positive]
    #[arg(long, value_name = "R", default_value_t = 1.0, value_parser = positive)]
    k0k3: f64,
    /// φE(0), the section's angle at s = 0 [finite]
    #[arg(long = "phi-e0", value_name = "P", default_value_t = 0.0, allow_hyphen_values = true,
          value_parser = finite)]
    phi_e0: f64,
    /// Compute in f32 (inputs rounded to f32)
    #[arg(long = "f32")]
    f32: bool,
    /// Arc lengths s to evaluate at
    #[arg(long = "s", value_name = "s1,s2,...", required = true, allow_hyphen_values = true,
          value_parser = list)]
    s: Floats,
}

impl Args {
    /// The rod's specification (clap has checked that exactly one form is given).
    fn spec(&self) -> Spec {
        if let Some(u) = self.from_roots {
            Spec::Roots(u, self.branch)
        } else if let Some(z) = self.from_z {
            Spec::Z(z)
        } else if let Some(EnvelopeArg(e, k)) = self.from_envelope {
            Spec::Envelope(e, k)
        } else if let Some(h) = self.helix {
            Spec::Helix(h)
        } else {
            let g = |x: Option<f64>| x.unwrap_or(f64::NAN);
            Spec::Params(g(self.lambda), g(self.tp), g(self.a))
        }
    }
}

fn build<T: Real>(spec: &Spec) -> Result<Rod<T>, DomainError> {
    let c = T::c;
    match *spec {
        Spec::Params(l, t, a) => Rod::new(c(l), c(t), c(a)),
        Spec::Roots([u1, u2, u3], b) => Rod::from_roots(c(u1), c(u2), c(u3), b),
        Spec::Z([z1, z2, z3, s1, s2]) => Rod::from_z(c(z1), c(z2), c(z3), c(s1), c(s2)),
        Spec::Envelope([h, g, a], k) => Rod::from_envelope(c(h), c(g), c(a), k),
        Spec::Helix([r, p, sg]) => Rod::from_helix(c(r), c(p), c(sg)),
    }
}

/// The rod's constants in the output.
#[derive(Serialize)]
struct Constants<T> {
    u1: T,
    u2: T,
    u3: T,
    m: T,
    n: T,
    s_per: Option<T>,
    a_min: T,
    lambda: T,
    tp: T,
    a: T,
    rho_h: T,
    rho_g: T,
    c_phi: T,
    c_z: T,
    p_h: Option<T>,
}

/// One point in the output (`frame`: rows d1, d2, d3 in e_i, e_j, e_k).
#[derive(Serialize)]
struct Point<T> {
    s: T,
    x: T,
    y: T,
    z: T,
    rho: T,
    phi: Option<T>,
    kappa: Option<T>,
    psi: Option<T>,
    theta: T,
    phi_e: Option<T>,
    zeta: Option<T>,
    t_g: Option<T>,
    frame: [[T; 3]; 3],
}

#[derive(Serialize)]
struct Output<T> {
    constants: Constants<T>,
    points: Vec<Point<T>>,
}

/// The JSON object of `elastica eval` for a built rod (K0/K3 = `k0k3`, φE(0) = `phi_e0`).
fn json_of<T: Real + Serialize>(
    rod: &Rod<T>,
    s: &[f64],
    k0k3: f64,
    phi_e0: f64,
) -> Result<String, String> {
    let k = rod.constants();
    let hx = rod.core_helix();
    let fr = rod
        .with_frame(T::c(k0k3), T::c(phi_e0))
        .map_err(|e| e.to_string())?;
    let constants = Constants {
        u1: k.u1,
        u2: k.u2,
        u3: k.u3,
        m: k.m,
        n: k.n,
        s_per: k.s_per,
        a_min: k.a_min,
        lambda: k.lambda,
        tp: k.tp,
        a: k.a,
        rho_h: hx.rho_h,
        rho_g: hx.rho_g,
        c_phi: hx.c_phi,
        c_z: hx.c_z,
        p_h: hx.p_h,
    };
    let mut points = Vec::with_capacity(s.len());
    for &si in s {
        let st = T::c(si);
        let p = rod
            .sample(
                st,
                Want {
                    tangent: false,
                    curvature: true,
                    cylindrical: true,
                },
            )
            .map_err(|e| format!("s = {si:?}: {e}"))?;
        let f = fr
            .sample(
                st,
                FrameWant {
                    zeta: true,
                    frenet: false,
                    loading: true,
                },
            )
            .map_err(|e| format!("s = {si:?}: {e}"))?;
        let ori = f.orientation;
        let [x, y, z] = p.position;
        points.push(Point {
            s: st,
            x,
            y,
            z,
            rho: p.cyl.map_or(T::nan(), |c| c.rho),
            phi: p.cyl.and_then(|c| c.phi),
            kappa: p.kappa,
            psi: ori.psi,
            theta: ori.theta,
            phi_e: ori.phi_e,
            zeta: f.zeta,
            t_g: f.loading.and_then(|l| l.t_g),
            frame: ori.d,
        });
    }
    Ok(json(&Output { constants, points }))
}

fn run_t<T: Real + Serialize>(a: &Args) -> ExitCode {
    let rod = match build::<T>(&a.spec()) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("elastica eval: out of domain: {e}");
            return ExitCode::from(2);
        }
    };
    match json_of(&rod, &a.s.0, a.k0k3, a.phi_e0) {
        Ok(j) => {
            println!("{j}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("elastica eval: {e}");
            ExitCode::from(2)
        }
    }
}

/// Run the subcommand.
pub fn run(a: &Args) -> ExitCode {
    if a.f32 {
        run_t::<f32>(a)
    } else {
        run_t::<f64>(a)
    }
}

/// The bare `elastica` demo: a default rod's class, constants and a few points.
pub fn demo() -> ExitCode {
    let (l, t, a) = (0.3f64, 0.2, 1.5);
    println!("elastica: closed-form equilibrium shapes of ideal 3D elastic rods");
    println!("(Ameline et al., J. Math. Phys. 58, 062902 (2017)), f32/f64, no_std kernels.\n");
    let rod = match Rod::new(l, t, a) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("demo rod failed: {e}");
            return ExitCode::from(1);
        }
    };
    let c = rod.constants();
    println!("rod (lambda, tP, a) = ({l}, {t}, {a}): class {:?}", c.kind);
    println!(
        "  roots u1, u2, u3 = {:.6}, {:.6}, {:.6};  m = {:.6}, n = {:.6}",
        c.u1, c.u2, c.u3, c.m, c.n
    );
    println!(
        "  s_per = {},  z(s_per) = {},  a_Min = {:.6}",
        c.s_per.map_or("inf".into(), |x| format!("{x:.6}")),
        c.z_per.map_or("inf".into(), |x| format!("{x:.6}")),
        c.a_min
    );
    println!("\n       s          x          y          z      kappa");
    for i in 0..6 {
        let s = 2.0 * i as f64;
        if let Ok(p) = rod.sample(s, Want::ALL) {
            let [x, y, z] = p.position;
            println!(
                "{s:8.3} {x:10.6} {y:10.6} {z:10.6} {:10.6}",
                p.kappa.unwrap_or(f64::NAN)
            );
        }
    }
    println!("\nnext: `elastica eval --lambda L --tp T --a A --s 0,1,2` (JSON),");
    println!("      `elastica report` (speed against error), `elastica help`.");
    ExitCode::SUCCESS
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn parse(x: &[&str]) -> Result<Args, clap::Error> {
        crate::args::parse_flags("eval", x)
    }

    #[test]
    fn parses_forms() {
        let a = parse(&["--lambda", "0.3", "--tp", "0.2", "--a", "1.5", "--s", "0,1"]).unwrap();
        assert_eq!(a.spec(), Spec::Params(0.3, 0.2, 1.5));
        assert_eq!((a.f32, a.k0k3, a.phi_e0), (false, 1.0, 0.0));
        assert_eq!(a.s, Floats(vec![0.0, 1.0]));
        let a = parse(&["--from-roots", "-1,1,1", "--branch", "1", "--s", "2"]).unwrap();
        assert_eq!(a.spec(), Spec::Roots([-1.0, 1.0, 1.0], 1));
        let a = parse(&[
            "--lambda", "-0.3", "--tp", "-2", "--a", "1.5", "--s", "-1,2",
        ])
        .unwrap();
        assert_eq!(a.spec(), Spec::Params(-0.3, -2.0, 1.5));
        assert!(parse(&["--lambda", "0.3", "--s", "0"]).is_err());
        assert!(parse(&["--helix", "1,2", "--s", "0"]).is_err());
        assert!(
            parse(&["--helix", "1,2,1", "--lambda", "1", "--tp", "1", "--a", "1", "--s", "0"])
                .is_err()
        );
        assert!(parse(&["--from-envelope", "1.2,0.5,1.5,5", "--s", "0"]).is_err());
        assert!(parse(&["--helix", "1,2,1", "--k0k3", "0", "--s", "0"]).is_err());
        assert!(parse(&["--helix", "1,2,1"]).is_err());
    }

    #[test]
    fn json_has_nulls_and_round_trip() {
        // straight rod: phi null; homoclinic: s_per null
        let rod = Rod::new(3.0f64, 3.0, 2.0).unwrap();
        let j = json_of(&rod, &[1.0], 1.0, 0.0).unwrap();
        assert!(j.contains("\"phi\":null"), "{j}");
        assert!(j.contains("\"psi\":null"), "{j}");
        assert!(j.contains("\"zeta\":null"), "{j}");
        let rod = Rod::new(0.5f64, 0.5, 2.0).unwrap();
        let j = json_of(&rod, &[0.1], 1.5, 0.25).unwrap();
        assert!(j.contains("\"frame\":[["), "{j}");
        assert!(j.contains("\"s_per\":null"), "{j}");
        assert!(j.contains("\"s\":0.1,"), "{j}");
        // the values read back exactly
        let v: serde_json::Value = serde_json::from_str(&j).unwrap();
        let c = rod.constants();
        assert_eq!(v["constants"]["u3"].as_f64(), Some(c.u3));
        assert_eq!(v["constants"]["m"].as_f64(), Some(c.m));
        let x = rod.position(0.1).unwrap()[0];
        assert_eq!(v["points"][0]["x"].as_f64(), Some(x));
    }
}
