// The posture law: velocity-based inverse kinematics after the Hylos algorithm (paper Sec. III,
// README.md). Posture p = (pitch, roll, height, wheel positions).
//
// 1. Posture error -> desired chassis motion, each a proportional law:
//      height rate h_dot = k_h e_h,  pitch rate = k_pitch e_pitch,  roll rate = k_roll e_roll.
// 2. Chassis motion -> wheel-centre velocity relative to each hip (chassis frame). The wheels
//    stay on the ground, so a hip at (x_h, y_h) that must rise by h_dot - x_h pitch_dot +
//    y_h roll_dot (pitch positive nose down, roll positive left up) needs its wheel to move
//    down relative to it by as much; wheel positions are corrected horizontally:
//      vz_i = -k_h e_h + k_pitch e_pitch x_h,i - k_roll e_roll y_h,i
//      vx_i =  k_x (x_d,i - x_i),   x_d = +separation/2 (front legs), -separation/2 (rear)
// 3. Each leg's damped inverse Jacobian (posture_leg_inverse.hpp) -> hip and knee rates.
// 4. Joint-rate limits: when any of the eight rates exceeds its limit, all eight are scaled by
//    one factor, so the chassis still moves in the commanded direction, only slower
//    (kLimitJointRate).
// 5. Joint-range limits: a rate that would carry a joint past its limit within one period is
//    cut to reach the limit exactly, and never pushes a joint already past it further
//    (kLimitJointRange). This changes that leg's wheel motion; the wheel compensation uses the
//    final rates, so the contacts still do not slide.
// The result also carries each wheel centre's horizontal velocity relative to its hip, J_x qdot
// with the final rates: what the wheel compensation needs.
#pragma once

#include <cstdint>

#include "firmware/core/modes.hpp"
#include "firmware/core/step_io.hpp"
#include "firmware/control/posture_leg_inverse.hpp"
#include "firmware/estimation/posture_estimate.hpp"
#include "firmware/math/q16.hpp"
#include "firmware/math/scalar.hpp"
#include "firmware/robot/chassis_geometry.hpp"
#include "firmware/robot/conventions.hpp"
#include "firmware/robot/leg_kinematics.hpp"

namespace mht {

template <class T>
struct PostureLawParams {
    T k_pitch = num<T>(3.0);   // 1/s: 2 lets the ramp's 4 deg/s pitch disturbance reach 3.2 deg
    T k_roll = num<T>(2.0);    // 1/s
    T k_height = num<T>(2.0);  // 1/s
    T k_wheel_x = num<T>(1.0); // 1/s
    T hip_rate_max = num<T>(0.6);   // rad/s: below the ~1 rad/s a hip reaches at 12 V, so the
    T knee_rate_max = num<T>(0.6);  // joint PID keeps headroom to track
    LegDampingParams<T> damping{};
    LegJointLimits<T> limits{};
    // Which law the posture stage runs (posture_stage.hpp): below 0.5 this one, the paper's
    // per-leg small-angle law; otherwise the stacked contact law (posture_law_contact.hpp).
    T law = num<T>(1.0);
};

template <class T>
struct PostureCommand {
    LegRates<T> rates[kLegCount]{};
    T wheel_xdot[kLegCount]{};  // wheel centre relative to its hip, chassis x, m/s
    uint32_t limit_flags = 0;   // kLimitJointRate, kLimitJointRange, kLimitSingularity
};

namespace posture_detail {

// Largest |rate| / limit over all legs' joints. The largest |rate| per kind is divided once:
// a quotient rounded to nearest is monotone in its numerator for a positive limit, so this is
// the largest of the eight quotients exactly, for two divisions instead of eight.
template <class T>
T rate_ratio(const LegRates<T> (&rates)[kLegCount], const PostureLawParams<T>& p) {
    T hip = zero<T>();
    T knee = zero<T>();
    for (const LegRates<T>& r : rates) {
        hip = max_of(hip, abs_of(r.hip));
        knee = max_of(knee, abs_of(r.knee));
    }
    return max_of(hip / p.hip_rate_max, knee / p.knee_rate_max);
}

// A rate that keeps angle + rate dt inside [lo, hi], never pushing further out.
template <class T>
T range_limited(T angle, T rate, T lo, T hi, T inv_dt, bool& limited) {
    const T up = max_of((hi - angle) * inv_dt, zero<T>());
    const T down = min_of((lo - angle) * inv_dt, zero<T>());
    const T out = clamp(rate, down, up);
    if (out != rate) limited = true;
    return out;
}

}  // namespace posture_detail

// dt: control period, s (> 0).
template <class T>
PostureCommand<T> posture_law(const ChassisGeometry<T>& g, const PostureLawParams<T>& p,
                              const PostureSetpoint<T>& setpoint, const PostureEstimate<T>& est,
                              const LegState<T> (&legs)[kLegCount], T dt) {
    PostureCommand<T> cmd;
    // Gains in solve units (posture_leg_inverse.hpp), so each velocity is rounded once, at the
    // scale the solve uses.
    const T unit = solve_units_per_metre(g.leg);
    const T k_height = p.k_height * unit;
    const T k_pitch_x = p.k_pitch * unit * g.hip_x;
    const T k_roll_y = p.k_roll * unit * g.hip_y;
    const T k_wheel_x = p.k_wheel_x * unit;
    const T e_height = setpoint.height - est.height;
    const T e_pitch = setpoint.pitch - est.pitch;
    const T e_roll = setpoint.roll - est.roll;
    const T half_separation = setpoint.wheel_separation * num<T>(0.5);

    const T rho = leg_shank_ratio(g.leg);  // once per tick, not per leg
    for (int i = 0; i < kLegCount; ++i) {
        const Leg leg = leg_of(i);
        const T x_desired = is_front(leg) ? half_separation : -half_separation;
        const T vx = k_wheel_x * (x_desired - est.wheel_x[i]);
        const T pitch_part = k_pitch_x * e_pitch;
        const T roll_part = k_roll_y * e_roll;
        const T vz = (is_front(leg) ? pitch_part : -pitch_part) - k_height * e_height -
                     (is_left(leg) ? roll_part : -roll_part);
        const LegInverseResult<T> inv =
            leg_damped_inverse(rho, legs[i].trig, p.damping, vx, vz);
        if (inv.damped) cmd.limit_flags |= kLimitSingularity;
        cmd.rates[i] = inv.rates;
    }

    const T worst_ratio = posture_detail::rate_ratio(cmd.rates, p);

    if (worst_ratio > num<T>(1.0)) {
        const T scale = num<T>(1.0) / worst_ratio;
        for (LegRates<T>& r : cmd.rates) {
            r.hip = clamp_abs(r.hip * scale, p.hip_rate_max);  // clamp: rounding may overshoot
            r.knee = clamp_abs(r.knee * scale, p.knee_rate_max);
        }
        cmd.limit_flags |= kLimitJointRate;
    }

    const T inv_dt = num<T>(1.0) / dt;
    bool range_limited = false;
    for (int i = 0; i < kLegCount; ++i) {
        LegRates<T>& r = cmd.rates[i];
        r.hip = posture_detail::range_limited(legs[i].q.hip, r.hip, p.limits.hip_min,
                                              p.limits.hip_max, inv_dt, range_limited);
        r.knee = posture_detail::range_limited(legs[i].q.knee, r.knee, p.limits.knee_min,
                                               p.limits.knee_max, inv_dt, range_limited);
        const LegJacobian<T>& j = legs[i].jacobian;
        cmd.wheel_xdot[i] = j.dx_dhip * r.hip + j.dx_dknee * r.knee;
    }
    if (range_limited) cmd.limit_flags |= kLimitJointRange;
    return cmd;
}

extern template PostureCommand<Q16> posture_law(const ChassisGeometry<Q16>&,
                                                const PostureLawParams<Q16>&,
                                                const PostureSetpoint<Q16>&,
                                                const PostureEstimate<Q16>&,
                                                const LegState<Q16> (&)[kLegCount], Q16);

}  // namespace mht
