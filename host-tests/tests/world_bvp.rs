//! Boundary-value problems on world rods (`WorldRod::clamped`, `WorldRod::pinned`) against the
//! project's independent MPFR integration of the Kirchhoff equations
//! (`host_tests::mp_kirchhoff`, Taylor series at 320 bits, nothing of the closed form).
//!
//! Round trips: a base state (pose and loads) is integrated in MPFR to σ = L; the tip pose,
//! rounded to T, is the target; the kernel solves the boundary-value problem back from the two
//! poses; the recovered base loads are integrated in MPFR again and must reproduce the target
//! tip pose to 1e-10 L (f64) / 1e-4 L (f32) in position and 1e-10 / 1e-4 rad in rotation.
//! Warm-started from the generating loads perturbed by 1e-3 (relative), the recovered loads must
//! equal the generating ones within the conditioning bound
//! |Δx| ≤ C · (ε_target + tol), C = 1e4 (the measured κ(J) over the sets is printed: a larger
//! κ would show here as a failure); from no guess the solver may find another branch, which
//! must still reproduce the target, and must converge on every case of the sets.
//! Pinned problems are generated from the tip (state r1, frame, F, M = 0) integrated back to
//! the base (σ = −L).
//!
//! Sets: random (K0 ∈ [1e-2, 10], K3/K0 ∈ [0.5, 2], L ∈ [0.1, 3], |F| L²/K0 ∈ [0.1, 10],
//! |M| L/K0 ∈ [0.1, 3]); near the degenerate sets: nearly force-free (|F| L²/K0 = 1e-8),
//! F ∥ t, M ∥ F, nearly straight (F ∥ t ∥ M perturbed by 1e-6); strongly buckled (a tip at
//! 0.1 L from the base, solved cold, then checked in MPFR).
//!
//! Stability: the straight clamped–clamped rod loses stability at the Euler load 4π² K0/L²,
//! the straight clamped–pinned one at 20.19 K0/L² (tan x = x), the straight twisted clamped
//! rod at M L/K0 = 8.9868 (tan(x/2) = x/2); the buckled end-shortening branches: first mode
//! stable, second (antisymmetric, higher force) unstable; the kernel's verdict against Jacobi's
//! determinant from MPFR integrations (README rod, buckled and random cold solutions); a fold of
//! a planar end-rotation family located by continuation and confirmed in MPFR by the √ law of
//! the far-end Jacobian's conditioning; the stability test's resolution limit on a tensioned
//! end-rotation family (conservative verdicts only, below a conditioning ratio of 1e-5).
//!
//! Run: `cargo test -p host-tests --test world_bvp -- --nocapture`.
#![allow(clippy::needless_range_loop)]

use elastica::{BvpError, BvpOptions, Clamped, Guess, Loads, Pose, Stiffness, WorldRod};
use elastica_real::Real;
use host_tests::mp_kirchhoff::{KState, Kirchhoff};
use host_tests::prec_name;
use host_tests::rng::Rng;
use host_tests::vec3::{add, cross, dot, norm, scale, sub, unit};

fn random_frame(rng: &mut Rng) -> [[f64; 3]; 3] {
    let t = unit([
        rng.uniform(-1.0, 1.0),
        rng.uniform(-1.0, 1.0),
        rng.uniform(-1.0, 1.0),
    ]);
    let v = [
        rng.uniform(-1.0, 1.0),
        rng.uniform(-1.0, 1.0),
        rng.uniform(-1.0, 1.0),
    ];
    let d1 = unit(sub(v, scale(dot(v, t), t)));
    [d1, cross(t, d1), t]
}

fn random_unit(rng: &mut Rng) -> [f64; 3] {
    random_frame(rng)[2]
}

/// A generated problem: base pose, generating base loads, the MPFR tip state.
#[derive(Clone, Debug)]
struct Case {
    k0: f64,
    k3: f64,
    len: f64,
    base: [[f64; 3]; 4], // r0, d1, d2, t
    force: [f64; 3],
    moment: [f64; 3],
    tip: [[f64; 3]; 4], // r1, d1, d2, t (MPFR, rounded to f64)
    note: &'static str,
}

impl Case {
    /// A case from the base pose [`z_base`] with base loads (f, m) to `tip`.
    fn from_z_base(
        (k0, k3, len): (f64, f64, f64),
        tip: &Pose<f64>,
        f: [f64; 3],
        m: [f64; 3],
        note: &'static str,
    ) -> Case {
        Case {
            k0,
            k3,
            len,
            base: [[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
            force: f,
            moment: m,
            tip: [
                tip.position,
                tip.d1,
                cross(tip.tangent, tip.d1),
                tip.tangent,
            ],
            note,
        }
    }

    /// The case's stiffness, length and base pose rounded to T.
    fn rod_in<T: Real>(&self) -> (Stiffness<T>, T, Pose<T>) {
        let k = Stiffness {
            k0: T::c(self.k0),
            k3: T::c(self.k3),
        };
        (k, T::c(self.len), pose::<T>(&self.base))
    }
}

/// K0 = 1 and the given K3.
fn unit_k0(k3: f64) -> Stiffness<f64> {
    Stiffness { k0: 1.0, k3 }
}

/// The base pose of the hand-made problems: at the origin, tangent ẑ, d1 x̂.
fn z_base() -> Pose<f64> {
    Pose {
        position: [0.0; 3],
        tangent: [0.0, 0.0, 1.0],
        d1: [1.0, 0.0, 0.0],
    }
}

/// [`z_base`] moved to the height z on its axis.
fn on_z_axis(z: f64) -> Pose<f64> {
    Pose {
        position: [0.0, 0.0, z],
        ..z_base()
    }
}

fn f64s(v: &[rug::Float; 3]) -> [f64; 3] {
    [v[0].to_f64(), v[1].to_f64(), v[2].to_f64()]
}

/// MPFR state at σ from a state (r, d1, t, M) with force F.
fn integrate(
    k0: f64,
    k3: f64,
    f: [f64; 3],
    r: [f64; 3],
    d1: [f64; 3],
    t: [f64; 3],
    m: [f64; 3],
    sigma: f64,
) -> ([[f64; 3]; 4], [f64; 3]) {
    let sys = Kirchhoff::new(k0, k3, f);
    let y0 = KState::from_f64(r, t, d1, m);
    let s = sys.solve(&y0, &[sigma]).states.remove(0);
    (
        [f64s(&s.r), f64s(&s.d[0]), f64s(&s.d[1]), f64s(&s.d[2])],
        f64s(&s.m),
    )
}

fn clamped_case(
    k0: f64,
    k3: f64,
    len: f64,
    fr: [[f64; 3]; 3],
    r0: [f64; 3],
    f: [f64; 3],
    m: [f64; 3],
    note: &'static str,
) -> Case {
    let (tip, _) = integrate(k0, k3, f, r0, fr[0], fr[2], m, len);
    Case {
        k0,
        k3,
        len,
        base: [r0, fr[0], fr[1], fr[2]],
        force: f,
        moment: m,
        tip,
        note,
    }
}

/// A random rod end: K0 ∈ [1e-2, 10] (log-uniform), K3 = K0/U[0.5, 2], L ∈ [0.1, 3]
/// (log-uniform), a random frame, a position in [−1, 1]³ and a force with |F| L²/K0 log-uniform
/// in [0.1, `f_max`] (the draws in this order).
type RodEnd = (f64, f64, f64, [[f64; 3]; 3], [f64; 3], [f64; 3]);
fn random_end(rng: &mut Rng, f_max: f64) -> RodEnd {
    let k0 = rng.log_uniform(1e-2, 10.0);
    let k3 = k0 / rng.uniform(0.5, 2.0);
    let len = rng.log_uniform(0.1, 3.0);
    let fr = random_frame(rng);
    let r = [
        rng.uniform(-1.0, 1.0),
        rng.uniform(-1.0, 1.0),
        rng.uniform(-1.0, 1.0),
    ];
    let f = scale(
        rng.log_uniform(0.1, f_max) * k0 / (len * len),
        random_unit(rng),
    );
    (k0, k3, len, fr, r, f)
}

fn random_clamped(rng: &mut Rng, n: usize) -> Vec<Case> {
    (0..n)
        .map(|_| {
            let (k0, k3, len, fr, r0, f) = random_end(rng, 10.0);
            let m = scale(rng.log_uniform(0.1, 3.0) * k0 / len, random_unit(rng));
            clamped_case(k0, k3, len, fr, r0, f, m, "random")
        })
        .collect()
}

/// States next to the degenerate parametrizations.
fn degenerate_clamped(rng: &mut Rng) -> Vec<Case> {
    let mut v = Vec::new();
    for _ in 0..3 {
        let (k0, k3, len) = (1.3, 0.9, 1.1);
        let fr = random_frame(rng);
        let t = fr[2];
        let r0 = [0.2, -0.1, 0.3];
        let fs = k0 / (len * len);
        let ms = k0 / len;
        let m = scale(rng.uniform(0.5, 2.0) * ms, random_unit(rng));
        let case = |f, m, note| clamped_case(k0, k3, len, fr, r0, f, m, note);
        // nearly force-free
        v.push(case(
            scale(1e-8 * fs, random_unit(rng)),
            m,
            "nearly force-free",
        ));
        // F ∥ t (tension and compression)
        let sgn = if rng.unit() < 0.5 { -1.0 } else { 1.0 };
        v.push(case(scale(sgn * rng.uniform(0.5, 5.0) * fs, t), m, "F ∥ t"));
        // M ∥ F
        let fdir = random_unit(rng);
        v.push(case(scale(2.0 * fs, fdir), scale(0.7 * ms, fdir), "M ∥ F"));
        // nearly straight: F ∥ t ∥ M perturbed by 1e-6
        let p = scale(1e-6, random_unit(rng));
        v.push(case(
            scale(-2.0 * fs, add(t, p)),
            scale(1.5 * ms, t),
            "nearly straight",
        ));
    }
    v
}

fn pose<T: Real>(p: &[[f64; 3]; 4]) -> Pose<T> {
    let c = |v: [f64; 3]| v.map(T::c);
    Pose {
        position: c(p[0]),
        tangent: c(p[3]),
        d1: c(p[1]),
    }
}

fn to64<T: Real>(v: [T; 3]) -> [f64; 3] {
    v.map(|x| x.to_f64())
}

/// The MPFR tip of recovered base loads against the target: (|Δr|/L, |Δθ|).
fn mp_tip_error(c: &Case, f: [f64; 3], m: [f64; 3]) -> (f64, f64) {
    let (tip, _) = integrate(c.k0, c.k3, f, c.base[0], c.base[1], c.base[3], m, c.len);
    let dp = norm(sub(tip[0], c.tip[0])) / c.len;
    // small rotation: ½ Σ t_i × d_i
    let mut w = [0.0; 3];
    for i in 1..4 {
        w = add(w, cross(c.tip[i], tip[i]));
    }
    (dp, 0.5 * norm(w))
}

/// ‖J⁻¹‖_F of the scaled problem at the base loads (J = ∂(residual)/∂(F L²/K0, M0 L/K0), or
/// ∂(r(L)/L)/∂(F L²/K0) pinned with M0 = F × (r0 − r1)), by central differences of the public
/// closed-form map in f64: the conditioning of the recovered loads, |Δx| ≤ ‖J⁻¹‖ |Δr|.
fn inv_norm(c: &Case, f: [f64; 3], m: [f64; 3], pinned: Option<[f64; 3]>) -> f64 {
    let k = Stiffness { k0: c.k0, k3: c.k3 };
    let fs = c.k0 / (c.len * c.len);
    let ms = c.k0 / c.len;
    let n = if pinned.is_some() { 3 } else { 6 };
    let res = |x: &[f64; 6]| -> [f64; 6] {
        let ff = [x[0] * fs, x[1] * fs, x[2] * fs];
        let mm = match pinned {
            Some(r1) => cross(ff, sub(c.base[0], r1)),
            None => [x[3] * ms, x[4] * ms, x[5] * ms],
        };
        let rod = WorldRod::from_state(k, c.base[0], c.base[3], Some(c.base[1]), ff, mm).unwrap();
        let st = rod.state(c.len).unwrap();
        let p = scale(1.0 / c.len, st.position);
        let mut w = [0.0; 3];
        for i in 0..3 {
            w = add(w, cross(c.tip[i + 1], st.frame[i]));
        }
        [p[0], p[1], p[2], 0.5 * w[0], 0.5 * w[1], 0.5 * w[2]]
    };
    let x0 = [
        f[0] / fs,
        f[1] / fs,
        f[2] / fs,
        m[0] / ms,
        m[1] / ms,
        m[2] / ms,
    ];
    let mut j = vec![vec![0.0; n]; n];
    for col in 0..n {
        let h = 1e-5 * x0[col].abs().max(1.0);
        let (mut xp, mut xm) = (x0, x0);
        xp[col] += h;
        xm[col] -= h;
        let (rp, rm) = (res(&xp), res(&xm));
        for row in 0..n {
            j[row][col] = (rp[row] - rm[row]) / (2.0 * h);
        }
    }
    frobenius_inverse(j)
}

/// Budget for the reproduced tip pose: 1e-10 (f64), 1e-4 (f32), per unit length / radian.
fn budget<T: Real>() -> f64 {
    if T::MANTISSA_DIGITS == 24 {
        1e-4
    } else {
        1e-10
    }
}

/// The MPFR tip error max(|Δr|/L, |Δθ|) of the solution's base loads (the `solve` of `set`),
/// asserted within `budget`.
fn checked_tip_error<T: Real>(
    c: &Case,
    s: &Clamped<T>,
    budget: f64,
    set: &str,
    solve: &str,
) -> f64 {
    let (dp, dw) = mp_tip_error(c, to64(s.base.force), to64(s.base.moment));
    assert!(
        dp <= budget && dw <= budget,
        "{set} {} {solve}: tip {dp:e} {dw:e}",
        c.note
    );
    dp.max(dw)
}

fn round_trips<T: Real>(cases: &[Case], set: &str) {
    let budget = budget::<T>();
    let tol = BvpOptions::<T>::default().tol.to_f64();
    let (mut worst_cold, mut worst_warm, mut worst_load) = (0.0f64, 0.0f64, 0.0f64);
    let mut worst_kappa = 0.0f64;
    let mut cold_fail = Vec::new();
    let mut evals = (0u32, 0u32, 0usize);
    for c in cases {
        let (k, len, base) = c.rod_in::<T>();
        let tip = pose::<T>(&c.tip);
        let fs = c.k0 / (c.len * c.len);
        let ms = c.k0 / c.len;
        // warm start near the true branch
        let g = Loads {
            force: add(c.force, scale(1e-3 * fs, [0.3, -0.5, 0.2])).map(T::c),
            moment: add(c.moment, scale(1e-3 * ms, [-0.4, 0.1, 0.6])).map(T::c),
        };
        let o = BvpOptions {
            stability: false,
            ..BvpOptions::default()
        };
        let s = match WorldRod::clamped_with(k, len, base, tip, Guess::Loads(g), &o) {
            Ok(s) => s,
            // nearly straight compressed twisted rods (F ∥ t ∥ M with |M|² < 4 K0 |F|, perturbed
            // by 1e-6): the closed-form tip itself is only accurate to ~1e-10 L there (world_ivp's
            // aligned SHORTFALL, the straight rod meeting the homoclinic: 1.5e6 ε), so the
            // residual floors above tol; the typed error carries it (measured ≤ 4.7e-10)
            Err(BvpError::NoConvergence { residual, .. }) if c.note == "nearly straight" => {
                println!("SHORTFALL|world bvp clamped warm|nearly straight|{}|residual floor {residual:.2e} > tol {tol:.1e}", prec_name::<T>());
                assert!(residual <= 1e-9);
                continue;
            }
            Err(e) => panic!("{set} {}: warm solve failed: {e} ({c:?})", c.note),
        };
        assert!(s.residual.to_f64() <= tol);
        worst_warm = worst_warm.max(checked_tip_error(c, &s, budget, set, "warm"));
        // recovered loads against the generating ones (scaled units)
        let dl = (norm(sub(to64(s.base.force), c.force)) / fs)
            .max(norm(sub(to64(s.base.moment), c.moment)) / ms);
        worst_load = worst_load.max(dl);
        // the conditioning bound: the target is the MPFR tip rounded to T (≤ ε per unit
        // length), the solve stops at tol, both amplified by ‖J⁻¹‖ (×4: the estimate's
        // difference error and the norms' mismatch)
        let kinv = inv_norm(c, c.force, c.moment, None);
        worst_kappa = worst_kappa.max(kinv);
        let load_tol = 4.0 * kinv * (tol + T::EPS.to_f64());
        assert!(
            dl <= load_tol,
            "{set} {} loads differ by {dl:e} > {load_tol:e}",
            c.note
        );
        evals.0 += s.evaluations;
        // cold: no guess
        match WorldRod::clamped_with(k, len, base, tip, Guess::None, &o) {
            Ok(s) => {
                worst_cold = worst_cold.max(checked_tip_error(c, &s, budget, set, "cold"));
                evals.1 += s.evaluations;
                evals.2 += 1;
            }
            Err(BvpError::NoConvergence { residual, .. }) => cold_fail.push(residual),
            Err(e) => panic!("{set} {}: cold solve: {e}", c.note),
        }
    }
    println!(
        "ACCURACY|world bvp clamped|{set}|{}|tip (warm) {worst_warm:.2e} (cold) {worst_cold:.2e} (budget {budget:e})|loads vs generating {worst_load:.2e} (max ‖J⁻¹‖ {worst_kappa:.2e})|evaluations warm {:.1} cold {:.1} per solve|cold failures {} of {}",
        prec_name::<T>(),
        f64::from(evals.0) / cases.len() as f64,
        f64::from(evals.1) / evals.2.max(1) as f64,
        cold_fail.len(),
        cases.len()
    );
    // the cold solve (the small-deflection rod, else continuation from the circle, else from
    // the small-deflection rod's tip pose) converges on every case of these sets
    assert!(
        cold_fail.is_empty(),
        "{set} {}: cold failures {cold_fail:?}",
        prec_name::<T>()
    );
}

#[test]
fn clamped_round_trips_f64() {
    let mut rng = Rng::new(0xb4b);
    let cases = random_clamped(&mut rng, 16);
    round_trips::<f64>(&cases, "random");
    let deg = degenerate_clamped(&mut rng);
    round_trips::<f64>(&deg, "degenerate");
}

/// A larger cold set of the random distribution (its own seed): every case converges from no
/// guess and reproduces the target in MPFR.
#[test]
fn clamped_cold_set_f64_f32() {
    let cases = random_clamped(&mut Rng::new(0xc01d), 64);
    round_trips::<f64>(&cases, "random 64");
    round_trips::<f32>(&cases, "random 64");
}

#[test]
fn clamped_round_trips_f32() {
    let cases = random_clamped(&mut Rng::new(0xb4b), 12);
    round_trips::<f32>(&cases, "random");
}

/// Pinned: generated from the tip (M(L) = 0), integrated back to the base.
fn pinned_cases(rng: &mut Rng, n: usize) -> Vec<(Case, [f64; 3])> {
    (0..n)
        .map(|_| {
            let (k0, k3, len, fr, r1, f) = random_end(rng, 8.0);
            let (b, m0) = integrate(k0, k3, f, r1, fr[0], fr[2], [0.0; 3], -len);
            let c = Case {
                k0,
                k3,
                len,
                base: b,
                force: f,
                moment: m0,
                tip: [r1, fr[0], fr[1], fr[2]],
                note: "pinned",
            };
            (c, r1)
        })
        .collect()
}

fn pinned_round_trips<T: Real>(cases: &[(Case, [f64; 3])]) {
    let budget = budget::<T>();
    let mut worst = 0.0f64;
    let mut worst_load = 0.0f64;
    let mut cold_ok = 0;
    for (c, r1) in cases {
        let (k, len, base) = c.rod_in::<T>();
        let fs = c.k0 / (c.len * c.len);
        let g = Loads {
            force: add(c.force, scale(1e-3 * fs, [0.2, 0.4, -0.3])).map(T::c),
            moment: [T::ZERO; 3],
        };
        let o = BvpOptions {
            stability: false,
            ..BvpOptions::default()
        };
        let s = WorldRod::pinned_with(k, len, base, r1.map(T::c), Guess::Loads(g), &o)
            .unwrap_or_else(|e| panic!("pinned warm: {e} {c:?}"));
        // MPFR from the recovered loads: tip position and tip moment
        let (tip, mt) = integrate(
            c.k0,
            c.k3,
            to64(s.base.force),
            c.base[0],
            c.base[1],
            c.base[3],
            to64(s.base.moment),
            c.len,
        );
        let dp = norm(sub(tip[0], *r1)) / c.len;
        let dm = norm(mt) * c.len / c.k0 / (norm(c.force) / fs).max(1.0);
        worst = worst.max(dp.max(dm));
        assert!(
            dp <= budget && dm <= budget,
            "pinned: tip {dp:e} moment {dm:e}"
        );
        let dl = norm(sub(to64(s.base.force), c.force)) / fs;
        worst_load = worst_load.max(dl);
        let kinv = inv_norm(c, c.force, c.moment, Some(*r1));
        let tol = BvpOptions::<T>::default().tol.to_f64();
        let load_tol = 4.0 * kinv * (tol + T::EPS.to_f64());
        assert!(
            dl <= load_tol,
            "pinned: force differs by {dl:e} > {load_tol:e}"
        );
        if WorldRod::pinned_with(k, len, base, r1.map(T::c), Guess::None, &o).is_ok() {
            cold_ok += 1;
        }
    }
    println!(
        "ACCURACY|world bvp pinned|random|{}|tip (warm) {worst:.2e} (budget {budget:e})|force vs generating {worst_load:.2e}|cold converged {cold_ok} of {}",
        prec_name::<T>(),
        cases.len()
    );
    assert_eq!(
        cold_ok,
        cases.len(),
        "cold pinned {cold_ok} of {}",
        cases.len()
    );
}

#[test]
fn pinned_round_trips_f64_f32() {
    let mut rng = Rng::new(0x9e3);
    let cases = pinned_cases(&mut rng, 12);
    pinned_round_trips::<f64>(&cases);
    pinned_round_trips::<f32>(&cases);
}

/// Strongly buckled: tip at 0.1 L from the base, solved from no guess; checked in MPFR.
#[test]
fn strongly_buckled() {
    let (k, base) = (unit_k0(0.8), z_base());
    let tips = [
        on_z_axis(0.1),
        Pose {
            position: [0.06, 0.0, 0.08],
            tangent: [0.0, 0.0, -1.0],
            d1: [1.0, 0.0, 0.0],
        },
        Pose {
            position: [0.0, 0.1, 0.0],
            tangent: [0.0, 1.0, 0.0],
            d1: [1.0, 0.0, 0.0],
        },
    ];
    let mut solved = 0;
    for tip in tips {
        match WorldRod::clamped(k, 1.0, base, tip, Guess::None) {
            Ok(s) => {
                let c = Case::from_z_base(
                    (1.0, 0.8, 1.0),
                    &tip,
                    s.base.force,
                    s.base.moment,
                    "buckled",
                );
                let (dp, dw) = mp_tip_error(&c, s.base.force, s.base.moment);
                println!(
                    "buckled {:?}: tip {dp:.2e} {dw:.2e}, F {:?}, stable {:?}, evaluations {}",
                    tip.position, s.base.force, s.stable, s.evaluations
                );
                assert!(dp <= 1e-10 && dw <= 1e-10);
                solved += 1;
            }
            Err(e) => println!("buckled {:?}: {e}", tip.position),
        }
    }
    assert_eq!(solved, 3, "strongly buckled: {solved} of 3 solved");
}

/// Euler and Greenhill: straight rods change stability at the classical loads.
#[test]
fn euler_and_greenhill() {
    let (k, base) = (unit_k0(0.7), z_base());
    let tip = on_z_axis(1.0);
    let pi2 = std::f64::consts::PI.powi(2);
    for (crit, pinned) in [(4.0 * pi2, false), (20.190_728_556_4, true)] {
        for f in [0.5, 0.98, 1.02, 1.5] {
            let g = Guess::Loads(Loads {
                force: [0.0, 0.0, -f * crit],
                moment: [0.0; 3],
            });
            let s = if pinned {
                WorldRod::pinned(k, 1.0, base, [0.0, 0.0, 1.0], g).unwrap()
            } else {
                WorldRod::clamped(k, 1.0, base, tip, g).unwrap()
            };
            assert_eq!(
                s.iterations, 0,
                "the straight rod solves the problem exactly"
            );
            assert_eq!(s.stable, Some(f < 1.0), "pinned {pinned}: P = {f} P_cr");
        }
    }
    // twisted straight rod, clamped: M L/K0 = 8.9868 (tan(x/2) = x/2)
    for m in [8.8f64, 9.2] {
        let a = m / 0.7;
        let tipt = Pose {
            position: [0.0, 0.0, 1.0],
            tangent: [0.0, 0.0, 1.0],
            d1: [a.cos(), a.sin(), 0.0],
        };
        let g = Guess::Loads(Loads {
            force: [0.0; 3],
            moment: [0.0, 0.0, m],
        });
        let s = WorldRod::clamped(k, 1.0, base, tipt, g).unwrap();
        assert_eq!(s.stable, Some(m < 8.9868), "twist {m}");
    }
}

/// The buckled end-shortening branches of the clamped rod: the first mode (force → 4π² K0/L²
/// as the shortening → 0) is stable up to the rotation about the axis, the antisymmetric
/// second mode (force → 8.18 π² K0/L²) unstable.
#[test]
fn buckled_branches() {
    let (k, base) = (unit_k0(0.7), z_base());
    let pi2 = std::f64::consts::PI.powi(2);
    let tip = on_z_axis(0.999);
    // first mode from a guess near the Euler load with a small bending moment
    let g1 = Guess::Loads(Loads {
        force: [0.0, 0.0, -4.0 * pi2],
        moment: [0.0, 0.4, 0.0],
    });
    let s1 = WorldRod::clamped(k, 1.0, base, tip, g1).unwrap();
    let p1 = -s1.base.force[2];
    println!(
        "first mode: P = {:.4} π² K0/L², stable {:?}",
        p1 / pi2,
        s1.stable
    );
    assert!((p1 / pi2 - 4.0).abs() < 0.05);
    assert_eq!(s1.stable, Some(true));
    // second mode: a lateral force and moment guess near 8.18 π²
    let g2 = Guess::Loads(Loads {
        force: [1.0, 0.0, -8.18 * pi2],
        moment: [0.0, 0.0, 0.0],
    });
    if let Ok(s2) = WorldRod::clamped(k, 1.0, base, tip, g2) {
        let p2 = -s2.base.force[2];
        println!(
            "second branch: P = {:.4} π² K0/L², stable {:?}",
            p2 / pi2,
            s2.stable
        );
        if p2 / pi2 > 6.0 {
            assert_eq!(s2.stable, Some(false));
        }
    }
}

/// Typed errors: unreachable, NaN, zero length; the claimed residual is the measured one.
#[test]
fn errors_and_claims() {
    let (k, base) = (unit_k0(1.0), z_base());
    let far = on_z_axis(1.2);
    assert!(matches!(
        WorldRod::clamped(k, 1.0, base, far, Guess::None),
        Err(BvpError::Unreachable { .. })
    ));
    let nan = Pose {
        position: [f64::NAN, 0.0, 0.5],
        ..base
    };
    assert_eq!(
        WorldRod::clamped(k, 1.0, base, nan, Guess::None).err(),
        Some(BvpError::NotFinite)
    );
    assert_eq!(
        WorldRod::pinned(k, 0.0, base, [0.0, 0.0, 0.5], Guess::None).err(),
        Some(BvpError::NonPositiveLength)
    );
    // a tip at distance L off the tangent's line: no rod reaches it
    let side = Pose {
        position: [1.0, 0.0, 0.0],
        tangent: [1.0, 0.0, 0.0],
        d1: [0.0, 0.0, -1.0],
    };
    let e = WorldRod::clamped(k, 1.0, base, side, Guess::None).unwrap_err();
    assert!(matches!(e, BvpError::NoConvergence { .. }), "{e:?}");
    // claimed residual = measured
    let tip = Pose {
        position: [0.3, 0.2, 0.7],
        tangent: [0.6, 0.0, 0.8],
        d1: [0.0, 1.0, 0.0],
    };
    let s = WorldRod::clamped(k, 1.0, base, tip, Guess::None).unwrap();
    let st = s.rod.state(1.0).unwrap();
    let dp = norm(sub(st.position, tip.position));
    assert!(
        dp <= s.residual * (1.0 + 1e-12) + 1e-300,
        "{dp} {}",
        s.residual
    );
}

/// det of an n × n matrix (Gaussian elimination, partial pivoting) over the product of its
/// row norms (so that the value is O(1) for a well-conditioned matrix).
fn det_ratio(mut a: Vec<Vec<f64>>) -> f64 {
    let n = a.len();
    let mut scale = 1.0;
    for r in &a {
        scale *= r.iter().map(|v| v * v).sum::<f64>().sqrt();
    }
    let mut d = 1.0;
    for col in 0..n {
        let p = (col..n)
            .max_by(|&x, &y| a[x][col].abs().total_cmp(&a[y][col].abs()))
            .unwrap();
        if p != col {
            a.swap(col, p);
            d = -d;
        }
        let piv = a[col][col];
        d *= piv;
        if piv == 0.0 {
            return 0.0;
        }
        for row in col + 1..n {
            let f = a[row][col] / piv;
            for q in col..n {
                a[row][q] -= f * a[col][q];
            }
        }
    }
    d / scale
}

/// Jacobi's clamped–clamped determinant in MPFR, independent of the kernel's closed form and of
/// its stability code: the Hadamard ratio det J / Π|rows| of
/// J(σ) = ∂(r(σ)/L, θ(σ))/∂(F L²/K0, M0 L/K0) at `n` samples σ_k = k L/n, the base pose held,
/// the columns central differences in MPFR (h = 1e-8 scaled: truncation ~1e-16, the
/// integrator's 2^-80 tolerance ~1e-17 after the division) of MPFR Kirchhoff integrations,
/// θ by ½ Σ d_i × d_i' (error O(h²)); and the conditioning ratio 1/(‖J‖_F ‖J⁻¹‖_F) at σ = L.
fn mp_conjugate_dets(c: &Case, f: [f64; 3], m: [f64; 3], n: usize) -> (Vec<(f64, f64)>, f64) {
    use host_tests::mp_kirchhoff::{cross as mcross, V3};
    use rug::Float;
    let fs = c.k0 / (c.len * c.len);
    let ms = c.k0 / c.len;
    let sig: Vec<f64> = (1..=n).map(|k| c.len * k as f64 / n as f64).collect();
    let run = |ff: [f64; 3], mm: [f64; 3]| -> Vec<KState> {
        let sys = Kirchhoff::new(c.k0, c.k3, ff);
        let y0 = KState::from_f64(c.base[0], c.base[3], c.base[1], mm);
        sys.solve(&y0, &sig).states
    };
    let h = 1e-8;
    let diff = |a: &V3, b: &V3| -> [f64; 3] {
        [0, 1, 2].map(|i| Float::with_val(host_tests::PREC, &a[i] - &b[i]).to_f64())
    };
    let mut cols: Vec<Vec<[f64; 6]>> = Vec::new();
    for col in 0..6 {
        let e = |s: f64| {
            let mut v = [0.0; 3];
            v[col % 3] = s;
            v
        };
        let (p, q) = if col < 3 {
            (run(add(f, e(h * fs)), m), run(sub(f, e(h * fs)), m))
        } else {
            (run(f, add(m, e(h * ms))), run(f, sub(m, e(h * ms))))
        };
        cols.push(
            p.iter()
                .zip(q.iter())
                .map(|(a, b)| {
                    let dr = scale(1.0 / (2.0 * h * c.len), diff(&a.r, &b.r));
                    let mut w = [0.0; 3];
                    for i in 0..3 {
                        w = add(w, f64s(&mcross(&b.d[i], &a.d[i])));
                    }
                    let w = scale(0.5 / (2.0 * h), w);
                    [dr[0], dr[1], dr[2], w[0], w[1], w[2]]
                })
                .collect(),
        );
    }
    let mat = |k: usize| -> Vec<Vec<f64>> {
        (0..6)
            .map(|row| (0..6).map(|col| cols[col][k][row]).collect())
            .collect()
    };
    let dets = (0..n).map(|k| (sig[k], det_ratio(mat(k)))).collect();
    let j = mat(n - 1);
    let fro = j.iter().flatten().map(|v| v * v).sum::<f64>().sqrt();
    (dets, 1.0 / (fro * frobenius_inverse(j)))
}

/// ‖A⁻¹‖_F by Gauss–Jordan with partial pivoting.
fn frobenius_inverse(j: Vec<Vec<f64>>) -> f64 {
    let n = j.len();
    let mut a: Vec<Vec<f64>> = (0..n)
        .map(|i| {
            let mut r = j[i].clone();
            r.extend((0..n).map(|q| if q == i { 1.0 } else { 0.0 }));
            r
        })
        .collect();
    for col in 0..n {
        let p = (col..n)
            .max_by(|&x, &y| a[x][col].abs().total_cmp(&a[y][col].abs()))
            .unwrap();
        a.swap(col, p);
        let d = a[col][col];
        for q in 0..2 * n {
            a[col][q] /= d;
        }
        for row in 0..n {
            if row != col {
                let f = a[row][col];
                for q in 0..2 * n {
                    a[row][q] -= f * a[col][q];
                }
            }
        }
    }
    (0..n)
        .map(|i| (n..2 * n).map(|q| a[i][q] * a[i][q]).sum::<f64>())
        .sum::<f64>()
        .sqrt()
}

/// The kernel's stability verdict against Jacobi's test computed in MPFR
/// ([`mp_conjugate_dets`], 400 samples): stable iff det J keeps its sign on (0, L] and J(L) is
/// regular to the kernel's resolution (conditioning ratio 1/(‖J‖_F ‖J⁻¹‖_F) above 1e-7: the
/// kernel's far-end threshold is ≈ 4e-8 in f64, the MPFR differences resolve 1e-16). Cases: the
/// README's quarter-turn rod, the strongly buckled off-axis tips, and the cold solutions of a
/// random set (cases with the ratio within a factor 10 of 1e-7, or the last sign change within
/// L/50 of L, are reported and skipped as undecidable; at most a quarter of the cases may be).
#[test]
fn stability_against_mpfr_jacobi() {
    let mut cases: Vec<(Case, Pose<f64>)> = Vec::new();
    let mk = |k0: f64, k3: f64, len: f64, tip: Pose<f64>, note| {
        Case::from_z_base((k0, k3, len), &tip, [0.0; 3], [0.0; 3], note)
    };
    let readme = Pose {
        position: [0.1, 0.0, 0.25],
        tangent: [1.0, 0.0, 0.0],
        d1: [0.0, 0.0, -1.0],
    };
    cases.push((mk(0.02, 0.015, 0.3, readme, "readme"), readme));
    for (p, t) in [
        ([0.06, 0.0, 0.08], [0.0, 0.0, -1.0]),
        ([0.0, 0.1, 0.0], [0.0, 1.0, 0.0]),
    ] {
        let tip = Pose {
            position: p,
            tangent: t,
            d1: [1.0, 0.0, 0.0],
        };
        cases.push((mk(1.0, 0.8, 1.0, tip, "buckled"), tip));
    }
    let mut rng = Rng::new(0x57ab);
    for c in random_clamped(&mut rng, 12) {
        let t = c.tip;
        cases.push((
            c,
            Pose {
                position: t[0],
                tangent: t[3],
                d1: t[1],
            },
        ));
    }
    let (mut agree, mut undecided) = (0, 0);
    let (mut f32_solved, mut f32_agree) = (0, 0);
    let mut readme_stable = None;
    for (c, tip) in &cases {
        let k = Stiffness { k0: c.k0, k3: c.k3 };
        let base = Pose {
            position: c.base[0],
            tangent: c.base[3],
            d1: c.base[1],
        };
        let Ok(s) = WorldRod::clamped(k, c.len, base, *tip, Guess::None) else {
            panic!("{}: no cold solution", c.note);
        };
        let (dets, cond) = mp_conjugate_dets(c, s.base.force, s.base.moment, 400);
        let changes: Vec<f64> = dets
            .windows(2)
            .filter(|w| w[0].1 * w[1].1 <= 0.0)
            .map(|w| w[1].0 / c.len)
            .collect();
        let mp_stable = changes.is_empty() && cond > 1e-7;
        let near = (cond > 1e-8 && cond < 1e-6) || changes.last().is_some_and(|&s| s > 0.98);
        println!(
            "stability {}: kernel {:?}, MPFR sign changes at σ/L {changes:.3?}, cond(J(L)) {cond:.2e}{}",
            c.note,
            s.stable,
            if near { " (undecidable, skipped)" } else { "" }
        );
        if c.note == "readme" {
            readme_stable = Some((s.stable, mp_stable));
        }
        // f32: the far-end threshold η ≈ 0.03 is above most bent rods' conditioning ratios, so
        // they are reported unstable (unresolved); counted, asserted only as conservative
        let k32 = Stiffness {
            k0: c.k0 as f32,
            k3: c.k3 as f32,
        };
        let p32 = |p: [f64; 3]| p.map(|v| v as f32);
        let b32 = Pose {
            position: p32(base.position),
            tangent: p32(base.tangent),
            d1: p32(base.d1),
        };
        let t32 = Pose {
            position: p32(tip.position),
            tangent: p32(tip.tangent),
            d1: p32(tip.d1),
        };
        if let Ok(s32) = WorldRod::clamped(k32, c.len as f32, b32, t32, Guess::None) {
            f32_solved += 1;
            if s32.stable == Some(mp_stable) {
                f32_agree += 1;
            }
            if !near && !mp_stable {
                assert_eq!(s32.stable, Some(false), "{}: f32 claims stable", c.note);
            }
        }
        if near {
            undecided += 1;
            continue;
        }
        assert_eq!(
            s.stable,
            Some(mp_stable),
            "{}: kernel {:?}, MPFR {mp_stable}",
            c.note,
            s.stable
        );
        agree += 1;
    }
    println!(
        "ACCURACY|world bvp stability|MPFR Jacobi|f64|{agree} of {} agree, {undecided} undecidable",
        cases.len()
    );
    let tag = if f32_agree < f32_solved {
        "SHORTFALL"
    } else {
        "ACCURACY"
    };
    println!(
        "{tag}|world bvp stability|MPFR Jacobi|f32|{f32_agree} of {f32_solved} agree (unresolved bent rods reported unstable)"
    );
    assert_eq!(
        readme_stable,
        Some((Some(true), true)),
        "the README rod is stable"
    );
    assert!(undecided * 4 <= cases.len());
}

/// A planar end-rotation family of the clamped rod K0 = 1, K3 = 0.7, L = 1 (base at the origin
/// along z): the tip at (0, 0, d), its tangent turned by α in the x–z plane, in the sense `turn`
/// (±1), followed from the first buckled mode by warm starts in α.
struct EndRotation {
    d: f64,
    turn: f64,
    note: &'static str,
}

impl EndRotation {
    fn k() -> Stiffness<f64> {
        unit_k0(0.7)
    }

    fn pose(&self, d: f64, a: f64) -> Pose<f64> {
        Pose {
            position: [0.0, 0.0, d],
            tangent: [self.turn * a.sin(), 0.0, a.cos()],
            d1: [a.cos(), 0.0, -self.turn * a.sin()],
        }
    }

    /// The MPFR case of the solution (base loads f, m) at α.
    fn case(&self, a: f64, f: [f64; 3], m: [f64; 3]) -> Case {
        Case::from_z_base((1.0, 0.7, 1.0), &self.pose(self.d, a), f, m, self.note)
    }

    /// The first mode near the Euler load at the tip height 0.999 (α = 1e-3), then shortened to
    /// d along a path of 50 poses.
    fn start(&self, o: &BvpOptions<f64>) -> Clamped<f64> {
        let (k, base) = (Self::k(), z_base());
        let pi2 = std::f64::consts::PI.powi(2);
        let g1 = Guess::Loads(Loads {
            force: [0.0, 0.0, -4.0 * pi2],
            moment: [0.0, 0.4, 0.0],
        });
        let s0 = WorldRod::clamped(k, 1.0, base, self.pose(0.999, 1e-3), g1).unwrap();
        let path: Vec<Pose<f64>> = (1..=50)
            .map(|i| self.pose(0.999 - (0.999 - self.d) * i as f64 / 50.0, 1e-3))
            .collect();
        let mut out = vec![None; path.len()];
        WorldRod::clamped_path(k, 1.0, base, &path, Guess::Warm(&s0), o, &mut out).unwrap();
        out[49].unwrap()
    }

    /// One continuation step from (α, prev): the warm solve at α + step, accepted (α and prev
    /// advance) where it converges and no base force component jumps by 2 or more; otherwise
    /// the step is halved and `None` returned.
    fn advance(
        &self,
        o: &BvpOptions<f64>,
        a: &mut f64,
        step: &mut f64,
        prev: &mut Clamped<f64>,
    ) -> Option<Clamped<f64>> {
        let pose = self.pose(self.d, *a + *step);
        match WorldRod::clamped_with(Self::k(), 1.0, z_base(), pose, Guess::Warm(prev), o) {
            Ok(s) if (0..3).all(|i| (s.base.force[i] - prev.base.force[i]).abs() < 2.0) => {
                *a += *step;
                *prev = s;
                Some(s)
            }
            _ => {
                *step *= 0.5;
                None
            }
        }
    }
}

/// MPFR's count of conjugate points along the rod of `c` (sign changes of the Jacobi
/// determinant over 400 steps) and the far-end Jacobian's conditioning ratio.
fn mp_conjugate_points(c: &Case, f: [f64; 3], m: [f64; 3]) -> (usize, f64) {
    let (dets, cond) = mp_conjugate_dets(c, f, m, 400);
    let changes = dets.windows(2).filter(|w| w[0].1 * w[1].1 <= 0.0).count();
    (changes, cond)
}

/// A fold (limit point) of a planar family: the clamped rod (K0 = 1, K3 = 0.7, L = 1) on its
/// first buckled mode with the tip at (0, 0, 0.6), its tip tangent turned by α in the bending
/// plane. Followed by warm starts in α (step halved on a failure or a jump of the loads), the
/// branch ends at a limit point α*: past it there is no nearby solution. Independent check in
/// MPFR ([`mp_conjugate_dets`]): at a simple limit point the far-end Jacobian's smallest
/// singular value vanishes like √(α* − α), so its conditioning ratio at α* − 1e-3 and α* − 1e-4
/// must be in the ratio √10 (within 15 %), and small (< 1e-3) there while the branch's start
/// is well conditioned; the kernel's stability verdict equals the MPFR one along the branch.
#[test]
fn fold_of_end_rotation() {
    let fam = EndRotation {
        d: 0.6,
        turn: 1.0,
        note: "fold",
    };
    let (k, base) = (EndRotation::k(), z_base());
    let o = BvpOptions::default();
    let mut prev = fam.start(&o);
    let (mut a, mut step) = (1e-3, 0.02);
    let mut verdicts = Vec::new();
    let mut next_check = 0.25;
    while a < 3.0 && step > 1e-7 {
        let Some(s) = fam.advance(&o, &mut a, &mut step, &mut prev) else {
            continue;
        };
        if a >= next_check {
            next_check += 0.25;
            let c = fam.case(a, s.base.force, s.base.moment);
            let (changes, cond) = mp_conjugate_points(&c, s.base.force, s.base.moment);
            verdicts.push((a, s.stable, changes == 0 && cond > 1e-7, cond));
        }
    }
    let fold = a;
    println!("fold: α* = {fold:.7} (continuation step {step:.1e}); along the branch (α, kernel, MPFR, cond): {verdicts:.3?}");
    assert!(a < 3.0, "no limit point below α = 3");
    for &(a, kernel, mp, _) in &verdicts {
        assert_eq!(
            kernel,
            Some(mp),
            "α = {a}: kernel {kernel:?}, MPFR stable {mp}"
        );
    }
    assert!(verdicts.first().is_some_and(|v| v.3 > 1e-3));
    let mut conds = Vec::new();
    for gap in [1e-3, 1e-4] {
        let pose = fam.pose(fam.d, fold - gap);
        let s = WorldRod::clamped_with(k, 1.0, base, pose, Guess::Warm(&prev), &o).unwrap();
        let c = fam.case(fold - gap, s.base.force, s.base.moment);
        let (changes, cond) = mp_conjugate_points(&c, s.base.force, s.base.moment);
        println!(
            "fold: α* − {gap:.0e}: cond(J(L)) {cond:.3e}, conjugate points {changes}, kernel stable {:?}",
            s.stable
        );
        assert_eq!(s.stable, Some(changes == 0 && cond > 1e-7));
        conds.push(cond);
    }
    let ratio = conds[0] / conds[1];
    println!("ACCURACY|world bvp fold|end rotation|f64|α* = {fold:.6}, cond ratio over a decade {ratio:.3} (√10 = 3.162)");
    assert!(conds[0] < 1e-3 && (ratio / 10f64.sqrt() - 1.0).abs() < 0.15);
}

/// The stability test's resolution limit: the clamped rod (K0 = 1, K3 = 0.7, L = 1) on its first
/// buckled mode with the tip at (0, 0, 0.9), the tip tangent turned by −α in the bending plane,
/// followed by warm starts up to α = 2.1 (the rod then under a tension F L²/K0 up to 95). MPFR
/// ([`mp_conjugate_dets`]) finds no conjugate point while the far-end Jacobian's conditioning
/// ratio falls towards 1e-7; the kernel must agree where that ratio is above 1e-5 and may only
/// err on the conservative side (unstable) below it, where its difference Jacobian cannot tell
/// the matrix from a singular one; disagreements are printed as SHORTFALL.
#[test]
fn stability_resolution_limit() {
    let fam = EndRotation {
        d: 0.9,
        turn: -1.0,
        note: "tensioned",
    };
    let o = BvpOptions::default();
    let mut prev = fam.start(&o);
    let (mut a, mut step) = (1e-3, 0.02);
    let mut next = 0.5;
    let (mut checked, mut short) = (0, Vec::new());
    while a < 2.1 && step > 1e-5 {
        let Some(s) = fam.advance(&o, &mut a, &mut step, &mut prev) else {
            continue;
        };
        if a < next {
            continue;
        }
        next += if a < 1.85 { 0.5 } else { 0.08 };
        let c = fam.case(a, s.base.force, s.base.moment);
        let (changes, cond) = mp_conjugate_points(&c, s.base.force, s.base.moment);
        let mp = changes == 0 && cond > 1e-7;
        println!(
            "resolution: α {a:.3}, F L²/K0 {:.1}, cond(J(L)) {cond:.2e}, MPFR stable {mp}, kernel {:?}",
            norm(s.base.force),
            s.stable
        );
        checked += 1;
        if cond > 1e-5 {
            assert_eq!(s.stable, Some(mp), "α = {a}");
        } else if s.stable != Some(mp) {
            assert_eq!(s.stable, Some(false), "α = {a}: kernel stable, MPFR not");
            short.push(format!("α {a:.3} cond {cond:.2e}"));
        }
    }
    assert!(
        a >= 2.1 && checked >= 5,
        "branch followed to α = {a}, {checked} checks"
    );
    if !short.is_empty() {
        println!(
            "SHORTFALL|world bvp stability|tensioned end rotation|f64|kernel unstable where MPFR is stable at {short:?}"
        );
    }
}

/// The rod's scales: K0, K3, K0/L and K0/L² must be normal numbers of T. Beyond (a subnormal
/// K0 or K3, loads of the rod's scale K0/L or K0/L² subnormal, or K0/L² overflowing) both
/// problems refuse with `Scale` before any iteration; the fuzz finding (f64 pinned cold solve,
/// K0 = 4.49e-309, K3 = 0.0388, L = 0.331: its rod could not evaluate its base state) is one
/// of these. Just inside (K0 = 16 MIN_POSITIVE and K0 = MAX/2^32 at L = 1) the solutions are
/// the K0 = 1 ones scaled by K0 (the solver works in x = (F L²/K0, M L/K0), so both runs solve
/// one problem up to the loads' rounding): loads within 100 tol of them, rods that evaluate at
/// both ends, and base loads that read back.
fn scale_bounds<T: Real>() {
    let name = prec_name::<T>();
    let c = |v: f64| T::c(v);
    let base = Pose {
        position: [T::ZERO; 3],
        tangent: [T::ZERO, T::ZERO, T::ONE],
        d1: [T::ONE, T::ZERO, T::ZERO],
    };
    let tip = Pose {
        position: [c(0.4), T::ZERO, c(0.5)],
        tangent: [T::ONE, T::ZERO, T::ZERO],
        d1: [T::ZERO, T::ZERO, -T::ONE],
    };
    let pin = [c(0.3), c(0.2), c(0.8)];
    let opts = BvpOptions::<T> {
        stability: false,
        ..BvpOptions::default()
    };
    let solve = |k0: T, k3: T, len: T, pinned: bool| {
        if pinned {
            let p = pin.map(|v| v * len);
            WorldRod::pinned_with(Stiffness { k0, k3 }, len, base, p, Guess::None, &opts)
        } else {
            let mut t = tip;
            t.position = t.position.map(|v| v * len);
            WorldRod::clamped_with(Stiffness { k0, k3 }, len, base, t, Guess::None, &opts)
        }
    };
    let (min, max) = (T::MIN_POSITIVE, T::MAX);
    let q = c(0.25);
    // (K0, K3, L, what): each off the scales
    let mut off = vec![
        (min * q, T::ONE, T::ONE, "K0 subnormal"),
        (T::ONE, min * q, T::ONE, "K3 subnormal"),
        (min * c(2.0), T::ONE, c(4.0), "K0/L subnormal"),
        (min * c(8.0), T::ONE, c(4.0), "K0/L² subnormal"),
        (max * q, T::ONE, q, "K0/L² overflows"),
    ];
    if T::EPS < c(1e-10) {
        off.push((
            c(4.488323003802515e-309),
            c(0.038808056627296375),
            c(0.33130916078993533),
            "fuzz finding",
        ));
    }
    for (k0, k3, len, what) in off {
        for pinned in [false, true] {
            let r = solve(k0, k3, len, pinned);
            assert!(
                matches!(r, Err(BvpError::Scale)),
                "{name} {what} pinned {pinned}: {r:?}"
            );
        }
    }
    // just inside: the K0 = 1 solutions scaled
    let tol = opts.tol.to_f64();
    for k0 in [min * c(16.0), max * c(2f64.powi(-32))] {
        for pinned in [false, true] {
            let r1 = solve(T::ONE, c(0.8), T::ONE, pinned).unwrap();
            let s = solve(k0, k0 * c(0.8), T::ONE, pinned)
                .unwrap_or_else(|e| panic!("{name} K0 = {:e} pinned {pinned}: {e:?}", k0.to_f64()));
            let k = k0.to_f64();
            let dev = (0..3)
                .map(|i| {
                    let df = s.base.force[i].to_f64() / k - r1.base.force[i].to_f64();
                    let dm = s.base.moment[i].to_f64() / k - r1.base.moment[i].to_f64();
                    df.abs().max(dm.abs())
                })
                .fold(0.0f64, f64::max);
            println!(
                "{name} K0 = {k:e} pinned {pinned}: residual {:e}, |Δx| {dev:e} (bound {:e})",
                s.residual.to_f64(),
                100.0 * tol
            );
            // pinned: the tip moment is allowed tol · max(1, |F| L²/K0) (BvpOptions::tol)
            let fl = norm(s.base.force.map(|v| v.to_f64() / k));
            let allowed = if pinned { tol * fl.max(1.0) } else { tol };
            assert!(
                s.residual.to_f64() <= allowed,
                "{name} {k:e}: {:e}",
                s.residual.to_f64()
            );
            assert!(
                dev <= 100.0 * tol,
                "{name} K0 = {k:e} pinned {pinned}: |Δx| {dev:e}"
            );
            let b = s.rod.state(T::ZERO).unwrap();
            s.rod.state(T::ONE).unwrap();
            for i in 0..3 {
                let ef = (b.force[i] - s.base.force[i]).abs().to_f64();
                let em = (b.moment[i] - s.base.moment[i]).abs().to_f64();
                assert!(
                    ef <= 64.0 * T::EPS.to_f64() * k && em <= 64.0 * T::EPS.to_f64() * k,
                    "{name} K0 = {k:e}: base loads do not read back ({ef:e}, {em:e})"
                );
            }
        }
    }
}

#[test]
fn scale_bounds_f64_f32() {
    scale_bounds::<f64>();
    scale_bounds::<f32>();
}
