//! In-crate checks of the world rod: state(0) reproduces the input, the Kirchhoff equations hold
//! along the rod (central differences, independent of the closed form), the round trip from a
//! placed canonical rod, straight / force-free special cases, typed errors.
#![allow(clippy::indexing_slicing, clippy::unwrap_used, clippy::panic)]
extern crate std;
use super::vec::{add, cross, dot, norm, scale, sub};
use super::*;
use crate::{FrameWant, Rod};

/// xorshift64*: deterministic, no std.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let v = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D);
        (v >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
    fn vec(&mut self, r: f64) -> [f64; 3] {
        [self.range(-r, r), self.range(-r, r), self.range(-r, r)]
    }
    fn unit(&mut self) -> [f64; 3] {
        loop {
            let v = self.vec(1.0);
            let n = norm(v);
            if n > 0.1 && n < 1.0 {
                return scale(1.0 / n, v);
            }
        }
    }
}

fn c3<T: Real>(v: [f64; 3]) -> [T; 3] {
    let [x, y, z] = v;
    [T::c(x), T::c(y), T::c(z)]
}

fn f3<T: Real>(v: [T; 3]) -> [f64; 3] {
    let [x, y, z] = v;
    [x.to_f64(), y.to_f64(), z.to_f64()]
}

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    norm(sub(a, b))
}

/// A random state: (K, r0, t, d1, F, M).
type State = (
    Stiffness<f64>,
    [f64; 3],
    [f64; 3],
    [f64; 3],
    [f64; 3],
    [f64; 3],
);

fn random_state(g: &mut Rng) -> State {
    let k = Stiffness {
        k0: g.range(0.5, 2.0),
        k3: g.range(0.5, 2.0),
    };
    let t = g.unit();
    let d = g.unit();
    let d1 = scale(1.0 / norm(cross(t, d)), cross(t, d));
    (k, g.vec(1.0), t, d1, g.vec(2.0), g.vec(2.0))
}

/// A random state ([`random_state`]) and its world rod.
fn random_rod(g: &mut Rng) -> (WorldRod<f64>, State) {
    let st @ (k, r0, t, d1, f, m) = random_state(g);
    (WorldRod::from_state(k, r0, t, Some(d1), f, m).unwrap(), st)
}

/// state(0) gives back the input, in f64 and f32 (position and loads exactly, the frame to a
/// few ε).
fn state0_reproduces<T: Real>() -> f64 {
    let mut g = Rng(0x9E37_79B9_7F4A_7C15);
    let mut worst = 0.0f64;
    for _ in 0..300 {
        let (k, r0, t, d1, f, m) = random_state(&mut g);
        let kt = Stiffness {
            k0: T::c(k.k0),
            k3: T::c(k.k3),
        };
        let (r0, t, d1, f, m) = (c3::<T>(r0), c3::<T>(t), c3::<T>(d1), c3::<T>(f), c3::<T>(m));
        let rod = WorldRod::from_state(kt, r0, t, Some(d1), f, m).unwrap();
        let s = rod.state(T::ZERO).unwrap();
        assert_eq!(s.position, r0);
        assert_eq!(s.force, f);
        assert_eq!(s.moment, m);
        let [e1, e2, e3] = s.frame;
        let want2 = cross(f3(t), f3(d1));
        let err = dist(f3(e1), f3(d1))
            .max(dist(f3(e2), want2))
            .max(dist(f3(e3), f3(t)));
        worst = worst.max(err / T::EPS.to_f64());
    }
    worst
}

#[test]
fn state0_reproduces_input() {
    let e64 = state0_reproduces::<f64>();
    let e32 = state0_reproduces::<f32>();
    // measured: see the report (≈ 10 ε); the budget is 64 ε
    assert!(e64 < 64.0, "f64 frame at σ = 0: {e64} eps");
    assert!(e32 < 64.0, "f32 frame at σ = 0: {e32} eps");
}

/// Central differences of the world rod against the Kirchhoff equations r' = t,
/// t' = (M × t)/K0, d1' = Ω × d1, Ω = M/K0 + (M·t)(1/K3 − 1/K0) t, M' = F × t: independent of
/// the closed form. Returns the worst residual over σ.
fn kirchhoff_residual(rod: &WorldRod<f64>, k: Stiffness<f64>, span: f64) -> f64 {
    let h = 1e-4 * span.max(1.0);
    let mut worst = 0.0f64;
    for i in 0..=16 {
        let s = -span + 2.0 * span * f64::from(i) / 16.0;
        let p = rod.state(s).unwrap();
        let a = rod.state(s + h).unwrap();
        let b = rod.state(s - h).unwrap();
        let d = |x: [f64; 3], y: [f64; 3]| scale(0.5 / h, sub(x, y));
        let t = p.frame[2];
        let m = p.moment;
        let om = add(
            scale(1.0 / k.k0, m),
            scale(dot(m, t) * (1.0 / k.k3 - 1.0 / k.k0), t),
        );
        let r1 = dist(d(a.position, b.position), t);
        let r2 = dist(d(a.frame[2], b.frame[2]), scale(1.0 / k.k0, cross(m, t)));
        let r3 = dist(d(a.frame[0], b.frame[0]), cross(om, p.frame[0]));
        let r4 = dist(d(a.moment, b.moment), cross(p.force, t));
        worst = worst.max(r1).max(r2).max(r3).max(r4);
    }
    worst
}

#[test]
fn kirchhoff_equations_hold_along_random_rods() {
    let mut g = Rng(0x1234_5678_9ABC_DEF1);
    for i in 0..60 {
        let (rod, (k, ..)) = random_rod(&mut g);
        // residual O(h²) with h = 1e-4·span: curvature scale |M|/K0 ≲ 7
        let res = kirchhoff_residual(&rod, k, 3.0);
        assert!(
            res < 1e-5,
            "state {i}: residual {res:e} ({:?})",
            rod.params()
        );
    }
}

#[test]
fn kirchhoff_holds_on_singular_states() {
    let k = Stiffness { k0: 1.3, k3: 0.7 };
    let ez = [0.0, 0.0, 1.0];
    let states: [([f64; 3], [f64; 3], [f64; 3]); 7] = [
        // force nearly along the tangent, small moment
        (ez, [0.0, 1e-9, 1.0], [1e-3, 0.0, 0.2]),
        // moment nearly along the force
        ([0.6, 0.0, 0.8], [0.0, 0.0, 2.0], [1e-10, 0.0, 0.5]),
        // zero twist (M ⟂ t)
        ([1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.4, 0.3]),
        // on the axis, tangent across it (planar inflexional rod through the axis)
        ([1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0]),
        // compression along the tangent with a small moment (t = −e_k)
        ([0.0, 0.0, -1.0], [0.0, 0.0, 1.0], [0.01, 0.0, 0.3]),
        // tension exactly along the tangent, moment along it (straight, coexistence a = 2)
        (ez, [0.0, 0.0, 1.0], [0.0, 0.0, 0.5]),
        // nearly force-free
        ([0.0, 1.0, 0.0], [1e-12, 0.0, 0.0], [0.3, 0.1, 0.2]),
    ];
    for (i, (t, f, m)) in states.iter().enumerate() {
        let rod = WorldRod::from_state(k, [0.1, 0.2, 0.3], *t, None, *f, *m).unwrap();
        let res = kirchhoff_residual(&rod, k, 3.0);
        assert!(
            res < 1e-5,
            "state {i}: residual {res:e} ({:?})",
            rod.params()
        );
        let s0 = rod.state(0.0).unwrap();
        assert!(dist(s0.frame[2], *t) < 1e-14, "state {i}: t(0)");
    }
}

/// A canonical rod placed in the world by a random rigid motion: the world rod built from its
/// state at s0 must reproduce it everywhere (round trip through s*, R, φE(0)).
fn round_trip<T: Real>(lambda: f64, tp: f64, a: f64, s0: f64, g: &mut Rng) -> f64 {
    let rod = Rod::<T>::new(T::c(lambda), T::c(tp), T::c(a)).unwrap();
    let (k0, k3, f) = (g.range(0.5, 2.0), g.range(0.5, 2.0), g.range(0.3, 3.0));
    let fr = rod
        .with_frame(T::c(k0 / k3), T::c(g.range(-3.0, 3.0)))
        .unwrap();
    let mu = (k0 / f).sqrt();
    // random rotation Q (columns q1 q2 q3), translation
    let q1 = g.unit();
    let q2 = {
        let v = cross(q1, g.unit());
        scale(1.0 / norm(v), v)
    };
    let q3 = cross(q1, q2);
    let qv = |v: [f64; 3]| add(add(scale(v[0], q1), scale(v[1], q2)), scale(v[2], q3));
    let shift = g.vec(2.0);
    let place = |s: f64| {
        let p = fr.sample(T::c(s), FrameWant::ORIENTATION).unwrap();
        let d = p.orientation.d;
        (
            add(shift, scale(mu, qv(f3(p.position)))),
            [qv(f3(d[0])), qv(f3(d[1])), qv(f3(d[2]))],
            f3(p.position),
        )
    };
    let (r0, d0, rc) = place(s0);
    let mc = [-rc[1], rc[0], lambda];
    let kt = Stiffness {
        k0: T::c(k0),
        k3: T::c(k3),
    };
    let w = WorldRod::from_state(
        kt,
        c3::<T>(r0),
        c3::<T>(d0[2]),
        Some(c3::<T>(d0[0])),
        c3::<T>(scale(f, q3)),
        c3::<T>(scale(mu * f, qv(mc))),
    )
    .unwrap();
    let u3 = rod.constants().u3.to_f64();
    let mut worst = 0.0f64;
    for i in 0..=20 {
        let ds = -6.0 + 12.0 * f64::from(i) / 20.0;
        let (want, dw, _) = place(s0 + ds);
        let st = w.state(T::c(ds * mu)).unwrap();
        let scale_pos = T::EPS.to_f64() * mu * 1f64.max((s0 + ds).abs()).max(u3.sqrt());
        let ep = dist(f3(st.position), want) / scale_pos;
        let scale_fr = T::EPS.to_f64() * 1f64.max((s0 + ds).abs()).max(u3.sqrt());
        let ef = (0..3)
            .map(|j| dist(f3(st.frame[j]), dw[j]))
            .fold(0.0, f64::max)
            / scale_fr;
        worst = worst.max(ep).max(ef);
    }
    worst
}

#[test]
fn round_trip_placed_canonical_rods() {
    let mut g = Rng(42);
    // (λ, tP, a, s0): generic, 2D elastica, axis crossing (n = 1), homoclinic, helix,
    // θ = π set (λ = −tP), θ = 0 set (λ = tP), inflexion family, near-straight
    let rods: [(f64, f64, f64); 8] = [
        (0.3, 0.2, 1.5),
        (0.0, 0.0, 0.5),
        (0.75, 0.375, 1.0),
        (0.5, 0.5, 2.0),
        (1.0, 1.0, 1.0),
        (0.4, -0.4, 0.3),
        (0.6, 0.6, 1.2),
        (0.25, 0.5, 1.1875),
    ];
    let mut worst64 = 0.0f64;
    let mut worst32 = 0.0f64;
    let mut helix = 0.0f64;
    let mut tail = 0.0f64;
    for (l, t, a) in rods {
        for s0 in [0.0, 0.37, -1.3, 2.9, 11.0] {
            let e64 = round_trip::<f64>(l, t, a, s0, &mut g);
            let e32 = round_trip::<f32>(l, t, a, s0, &mut g);
            if (l, t, a) == (1.0, 1.0, 1.0) {
                // exact circle: its roots come from the state (the rounded (λ, tP, a) are ε off
                // the helix set, where the root gap is √ε-sensitive)
                helix = helix.max(e64).max(e32);
            } else if (l, t, a) == (0.5, 0.5, 2.0) && s0 > 10.0 {
                // homoclinic tail: the state is e^(−c_Ψ s0) from the axis, and the ODE itself
                // amplifies a perturbation by e^(c_Ψ s0) ≈ 4e4 on the way back to s = 0
                tail = tail.max(e64).max(e32);
            } else {
                worst64 = worst64.max(e64);
                worst32 = worst32.max(e32);
            }
        }
    }
    std::println!(
        "round trip: f64 {worst64:.1}, f32 {worst32:.1}, circle {helix:.1}, homoclinic tail {tail:.0}"
    );
    assert!(helix < 64.0, "circle: {helix}");
    assert!(tail < 4e5, "homoclinic tail {tail}");
    // in eps · μ̃ · max(1, |s|, √u3) (positions) and eps · max(1, |s|, √u3) (frames)
    assert!(worst64 < 256.0, "f64 round trip {worst64}");
    assert!(worst32 < 256.0, "f32 round trip {worst32}");
}

#[test]
fn straight_rods() {
    let k = Stiffness { k0: 1.0, k3: 0.5 };
    // tension along t, moment along t, |λ| < 2 (a = 2, tP = λ: straight, not the homoclinic)
    for (t, lam_expected) in [([0.0, 0.0, 1.0], 0.5), ([0.0, 0.0, -1.0], -0.5)] {
        let rod = WorldRod::from_state(
            k,
            [1.0, 2.0, 3.0],
            t,
            Some([1.0, 0.0, 0.0]),
            [0.0, 0.0, 1.0],
            [0.0, 0.0, 0.5],
        )
        .unwrap();
        let (l, tp, a) = rod.params().unwrap();
        assert_eq!(l, 0.5);
        assert_eq!(tp, lam_expected);
        assert_eq!(a, 2.0 * t[2]);
        for s in [-2.0, 0.5, 7.0] {
            let p = rod.position(s).unwrap();
            assert!(dist(p, add([1.0, 2.0, 3.0], scale(s, t))) < 1e-14 * s.abs().max(1.0));
            // twist rate M·t/K3 about t
            let [d1, _, _] = rod.frame(s).unwrap();
            let ang = 0.5 * t[2] / 0.5 * s;
            let want = [ang.cos(), ang.sin() * t[2], 0.0];
            assert!(dist(d1, want) < 1e-14 * s.abs().max(1.0), "{d1:?} {want:?}");
        }
    }
    // |λ| > 2: Rod::new gives the straight rod itself
    let rod = WorldRod::from_state(
        k,
        [0.0; 3],
        [0.0, 0.0, 1.0],
        None,
        [0.0, 0.0, 1.0],
        [0.0, 0.0, 3.0],
    )
    .unwrap();
    let p = rod.position(2.0).unwrap();
    assert!(dist(p, [0.0, 0.0, 2.0]) < 1e-14);
}

#[test]
fn force_free_rods() {
    let k = Stiffness { k0: 2.0, k3: 1.0 };
    // M = 0: straight line, frame fixed
    let rod = WorldRod::from_state(
        k,
        [1.0, 0.0, 0.0],
        [0.0, 0.6, 0.8],
        None,
        [0.0; 3],
        [0.0; 3],
    )
    .unwrap();
    assert!(rod.params().is_none() && rod.unit_length().is_none() && rod.s_offset().is_none());
    let p = rod.position(5.0).unwrap();
    assert!(dist(p, [1.0, 3.0, 4.0]) < 1e-15);
    assert_eq!(rod.frame(5.0).unwrap(), rod.frame(0.0).unwrap());
    // helix about M: radius |t⊥|/ω, pitch 2π c/ω; curvature ω|t⊥|
    let m = [0.0, 0.0, 1.0];
    let rod = WorldRod::from_state(k, [0.0; 3], [0.6, 0.0, 0.8], None, [0.0; 3], m).unwrap();
    let omega = 0.5;
    let period = 2.0 * core::f64::consts::PI / omega;
    let p = rod.position(period).unwrap();
    assert!(dist(p, [0.0, 0.0, 0.8 * period]) < 1e-14 * period);
    let res = kirchhoff_residual(&rod, k, 5.0);
    assert!(res < 1e-6, "{res}");
    // exact zero force below any threshold, also the f32 path
    let kf = Stiffness {
        k0: 2.0f32,
        k3: 1.0,
    };
    let rod = WorldRod::from_state(
        kf,
        [0.0; 3],
        [0.6, 0.0, 0.8],
        None,
        [0.0; 3],
        [0.0, 0.0, 1.0],
    )
    .unwrap();
    let p = rod.position(period as f32).unwrap();
    assert!(dist(f3(p), [0.0, 0.0, 0.8 * period]) < 1e-5 * period);
}

/// Near F → 0 the elliptic rod and the force-free rod agree to O(F σ³/K0) plus the elastic
/// form's rounding (about ε μ̃ √u3, which grows as F → 0): |Δr| ≤ 1.5 F σ³/(6K0) + 4 ε μ̃ √a at
/// F = 1e-9, 1e-6, 1e-4 K0/L², σ ∈ [−L, L] (elastic closed form only, no near-σ switch).
#[test]
fn near_force_free_agrees() {
    let k = Stiffness { k0: 1.5, k3: 1.0 };
    let (t, m) = ([0.0, 0.6, 0.8], [0.2, -0.3, 0.4]);
    let free = WorldRod::from_state(k, [0.0; 3], t, None, [0.0; 3], m).unwrap();
    let l = 1.0;
    for eps_f in [1e-9, 1e-6, 1e-4] {
        let fmag = eps_f * k.k0 / (l * l);
        let f = scale(fmag, [0.3, -0.8, 0.52]);
        let rod = WorldRod::from_state(k, [0.0; 3], t, None, f, m).unwrap();
        let Shape::Elastic(el) = &rod.shape else {
            panic!("elastic form expected at F = {fmag:e}");
        };
        let mu = rod.unit_length().unwrap();
        let (_, _, a) = rod.params().unwrap();
        let round = 4.0 * f64::EPSILON * mu * a.max(1.0).sqrt();
        let mut worst = 0.0f64;
        let mut worst_f = 0.0f64;
        for i in 1..=8 {
            for s in [l * f64::from(i) / 8.0, -l * f64::from(i) / 8.0] {
                let d = dist(
                    el.displacement_elastic(s).unwrap(),
                    free.position(s).unwrap(),
                );
                let ft = norm(f) * s.abs().powi(3) / (6.0 * k.k0);
                worst = worst.max(d / (1.5 * ft + round));
                worst_f = worst_f.max(d / ft);
            }
        }
        std::println!(
            "F = {fmag:e}: |Δr|/(Fσ³/6K0) ≤ {worst_f:.3}, bound use {worst:.3}, ε μ̃ √a = {:e}",
            round / 4.0
        );
        assert!(worst <= 1.0, "F = {fmag:e}: {worst}");
        if eps_f >= 1e-6 {
            // the F term dominates there: the agreement is O(F σ³/K0), not better, not worse
            assert!(worst_f > 0.05 && worst_f < 1.5, "F = {fmag:e}: {worst_f}");
        }
    }
}

#[test]
fn typed_errors() {
    let k = Stiffness { k0: 1.0, k3: 1.0 };
    let t = [0.0, 0.0, 1.0];
    let e = |k: Stiffness<f64>, t: [f64; 3], d: Option<[f64; 3]>, f: [f64; 3], m: [f64; 3]| {
        WorldRod::from_state(k, [0.0; 3], t, d, f, m).err()
    };
    let z = [0.0; 3];
    assert_eq!(
        e(k, [f64::NAN, 0.0, 1.0], None, z, z),
        Some(WorldError::NotFinite)
    );
    assert_eq!(
        e(k, t, None, [f64::INFINITY, 0.0, 0.0], z),
        Some(WorldError::NotFinite)
    );
    assert_eq!(
        e(k, t, Some([f64::NAN; 3]), z, z),
        Some(WorldError::NotFinite)
    );
    assert_eq!(
        e(Stiffness { k0: 0.0, k3: 1.0 }, t, None, z, z),
        Some(WorldError::NonPositiveStiffness)
    );
    assert_eq!(
        e(Stiffness { k0: 1.0, k3: -1.0 }, t, None, z, z),
        Some(WorldError::NonPositiveStiffness)
    );
    assert_eq!(e(k, [0.0; 3], None, z, z), Some(WorldError::ZeroTangent));
    assert_eq!(
        e(k, [1e-10, 0.0, 0.0], None, z, z),
        Some(WorldError::ZeroTangent)
    );
    assert_eq!(
        e(k, [0.0, 0.0, 1.001], None, z, z),
        Some(WorldError::NonUnitTangent)
    );
    assert_eq!(
        e(k, t, Some([0.0, 0.1, 1.0]), z, z),
        Some(WorldError::NonOrthonormalFrame)
    );
    assert_eq!(
        e(k, t, Some([0.0, 2.0, 0.0]), z, z),
        Some(WorldError::NonOrthonormalFrame)
    );
    // within TOL = √ε: normalized
    let r = WorldRod::from_state(
        k,
        z,
        [0.0, 0.0, 1.0 + 1e-9],
        Some([1.0 + 1e-9, 0.0, 1e-9]),
        z,
        z,
    )
    .unwrap();
    let [d1, _, d3] = r.frame(0.0).unwrap();
    assert!(dist(d1, [1.0, 0.0, 0.0]) < 1e-15 && dist(d3, t) < 1e-15);
    // σ not finite
    let r = WorldRod::from_state(k, z, t, None, [0.0, 1.0, 0.0], [0.1, 0.0, 0.0]).unwrap();
    assert_eq!(r.position(f64::NAN).err(), Some(WorldError::NotFinite));
    assert_eq!(r.state(f64::INFINITY).err(), Some(WorldError::NotFinite));
    // K0/K3 overflows
    let kk = Stiffness {
        k0: 1e300,
        k3: 1e-300,
    };
    assert_eq!(
        e(kk, t, None, [0.0, 1.0, 0.0], [0.1, 0.0, 0.0]),
        Some(WorldError::Frame(crate::FrameError::NotFinite))
    );
}

/// s* sign convention: the canonical rod at s* has u = u0 and u̇ with the world's sign.
#[test]
fn s_star_matches_u_and_sign() {
    let mut g = Rng(7);
    for _ in 0..200 {
        let (rod, (k, _, t, _, f, m)) = random_rod(&mut g);
        let (l, tp, a) = rod.params().unwrap();
        let s = rod.s_offset().unwrap();
        let c = Rod::new(l, tp, a).unwrap();
        let fm = norm(f);
        let ek = scale(1.0 / fm, f);
        let mm = scale(1.0 / (k.k0 * fm).sqrt(), m);
        let rperp = cross(sub(mm, scale(dot(mm, ek), ek)), ek);
        let u0 = dot(rperp, rperp);
        let udot = 2.0 * dot(rperp, t);
        let cyl = c.cylindrical(s).unwrap();
        let scale_u = 1f64.max(c.constants().u3);
        assert!((cyl.u - u0).abs() < 1e-12 * scale_u, "u {} vs {u0}", cyl.u);
        let tc = c.tangent(s).unwrap();
        let pc = c.position(s).unwrap();
        let udot_c = 2.0 * (pc[0] * tc[0] + pc[1] * tc[1]);
        assert!(
            (udot_c - udot).abs() < 1e-9 * scale_u,
            "u̇ {udot_c} vs {udot}"
        );
    }
}

/// f32 against f64 (the f64 rod as the reference for f32, its own error being ~1e-9 of f32's):
/// positions in ε32 · μ̃ · max(1, |σ|/μ̃) (the budget form, 64), on random states and on
/// states near the singular sets.
#[test]
fn f32_against_f64() {
    let mut g = Rng(99);
    let mut states: std::vec::Vec<State> = (0..80).map(|_| random_state(&mut g)).collect();
    let k = Stiffness { k0: 1.3, k3: 0.7 };
    let ez = [0.0, 0.0, 1.0];
    let d1 = [1.0, 0.0, 0.0];
    for (t, f, m) in [
        (ez, [0.0, 1e-4, 1.0], [1e-3, 0.0, 0.2]), // F nearly along t
        ([0.6, 0.0, 0.8], [0.0, 0.0, 2.0], [1e-5, 0.0, 0.5]), // M nearly along F
        ([0.0, 0.6, 0.8], [0.0, 0.0, 1.0], [0.0, 0.4, -0.3]), // M ⟂ t: zero twist
        ([0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0]), // on the axis
        ([0.0, 0.0, -1.0], [0.0, 0.0, 1.0], [0.01, 0.0, 0.3]), // compression
        ([1.0, 0.0, 0.0], [1e-3, 0.0, 0.0], [0.3, 0.1, 0.2]), // small F
    ] {
        let d = if t[0] == 0.0 && t[1] == 0.0 {
            d1
        } else {
            scale(1.0 / norm(cross(t, ez)), cross(t, ez))
        };
        states.push((k, [0.1, -0.2, 0.3], t, d, f, m));
    }
    let mut worst = 0.0f64;
    let mut errs = std::vec::Vec::new();
    for (i, (k, r0, t, d1, f, m)) in states.iter().enumerate() {
        let kt = Stiffness {
            k0: k.k0 as f32,
            k3: k.k3 as f32,
        };
        let w32 = WorldRod::<f32>::from_state(kt, c3(*r0), c3(*t), Some(c3(*d1)), c3(*f), c3(*m))
            .unwrap();
        // the f64 reference from the f32-rounded state
        // (t and d1 re-normalized in f64: f32 rounding is beyond f64's TOL = √ε)
        let tr = f3(c3::<f32>(*t));
        let tr = scale(1.0 / norm(tr), tr);
        let dr = f3(c3::<f32>(*d1));
        let dr = sub(dr, scale(dot(dr, tr), tr));
        let dr = scale(1.0 / norm(dr), dr);
        let w64r = WorldRod::from_state(
            Stiffness {
                k0: f64::from(kt.k0),
                k3: f64::from(kt.k3),
            },
            f3(c3::<f32>(*r0)),
            tr,
            Some(dr),
            f3(c3::<f32>(*f)),
            f3(c3::<f32>(*m)),
        )
        .unwrap();
        let mu = w64r.unit_length().unwrap_or(1.0);
        let mut e = 0.0f64;
        for j in 0..=24 {
            let s = -3.0 + 6.0 * f64::from(j) / 24.0;
            let p32 = f3(w32.position(s as f32).unwrap());
            let p64 = w64r.position(f64::from(s as f32)).unwrap();
            let budget = f64::from(f32::EPSILON) * mu * 1f64.max(s.abs() / mu);
            e = e.max(dist(p32, p64) / budget);
        }
        if e > 64.0 {
            std::println!("state {i}: {e:.1} params {:?} mu {mu}", w64r.params());
        }
        errs.push(e);
        worst = worst.max(e);
    }
    errs.sort_by(f64::total_cmp);
    let p99 = errs[(errs.len() * 99) / 100 - 1];
    let mean = errs.iter().sum::<f64>() / errs.len() as f64;
    std::println!("f32 vs f64 world positions: max {worst:.1} p99 {p99:.1} mean {mean:.2} (eps32 mu max(1,|sigma|/mu))");
    // budget 64
    assert!(worst <= 64.0, "f32 world positions: {worst}");
}

/// Valid input never gives NaN: log-uniform magnitudes over 1e-30 … 1e30 for K0, K3, F, M and σ
/// (f64 and f32 ranges within reason), every result either finite or a typed error.
fn no_nan<T: Real>(lo: f64, hi: f64) -> (usize, usize) {
    let mut g = Rng(2024);
    let mut ok = 0;
    let mut err = 0;
    let lg = |g: &mut Rng| 10f64.powf(g.range(lo, hi));
    for _ in 0..2000 {
        let k = Stiffness {
            k0: T::c(lg(&mut g)),
            k3: T::c(lg(&mut g)),
        };
        let t = g.unit();
        let d = g.unit();
        let d1 = scale(1.0 / norm(cross(t, d)), cross(t, d));
        let f = scale(lg(&mut g), g.unit());
        let m = scale(lg(&mut g), g.unit());
        let r = WorldRod::from_state(k, [T::ZERO; 3], c3(t), Some(c3(d1)), c3(f), c3(m));
        let Ok(r) = r else {
            err += 1;
            continue;
        };
        for _ in 0..4 {
            let s = T::c(lg(&mut g) * if g.next() < 0.5 { -1.0 } else { 1.0 });
            match r.state(s) {
                Ok(st) => {
                    let all = st
                        .position
                        .iter()
                        .chain(st.moment.iter())
                        .chain(st.frame.iter().flatten())
                        .all(|x| x.is_finite());
                    assert!(all, "{st:?} at {s:?}, {k:?} {f:?} {m:?}");
                    ok += 1;
                }
                Err(_) => err += 1,
            }
        }
    }
    (ok, err)
}

#[test]
fn valid_input_never_nan() {
    let (a, b) = no_nan::<f64>(-30.0, 30.0);
    let (c, d) = no_nan::<f32>(-8.0, 8.0);
    std::println!("f64: {a} finite, {b} errors; f32: {c} finite, {d} errors");
}

/// The displacement from s* by the addition theorems (`Anchor::between`) equals the
/// difference of two exact points where that difference does not cancel (moderate rods, the
/// axis not far): within 16 eps·max(1, |s0|, |Δ|, √u3) over several periods and both signs.
#[test]
fn displacement_between_matches_difference() {
    let params = [
        (0.3, 0.2, 1.5),
        (-4.0, -6.0, 21.31731),
        (0.0, 0.0, 0.5),
        (1.0, 0.9, 2.1),
        (2.5, 1.0, 5.0),
        (0.5, 0.5, 2.5),
    ];
    let mut used = 0;
    let mut worst = 0.0f64;
    for &(l, t, a) in &params {
        let rod = Rod::<f64>::new(l, t, a).unwrap();
        for i in 0..24 {
            let s0 = -7.0 + 0.61 * f64::from(i);
            for j in 0..24 {
                let d = -20.0 + 1.73 * f64::from(j);
                let Some(x) = super::displacement::Anchor::between(&rod, s0, d) else {
                    continue;
                };
                used += 1;
                let p1 = rod.position(s0 + d).unwrap();
                let p0 = rod.position(s0).unwrap();
                let sc = s0.abs().max(d.abs()).max(rod.per.r.u3.sqrt()).max(1.0);
                let e = dist(x, sub(p1, p0)) / (f64::EPSILON * sc);
                worst = worst.max(e);
            }
        }
    }
    std::println!("displacement_between vs difference: {used} points, max {worst:.2} eps·scale");
    assert!(used > 1000, "{used}");
    assert!(worst <= 16.0, "{worst}");
}

/// Nearly force-free (|F| = 1e-8 |M|²/K0, |m| ≈ 1e4: the canonical axis ≈ 1e4 μ̃ away): the
/// world displacement agrees with an f64 RK4 integration of the Kirchhoff equations
/// (r' = t, t' = M × t/K0, M' = F × t) within the budget 64 eps·max(1, |σ|/μ̃)·μ̃
/// (was 6.5e3 before the direct displacement and the stable φ̇(0)), beyond σ_p where the
/// force-free switch used to answer with its F σ³/(6K0) error.
#[test]
fn nearly_force_free_direct_displacement() {
    let k = Stiffness {
        k0: 0.2635422967997964,
        k3: 0.19536617174872212,
    };
    let t = [
        0.9652964034396576,
        0.16209420656844178,
        -0.20476406350580506,
    ];
    let d1 = [
        -0.10861969947148517,
        0.9622232421342434,
        0.24965614990099788,
    ];
    let f = [
        -3.0268107307967333e-9,
        7.0218573115928105e-9,
        4.635556167015618e-9,
    ];
    let m = [
        -0.42879446913075137,
        -0.006002229493273085,
        -0.22749614433363377,
    ];
    let rod = WorldRod::from_state(k, [0.0; 3], t, Some(d1), f, m).unwrap();
    let mu = rod.unit_length().unwrap();
    let mut worst = 0.0f64;
    for s in [-1.1628200664556676, 0.9, 2.5] {
        let n = 20000;
        let h = s / f64::from(n);
        let rhs = |y: [f64; 9]| -> [f64; 9] {
            let tt = [y[3], y[4], y[5]];
            let a = cross([y[6], y[7], y[8]], tt);
            let b = cross(f, tt);
            [
                tt[0],
                tt[1],
                tt[2],
                a[0] / k.k0,
                a[1] / k.k0,
                a[2] / k.k0,
                b[0],
                b[1],
                b[2],
            ]
        };
        let step = |y: [f64; 9], k: [f64; 9], c: f64| -> [f64; 9] {
            let mut o = y;
            for (oi, ki) in o.iter_mut().zip(k.iter()) {
                *oi += c * ki;
            }
            o
        };
        let mut y = [0.0, 0.0, 0.0, t[0], t[1], t[2], m[0], m[1], m[2]];
        for _ in 0..n {
            let k1 = rhs(y);
            let k2 = rhs(step(y, k1, 0.5 * h));
            let k3 = rhs(step(y, k2, 0.5 * h));
            let k4 = rhs(step(y, k3, h));
            for i in 0..9 {
                y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
        }
        let p = rod.position(s).unwrap();
        let e = dist(p, [y[0], y[1], y[2]]) / (f64::EPSILON * mu * (s.abs() / mu).max(1.0));
        worst = worst.max(e);
    }
    std::println!("nearly force-free vs RK4: max {worst:.2} eps·max(1,|σ|/μ̃)·μ̃");
    assert!(worst <= 64.0, "{worst}");
}

/// Max over the near-straight stable states of (frame at s* from the closed form, no near-σ
/// switch, against the input frame; canonical tangent of the rod against the frame's d3 at s*),
/// in ε. States: t, F̂ = cos ε t + sin ε p, M̂ = cos ε t + sin ε q with |M| = 3√(K0|F|) (the
/// sleeping top, host-tests world_ivp "t, F, M aligned, stable"), ε from 1e-2 to 1e-12.
fn near_straight_frames<T: Real>() -> (f64, f64) {
    let mut g = Rng(0xD1B5_4A32_D192_ED03);
    let perp = |g: &mut Rng, t: [f64; 3]| {
        let v = g.unit();
        let w = sub(v, scale(dot(v, t), t));
        scale(1.0 / norm(w), w)
    };
    let (mut fmax, mut tmax) = (0.0f64, 0.0f64);
    for _ in 0..4 {
        for e in [1e-2f64, 1e-4, 1e-6, 1e-8, 1e-10, 1e-12] {
            let t = g.unit();
            let (p, q) = (perp(&mut g, t), perp(&mut g, t));
            let (k0, k3, fm) = (g.range(0.5, 2.0), g.range(0.5, 2.0), g.range(0.5, 2.0));
            let f = scale(fm, add(scale(e.cos(), t), scale(e.sin(), p)));
            let m = scale(
                3.0 * (k0 * fm).sqrt(),
                add(scale(e.cos(), t), scale(e.sin(), q)),
            );
            let frame0 = super::unit_frame(c3::<T>(t), Some(c3::<T>(p))).unwrap();
            let el = ivp::Elastic::new(T::c(k0), T::c(k3), frame0, c3::<T>(f), c3::<T>(m))
                .unwrap()
                .unwrap();
            let fr = el.frame_elastic(T::ZERO).unwrap();
            for i in 0..3 {
                fmax = fmax.max(dist(f3(fr[i]), f3(frame0[i])));
            }
            let tc = el.frame.rod().tangent(el.s_star).unwrap();
            let oc = el.frame.orientation(el.s_star).unwrap().d[2];
            tmax = tmax.max(dist(f3(tc), f3(oc)));
        }
    }
    let eps = T::EPS.to_f64();
    (fmax / eps, tmax / eps)
}

/// Near a stable straight twisted rod the rod is built on the state's roots and the frame's
/// θ ≈ 0 constants (δ⁻, δ⁻', λ − tP, ψ(0)) from the state (`ivp::theta_zero_constants`): the
/// closed-form frame at s* gives back the input frame and agrees with the rod's own tangent.
/// Measured (f64 / f32): frame 3.00 / 3.17 ε, tangent 1.08 / 1.98 ε; with the frame from the
/// rounded (λ, tP, a) (commit de74655) 8.5e7 / 4307 ε and 4.2e7 / 3173 ε (off by about ε/θ²).
#[test]
fn near_straight_stable_frames_match_state() {
    let (f64f, f64t) = near_straight_frames::<f64>();
    let (f32f, f32t) = near_straight_frames::<f32>();
    std::println!(
        "near straight: frame(s*) vs input f64 {f64f:.2} / f32 {f32f:.2} eps; rod tangent vs frame d3 f64 {f64t:.2} / f32 {f32t:.2} eps"
    );
    assert!(
        f64f <= 64.0 && f32f <= 64.0,
        "frame(s*) {f64f} / {f32f} eps"
    );
    assert!(f64t <= 64.0 && f32t <= 64.0, "tangent {f64t} / {f32t} eps");
}

/// The f32 state of the world fuzz finding `aligned-critical-twist-position-jump-f32-1`: t ∥ F
/// ∥ M, M antiparallel to F, at the critical twist |M|² = 4K0|F| (|F| = 2, K0 = 2^(25/4), K3 =
/// 2^(−1/16)), rounded to T. Continuity along 1024 μ̃ in steps of μ̃/2: each step moves r by
/// at most its length plus the position budget 64 eps·max(μ̃, |σ|) at both ends. The f32 rod
/// sits within 6e-8 μ̃ of its canonical axis, half a period (s* = 3.5e8) from the canonical
/// origin: differencing r_c(s* + σ/μ̃) − r_c(s*) kept σ/μ̃ only to ulp(s*) = 32, and r(σ)
/// stood at r0 for 16 μ̃, then jumped 32 μ̃ (197 m). Before the anchor at |s*| ≥ 64 this
/// test's f64 state stepped 36 times its budget (its f32 state, rounded from the f32 tangent
/// here rather than the fuzz case's f64 one, 0.21); after, 0.011 and 0.018.
fn critical_twist_continuity<T: Real>() -> f64 {
    let k0 = (25.0f64 / 4.0).exp2();
    let k = Stiffness {
        k0: T::c(k0),
        k3: T::c((-1.0f64 / 16.0).exp2()),
    };
    let t = [
        0.405_323_833_227_157_6,
        0.914_173_185_825_347_9,
        -4.656_612_873e-10,
    ];
    let fm = 2.0;
    let mm = (4.0 * k0 * fm).sqrt();
    let rod = WorldRod::from_state(
        k,
        c3::<T>([0.15, 0.5, -0.75]),
        c3::<T>(t),
        None,
        c3::<T>(scale(fm, t)),
        c3::<T>(scale(-mm, t)),
    )
    .unwrap();
    let l = (k0 / fm).sqrt();
    let eps = T::EPS.to_f64();
    let mut worst = 0.0f64;
    let mut prev = (0.0f64, f3(rod.position(T::ZERO).unwrap()));
    for j in 1..=2048 {
        let s = T::c(l * f64::from(j) / 2.0);
        let sf = s.to_f64();
        let p = f3(rod.position(s).unwrap());
        let step = dist(p, prev.1) - (sf - prev.0);
        let budget = 2.0 * 64.0 * eps * l.max(sf);
        worst = worst.max(step / budget);
        prev = (sf, p);
    }
    worst
}

#[test]
fn critical_twist_aligned_rod_is_continuous() {
    let w64 = critical_twist_continuity::<f64>();
    let w32 = critical_twist_continuity::<f32>();
    std::println!("critical twist continuity: step excess / budget f64 {w64:.3e}, f32 {w32:.3e}");
    assert!(w64 <= 1.0 && w32 <= 1.0, "f64 {w64:e}, f32 {w32:e}");
}

/// A nearly force-free state far from its canonical axis (fuzz finding
/// large-twist-elastic-past-sigma-p-f32-1): t ⟂ F, M nearly along t with |M|/√(K0|F|) = 112, so
/// u0 = 12634 ≫ −u1 = 3.2e-4. In f32, u0 + v1 rounded u1 to 0 and the rod moved at λρ/2 = 8e-3
/// of its speed; u1 from the product of the roots keeps it. The f32 positions agree with f64 to
/// 16 ε32 (μ̃ + |σ|), past σ_p and out to σ = 2L.
#[test]
fn far_from_axis_small_root_kept_in_f32() {
    fn positions<T: Real>() -> [[f64; 3]; 5] {
        let k = Stiffness {
            k0: T::c(2.7262693643569946e-1),
            k3: T::c(1.225732192993164e2),
        };
        let r0 = c3::<T>([-0.09711278975009918, 0.5, -0.75]);
        let t = c3::<T>([0.0, 0.0, -1.0]);
        let f = c3::<T>([-0.017261315137147903, -0.9998509883880615, 0.0]);
        let m = c3::<T>([
            0.001790484064258635,
            4.39539180661086e-5,
            -58.68825912475586,
        ]);
        let rod = WorldRod::from_state(k, r0, t, None, f, m).unwrap();
        [0.004, 0.0047, 0.1, 0.5, 1.0].map(|s| f3(sub(rod.position(T::c(s)).unwrap(), r0)))
    }
    let (p32, p64) = (positions::<f32>(), positions::<f64>());
    let mu = (2.7262693643569946e-1f64).sqrt();
    for (s, (a, b)) in [0.004, 0.0047, 0.1, 0.5, 1.0]
        .iter()
        .zip(p32.iter().zip(&p64))
    {
        let tol = 16.0 * f32::EPSILON as f64 * (mu + s);
        assert!(dist(*a, *b) <= tol, "σ = {s}: f32 {a:?} f64 {b:?}");
        // and the rod moves at unit speed from r0: |r − r0| ≈ σ (curvature ≤ 0.02 here)
        assert!((norm(*b) - s).abs() <= 1e-4 * s, "σ = {s}: f64 {b:?}");
    }
}

/// t ∥ F ∥ M at the critical twist |M|² = 4K0|F| to the rounding (fuzz finding
/// aligned-critical-twist-position-steps-f64-1): the rod is placed on the homoclinic next to its
/// axis (u1 = u2 = 0, u3 = 8.9e-16), where the canonical rod takes s* = −9.1e8 to leave it, and
/// s* + σ/μ̃ kept σ/μ̃ only to ulp(s*) = 2^-23: the positions moved in steps of 2^-23 μ̃ (a chord
/// of h = L/1024 exceeded h by 8 √ε L). Now every chord of h = 1e-3 at 64 points is h within
/// 64 ε (L + |σ|) (the old kernel: off by up to 4 √ε L).
#[test]
fn critical_twist_homoclinic_positions_do_not_step() {
    let k = Stiffness {
        k0: 1.0f64,
        k3: 2.2480027652778233e2,
    };
    let r0 = [0.14918329570209607, 0.5, -0.75];
    let t = [
        -0.9985916019837369,
        0.04929852864038613,
        -0.01960784336552024,
    ];
    let f = [
        -0.3530554466993191,
        0.017429661952068132,
        -0.006932419504101509,
    ];
    let m = [
        -1.1875322380610251,
        0.058626161018312604,
        -0.02331778684013557,
    ];
    let rod = WorldRod::from_state(k, r0, t, None, f, m).unwrap();
    let l = 1.6817928305074292f64;
    let h = 1e-3;
    let eps = f64::EPSILON;
    for i in 0..64 {
        let s = 0.69 + f64::from(i) * 3.7e-4;
        let a = rod.position(s).unwrap();
        let b = rod.position(s + h).unwrap();
        let dr = norm(sub(b, a));
        assert!(
            (dr - h).abs() <= 64.0 * eps * (l + s),
            "σ = {s}: |Δr| − h = {:e} ({} √ε L)",
            dr - h,
            (dr - h) / (eps.sqrt() * l)
        );
    }
}

/// The elastic form's positions follow its own tangent where θ(0) is near π (fuzz regression
/// moment-along-force-theta-near-pi-f32-1: M = −F exactly, t 0.032 rad off −F̂, |m| = 83, the
/// rod through its axis in f32). ψ(0)'s sign from λδ⁻/2 − (λ − tP) cancelled there (both terms
/// ≈ 166) and turned the f32 frame by π about e_k against the positions, so the placement
/// rotated the positions past σ_p: the chord over h = L/1024 beside σ = −1.1e-4 then leaves the
/// midpoint tangent by 2 sin θ ≈ 0.06 (the curvature allows (κh)²/24 ≈ 3e-4).
fn theta_near_pi_chord_off_tangent<T: Real>() -> f64 {
    let k = Stiffness {
        k0: T::c(5.731275270029195e-2),
        k3: T::c(4.259795830723663e-3),
    };
    let f = [
        36.474125531291165,
        -5.335865593528569e-8,
        393.11753095526564,
    ];
    let rod = WorldRod::from_state(
        k,
        c3::<T>([-0.06107469499111176, 0.5, -0.75]),
        c3::<T>([
            -0.07705863556529999,
            0.0253709111080812,
            -0.9967037090100348,
        ]),
        None,
        c3::<T>(f),
        c3::<T>(f.map(|v| -v)),
    )
    .unwrap();
    let Shape::Elastic(e) = &rod.shape else {
        panic!("a loaded rod takes the elastic form");
    };
    let h = e.mu.to_f64() / 1024.0;
    let s1 = -1.1e-4;
    let a = f3(e.displacement_elastic(T::c(s1)).unwrap());
    let b = f3(e.displacement_elastic(T::c(s1 + h)).unwrap());
    let t = f3(e.frame_elastic(T::c(s1 + 0.5 * h)).unwrap()[2]);
    dist(scale(1.0 / h, sub(b, a)), t)
}

#[test]
fn theta_near_pi_positions_follow_the_tangent() {
    for (p, err) in [
        ("f64", theta_near_pi_chord_off_tangent::<f64>()),
        ("f32", theta_near_pi_chord_off_tangent::<f32>()),
    ] {
        assert!(err <= 1e-2, "{p}: chord/h {err} off the midpoint tangent");
    }
}

/// A state on the axis whose shifted cubic puts u3 at a subnormal (fuzz regression
/// aligned-critical-twist-subnormal-u3-f32-1: f32, t ∥ F ∥ M to the rounding at the critical
/// twist |M|² = 4K0|F|, K0/K3 = 189, u2 = u3 = 1e-45) is the straight rod through it: as a
/// helix with those roots its frame was NaN from σ = 4 μ̃ on (the theta quotients' growth
/// overflowed before it cancelled).
#[test]
fn subnormal_radius_is_the_straight_rod() {
    let k = Stiffness {
        k0: 1.5422108254079407f32,
        k3: 8.15838892521417e-3,
    };
    let rod = WorldRod::from_state(
        k,
        [0.14916856724303215, 0.5, -0.75],
        [
            0.007717296100482179,
            -0.9999702212270436,
            1.8673017621040344e-7,
        ],
        Some([
            0.02089404142408548,
            0.0001614370012109878,
            0.9997816826542998,
        ]),
        [
            0.007076791726749801,
            -0.9169767359494685,
            1.7123232657326067e-7,
        ],
        [
            -0.018354926862552322,
            2.3783434037480906,
            -4.441217082702472e-7,
        ],
    )
    .unwrap();
    for s in [-5.2f32, -40.0, 5.2, 40.0] {
        let st = rod.state(s).unwrap();
        assert!(
            st.frame.iter().flatten().all(|v| v.is_finite()),
            "σ = {s}: {st:?}"
        );
        // the straight rod: the tangent stays the state's
        let t0 = rod.tangent(0.0).unwrap();
        let d = dist(f3(st.frame[2]), f3(t0));
        assert!(
            d <= 64.0 * f64::from(f32::EPSILON),
            "σ = {s}: d3 moved by {d}"
        );
    }
}

/// t ∥ F ∥ M at the critical twist |M|² = 4K0|F|, aligned to the rounding of random directions:
/// the state's own cubic has roots of the size of c2's rounding, an orbit of radius of order √ε
/// that the elastic form would build with its Euler angles at θ of that size, d1 then off by
/// about √ε from the first σ on. The straight rod twisting at |M|/K3 about t is the
/// solution there (the tilt is ε, its growth at the critical twist polynomial): d1 and the
/// position within 64 ε·max(1, σ/μ̃) of it (`on_axis` in `state_roots`).
#[test]
fn critical_twist_aligned_to_rounding_is_the_twisted_straight_rod() {
    let mut rng = Rng(0x1234_5678_9abc_def1);
    for _ in 0..16 {
        let (k0, k3, f) = (
            rng.range(0.5, 2.0),
            rng.range(0.5, 2.0),
            rng.range(0.1, 2.0),
        );
        let m = 2.0 * (k0 * f).sqrt();
        let t = rng.unit();
        let t = scale(1.0 / norm(t), t);
        let p = rng.unit();
        let d1 = sub(p, scale(dot(p, t), t));
        let d1 = scale(1.0 / norm(d1), d1);
        let d2 = cross(t, d1);
        let k = Stiffness { k0, k3 };
        let rod = WorldRod::from_state(k, [0.0; 3], t, Some(d1), scale(f, t), scale(m, t)).unwrap();
        let mu = (k0 / f).sqrt();
        for s in [1e-3, 0.1, 1.0, 5.0].map(|s| s * mu) {
            let st = rod.state(s).unwrap();
            let ang = m * s / k3;
            let want = add(scale(ang.cos(), d1), scale(ang.sin(), d2));
            let tol = 64.0 * f64::EPSILON * (s / mu).max(1.0);
            let e1 = norm(sub(st.frame[0], want));
            let ep = norm(sub(st.position, scale(s, t))) / mu;
            assert!(
                e1 <= tol && ep <= tol,
                "σ = {s}: d1 off by {e1:e}, r by {ep:e} μ̃ (tol {tol:e})"
            );
        }
    }
}
