//! The scenes of the size probes, written once over the float type: each probe binary runs one
//! of them for f32 or f64 (`#[inline(always)]`, so the code sits in the probe's `main` as before).
use super::common::bb;
use core::hint::black_box;
use elastica_elliptic as el;
use elastica_real::Real;

/// A positions-only rod: Rod::new + position.
#[inline(always)]
pub fn rod_pos<T: Real>() {
    if let Ok(rod) = elastica::Rod::<T>::new(bb(0.3), bb(0.7), bb(2.5)) {
        let _ = black_box(rod.position(bb(1.25)));
    }
}

/// A full-frame rod: Rod::new + position + with_frame + orientation.
#[inline(always)]
pub fn rod_frame<T: Real>() {
    if let Ok(rod) = elastica::Rod::<T>::new(bb(0.3), bb(0.7), bb(2.5)) {
        let s = bb(1.25);
        let _ = black_box(rod.position(s));
        if let Ok(fr) = rod.with_frame(bb(1.3), bb(0.0)) {
            let _ = black_box(fr.orientation(s));
        }
    }
}

/// The elliptic kernel alone: K, E, Π, F, E(φ), Π(φ), R_F, R_D, R_J, R_C, sn cn dn.
#[inline(always)]
pub fn elliptic<T: Real>() {
    let (x, y, z, p) = (bb::<T>(0.3), bb::<T>(0.7), bb::<T>(1.9), bb::<T>(-0.4));
    let _ = black_box(el::ellip_k(x));
    let _ = black_box(el::ellip_e(x));
    let _ = black_box(el::ellip_pi(p, x));
    let _ = black_box(el::ellip_f(z, x));
    let _ = black_box(el::ellip_einc(z, x));
    let _ = black_box(el::ellip_piinc(p, z, x));
    let _ = black_box(el::carlson_rf(x, y, z));
    let _ = black_box(el::carlson_rd(x, y, z));
    let _ = black_box(el::carlson_rj(x, y, z, p));
    let _ = black_box(el::carlson_rc(x, y));
    let _ = black_box(el::jacobi_sncndn(z, x).map(|j| j.sn + j.cn + j.dn));
}
