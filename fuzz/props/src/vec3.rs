//! Small f64 vector helpers shared by the properties that build world states and poses.

/// A u32 as a fraction in [0, 1).
pub(crate) fn unit(u: u32) -> f64 {
    f64::from(u) / 4294967296.0
}

/// A unit vector from two fractions: z uniform in [−1, 1), azimuth uniform in [0, 2π).
pub(crate) fn dir(a: u32, b: u32) -> [f64; 3] {
    let z = -1.0 + 2.0 * unit(a);
    let phi = core::f64::consts::TAU * unit(b);
    let r = (1.0 - z * z).max(0.0).sqrt();
    [r * phi.cos(), r * phi.sin(), z]
}

/// A unit vector ⟂ t at angle `a` about t.
pub(crate) fn perp(t: [f64; 3], a: u32) -> [f64; 3] {
    let p = if t[0].abs() < 0.9 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let e1 = cross(t, p);
    let e1 = scale(1.0 / norm(e1), e1);
    let e2 = cross(t, e1);
    let ang = core::f64::consts::TAU * unit(a);
    [0, 1, 2].map(|i| ang.cos() * e1[i] + ang.sin() * e2[i])
}

pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// |a| by hypot, so that components beyond 1e154 or below 1e-154 (raw stiffnesses near the
/// ends of the range make loads that large or small) neither overflow nor underflow.
pub(crate) fn norm(a: [f64; 3]) -> f64 {
    a[0].hypot(a[1]).hypot(a[2])
}

pub(crate) fn scale(k: f64, a: [f64; 3]) -> [f64; 3] {
    a.map(|x| k * x)
}

pub(crate) fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

pub(crate) fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
