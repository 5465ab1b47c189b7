//! Rotations for the boundary-value solver: the rotation vector between two frames (the log
//! map of SO(3)) and Rodrigues' formula (its exp), on frames given as rows d1, d2, d3.
use crate::vec3::{add, cross, dot, norm, scale, sub};
use elastica_real::Real;

/// The rotation vector ω (world frame) with `actual` = exp([ω]×) `target`, both frames as rows
/// d1, d2, d3: with Q = Σ_i d_i t_iᵀ, sin θ · ω̂ = ½ Σ_i t_i × d_i (the axial vector of the
/// skew part of Q), cos θ = (Σ_i d_i·t_i − 1)/2, θ = atan2(|sin θ ω̂|, cos θ) ∈ [0, π]
/// (no arccos: accurate for small and large angles alike). At θ = π (no skew part) the axis is
/// the longest column of Q + I = 2 ω̂ ω̂ᵀ.
pub(crate) fn rotation_vector<T: Real>(actual: &[[T; 3]; 3], target: &[[T; 3]; 3]) -> [T; 3] {
    let [a1, a2, a3] = *actual;
    let [t1, t2, t3] = *target;
    let s = scale(
        T::HALF,
        add(add(cross(t1, a1), cross(t2, a2)), cross(t3, a3)),
    );
    let c = (dot(a1, t1) + dot(a2, t2) + dot(a3, t3) - T::ONE) * T::HALF;
    let sn = norm(s);
    let theta = sn.atan2(c);
    if sn > T::ZERO {
        // θ / sin θ, → 1 as θ → 0
        return scale(theta / sn, s);
    }
    if c >= T::ZERO {
        return [T::ZERO; 3];
    }
    // θ = π: Q + I = 2 ω̂ ω̂ᵀ with Q = Σ d_i t_iᵀ; its columns are Q e_j + e_j
    let col = |j: usize| {
        let e = match j {
            0 => [T::ONE, T::ZERO, T::ZERO],
            1 => [T::ZERO, T::ONE, T::ZERO],
            _ => [T::ZERO, T::ZERO, T::ONE],
        };
        // Q e = Σ d_i (t_i·e)
        add(
            add(
                add(scale(dot(t1, e), a1), scale(dot(t2, e), a2)),
                scale(dot(t3, e), a3),
            ),
            e,
        )
    };
    let (c0, c1, c2) = (col(0), col(1), col(2));
    let (n0, n1, n2) = (norm(c0), norm(c1), norm(c2));
    let (v, nv) = if n0 >= n1 && n0 >= n2 {
        (c0, n0)
    } else if n1 >= n2 {
        (c1, n1)
    } else {
        (c2, n2)
    };
    if nv > T::ZERO {
        scale(T::PI / nv, v)
    } else {
        [T::ZERO; 3]
    }
}

/// J_l⁻¹(ω) v, the inverse left Jacobian of SO(3): the change δω of the rotation vector ω when
/// the rotation exp([ω]×) is turned by a small δθ (world frame), δω = J_l⁻¹(ω) δθ with
/// J_l⁻¹ = I − ½[ω]× + (1/θ² − (1 + cos θ)/(2θ sin θ)) [ω]×², θ = |ω| (the coefficient by its
/// series 1/12 + θ²/720 for θ < 1e-2).
pub(crate) fn inv_left_jacobian<T: Real>(w: [T; 3], v: [T; 3]) -> [T; 3] {
    let th = norm(w);
    let wxv = cross(w, v);
    let wwv = cross(w, wxv);
    let c = if th < T::c(1e-2) {
        T::ONE / T::c(12.0) + th * th / T::c(720.0)
    } else {
        let (s, co) = th.sin_cos();
        T::ONE / (th * th) - (T::ONE + co) / (T::TWO * th * s)
    };
    let c = if c.is_finite() { c } else { T::ZERO };
    add(sub(v, scale(T::HALF, wxv)), scale(c, wwv))
}

/// Rodrigues: v turned by the rotation vector w (angle |w| about ŵ).
pub(crate) fn rotate<T: Real>(v: [T; 3], w: [T; 3]) -> [T; 3] {
    let th = norm(w);
    if !(th > T::ZERO) {
        return v;
    }
    let k = scale(T::ONE / th, w);
    let (s, c) = th.sin_cos();
    let along = scale(dot(k, v), k);
    add(add(along, scale(c, sub(v, along))), scale(s, cross(k, v)))
}

/// A frame (rows) turned by the rotation vector w.
pub(crate) fn rotate_frame<T: Real>(f: &[[T; 3]; 3], w: [T; 3]) -> [[T; 3]; 3] {
    let [a, b, c] = *f;
    [rotate(a, w), rotate(b, w), rotate(c, w)]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn log_exp_round_trip() {
        let f = [[1.0f64, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        for w in [
            [0.1, -0.2, 0.3],
            [1e-9, 0.0, 2e-9],
            [2.0, 1.0, -0.5],
            [0.0, 0.0, 3.1],
            [0.0, 0.0, 0.0],
        ] {
            let g = rotate_frame(&f, w);
            let back = rotation_vector(&g, &f);
            for i in 0..3 {
                assert!((back[i] - w[i]).abs() < 1e-14, "{w:?} {back:?}");
            }
        }
        // θ = π about (1, 1, 0)/√2
        let h = core::f64::consts::FRAC_1_SQRT_2;
        let w = [core::f64::consts::PI * h, core::f64::consts::PI * h, 0.0];
        let g = rotate_frame(&f, w);
        let back = rotation_vector(&g, &f);
        let nb = norm(back);
        assert!((nb - core::f64::consts::PI).abs() < 1e-7, "{back:?}");
        assert!((back[0].abs() - back[1].abs()).abs() < 1e-7 && back[2].abs() < 1e-7);
    }
}
