// Differential-drive kinematics of the skid-steering MHT (paper eqs. 1, 2, 9, 10).
//
// The paper neglects skidding resistance, so the chassis moves like a two-wheel differential
// drive: the left wheels (FL, RL) turn at omega_l, the right wheels (FR, RR) at omega_r.
//   forward  (1) v_x   = (r_w / 2)  (omega_r + omega_l)
//            (2) omega = (r_w / 2c) (omega_r - omega_l)
//   inverse  (9)  omega_l = (v_x - c omega) / r_w
//            (10) omega_r = (v_x + c omega) / r_w
// Signs (conventions.hpp): v_x positive forward, omega positive counter-clockwise (left turn),
// wheel rates positive rolling the robot forward. r_w > 0 and c > 0 are the caller's contract
// (Q16 division by zero saturates, float/double give inf).
#pragma once

#include "firmware/math/q16.hpp"
#include "firmware/math/scalar.hpp"
#include "firmware/robot/robot_model.hpp"

namespace mht {

template <class T>
struct DiffDriveParams {
    T wheel_radius = num<T>(kDefaultGeometry.wheel_radius_m);  // r_w, m
    T half_track = num<T>(kDefaultGeometry.half_track_m);      // c, m
};

template <class T>
struct BodyRates {
    T v{};      // v_x, m/s
    T omega{};  // rad/s
};

template <class T>
struct WheelRates {
    T left{};   // omega_l, rad/s
    T right{};  // omega_r, rad/s
};

// Eqs. 1 and 2. The sum and difference of the wheel rates are exact; r_w multiplies them
// before anything is halved or divided, so Q16 rounds the small factors r_w / 2 or r_w / 2c
// never (rounding those first would scale their error by the wheel rate: 6e-3 rad/s at
// 40 rad/s). Q16 error: v <= 1 LSB, omega <= 0.5 + 0.25 / c LSB.
template <class T>
BodyRates<T> body_rates_from_wheels(const DiffDriveParams<T>& p, const WheelRates<T>& w) {
    const T track = p.half_track + p.half_track;  // 2c, exact
    return BodyRates<T>{p.wheel_radius * (w.right + w.left) * num<T>(0.5),
                        p.wheel_radius * (w.right - w.left) / track};
}

// Eqs. 9 and 10, as v / r_w -+ (c / r_w) omega: in Q16 the only product rounds after the
// divisions, so its 0.5 LSB is not scaled by 1 / r_w (it would be 5 LSB at r_w = 0.1 m).
// Q16 error <= 1 + 0.5 |omega| LSB.
template <class T>
WheelRates<T> wheel_rates_from_body(const DiffDriveParams<T>& p, const BodyRates<T>& b) {
    const T straight = b.v / p.wheel_radius;
    const T turn = p.half_track / p.wheel_radius * b.omega;
    return WheelRates<T>{straight - turn, straight + turn};
}

}  // namespace mht
