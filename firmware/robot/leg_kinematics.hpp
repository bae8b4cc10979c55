// Planar kinematics of one MHT leg: hip and knee about the chassis lateral axis, wheel centre
// at the end of the shank (conventions.hpp, binding):
//   x =  L1 sin(q_h) + L2 sin(q_h + q_k)
//   z = -L1 cos(q_h) - L2 cos(q_h + q_k)
// in the leg's sagittal plane with the hip at the origin, x forward, z up. q = 0 hangs the leg
// straight down; the knee bends with q_k <= 0 (knee pointing forward).
//
// det J = L1 L2 sin(q_k): the leg is singular only when fully stretched (q_k = 0) or folded
// (q_k = -pi). The joint limits keep the knee away from folding; stretching is handled by the
// damped inverse in the posture law.
//
// Default joint limits (assumptions, overridable through Params): hip [-100 deg, +100 deg]
// (the thigh may swing to just past horizontal either way), knee [-170 deg, 0 deg] (the
// knee-forward branch only; -170 deg keeps the shank off the thigh).
#pragma once

#include "firmware/math/q16.hpp"
#include "firmware/math/scalar.hpp"
#include "firmware/robot/robot_model.hpp"

namespace mht {

template <class T>
struct LegGeometry {
    T thigh = num<T>(kDefaultGeometry.thigh_m);  // L1, m
    T shank = num<T>(kDefaultGeometry.shank_m);  // L2, m
};

template <class T>
struct LegAngles {
    T hip{};   // q_h, rad
    T knee{};  // q_k, rad
};

// Wheel-centre position relative to the hip, leg plane (m).
template <class T>
struct LegPoint {
    T x{};
    T z{};
};

// d(x, z) / d(q_h, q_k): row 0 is x, row 1 is z; column 0 is the hip, column 1 the knee.
template <class T>
struct LegJacobian {
    T dx_dhip{}, dx_dknee{};
    T dz_dhip{}, dz_dknee{};
};

inline constexpr double kDefaultHipMinRad = -100.0 * kDegToRad;
inline constexpr double kDefaultHipMaxRad = 100.0 * kDegToRad;
inline constexpr double kDefaultKneeMinRad = -170.0 * kDegToRad;
inline constexpr double kDefaultKneeMaxRad = 0.0;

template <class T>
struct LegJointLimits {
    T hip_min = num<T>(kDefaultHipMinRad);
    T hip_max = num<T>(kDefaultHipMaxRad);
    T knee_min = num<T>(kDefaultKneeMinRad);
    T knee_max = num<T>(kDefaultKneeMaxRad);
};

// The trigonometric values FK, the Jacobian and the posture law share: computed once per leg
// per tick (two sincos, two single calls).
template <class T>
struct LegTrig {
    T sin_hip{}, cos_hip{};
    T sin_leg{}, cos_leg{};  // of q_h + q_k: the shank's absolute angle
    T sin_knee{};            // of q_k alone: gives det J without cancellation
    // cos(q_k / 2): 1 + cos q_k = 2 cos^2(q_k / 2) keeps its relative precision near the
    // folded knee (q_k -> -pi), where 1 + cos q_k itself would be a difference of O(1) values.
    T cos_half_knee{};
};

template <class T>
LegTrig<T> leg_trig(const LegAngles<T>& q) {
    const SinCos<T> hip = sincos(q.hip);
    const SinCos<T> shank = sincos(q.hip + q.knee);
    return LegTrig<T>{hip.sin, hip.cos, shank.sin, shank.cos, sin(q.knee), cos(q.knee * num<T>(0.5))};
}

// The two links as vectors, L1 (sin q_h, cos q_h) and L2 (sin, cos)(q_h + q_k): the four
// products FK and the Jacobian are both made of (the Jacobian's hip column is the FK point
// turned by 90 degrees), so a caller wanting both forms them once.
template <class T>
struct LegLinks {
    T thigh_sin{}, thigh_cos{};
    T shank_sin{}, shank_cos{};
};

template <class T>
LegLinks<T> leg_links(const LegGeometry<T>& g, const LegTrig<T>& t) {
    return LegLinks<T>{g.thigh * t.sin_hip, g.thigh * t.cos_hip, g.shank * t.sin_leg, g.shank * t.cos_leg};
}

template <class T>
LegPoint<T> leg_forward(const LegLinks<T>& l) {
    return LegPoint<T>{l.thigh_sin + l.shank_sin, -l.thigh_cos - l.shank_cos};
}

template <class T>
LegPoint<T> leg_forward(const LegGeometry<T>& g, const LegTrig<T>& t) {
    return leg_forward(leg_links(g, t));
}

template <class T>
LegPoint<T> leg_forward(const LegGeometry<T>& g, const LegAngles<T>& q) {
    return leg_forward(g, leg_trig(q));
}

// Knee column: d(x, z) / d(q_h + q_k) = L2 (cos, sin)(q_h + q_k); the hip column adds the thigh's.
template <class T>
LegJacobian<T> leg_jacobian(const LegLinks<T>& l) {
    return LegJacobian<T>{l.thigh_cos + l.shank_cos, l.shank_cos, l.thigh_sin + l.shank_sin, l.shank_sin};
}

template <class T>
LegJacobian<T> leg_jacobian(const LegGeometry<T>& g, const LegTrig<T>& t) {
    return leg_jacobian(leg_links(g, t));
}

// L1 L2 sin(q_k), from the angle rather than from the entries (no cancellation in Q16).
template <class T>
T leg_jacobian_determinant(const LegGeometry<T>& g, const LegTrig<T>& t) {
    return g.thigh * g.shank * t.sin_knee;
}

template <class T>
struct LegIkResult {
    LegAngles<T> q{};
    // False when the point lies outside the annulus |L1 - L2| <= d <= L1 + L2: q then reaches
    // the nearest point on the same ray (stretched or folded leg).
    bool reachable = false;
};

// Closed form, knee-forward branch (q_k in [-pi, 0]):
//   cos q_k = (d^2 - L1^2 - L2^2) / (2 L1 L2),      q_k = -acos(.)
//   q_h = atan2(x, -z) - atan2(L2 sin q_k, L1 + L2 cos q_k)
// The second atan2 uses the q_k actually chosen, so FK(IK(p)) stays on the ray to p even where
// acos is ill-conditioned (nearly stretched): the round trip errs only in the distance, where
// the stretched leg is insensitive to q_k.
template <class T>
LegIkResult<T> leg_inverse(const LegGeometry<T>& g, const LegPoint<T>& p) {
    const T d2 = p.x * p.x + p.z * p.z;
    const T l1l2 = g.thigh * g.shank;
    const T numerator = d2 - g.thigh * g.thigh - g.shank * g.shank;
    const T denominator = l1l2 + l1l2;
    const T cos_knee_raw = numerator / denominator;
    const T one = num<T>(1.0);
    const bool reachable = !(cos_knee_raw > one) && !(cos_knee_raw < -one);
    const T cos_knee = clamp(cos_knee_raw, -one, one);
    const T knee = -acos(cos_knee);
    const T sin_knee = sin(knee);
    const T hip = atan2(p.x, -p.z) - atan2(g.shank * sin_knee, g.thigh + g.shank * cos(knee));
    return LegIkResult<T>{LegAngles<T>{hip, knee}, reachable};
}

template <class T>
bool within_limits(const LegJointLimits<T>& lim, const LegAngles<T>& q) {
    return !(q.hip < lim.hip_min) && !(q.hip > lim.hip_max) && !(q.knee < lim.knee_min) &&
           !(q.knee > lim.knee_max);
}

extern template LegIkResult<Q16> leg_inverse(const LegGeometry<Q16>&, const LegPoint<Q16>&);

}  // namespace mht
