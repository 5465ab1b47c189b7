//! Three-vector helpers on `[T; 3]` for the crate (world rods, loads): fixed-size destructuring only, no indexing, no panics.
use elastica_real::Real;

/// a · b
#[inline]
pub(crate) fn dot<T: Real>(a: [T; 3], b: [T; 3]) -> T {
    let [ax, ay, az] = a;
    let [bx, by, bz] = b;
    ax * bx + ay * by + az * bz
}

/// a × b
#[inline]
pub(crate) fn cross<T: Real>(a: [T; 3], b: [T; 3]) -> [T; 3] {
    let [ax, ay, az] = a;
    let [bx, by, bz] = b;
    [ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx]
}

/// k · a
#[inline]
pub(crate) fn scale<T: Real>(k: T, a: [T; 3]) -> [T; 3] {
    let [x, y, z] = a;
    [k * x, k * y, k * z]
}

/// a + b
#[inline]
pub(crate) fn add<T: Real>(a: [T; 3], b: [T; 3]) -> [T; 3] {
    let [ax, ay, az] = a;
    let [bx, by, bz] = b;
    [ax + bx, ay + by, az + bz]
}

/// a − b
#[inline]
pub(crate) fn sub<T: Real>(a: [T; 3], b: [T; 3]) -> [T; 3] {
    let [ax, ay, az] = a;
    let [bx, by, bz] = b;
    [ax - bx, ay - by, az - bz]
}

/// x·e1 + y·e2 + z·e3 (a canonical vector mapped to the world by the columns e1, e2, e3).
#[inline]
pub(crate) fn combine<T: Real>(v: [T; 3], e1: [T; 3], e2: [T; 3], e3: [T; 3]) -> [T; 3] {
    let [x, y, z] = v;
    add(add(scale(x, e1), scale(y, e2)), scale(z, e3))
}

/// |a| without intermediate overflow or underflow (scaled by the largest component).
#[inline]
pub(crate) fn norm<T: Real>(a: [T; 3]) -> T {
    let [x, y, z] = a;
    let m = x.abs().max(y.abs()).max(z.abs());
    if !(m > T::ZERO) || !m.is_finite() {
        return m;
    }
    let (x, y, z) = (x / m, y / m, z / m);
    m * (x * x + y * y + z * z).sqrt()
}

/// Every component finite.
#[inline]
pub(crate) fn finite<T: Real>(a: [T; 3]) -> bool {
    let [x, y, z] = a;
    x.is_finite() && y.is_finite() && z.is_finite()
}

/// A unit vector ⟂ the unit vector `k`: the world axis least aligned with `k` (smallest |k_a|,
/// the first on ties) projected onto the plane ⟂ k and normalized.
pub(crate) fn perpendicular<T: Real>(k: [T; 3]) -> [T; 3] {
    let [x, y, z] = k;
    let (ax, ay, az) = (x.abs(), y.abs(), z.abs());
    let e = if ax <= ay && ax <= az {
        [T::ONE, T::ZERO, T::ZERO]
    } else if ay <= az {
        [T::ZERO, T::ONE, T::ZERO]
    } else {
        [T::ZERO, T::ZERO, T::ONE]
    };
    let p = sub(e, scale(dot(e, k), k));
    let n = norm(p);
    if n > T::ZERO {
        scale(T::ONE / n, p)
    } else {
        e
    }
}
