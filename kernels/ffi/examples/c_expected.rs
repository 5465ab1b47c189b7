//! Writes the C test's cases (tests/c/): inputs and the results of the Rust API on the host,
//! as bit patterns, for every FFI entry point in both precisions.
//!
//!     cargo run -p elastica-ffi --example c_expected -- target/ffi/expected.h
//!
//! The C program (tests/c/ffi_test.c) calls the entry point named by each case through the C
//! ABI, on the host and on the emulated Cortex-M4F, and compares status and bits exactly. The
//! values here come from the Rust API (`elastica`, `elastica_elliptic`, `elastica_polyroots`),
//! not through the C functions; only the status codes use elastica-ffi's map of the error types
//! (whose one-code-per-variant property is the crate's unit test).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]
#![allow(clippy::indexing_slicing)]

use elastica::{FrameWant, Orientation, Rod, RodFrame, Stiffness, Want, WorldRod, WorldState};
use elastica_elliptic as el;
use elastica_ffi::elastica_status;
use elastica_polyroots as pr;
use elastica_real::Real;
use std::fmt::Write as _;

trait Prec: Real + std::fmt::Debug {
    const NAME: &'static str;
    fn of(v: f64) -> Self;
    fn bits(self) -> u64;
    fn nan_bits(b: u64) -> bool {
        Self::from_b(b).is_nan()
    }
    fn from_b(b: u64) -> Self;
}
impl Prec for f64 {
    const NAME: &'static str = "F64";
    fn of(v: f64) -> Self {
        v
    }
    fn bits(self) -> u64 {
        self.to_bits()
    }
    fn from_b(b: u64) -> Self {
        f64::from_bits(b)
    }
}
impl Prec for f32 {
    const NAME: &'static str = "F32";
    fn of(v: f64) -> Self {
        v as f32
    }
    fn bits(self) -> u64 {
        u64::from(self.to_bits())
    }
    fn from_b(b: u64) -> Self {
        f32::from_bits(b as u32)
    }
}

struct Case {
    op: &'static str,
    inp: Vec<u64>,
    res: Result<Vec<u64>, i32>,
}

fn code<E: Into<elastica_status>>(e: E) -> i32 {
    e.into() as i32
}

fn b(v: bool) -> u64 {
    u64::from(v)
}

/// Inputs as the C side reads them: floats as bits of T, integers as themselves.
#[derive(Clone, Copy)]
enum In {
    F(f64),
    I(u64),
}

fn enc<T: Prec>(v: &[In]) -> Vec<u64> {
    v.iter()
        .map(|x| match *x {
            In::F(f) => T::of(f).bits(),
            In::I(i) => i,
        })
        .collect()
}

fn bits<T: Prec>(v: &[T]) -> Vec<u64> {
    v.iter().map(|x| x.bits()).collect()
}

/// A case of `op` on the inputs `inp`.
fn case<T: Prec>(op: &'static str, inp: &[In], res: Result<Vec<u64>, i32>) -> Case {
    Case {
        op,
        inp: enc::<T>(inp),
        res,
    }
}

/// `head` followed by one more float input.
fn with_arg(head: &[In], x: f64) -> Vec<In> {
    let mut inp = head.to_vec();
    inp.push(In::F(x));
    inp
}

/// `head` followed by a list: its length, then its values.
fn with_list(head: &[In], list: &[f64]) -> Vec<In> {
    let mut inp = head.to_vec();
    inp.push(In::I(list.len() as u64));
    inp.extend(list.iter().map(|s| In::F(*s)));
    inp
}

/// A batch's result: the concatenated bits of `each` at every element of `list`, or
/// `not_finite` (nothing evaluated) where an element is not finite in T.
fn batch_bits<T: Prec>(
    list: &[f64],
    not_finite: i32,
    mut each: impl FnMut(T) -> Result<Vec<u64>, i32>,
) -> Result<Vec<u64>, i32> {
    if list.iter().any(|x| !T::of(*x).is_finite()) {
        return Err(not_finite);
    }
    let mut o = vec![];
    for s in list {
        o.extend(each(T::of(*s))?);
    }
    Ok(o)
}

/// The cases of each named function of `funcs` at every point of `grid(set, k)`; `call`
/// evaluates a function at the point's values in T.
fn grid_cases<T: Prec, F: Copy>(
    cases: &mut Vec<Case>,
    funcs: &[(&'static str, F)],
    set: &[f64],
    k: usize,
    call: impl Fn(F, &[T]) -> Result<Vec<u64>, i32>,
) {
    for &(op, f) in funcs {
        for v in grid(set, k) {
            let a = v.iter().map(|x| T::of(*x)).collect::<Vec<T>>();
            let inp = v.iter().map(|x| In::F(*x)).collect::<Vec<_>>();
            cases.push(case::<T>(op, &inp, call(f, &a)));
        }
    }
}

/// A root finder's result as the C side reads it: the count, then the roots padded with 0 to N.
fn roots_bits<T: Prec, const N: usize>(r: pr::Result<pr::Roots<T, N>>) -> Result<Vec<u64>, i32> {
    r.map_err(code).map(|r| {
        let mut v = [T::ZERO; N];
        for (d, s) in v.iter_mut().zip(r.as_slice()) {
            *d = *s;
        }
        let mut o = vec![r.len() as u64];
        o.extend(bits(&v));
        o
    })
}

const NAN: f64 = f64::NAN;
const INF: f64 = f64::INFINITY;

/// Every combination of `k` values from `set`.
fn grid(set: &[f64], k: usize) -> Vec<Vec<f64>> {
    let mut out = vec![vec![]];
    for _ in 0..k {
        out = out
            .into_iter()
            .flat_map(|p| {
                set.iter().map(move |v| {
                    let mut q = p.clone();
                    q.push(*v);
                    q
                })
            })
            .collect();
    }
    out
}

fn elliptic<T: Prec>(cases: &mut Vec<Case>) {
    type F1<T> = fn(T) -> el::Result<T>;
    type F2<T> = fn(T, T) -> el::Result<T>;
    type F3<T> = fn(T, T, T) -> el::Result<T>;
    type F4<T> = fn(T, T, T, T) -> el::Result<T>;
    let s1 = [
        0.3,
        0.95,
        1.0,
        1.0 - 1e-7,
        -0.4,
        -3.5,
        0.0,
        1e-9,
        2.5,
        1e6,
        -1e30,
        NAN,
        INF,
        -INF,
    ];
    let s2 = [0.3, 0.7, 1.0, -0.4, 1.9, 0.0, 2.5, -12.0, NAN, INF];
    let s3 = [0.3, 1.0, -0.4, 2.5, 0.0, NAN];
    let s4 = [0.3, 1.0, -0.4, 0.0, INF];
    let one: [(&str, F1<T>); 4] = [
        ("ellipk", el::ellip_k),
        ("ellipk_mc", el::ellip_k_mc),
        ("ellipe", el::ellip_e),
        ("ellipe_mc", el::ellip_e_mc),
    ];
    let two: [(&str, F2<T>); 9] = [
        ("agm", el::agm),
        ("ellippi", el::ellip_pi),
        ("ellipf", el::ellip_f),
        ("ellipf_mc", el::ellip_f_mc),
        ("ellipeinc", el::ellip_einc),
        ("ellipeinc_mc", el::ellip_einc_mc),
        ("carlson_rc", el::carlson_rc),
        ("jacobi_am", el::jacobi_am),
        ("jacobi_epsilon", el::jacobi_epsilon),
    ];
    let three: [(&str, F3<T>); 4] = [
        ("ellippi_c", el::ellip_pi_c),
        ("ellippiinc", el::ellip_piinc),
        ("carlson_rf", el::carlson_rf),
        ("carlson_rd", el::carlson_rd),
    ];
    let four: [(&str, F4<T>); 2] = [
        ("ellippiinc_c", el::ellip_piinc_c),
        ("carlson_rj", el::carlson_rj),
    ];
    let res = |r: el::Result<T>| r.map(|v| vec![v.bits()]).map_err(code);
    grid_cases(cases, &one, &s1, 1, |f, a| res(f(a[0])));
    grid_cases(cases, &two, &s2, 2, |f, a| res(f(a[0], a[1])));
    grid_cases(cases, &three, &s3, 3, |f, a| res(f(a[0], a[1], a[2])));
    grid_cases(cases, &four, &s4, 4, |f, a| res(f(a[0], a[1], a[2], a[3])));
    type J<T> = fn(T, T) -> el::Result<el::SnCnDn<T>>;
    let jac: [(&str, J<T>); 2] = [
        ("jacobi_sncndn", el::jacobi_sncndn),
        ("jacobi_sncndn_mc", el::jacobi_sncndn_mc),
    ];
    grid_cases(cases, &jac, &s2, 2, |f, a| {
        f(a[0], a[1])
            .map(|j| bits(&[j.sn, j.cn, j.dn]))
            .map_err(code)
    });
    // a_min and param_limit
    for v in grid(&[0.3, -1.2, 0.0, 1.0, 2.0e19, NAN], 2) {
        let r = elastica::a_min(T::of(v[0]), T::of(v[1]))
            .map(|x| vec![x.bits()])
            .map_err(code);
        cases.push(case::<T>("a_min", &[In::F(v[0]), In::F(v[1])], r));
    }
    cases.push(Case {
        op: "param_limit",
        inp: vec![],
        res: Ok(vec![elastica::param_limit::<T>().bits()]),
    });
}

fn roots<T: Prec>(cases: &mut Vec<Case>) {
    let cubic: [[f64; 4]; 8] = [
        [1.0, -6.0, 9.0, -4.0],
        [1.0, 10000.0, 200.0, 1.0],
        [2.0, 0.0, -3.0, 1.0],
        [0.0, 1.0, -3.0, 2.0],
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 0.0],
        [1.0, NAN, 0.0, 1.0],
        [1e-30, 1.0, 1.0, 0.25],
    ];
    for c in cubic {
        let t = c.map(T::of);
        let r = roots_bits(pr::cubic_roots(t[0], t[1], t[2], t[3]));
        cases.push(case::<T>("cubic_roots", &c.map(In::F), r));
    }
    let quartic: [[f64; 5]; 7] = [
        [1.0, -10.0, 35.0, -50.0, 24.0],
        [1.0, 0.0, -2.0, 0.0, 1.0],
        [1.0, 0.0, 1.0, 0.0, 1.0],
        [0.0, 1.0, -6.0, 11.0, -6.0],
        [0.0, 0.0, 0.0, 0.0, 0.0],
        [3.0, -1.0, INF, 2.0, 1.0],
        [1e-3, 2.0, -7.0, 0.5, 1e3],
    ];
    for c in quartic {
        let t = c.map(T::of);
        let r = roots_bits(pr::quartic_roots(t[0], t[1], t[2], t[3], t[4]));
        cases.push(case::<T>("quartic_roots", &c.map(In::F), r));
    }
}

/// A rod constructor: id (as the C side's switch) and five slots.
#[derive(Clone, Copy)]
enum Ctor {
    New(f64, f64, f64),
    Roots(f64, f64, f64, u64),
    Z(f64, f64, f64, f64, f64),
    Helix(f64, f64, f64),
    Envelope(f64, f64, f64, u64),
}

impl Ctor {
    fn enc(self) -> Vec<In> {
        use In::{F, I};
        match self {
            Ctor::New(a, b, c) => vec![I(0), F(a), F(b), F(c), F(0.0), F(0.0)],
            Ctor::Roots(a, b, c, k) => vec![I(1), F(a), F(b), F(c), I(k), F(0.0)],
            Ctor::Z(a, b, c, d, e) => vec![I(2), F(a), F(b), F(c), F(d), F(e)],
            Ctor::Helix(a, b, c) => vec![I(3), F(a), F(b), F(c), F(0.0), F(0.0)],
            Ctor::Envelope(a, b, c, k) => vec![I(4), F(a), F(b), F(c), I(k), F(0.0)],
        }
    }

    fn build<T: Prec>(self) -> Result<Rod<T>, i32> {
        let t = T::of;
        match self {
            Ctor::New(a, b, c) => Rod::new(t(a), t(b), t(c)),
            Ctor::Roots(a, b, c, k) => Rod::from_roots(t(a), t(b), t(c), k as usize),
            Ctor::Z(a, b, c, d, e) => Rod::from_z(t(a), t(b), t(c), t(d), t(e)),
            Ctor::Helix(a, b, c) => Rod::from_helix(t(a), t(b), t(c)),
            // as the C wrapper: k is a uint32_t, a branch number beyond u8 is no branch
            Ctor::Envelope(a, b, c, k) => match u8::try_from(k) {
                Ok(k) => Rod::from_envelope(t(a), t(b), t(c), k),
                Err(_) => Err(elastica::DomainError::InvalidEnvelope),
            },
        }
        .map_err(code)
    }
}

fn rods() -> Vec<Ctor> {
    use Ctor::*;
    vec![
        New(0.3, 0.2, 1.5),
        New(0.0, 0.0, 0.5),
        New(-4.0, -6.0, 21.31731),
        New(0.25, 0.5, 1.1875),
        New(1.0, 1.0, 1.0),
        New(0.5, 0.5, 2.0),
        New(0.0, 0.0, -3.0),
        New(NAN, 0.2, 1.5),
        New(0.3, 0.2, 1e30),
        Roots(-1.0, 1.0, 1.0, 0),
        Roots(-1.0, 0.5, 2.0, 1),
        Roots(-1.0, 0.5, 2.0, 7),
        Roots(1.0, 0.5, 2.0, 0),
        Z(-0.5, 0.25, 1.5, 1.0, -1.0),
        Z(-0.5, 0.25, 0.5, 1.0, -1.0),
        Helix(0.8, 1.3, 1.0),
        Helix(-0.8, 1.3, 1.0),
        Envelope(1.2, 0.5, 1.85, 3),
        Envelope(1.2, 0.5, 1.85, 7),
        Envelope(1.2, 0.5, 1.85, 300),
    ]
}

fn sample_bits<T: Prec>(p: elastica::Sample<T>) -> Vec<u64> {
    let mut v = vec![p.s.bits()];
    v.extend(bits(&p.position));
    v.extend(bits(&p.tangent.unwrap_or([T::ZERO; 3])));
    v.push(p.kappa.unwrap_or(T::ZERO).bits());
    v
}

fn rod_cases<T: Prec>(cases: &mut Vec<Case>) {
    let svals = [0.0, 0.5, -3.25, 7.25, 1.0e3, NAN, INF];
    for ctor in rods() {
        let rod = ctor.build::<T>();
        let head = ctor.enc();
        // constants
        let r = rod.map(|rod| {
            let c = rod.constants();
            let z = T::ZERO;
            let mut v = bits(&[
                c.lambda,
                c.tp,
                c.a,
                c.u1,
                c.u2,
                c.u3,
                c.m,
                c.mc,
                c.n,
                c.nc,
                c.c_psi,
                c.s_per.unwrap_or(z),
                c.z_per.unwrap_or(z),
                c.phi_per.unwrap_or(z),
                c.a_min,
                c.a_low,
            ]);
            v.push(elastica_ffi::elastica_kind::from(c.kind) as u64);
            v.push(b(c.s_per.is_some()));
            v.push(b(c.phi_per.is_some()));
            v
        });
        cases.push(case::<T>("rod_constants", &head, r));
        for s in svals {
            let inp = with_arg(&head, s);
            let st = T::of(s);
            let r = rod.and_then(|rod| rod.position(st).map(|p| bits(&p)).map_err(code));
            cases.push(case::<T>("rod_position", &inp, r));
            let r = rod.and_then(|rod| rod.sample(st, Want::ALL).map(sample_bits).map_err(code));
            cases.push(case::<T>("rod_sample", &inp, r));
        }
        // batches: the finite values, then one list with a NaN
        for list in [&svals[..5], &svals[..], &[][..]] {
            let inp = with_list(&head, list);
            let s: Vec<T> = list.iter().map(|x| T::of(*x)).collect();
            let r = rod.and_then(|rod| {
                let mut out = vec![[T::ZERO; 3]; s.len()];
                rod.positions_into(&s, &mut out).map_err(code)?;
                Ok(out.iter().flat_map(|p| bits(p)).collect())
            });
            cases.push(case::<T>("rod_positions", &inp, r));
            let not_finite = code(elastica::EvalError::NotFinite);
            let r = rod.and_then(|rod| {
                batch_bits(list, not_finite, |s| {
                    rod.sample(s, Want::ALL).map(sample_bits).map_err(code)
                })
            });
            cases.push(case::<T>("rod_samples", &inp, r));
        }
        for (s0, h, n) in [
            (-2.0, 0.05, 40u64),
            (0.0, 0.25, 3),
            (1.0, NAN, 2),
            (0.0, 1.0, 0),
        ] {
            let mut inp = head.clone();
            inp.extend([In::F(s0), In::F(h), In::I(n)]);
            let r = rod.and_then(|rod| {
                let mut out = vec![[T::ZERO; 3]; n as usize];
                rod.positions_grid(T::of(s0), T::of(h), &mut out)
                    .map_err(code)?;
                Ok(out.iter().flat_map(|p| bits(p)).collect())
            });
            cases.push(case::<T>("rod_grid", &inp, r));
        }
    }
    // the branch list of from_roots
    for u in [
        [-1.0, 1.0, 1.0],
        [-1.0, 0.5, 2.0],
        [1.0, 0.5, 2.0],
        [-3.9996338, 0.0, 1.0045142],
    ] {
        let t = u.map(T::of);
        let r = elastica::roots_params(t[0], t[1], t[2])
            .map_err(code)
            .map(|list| {
                let mut v = [[T::ZERO; 3]; 8];
                for (d, &(l, tp, a)) in v.iter_mut().zip(list.iter()) {
                    *d = [l, tp, a];
                }
                let mut o = vec![list.len() as u64];
                o.extend(v.iter().flat_map(|p| bits(p)));
                o
            });
        cases.push(Case {
            op: "rod_roots_params",
            inp: enc::<T>(&u.map(In::F)),
            res: r,
        });
    }
}

fn orientation_bits<T: Prec>(o: Orientation<T>) -> Vec<u64> {
    let z = T::ZERO;
    let mut v = bits(&[o.s, o.theta, o.psi.unwrap_or(z), o.phi_e.unwrap_or(z)]);
    for row in o.d {
        v.extend(bits(&row));
    }
    v.push(b(o.psi.is_some() && o.phi_e.is_some()));
    v
}

fn loading_bits<T: Prec>(l: elastica::Loading<T>) -> Vec<u64> {
    let mut v = bits(&l.moment);
    v.extend(bits(&l.force));
    v.extend(bits(&l.darboux));
    v.extend(bits(&[
        l.twist,
        l.kappa,
        l.t_g.unwrap_or(T::ZERO),
        l.energy,
    ]));
    v.push(b(l.t_g.is_some()));
    v
}

fn frame_cases<T: Prec>(cases: &mut Vec<Case>) {
    let not_finite = code(elastica::EvalError::NotFinite);
    let rods = [
        Ctor::New(0.3, 0.2, 1.5),
        Ctor::New(0.25, 0.5, 1.1875),
        Ctor::New(0.5, 0.5, 2.0),
        Ctor::New(-4.0, -6.0, 21.31731),
        Ctor::Helix(0.8, 1.3, 1.0),
        Ctor::New(0.0, 0.0, -3.0),
    ];
    for ctor in rods {
        for (k0k3, phi0) in [(1.3, 0.0), (1.0, 0.7), (0.0, 0.0), (NAN, 0.0)] {
            let fr: Result<RodFrame<T>, i32> = ctor
                .build::<T>()
                .and_then(|r| r.with_frame(T::of(k0k3), T::of(phi0)).map_err(code));
            let mut head = ctor.enc();
            head.extend([In::F(k0k3), In::F(phi0)]);
            for s in [0.0, 2.0, -3.25, 40.0, NAN] {
                let inp = with_arg(&head, s);
                let st = T::of(s);
                let r = fr.and_then(|f| f.orientation(st).map(orientation_bits).map_err(code));
                cases.push(case::<T>("frame_orientation", &inp, r));
                let r = fr.and_then(|f| f.loading(st).map(loading_bits).map_err(code));
                cases.push(case::<T>("frame_loading", &inp, r));
                let r = fr.and_then(|f| {
                    let p = f.sample(st, FrameWant::ALL).map_err(code)?;
                    let z = T::ZERO;
                    let mut v = vec![p.s.bits()];
                    v.extend(bits(&p.position));
                    v.extend(orientation_bits(p.orientation));
                    v.push(p.zeta.unwrap_or(z).bits());
                    for row in p.frenet.unwrap_or([[z; 3]; 3]) {
                        v.extend(bits(&row));
                    }
                    v.extend(loading_bits(p.loading.expect("FrameWant::ALL")));
                    v.push(b(p.zeta.is_some() && p.frenet.is_some()));
                    Ok(v)
                });
                cases.push(case::<T>("frame_sample", &inp, r));
            }
            for list in [&[0.0, 2.0, -3.25][..], &[1.0, NAN][..]] {
                let inp = with_list(&head, list);
                let r = fr.and_then(|f| {
                    batch_bits(list, not_finite, |s| {
                        f.orientation(s).map(orientation_bits).map_err(code)
                    })
                });
                cases.push(case::<T>("frame_orientations", &inp, r));
            }
        }
    }
}

struct World {
    k: [f64; 2],
    p: [f64; 3],
    t: [f64; 3],
    d1: Option<[f64; 3]>,
    f: [f64; 3],
    m: [f64; 3],
}

fn state_bits<T: Prec>(s: WorldState<T>) -> Vec<u64> {
    let mut v = bits(&s.position);
    for row in s.frame {
        v.extend(bits(&row));
    }
    v.extend(bits(&s.force));
    v.extend(bits(&s.moment));
    v
}

fn world_cases<T: Prec>(cases: &mut Vec<Case>) {
    let not_finite = code(elastica::WorldError::NotFinite);
    let w = |k: [f64; 2], p, t, d1, f, m| World { k, p, t, d1, f, m };
    let states = [
        w(
            [0.02, 0.015],
            [0.0; 3],
            [0.0, 0.0, 1.0],
            Some([1.0, 0.0, 0.0]),
            [0.05, 0.0, -0.2],
            [0.0, 0.012, 0.001],
        ),
        w(
            [1.3, 0.9],
            [0.1, 0.0, -0.2],
            [0.6, 0.0, 0.8],
            Some([0.8, 0.0, -0.6]),
            [0.3, -0.4, 1.1],
            [0.2, 0.5, -0.1],
        ),
        w(
            [1.0, 2.0],
            [0.0; 3],
            [1.0, 0.0, 0.0],
            None,
            [0.0; 3],
            [0.0, 0.0, 0.5],
        ),
        w(
            [1.0, 1.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            None,
            [0.0, 3.0, 0.0],
            [0.0; 3],
        ),
        w(
            [1.0, 1.0],
            [0.0; 3],
            [0.0, 0.0, 2.0],
            None,
            [0.0; 3],
            [0.0; 3],
        ),
        w(
            [1.0, 1.0],
            [0.0; 3],
            [0.0, 0.0, 0.0],
            None,
            [0.0; 3],
            [0.0; 3],
        ),
        w(
            [1.0, 1.0],
            [0.0; 3],
            [0.0, 0.0, 1.0],
            Some([0.0, 0.0, 1.0]),
            [0.0; 3],
            [0.0; 3],
        ),
        w(
            [-1.0, 1.0],
            [0.0; 3],
            [0.0, 0.0, 1.0],
            None,
            [0.0; 3],
            [0.0; 3],
        ),
        w(
            [1.0, 1.0],
            [NAN, 0.0, 0.0],
            [0.0, 0.0, 1.0],
            None,
            [0.0; 3],
            [0.0; 3],
        ),
    ];
    for st in states {
        let t = |a: [f64; 3]| a.map(T::of);
        let rod: Result<WorldRod<T>, i32> = WorldRod::from_state(
            Stiffness {
                k0: T::of(st.k[0]),
                k3: T::of(st.k[1]),
            },
            t(st.p),
            t(st.t),
            st.d1.map(t),
            t(st.f),
            t(st.m),
        )
        .map_err(code);
        let mut head: Vec<In> = vec![In::F(st.k[0]), In::F(st.k[1])];
        head.extend(st.p.map(In::F));
        head.extend(st.t.map(In::F));
        head.push(In::I(u64::from(st.d1.is_some())));
        head.extend(st.d1.unwrap_or([0.0; 3]).map(In::F));
        head.extend(st.f.map(In::F));
        head.extend(st.m.map(In::F));
        let r = rod.map(|r| {
            let z = T::ZERO;
            let (l, tp, a) = r.params().unwrap_or((z, z, z));
            let mut v = bits(&[
                l,
                tp,
                a,
                r.unit_length().unwrap_or(z),
                r.s_offset().unwrap_or(z),
            ]);
            v.push(b(r.params().is_some()));
            v
        });
        cases.push(case::<T>("world_params", &head, r));
        for s in [0.0, 0.15, -0.3, 2.5, NAN] {
            let inp = with_arg(&head, s);
            let r = rod.and_then(|r| r.position(T::of(s)).map(|p| bits(&p)).map_err(code));
            cases.push(case::<T>("world_position", &inp, r));
            let r = rod.and_then(|r| r.state(T::of(s)).map(state_bits).map_err(code));
            cases.push(case::<T>("world_state", &inp, r));
        }
        for list in [&[0.0, 0.15, -0.3][..], &[0.1, INF][..]] {
            let inp = with_list(&head, list);
            let r = rod.and_then(|r| {
                batch_bits(list, not_finite, |s| {
                    r.position(s).map(|p| bits(&p)).map_err(code)
                })
            });
            cases.push(case::<T>("world_positions", &inp, r));
            let r = rod.and_then(|r| {
                batch_bits(list, not_finite, |s| {
                    r.state(s).map(state_bits).map_err(code)
                })
            });
            cases.push(case::<T>("world_states", &inp, r));
        }
    }
}

fn write<T: Prec>(h: &mut String) {
    let mut cases = vec![];
    elliptic::<T>(&mut cases);
    roots::<T>(&mut cases);
    rod_cases::<T>(&mut cases);
    frame_cases::<T>(&mut cases);
    world_cases::<T>(&mut cases);
    let p = T::NAME;
    let mut pool = String::new();
    let mut table = String::new();
    let mut off = 0usize;
    for c in &cases {
        let (status, out) = match &c.res {
            Ok(v) => (0, v.clone()),
            Err(e) => (*e, vec![]),
        };
        if status == 0 && out.iter().any(|b| T::nan_bits(*b)) {
            // the kernels promise no NaN for valid input: say so where a case has one
            eprintln!(
                "NOTE {p} {}{:?}: a NaN output with status OK (from the Rust API)",
                c.op,
                c.inp.iter().map(|b| T::from_b(*b)).collect::<Vec<_>>()
            );
        }
        let _ = writeln!(
            table,
            "  {{\"{}\", {status}, {}, {}, {off}}},",
            c.op,
            c.inp.len(),
            out.len()
        );
        for v in c.inp.iter().chain(out.iter()) {
            let _ = write!(pool, "0x{v:x},");
            off += 1;
        }
        pool.push('\n');
    }
    let _ = writeln!(h, "#define CASES_{p}_N {}", cases.len());
    let _ = writeln!(
        h,
        "static const uint64_t POOL_{p}[] = {{\n{pool}0, 0, 0, 0, 0, 0, 0, 0}};"
    );
    let _ = writeln!(h, "static const ffi_case CASES_{p}[] = {{\n{table}}};");
}

fn main() {
    let path = std::env::args().nth(1).expect("usage: c_expected OUT.h");
    let mut h = String::from(
        "/* GENERATED by `cargo run -p elastica-ffi --example c_expected` from the Rust API on\n \
         * the host; read by tests/c/ffi_test.c. Inputs and outputs are bit patterns (float:\n \
         * the low 32 bits), integers as themselves; each case: op, status, #inputs, #outputs,\n \
         * offset of its inputs (then outputs) in the pool. */\n\
         #include <stdint.h>\n\
         typedef struct { const char *op; int32_t status; uint16_t n_in, n_out; uint32_t off; } ffi_case;\n",
    );
    write::<f64>(&mut h);
    write::<f32>(&mut h);
    if let Some(dir) = std::path::Path::new(&path).parent() {
        std::fs::create_dir_all(dir).unwrap();
    }
    std::fs::write(&path, h).unwrap();
}
