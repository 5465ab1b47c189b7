//! Error bounds of the double-word type `elastica_real::Dd` against MPFR, both precisions.
//!
//! Each operation runs on random normalized operands (|hi| log-uniform in 2^±20, random signs,
//! |lo| up to ulp(hi)/2) and on cancelling pairs; the result `hi + lo` and the exact value ψ are
//! compared in rug at 320 bits (the sums and products of the inputs are exact there). The error
//! is measured in units of u² with u = 2^−p (p = 24 or 53), relative to |ψ| (or to |x| + |y| for
//! the sloppy sum, whose bound is absolute), and asserted against the bound documented in
//! `kernels/real/src/dd.rs`; the measured maxima are printed.
//!
//! ```text
//! cargo test -p host-tests --release --test real_dd -- --nocapture
//! ```
#![allow(clippy::unwrap_used)]

use elastica_real::{Dd, Real};
use host_tests::rng::Rng;
use host_tests::PREC;
use rug::ops::Pow;
use rug::Float;

/// Points per operation and set.
const N: usize = 20_000;

fn mp<T: Real>(x: T) -> Float {
    Float::with_val(PREC, x.to_f64())
}

/// The exact value hi + lo of a double word.
fn mp_dd<T: Real>(x: Dd<T>) -> Float {
    mp(x.hi) + mp(x.lo)
}

/// u² of the precision: 2^(−2p).
fn u2<T: Real>() -> Float {
    Float::with_val(PREC, 2).pow(-2 * T::MANTISSA_DIGITS as i32)
}

/// |got − exact| / (u² · scale).
fn err<T: Real>(got: Dd<T>, exact: &Float, scale: &Float) -> f64 {
    let d = Float::with_val(PREC, mp_dd(got) - exact).abs();
    (d / (u2::<T>() * scale.clone())).to_f64()
}

/// A random working-precision value, ±2^[−20, 20].
fn val<T: Real>(r: &mut Rng) -> T {
    let s = if r.unit() < 0.5 { -1.0 } else { 1.0 };
    T::c(s * r.log_uniform(1e-6, 1e6))
}

/// A random normalized double word (|lo| ≤ ulp(hi)/2, by an exact two-sum).
fn dd<T: Real>(r: &mut Rng) -> Dd<T> {
    let hi = val::<T>(r);
    let lo = T::c(hi.to_f64() * T::EPS.to_f64() * r.uniform(-0.5, 0.5));
    Dd::sum(hi, lo)
}

/// A double word near −x (relative distance 2^[−2p, −1]): the sums cancel.
fn near_neg<T: Real>(r: &mut Rng, x: Dd<T>) -> Dd<T> {
    let rel = r.log_uniform(T::EPS.to_f64() * T::EPS.to_f64(), 0.5);
    let d = Dd::new(T::c(
        x.hi.to_f64() * rel * if r.unit() < 0.5 { -1.0 } else { 1.0 },
    ));
    x.neg()
        .add_accurate(d)
        .add_accurate(Dd::new(T::c(x.lo.to_f64() * r.uniform(-1.0, 1.0))))
}

/// The largest error over the set of one operation, asserted against its bound.
struct Max {
    what: &'static str,
    bound: f64,
    max: f64,
}

impl Max {
    fn new(what: &'static str, bound: f64) -> Self {
        Max {
            what,
            bound,
            max: 0.0,
        }
    }
    fn add(&mut self, e: f64) {
        assert!(e.is_finite(), "{}: non-finite error", self.what);
        self.max = self.max.max(e);
    }
    fn check<T: Real>(&self) {
        println!(
            "Dd<f{}> {:<28} max {:6.3} u²  (bound {} u²)",
            8 * core::mem::size_of::<T>(),
            self.what,
            self.max,
            self.bound
        );
        assert!(
            self.max <= self.bound,
            "{}: {} u² above its bound {} u²",
            self.what,
            self.max,
            self.bound
        );
    }
}

fn exact_ops<T: Real>() {
    let mut r = Rng::new(1);
    for _ in 0..N {
        let (a, b) = (val::<T>(&mut r), val::<T>(&mut r));
        let p = Dd::prod(a, b);
        assert_eq!(mp_dd(p), mp(a) * mp(b), "prod");
        let s = Dd::sum(a, b);
        assert_eq!(mp_dd(s), mp(a) + mp(b), "sum");
        let f = Dd::renorm(s.hi, s.lo);
        assert_eq!(mp_dd(f), mp_dd(s), "renorm");
        let x = dd::<T>(&mut r);
        assert_eq!(mp_dd(x.neg()), -mp_dd(x), "neg");
        assert_eq!(mp_dd(x.scale(T::c(0.25))), mp_dd(x) / 4, "scale");
        assert_eq!(mp_dd(x.scalbn(-3)), mp_dd(x) / 8, "scalbn");
        assert!(!x.is_zero() && Dd::new(T::ZERO).is_zero());
    }
    let h = Dd::<T>::frac_pi_2();
    let pi2 = Float::with_val(PREC, rug::float::Constant::Pi) / 2;
    // π/2 to about 2p bits: within a few u² of π/2
    assert!(err(h, &pi2, &pi2) <= 4.0, "frac_pi_2");
}

/// `N` random operand pairs (x, ψx), (y, ψy) (double words and their exact values) from the
/// generator seeded with `seed`, passed to `f` with the generator for further draws.
fn for_pairs<T: Real>(seed: u64, mut f: impl FnMut(&mut Rng, (Dd<T>, Float), (Dd<T>, Float))) {
    let mut r = Rng::new(seed);
    for _ in 0..N {
        let (x, y) = (dd::<T>(&mut r), dd::<T>(&mut r));
        let (ex, ey) = (mp_dd(x), mp_dd(y));
        f(&mut r, (x, ex), (y, ey));
    }
}

fn sums<T: Real>() {
    let mut acc = Max::new("add_accurate", 3.0);
    let mut acc_c = Max::new("add_accurate (cancelling)", 3.0);
    let mut sub_acc = Max::new("sub_accurate", 3.0);
    let mut sloppy = Max::new("add (rel. to |x|+|y|)", 3.0);
    let mut sloppy_c = Max::new("add cancelling (|x|+|y|)", 3.0);
    let mut sub = Max::new("sub (rel. to |x|+|y|)", 3.0);
    let mut add_t = Max::new("add_t", 2.0);
    for_pairs::<T>(2, |r, (x, ex), (y, ey)| {
        let ab = Float::with_val(PREC, ex.clone().abs() + ey.clone().abs());
        let s = Float::with_val(PREC, &ex + &ey);
        let d = Float::with_val(PREC, &ex - &ey);
        acc.add(err(x.add_accurate(y), &s, &s.clone().abs()));
        sub_acc.add(err(x.sub_accurate(y), &d, &d.clone().abs()));
        sloppy.add(err(x.add(y), &s, &ab));
        sub.add(err(x.sub(y), &d, &ab));
        let a = val::<T>(r);
        let sa = Float::with_val(PREC, &ex + mp(a));
        add_t.add(err(x.add_t(a), &sa, &sa.clone().abs()));
        let z = near_neg(r, x);
        let ez = mp_dd(z);
        let sz = Float::with_val(PREC, &ex + &ez);
        if !sz.is_zero() {
            acc_c.add(err(x.add_accurate(z), &sz, &sz.clone().abs()));
        }
        let abz = Float::with_val(PREC, ex.clone().abs() + ez.abs());
        sloppy_c.add(err(x.add(z), &sz, &abz));
    });
    for m in [acc, acc_c, sub_acc, sloppy, sloppy_c, sub, add_t] {
        m.check::<T>();
    }
}

fn products<T: Real>() {
    let mut mul = Max::new("mul", 7.0);
    let mut mul_in = Max::new("mul_in", 7.0);
    let mut mul_t = Max::new("mul_t", 3.0);
    let mut div = Max::new("div", 15.0);
    for_pairs::<T>(3, |r, (x, ex), (y, ey)| {
        let p = Float::with_val(PREC, &ex * &ey);
        let pa = p.clone().abs();
        mul.add(err(x.mul(y), &p, &pa));
        let got = x.mul_in(y);
        assert_eq!(
            got,
            x.mul(y),
            "mul_in differs from mul inside the split's range"
        );
        mul_in.add(err(got, &p, &pa));
        let k = val::<T>(r);
        let pk = Float::with_val(PREC, &ex * mp(k));
        mul_t.add(err(x.mul_t(k), &pk, &pk.clone().abs()));
        let q = Float::with_val(PREC, &ex / &ey);
        div.add(err(x.div(y), &q, &q.clone().abs()));
    });
    for m in [mul, mul_in, mul_t, div] {
        m.check::<T>();
    }
}

fn roots<T: Real>() {
    let mut r = Rng::new(4);
    let mut sqrt = Max::new("sqrt", 4.0);
    let mut sqrt_in = Max::new("sqrt_in", 4.0);
    let mut from_sqrt = Max::new("from_sqrt", 4.0);
    for _ in 0..N {
        let x = dd::<T>(&mut r);
        let x = if x.hi < T::ZERO { x.neg() } else { x };
        let e = mp_dd(x).sqrt();
        sqrt.add(err(x.sqrt(), &e, &e));
        sqrt_in.add(err(x.sqrt_in(), &e, &e));
        // sqrt_t is sqrt().t() without the low word: one rounding of the same value
        assert_eq!(x.sqrt_t(), x.sqrt().t(), "sqrt_t");
        let a = val::<T>(&mut r).abs();
        let ea = mp(a).sqrt();
        from_sqrt.add(err(Dd::from_sqrt(a), &ea, &ea));
    }
    for m in [sqrt, sqrt_in, from_sqrt] {
        m.check::<T>();
    }
    // edges: zero, negative and non-finite arguments give no NaN
    assert!(Dd::<T>::new(T::ZERO).sqrt().is_zero());
    assert!(Dd::<T>::new(-T::ONE).sqrt_t() == T::ZERO);
    assert!(Dd::<T>::from_sqrt(T::ZERO).is_zero());
    assert!(Dd::<T>::from_sqrt(T::MAX).lo.is_finite());
}

/// The same test bodies for `f32` and `f64`.
macro_rules! both_precisions {
    ($($name:ident),* $(,)?) => {
        mod f32 { $( #[test] fn $name() { super::$name::<f32>(); } )* }
        mod f64 { $( #[test] fn $name() { super::$name::<f64>(); } )* }
    };
}

both_precisions!(exact_ops, sums, products, roots);
