/*
 * elastica.h: the C API of the elastica kernels (closed-form elastic rods, elliptic integrals,
 * polynomial roots), static library libelastica_ffi.a for thumbv7em-none-eabihf,
 * thumbv6m-none-eabi and the host.
 *
 * GENERATED from kernels/ffi/src by cbindgen (kernels/ffi/tests/header.rs); do not edit.
 * Regenerate: cargo test -p elastica-ffi --features regen --test header
 *
 * Conventions (docs/c.md): every function returns an elastica_status (ELASTICA_OK = 0) and
 * writes its results through out-pointers, only on success. A NULL or misaligned pointer gives
 * a status, never a fault. Rods, frames and world rods are opaque objects the caller allocates
 * (static, stack or pool) and builds with a constructor; they are plain data (copy with = or
 * memcpy, no destructor). No allocation, no global state, no panic path.
 */

#ifndef ELASTICA_H
#define ELASTICA_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* Sizes (bytes, a multiple of 8) and alignments of the opaque objects, from the Rust types. */
#define ELASTICA_ROD_F32_WORDS 37
#define ELASTICA_ROD_F32_SIZE 296
#define ELASTICA_ROD_F32_ALIGN 8
#define ELASTICA_ROD_F64_WORDS 72
#define ELASTICA_ROD_F64_SIZE 576
#define ELASTICA_ROD_F64_ALIGN 8
#define ELASTICA_FRAME_F32_WORDS 87
#define ELASTICA_FRAME_F32_SIZE 696
#define ELASTICA_FRAME_F32_ALIGN 8
#define ELASTICA_FRAME_F64_WORDS 172
#define ELASTICA_FRAME_F64_SIZE 1376
#define ELASTICA_FRAME_F64_ALIGN 8
#define ELASTICA_WORLD_ROD_F32_WORDS 112
#define ELASTICA_WORLD_ROD_F32_SIZE 896
#define ELASTICA_WORLD_ROD_F32_ALIGN 8
#define ELASTICA_WORLD_ROD_F64_WORDS 221
#define ELASTICA_WORLD_ROD_F64_SIZE 1768
#define ELASTICA_WORLD_ROD_F64_ALIGN 8


/**
 * What a call returns: `ELASTICA_OK` (0), or why nothing was computed.
 *
 * Codes 1–99 are the variants of the Rust error types, one code per variant
 * (`elastica_elliptic::Error`, `elastica_polyroots::Error`, `elastica::DomainError`,
 * `elastica::EvalError`, `elastica::FrameError`, `elastica::WorldError`; a `NotFinite` of any of
 * them is `ELASTICA_NOT_FINITE`, and `WorldError`'s wrappers `Domain(e)`, `Frame(e)`, `Eval(e)`
 * give the code of `e`). Codes from 100 are the C boundary's: pointers and arrays. The values
 * never change; new codes are appended. `elastica_status_name` gives the name as a string.
 *
 * On any code but `ELASTICA_OK` nothing was written through an output pointer, except that a
 * failed constructor marks its object as not built (`ELASTICA_NOT_BUILT` on later use) and a
 * batch over a world rod keeps the elements before the one that failed.
 */
enum elastica_status
#if defined(__cplusplus) || __STDC_VERSION__ >= 202311L
  : int32_t
#endif // defined(__cplusplus) || __STDC_VERSION__ >= 202311L
 {
    /**
     * Success; the outputs are written.
     */
    ELASTICA_OK = 0,
    /**
     * An input is NaN or infinite (where the function has no limit there), or a derived
     * quantity overflows (world rods: |M|/K0, the world point at σ). Every error type's
     * `NotFinite`.
     */
    ELASTICA_NOT_FINITE = 1,
    /**
     * An elliptic-function argument is outside the function's domain (m > 1, a negative
     * Carlson argument, two zero Carlson arguments, n = 1 in Π, …): `elastica_elliptic::Error::Domain`.
     */
    ELASTICA_OUT_OF_DOMAIN = 2,
    /**
     * Every polynomial coefficient is zero (every x is a root): `elastica_polyroots::Error::AllZero`.
     */
    ELASTICA_ALL_ZERO = 3,
    /**
     * `a` is below the domain bound a_Min(λ, tP) (eq. 3.7–3.8: Δ < 0 or u3 < 0; the bound is
     * `elastica_a_min_f64`): `elastica::DomainError::BelowMinimum`.
     */
    ELASTICA_BELOW_MINIMUM = 4,
    /**
     * |a|, |tP| or λ² exceeds `elastica_param_limit_f64` in this precision (p3's discriminant
     * would overflow): `elastica::DomainError::TooLarge`.
     */
    ELASTICA_TOO_LARGE = 5,
    /**
     * Roots not ordered u1 ≤ 0 ≤ u2 ≤ u3 with u3 > 0, or no rod on the requested branch:
     * `elastica::DomainError::InvalidRoots`.
     */
    ELASTICA_INVALID_ROOTS = 6,
    /**
     * (z1, z2, z3, sg1, sg2) of Appendix C violate −1 ≤ z1 ≤ z2 ≤ 1 ≤ z3, sg = ±1, or give
     * u2 < 0: `elastica::DomainError::InvalidZ`.
     */
    ELASTICA_INVALID_Z = 7,
    /**
     * (ρH, ρG, a) outside eq. 5.26 (ERRATA B10), branch k outside 1..=4, or that branch has no
     * rod: `elastica::DomainError::InvalidEnvelope`.
     */
    ELASTICA_INVALID_ENVELOPE = 8,
    /**
     * Helix radius not > 0 and finite, or sg ≠ ±1: `elastica::DomainError::InvalidHelix`.
     */
    ELASTICA_INVALID_HELIX = 9,
    /**
     * An output array shorter than the input: `elastica::EvalError::LengthMismatch` (the C
     * batches take one count for both arrays, so they never return it).
     */
    ELASTICA_LENGTH_MISMATCH = 10,
    /**
     * A stiffness (K0/K3, K0 or K3) is ≤ 0: `FrameError::NonPositiveStiffness`,
     * `WorldError::NonPositiveStiffness`.
     */
    ELASTICA_NON_POSITIVE_STIFFNESS = 11,
    /**
     * |t0| is below √ε (no direction): `WorldError::ZeroTangent`.
     */
    ELASTICA_ZERO_TANGENT = 12,
    /**
     * ||t0| − 1| > √ε: `WorldError::NonUnitTangent`.
     */
    ELASTICA_NON_UNIT_TANGENT = 13,
    /**
     * d1 not a unit vector perpendicular to t0 within √ε: `WorldError::NonOrthonormalFrame`.
     */
    ELASTICA_NON_ORTHONORMAL_FRAME = 14,
    /**
     * A required pointer is NULL.
     */
    ELASTICA_NULL_POINTER = 100,
    /**
     * A pointer is not aligned for its type (`_Alignof`).
     */
    ELASTICA_MISALIGNED = 101,
    /**
     * The rod, frame or world-rod object does not hold one built by this library's constructor
     * of that type (zero-initialized, its constructor failed, or another type's object).
     */
    ELASTICA_NOT_BUILT = 102,
    /**
     * An input array and an output array of one call overlap.
     */
    ELASTICA_OVERLAP = 103,
    /**
     * An array's byte length would exceed PTRDIFF_MAX.
     */
    ELASTICA_ARRAY_TOO_LONG = 104,
};
#ifndef __cplusplus
#if __STDC_VERSION__ >= 202311L
typedef enum elastica_status elastica_status;
#else
typedef int32_t elastica_status;
#endif // __STDC_VERSION__ >= 202311L
#endif // __cplusplus

/**
 * The shape class of a rod (`elastica::Kind`, by the exact singular-set tests).
 */
enum elastica_kind
#if defined(__cplusplus) || __STDC_VERSION__ >= 202311L
  : int32_t
#endif // defined(__cplusplus) || __STDC_VERSION__ >= 202311L
 {
    /**
     * u3 = 0 (a = ±2, tP = aλ/2): straight rod on the axis.
     */
    ELASTICA_KIND_STRAIGHT = 0,
    /**
     * u2 = u3 = a (z ≡ 0): circle.
     */
    ELASTICA_KIND_CIRCLE = 1,
    /**
     * u2 = u3 (a = a_Min): helix.
     */
    ELASTICA_KIND_HELIX = 2,
    /**
     * m = 1 (λ² < 4, tP = λ, a = 2): homoclinic, infinite period.
     */
    ELASTICA_KIND_HOMOCLINIC = 3,
    /**
     * Anything else (including the 2D elastica and axis crossings).
     */
    ELASTICA_KIND_GENERAL = 4,
};
#ifndef __cplusplus
#if __STDC_VERSION__ >= 202311L
typedef enum elastica_kind elastica_kind;
#else
typedef int32_t elastica_kind;
#endif // __STDC_VERSION__ >= 202311L
#endif // __cplusplus

/**
 * A rod in the paper's frame, `double` (`elastica::Rod<f64>`): built by `elastica_rod_new_f64`
 * and the other `elastica_rod_from_*_f64` constructors. Plain data: copy it with `=` or
 * `memcpy`, no destructor; its contents are private.
 */
typedef struct {
    uint64_t opaque[ELASTICA_ROD_F64_WORDS];
} elastica_rod_f64;

/**
 * A rod with its cross-section frame, `double` (`elastica::RodFrame<f64>`): built by
 * `elastica_rod_with_frame_f64`. Plain data.
 */
typedef struct {
    uint64_t opaque[ELASTICA_FRAME_F64_WORDS];
} elastica_frame_f64;

/**
 * A rod in the paper's frame, `float` (`elastica::Rod<f32>`): built by `elastica_rod_new_f32`
 * and the other `elastica_rod_from_*_f32` constructors. Plain data: copy it with `=` or
 * `memcpy`, no destructor; its contents are private.
 */
typedef struct {
    uint64_t opaque[ELASTICA_ROD_F32_WORDS];
} elastica_rod_f32;

/**
 * A rod with its cross-section frame, `float` (`elastica::RodFrame<f32>`, a copy of the rod
 * and the frame constants): built by `elastica_rod_with_frame_f32`. Plain data.
 */
typedef struct {
    uint64_t opaque[ELASTICA_FRAME_F32_WORDS];
} elastica_frame_f32;

/**
 * The orientation of the cross-section at one s (`elastica::Orientation`).
 */
typedef struct {
    /**
     * Arc length s.
     */
    double s;
    /**
     * Nutation θ ∈ [0, π] (eq. 2.41b).
     */
    double theta;
    /**
     * Precession ψ (unreduced); 0 when `angles_defined` is false.
     */
    double psi;
    /**
     * Proper rotation φE (unreduced); 0 when `angles_defined` is false.
     */
    double phi_e;
    /**
     * Rows d1, d2, d3 in (e_i, e_j, e_k): the matrix E of eq. 2.3 (d3 = unit tangent).
     */
    double d[3][3];
    /**
     * ψ and φE are defined: false where θ is 0 or π (only ψ ± φE is defined there) and on
     * straight rods; the rows `d` are always defined.
     */
    bool angles_defined;
} elastica_orientation_f64;

/**
 * The orientation of the cross-section at one s (`elastica::Orientation`).
 */
typedef struct {
    /**
     * Arc length s.
     */
    float s;
    /**
     * Nutation θ ∈ [0, π] (eq. 2.41b).
     */
    float theta;
    /**
     * Precession ψ (unreduced); 0 when `angles_defined` is false.
     */
    float psi;
    /**
     * Proper rotation φE (unreduced); 0 when `angles_defined` is false.
     */
    float phi_e;
    /**
     * Rows d1, d2, d3 in (e_i, e_j, e_k): the matrix E of eq. 2.3 (d3 = unit tangent).
     */
    float d[3][3];
    /**
     * ψ and φE are defined: false where θ is 0 or π (only ψ ± φE is defined there) and on
     * straight rods; the rows `d` are always defined.
     */
    bool angles_defined;
} elastica_orientation_f32;

/**
 * Loads and geometry at one s, dimensionless (units of eq. 2.21: length μ̃ = √(K0/F), force
 * F; `elastica::Loading`).
 */
typedef struct {
    /**
     * Internal moment M = e_k × r + λ e_k (eq. 2.22).
     */
    double moment[3];
    /**
     * Force F = e_k (the unit of force).
     */
    double force[3];
    /**
     * Darboux vector Ω = M + (K0/K3 − 1) tP t (ERRATA B20).
     */
    double darboux[3];
    /**
     * Twist density Ω_t = (K0/K3) tP (ERRATA B19).
     */
    double twist;
    /**
     * Curvature κ ≥ 0 (eq. 2.48).
     */
    double kappa;
    /**
     * Geometric torsion t_G (eq. 2.47); 0 when `torsion_defined` is false.
     */
    double torsion;
    /**
     * Energy density H = ½ M·Ω + F·t (eq. 2.11), evaluated at the point.
     */
    double energy;
    /**
     * t_G is defined (false on straight rods and where κ = 0 off the inflexion family).
     */
    bool torsion_defined;
} elastica_loading_f64;

/**
 * Loads and geometry at one s, dimensionless (units of eq. 2.21: length μ̃ = √(K0/F), force
 * F; `elastica::Loading`).
 */
typedef struct {
    /**
     * Internal moment M = e_k × r + λ e_k (eq. 2.22).
     */
    float moment[3];
    /**
     * Force F = e_k (the unit of force).
     */
    float force[3];
    /**
     * Darboux vector Ω = M + (K0/K3 − 1) tP t (ERRATA B20).
     */
    float darboux[3];
    /**
     * Twist density Ω_t = (K0/K3) tP (ERRATA B19).
     */
    float twist;
    /**
     * Curvature κ ≥ 0 (eq. 2.48).
     */
    float kappa;
    /**
     * Geometric torsion t_G (eq. 2.47); 0 when `torsion_defined` is false.
     */
    float torsion;
    /**
     * Energy density H = ½ M·Ω + F·t (eq. 2.11), evaluated at the point.
     */
    float energy;
    /**
     * t_G is defined (false on straight rods and where κ = 0 off the inflexion family).
     */
    bool torsion_defined;
} elastica_loading_f32;

/**
 * Everything at one s: position, orientation, ζ, Frenet frame and loads
 * (`elastica::RodFrame::sample` with `FrameWant::ALL`).
 */
typedef struct {
    /**
     * Arc length s.
     */
    double s;
    /**
     * r(s) in (e_i, e_j, e_k).
     */
    double position[3];
    /**
     * Euler angles and the rows d1, d2, d3.
     */
    elastica_orientation_f64 orientation;
    /**
     * ζ, the angle from the Frenet normal to d1 about t (eq. 2.49, ERRATA B13); 0 when
     * `zeta_defined` is false.
     */
    double zeta;
    /**
     * Frenet frame rows n, b, t; zeros when `zeta_defined` is false.
     */
    double frenet[3][3];
    /**
     * Loads and geometry.
     */
    elastica_loading_f64 loading;
    /**
     * ζ and the Frenet frame are defined (κ(s) > 0).
     */
    bool zeta_defined;
} elastica_frame_point_f64;

/**
 * Everything at one s: position, orientation, ζ, Frenet frame and loads
 * (`elastica::RodFrame::sample` with `FrameWant::ALL`).
 */
typedef struct {
    /**
     * Arc length s.
     */
    float s;
    /**
     * r(s) in (e_i, e_j, e_k).
     */
    float position[3];
    /**
     * Euler angles and the rows d1, d2, d3.
     */
    elastica_orientation_f32 orientation;
    /**
     * ζ, the angle from the Frenet normal to d1 about t (eq. 2.49, ERRATA B13); 0 when
     * `zeta_defined` is false.
     */
    float zeta;
    /**
     * Frenet frame rows n, b, t; zeros when `zeta_defined` is false.
     */
    float frenet[3][3];
    /**
     * Loads and geometry.
     */
    elastica_loading_f32 loading;
    /**
     * ζ and the Frenet frame are defined (κ(s) > 0).
     */
    bool zeta_defined;
} elastica_frame_point_f32;

/**
 * The per-rod constants (`elastica::Rod::constants`).
 */
typedef struct {
    /**
     * λ (eq. 2.15).
     */
    double lambda;
    /**
     * tP (eq. 2.16).
     */
    double tp;
    /**
     * a (eq. 2.17).
     */
    double a;
    /**
     * Smallest root of p3, u1 ≤ 0.
     */
    double u1;
    /**
     * Middle root, u2 = min ρ².
     */
    double u2;
    /**
     * Largest root, u3 = max ρ².
     */
    double u3;
    /**
     * m = (u3 − u2)/(u3 − u1) (eq. 2.32).
     */
    double m;
    /**
     * m_c = 1 − m = (u2 − u1)/(u3 − u1), from the root differences.
     */
    double mc;
    /**
     * n = (u3 − u2)/u3 (eq. 2.32); 0 on straight rods.
     */
    double n;
    /**
     * n_c = 1 − n = u2/u3; 0 on straight rods.
     */
    double nc;
    /**
     * c_Ψ = ½√(u3 − u1) (eq. 2.33).
     */
    double c_psi;
    /**
     * Period in s, s_per = 2K(m)/c_Ψ (eq. 2.36); 0 when `periodic` is false.
     */
    double s_per;
    /**
     * z(s_per) (eq. 4.4a); 0 when `periodic` is false.
     */
    double z_per;
    /**
     * φ(s_per) including φ_cor (eq. 4.4b); 0 when `phi_per_defined` is false.
     */
    double phi_per;
    /**
     * a_Min(λ, tP) (eq. 3.8).
     */
    double a_min;
    /**
     * a_Low(λ, tP) (eq. 3.6).
     */
    double a_low;
    /**
     * Shape class (exact singular-set tests).
     */
    elastica_kind kind;
    /**
     * The period is finite (m < 1).
     */
    bool periodic;
    /**
     * φ(s_per) is defined (finite period and not a straight rod).
     */
    bool phi_per_defined;
} elastica_constants_f64;

/**
 * The per-rod constants (`elastica::Rod::constants`).
 */
typedef struct {
    /**
     * λ (eq. 2.15).
     */
    float lambda;
    /**
     * tP (eq. 2.16).
     */
    float tp;
    /**
     * a (eq. 2.17).
     */
    float a;
    /**
     * Smallest root of p3, u1 ≤ 0.
     */
    float u1;
    /**
     * Middle root, u2 = min ρ².
     */
    float u2;
    /**
     * Largest root, u3 = max ρ².
     */
    float u3;
    /**
     * m = (u3 − u2)/(u3 − u1) (eq. 2.32).
     */
    float m;
    /**
     * m_c = 1 − m = (u2 − u1)/(u3 − u1), from the root differences.
     */
    float mc;
    /**
     * n = (u3 − u2)/u3 (eq. 2.32); 0 on straight rods.
     */
    float n;
    /**
     * n_c = 1 − n = u2/u3; 0 on straight rods.
     */
    float nc;
    /**
     * c_Ψ = ½√(u3 − u1) (eq. 2.33).
     */
    float c_psi;
    /**
     * Period in s, s_per = 2K(m)/c_Ψ (eq. 2.36); 0 when `periodic` is false.
     */
    float s_per;
    /**
     * z(s_per) (eq. 4.4a); 0 when `periodic` is false.
     */
    float z_per;
    /**
     * φ(s_per) including φ_cor (eq. 4.4b); 0 when `phi_per_defined` is false.
     */
    float phi_per;
    /**
     * a_Min(λ, tP) (eq. 3.8).
     */
    float a_min;
    /**
     * a_Low(λ, tP) (eq. 3.6).
     */
    float a_low;
    /**
     * Shape class (exact singular-set tests).
     */
    elastica_kind kind;
    /**
     * The period is finite (m < 1).
     */
    bool periodic;
    /**
     * φ(s_per) is defined (finite period and not a straight rod).
     */
    bool phi_per_defined;
} elastica_constants_f32;

/**
 * One evaluated point of a rod (`elastica::Rod::sample` with position, tangent and
 * curvature), in the paper's frame (e_i, e_j, e_k), e_k along the force.
 */
typedef struct {
    /**
     * Arc length s.
     */
    double s;
    /**
     * r(s) = (ρ cos φ, ρ sin φ, z) (eq. 2.23–2.24, 2.34).
     */
    double position[3];
    /**
     * Unit tangent r'(s) (eq. 2.25).
     */
    double tangent[3];
    /**
     * Curvature κ(s) = √(u + λ² − tP²) (eq. 2.48).
     */
    double curvature;
} elastica_sample_f64;

/**
 * One evaluated point of a rod (`elastica::Rod::sample` with position, tangent and
 * curvature), in the paper's frame (e_i, e_j, e_k), e_k along the force.
 */
typedef struct {
    /**
     * Arc length s.
     */
    float s;
    /**
     * r(s) = (ρ cos φ, ρ sin φ, z) (eq. 2.23–2.24, 2.34).
     */
    float position[3];
    /**
     * Unit tangent r'(s) (eq. 2.25).
     */
    float tangent[3];
    /**
     * Curvature κ(s) = √(u + λ² − tP²) (eq. 2.48).
     */
    float curvature;
} elastica_sample_f32;

/**
 * A rod placed in the world from a measured state, `double` (`elastica::WorldRod<f64>`):
 * built by `elastica_world_rod_from_state_f64`. Plain data.
 */
typedef struct {
    uint64_t opaque[ELASTICA_WORLD_ROD_F64_WORDS];
} elastica_world_rod_f64;

/**
 * A rod placed in the world from a measured state, `float` (`elastica::WorldRod<f32>`): built
 * by `elastica_world_rod_from_state_f32`. Plain data.
 */
typedef struct {
    uint64_t opaque[ELASTICA_WORLD_ROD_F32_WORDS];
} elastica_world_rod_f32;

/**
 * The canonical rod behind a world rod (`elastica::WorldRod::params`, `unit_length`,
 * `s_offset`).
 */
typedef struct {
    /**
     * λ of the canonical rod (eq. 2.15); 0 when `elastic` is false.
     */
    double lambda;
    /**
     * tP (eq. 2.16); 0 when `elastic` is false.
     */
    double tp;
    /**
     * a (eq. 2.17, after the documented a_Min clamp); 0 when `elastic` is false.
     */
    double a;
    /**
     * μ̃ = √(K0/|F|) (eq. 2.21), metres; 0 when `elastic` is false.
     */
    double unit_length;
    /**
     * Canonical abscissa s* of the given point, |s*| ≤ K(m)/c_Ψ; 0 when `elastic` is false.
     */
    double s_offset;
    /**
     * F ≠ 0: the rod is a canonical elastic rod; false for a force-free rod (a helix about the
     * moment), which has no (λ, tP, a).
     */
    bool elastic;
} elastica_world_params_f64;

/**
 * The canonical rod behind a world rod (`elastica::WorldRod::params`, `unit_length`,
 * `s_offset`).
 */
typedef struct {
    /**
     * λ of the canonical rod (eq. 2.15); 0 when `elastic` is false.
     */
    float lambda;
    /**
     * tP (eq. 2.16); 0 when `elastic` is false.
     */
    float tp;
    /**
     * a (eq. 2.17, after the documented a_Min clamp); 0 when `elastic` is false.
     */
    float a;
    /**
     * μ̃ = √(K0/|F|) (eq. 2.21), metres; 0 when `elastic` is false.
     */
    float unit_length;
    /**
     * Canonical abscissa s* of the given point, |s*| ≤ K(m)/c_Ψ; 0 when `elastic` is false.
     */
    float s_offset;
    /**
     * F ≠ 0: the rod is a canonical elastic rod; false for a force-free rod (a helix about the
     * moment), which has no (λ, tP, a).
     */
    bool elastic;
} elastica_world_params_f32;

/**
 * The mechanical state at one point of a world rod (`elastica::WorldState`).
 */
typedef struct {
    /**
     * Position of the centre line (m).
     */
    double position[3];
    /**
     * Rows d1, d2, d3 of the section frame (d3 = unit tangent).
     */
    double frame[3][3];
    /**
     * Internal force F (N), constant along the rod.
     */
    double force[3];
    /**
     * Internal moment M (N·m) at this point.
     */
    double moment[3];
} elastica_world_state_f64;

/**
 * The mechanical state at one point of a world rod (`elastica::WorldState`).
 */
typedef struct {
    /**
     * Position of the centre line (m).
     */
    float position[3];
    /**
     * Rows d1, d2, d3 of the section frame (d3 = unit tangent).
     */
    float frame[3][3];
    /**
     * Internal force F (N), constant along the rod.
     */
    float force[3];
    /**
     * Internal moment M (N·m) at this point.
     */
    float moment[3];
} elastica_world_state_f32;

#ifdef __cplusplus
extern "C" {
#endif // __cplusplus

/**
 * Arithmetic-geometric mean AGM(a, b) (DLMF 19.8.1).
 *
 * Domain: finite a, b ≥ 0 (AGM(a, 0) = 0). Errors: `ELASTICA_NOT_FINITE` for NaN or infinite
 * arguments, `ELASTICA_OUT_OF_DOMAIN` for a negative one.
 */
elastica_status elastica_agm_f64(double a, double b, double *out);

/**
 * The `float` twin of `elastica_agm_f64`.
 */
elastica_status elastica_agm_f32(float a, float b, float *out);

/**
 * Complete elliptic integral of the first kind K(m) = ∫₀^{π/2} dθ / √(1 − m sin²θ)
 * (DLMF 19.2.8), parameter m = k².
 *
 * Domain: m ≤ 1 (K(1) = +∞ is a value, m = −∞ gives 0). Near m = 1 use
 * `elastica_ellipk_mc_f64`. Errors: `ELASTICA_NOT_FINITE` for NaN and +∞,
 * `ELASTICA_OUT_OF_DOMAIN` for m > 1. Accuracy: docs/accuracy.md, rows K (budget 2 ulp).
 */
elastica_status elastica_ellipk_f64(double m, double *out);

/**
 * The `float` twin of `elastica_ellipk_f64`.
 */
elastica_status elastica_ellipk_f32(float m, float *out);

/**
 * K from the complementary parameter m_c = 1 − m, given exactly (no rounding of 1 − m).
 *
 * Domain: m_c ≥ 0 (m_c = 0 gives +∞). Errors: `ELASTICA_NOT_FINITE`, `ELASTICA_OUT_OF_DOMAIN`
 * for m_c < 0. Accuracy: docs/accuracy.md, rows "K from m_c".
 */
elastica_status elastica_ellipk_mc_f64(double mc, double *out);

/**
 * The `float` twin of `elastica_ellipk_mc_f64`.
 */
elastica_status elastica_ellipk_mc_f32(float mc, float *out);

/**
 * Complete elliptic integral of the second kind E(m) = ∫₀^{π/2} √(1 − m sin²θ) dθ
 * (DLMF 19.2.8).
 *
 * Domain: m ≤ 1 (E(1) = 1; m = −∞ gives +∞). Errors: `ELASTICA_NOT_FINITE` for NaN and +∞,
 * `ELASTICA_OUT_OF_DOMAIN` for m > 1. Accuracy: docs/accuracy.md, rows E (budget 2 ulp).
 */
elastica_status elastica_ellipe_f64(double m,
                                    double *out);

/**
 * The `float` twin of `elastica_ellipe_f64`.
 */
elastica_status elastica_ellipe_f32(float m, float *out);

/**
 * E from the complementary parameter m_c = 1 − m, given exactly.
 *
 * Domain: m_c ≥ 0. Errors: `ELASTICA_NOT_FINITE`, `ELASTICA_OUT_OF_DOMAIN` for m_c < 0.
 */
elastica_status elastica_ellipe_mc_f64(double mc, double *out);

/**
 * The `float` twin of `elastica_ellipe_mc_f64`.
 */
elastica_status elastica_ellipe_mc_f32(float mc, float *out);

/**
 * Complete elliptic integral of the third kind
 * Π(n|m) = ∫₀^{π/2} dθ / ((1 − n sin²θ) √(1 − m sin²θ)) (DLMF 19.2.8); the Cauchy principal
 * value for n > 1.
 *
 * Domain: finite n ≠ 1, m ≤ 1. Errors: `ELASTICA_NOT_FINITE`, `ELASTICA_OUT_OF_DOMAIN` for
 * m > 1 or n = 1. Accuracy: docs/accuracy.md, rows Π (budget 4 ulp, principal values 32).
 */
elastica_status elastica_ellippi_f64(double n,
                                     double m,
                                     double *out);

/**
 * The `float` twin of `elastica_ellippi_f64`.
 */
elastica_status elastica_ellippi_f32(float n, float m, float *out);

/**
 * Π from n with n_c = 1 − n and m_c = 1 − m given exactly (near n = 1 or m = 1).
 *
 * Domain: m_c ≥ 0, n_c ≠ 0. Errors: `ELASTICA_NOT_FINITE`, `ELASTICA_OUT_OF_DOMAIN` for m_c < 0
 * or n_c = 0.
 */
elastica_status elastica_ellippi_c_f64(double n, double nc, double mc, double *out);

/**
 * The `float` twin of `elastica_ellippi_c_f64`.
 */
elastica_status elastica_ellippi_c_f32(float n, float nc, float mc, float *out);

/**
 * Incomplete elliptic integral of the first kind F(φ|m) = ∫₀^φ dθ / √(1 − m sin²θ)
 * (DLMF 19.2.4), every real φ (quasi-periodic: F(φ + π) = F(φ) + 2K).
 *
 * Domain: finite φ, m ≤ 1. Errors: `ELASTICA_NOT_FINITE`, `ELASTICA_OUT_OF_DOMAIN` for m > 1.
 * Accuracy: docs/accuracy.md, rows F(φ|m) (budget 4 ulp).
 */
elastica_status elastica_ellipf_f64(double phi, double m, double *out);

/**
 * The `float` twin of `elastica_ellipf_f64`.
 */
elastica_status elastica_ellipf_f32(float phi, float m, float *out);

/**
 * F(φ|m) from m_c = 1 − m given exactly.
 *
 * Errors: `ELASTICA_NOT_FINITE`, `ELASTICA_OUT_OF_DOMAIN` for m_c < 0.
 */
elastica_status elastica_ellipf_mc_f64(double phi, double mc, double *out);

/**
 * The `float` twin of `elastica_ellipf_mc_f64`.
 */
elastica_status elastica_ellipf_mc_f32(float phi, float mc, float *out);

/**
 * Incomplete elliptic integral of the second kind E(φ|m) = ∫₀^φ √(1 − m sin²θ) dθ
 * (DLMF 19.2.5), every real φ.
 *
 * Domain: finite φ, m ≤ 1. Errors: `ELASTICA_NOT_FINITE`, `ELASTICA_OUT_OF_DOMAIN` for m > 1.
 * Accuracy: docs/accuracy.md, rows E(φ|m) (budget 4 ulp).
 */
elastica_status elastica_ellipeinc_f64(double phi, double m, double *out);

/**
 * The `float` twin of `elastica_ellipeinc_f64`.
 */
elastica_status elastica_ellipeinc_f32(float phi, float m, float *out);

/**
 * E(φ|m) from m_c = 1 − m given exactly.
 *
 * Errors: `ELASTICA_NOT_FINITE`, `ELASTICA_OUT_OF_DOMAIN` for m_c < 0.
 */
elastica_status elastica_ellipeinc_mc_f64(double phi, double mc, double *out);

/**
 * The `float` twin of `elastica_ellipeinc_mc_f64`.
 */
elastica_status elastica_ellipeinc_mc_f32(float phi, float mc, float *out);

/**
 * Incomplete elliptic integral of the third kind
 * Π(n; φ|m) = ∫₀^φ dθ / ((1 − n sin²θ) √(1 − m sin²θ)) (DLMF 19.2.7); the Cauchy principal value
 * where 1 − n sin²θ changes sign.
 *
 * Domain: finite n, φ, m ≤ 1; n = 1 only for |φ| ≤ π/2. Errors: `ELASTICA_NOT_FINITE`,
 * `ELASTICA_OUT_OF_DOMAIN` for m > 1 or n = 1 with |φ| > π/2. Accuracy: docs/accuracy.md, rows
 * Π(n;φ|m) (budget 8 ulp, principal values 32).
 */
elastica_status elastica_ellippiinc_f64(double n,
                                        double phi,
                                        double m,
                                        double *out);

/**
 * The `float` twin of `elastica_ellippiinc_f64`.
 */
elastica_status elastica_ellippiinc_f32(float n, float phi, float m, float *out);

/**
 * Π(n; φ|m) with n_c = 1 − n and m_c = 1 − m given exactly.
 *
 * Errors: `ELASTICA_NOT_FINITE`, `ELASTICA_OUT_OF_DOMAIN` for m_c < 0, or n_c = 0 with
 * |φ| > π/2.
 */
elastica_status elastica_ellippiinc_c_f64(double n, double nc, double phi, double mc, double *out);

/**
 * The `float` twin of `elastica_ellippiinc_c_f64`.
 */
elastica_status elastica_ellippiinc_c_f32(float n, float nc, float phi, float mc, float *out);

/**
 * Carlson's symmetric integral R_F(x, y, z) = ½ ∫₀^∞ dt / √((t+x)(t+y)(t+z)) (DLMF 19.16.1).
 *
 * Domain: x, y, z ≥ 0, at most one of them 0. Errors: `ELASTICA_NOT_FINITE`,
 * `ELASTICA_OUT_OF_DOMAIN` for a negative argument or two zeros. Accuracy: docs/accuracy.md,
 * rows R_F (budget 2 ulp).
 */
elastica_status elastica_carlson_rf_f64(double x,
                                        double y,
                                        double z,
                                        double *out);

/**
 * The `float` twin of `elastica_carlson_rf_f64`.
 */
elastica_status elastica_carlson_rf_f32(float x, float y, float z, float *out);

/**
 * Carlson's R_D(x, y, z) = (3/2) ∫₀^∞ dt / ((t+z) √((t+x)(t+y)(t+z))) (DLMF 19.16.5).
 *
 * Domain: x, y ≥ 0 (not both 0), z > 0. Errors: `ELASTICA_NOT_FINITE`, `ELASTICA_OUT_OF_DOMAIN`
 * for a negative argument, z = 0 or x = y = 0. Accuracy: docs/accuracy.md, rows R_D (budget 3).
 */
elastica_status elastica_carlson_rd_f64(double x, double y, double z, double *out);

/**
 * The `float` twin of `elastica_carlson_rd_f64`.
 */
elastica_status elastica_carlson_rd_f32(float x, float y, float z, float *out);

/**
 * Carlson's R_J(x, y, z, p) = (3/2) ∫₀^∞ dt / ((t+p) √((t+x)(t+y)(t+z))) (DLMF 19.16.2); the
 * Cauchy principal value for p < 0 (DLMF 19.20.14).
 *
 * Domain: x, y, z ≥ 0, at most one 0, p ≠ 0. Errors: `ELASTICA_NOT_FINITE`,
 * `ELASTICA_OUT_OF_DOMAIN` for a negative x, y, z, two zeros, or p = 0. Accuracy:
 * docs/accuracy.md, rows R_J (budget 4 ulp, principal values 32).
 */
elastica_status elastica_carlson_rj_f64(double x,
                                        double y,
                                        double z,
                                        double p,
                                        double *out);

/**
 * The `float` twin of `elastica_carlson_rj_f64`.
 */
elastica_status elastica_carlson_rj_f32(float x, float y, float z, float p, float *out);

/**
 * Carlson's degenerate integral R_C(x, y) = ½ ∫₀^∞ dt / ((t+y) √(t+x)) (DLMF 19.2.17); the
 * Cauchy principal value for y < 0.
 *
 * Domain: x ≥ 0, y ≠ 0. Errors: `ELASTICA_NOT_FINITE`, `ELASTICA_OUT_OF_DOMAIN` for x < 0 or
 * y = 0. Accuracy: docs/accuracy.md, rows R_C (budget 2 ulp).
 */
elastica_status elastica_carlson_rc_f64(double x, double y, double *out);

/**
 * The `float` twin of `elastica_carlson_rc_f64`.
 */
elastica_status elastica_carlson_rc_f32(float x, float y, float *out);

/**
 * Jacobi amplitude am(u|m) = φ with F(φ|m) = u (DLMF 22.16.1), continuous in u.
 *
 * Domain: finite u, 0 ≤ m ≤ 1. Errors: `ELASTICA_NOT_FINITE`, `ELASTICA_OUT_OF_DOMAIN` for m
 * outside [0, 1]. Accuracy: docs/accuracy.md, rows "am, Jacobi ε".
 */
elastica_status elastica_jacobi_am_f64(double u, double m, double *out);

/**
 * The `float` twin of `elastica_jacobi_am_f64`.
 */
elastica_status elastica_jacobi_am_f32(float u, float m, float *out);

/**
 * Jacobi's epsilon function ε(u|m) = E(am(u|m)|m) (DLMF 22.16.14).
 *
 * Domain: finite u, 0 ≤ m ≤ 1. Errors: `ELASTICA_NOT_FINITE`, `ELASTICA_OUT_OF_DOMAIN` for m
 * outside [0, 1].
 */
elastica_status elastica_jacobi_epsilon_f64(double u, double m, double *out);

/**
 * The `float` twin of `elastica_jacobi_epsilon_f64`.
 */
elastica_status elastica_jacobi_epsilon_f32(float u, float m, float *out);

/**
 * Jacobi elliptic functions sn(u|m), cn(u|m), dn(u|m) (DLMF 22.2.4), one call for all three.
 *
 * Domain: finite u, 0 ≤ m ≤ 1. For m close to 1 use `elastica_jacobi_sncndn_mc_f64` with
 * m_c = 1 − m given exactly. Errors: `ELASTICA_NOT_FINITE`, `ELASTICA_OUT_OF_DOMAIN` for m
 * outside [0, 1]. Accuracy: docs/accuracy.md, rows "sn, cn, dn" (budget 4 eps absolute).
 */
elastica_status elastica_jacobi_sncndn_f64(double u, double m, double *sn, double *cn, double *dn);

/**
 * The `float` twin of `elastica_jacobi_sncndn_f64`.
 */
elastica_status elastica_jacobi_sncndn_f32(float u, float m, float *sn, float *cn, float *dn);

/**
 * sn, cn, dn from the complementary parameter m_c = 1 − m ∈ [0, 1], given exactly.
 *
 * Errors: `ELASTICA_NOT_FINITE`, `ELASTICA_OUT_OF_DOMAIN` for m_c outside [0, 1].
 */
elastica_status elastica_jacobi_sncndn_mc_f64(double u,
                                              double mc,
                                              double *sn,
                                              double *cn,
                                              double *dn);

/**
 * The `float` twin of `elastica_jacobi_sncndn_mc_f64`.
 */
elastica_status elastica_jacobi_sncndn_mc_f32(float u, float mc, float *sn, float *cn, float *dn);

/**
 * The rod with its cross-section frame (`elastica::Rod::with_frame`): stiffness ratio
 * K0/K3 > 0 (bending over twisting rigidity) and the reference angle φE(0) of the Darboux
 * frame (Sec. II D). `*frame` holds a copy of the rod: the rod object may be reused after.
 *
 * Errors: `ELASTICA_NOT_FINITE`, `ELASTICA_NON_POSITIVE_STIFFNESS`, `ELASTICA_NOT_BUILT` (the
 * rod), pointer statuses. On an error `*frame` is marked not built.
 */
elastica_status elastica_rod_with_frame_f64(const elastica_rod_f64 *rod,
                                            double k0k3,
                                            double phi_e0,
                                            elastica_frame_f64 *frame);

/**
 * The `float` twin of `elastica_rod_with_frame_f64`.
 */
elastica_status elastica_rod_with_frame_f32(const elastica_rod_f32 *rod,
                                            float k0k3,
                                            float phi_e0,
                                            elastica_frame_f32 *frame);

/**
 * Orientation at s: Euler angles ψ, θ, φE and the rows d1, d2, d3
 * (`elastica::RodFrame::orientation`).
 *
 * Errors: `ELASTICA_NOT_FINITE`, `ELASTICA_NOT_BUILT`, pointer statuses. Accuracy:
 * docs/accuracy.md, rows "frame d1 d2 d3", "Euler angles" (budget 64 eps·max(1, |s|)).
 */
elastica_status elastica_frame_orientation_f64(const elastica_frame_f64 *frame,
                                               double s,
                                               elastica_orientation_f64 *out);

/**
 * The `float` twin of `elastica_frame_orientation_f64`.
 */
elastica_status elastica_frame_orientation_f32(const elastica_frame_f32 *frame,
                                               float s,
                                               elastica_orientation_f32 *out);

/**
 * Orientations at the `n` arc lengths `s[0..n]` into `out[0..n]`
 * (`elastica::RodFrame::orientations_into`).
 *
 * Disjoint arrays (`ELASTICA_OVERLAP`); nothing written on `ELASTICA_NOT_FINITE`; n = 0
 * accepts NULL arrays.
 */
elastica_status elastica_frame_orientations_f64(const elastica_frame_f64 *frame,
                                                const double *s,
                                                size_t n,
                                                elastica_orientation_f64 *out);

/**
 * The `float` twin of `elastica_frame_orientations_f64`.
 */
elastica_status elastica_frame_orientations_f32(const elastica_frame_f32 *frame,
                                                const float *s,
                                                size_t n,
                                                elastica_orientation_f32 *out);

/**
 * Loads and geometry at s: moment, force, Darboux vector, twist, curvature, torsion, energy
 * density (`elastica::RodFrame::loading`; dimensionless, eq. 2.21 units).
 *
 * Errors: `ELASTICA_NOT_FINITE`, `ELASTICA_NOT_BUILT`, pointer statuses. Accuracy:
 * docs/accuracy.md, rows "ζ, t_G, κ, Darboux vector".
 */
elastica_status elastica_frame_loading_f64(const elastica_frame_f64 *frame,
                                           double s,
                                           elastica_loading_f64 *out);

/**
 * The `float` twin of `elastica_frame_loading_f64`.
 */
elastica_status elastica_frame_loading_f32(const elastica_frame_f32 *frame,
                                           float s,
                                           elastica_loading_f32 *out);

/**
 * Position, orientation, ζ, Frenet frame and loads at s, sharing one phase (one Jacobi call;
 * `elastica::RodFrame::sample` with `FrameWant::ALL`).
 *
 * Errors: `ELASTICA_NOT_FINITE`, `ELASTICA_NOT_BUILT`, pointer statuses.
 */
elastica_status elastica_frame_sample_f64(const elastica_frame_f64 *frame,
                                          double s,
                                          elastica_frame_point_f64 *out);

/**
 * The `float` twin of `elastica_frame_sample_f64`.
 */
elastica_status elastica_frame_sample_f32(const elastica_frame_f32 *frame,
                                          float s,
                                          elastica_frame_point_f32 *out);

/**
 * Real roots of c3 x³ + c2 x² + c1 x + c0, ascending, multiple roots repeated: `*count` of
 * them in `roots[0..*count]`, the rest of `roots` set to 0 (`elastica_polyroots::cubic_roots`:
 * balanced, division-free discriminant, Newton-polished; c3 = 0 is a quadratic).
 *
 * Domain: finite coefficients, not all zero; roots that overflow are omitted. Errors:
 * `ELASTICA_NOT_FINITE`, `ELASTICA_ALL_ZERO`. Accuracy: docs/accuracy.md, rows "cubic roots".
 *
 */
elastica_status elastica_cubic_roots_f64(double c3,
                                         double c2,
                                         double c1,
                                         double c0,
                                         double roots[3],
                                         size_t *count);

/**
 * The `float` twin of `elastica_cubic_roots_f64`.
 *
 */
elastica_status elastica_cubic_roots_f32(float c3,
                                         float c2,
                                         float c1,
                                         float c0,
                                         float roots[3],
                                         size_t *count);

/**
 * Real roots of c4 x⁴ + c3 x³ + c2 x² + c1 x + c0, ascending, multiple roots repeated:
 * `*count` of them in `roots[0..*count]`, the rest set to 0 (`elastica_polyroots::quartic_roots`).
 *
 * Domain: finite coefficients, not all zero. Errors: `ELASTICA_NOT_FINITE`,
 * `ELASTICA_ALL_ZERO`. Accuracy: docs/accuracy.md, rows "quartic roots".
 *
 */
elastica_status elastica_quartic_roots_f64(double c4,
                                           double c3,
                                           double c2,
                                           double c1,
                                           double c0,
                                           double roots[4],
                                           size_t *count);

/**
 * The `float` twin of `elastica_quartic_roots_f64`.
 *
 */
elastica_status elastica_quartic_roots_f32(float c4,
                                           float c3,
                                           float c2,
                                           float c1,
                                           float c0,
                                           float roots[4],
                                           size_t *count);

/**
 * The rod with Landau parameters (λ, tP, a) (eq. 2.15–2.17; `elastica::Rod::new`): roots of
 * p3, m, n, c_Ψ, K(m), the period and the folded coefficients of the z and φ terms, computed
 * once into `*rod`.
 *
 * Domain: finite inputs, |a|, |tP|, λ² ≤ `elastica_param_limit_f64`, a ≥ a_Min(λ, tP)
 * (eq. 3.2, 3.7; at a = fl(a_Min) the rod is clamped to the helix u2 = u3, ERRATA C6).
 * Errors: `ELASTICA_NOT_FINITE`, `ELASTICA_TOO_LARGE`, `ELASTICA_BELOW_MINIMUM` (the bound is
 * `elastica_a_min_f64`), `ELASTICA_NULL_POINTER`, `ELASTICA_MISALIGNED`. On an error `*rod`
 * is marked not built.
 */
elastica_status elastica_rod_new_f64(double lambda, double tp, double a, elastica_rod_f64 *rod);

/**
 * The `float` twin of `elastica_rod_new_f64`.
 */
elastica_status elastica_rod_new_f32(float lambda, float tp, float a, elastica_rod_f32 *rod);

/**
 * The rod on branch `branch` with the roots (u1, u2, u3) of p3 kept exactly as given
 * (`elastica::Rod::from_roots`): the branches are the (λ, tP, a) that have these roots, in
 * the order of `elastica_rod_roots_params_f64`.
 *
 * Domain: u1 ≤ 0 ≤ u2 ≤ u3, u3 > 0, branch < the number of branches. Errors:
 * `ELASTICA_NOT_FINITE`, `ELASTICA_INVALID_ROOTS` (unordered roots or no such branch),
 * `ELASTICA_TOO_LARGE`, pointer statuses.
 */
elastica_status elastica_rod_from_roots_f64(double u1,
                                            double u2,
                                            double u3,
                                            size_t branch,
                                            elastica_rod_f64 *rod);

/**
 * The `float` twin of `elastica_rod_from_roots_f64`.
 */
elastica_status elastica_rod_from_roots_f32(float u1,
                                            float u2,
                                            float u3,
                                            size_t branch,
                                            elastica_rod_f32 *rod);

/**
 * The (λ, tP, a) of every rod whose p3 has the roots (u1, u2, u3) (`elastica::roots_params`):
 * `*count` ≤ 8 triples in `params[0..*count]`, ascending λ, the rest set to 0. Index `i` is
 * the `branch` of `elastica_rod_from_roots_f64`.
 *
 * Errors: `ELASTICA_NOT_FINITE`, `ELASTICA_INVALID_ROOTS`, pointer statuses.
 */
elastica_status elastica_rod_roots_params_f64(double u1,
                                              double u2,
                                              double u3,
                                              double (*params)[3],
                                              size_t *count);

/**
 * The `float` twin of `elastica_rod_roots_params_f64`.
 */
elastica_status elastica_rod_roots_params_f32(float u1,
                                              float u2,
                                              float u3,
                                              float (*params)[3],
                                              size_t *count);

/**
 * The rod of Appendix C's (z1, z2, z3, sg1, sg2) (`elastica::Rod::from_z`), with the root
 * differences u3 − u2 = 2(z2 − z1), u2 − u1 = 2(z3 − z2), u3 − u1 = 2(z3 − z1) exact.
 *
 * Domain: −1 ≤ z1 ≤ z2 ≤ 1 ≤ z3, sg1, sg2 = ±1, u2 ≥ 0. Errors: `ELASTICA_NOT_FINITE`,
 * `ELASTICA_INVALID_Z`, `ELASTICA_TOO_LARGE`, pointer statuses.
 */
elastica_status elastica_rod_from_z_f64(double z1,
                                        double z2,
                                        double z3,
                                        double sg1,
                                        double sg2,
                                        elastica_rod_f64 *rod);

/**
 * The `float` twin of `elastica_rod_from_z_f64`.
 */
elastica_status elastica_rod_from_z_f32(float z1,
                                        float z2,
                                        float z3,
                                        float sg1,
                                        float sg2,
                                        elastica_rod_f32 *rod);

/**
 * The helix of radius ρ0 and pitch p_z, handedness sg = ±1 (eq. 4.1 with ERRATA B6;
 * `elastica::Rod::from_helix`), with u2 = u3 = ρ0² exactly.
 *
 * Errors: `ELASTICA_NOT_FINITE`, `ELASTICA_INVALID_HELIX` (ρ0 ≤ 0 or sg ≠ ±1),
 * `ELASTICA_TOO_LARGE`, pointer statuses.
 */
elastica_status elastica_rod_from_helix_f64(double rho0,
                                            double pz,
                                            double sg,
                                            elastica_rod_f64 *rod);

/**
 * The `float` twin of `elastica_rod_from_helix_f64`.
 */
elastica_status elastica_rod_from_helix_f32(float rho0, float pz, float sg, elastica_rod_f32 *rod);

/**
 * Rod k ∈ 1..=4 of the envelope (ρH, ρG) with parameter a (eq. 5.20–5.26, ERRATA B10;
 * `elastica::Rod::from_envelope`), u3 − u2 = 4ρHρG exactly.
 *
 * Domain: 0 < ρG ≤ ρH, ρH ρG ≤ 1, (ρH + ρG)² − 2 ≤ a ≤ (ρH − ρG)² + 2, a branch with a rod.
 * Errors: `ELASTICA_NOT_FINITE`, `ELASTICA_INVALID_ENVELOPE`, `ELASTICA_TOO_LARGE`, pointer
 * statuses.
 */
elastica_status elastica_rod_from_envelope_f64(double rho_h,
                                               double rho_g,
                                               double a,
                                               uint32_t k,
                                               elastica_rod_f64 *rod);

/**
 * The `float` twin of `elastica_rod_from_envelope_f64`.
 */
elastica_status elastica_rod_from_envelope_f32(float rho_h,
                                               float rho_g,
                                               float a,
                                               uint32_t k,
                                               elastica_rod_f32 *rod);

/**
 * The rod's constants: (λ, tP, a), the roots, m, n, c_Ψ, the period, a_Min, a_Low, its class
 * (`elastica::Rod::constants`).
 *
 * Errors: `ELASTICA_NOT_BUILT` and the pointer statuses.
 */
elastica_status elastica_rod_constants_f64(const elastica_rod_f64 *rod,
                                           elastica_constants_f64 *out);

/**
 * The `float` twin of `elastica_rod_constants_f64`.
 */
elastica_status elastica_rod_constants_f32(const elastica_rod_f32 *rod,
                                           elastica_constants_f32 *out);

/**
 * Position r(s) = (x, y, z) at arc length s in the rod's frame (e_i, e_j, e_k), e_k along
 * the force, r(0) on e_i (eq. 2.12, 2.23–2.24, 2.34; `elastica::Rod::position`): one period
 * reduction, one Jacobi sn cn dn, one fused Carlson R_D/R_J, one sin/cos.
 *
 * Domain: finite s (any magnitude: whole periods are removed first). Errors:
 * `ELASTICA_NOT_FINITE`, `ELASTICA_NOT_BUILT`, pointer statuses. Accuracy: docs/accuracy.md,
 * rows "rod position" (budget 32 eps·max(1, |s|, √u3)).
 *
 */
elastica_status elastica_rod_position_f64(const elastica_rod_f64 *rod, double s, double out[3]);

/**
 * The `float` twin of `elastica_rod_position_f64`.
 *
 */
elastica_status elastica_rod_position_f32(const elastica_rod_f32 *rod, float s, float out[3]);

/**
 * Position, unit tangent and curvature at s, sharing one phase (one Jacobi call;
 * `elastica::Rod::sample` with `Want::ALL`).
 *
 * Errors: `ELASTICA_NOT_FINITE`, `ELASTICA_NOT_BUILT`, pointer statuses. Accuracy:
 * docs/accuracy.md, rows "rod position", "rod tangent".
 */
elastica_status elastica_rod_sample_f64(const elastica_rod_f64 *rod,
                                        double s,
                                        elastica_sample_f64 *out);

/**
 * The `float` twin of `elastica_rod_sample_f64`.
 */
elastica_status elastica_rod_sample_f32(const elastica_rod_f32 *rod,
                                        float s,
                                        elastica_sample_f32 *out);

/**
 * Positions at the `n` arc lengths `s[0..n]` into `out[0..n]` (`elastica::Rod::positions_into`).
 *
 * The arrays must not overlap (`ELASTICA_OVERLAP`); n = 0 accepts NULL arrays. Errors:
 * `ELASTICA_NOT_FINITE` if any s[i] is NaN or infinite (then nothing is written),
 * `ELASTICA_NOT_BUILT`, pointer and array statuses.
 */
elastica_status elastica_rod_positions_f64(const elastica_rod_f64 *rod,
                                           const double *s,
                                           size_t n,
                                           double (*out)[3]);

/**
 * The `float` twin of `elastica_rod_positions_f64`.
 */
elastica_status elastica_rod_positions_f32(const elastica_rod_f32 *rod,
                                           const float *s,
                                           size_t n,
                                           float (*out)[3]);

/**
 * Samples (position, tangent, curvature) at the `n` arc lengths `s[0..n]` into `out[0..n]`.
 *
 * As `elastica_rod_positions_f64`: disjoint arrays, nothing written on `ELASTICA_NOT_FINITE`.
 */
elastica_status elastica_rod_samples_f64(const elastica_rod_f64 *rod,
                                         const double *s,
                                         size_t n,
                                         elastica_sample_f64 *out);

/**
 * The `float` twin of `elastica_rod_samples_f64`.
 */
elastica_status elastica_rod_samples_f32(const elastica_rod_f32 *rod,
                                         const float *s,
                                         size_t n,
                                         elastica_sample_f32 *out);

/**
 * Positions on the uniform grid s_k = s0 + k·h, k = 0..n, into `out[0..n]`
 * (`elastica::Rod::positions_grid`): steps by the addition theorems of sn cn dn, E and Π with
 * exact anchors every few dozen points, several times cheaper per point than
 * `elastica_rod_position_f64`.
 *
 * Errors: `ELASTICA_NOT_FINITE` (s0, h, or a grid point not finite; points before it may be
 * written), `ELASTICA_NOT_BUILT`, pointer and array statuses. Accuracy: docs/accuracy.md,
 * rows "rod grid".
 */
elastica_status elastica_rod_positions_grid_f64(const elastica_rod_f64 *rod,
                                                double s0,
                                                double h,
                                                size_t n,
                                                double (*out)[3]);

/**
 * The `float` twin of `elastica_rod_positions_grid_f64`.
 */
elastica_status elastica_rod_positions_grid_f32(const elastica_rod_f32 *rod,
                                                float s0,
                                                float h,
                                                size_t n,
                                                float (*out)[3]);

/**
 * Largest |a|, |tP|, λ² a rod accepts in `double` (`elastica::param_limit`: beyond it p3's
 * discriminant would overflow; `ELASTICA_TOO_LARGE`).
 *
 * Errors: pointer statuses only.
 */
elastica_status elastica_param_limit_f64(double *out);

/**
 * The `float` twin of `elastica_param_limit_f64` (about 1.6e4).
 */
elastica_status elastica_param_limit_f32(float *out);

/**
 * The domain bound a_Min(λ, tP) (eq. 3.8; `elastica::a_min`): a rod exists for a ≥ a_Min
 * (`ELASTICA_BELOW_MINIMUM` below).
 *
 * Domain: finite λ, tP with λ², |tP| ≤ `elastica_param_limit_f64`. Errors:
 * `ELASTICA_NOT_FINITE`, `ELASTICA_TOO_LARGE`, pointer statuses.
 */
elastica_status elastica_a_min_f64(double lambda, double tp, double *out);

/**
 * The `float` twin of `elastica_a_min_f64`.
 */
elastica_status elastica_a_min_f32(float lambda, float tp, float *out);

/**
 * The name of a status code as a static, NUL-terminated string (`"ELASTICA_OK"`, …), or
 * `"ELASTICA_UNKNOWN_STATUS"` for a value that is no code. Never NULL.
 */
const char *elastica_status_name(int32_t status);

/**
 * The rod whose state at one point is `position` r0 (m), unit `tangent` t0, section direction
 * `d1` (⟂ t0; NULL: the library's deterministic choice), internal `force` F (N) and `moment`
 * M (N·m), with bending and twisting stiffness K0 = `k0`, K3 = `k3` (N·m²)
 * (`elastica::WorldRod::from_state`: λ = m·e_k, tP = m·t, a = 2e_k·t + |m⊥|² with m = M/√(K0F),
 * eq. 2.15–2.17; the force-free helix when F = 0).
 *
 * Domain: finite inputs; k0, k3 > 0; |t0| within √ε of 1; d1 unit and ⟂ t0 within √ε.
 * Errors: `ELASTICA_NOT_FINITE`, `ELASTICA_NON_POSITIVE_STIFFNESS`, `ELASTICA_ZERO_TANGENT`,
 * `ELASTICA_NON_UNIT_TANGENT`, `ELASTICA_NON_ORTHONORMAL_FRAME`, the canonical rod's
 * (`ELASTICA_BELOW_MINIMUM`, `ELASTICA_TOO_LARGE`, …), pointer statuses (every array but
 * `d1` must be non-NULL). On an error `*rod` is marked not built.
 *
 */
elastica_status elastica_world_rod_from_state_f64(double k0,
                                                  double k3,
                                                  const double position[3],
                                                  const double tangent[3],
                                                  const double *d1,
                                                  const double force[3],
                                                  const double moment[3],
                                                  elastica_world_rod_f64 *rod);

/**
 * The `float` twin of `elastica_world_rod_from_state_f64`.
 *
 */
elastica_status elastica_world_rod_from_state_f32(float k0,
                                                  float k3,
                                                  const float position[3],
                                                  const float tangent[3],
                                                  const float *d1,
                                                  const float force[3],
                                                  const float moment[3],
                                                  elastica_world_rod_f32 *rod);

/**
 * The canonical rod's (λ, tP, a), unit length μ̃ and abscissa s* of the given point.
 *
 * Errors: `ELASTICA_NOT_BUILT`, pointer statuses.
 */
elastica_status elastica_world_rod_params_f64(const elastica_world_rod_f64 *rod,
                                              elastica_world_params_f64 *out);

/**
 * The `float` twin of `elastica_world_rod_params_f64`.
 */
elastica_status elastica_world_rod_params_f32(const elastica_world_rod_f32 *rod,
                                              elastica_world_params_f32 *out);

/**
 * World position r(σ) (m) at arc length σ (m, may be negative) from the given point
 * (`elastica::WorldRod::position`); r(0) = r0 exactly.
 *
 * Errors: `ELASTICA_NOT_FINITE` (σ not finite, or the result overflows), `ELASTICA_NOT_BUILT`,
 * pointer statuses. Accuracy: docs/accuracy.md, rows "world rod position".
 *
 */
elastica_status elastica_world_rod_position_f64(const elastica_world_rod_f64 *rod,
                                                double sigma,
                                                double out[3]);

/**
 * The `float` twin of `elastica_world_rod_position_f64`.
 *
 */
elastica_status elastica_world_rod_position_f32(const elastica_world_rod_f32 *rod,
                                                float sigma,
                                                float out[3]);

/**
 * Full state at σ: position, section frame, force (constant) and moment
 * M(σ) = M0 + F × (r(σ) − r0) (eq. 2.9b–2.10; `elastica::WorldRod::state`).
 *
 * Errors: `ELASTICA_NOT_FINITE`, `ELASTICA_NOT_BUILT`, pointer statuses. Accuracy:
 * docs/accuracy.md, rows "world rod position", "world rod frame".
 */
elastica_status elastica_world_rod_state_f64(const elastica_world_rod_f64 *rod,
                                             double sigma,
                                             elastica_world_state_f64 *out);

/**
 * The `float` twin of `elastica_world_rod_state_f64`.
 */
elastica_status elastica_world_rod_state_f32(const elastica_world_rod_f32 *rod,
                                             float sigma,
                                             elastica_world_state_f32 *out);

/**
 * World positions at the `n` arc lengths `sigma[0..n]` into `out[0..n]`.
 *
 * Disjoint arrays (`ELASTICA_OVERLAP`); n = 0 accepts NULL arrays. `ELASTICA_NOT_FINITE` for
 * a non-finite σ writes nothing; for a result that overflows, the elements before it are
 * written.
 */
elastica_status elastica_world_rod_positions_f64(const elastica_world_rod_f64 *rod,
                                                 const double *sigma,
                                                 size_t n,
                                                 double (*out)[3]);

/**
 * The `float` twin of `elastica_world_rod_positions_f64`.
 */
elastica_status elastica_world_rod_positions_f32(const elastica_world_rod_f32 *rod,
                                                 const float *sigma,
                                                 size_t n,
                                                 float (*out)[3]);

/**
 * World states at the `n` arc lengths `sigma[0..n]` into `out[0..n]` (as
 * `elastica_world_rod_positions_f64`).
 */
elastica_status elastica_world_rod_states_f64(const elastica_world_rod_f64 *rod,
                                              const double *sigma,
                                              size_t n,
                                              elastica_world_state_f64 *out);

/**
 * The `float` twin of `elastica_world_rod_states_f64`.
 */
elastica_status elastica_world_rod_states_f32(const elastica_world_rod_f32 *rod,
                                              const float *sigma,
                                              size_t n,
                                              elastica_world_state_f32 *out);

#ifdef __cplusplus
}  // extern "C"
#endif  // __cplusplus

#endif  /* ELASTICA_H */

/* The object sizes above are the Rust library's (checked there at compile time against this
 * header, on every target); check the C compiler's layout of the objects against them. */
#ifdef __cplusplus
#define ELASTICA_STATIC_ASSERT static_assert
#define ELASTICA_ALIGNOF alignof
#else
#define ELASTICA_STATIC_ASSERT _Static_assert
#define ELASTICA_ALIGNOF _Alignof
#endif
ELASTICA_STATIC_ASSERT(sizeof(elastica_rod_f32) == ELASTICA_ROD_F32_SIZE, "elastica_rod_f32 size");
ELASTICA_STATIC_ASSERT(ELASTICA_ALIGNOF(elastica_rod_f32) == ELASTICA_ROD_F32_ALIGN, "elastica_rod_f32 alignment");
ELASTICA_STATIC_ASSERT(sizeof(elastica_rod_f64) == ELASTICA_ROD_F64_SIZE, "elastica_rod_f64 size");
ELASTICA_STATIC_ASSERT(ELASTICA_ALIGNOF(elastica_rod_f64) == ELASTICA_ROD_F64_ALIGN, "elastica_rod_f64 alignment");
ELASTICA_STATIC_ASSERT(sizeof(elastica_frame_f32) == ELASTICA_FRAME_F32_SIZE, "elastica_frame_f32 size");
ELASTICA_STATIC_ASSERT(ELASTICA_ALIGNOF(elastica_frame_f32) == ELASTICA_FRAME_F32_ALIGN, "elastica_frame_f32 alignment");
ELASTICA_STATIC_ASSERT(sizeof(elastica_frame_f64) == ELASTICA_FRAME_F64_SIZE, "elastica_frame_f64 size");
ELASTICA_STATIC_ASSERT(ELASTICA_ALIGNOF(elastica_frame_f64) == ELASTICA_FRAME_F64_ALIGN, "elastica_frame_f64 alignment");
ELASTICA_STATIC_ASSERT(sizeof(elastica_world_rod_f32) == ELASTICA_WORLD_ROD_F32_SIZE, "elastica_world_rod_f32 size");
ELASTICA_STATIC_ASSERT(ELASTICA_ALIGNOF(elastica_world_rod_f32) == ELASTICA_WORLD_ROD_F32_ALIGN, "elastica_world_rod_f32 alignment");
ELASTICA_STATIC_ASSERT(sizeof(elastica_world_rod_f64) == ELASTICA_WORLD_ROD_F64_SIZE, "elastica_world_rod_f64 size");
ELASTICA_STATIC_ASSERT(ELASTICA_ALIGNOF(elastica_world_rod_f64) == ELASTICA_WORLD_ROD_F64_ALIGN, "elastica_world_rod_f64 alignment");
ELASTICA_STATIC_ASSERT(sizeof(elastica_status) == 4, "elastica_status is an int32_t");
#undef ELASTICA_STATIC_ASSERT
#undef ELASTICA_ALIGNOF
