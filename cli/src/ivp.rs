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
//! Exit status: 0 on success; 2 for a usage error or an invalid state, with one line on stderr.
use std::fmt::Write as _;
use std::process::ExitCode;

use crate::args::{num, opt, parse_list, parse_n};
use elastica::{Stiffness, WorldRod};
use elastica_real::Real;

/// Parsed arguments.
#[derive(Clone, Debug, PartialEq)]
struct Args {
    k0: f64,
    k3: f64,
    force: [f64; 3],
    moment: [f64; 3],
    tangent: [f64; 3],
    position: [f64; 3],
    d1: Option<[f64; 3]>,
    sigma: Vec<f64>,
    f32: bool,
}

fn parse(args: &[String]) -> Result<Args, String> {
    let (mut k0, mut k3) = (None, None);
    let (mut force, mut moment, mut tangent) = (None, None, None);
    let mut position = [0.0; 3];
    let mut d1 = None;
    let mut sigma = None;
    let mut f32 = false;
    let mut it = args.iter();
    while let Some(flag) = it.next() {
        let mut val = || {
            it.next()
                .map(|x| x.as_str())
                .ok_or_else(|| format!("{flag} needs a value"))
        };
        let num = |v: &str| {
            v.trim()
                .parse::<f64>()
                .map_err(|_| format!("{flag}: not a number: {v:?}"))
        };
        match flag.as_str() {
            "--k0" => k0 = Some(num(val()?)?),
            "--k3" => k3 = Some(num(val()?)?),
            "--force" => force = Some(parse_n::<3>(flag, val()?)?),
            "--moment" => moment = Some(parse_n::<3>(flag, val()?)?),
            "--tangent" => tangent = Some(parse_n::<3>(flag, val()?)?),
            "--position" => position = parse_n::<3>(flag, val()?)?,
            "--d1" => d1 = Some(parse_n::<3>(flag, val()?)?),
            "--sigma" => sigma = Some(parse_list(flag, val()?)?),
            "--f32" => f32 = true,
            other => return Err(format!("unknown argument {other:?}")),
        }
    }
    let need = |name: &str| format!("{name} is required");
    Ok(Args {
        k0: k0.ok_or_else(|| need("--k0"))?,
        k3: k3.ok_or_else(|| need("--k3"))?,
        force: force.ok_or_else(|| need("--force fx,fy,fz"))?,
        moment: moment.ok_or_else(|| need("--moment mx,my,mz"))?,
        tangent: tangent.ok_or_else(|| need("--tangent tx,ty,tz"))?,
        position,
        d1,
        sigma: sigma.ok_or_else(|| need("--sigma s1,s2,..."))?,
        f32,
    })
}

fn usage() -> &'static str {
    "usage: elastica ivp --k0 K0 --k3 K3 --force fx,fy,fz --moment mx,my,mz --tangent tx,ty,tz \
     [--position x,y,z] [--d1 x,y,z] [--f32] --sigma s1,s2,..."
}

fn vec3<T: Real>(v: [T; 3]) -> String {
    let [x, y, z] = v;
    format!("[{}, {}, {}]", num(x), num(y), num(z))
}

/// The JSON object of `elastica ivp` in precision T.
fn json<T: Real>(a: &Args) -> Result<String, String> {
    let c3 = |v: [f64; 3]| v.map(T::c);
    let k = Stiffness {
        k0: T::c(a.k0),
        k3: T::c(a.k3),
    };
    let rod = WorldRod::from_state(
        k,
        c3(a.position),
        c3(a.tangent),
        a.d1.map(c3),
        c3(a.force),
        c3(a.moment),
    )
    .map_err(|e| e.to_string())?;
    let p = rod.params();
    let mut o = String::new();
    let _ = write!(
        o,
        "{{\"lambda\":{}, \"tp\":{}, \"a\":{}, \"unit_length\":{}, \"points\": [",
        opt(p.map(|x| x.0)),
        opt(p.map(|x| x.1)),
        opt(p.map(|x| x.2)),
        opt(rod.unit_length())
    );
    for (i, &s) in a.sigma.iter().enumerate() {
        let st = rod
            .state(T::c(s))
            .map_err(|e| format!("sigma = {s:?}: {e}"))?;
        if i > 0 {
            o.push_str(", ");
        }
        let [x, y, z] = st.position;
        let [d1, d2, d3] = st.frame;
        let _ = write!(
            o,
            "{{\"sigma\":{}, \"x\":{}, \"y\":{}, \"z\":{}, \"frame\":[{}, {}, {}], \"moment\":{}}}",
            num(T::c(s)),
            num(x),
            num(y),
            num(z),
            vec3(d1),
            vec3(d2),
            vec3(d3),
            vec3(st.moment)
        );
    }
    o.push_str("]}");
    Ok(o)
}

/// Entry point of `elastica ivp`.
pub fn run(args: &[String]) -> ExitCode {
    let a = match parse(args) {
        Ok(a) => a,
        Err(e) => {
            eprintln!("elastica ivp: {e} ({})", usage());
            return ExitCode::from(2);
        }
    };
    let r = if a.f32 {
        json::<f32>(&a)
    } else {
        json::<f64>(&a)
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

    fn sv(x: &[&str]) -> Vec<String> {
        x.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn parses_and_requires() {
        let a = parse(&sv(&[
            "--k0",
            "1",
            "--k3",
            "2",
            "--force",
            "0,0,1",
            "--moment",
            "0.1,0,0",
            "--tangent",
            "1,0,0",
            "--sigma",
            "0,0.5",
        ]))
        .unwrap();
        assert_eq!(a.position, [0.0; 3]);
        assert_eq!(a.sigma, vec![0.0, 0.5]);
        assert!(parse(&sv(&["--k0", "1"])).is_err());
        assert!(parse(&sv(&["--force", "1,2"])).is_err());
    }
}
