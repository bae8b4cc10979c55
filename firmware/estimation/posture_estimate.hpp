// Chassis posture from the legs and the measured attitude: height and the four wheel
// positions (PostureEstimate, step_io.hpp).
//
// Wheel positions: wheel_x[i] = hip_x_i + x_i (chassis frame, from leg FK alone).
// Height: the height of the chassis origin (the centre of the hip-axes plane) above the
// ground, with every wheel on the ground. A wheel centre at p_i = (wheel_x_i, hip_y_i, z_i) in
// the chassis frame lies depth_i = -(R p_i)_z below the origin, with (third row of
// R = Ry(pitch) Rx(roll))
//   depth_i = sin(pitch) p_x - cos(pitch) sin(roll) p_y - cos(pitch) cos(roll) p_z,
// and its contact r_w further down. The height is the mean over the four contacts: on flat
// ground they agree; on a slope the mean is the vertical distance from the origin to the plane
// through the contacts, under the contacts' centroid. (The contact is taken r_w straight below
// the wheel centre: exact for zero roll; at 5 deg roll the wheel disc's lowest point is 0.4 mm
// higher.)
#pragma once

#include "firmware/core/step_io.hpp"
#include "firmware/math/q16.hpp"
#include "firmware/math/scalar.hpp"
#include "firmware/robot/chassis_geometry.hpp"
#include "firmware/robot/conventions.hpp"
#include "firmware/robot/leg_kinematics.hpp"

namespace mht {

// One leg's kinematic state this tick, computed once and shared by the estimate, the posture
// law and the wheel compensation.
template <class T>
struct LegState {
    LegAngles<T> q{};
    LegTrig<T> trig{};
    LegPoint<T> wheel{};  // wheel centre relative to the hip
    LegJacobian<T> jacobian{};
};

template <class T>
LegState<T> leg_state(const LegGeometry<T>& g, const LegAngles<T>& q) {
    LegState<T> s;
    s.q = q;
    s.trig = leg_trig(q);
    const LegLinks<T> links = leg_links(g, s.trig);  // shared by FK and the Jacobian
    s.wheel = leg_forward(links);
    s.jacobian = leg_jacobian(links);
    return s;
}

// pitch_trig, roll_trig: sincos of pitch and roll (the attitude filter's, computed once per tick).
template <class T>
PostureEstimate<T> estimate_posture(const ChassisGeometry<T>& g, T pitch, T roll,
                                    const SinCos<T>& pitch_trig, const SinCos<T>& roll_trig,
                                    const LegState<T> (&legs)[kLegCount]) {
    PostureEstimate<T> e;
    e.pitch = pitch;
    e.roll = roll;
    const T sin_pitch = pitch_trig.sin;
    const T cos_pitch = pitch_trig.cos;
    const T lateral = cos_pitch * roll_trig.sin;
    const T vertical = cos_pitch * roll_trig.cos;
    T depth_sum = zero<T>();
    for (int i = 0; i < kLegCount; ++i) {
        const T px = hip_x_of(g, i) + legs[i].wheel.x;
        e.wheel_x[i] = px;
        depth_sum += sin_pitch * px - lateral * hip_y_of(g, i) - vertical * legs[i].wheel.z;
    }
    e.height = depth_sum * num<T>(0.25) + g.wheel_radius;
    return e;
}

template <class T>
PostureEstimate<T> estimate_posture(const ChassisGeometry<T>& g, T pitch, T roll,
                                    const LegState<T> (&legs)[kLegCount]) {
    return estimate_posture(g, pitch, roll, sincos(pitch), sincos(roll), legs);
}

}  // namespace mht
