//! `elastica ivp`: a rod placed in the world from the state at one point (issue 9), evaluated at
//! arc lengths σ (metres) from that point.
//!
//! ```text
//! elastica ivp --k0 K0 --k3 K3 --force fx,fy,fz --moment mx,my,mz --tangent tx,ty,tz
//!              [--position x,y,z] [--d1 x,y,z] [--f32] --sigma s1,s2,...
//! ```
//!
//! Output: `{"lambda":…, "tp":…, "a":…, "unit_length":…, "points": [{"sigma":…, "x":…, "y":…,
//! "z":…, "frame": [[d1],[d2],[d3]], "moment": [mx,my,mz]}, …]}` in world coordinates (frame
//! rows d1, d2, d3; the internal moment M(σ) in N·m). Numbers in round-trip form (`{:?}`);
//! `lambda`, `tp`, `a`, `unit_length` are `null` for a force-free rod. The position defaults to
//! the origin, d1 to the kernel's deterministic choice (the world axis least aligned with the
//! tangent, projected and normalized).
//!
//! Exit status: 0 on success; 2 for a usage error (clap) or an invalid state, with the reason on
//! stderr.
use std::process::ExitCode;

use serde::Serialize;

use crate::args::{fixed, json, list, number, Floats};
use elastica::{Stiffness, WorldRod};
use elastica_real::Real;

/// `elastica ivp`: the rod through a state (position, frame, loads) in the world frame.
#[derive(clap::Args, Clone, Debug, PartialEq)]
#[command(
    args_override_self = true,
    after_help = "Output: {\"lambda\", \"tp\", \"a\", \"unit_length\", \"points\": [{sigma, x, y, z, \
                  frame, moment}]} in world coordinates (null parameters for a force-free rod). \
                  Exit status 2 for an invalid state."
)]
pub struct Args {
    /// Bending stiffness K0 (N·m²)
    #[arg(long, value_name = "K0", allow_hyphen_values = true, value_parser = number)]
    k0: f64,
    /// Twisting stiffness K3 (N·m²)
    #[arg(long, value_name = "K3", allow_hyphen_values = true, value_parser = number)]
    k3: f64,
    /// Internal force F at the point (N)
    #[arg(long, value_name = "fx,fy,fz", allow_hyphen_values = true,
          value_parser = fixed::<3>)]
    force: [f64; 3],
    /// Internal moment M at the point (N·m)
    #[arg(long, value_name = "mx,my,mz", allow_hyphen_values = true,
          value_parser = fixed::<3>)]
    moment: [f64; 3],
    /// Unit tangent d3 at the point
    #[arg(long, value_name = "tx,ty,tz", allow_hyphen_values = true,
          value_parser = fixed::<3>)]
    tangent: [f64; 3],
    /// Position of the point (m) [default: the origin]
    #[arg(long, value_name = "x,y,z", allow_hyphen_values = true, value_parser = fixed::<3>)]
    position: Option<[f64; 3]>,
    /// Section direction d1 ⟂ tangent [default: the world axis least aligned with the
    /// tangent, projected and normalized]
    #[arg(long, value_name = "x,y,z", allow_hyphen_values = true, value_parser = fixed::<3>)]
    d1: Option<[f64; 3]>,
    /// Arc lengths σ (m) from the point
    #[arg(long, value_name = "s1,s2,...", allow_hyphen_values = true,
          value_parser = list)]
    sigma: Floats,
    /// Compute in f32 (inputs rounded to f32)
    #[arg(long = "f32")]
    f32: bool,
}

/// One point in the output (world frame; `frame`: rows d1, d2, d3); `elastica ivp` and
/// `elastica bvp` print the same points.
#[derive(Serialize)]
pub(crate) struct Point<T> {
    sigma: T,
    x: T,
    y: T,
    z: T,
    frame: [[T; 3]; 3],
    moment: [T; 3],
}

/// The rod's points at the arc lengths `sigma` (an error names the σ that failed).
pub(crate) fn points<T: Real>(rod: &WorldRod<T>, sigma: &[T]) -> Result<Vec<Point<T>>, String> {
    sigma
        .iter()
        .map(|&s| {
            let st = rod.state(s).map_err(|e| format!("sigma = {s:?}: {e}"))?;
            let [x, y, z] = st.position;
            Ok(Point {
                sigma: s,
                x,
                y,
                z,
                frame: st.frame,
                moment: st.moment,
            })
        })
        .collect()
}

#[derive(Serialize)]
struct Output<T> {
    lambda: Option<T>,
    tp: Option<T>,
    a: Option<T>,
    unit_length: Option<T>,
    points: Vec<Point<T>>,
}

/// The JSON object of `elastica ivp` in precision T.
fn json_of<T: Real + Serialize>(a: &Args) -> Result<String, String> {
    let c3 = |v: [f64; 3]| v.map(T::c);
    let k = Stiffness {
        k0: T::c(a.k0),
        k3: T::c(a.k3),
    };
    let rod = WorldRod::from_state(
        k,
        c3(a.position.unwrap_or([0.0; 3])),
        c3(a.tangent),
        a.d1.map(c3),
        c3(a.force),
        c3(a.moment),
    )
    .map_err(|e| e.to_string())?;
    let p = rod.params();
    let sigma: Vec<T> = a.sigma.0.iter().map(|&s| T::c(s)).collect();
    let points = points(&rod, &sigma)?;
    Ok(json(&Output {
        lambda: p.map(|x| x.0),
        tp: p.map(|x| x.1),
        a: p.map(|x| x.2),
        unit_length: rod.unit_length(),
        points,
    }))
}

/// Entry point of `elastica ivp`.
pub fn run(a: &Args) -> ExitCode {
    let r = if a.f32 {
        json_of::<f32>(a)
    } else {
        json_of::<f64>(a)
    };
    match r {
        Ok(s) => {
            println!("{s}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("elastica ivp: {e}");
            ExitCode::from(2)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(x: &[&str]) -> Result<Args, clap::Error> {
        crate::args::parse_flags("ivp", x)
    }

    #[test]
    fn parses_and_requires() {
        let a = parse(&[
            "--k0",
            "1",
            "--k3",
            "2",
            "--force",
            "0,0,-1",
            "--moment",
            "0.1,0,0",
            "--tangent",
            "1,0,0",
            "--sigma",
            "0,0.5",
            "--k0",
            "3",
        ])
        .unwrap();
        assert_eq!(a.position, None);
        assert_eq!(a.k0, 3.0, "the last occurrence wins");
        assert_eq!(a.force, [0.0, 0.0, -1.0]);
        assert_eq!(a.sigma, Floats(vec![0.0, 0.5]));
        assert!(json_of::<f64>(&a).is_ok_and(|j| j.contains("\"sigma\":0.5, \"x\":")));
        assert!(parse(&["--k0", "1"]).is_err());
        assert!(parse(&["--force", "1,2"]).is_err());
    }
}
