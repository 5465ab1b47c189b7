//! `elastica bvp`: a rod between two poses (clamped–clamped, or clamped–pinned with
//! `--pinned`), solved on the closed-form initial-value map (`WorldRod::clamped` / `pinned`).
//!
//! ```text
//! elastica bvp --k0 K0 --k3 K3 --length L --base-position x,y,z --base-tangent t --base-d1 d
//!              --tip-position x,y,z [--tip-tangent t --tip-d1 d] [--pinned]
//!              [--guess-force F --guess-moment M] [--sigma s1,...] [--time]
//! ```
//!
//! Output: `{"force":…, "moment":…, "tip_force":…, "tip_moment":…, "residual":…,
//! "iterations":…, "stable":…, "points":[{"sigma", "x", "y", "z", "frame", "moment"}]}`
//! (world frame; numbers in round-trip form, serde_json). `--sigma` defaults to 0 and L. `--time` prints
//! the median µs per solve (31 solves) on stderr.
//!
//! Exit status: 0 on success; 2 for a usage error (clap), an invalid or unreachable target, or
//! no convergence, with the reason on stderr.
use std::process::ExitCode;

use serde::Serialize;

use crate::args::{fixed, json, list, number, Floats};
use elastica::{Guess, Loads, Pose, Stiffness, WorldRod};

/// `elastica bvp`: the rod of length L between a base pose and a tip pose (or tip position).
#[derive(clap::Args, Clone, Debug, PartialEq)]
#[command(
    args_override_self = true,
    after_help = "Output: {\"force\", \"moment\", \"tip_force\", \"tip_moment\", \"residual\", \
                  \"iterations\", \"stable\", \"points\": [{sigma, x, y, z, frame, moment}]} \
                  (world frame, N, N·m, m). Exit status 2 for an invalid or unreachable target \
                  or no convergence, with the reason on stderr."
)]
pub struct Args {
    /// Bending stiffness K0 (N·m²)
    #[arg(long, value_name = "K0", allow_hyphen_values = true, value_parser = number)]
    k0: f64,
    /// Twisting stiffness K3 (N·m²)
    #[arg(long, value_name = "K3", allow_hyphen_values = true, value_parser = number)]
    k3: f64,
    /// Length L (m)
    #[arg(long, value_name = "L", allow_hyphen_values = true, value_parser = number)]
    length: f64,
    /// Base position (m)
    #[arg(long, value_name = "x,y,z", allow_hyphen_values = true, value_parser = fixed::<3>)]
    base_position: [f64; 3],
    /// Base unit tangent
    #[arg(long, value_name = "x,y,z", allow_hyphen_values = true, value_parser = fixed::<3>)]
    base_tangent: [f64; 3],
    /// Base section direction d1 ⟂ tangent
    #[arg(long, value_name = "x,y,z", allow_hyphen_values = true, value_parser = fixed::<3>)]
    base_d1: [f64; 3],
    /// Tip position (m)
    #[arg(long, value_name = "x,y,z", allow_hyphen_values = true, value_parser = fixed::<3>)]
    tip_position: [f64; 3],
    /// Tip unit tangent (clamped tip)
    #[arg(long, value_name = "x,y,z", allow_hyphen_values = true, value_parser = fixed::<3>,
          required_unless_present = "pinned")]
    tip_tangent: Option<[f64; 3]>,
    /// Tip section direction d1 (clamped tip)
    #[arg(long, value_name = "x,y,z", allow_hyphen_values = true, value_parser = fixed::<3>,
          required_unless_present = "pinned")]
    tip_d1: Option<[f64; 3]>,
    /// The tip is pinned (free to turn, zero tip moment): only --tip-position is used
    #[arg(long)]
    pinned: bool,
    /// Start from this base force (N) [default: continuation from no guess]
    #[arg(long, value_name = "fx,fy,fz", allow_hyphen_values = true, value_parser = fixed::<3>)]
    guess_force: Option<[f64; 3]>,
    /// Start from this base moment (N·m)
    #[arg(long, value_name = "mx,my,mz", allow_hyphen_values = true, value_parser = fixed::<3>)]
    guess_moment: Option<[f64; 3]>,
    /// Arc lengths σ (m) of the output points [default: 0 and L]
    #[arg(long, value_name = "s1,s2,...", allow_hyphen_values = true, value_parser = list)]
    sigma: Option<Floats>,
    /// Print the median µs per solve (31 solves) on stderr
    #[arg(long)]
    time: bool,
}

#[derive(Serialize)]
struct Output {
    force: [f64; 3],
    moment: [f64; 3],
    tip_force: [f64; 3],
    tip_moment: [f64; 3],
    residual: f64,
    iterations: u32,
    stable: Option<bool>,
    points: Vec<crate::ivp::Point<f64>>,
}

fn run_inner(a: &Args) -> Result<String, String> {
    let k = Stiffness { k0: a.k0, k3: a.k3 };
    let len = a.length;
    let base = Pose {
        position: a.base_position,
        tangent: a.base_tangent,
        d1: a.base_d1,
    };
    let guess = match (a.guess_force, a.guess_moment) {
        (None, None) => Guess::None,
        (f, m) => Guess::Loads(Loads {
            force: f.unwrap_or([0.0; 3]),
            moment: m.unwrap_or([0.0; 3]),
        }),
    };
    let solve = || {
        if a.pinned {
            WorldRod::pinned(k, len, base, a.tip_position, guess)
        } else {
            let tip = Pose {
                position: a.tip_position,
                tangent: a
                    .tip_tangent
                    .ok_or("--tip-tangent is required (or --pinned)")?,
                d1: a.tip_d1.ok_or("--tip-d1 is required (or --pinned)")?,
            };
            WorldRod::clamped(k, len, base, tip, guess)
        }
        .map_err(|e| e.to_string())
    };
    let s = solve()?;
    if a.time {
        let mut t: Vec<f64> = (0..31)
            .map(|_| {
                let t0 = std::time::Instant::now();
                let _ = std::hint::black_box(solve());
                t0.elapsed().as_secs_f64() * 1e6
            })
            .collect();
        t.sort_by(f64::total_cmp);
        eprintln!(
            "elastica bvp: median {:.2} µs per solve (31 solves)",
            t.get(15).copied().unwrap_or(f64::NAN)
        );
    }
    let sig = a
        .sigma
        .as_ref()
        .map_or_else(|| vec![0.0, len], |s| s.0.clone());
    let points = crate::ivp::points(&s.rod, &sig)?;
    Ok(json(&Output {
        force: s.base.force,
        moment: s.base.moment,
        tip_force: s.tip.force,
        tip_moment: s.tip.moment,
        residual: s.residual,
        iterations: s.iterations,
        stable: s.stable,
        points,
    }))
}

/// Entry point of `elastica bvp`.
pub fn run(a: &Args) -> ExitCode {
    match run_inner(a) {
        Ok(s) => {
            println!("{s}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("elastica bvp: {e}");
            ExitCode::from(2)
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn parse(x: &[&str]) -> Result<Args, clap::Error> {
        crate::args::parse_flags("bvp", x)
    }

    const BASE: [&str; 12] = [
        "--k0",
        "1",
        "--k3",
        "1",
        "--length",
        "1",
        "--base-position",
        "0,0,0",
        "--base-tangent",
        "0,0,1",
        "--base-d1",
        "1,0,0",
    ];

    #[test]
    fn solves_and_refuses() {
        let mut ok = BASE.to_vec();
        ok.extend(["--tip-position", "0.3,0,0.8", "--pinned"]);
        let j = run_inner(&parse(&ok).unwrap()).unwrap();
        assert!(j.contains("\"stable\":") && j.contains("\"points\""));
        let v: serde_json::Value = serde_json::from_str(&j).unwrap();
        assert_eq!(v["points"][1]["sigma"].as_f64(), Some(1.0));
        let mut far = BASE.to_vec();
        far.extend(["--tip-position", "0,0,2", "--pinned"]);
        assert!(run_inner(&parse(&far).unwrap())
            .unwrap_err()
            .contains("unreachable"));
        assert!(parse(&["--bogus"]).is_err());
        // clamped needs the tip's tangent and d1
        let mut clamped = BASE.to_vec();
        clamped.extend(["--tip-position", "0.3,0,0.8"]);
        assert!(parse(&clamped).is_err());
        clamped.extend(["--tip-tangent", "1,0,0", "--tip-d1", "0,0,-1"]);
        assert!(parse(&clamped).is_ok());
    }
}
