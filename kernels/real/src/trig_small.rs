//! `sin`, `cos`, `sin_cos`, `tan` for `f32` without libm's Payne–Hanek reduction (feature
//! `small`).
//!
//! libm's `sinf`/`cosf`/`sincosf` link `rem_pio2f` with the Payne–Hanek table of 2/π for
//! |x| ≥ 2^28·π/2 (2.5 KiB of `.text` on thumbv7em, a quarter of a positions-only f32 rod's
//! elliptic code). Here libm's algorithm is kept for |x| < 2^28·π/2: sin x = x, cos x = 1
//! below 2^-12; no reduction below π/4; for |x| < 7 one subtraction of k·π/2 rounded to 53 bits
//! (libm's windows up to 9π/4); beyond, the "medium" Cody–Waite reduction in f64 with π/2 to
//! 25 + 53 bits; then libm's degree-8/9 kernels k_sinf/k_cosf in f64 (which Rust's libm also
//! uses for f32). So there the result is libm's up to the choice of window at the window
//! edges (the unit test asserts ≤ 1 ulp from libm over 1e-30..4.2e8, both signs).
//!
//! Beyond 2^28·π/2 ≈ 4.2e8, where one ulp of an f32 is already ≥ 32 rad, x is first
//! reduced by 2π in f64 (x/(2π) rounded to 53 bits, its fraction exact): the result is then a
//! bounded pair with |s|, |c| ≤ 1 and s² + c² = 1 to rounding, but *not* sin/cos of the exact
//! input (the error in the reduced angle is about |x|·2^-53). The kernels never need more:
//! their arguments are reduced by whole periods first (Jacobi: |v| < 2^22·π/2), and callers
//! with |s| beyond 2^28 have positions whose own budget (32 ε·|s|) exceeds the rod's size.
//! Infinity and NaN give NaN, like libm.
//!
//! ```
//! use elastica_real::Real;
//! let (s, c) = 1.0f32.sin_cos();
//! assert!((s - 0.841_470_96).abs() <= 1e-7 && (c - 0.540_302_3).abs() <= 1e-7);
//! let (s, c) = 1.0e30f32.sin_cos(); // bounded, not accurate
//! assert!(s.abs() <= 1.0 && c.abs() <= 1.0 && (s * s + c * c - 1.0).abs() < 1e-6);
//! ```

/// 1.5·2^52: adding and subtracting it rounds a double to an integer (|y| < 2^51).
const TOINT: f64 = 1.5 / f64::EPSILON;
/// 2/π to 53 bits.
const INV_PIO2: f64 = core::f64::consts::FRAC_2_PI;
/// π/2 = PIO2_1 + PIO2_1T to 25 + 53 bits (PIO2_1 has 25 bits, so n·PIO2_1 is exact for n < 2^28).
const PIO2_1: f64 = 1.570_796_310_901_641_845_70;
const PIO2_1T: f64 = 1.589_325_477_352_819_669_16e-8;
/// 2^-12: below it sin x = x and cos x = 1 after rounding to f32 (libm's threshold).
const TINY: f32 = 1.0 / 4096.0;
/// π/2 to 53 bits (libm's windows |x| < 9π/4).
const PIO2: f64 = core::f64::consts::FRAC_PI_2;
/// 1/(2π) to 53 bits, 2π to 53 bits.
const INV_2PI: f64 = 0.5 * core::f64::consts::FRAC_1_PI;
const TWO_PI: f64 = core::f64::consts::TAU;

/// sin on [−π/4, π/4] (|sin x/x − s(x)| < 2^-37.5; libm k_sinf, FreeBSD k_sinf.c).
#[inline(never)]
fn k_sin(x: f64) -> f32 {
    const S1: f64 = -0.166_666_666_416_265_235_595;
    const S2: f64 = 0.008_333_329_385_889_463_175_6;
    const S3: f64 = -0.000_198_393_348_360_966_317_347;
    const S4: f64 = 0.000_002_718_311_493_989_821_906_4;
    let z = x * x;
    let w = z * z;
    let r = S3 + z * S4;
    let s = z * x;
    ((x + s * (S1 + z * S2)) + s * w * r) as f32
}

/// cos on [−π/4, π/4] (|cos x − c(x)| < 2^-34.1; libm k_cosf, FreeBSD k_cosf.c).
#[inline(never)]
fn k_cos(x: f64) -> f32 {
    const C0: f64 = -0.499_999_997_251_031_003_120;
    const C1: f64 = 0.041_666_623_323_739_063_189_4;
    const C2: f64 = -0.001_388_676_377_460_992_946_92;
    const C3: f64 = 0.000_024_390_448_796_277_409_065_4;
    let z = x * x;
    let w = z * z;
    let r = C2 + z * C3;
    (((1.0 + z * C0) + w * C1) + (w * z) * r) as f32
}

/// x = n·π/2 + y with |y| ≤ π/4 + tiny (y = NaN for ±∞, NaN): the quadrant n mod 4 and y.
#[inline(never)]
fn reduce(x: f32) -> (i32, f64) {
    if !x.is_finite() {
        return (0, f64::NAN);
    }
    let ax = x.abs();
    let mut x64 = x as f64;
    // |x| ≥ 2^28·π/2: reduce by 2π first (bounded, not accurate: module docs).
    if ax >= 421_657_400.0 {
        let q = x64 * INV_2PI;
        x64 = (q - libm::rint(q)) * TWO_PI;
    }
    // x = n·π/2 + y, |y| ≤ π/4 + tiny, as libm does it: near zero no reduction; for
    // |x| < 7 (|n| ≤ 4, libm's windows up to 9π/4) the quadrant from an f32 product (hardware
    // on the M4F; |t| < 4.5, so its rounding cannot move n) and one subtraction of n·π/2
    // rounded to 53 bits; beyond, FreeBSD's medium reduction with π/2 to 25 + 53 bits
    // (e_rem_pio2f.c), valid for |x| < 2^28·π/2.
    let (n, y) = if ax <= core::f32::consts::FRAC_PI_4 {
        (0, x64)
    } else if ax < 7.0 {
        let t = ax * core::f32::consts::FRAC_2_PI;
        let k = ((t + 12_582_912.0) - 12_582_912.0) as i32;
        // k·π/2 rounded to 53 bits, as libm's S1PIO2 … S4PIO2: one f64 addition (soft-float
        // on the M4F, so no multiplication here).
        let off = match k {
            0 => 0.0,
            1 => PIO2,
            2 => 2.0 * PIO2,
            3 => 3.0 * PIO2,
            _ => 4.0 * PIO2,
        };
        if x < 0.0 {
            (-k, x64 + off)
        } else {
            (k, x64 - off)
        }
    } else {
        let f_n = (x64 * INV_PIO2 + TOINT) - TOINT;
        (f_n as i32, x64 - f_n * PIO2_1 - f_n * PIO2_1T)
    };
    // f_n is an integer with |f_n| < 2^28: the cast is exact (and saturating in any case).
    (n & 3, y)
}

/// sin x and cos x (module docs for the domain and accuracy).
#[inline(never)]
pub fn sincosf(x: f32) -> (f32, f32) {
    // |x| < 2^-12: sin x = x and cos x = 1 to f32 rounding (libm's early exit; no kernels).
    if x.abs() < TINY {
        return (x, 1.0);
    }
    let (n, y) = reduce(x);
    let s = k_sin(y);
    let c = k_cos(y);
    match n {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

/// sin x (see [`sincosf`]; one kernel only).
#[inline(never)]
pub fn sinf(x: f32) -> f32 {
    if x.abs() < TINY {
        return x;
    }
    let (n, y) = reduce(x);
    match n {
        0 => k_sin(y),
        1 => k_cos(y),
        2 => -k_sin(y),
        _ => -k_cos(y),
    }
}

/// cos x (see [`sincosf`]; one kernel only).
#[inline(never)]
pub fn cosf(x: f32) -> f32 {
    if x.abs() < TINY {
        return 1.0;
    }
    let (n, y) = reduce(x);
    match n {
        0 => k_cos(y),
        1 => -k_sin(y),
        2 => -k_cos(y),
        _ => k_sin(y),
    }
}

/// tan x = sin x / cos x (one rounding more than libm's tanf, ≤ 2 ulp).
#[inline(always)]
pub fn tanf(x: f32) -> f32 {
    let (s, c) = sincosf(x);
    s / c
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ulps(a: f32, b: f32) -> u32 {
        let (a, b) = (a.to_bits() as i32, b.to_bits() as i32);
        let key = |i: i32| if i < 0 { i32::MIN - i } else { i };
        key(a).abs_diff(key(b))
    }

    /// Against libm (≤ 1 ulp each, so at most 1 ulp apart where both are within 1 ulp; libm
    /// and this code share the kernels, so the difference is the reduction only).
    #[test]
    fn matches_libm_below_2p28() {
        let mut x = 1.0e-30f32;
        let mut worst = 0;
        while x < 4.2e8 {
            for v in [x, -x, x * 1.000_123, x * 0.7] {
                let (s, c) = sincosf(v);
                let (ls, lc) = libm::sincosf(v);
                worst = worst.max(ulps(s, ls)).max(ulps(c, lc));
                worst = worst.max(ulps(sinf(v), libm::sinf(v)));
                worst = worst.max(ulps(cosf(v), libm::cosf(v)));
                assert_eq!((sinf(v), cosf(v)), (s, c));
            }
            x *= 1.0007;
        }
        assert!(worst <= 1, "max {worst} ulp from libm");
    }

    #[test]
    fn bounded_beyond() {
        let mut x = 4.3e8f32;
        while x < f32::MAX / 1.01 {
            for v in [x, -x] {
                let (s, c) = sincosf(v);
                assert!(s.abs() <= 1.0 && c.abs() <= 1.0, "{v}");
                assert!((s * s + c * c - 1.0).abs() < 1e-6, "{v}");
            }
            x *= 1.01;
        }
        assert!(sincosf(f32::INFINITY).0.is_nan() && sincosf(f32::NAN).1.is_nan());
        assert_eq!(sincosf(0.0), (0.0, 1.0));
    }
}
