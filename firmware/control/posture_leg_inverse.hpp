// Joint rates that move one wheel centre at a desired velocity: the leg Jacobian's inverse,
// damped near the stretched-leg singularity (damped least squares, variable damping):
//   qdot = J^T (J J^T + lambda^2 I)^-1 v
//   lambda^2 = lambda_max^2 (1 - (s / s0)^2) for s = |sin q_k| < s0, else 0.
// With lambda = 0 this is exactly J^-1 v. Near q_k = 0 the gain along the lost direction is
// sigma / (sigma^2 + lambda^2) <= 1 / (2 lambda): a fully stretched leg gets bounded rates, the
// unreachable part of v is simply not followed.
//
// Why polar coordinates: near the singularity the Cartesian J J^T has a tiny determinant that
// in Q16 is the difference of two O(1) products, each rounded, so the result would lose three
// digits. Damped least squares is invariant under a rotation of the task space, so the solve
// runs in the leg's polar frame instead (radial along hip->wheel, tangential across), where
// the Jacobian has the closed form (d = |hip->wheel|, phi = q_h + beta(q_k) its direction from
// straight down, rho = L2 / L1, lengths in units of L1):
//   d_dot     = k q_k_dot,                          k = -rho sin(q_k) / d
//   d phi_dot = d q_h_dot + t q_k_dot,              t = rho (rho + cos q_k) / d
//   d^2 = (1 - rho)^2 + 4 rho cos^2(q_k / 2),   rho + cos q_k = (rho - 1) + 2 cos^2(q_k / 2)
// k is a single product (full relative precision at the stretched leg), the half-angle forms
// keep d, t and the direction precise at the folded knee (the direction comes from the angles,
// not from the FK point, which there is a small difference of two long vectors), and every term of the 2x2 solve is built from k, d,
// t, so nothing cancels. Velocities come in "solve units", v * kSolveScale / L1 (the caller
// folds that factor into its gains, so the velocities are never rounded at a smaller scale),
// with kSolveScale = 4 lifting the damped system's determinant and lambda^2 well above Q16's
// LSB; lambda is therefore dimensionless, in units of L1.
#pragma once

#include "firmware/math/q16.hpp"
#include "firmware/math/scalar.hpp"
#include "firmware/robot/leg_kinematics.hpp"

namespace mht {

template <class T>
struct LegDampingParams {
    T singular_threshold = num<T>(0.2);  // s0: |sin q_k| below which damping starts (~11.5 deg)
    T damping_max = num<T>(0.1);         // lambda_max at a fully stretched leg, units of L1
};

template <class T>
struct LegRates {
    T hip{};   // rad/s
    T knee{};  // rad/s
};

template <class T>
struct LegInverseResult {
    LegRates<T> rates{};
    bool damped = false;  // lambda > 0 this tick
};

// Beyond +-kMaxLegSpeedInThighs thigh lengths per second (2.24 m/s for the default leg) a
// desired velocity component is clamped: the joint-rate limits (5 rad/s at most, ~1.5 m/s at
// the wheel) cut below that anyway, and the clamp keeps every product of the solve inside
// Q16's range (largest: k n_radial < 4 * 100 * 32 = 12800).
inline constexpr double kMaxLegSpeedInThighs = 8.0;
inline constexpr double kSolveScale = 4.0;

// Solve units per metre: kSolveScale / L1.
template <class T>
T solve_units_per_metre(const LegGeometry<T>& g) {
    return num<T>(kSolveScale) / g.thigh;
}

// rho = L2 / L1: depends on the geometry only, so a caller solving several legs divides once.
template <class T>
T leg_shank_ratio(const LegGeometry<T>& g) {
    return g.shank / g.thigh;
}

// vx, vz: the wheel centre's desired velocity relative to the hip in solve units (m/s times
// solve_units_per_metre); rho: leg_shank_ratio().
template <class T>
LegInverseResult<T> leg_damped_inverse(T rho, const LegTrig<T>& trig, const LegDampingParams<T>& p,
                                       T vx, T vz) {
    LegInverseResult<T> r;
    const T scale = num<T>(kSolveScale);
    const T s = abs_of(trig.sin_knee);
    T lambda2 = zero<T>();
    if (s < p.singular_threshold) {
        const T ratio = s / p.singular_threshold;
        const T lambda = p.damping_max * scale;
        lambda2 = lambda * lambda * (num<T>(1.0) - ratio * ratio);
        r.damped = lambda2 > zero<T>();
    }

    // The shape of the leg, scaled: (a, b) = scale (1 + rho cos q_k, rho sin q_k) is hip->wheel
    // in the thigh's frame, of length dist = scale d, at angle beta from the thigh.
    // h = 2 scale cos(q_k / 2) is scaled before squaring, so h^2 = 2 scale^2 (1 + cos q_k)
    // keeps its relative precision at the folded knee, where cos(q_k / 2) is small.
    const T h = num<T>(2.0 * kSolveScale) * trig.cos_half_knee;
    const T h2 = h * h;
    const T a = scale * (num<T>(1.0) - rho) + rho * h2 * num<T>(0.5 / kSolveScale);
    const T b = scale * rho * trig.sin_knee;
    const T dist = sqrt(a * a + b * b);
    if (!(dist > num<T>(1e-3))) return r;  // folded onto the hip: no direction to move along
    const T inv_dist = num<T>(1.0) / dist;
    const T cos_beta = a * inv_dist;
    const T sin_beta = b * inv_dist;
    // Radial unit vector (x, z) at phi = q_h + beta: (sin phi, -cos phi); tangential (cos, sin).
    const T ux = trig.sin_hip * cos_beta + trig.cos_hip * sin_beta;
    const T uz = trig.sin_hip * sin_beta - trig.cos_hip * cos_beta;
    const T vmax = num<T>(kMaxLegSpeedInThighs * kSolveScale);
    const T vxs = clamp_abs(vx, vmax);
    const T vzs = clamp_abs(vz, vmax);
    const T v_radial = vxs * ux + vzs * uz;
    const T v_tangential = vzs * ux - vxs * uz;

    // Polar Jacobian in solve units: A = [[0, k], [dist, t]] (rows radial, tangential;
    // columns hip, knee); scale^2 (rho + cos q_k) = scale^2 (rho - 1) + h^2 / 2.
    const T k = -(rho * trig.sin_knee) * num<T>(kSolveScale * kSolveScale) * inv_dist;
    const T t = rho * (num<T>(kSolveScale * kSolveScale) * (rho - num<T>(1.0)) + h2 * num<T>(0.5)) *
                inv_dist;

    const T m11 = k * k + lambda2;
    const T m12 = k * t;
    const T m22 = dist * dist + t * t + lambda2;
    const T det = k * k * dist * dist + lambda2 * (k * k + dist * dist + t * t) + lambda2 * lambda2;
    if (!(det > zero<T>())) return r;  // stretched and undamped (damping_max = 0): no motion
    // qdot = A^T adj(M) v / det: divide last, so the result is rounded once (dividing first
    // and then multiplying by dist, up to 8, would multiply that rounding too).
    const T n_radial = m22 * v_radial - m12 * v_tangential;
    const T n_tangential = m11 * v_tangential - m12 * v_radial;
    r.rates.hip = dist * n_tangential / det;
    r.rates.knee = (k * n_radial + t * n_tangential) / det;
    return r;
}

template <class T>
LegInverseResult<T> leg_damped_inverse(const LegGeometry<T>& g, const LegTrig<T>& trig,
                                       const LegDampingParams<T>& p, T vx, T vz) {
    return leg_damped_inverse(leg_shank_ratio(g), trig, p, vx, vz);
}

extern template LegInverseResult<Q16> leg_damped_inverse(Q16, const LegTrig<Q16>&,
                                                         const LegDampingParams<Q16>&, Q16, Q16);

}  // namespace mht
