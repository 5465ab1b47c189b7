//! The force-free world rod (F = 0, where the paper's scaling breaks down): M constant, t
//! precessing about M̂ at ω = |M|/K0, the frame turned by R_M̂(ωσ) R_t0(βσ),
//! β = (M·t)(1/K3 − 1/K0). Derivation in the module docs of `world`.
use super::WorldError;
use crate::vec3::{add, cross, dot, norm, scale, sub};
use elastica_real::Real;

/// Constants of the helix about M̂.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ForceFree<T> {
    /// M̂ (0 when M = 0).
    mhat: [T; 3],
    /// ω = |M|/K0.
    omega: T,
    /// β = (M·t)(1/K3 − 1/K0).
    beta: T,
    /// c = M̂·t0.
    c: T,
    /// t⊥ = t0 − c M̂.
    tperp: [T; 3],
    /// M̂ × t⊥.
    mxt: [T; 3],
    /// d1(0), d2(0), t0.
    d0: [[T; 3]; 3],
}

/// sin(x)/x, 1 at x = 0 (no cancellation: sin is accurate relatively for every x).
#[inline]
fn sinc<T: Real>(x: T) -> T {
    if x == T::ZERO {
        T::ONE
    } else {
        x.sin() / x
    }
}

impl<T: Real> ForceFree<T> {
    pub(crate) fn new(
        k0: T,
        k3: T,
        frame0: [[T; 3]; 3],
        moment: [T; 3],
    ) -> Result<Self, WorldError> {
        let z = T::ZERO;
        let [_, _, t0] = frame0;
        let mn = norm(moment);
        let omega = mn / k0;
        let mt = dot(moment, t0);
        let beta = mt / k3 - mt / k0;
        if !(omega.is_finite() && beta.is_finite()) {
            return Err(WorldError::NotFinite);
        }
        // M̂ by divisions, not by the reciprocal 1/|M|: that overflows for a subnormal |M|
        // (below 1/T::MAX), and M̂ was then infinite. First by the largest component (exact
        // quotients of the stored M, in [−1, 1]), then by that vector's norm: |M̂| = 1 to ε
        // even where |M| itself, subnormal, carries fewer digits
        let mhat = if mn > z {
            let [a, b, cc] = moment;
            let big = a.abs().max(b.abs()).max(cc.abs());
            let v = moment.map(|x| x / big);
            let vn = norm(v);
            v.map(|x| x / vn)
        } else {
            [z; 3]
        };
        let c = dot(mhat, t0);
        let tperp = sub(t0, scale(c, mhat));
        let mxt = cross(mhat, tperp);
        Ok(ForceFree {
            mhat,
            omega,
            beta,
            c,
            tperp,
            mxt,
            d0: frame0,
        })
    }

    /// r(σ) − r0 = c σ M̂ + t⊥ S1 + (M̂ × t⊥) S2, S1 = σ sinc(ωσ), S2 = σ sin(ωσ/2) sinc(ωσ/2).
    pub(crate) fn displacement(&self, sigma: T) -> [T; 3] {
        if sigma == T::ZERO {
            return [T::ZERO; 3];
        }
        let x = self.omega * sigma;
        let h = x * T::HALF;
        let s1 = sigma * sinc(x);
        let s2 = sigma * h.sin() * sinc(h);
        add(
            add(scale(self.c * sigma, self.mhat), scale(s1, self.tperp)),
            scale(s2, self.mxt),
        )
    }

    /// t(σ) = c M̂ + t⊥ cos ωσ + (M̂ × t⊥) sin ωσ.
    pub(crate) fn tangent(&self, sigma: T) -> [T; 3] {
        let (s, c) = (self.omega * sigma).sin_cos();
        add(
            add(scale(self.c, self.mhat), scale(c, self.tperp)),
            scale(s, self.mxt),
        )
    }

    /// Rodrigues rotation about M̂ by the angle with (sin, cos) = (s, c).
    fn about_m(&self, v: [T; 3], s: T, c: T) -> [T; 3] {
        let along = scale(dot(self.mhat, v), self.mhat);
        add(
            add(along, scale(c, sub(v, along))),
            scale(s, cross(self.mhat, v)),
        )
    }

    /// d_i(σ) = R_M̂(ωσ) R_t0(βσ) d_i(0).
    pub(crate) fn frame(&self, sigma: T) -> [[T; 3]; 3] {
        let [d1, d2, _] = self.d0;
        let (sb, cb) = (self.beta * sigma).sin_cos();
        let e1 = add(scale(cb, d1), scale(sb, d2));
        let e2 = sub(scale(cb, d2), scale(sb, d1));
        let (s, c) = (self.omega * sigma).sin_cos();
        [
            self.about_m(e1, s, c),
            self.about_m(e2, s, c),
            self.tangent(sigma),
        ]
    }
}

#[cfg(test)]
#[allow(clippy::indexing_slicing, clippy::unwrap_used)]
mod tests {
    use super::*;

    /// A subnormal moment (|M| below 1/T::MAX, so that 1/|M| overflows) still gives a unit M̂
    /// and a finite helix: the rod of F = 0 and that M is straight to rounding.
    fn subnormal_moment<T: Real>(m: T) {
        let (z, o) = (T::ZERO, T::ONE);
        assert!(m > z && m < T::MIN_POSITIVE && !(o / m).is_finite());
        let frame0 = [[o, z, z], [z, o, z], [z, z, o]];
        let f = ForceFree::new(o, T::HALF, frame0, [m, m, z]).unwrap();
        let n = norm(f.mhat);
        assert!((n - o).abs() <= T::c(4.0) * T::EPS, "|M̂| = {}", n.to_f64());
        for sigma in [z, T::HALF, T::c(-3.0)] {
            let d = f.displacement(sigma);
            let [_, _, t] = f.frame(sigma);
            assert!(d.iter().chain(t.iter()).all(|v| v.is_finite()));
            assert!((d[2] - sigma).abs() <= T::c(4.0) * T::EPS * sigma.abs());
            assert!((t[2] - o).abs() <= T::c(4.0) * T::EPS);
        }
    }

    /// The world rods of that moment, force-free and with a force, evaluate at σ = 0 and away
    /// from it, and read their base state back.
    fn subnormal_moment_world<T: Real>(m: T) {
        use crate::world::{Stiffness, WorldRod};
        let (z, o) = (T::ZERO, T::ONE);
        let k = Stiffness { k0: o, k3: T::HALF };
        for f in [[z; 3], [T::c(0.3), z, -o]] {
            let m0 = [m, z, m];
            let r = WorldRod::from_state(k, [z; 3], [z, z, o], None, f, m0).unwrap();
            assert_eq!(r.state(z).unwrap().moment, m0);
            r.state(T::c(0.7)).unwrap();
        }
    }

    #[test]
    fn subnormal_moment_f64() {
        subnormal_moment(1e-310f64);
        subnormal_moment_world(1e-310f64);
    }

    #[test]
    fn subnormal_moment_f32() {
        subnormal_moment(1e-40f32);
        subnormal_moment_world(1e-40f32);
    }
}
