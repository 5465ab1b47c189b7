//! The elastica kernels for the explorer page (`web/`), as a WebAssembly module with plain
//! `extern "C"` exports (no wasm-bindgen): numbers in, a status code out, results in two
//! buffers the page reads from the module's memory.
//!
//! - `web_out_ptr()` / `web_out_len()`: the `f64` results of the last call (a `Float64Array`
//!   view of the memory at that address);
//! - `web_text_ptr()` / `web_text_len()`: UTF-8 text of the last call: a JSON object on
//!   success (numbers in Rust's round-trip form, `null` where a value is undefined or not
//!   finite), the kernel's error message otherwise.
//!
//! Every entry point returns [`OK`] (0) or [`ERR`] (1). A failed call leaves the stored rods as
//! they were, so the page keeps the last valid rod. The module is single-threaded: the state
//! (the current canonical rod with its frame, the current world rod, the last boundary-value
//! solution for warm starts) lives in a thread-local cell.
//!
//! The same functions without the buffers ([`position`], [`rod_info`], [`rod_points`], …) are
//! public for the host unit tests.
//!
//! Build: `cargo build -p elastica-wasm --release --target wasm32-unknown-unknown`
//! (`elastica explore` runs it; `bash scripts/explorer.sh` too).
use std::cell::RefCell;

use elastica::{BvpSolution, Guess, Pose, Rod, RodFrame, Stiffness, WorldRod, WorldState};
use elastica_real::Real;

/// Status: success; the text buffer holds the JSON result (if any).
pub const OK: i32 = 0;
/// Status: refused input or failed evaluation; the text buffer holds the reason.
pub const ERR: i32 = 1;

/// Values per canonical rod point of [`rod_points`]: position, d1, d2, d3.
pub const ROD_STRIDE: usize = 12;
/// Values per world rod point of [`world_points`]: position, d1, d2, d3, moment.
pub const WORLD_STRIDE: usize = 15;

/// What a boundary-value solution was solved for (warm starts only reuse a matching one).
#[derive(Clone, Copy, Debug, PartialEq)]
struct BvpKey {
    k0: f64,
    k3: f64,
    length: f64,
    base: [f64; 9],
    pinned: bool,
}

/// The current canonical rod, in the precision the page asked for.
// one value lives in the state, inline: the size difference of the variants does not matter
#[allow(clippy::large_enum_variant)]
pub enum Canonical {
    /// `f64` kernels.
    F64(RodFrame<f64>),
    /// `f32` kernels (the firmware's usual precision); results widened to `f64` exactly.
    F32(RodFrame<f32>),
}

#[derive(Default)]
struct State {
    rod: Option<Canonical>,
    world: Option<WorldRod<f64>>,
    bvp: Option<(BvpKey, BvpSolution<f64>)>,
    out: Vec<f64>,
    text: String,
}

thread_local! {
    static STATE: RefCell<State> = RefCell::new(State::default());
}

/// `x` widened to `f64` (exact).
fn wide<T: Real>(x: T) -> f64 {
    Real::to_f64(x)
}

/// A number in round-trip form, `null` when not finite (the CLI's JSON convention).
fn num(x: f64) -> String {
    if x.is_finite() {
        format!("{x:?}")
    } else {
        "null".to_string()
    }
}

fn opt(x: Option<f64>) -> String {
    x.map_or_else(|| "null".to_string(), num)
}

fn vec3(v: [f64; 3]) -> String {
    format!("[{}, {}, {}]", num(v[0]), num(v[1]), num(v[2]))
}

fn mat3(m: [[f64; 3]; 3]) -> String {
    format!("[{}, {}, {}]", vec3(m[0]), vec3(m[1]), vec3(m[2]))
}

/// r(s) of the rod (λ, tP, a) in the paper's frame: `Rod::new` then `Rod::position`, in
/// precision T (inputs rounded to T, results widened to `f64` exactly).
///
/// ```
/// let p = elastica_wasm::position::<f64>(0.3, 0.2, 1.5, 1.0).unwrap();
/// assert_eq!(p, elastica::Rod::new(0.3, 0.2, 1.5).unwrap().position(1.0).unwrap());
/// ```
pub fn position<T: Real>(lambda: f64, tp: f64, a: f64, s: f64) -> Result<[f64; 3], String> {
    let rod = Rod::new(T::c(lambda), T::c(tp), T::c(a)).map_err(|e| e.to_string())?;
    let p = rod.position(T::c(s)).map_err(|e| e.to_string())?;
    Ok(p.map(wide::<T>))
}

/// The canonical rod (λ, tP, a) with its frame (K0/K3, φE(0)), in precision T.
pub fn build_rod<T: Real>(
    lambda: f64,
    tp: f64,
    a: f64,
    k0k3: f64,
    phi_e0: f64,
) -> Result<RodFrame<T>, String> {
    let rod =
        Rod::new(T::c(lambda), T::c(tp), T::c(a)).map_err(|e| format!("out of domain: {e}"))?;
    rod.with_frame(T::c(k0k3), T::c(phi_e0))
        .map_err(|e| format!("frame: {e}"))
}

/// The JSON description of a canonical rod: parameters, roots, period, class, core helix,
/// tube, chirality, closedness (the fields of `elastica eval`'s constants and of
/// `elastica classify`).
pub fn rod_info<T: Real>(fr: &RodFrame<T>) -> String {
    let num = |x: T| num(wide(x));
    let opt = |x: Option<T>| opt(x.map(wide::<T>));
    let rod = fr.rod();
    let k = rod.constants();
    let h = rod.core_helix();
    let c = rod.chirality();
    let kind = match k.kind {
        elastica::Kind::Straight => "straight",
        elastica::Kind::Circle => "circle",
        elastica::Kind::Helix => "helix",
        elastica::Kind::Homoclinic => "homoclinic",
        elastica::Kind::General => "general",
    };
    let fc = fr.constants();
    format!(
        "{{\"lambda\":{}, \"tp\":{}, \"a\":{}, \"u1\":{}, \"u2\":{}, \"u3\":{}, \"m\":{}, \
         \"n\":{}, \"s_per\":{}, \"z_per\":{}, \"phi_per\":{}, \"a_min\":{}, \"a_low\":{}, \
         \"kind\":\"{}\", \"class\":\"{}\", \"closed\":{}, \"rho_h\":{}, \"rho_g\":{}, \
         \"c_phi\":{}, \"c_z\":{}, \"p_h\":{}, \"p_g\":{}, \"s_h\":{}, \"s_g\":{}, \"s_p\":{}, \
         \"k0k3\":{}, \"phi_e0\":{}, \"twist\":{}, \"axis\":{}, \"precision\":\"{}\"}}",
        num(k.lambda),
        num(k.tp),
        num(k.a),
        num(k.u1),
        num(k.u2),
        num(k.u3),
        num(k.m),
        num(k.n),
        opt(k.s_per),
        opt(k.z_per),
        opt(k.phi_per),
        num(k.a_min),
        num(k.a_low),
        kind,
        rod.class().as_str(),
        rod.is_closed(),
        num(h.rho_h),
        num(h.rho_g),
        num(h.c_phi),
        num(h.c_z),
        opt(h.p_h),
        opt(rod.p_g()),
        c.s_h,
        c.s_g,
        c.s_p,
        num(fc.k0k3),
        num(fc.phi_e0),
        num(fc.twist),
        k.singular.axis,
        if wide(T::EPS) < 1e-10 { "f64" } else { "f32" }
    )
}

/// The `n` arc lengths s0 + (s1 − s0) i/(n − 1), i = 0..n (s0 alone for n = 1).
fn grid(s0: f64, s1: f64, n: usize) -> impl Iterator<Item = f64> {
    let h = if n > 1 {
        (s1 - s0) / (n - 1) as f64
    } else {
        0.0
    };
    (0..n).map(move |i| if i + 1 == n { s1 } else { s0 + h * i as f64 })
}

/// `n` points of the rod on [s0, s1]: position, d1, d2, d3 ([`ROD_STRIDE`] values each), from
/// `RodFrame::position_frame`.
pub fn rod_points<T: Real>(
    fr: &RodFrame<T>,
    s0: f64,
    s1: f64,
    n: usize,
) -> Result<Vec<f64>, String> {
    let mut v = Vec::with_capacity(n * ROD_STRIDE);
    for s in grid(s0, s1, n) {
        let (p, d) = fr
            .position_frame(T::c(s))
            .map_err(|e| format!("s = {s:?}: {e}"))?;
        v.extend(p.map(wide::<T>));
        for row in d {
            v.extend(row.map(wide::<T>));
        }
    }
    Ok(v)
}

/// `n` points of the core helix r_H(s_H) on s_H ∈ [s0, s1] (eq. 5.2), 3 values each.
pub fn helix_points<T: Real>(fr: &RodFrame<T>, s0: f64, s1: f64, n: usize) -> Vec<f64> {
    let h = fr.rod().core_helix();
    grid(s0, s1, n)
        .flat_map(|s| h.point(T::c(s)).map(wide::<T>))
        .collect()
}

/// The tube envelope (eq. 5.9) on an `n` × `m` grid: s_H ∈ [s0, s1], α = 2π j/(m − 1)
/// (the seam repeated), 3 values per point, row by row in s_H. Empty where the tube is
/// degenerate (ρG = 0, or the core helix has no Frenet frame).
pub fn tube_points<T: Real>(fr: &RodFrame<T>, s0: f64, s1: f64, n: usize, m: usize) -> Vec<f64> {
    let h = fr.rod().core_helix();
    let rho_g = wide(h.rho_g);
    if rho_g.is_nan() || rho_g <= 0.0 || m < 2 {
        return Vec::new();
    }
    let mut v = Vec::with_capacity(n * m * 3);
    for s in grid(s0, s1, n) {
        for j in 0..m {
            let alpha = std::f64::consts::TAU * j as f64 / (m - 1) as f64;
            match h.tube_point(T::c(s), T::c(alpha)) {
                Some(p) => v.extend(p.map(wide::<T>)),
                None => return Vec::new(),
            }
        }
    }
    v
}

/// a_Min(λ, tP) on the grid λ ∈ [l0, l1] (`nl` values, fastest) × tP ∈ [t0, t1] (`nt`), NaN
/// where the kernel refuses (λ, tP) (too large for the precision).
pub fn domain(l0: f64, l1: f64, nl: usize, t0: f64, t1: f64, nt: usize) -> Vec<f64> {
    let mut v = Vec::with_capacity(nl * nt);
    for tp in grid(t0, t1, nt) {
        for l in grid(l0, l1, nl) {
            v.push(elastica::a_min(l, tp).unwrap_or(f64::NAN));
        }
    }
    v
}

/// A world rod from the state at its base (as `elastica ivp`: SI units, world frame).
pub fn build_world(
    k: Stiffness<f64>,
    position: [f64; 3],
    tangent: [f64; 3],
    d1: [f64; 3],
    force: [f64; 3],
    moment: [f64; 3],
) -> Result<WorldRod<f64>, String> {
    WorldRod::from_state(k, position, tangent, Some(d1), force, moment).map_err(|e| e.to_string())
}

fn state_json(s: &WorldState<f64>) -> String {
    format!(
        "{{\"position\":{}, \"frame\":{}, \"force\":{}, \"moment\":{}}}",
        vec3(s.position),
        mat3(s.frame),
        vec3(s.force),
        vec3(s.moment)
    )
}

/// The JSON description of a world rod: canonical (λ, tP, a), μ̃, s*, and its state at σ = 0.
pub fn world_info(w: &WorldRod<f64>) -> Result<String, String> {
    let p = w.params();
    let base = w.state(0.0).map_err(|e| e.to_string())?;
    Ok(format!(
        "{{\"lambda\":{}, \"tp\":{}, \"a\":{}, \"unit_length\":{}, \"s_offset\":{}, \
         \"force_free\":{}, \"base\":{}}}",
        opt(p.map(|x| x.0)),
        opt(p.map(|x| x.1)),
        opt(p.map(|x| x.2)),
        opt(w.unit_length()),
        opt(w.s_offset()),
        p.is_none(),
        state_json(&base)
    ))
}

/// `n` states of a world rod on σ ∈ [0, length]: position, d1, d2, d3, moment
/// ([`WORLD_STRIDE`] values each).
pub fn world_points(w: &WorldRod<f64>, length: f64, n: usize) -> Result<Vec<f64>, String> {
    let mut v = Vec::with_capacity(n * WORLD_STRIDE);
    for s in grid(0.0, length, n) {
        let st = w.state(s).map_err(|e| format!("sigma = {s:?}: {e}"))?;
        v.extend_from_slice(&st.position);
        for row in st.frame {
            v.extend_from_slice(&row);
        }
        v.extend_from_slice(&st.moment);
    }
    Ok(v)
}

/// The JSON description of a boundary-value solution (loads at both ends, residual, counts,
/// stability) and whether it was warm-started.
pub fn bvp_info(s: &BvpSolution<f64>, warm: bool) -> String {
    let stable = match s.stable {
        Some(b) => b.to_string(),
        None => "null".to_string(),
    };
    format!(
        "{{\"base_force\":{}, \"base_moment\":{}, \"tip_force\":{}, \"tip_moment\":{}, \
         \"residual\":{}, \"iterations\":{}, \"evaluations\":{}, \"stable\":{}, \"warm\":{}}}",
        vec3(s.base.force),
        vec3(s.base.moment),
        vec3(s.tip.force),
        vec3(s.tip.moment),
        num(s.residual),
        s.iterations,
        s.evaluations,
        stable,
        warm
    )
}

/// Solve the clamped (or, `pinned`, clamped–pinned) problem; warm-started from `last` when it
/// was solved for the same stiffness, length, base and kind, and from no guess otherwise (or
/// when the warm start fails). Returns the solution and whether the warm start was used.
pub fn solve_bvp(
    k: Stiffness<f64>,
    length: f64,
    base: Pose<f64>,
    tip: Pose<f64>,
    pinned: bool,
    last: Option<&BvpSolution<f64>>,
) -> Result<(BvpSolution<f64>, bool), String> {
    let solve = |g: Guess<'_, f64>| {
        if pinned {
            WorldRod::pinned(k, length, base, tip.position, g)
        } else {
            WorldRod::clamped(k, length, base, tip, g)
        }
    };
    if let Some(prev) = last {
        if let Ok(s) = solve(Guess::Warm(prev)) {
            return Ok((s, true));
        }
    }
    solve(Guess::None)
        .map(|s| (s, false))
        .map_err(|e| e.to_string())
}

fn v3(x: f64, y: f64, z: f64) -> [f64; 3] {
    [x, y, z]
}

/// Run `f` on the state; its `Ok(text)` or `Err(message)` goes to the text buffer.
fn call(f: impl FnOnce(&mut State) -> Result<String, String>) -> i32 {
    STATE.with(|c| {
        let mut st = c.borrow_mut();
        match f(&mut st) {
            Ok(t) => {
                st.text = t;
                OK
            }
            Err(e) => {
                st.text = e;
                ERR
            }
        }
    })
}

fn set_out(st: &mut State, v: Vec<f64>) {
    st.out = v;
}

fn count(n: u32) -> usize {
    // the page asks for at most a few thousand points; cap what one call may allocate
    (n as usize).min(1 << 20)
}

/// r(s) of the rod (λ, tP, a) in precision `T` into the result buffer (3 values; the status of
/// [`call`]).
fn position_out<T: Real>(lambda: f64, tp: f64, a: f64, s: f64) -> i32 {
    call(|st| {
        let p = position::<T>(lambda, tp, a, s)?;
        set_out(st, p.to_vec());
        Ok(String::new())
    })
}

/// The entry points of the WebAssembly module (names prefixed `web_` so that the host build of
/// the cdylib cannot collide with C library symbols).
#[allow(unsafe_code)] // `#[no_mangle]` only: no unsafe block in this module
pub mod exports {
    use super::*;

    /// The exports `$ptr` and `$len`: the address and the length of the state's buffer `$field`.
    macro_rules! buffer_exports {
        ($(#[$ptr_doc:meta])* $ptr:ident, $(#[$len_doc:meta])* $len:ident: $field:ident) => {
            $(#[$ptr_doc])*
            #[no_mangle]
            pub extern "C" fn $ptr() -> usize {
                STATE.with(|c| c.borrow().$field.as_ptr() as usize)
            }

            $(#[$len_doc])*
            #[no_mangle]
            pub extern "C" fn $len() -> usize {
                STATE.with(|c| c.borrow().$field.len())
            }
        };
    }

    buffer_exports!(
        /// Address of the `f64` result buffer.
        web_out_ptr,
        /// Length of the `f64` result buffer (in `f64`s).
        web_out_len: out
    );
    buffer_exports!(
        /// Address of the UTF-8 text buffer.
        web_text_ptr,
        /// Length of the text buffer (bytes).
        web_text_len: text
    );

    /// r(s) of the rod (λ, tP, a) into the result buffer (3 values); the stored rods are not
    /// touched.
    #[no_mangle]
    pub extern "C" fn web_position(lambda: f64, tp: f64, a: f64, s: f64) -> i32 {
        position_out::<f64>(lambda, tp, a, s)
    }

    /// [`web_position`] with the `f32` kernels (inputs rounded to `f32`, results widened).
    #[no_mangle]
    pub extern "C" fn web_position_f32(lambda: f64, tp: f64, a: f64, s: f64) -> i32 {
        position_out::<f32>(lambda, tp, a, s)
    }

    /// a_Min(λ, tP), NaN where the kernel refuses (λ, tP).
    #[no_mangle]
    pub extern "C" fn web_a_min(lambda: f64, tp: f64) -> f64 {
        elastica::a_min(lambda, tp).unwrap_or(f64::NAN)
    }

    /// a_Low(λ, tP) (eq. 3.6), NaN where the kernel refuses (λ, tP).
    #[no_mangle]
    pub extern "C" fn web_a_low(lambda: f64, tp: f64) -> f64 {
        elastica::a_low(lambda, tp).unwrap_or(f64::NAN)
    }

    /// Make (λ, tP, a) with frame (K0/K3, φE(0)) the current canonical rod, with the `f32`
    /// kernels when `f32` ≠ 0; text: its JSON description ([`rod_info`]). On error the
    /// previous rod stays.
    #[no_mangle]
    pub extern "C" fn web_rod(
        lambda: f64,
        tp: f64,
        a: f64,
        k0k3: f64,
        phi_e0: f64,
        f32: u32,
    ) -> i32 {
        call(|st| {
            let (rod, info) = if f32 != 0 {
                let fr = build_rod::<f32>(lambda, tp, a, k0k3, phi_e0)?;
                let info = rod_info(&fr);
                (Canonical::F32(fr), info)
            } else {
                let fr = build_rod::<f64>(lambda, tp, a, k0k3, phi_e0)?;
                let info = rod_info(&fr);
                (Canonical::F64(fr), info)
            };
            st.rod = Some(rod);
            Ok(info)
        })
    }

    /// [`rod_points`] of the current canonical rod.
    #[no_mangle]
    pub extern "C" fn web_rod_points(s0: f64, s1: f64, n: u32) -> i32 {
        call(|st| {
            let v = match st.rod.as_ref().ok_or("no rod")? {
                Canonical::F64(fr) => rod_points(fr, s0, s1, count(n))?,
                Canonical::F32(fr) => rod_points(fr, s0, s1, count(n))?,
            };
            set_out(st, v);
            Ok(String::new())
        })
    }

    /// [`helix_points`] of the current canonical rod.
    #[no_mangle]
    pub extern "C" fn web_helix_points(s0: f64, s1: f64, n: u32) -> i32 {
        call(|st| {
            let v = match st.rod.as_ref().ok_or("no rod")? {
                Canonical::F64(fr) => helix_points(fr, s0, s1, count(n)),
                Canonical::F32(fr) => helix_points(fr, s0, s1, count(n)),
            };
            set_out(st, v);
            Ok(String::new())
        })
    }

    /// [`tube_points`] of the current canonical rod.
    #[no_mangle]
    pub extern "C" fn web_tube_points(s0: f64, s1: f64, n: u32, m: u32) -> i32 {
        call(|st| {
            let (n, m) = (count(n), count(m).min(256));
            let v = match st.rod.as_ref().ok_or("no rod")? {
                Canonical::F64(fr) => tube_points(fr, s0, s1, n, m),
                Canonical::F32(fr) => tube_points(fr, s0, s1, n, m),
            };
            set_out(st, v);
            Ok(String::new())
        })
    }

    /// [`domain`]: a_Min over a (λ, tP) grid.
    #[no_mangle]
    pub extern "C" fn web_domain(l0: f64, l1: f64, nl: u32, t0: f64, t1: f64, nt: u32) -> i32 {
        call(|st| {
            let (nl, nt) = (count(nl).min(1024), count(nt).min(1024));
            set_out(st, domain(l0, l1, nl, t0, t1, nt));
            Ok(String::new())
        })
    }

    /// Make the rod with the given base state the current world rod (as `elastica ivp`);
    /// text: [`world_info`].
    #[no_mangle]
    pub extern "C" fn web_world(
        k0: f64,
        k3: f64,
        px: f64,
        py: f64,
        pz: f64,
        tx: f64,
        ty: f64,
        tz: f64,
        dx: f64,
        dy: f64,
        dz: f64,
        fx: f64,
        fy: f64,
        fz: f64,
        mx: f64,
        my: f64,
        mz: f64,
    ) -> i32 {
        call(|st| {
            let w = build_world(
                Stiffness { k0, k3 },
                v3(px, py, pz),
                v3(tx, ty, tz),
                v3(dx, dy, dz),
                v3(fx, fy, fz),
                v3(mx, my, mz),
            )?;
            let info = world_info(&w)?;
            st.world = Some(w);
            Ok(info)
        })
    }

    /// [`world_points`] of the current world rod on [0, length].
    #[no_mangle]
    pub extern "C" fn web_world_points(length: f64, n: u32) -> i32 {
        call(|st| {
            let w = st.world.as_ref().ok_or("no world rod")?;
            let v = world_points(w, length, count(n))?;
            set_out(st, v);
            Ok(String::new())
        })
    }

    /// Solve the boundary-value problem (base pose, tip pose or, `pinned` ≠ 0, tip position)
    /// with warm starts from the last solution of the same problem ([`solve_bvp`]); the
    /// solution's rod becomes the current world rod. Text: [`bvp_info`] and [`world_info`]
    /// as `{"bvp": …, "world": …}`.
    #[no_mangle]
    pub extern "C" fn web_bvp(
        k0: f64,
        k3: f64,
        length: f64,
        bpx: f64,
        bpy: f64,
        bpz: f64,
        btx: f64,
        bty: f64,
        btz: f64,
        bdx: f64,
        bdy: f64,
        bdz: f64,
        tpx: f64,
        tpy: f64,
        tpz: f64,
        ttx: f64,
        tty: f64,
        ttz: f64,
        tdx: f64,
        tdy: f64,
        tdz: f64,
        pinned: u32,
    ) -> i32 {
        call(|st| {
            let k = Stiffness { k0, k3 };
            let base = Pose {
                position: v3(bpx, bpy, bpz),
                tangent: v3(btx, bty, btz),
                d1: v3(bdx, bdy, bdz),
            };
            let tip = Pose {
                position: v3(tpx, tpy, tpz),
                tangent: v3(ttx, tty, ttz),
                d1: v3(tdx, tdy, tdz),
            };
            let key = BvpKey {
                k0,
                k3,
                length,
                base: [bpx, bpy, bpz, btx, bty, btz, bdx, bdy, bdz],
                pinned: pinned != 0,
            };
            let last = match &st.bvp {
                Some((k, s)) if *k == key => Some(s),
                _ => None,
            };
            let (s, warm) = solve_bvp(k, length, base, tip, key.pinned, last)?;
            let text = format!(
                "{{\"bvp\":{}, \"world\":{}}}",
                bvp_info(&s, warm),
                world_info(&s.rod)?
            );
            st.world = Some(s.rod);
            st.bvp = Some((key, s));
            Ok(text)
        })
    }

    /// Forget the last boundary-value solution (the next solve starts from no guess).
    #[no_mangle]
    pub extern "C" fn web_bvp_reset() {
        STATE.with(|c| c.borrow_mut().bvp = None);
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::exports::*;
    use super::*;

    fn text() -> String {
        STATE.with(|c| c.borrow().text.clone())
    }

    fn out() -> Vec<f64> {
        STATE.with(|c| c.borrow().out.clone())
    }

    #[test]
    fn out_of_domain_keeps_the_last_rod() {
        assert_eq!(web_rod(0.3, 0.2, 1.5, 1.0, 0.0, 0), OK);
        let info = text();
        assert!(info.contains("\"class\":\"general\""), "{info}");
        assert_eq!(web_rod_points(0.0, 1.0, 3), OK);
        let before = out();
        assert_eq!(before.len(), 3 * ROD_STRIDE);
        let a_min = web_a_min(0.3, 0.2);
        assert_eq!(web_rod(0.3, 0.2, a_min - 0.1, 1.0, 0.0, 0), ERR);
        assert!(text().starts_with("out of domain"), "{}", text());
        assert_eq!(web_rod_points(0.0, 1.0, 3), OK);
        assert_eq!(out(), before);
        assert_eq!(web_position(f64::NAN, 0.2, 1.5, 0.0), ERR);
    }

    #[test]
    fn position_is_the_kernels() {
        assert_eq!(web_position(0.3, 0.2, 1.5, 10.0), OK);
        let p = Rod::new(0.3f64, 0.2, 1.5).unwrap().position(10.0).unwrap();
        assert_eq!(out(), p.to_vec());
        // the frame's position is the rod's
        let fr = build_rod::<f64>(0.3, 0.2, 1.5, 1.0, 0.0).unwrap();
        let v = rod_points(&fr, 10.0, 10.0, 1).unwrap();
        assert_eq!(v[..3], p);
        // f32: the f32 kernels' bits, widened
        assert_eq!(web_position_f32(0.3, 0.2, 1.5, 10.0), OK);
        let p = Rod::new(0.3f32, 0.2, 1.5).unwrap().position(10.0).unwrap();
        assert_eq!(out(), p.map(f64::from).to_vec());
        assert_eq!(web_rod(0.3, 0.2, 1.5, 1.0, 0.0, 1), OK);
        assert!(text().contains("\"precision\":\"f32\""), "{}", text());
        assert_eq!(web_rod_points(10.0, 10.0, 1), OK);
        assert_eq!(out()[..3], p.map(f64::from));
    }

    #[test]
    fn no_nan_in_outputs() {
        // straight rod, helix, homoclinic: the info has null, never NaN
        for (l, t, a) in [(3.0, 3.0, 2.0), (0.5, 0.5, 2.0), (1.0, 1.0, 1.0)] {
            let fr = build_rod::<f64>(l, t, a, 1.0, 0.0).unwrap();
            let info = rod_info(&fr);
            assert!(!info.contains("NaN") && !info.contains("inf"), "{info}");
            let v = rod_points(&fr, 0.0, 5.0, 16).unwrap();
            assert!(v.iter().all(|x| x.is_finite()));
            assert!(helix_points(&fr, 0.0, 5.0, 16)
                .iter()
                .all(|x| x.is_finite()));
            assert!(tube_points(&fr, 0.0, 5.0, 4, 5)
                .iter()
                .all(|x| x.is_finite()));
            let fr = build_rod::<f32>(l, t, a, 1.0, 0.0).unwrap();
            let info = rod_info(&fr);
            assert!(!info.contains("NaN") && !info.contains("inf"), "{info}");
            assert!(rod_points(&fr, 0.0, 5.0, 16)
                .unwrap()
                .iter()
                .all(|x| x.is_finite()));
        }
        let d = domain(-3.0, 3.0, 7, -3.0, 3.0, 5);
        assert_eq!(d.len(), 35);
        assert!(d.iter().all(|x| x.is_finite()));
    }

    #[test]
    fn world_and_bvp() {
        let r = web_world(
            0.02, 0.015, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.05, 0.0, -0.2, 0.0, 0.012,
            0.001,
        );
        assert_eq!(r, OK, "{}", text());
        assert!(text().contains("\"force_free\":false"));
        assert_eq!(web_world_points(0.3, 4), OK);
        assert_eq!(out().len(), 4 * WORLD_STRIDE);
        let solve = |x: f64| {
            web_bvp(
                0.02, 0.015, 0.3, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, x, 0.0, 0.25, 1.0,
                0.0, 0.0, 0.0, 0.0, -1.0, 0,
            )
        };
        assert_eq!(solve(0.1), OK, "{}", text());
        assert!(text().contains("\"warm\":false"), "{}", text());
        assert_eq!(solve(0.103), OK, "{}", text());
        assert!(text().contains("\"warm\":true"), "{}", text());
        assert_eq!(web_world_points(0.3, 2), OK);
        let o = out();
        assert!((o[WORLD_STRIDE] - 0.103).abs() < 1e-9, "{o:?}");
        // unreachable: error, the last solution stays
        assert_eq!(solve(1.0), ERR);
        assert!(text().contains("unreachable"), "{}", text());
        assert_eq!(web_world_points(0.3, 2), OK);
        assert_eq!(out(), o);
    }
}
