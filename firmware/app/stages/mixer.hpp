// Tick stage 7, the mixer: the twelve desired joint rates. Hips and knees from the posture
// law; each wheel its contact-slip compensation plus eqs. 9-10 of (v_d, omega_d).
#pragma once

#include "firmware/params/params.hpp"
#include "firmware/control/diff_drive.hpp"
#include "firmware/control/posture_law.hpp"
#include "firmware/control/wheel_compensation.hpp"
#include "firmware/robot/conventions.hpp"

namespace mht {

template <class T>
void mix_joint_rates(const Params<T>& p, const PostureCommand<T>& posture, T v_cmd, T omega_cmd,
                     T (&desired)[kJointCount]) {
    const DiffDriveParams<T> geometry{p.geometry.wheel_radius, p.geometry.half_track};
    const WheelRates<T> drive = wheel_rates_from_body(geometry, BodyRates<T>{v_cmd, omega_cmd});
    T wheel_rate[kLegCount];
    mix_wheel_rates(p.geometry.wheel_radius, posture, drive.left, drive.right, wheel_rate);
    for (int i = 0; i < kLegCount; ++i) {
        desired[joint_index(leg_of(i), JointKind::Hip)] = posture.rates[i].hip;
        desired[joint_index(leg_of(i), JointKind::Knee)] = posture.rates[i].knee;
        desired[joint_index(leg_of(i), JointKind::Wheel)] = wheel_rate[i];
    }
}

}  // namespace mht
