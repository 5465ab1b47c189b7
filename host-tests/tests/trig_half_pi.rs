//! Precision of `elastica_real::sin_cos_half_pi` (sin and cos on |x| ≤ π/2, the amplitude
//! range of the Legendre integrals: a pure-`f32` kernel for `f32`, libm's `sincos` for `f64`)
//! against MPFR at 256 bits, in ulps of the precision under test.
//!
//! Run: `cargo test -p host-tests --release --test trig_half_pi -- --nocapture` (prints
//! `ACCURACY|sin_cos_half_pi …` lines). Sets: uniform on [−π/2, π/2]; the 2000 values each side
//! of the seam π/4 (where the kernel switches to the complement π/2 − |x|); every value within
//! 4000·ε·π/2 below π/2, both signs (cos x → 0: the complement's three-part π/2); log-uniform
//! |x| in 2^−40 … 1.
//! Budget: 1 ulp for sin and for cos (module docs of `trig_half_pi`).
use elastica_real::{sin_cos_half_pi, Real};
use host_tests::rng::Rng;
use host_tests::stats::report;
use host_tests::ulp::ulp_error;
use rug::Float;

const P: u32 = 256;

/// Max ulps of sin and cos over the set.
fn run<T: Real>(prec: &str, set: &str, xs: &[T]) -> [f64; 2] {
    let mut e = [vec![], vec![]];
    for &x in xs {
        let (s, c) = sin_cos_half_pi(x);
        let xf = Float::with_val(P, x.to_f64());
        e[0].push(ulp_error::<T>(s, &Float::with_val(P, xf.sin_ref())));
        e[1].push(ulp_error::<T>(c, &Float::with_val(P, xf.cos_ref())));
    }
    [
        report("sin_cos_half_pi sin", prec, set, "ulp", &e[0]).max,
        report("sin_cos_half_pi cos", prec, set, "ulp", &e[1]).max,
    ]
}

/// The `n` neighbours of `x0` on each side (`next` steps one value up or down).
fn around<T: Real>(x0: T, n: usize, next: impl Fn(T, bool) -> T) -> Vec<T> {
    let mut v = vec![x0];
    let (mut up, mut down) = (x0, x0);
    for _ in 0..n {
        up = next(up, true);
        down = next(down, false);
        v.push(up);
        v.push(down);
    }
    v
}

fn sets<T: Real>(next: impl Fn(T, bool) -> T + Copy) -> Vec<(&'static str, Vec<T>)> {
    let mut g = Rng::new(0x51c0);
    let h = std::f64::consts::FRAC_PI_2;
    let below_half_pi = {
        let mut v = vec![];
        let mut x = T::FRAC_PI_2;
        while x > T::FRAC_PI_2 - T::c(h) * T::EPS * T::c(4000.0) {
            v.push(x);
            v.push(-x);
            x = next(x, false);
        }
        v
    };
    vec![
        (
            "uniform [-pi/2, pi/2]",
            (0..20000).map(|_| T::c(g.uniform(-h, h))).collect(),
        ),
        ("next to pi/4", around(T::FRAC_PI_4, 2000, next)),
        ("next to pi/2", below_half_pi),
        (
            "log-uniform 2^-40..1",
            (0..20000)
                .map(|i| {
                    let x = T::c((g.unit() * 40.0 - 40.0).exp2());
                    if i % 2 == 0 {
                        x
                    } else {
                        -x
                    }
                })
                .collect(),
        ),
    ]
}

fn check<T: Real>(prec: &str, next: impl Fn(T, bool) -> T + Copy) {
    let mut worst = [0.0f64; 2];
    for (name, xs) in sets::<T>(next) {
        let o = run(prec, name, &xs);
        worst = [worst[0].max(o[0]), worst[1].max(o[1])];
    }
    println!(
        "{prec} sin_cos_half_pi: max sin {:.3}, cos {:.3} ulp",
        worst[0], worst[1]
    );
    assert!(worst[0] <= 1.0, "{prec} sin {:.3} ulp > 1", worst[0]);
    assert!(worst[1] <= 1.0, "{prec} cos {:.3} ulp > 1", worst[1]);
}

#[test]
fn precision_sin_cos_half_pi_f32() {
    check::<f32>("f32", |x, up| {
        f32::from_bits(if up { x.to_bits() + 1 } else { x.to_bits() - 1 })
    });
}

#[test]
fn precision_sin_cos_half_pi_f64() {
    check::<f64>("f64", |x, up| {
        f64::from_bits(if up { x.to_bits() + 1 } else { x.to_bits() - 1 })
    });
}
