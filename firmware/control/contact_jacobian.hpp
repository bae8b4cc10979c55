// One leg's rows of the stacked contact Jacobian (after Hylos: Grand, Ben Amar, Plumet, Bidaud,
// ICRA 2004), in the chassis frame, in contact solve units (below).
//
// The wheel centre c = (c_x, c_y, c_z) (chassis frame) of a wheel that rolls without sliding
// moves, over the ground, along the ground's tangent at its contact. With the contact at angle
// alpha from straight below the centre (in the leg plane, positive = contact ahead: the ground
// rises ahead, seen from the chassis; on flat ground alpha = the chassis pitch), the contact
// normal is n = (-sin a, 0, cos a) and the tangent t = (cos a, 0, sin a). The centre's velocity
// is V + w x c + J qdot (chassis twist V = (V_x, 0, V_z), w = (w_x roll rate, w_y pitch rate,
// 0), the leg's own J qdot), so staying on the ground is the row
//   n . (J qdot) + G xi = -n_x V_x,   G = (n_z, n_z c_y, n_x c_z - n_z c_x),   xi = (V_z, w_x, w_y)
// and the wheel's position along the ground is the row t . (J qdot) = u (the position task).
// The rolling spin follows from the same velocity (wheel_rolling_rate below).
//
// Contact solve units: lengths in L1 / kContactScale (so a velocity v is v kContactScale / L1,
// a rate stays rad/s). kContactScale = 2 keeps det J = 4 sin(q_k) well above Q16's LSB down to
// sin q_k = 0.05 while every product of the solve (posture_dls.hpp) stays far inside Q16's range.
#pragma once

#include "firmware/control/posture_leg_inverse.hpp"
#include "firmware/math/q16.hpp"
#include "firmware/math/scalar.hpp"
#include "firmware/robot/chassis_geometry.hpp"
#include "firmware/robot/leg_kinematics.hpp"

namespace mht {

inline constexpr double kContactScale = 2.0;
// Solve units (0.014 m for the default leg; the knee's -170 deg limit keeps 0.05 m).
inline constexpr double kFoldedDistance = 0.1;

template <class T>
struct ContactAngle {
    T alpha = zero<T>();  // rad
    T sin_a = zero<T>();
    T cos_a = num<T>(1.0);
};

template <class T>
ContactAngle<T> contact_angle(T alpha) {
    const SinCos<T> sc = sincos(alpha);
    return ContactAngle<T>{alpha, sc.sin, sc.cos};
}

// The leg's rows in its polar frame (posture_leg_inverse.hpp: radial along hip->wheel,
// tangential across), where the Jacobian A_p = [[0, k], [dist, t]] keeps full precision at the
// stretched and the folded leg; (n_r, n_t), (t_r, t_t) are the contact normal and tangent in
// that frame, so the Cartesian rows are n.J = (n_t dist, n_r k + n_t t) and likewise for t.
template <class T>
struct ContactRows {
    T k{}, t{}, dist{};             // polar Jacobian, solve units
    T n_r{}, n_t{}, t_r{}, t_t{};   // the contact's (n, t) in the polar frame
    T g_z{}, g_roll{}, g_pitch{};   // G: the normal row's coupling to xi = (V_z, w_x, w_y)
    bool valid = false;             // false when the leg is folded onto its hip (kFoldedDistance)
};

// The chassis geometry in solve units, computed once per parameter change.
template <class T>
struct ContactGeometry {
    T unit{};          // solve units per metre: kContactScale / L1
    T thigh{}, shank{};  // L1, L2 in solve units
    T l1l2{};          // L1 L2, solve units^2
    T hip_x[kLegCount]{}, hip_y[kLegCount]{};
};

template <class T>
ContactGeometry<T> contact_geometry(const ChassisGeometry<T>& g) {
    ContactGeometry<T> c;
    c.unit = num<T>(kContactScale) / g.leg.thigh;
    c.thigh = num<T>(kContactScale);
    c.shank = g.leg.shank * c.unit;
    c.l1l2 = c.thigh * c.shank;
    for (int i = 0; i < kLegCount; ++i) {
        c.hip_x[i] = hip_x_of(g, i) * c.unit;
        c.hip_y[i] = hip_y_of(g, i) * c.unit;
    }
    return c;
}

// Wheel centre of leg i in the chassis frame, solve units (from the angles, so each coordinate
// is rounded once at this scale).
template <class T>
struct ContactCentre {
    T x{}, y{}, z{};
};

template <class T>
ContactCentre<T> contact_centre(const ContactGeometry<T>& g, int leg, const LegTrig<T>& t) {
    return ContactCentre<T>{g.hip_x[leg] + g.thigh * t.sin_hip + g.shank * t.sin_leg, g.hip_y[leg],
                            -(g.thigh * t.cos_hip) - g.shank * t.cos_leg};
}

// The leg's rows. dist, k, t as posture_leg_inverse.hpp (half-angle forms), at kContactScale.
//
// The contact's (n, t) in the polar frame are one rotation: with phi = q_hip + beta - alpha
// (beta the hip->wheel line's angle from the thigh, atan2(pb, pa)),
//   n = (n_r, n_t) = (-cos phi, sin phi),  t = (t_r, t_t) = (sin phi, cos phi),
// formed from one sincos of phi summed as a binary angle (exact_angle, atan2_angle): each of
// the four is then one rounding of the sine or cosine of an angle within 0.11 LSB of phi (the
// atan polynomial's error), and n and t stay orthonormal. Near a
// stretched, damped leg the solve (posture_dls.hpp) multiplies them by M_p's large entry (up
// to ~20 against ~0.04 in the weak direction): a product of rounded rotations (two levels of
// Q16 products, as this was first written) left n_r 1.3 LSB out, which moved a leg rate by
// 2.1x the reference test's bound (posture_dls_reference_test.cpp).
template <class T>
ContactRows<T> contact_rows(const ContactGeometry<T>& g, const LegAngles<T>& q, const LegTrig<T>& trig,
                            const ContactCentre<T>& c, const ContactAngle<T>& a) {
    ContactRows<T> r;
    const T scale = num<T>(kContactScale);
    const T rho = g.shank * num<T>(1.0 / kContactScale);
    const T h = num<T>(2.0 * kContactScale) * trig.cos_half_knee;
    const T h2 = h * h;
    const T pa = scale * (num<T>(1.0) - rho) + rho * h2 * num<T>(0.5 / kContactScale);
    const T pb = scale * rho * trig.sin_knee;
    r.dist = sqrt(pa * pa + pb * pb);
    r.g_z = a.cos_a;
    r.g_roll = a.cos_a * c.y;
    r.g_pitch = -(a.sin_a * c.z) - a.cos_a * c.x;
    // A leg folded to within kFoldedDistance of its hip (far beyond the knee's mechanical
    // range) has no usable direction: left out of the stacked solve, so it cannot bend the
    // twist the other legs follow.
    if (!(r.dist > num<T>(kFoldedDistance))) return r;
    r.valid = true;
    const T inv_dist = num<T>(1.0) / r.dist;
    r.k = -(rho * trig.sin_knee) * num<T>(kContactScale * kContactScale) * inv_dist;
    r.t = rho * (num<T>(kContactScale * kContactScale) * (rho - num<T>(1.0)) + h2 * num<T>(0.5)) * inv_dist;
    const SinCos<T> phi = sincos(exact_angle(q.hip) + atan2_angle(pb, pa) - exact_angle(a.alpha));
    r.n_r = -phi.cos;
    r.n_t = phi.sin;
    r.t_r = phi.sin;
    r.t_t = phi.cos;
    return r;
}

// The wheel centre's speed along the ground tangent, solve units: t . (V + w x c + J qdot)
// with V = (v_x, 0, v_z); t . (w x c) = cos a w_y c_z + sin a (w_x c_y - w_y c_x).
template <class T>
T contact_tangent_speed(const ContactRows<T>& r, const ContactAngle<T>& a, const ContactCentre<T>& c, T v_x, T v_z,
                        T w_x, T w_y, const LegRates<T>& leg) {
    const T twist = a.cos_a * (v_x + w_y * c.z) + a.sin_a * (v_z + w_x * c.y - w_y * c.x);
    return twist + r.t_t * (r.dist * leg.hip + r.t * leg.knee) + r.t_r * (r.k * leg.knee);
}

extern template ContactGeometry<Q16> contact_geometry(const ChassisGeometry<Q16>&);
extern template ContactCentre<Q16> contact_centre(const ContactGeometry<Q16>&, int, const LegTrig<Q16>&);
extern template ContactAngle<Q16> contact_angle(Q16);
extern template ContactRows<Q16> contact_rows(const ContactGeometry<Q16>&, const LegAngles<Q16>&, const LegTrig<Q16>&,
                                              const ContactCentre<Q16>&, const ContactAngle<Q16>&);
extern template Q16 contact_tangent_speed(const ContactRows<Q16>&, const ContactAngle<Q16>&, const ContactCentre<Q16>&,
                                          Q16, Q16, Q16, Q16, const LegRates<Q16>&);

}  // namespace mht
