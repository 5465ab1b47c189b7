//! The oscillating parts of ρ, z and φ at a reduced argument w ∈ [−K, K], by the exact path
//! (the same formulas as `Rod::cyl_at`): the values the Chebyshev fit interpolates and is
//! checked against.
use crate::rod::Rod;
use elastica_elliptic::raw;
use elastica_real::Real;

/// (ρ, z̃, φ̃) at w = c_Ψ s' (|w| ≤ K) on a rod of finite period:
///
/// - ρ = √(u2 + (u3 − u2) cn²w) (eq. 2.34a),
/// - z̃ = (u3 − u2)/(6c_Ψ) · sn³ R_D(cn², dn², 1) (eq. 2.34c, DLMF 19.25.9),
/// - φ̃ = σ√(−u1 n_c)·n/(6c_Ψ) · sn³ R_J(cn², dn², 1, n_c + n cn²) (eq. 2.34b, DLMF 19.25.14,
///   coefficient folded as in `eval`, ERRATA C1),
///
/// so that z = k z_per + ż(0) s' + z̃ and φ = k φ_per + φ̇(0) s' + φ̃.
pub(crate) fn parts<T: Real>(rod: &Rod<T>, w: T) -> [T; 3] {
    let z = T::ZERO;
    let j = match &rod.jac {
        Some(jp) => jp.sncndn(w),
        None => raw::jacobi_sncndn_mc(w, rod.mc),
    };
    let r = &rod.r;
    let cn2 = j.cn * j.cn;
    let sn3 = j.sn * j.sn * j.sn;
    let u = r.u2 + r.d23 * cn2;
    let rho = if u > z { u.sqrt() } else { z };
    // R_D and R_J of (cn², dn², 1) from one duplication loop (raw::carlson_rd_rj_rod)
    let (want_z, want_phi) = (rod.kz != z, rod.kphi != z);
    let c = j.cn.abs();
    let (rd, rj) = match (want_z, want_phi) {
        (true, true) => raw::carlson_rd_rj_rod(c, j.dn, rod.nc + rod.n * cn2),
        (true, false) => (raw::carlson_rd_rod(c, j.dn), z),
        (false, true) => (z, raw::carlson_rd_rj_rod(c, j.dn, rod.nc + rod.n * cn2).1),
        (false, false) => (z, z),
    };
    let zt = if want_z { rod.kz * sn3 * rd } else { z };
    let pt = if want_phi { rod.kphi * sn3 * rj } else { z };
    [rho, zt, pt]
}
