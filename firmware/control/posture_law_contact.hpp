// The posture law after Hylos (README.md, "Posture control"): the posture errors give a chassis
// twist, and the four legs' contact rows are solved together with it (posture_dls.hpp), so
// pitch, roll, height and the wheel positions are tracked with every contact held.
//
// 1. Desired twist xi_d = (V_z, w_x, w_y) = (k_h e_h, k_roll e_roll, k_pitch e_pitch): chassis
//    frame, pitch positive nose down about +y, roll positive left up about +x.
// 2. Each wheel's contact angle alpha_i (contact_jacobian.hpp): the chassis pitch plus the
//    ground's slope under the wheel (`slope`, 0 when the controller assumes level ground), and
//    the chassis' own travel over that slope, b_i = v sin(slope_i): the legs shorten as a wheel
//    climbs instead of waiting for the pitch error (feed-forward; 0 on level ground).
// 3. The position rows: each wheel moves along the ground at u_i = k_x (x_d,i - x_i).
// 4. The stacked damped least-squares solve; then posture_law.hpp's joint-rate and joint-range
//    limits (one scale for all eight rates; a rate cut at a joint limit).
// 5. For the wheel compensation (wheel_compensation.hpp): wheel_xdot[i] = r_w (s_i - w_y), with
//    s_i r_w the wheel centre's speed along the ground tangent from the twist and the final leg
//    rates: the rolling speed that keeps the contact from sliding, less the part the chassis'
//    own pitch rate already turns the wheel by (its spin is measured against the shank). The
//    twist's rotation rates count past a dead band of kRollingDeadBand only.
#pragma once

#include "firmware/control/contact_jacobian.hpp"
#include "firmware/control/posture_dls.hpp"
#include "firmware/control/posture_law.hpp"

namespace mht {

// rad/s: a chassis rotating faster than this asks more of the legs than their rate limits give.
inline constexpr double kMaxContactTwistRate = 4.0;

// rad/s: chassis rotation rates below this are not rolled for (the wheel compensation, 5.).
inline constexpr double kRollingDeadBand = 0.05;

// What the law needs beyond the posture estimate; zeros: level ground, chassis still.
template <class T>
struct ContactTerrain {
    T slope[kLegCount]{};  // ground slope under each wheel along the chassis heading, rad (+ = rising ahead)
    T speed{};             // chassis speed over the ground, m/s
};

template <class T>
PostureCommand<T> posture_law_contact(const ChassisGeometry<T>& g, const ContactGeometry<T>& cg,
                                      const PostureLawParams<T>& p, const PostureSetpoint<T>& setpoint,
                                      const PostureEstimate<T>& est, const LegState<T> (&legs)[kLegCount],
                                      const ContactTerrain<T>& terrain, T dt) {
    PostureCommand<T> cmd;
    ContactSolveInput<T> in;
    const T u = cg.unit;
    // Clamped as posture_leg_inverse.hpp clamps its velocities (kMaxLegSpeedInThighs): beyond
    // that the joint-rate limits cut anyway, and the clamp keeps the solve inside Q16's range.
    const T vmax = num<T>(kMaxLegSpeedInThighs * kContactScale);
    const T wmax = num<T>(kMaxContactTwistRate);
    in.twist_d.v_z = clamp_abs(p.k_height * u * (setpoint.height - est.height), vmax);
    in.twist_d.roll = clamp_abs(p.k_roll * (setpoint.roll - est.roll), wmax);
    in.twist_d.pitch = clamp_abs(p.k_pitch * (setpoint.pitch - est.pitch), wmax);
    const T half_separation = setpoint.wheel_separation * num<T>(0.5);
    const T k_wheel_x = p.k_wheel_x * u;
    const T speed = terrain.speed * u;
    ContactAngle<T> angle[kLegCount];
    ContactCentre<T> centre[kLegCount];
    for (int i = 0; i < kLegCount; ++i) {
        const T alpha = est.pitch + terrain.slope[i];
        angle[i] = contact_angle(alpha);
        centre[i] = contact_centre(cg, i, legs[i].trig);
        in.rows[i] = contact_rows(cg, legs[i].q, legs[i].trig, centre[i], angle[i]);
        in.lambda2[i] = contact_damping2(p.damping, legs[i].trig.sin_knee);
        in.b[i] = terrain.slope[i] == zero<T>() ? zero<T>() : clamp_abs(speed * sin(terrain.slope[i]), vmax);
        const T x_desired = is_front(leg_of(i)) ? half_separation : -half_separation;
        in.u[i] = clamp_abs(k_wheel_x * (x_desired - est.wheel_x[i]), vmax);
    }
    const ContactSolveResult<T> solved = solve_contacts(in);
    if (solved.damped) cmd.limit_flags |= kLimitSingularity;

    for (int i = 0; i < kLegCount; ++i) cmd.rates[i] = solved.rates[i];
    const T worst_ratio = posture_detail::rate_ratio(cmd.rates, p);
    ContactTwist<T> twist = solved.twist;  // scales with the leg rates
    if (worst_ratio > num<T>(1.0)) {
        const T scale = num<T>(1.0) / worst_ratio;
        for (LegRates<T>& r : cmd.rates) {
            r.hip = clamp_abs(r.hip * scale, p.hip_rate_max);  // clamp: rounding may overshoot
            r.knee = clamp_abs(r.knee * scale, p.knee_rate_max);
        }
        twist = {twist.v_z * scale, twist.roll * scale, twist.pitch * scale};
        cmd.limit_flags |= kLimitJointRate;
    }

    // The rotation rates the wheels roll for, less a dead band: a parked robot's posture law
    // answers the IMU's noise with a few hundredths of a rad/s, which would otherwise turn the
    // wheels back and forth (0.09 rad/s RMS) for contacts that move well under 1 cm/s.
    const T roll_rolling = dead_zone(twist.roll, num<T>(kRollingDeadBand));
    const T pitch_rolling = dead_zone(twist.pitch, num<T>(kRollingDeadBand));
    const T inv_dt = num<T>(1.0) / dt;
    const T metres = g.leg.thigh * num<T>(1.0 / kContactScale);  // per solve unit
    bool range_limited = false;
    for (int i = 0; i < kLegCount; ++i) {
        LegRates<T>& r = cmd.rates[i];
        r.hip = posture_detail::range_limited(legs[i].q.hip, r.hip, p.limits.hip_min, p.limits.hip_max, inv_dt,
                                              range_limited);
        r.knee = posture_detail::range_limited(legs[i].q.knee, r.knee, p.limits.knee_min, p.limits.knee_max, inv_dt,
                                               range_limited);
        const T along = contact_tangent_speed(in.rows[i], angle[i], centre[i], zero<T>(), twist.v_z, roll_rolling,
                                              pitch_rolling, r);
        cmd.wheel_xdot[i] = along * metres - g.wheel_radius * pitch_rolling;
    }
    if (range_limited) cmd.limit_flags |= kLimitJointRange;
    return cmd;
}

extern template PostureCommand<Q16> posture_law_contact(const ChassisGeometry<Q16>&, const ContactGeometry<Q16>&,
                                                        const PostureLawParams<Q16>&, const PostureSetpoint<Q16>&,
                                                        const PostureEstimate<Q16>&, const LegState<Q16> (&)[kLegCount],
                                                        const ContactTerrain<Q16>&, Q16);

}  // namespace mht
