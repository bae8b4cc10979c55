// Wheel rates that keep the contacts from sliding while the legs move, plus the
// leader-follower drive on top (paper eqs. 9-10).
//
// conventions.hpp: the wheel's rolling angle relative to the chassis is
// q_wheel - q_hip - q_knee, so a wheel centre moving at xdot over the ground rolls without
// sliding when
//   qdot_wheel = xdot / r_w + qdot_hip + qdot_knee.
// With the chassis still, the centre's speed over the ground is its speed relative to the hip,
// J_x qdot (from the posture law's final rates). The chassis' own motion is the drive's part:
// the left wheels add omega_l, the right wheels omega_r (in POSTURE both are zero: the wheels
// then only compensate, and the robot stands still).
#pragma once

#include "firmware/control/posture_law.hpp"
#include "firmware/math/q16.hpp"
#include "firmware/math/scalar.hpp"
#include "firmware/robot/conventions.hpp"

namespace mht {

template <class T>
T wheel_compensation_rate(T wheel_xdot, const LegRates<T>& leg, T inv_wheel_radius) {
    return wheel_xdot * inv_wheel_radius + leg.hip + leg.knee;
}

// wheel_rate[i]: the wheel joint's desired rate for leg i (joint 3 i + 2), rad/s.
template <class T>
void mix_wheel_rates(T wheel_radius, const PostureCommand<T>& posture, T drive_left,
                     T drive_right, T (&wheel_rate)[kLegCount]) {
    const T inv_radius = num<T>(1.0) / wheel_radius;
    for (int i = 0; i < kLegCount; ++i) {
        const T drive = is_left(leg_of(i)) ? drive_left : drive_right;
        wheel_rate[i] =
            wheel_compensation_rate(posture.wheel_xdot[i], posture.rates[i], inv_radius) + drive;
    }
}

}  // namespace mht
