//! No-panic proof: every public kernel entry point, instantiated for f32 and f64 with inputs the
//! optimizer cannot see through (`black_box`), linked into a Cortex-M image whose panic handler
//! calls an undefined symbol. If any panic path survives optimization, linking fails with
//! `undefined symbol: __elastica_panic_path_survived`.
//!
//! Built by `scripts/test.sh` for thumbv7em-none-eabihf and thumbv6m-none-eabi, at opt-level
//! "s" (`release`) and 3 (`release-o3`), and for thumbv7em at "z" (`release-z`):
//!
//! ```text
//! cd host-tests/firmware && cargo build --release --bin no-panic
//! cd host-tests/firmware && cargo build --profile release-o3 --bin no-panic --target thumbv6m-none-eabi
//! ```
//!
//! Nothing can be left out: `host-tests/tests/no_panic_coverage.rs` lists the public functions,
//! methods and trait methods of every kernel crate from their sources and fails when one is not
//! called here. Calls are written as paths, `Type::method(&x, …)` for methods (method-call
//! syntax does not count there, so that `Rod::position` and `WorldRod::position` are told
//! apart), one `keep!(…)` per entry point.
//!
//! Add a section: a `fn name<T: Real>()` with one `keep!` line per entry point, and its name in
//! the `sections!` list of `main`.
//!
//! Find the culprit: build with `cargo rustc --release --bin no-panic -- -C
//! link-arg=--print-map` or temporarily define the symbol, then `arm-none-eabi-objdump -d` for
//! callers of `core::panicking::*`; or bisect by commenting out `keep!` lines.
//!
//! The FFI entry points (kernels/ffi) are in their own section at the end.
#![no_std]
#![no_main]

use core::hint::black_box;
use cortex_m_rt::entry;
use elastica_real::Real;

// The panic handler is elastica-ffi's (feature `link-check`, Cargo.toml): this image links the
// FFI entry points (section at the end), whose static library needs a handler of its own, and
// an image has one. It calls the undefined `__elastica_panic_path_survived`, as this file's
// handler did before the FFI crate existed.
use elastica_ffi as _;

/// Keep each value: the optimizer must compute it (with every panic path on the way).
macro_rules! keep {
    ($($e:expr),+ $(,)?) => {
        $( let _ = black_box($e); )+
    };
}

/// An input the optimizer cannot see through.
fn opaque<T: Real>(x: f64) -> T {
    black_box(T::c(x))
}

/// The float trait: every math method (they call libm, which must not panic either).
fn real<T: Real>() {
    let (x, y, z) = (opaque::<T>(0.3), opaque::<T>(0.7), opaque::<T>(1.9));
    let i = black_box(3i32);
    keep!(
        <T as Real>::c(black_box(0.1)),
        <T as Real>::from_f32(black_box(0.1f32)),
        Real::to_f64(x),
        Real::to_i32_sat(x),
        <T as Real>::from_i32(i)
    );
    keep!(
        Real::sqrt(x),
        Real::cbrt(x),
        Real::sin(x),
        Real::cos(x),
        Real::sin_cos(x)
    );
    keep!(elastica_real::sin_cos_half_pi(x));
    keep!(
        Real::tan(x),
        Real::asin(x),
        Real::acos(x),
        Real::atan(x),
        Real::atan2(x, y)
    );
    keep!(Real::exp(x), Real::exp_m1(x), Real::ln(z), Real::ln_1p(x));
    keep!(
        Real::sinh(x),
        Real::cosh(x),
        Real::tanh(x),
        Real::asinh(x),
        Real::atanh(x)
    );
    keep!(
        Real::hypot(x, y),
        Real::mul_add(x, y, z),
        Real::copysign(x, y)
    );
    keep!(Real::scalbn(x, i), Real::frexp(x), Real::rint(z));
    keep!(
        Real::two_prod(x, y),
        Real::two_prod_in(x, y),
        Real::two_sum(x, y),
        Real::split(x)
    );
}

/// The double-word type of `elastica_real` (re-exported by polyroots for `cubic_roots_dd`).
fn real_dd<T: Real>() {
    use elastica_real::Dd;
    let (x, y, z) = (opaque::<T>(0.3), opaque::<T>(0.7), opaque::<T>(-1.9));
    let (d, e) = (Dd::prod(x, y), Dd::sum(z, y));
    let (f, g) = (Dd::renorm(y, z), Dd::from_sqrt(y));
    keep!(
        Dd::<T>::frac_pi_2(),
        Dd::new(x),
        Dd::t(d),
        Dd::is_zero(e),
        Dd::abs_t(e)
    );
    keep!(Dd::neg(d), Dd::scale(d, z), Dd::scalbn(d, black_box(-3)));
    keep!(
        Dd::add(d, e),
        Dd::sub(d, f),
        Dd::add_accurate(d, e),
        Dd::sub_accurate(f, g)
    );
    keep!(
        Dd::add_t(d, z),
        Dd::mul(d, e),
        Dd::mul_in(d, f),
        Dd::mul_t(d, z),
        Dd::div(d, e)
    );
    keep!(Dd::sqrt(d), Dd::sqrt_in(g), Dd::sqrt_t(d));
}

/// The pure-f32 trigonometry behind `<f32 as Real>` (every build), called directly too.
fn real_small() {
    use elastica_real::trig_f32;
    let x = opaque::<f32>(1e6);
    keep!(
        trig_f32::sincosf(x),
        trig_f32::sinf(x),
        trig_f32::cosf(x),
        trig_f32::tanf(x)
    );
}

/// Elliptic integrals, Carlson forms, Jacobi functions, and the raw kernels.
fn elliptic<T: Real>() {
    use elastica_elliptic as el;
    use elastica_elliptic::JacobiParam;
    let (x, y, z, p) = (
        opaque::<T>(0.3),
        opaque::<T>(0.7),
        opaque::<T>(1.9),
        opaque::<T>(-0.4),
    );
    keep!(el::agm(x, y));
    keep!(el::carlson_rf(x, y, z), el::carlson_rd(x, y, z));
    keep!(el::carlson_rj(x, y, z, p), el::carlson_rc(x, p));
    keep!(
        el::ellip_k(x),
        el::ellip_k_mc(y),
        el::ellip_e(x),
        el::ellip_e_mc(y)
    );
    keep!(el::ellip_pi(p, x), el::ellip_pi_c(p, y, y));
    keep!(el::ellip_f(z, x), el::ellip_f_mc(z, y));
    keep!(el::ellip_einc(z, x), el::ellip_einc_mc(z, y));
    keep!(el::ellip_piinc(p, z, x), el::ellip_piinc_c(p, y, z, y));
    keep!(el::jacobi_am(z, x), el::jacobi_epsilon(z, x));
    keep!(el::jacobi_sncndn(z, x), el::jacobi_sncndn_mc(z, y));
    if let Ok(j) = JacobiParam::new(y) {
        keep!(
            JacobiParam::sncndn(&j, z),
            JacobiParam::am(&j, z),
            JacobiParam::epsilon(&j, z)
        );
        keep!(JacobiParam::m(&j), JacobiParam::mc(&j));
        keep!(JacobiParam::quarter_period(&j), JacobiParam::ellip_e(&j));
    }
    keep!(JacobiParam::from_m(x));
    keep!(el::raw::jacobi_sncndn_mc(z, y));
    keep!(el::raw::carlson_rf(x, y, z), el::raw::carlson_rd(x, y, z));
    keep!(el::raw::carlson_rj(x, y, z, p), el::raw::carlson_rc(x, y));
    // the fused rod kernels (c = |cn|, Δ = dn, any p: outside their fast domain they fall back
    // to the general kernels)
}

/// Polynomial roots and the double-word coefficients of `cubic_roots_dd`.
fn polyroots<T: Real>() {
    use elastica_polyroots as pr;
    use elastica_polyroots::{CubicRoots, Dd, QuarticRoots, Roots};
    let (x, y, z, p) = (
        opaque::<T>(0.3),
        opaque::<T>(0.7),
        opaque::<T>(1.9),
        opaque::<T>(-0.4),
    );
    keep!(
        pr::quadratic_roots(x, y, p),
        pr::cubic_discriminant(x, y, z, p)
    );
    if let Ok(r) = pr::cubic_roots(x, y, z, p) {
        keep!(
            Roots::as_slice(&r).first().copied(),
            Roots::len(&r),
            Roots::is_empty(&r)
        );
    }
    keep!(pr::quartic_roots(x, y, z, p, y));
    if let Ok(r) = pr::cubic_roots_with_gaps(x, y, z, p) {
        keep!(CubicRoots::gaps(&r).first().copied());
    }
    let d = Dd::prod(x, y);
    let e = Dd::sum(z, p);
    let c = [Dd::new(x), Dd::renorm(y, p), d, e];
    if let Ok(r) = pr::cubic_roots_dd(c) {
        keep!(CubicRoots::gaps(&r).last().copied());
    }
    if let Ok(q) = pr::quartic_roots_complex(x, y, z, p, y) {
        keep!(QuarticRoots::complex_pairs(&q).first().copied());
    }
}

/// Domain, parameter constructors, rod constructors and evaluation.
fn rod<T: elastica::GlamReal>() {
    use elastica::{Rod, Want};
    let (l, t, a, s) = (
        opaque::<T>(0.3),
        opaque::<T>(0.2),
        opaque::<T>(1.5),
        opaque::<T>(7.25),
    );
    let one = opaque::<T>(1.0);
    keep!(
        elastica::param_limit::<T>(),
        elastica::a_min(l, t),
        elastica::a_low(l, t)
    );
    keep!(
        elastica::z_params(l, t, a, one, -one),
        elastica::helix_params(a, l, one)
    );
    keep!(
        elastica::envelope_params(a, l, a),
        elastica::roots_params(-l, t, a)
    );
    keep!(
        Rod::from_roots(-l, t, a, black_box(0)),
        Rod::from_z(l, t, a, one, -one)
    );
    keep!(
        Rod::from_helix(l, t, one),
        Rod::from_envelope(a, l, a, black_box(1))
    );
    let Ok(rod) = Rod::new(l, t, a) else {
        return;
    };
    keep!(
        Rod::params(&rod),
        Rod::roots(&rod),
        Rod::singular(&rod),
        Rod::kind(&rod)
    );
    keep!(Rod::constants(&rod), Rod::phase(&rod, s));
    keep!(
        Rod::sample(&rod, s, Want::ALL),
        Rod::position(&rod, s),
        Rod::cylindrical(&rod, s)
    );
    keep!(Rod::tangent(&rod, s), Rod::curvature(&rod, s));
    keep!(Rod::position_vec(&rod, s), Rod::tangent_vec(&rod, s));
    let ss = [s, l, t, a];
    let mut out = [[T::ZERO; 3]; 4];
    keep!(Rod::positions_grid(&rod, s, l, &mut out), out);
    keep!(Rod::positions_into(&rod, &ss, &mut out), out);
    keep!(Rod::positions_grid_vec::<4>(&rod, s, l, black_box(3)));
    if let Ok(p) = Rod::sample(&rod, s, Want::POSITION) {
        let mut ps = [p; 4];
        keep!(Rod::samples_into(&rod, &ss, Want::TANGENT, &mut ps), ps);
    }
}

/// Frames, ζ, loading and the glam forms.
fn frame<T: elastica::GlamReal>() {
    use elastica::{FrameWant, Rod, RodFrame, Units};
    let (l, t, a, s) = (
        opaque::<T>(0.3),
        opaque::<T>(0.2),
        opaque::<T>(1.5),
        opaque::<T>(7.25),
    );
    if let Some(u) = Units::new(a, l) {
        keep!(
            Units::mu(&u),
            Units::length(&u, s),
            Units::arc_from(&u, s),
            Units::moment(&u, t)
        );
        keep!(
            Units::force(&u, t),
            Units::per_length(&u, a),
            Units::lambda(&u, l)
        );
        keep!(Units::energy_density(&u, l));
    }
    let Ok(rod) = Rod::new(l, t, a) else {
        return;
    };
    let Ok(fr) = Rod::with_frame(&rod, opaque(1.3), l) else {
        return;
    };
    keep!(
        RodFrame::rod(&fr).params(),
        RodFrame::k0k3(&fr),
        RodFrame::constants(&fr)
    );
    keep!(RodFrame::orientation(&fr, s), RodFrame::zeta(&fr, s));
    if let Ok(ph) = Rod::phase(&rod, t) {
        keep!(
            RodFrame::orientation_phase(&fr, t, &ph),
            RodFrame::zeta_phase(&fr, &ph)
        );
    }
    if let Ok(o) = RodFrame::orientation(&fr, l) {
        let ss = [s, l];
        let mut os = [o; 2];
        keep!(RodFrame::orientations_into(&fr, &ss, &mut os), os);
    }
    keep!(RodFrame::frame_mat3(&fr, s), RodFrame::frame_quat(&fr, s));
    keep!(RodFrame::frame(&fr, s), RodFrame::position_frame(&fr, t));
    keep!(RodFrame::hamiltonian(&fr), RodFrame::twist(&fr));
    keep!(
        RodFrame::curvature(&fr, s),
        RodFrame::torsion(&fr, s),
        RodFrame::loading(&fr, s)
    );
    keep!(RodFrame::sample(&fr, s, FrameWant::ALL));
    keep!(RodFrame::darboux_from(&fr, [l, t, a], [t, l, a]));
    use elastica::GlamReal;
    let rows = [[l, t, a], [t, a, l], [a, l, t]];
    keep!(
        <T as GlamReal>::vec3([l, t, a]),
        <T as GlamReal>::mat3_cols(rows)
    );
    keep!(<T as GlamReal>::quat_from_rows(rows));
}

/// Geometry, classification, closed shapes, envelope solvers.
fn geometry<T: Real>() {
    use elastica::{Class, CoreHelix, Rod};
    let (l, t, a, s) = (
        opaque::<T>(0.3),
        opaque::<T>(0.2),
        opaque::<T>(1.5),
        opaque::<T>(7.25),
    );
    let one = opaque::<T>(1.0);
    keep!(
        Rod::closed(opaque(0.5), a, one, -one),
        elastica::closed_a(l, t, a, a + a)
    );
    keep!(
        elastica::closed_z3_range(opaque::<T>(0.4)),
        elastica::axis_cphi_line(l)
    );
    keep!(elastica::envelope_asymptote(a, l, black_box(3), a, a + a));
    keep!(
        elastica::envelope_p_h(a, l, a, black_box(3)),
        elastica::helix_of(l, t)
    );
    keep!(elastica::bisect(|x| Some(x * x - a), T::ZERO, a + T::ONE));
    let Ok(rod) = Rod::new(l, t, a) else {
        return;
    };
    let h = Rod::core_helix(&rod);
    keep!(
        CoreHelix::speed(&h),
        CoreHelix::point(&h, s),
        CoreHelix::frenet(&h, s)
    );
    keep!(CoreHelix::tube_point(&h, s, l));
    keep!(
        Class::as_str(Rod::class(&rod)),
        Rod::chirality(&rod),
        Rod::frontiers(&rod)
    );
    keep!(Rod::p_g(&rod), Rod::s_h_perp(&rod, s), Rod::phi_f(&rod, s));
    keep!(Rod::core_frame_coords(&rod, s), Rod::is_closed(&rod));
    keep!(
        Rod::winding(&rod, black_box(16)),
        Rod::closing_k0k3(&rod, black_box(3), black_box(2))
    );
}

/// Rods between two poses: the boundary-value solvers (clamped, pinned; cold, warm, paths).
fn bvp<T: Real>() {
    use elastica::{BvpOptions, Guess, Pose, Stiffness, WorldRod};
    let k = Stiffness {
        k0: opaque::<T>(1.0),
        k3: opaque::<T>(0.8),
    };
    let len = opaque::<T>(1.0);
    let base = Pose {
        position: [T::ZERO; 3],
        tangent: [T::ZERO, T::ZERO, opaque::<T>(1.0)],
        d1: [opaque::<T>(1.0), T::ZERO, T::ZERO],
    };
    let tip = Pose {
        position: [opaque::<T>(0.4), T::ZERO, opaque::<T>(0.5)],
        tangent: [opaque::<T>(1.0), T::ZERO, T::ZERO],
        d1: [T::ZERO, T::ZERO, opaque::<T>(-1.0)],
    };
    let o = BvpOptions::default();
    let tip2 = Pose {
        position: [opaque::<T>(0.41), T::ZERO, opaque::<T>(0.5)],
        ..tip
    };
    if let Ok(s) = WorldRod::clamped(k, len, base, tip, Guess::None) {
        keep!(WorldRod::clamped_with(
            k,
            len,
            base,
            tip2,
            Guess::Warm(&s),
            &o
        ));
        let mut out = [None; 2];
        keep!(
            WorldRod::clamped_path(k, len, base, &[tip, tip2], Guess::Warm(&s), &o, &mut out),
            out
        );
    }
    let p1 = [opaque::<T>(0.3), T::ZERO, opaque::<T>(0.8)];
    if let Ok(s) = WorldRod::pinned(k, len, base, p1, Guess::None) {
        keep!(WorldRod::pinned_with(
            k,
            len,
            base,
            p1,
            Guess::Loads(s.base),
            &o
        ));
        let mut out = [None; 1];
        keep!(
            WorldRod::pinned_path(k, len, base, &[p1], Guess::Warm(&s), &o, &mut out),
            out
        );
    }
}

/// Rods in the world: the initial-value constructor (elastic, straight and force-free paths)
/// and every evaluation.
fn world<T: Real>() {
    use elastica::{Stiffness, WorldRod};
    let k = Stiffness {
        k0: opaque::<T>(1.3),
        k3: opaque::<T>(0.9),
    };
    let s = opaque::<T>(0.75);
    let r0 = [opaque(0.1), T::ZERO, opaque(-0.2)];
    let t = [opaque(0.6), T::ZERO, opaque(0.8)];
    let d1 = Some([opaque(0.8), T::ZERO, opaque(-0.6)]);
    let f = [opaque(0.3), opaque(-0.4), opaque(1.1)];
    let m = [opaque(0.2), opaque(0.5), opaque(-0.1)];
    let z = [opaque::<T>(0.0); 3];
    for (ff, dd) in [(f, d1), (z, None), (f, None)] {
        if let Ok(rod) = WorldRod::from_state(k, r0, t, dd, ff, m) {
            keep!(
                WorldRod::params(&rod),
                WorldRod::unit_length(&rod),
                WorldRod::s_offset(&rod)
            );
            keep!(WorldRod::position(&rod, s), WorldRod::tangent(&rod, s));
            keep!(WorldRod::frame(&rod, s), WorldRod::state(&rod, s));
        }
    }
}

/// Calls each section for f32 and f64.
macro_rules! sections {
    ($($name:ident),+ $(,)?) => {
        $( $name::<f32>(); $name::<f64>(); )+
    };
}

// ---- FFI entry points (kernels/ffi, the C ABI) ------------------------------------------------
// Every `#[no_mangle]` function of elastica-ffi, f64 and f32, through its C signature (raw
// pointers, status codes), with opaque inputs.

/// `fn $name() -> $t`: every FFI entry point (`kernels/ffi`) of precision `$t` (`_f64`: `double`,
/// `_f32`: `float`), with opaque inputs and out-pointers. `paste!` writes `[<elastica_agm_ $t>]`
/// as `elastica_agm_f64` (or `_f32`), so both halves are one list and cannot drift apart.
macro_rules! exercise_ffi {
    ($name:ident, $t:ident) => {
        paste::paste! {
            fn $name() -> $t {
                use core::mem::MaybeUninit;
                use elastica_ffi::*;
                let x = black_box::<$t>(0.3);
                let y = black_box::<$t>(0.7);
                let z = black_box::<$t>(1.9);
                let p = black_box::<$t>(-0.4);
                let mut acc: $t = 0.0;
                let mut st = 0i32;
                let mut v: $t = 0.0;
                let o = black_box(&mut v as *mut $t);
                let mut sc = |s: elastica_status| st += s as i32;
                sc([<elastica_agm_ $t>](x, y, o));
                sc([<elastica_ellipk_ $t>](x, o));
                sc([<elastica_ellipk_mc_ $t>](y, o));
                sc([<elastica_ellipe_ $t>](x, o));
                sc([<elastica_ellipe_mc_ $t>](y, o));
                sc([<elastica_ellippi_ $t>](p, x, o));
                sc([<elastica_ellippi_c_ $t>](p, y, y, o));
                sc([<elastica_ellipf_ $t>](z, x, o));
                sc([<elastica_ellipf_mc_ $t>](z, y, o));
                sc([<elastica_ellipeinc_ $t>](z, x, o));
                sc([<elastica_ellipeinc_mc_ $t>](z, y, o));
                sc([<elastica_ellippiinc_ $t>](p, z, x, o));
                sc([<elastica_ellippiinc_c_ $t>](p, y, z, y, o));
                sc([<elastica_carlson_rf_ $t>](x, y, z, o));
                sc([<elastica_carlson_rd_ $t>](x, y, z, o));
                sc([<elastica_carlson_rj_ $t>](x, y, z, p, o));
                sc([<elastica_carlson_rc_ $t>](x, p, o));
                sc([<elastica_jacobi_am_ $t>](z, x, o));
                sc([<elastica_jacobi_epsilon_ $t>](z, x, o));
                let (mut a, mut b, mut c): ($t, $t, $t) = (0.0, 0.0, 0.0);
                sc([<elastica_jacobi_sncndn_ $t>](z, x, &mut a, &mut b, &mut c));
                sc([<elastica_jacobi_sncndn_mc_ $t>](z, y, &mut a, &mut b, &mut c));
                acc = acc + a + b + c;
                let mut roots: [$t; 4] = [0.0; 4];
                let mut n = 0usize;
                sc([<elastica_cubic_roots_ $t>](x, y, z, p, roots.as_mut_ptr(), &mut n));
                sc([<elastica_quartic_roots_ $t>](x, y, z, p, y, roots.as_mut_ptr(), &mut n));
                acc = acc + roots[0] + roots[3];
                sc([<elastica_param_limit_ $t>](o));
                sc([<elastica_a_min_ $t>](x, y, o));
                // rods: every constructor into one object, then every evaluation
                let mut rod = MaybeUninit::<[<elastica_rod_ $t>]>::zeroed();
                let r = black_box(rod.as_mut_ptr());
                let mut params: [[$t; 3]; 8] = [[0.0; 3]; 8];
                sc([<elastica_rod_roots_params_ $t>](p, x, z, params.as_mut_ptr(), &mut n));
                sc([<elastica_rod_from_roots_ $t>](p, x, z, black_box(0), r));
                sc([<elastica_rod_from_z_ $t>](p, x, z, 1.0, -1.0, r));
                sc([<elastica_rod_from_helix_ $t>](x, y, 1.0, r));
                sc([<elastica_rod_from_envelope_ $t>](z, x, z, black_box(1), r));
                sc([<elastica_rod_new_ $t>](x, black_box(0.2), black_box(1.5), r));
                let mut k = MaybeUninit::<elastica_constants<$t>>::zeroed();
                sc([<elastica_rod_constants_ $t>](r, k.as_mut_ptr()));
                let mut pos: [$t; 3] = [0.0; 3];
                sc([<elastica_rod_position_ $t>](r, z, pos.as_mut_ptr()));
                let mut smp = MaybeUninit::<[elastica_sample<$t>; 2]>::zeroed();
                let smp = smp.as_mut_ptr().cast::<elastica_sample<$t>>();
                sc([<elastica_rod_sample_ $t>](r, z, smp));
                let ss = [x, black_box::<$t>(7.25)];
                let mut ps: [[$t; 3]; 2] = [[0.0; 3]; 2];
                sc([<elastica_rod_positions_ $t>](r, ss.as_ptr(), black_box(2), ps.as_mut_ptr()));
                sc([<elastica_rod_samples_ $t>](r, ss.as_ptr(), black_box(2), smp));
                sc([<elastica_rod_positions_grid_ $t>](r, x, y, black_box(2), ps.as_mut_ptr()));
                acc = acc + pos[1] + ps[1][2] + params[1][0];
                // frames
                let mut fr = MaybeUninit::<[<elastica_frame_ $t>]>::zeroed();
                let f = black_box(fr.as_mut_ptr());
                sc([<elastica_rod_with_frame_ $t>](r, black_box(1.3), x, f));
                let mut or = MaybeUninit::<[elastica_orientation<$t>; 2]>::zeroed();
                let or = or.as_mut_ptr().cast::<elastica_orientation<$t>>();
                sc([<elastica_frame_orientation_ $t>](f, z, or));
                sc([<elastica_frame_orientations_ $t>](f, ss.as_ptr(), black_box(2), or));
                let mut ld = MaybeUninit::<elastica_loading<$t>>::zeroed();
                sc([<elastica_frame_loading_ $t>](f, z, ld.as_mut_ptr()));
                let mut fs = MaybeUninit::<elastica_frame_point<$t>>::zeroed();
                sc([<elastica_frame_sample_ $t>](f, z, fs.as_mut_ptr()));
                // world rods
                let mut wr = MaybeUninit::<[<elastica_world_rod_ $t>]>::zeroed();
                let w = black_box(wr.as_mut_ptr());
                let r0 = [black_box::<$t>(0.1), 0.0, -0.2];
                let t0 = [black_box::<$t>(0.6), 0.0, 0.8];
                let d1 = [black_box::<$t>(0.8), 0.0, -0.6];
                let f0 = [black_box::<$t>(0.3), -0.4, 1.1];
                let m0 = [black_box::<$t>(0.2), 0.5, -0.1];
                let d1p = black_box(d1.as_ptr());
                sc([<elastica_world_rod_from_state_ $t>](
                    1.3,
                    0.9,
                    r0.as_ptr(),
                    t0.as_ptr(),
                    d1p,
                    f0.as_ptr(),
                    m0.as_ptr(),
                    w,
                ));
                let mut wp = MaybeUninit::<elastica_world_params<$t>>::zeroed();
                sc([<elastica_world_rod_params_ $t>](w, wp.as_mut_ptr()));
                sc([<elastica_world_rod_position_ $t>](w, y, pos.as_mut_ptr()));
                let mut ws = MaybeUninit::<[elastica_world_state<$t>; 2]>::zeroed();
                let ws = ws.as_mut_ptr().cast::<elastica_world_state<$t>>();
                sc([<elastica_world_rod_state_ $t>](w, y, ws));
                sc([<elastica_world_rod_positions_ $t>](
                    w,
                    ss.as_ptr(),
                    black_box(2),
                    ps.as_mut_ptr(),
                ));
                sc([<elastica_world_rod_states_ $t>](w, ss.as_ptr(), black_box(2), ws));
                let name = elastica_status_name(black_box(st));
                black_box((k, smp, or, ld, fs, wp, ws, name));
                acc + pos[0] + ps[0][1] + v + st as $t
            }
        }
    };
}

exercise_ffi!(exercise_ffi_f64, f64);
exercise_ffi!(exercise_ffi_f32, f32);
// ---- end FFI entry points ---------------------------------------------------------------------

#[entry]
fn main() -> ! {
    sections!(real, real_dd, elliptic, polyroots, rod, frame, geometry, world, bvp);
    real_small();
    black_box(exercise_ffi_f64() + f64::from(exercise_ffi_f32()));
    loop {
        black_box(());
    }
}
