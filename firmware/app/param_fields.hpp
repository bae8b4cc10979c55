// Every parameter by name: {name, reference, min, max, unit}. The CAN parameter protocol and
// the CLI address fields as "lf.kp_x"; validation checks each field against its range here.
// The index of a field in this table is its stable id (append new fields at the end).
#pragma once

#include "firmware/app/params.hpp"
#include "firmware/math/scalar.hpp"
#include "firmware/robot/robot_model.hpp"

namespace mht {

template <class T>
struct ParamField {
    const char* name;
    T& (*ref)(Params<T>&);
    T min;
    T max;
    const char* unit;

    T get(const Params<T>& p) const { return ref(const_cast<Params<T>&>(p)); }
};

inline constexpr double kPi = 3.14159265358979323846;

// NOLINTBEGIN(cppcoreguidelines-macro-usage): a table of 60 rows reads best as one line each.
#define MHT_PARAM(name, member, lo, hi, unit) \
    ParamField<T> { name, [](Params<T>& p) -> T& { return p.member; }, num<T>(lo), num<T>(hi), unit }

template <class T>
inline constexpr ParamField<T> kParamFields[] = {
    MHT_PARAM("geom.wheel_radius", geometry.wheel_radius, 0.02, 0.5, "m"),
    MHT_PARAM("geom.half_track", geometry.half_track, 0.05, 1.0, "m"),
    MHT_PARAM("geom.hip_x", geometry.hip_x, 0.05, 1.5, "m"),
    MHT_PARAM("geom.hip_y", geometry.hip_y, 0.05, 1.0, "m"),
    MHT_PARAM("geom.thigh", geometry.leg.thigh, 0.05, 1.0, "m"),
    MHT_PARAM("geom.shank", geometry.leg.shank, 0.05, 1.0, "m"),
    MHT_PARAM("setpoint.pitch", posture_default.pitch, -0.6, 0.6, "rad"),
    MHT_PARAM("setpoint.roll", posture_default.roll, -0.6, 0.6, "rad"),
    MHT_PARAM("setpoint.height", posture_default.height, 0.05, 2.0, "m"),
    MHT_PARAM("setpoint.separation", posture_default.wheel_separation, 0.0, 3.0, "m"),
    MHT_PARAM("setpoint.pitch_max", posture_limits.pitch_max, 0.0, 0.6, "rad"),
    MHT_PARAM("setpoint.roll_max", posture_limits.roll_max, 0.0, 0.6, "rad"),
    MHT_PARAM("setpoint.height_min", posture_limits.height_min, 0.05, 2.0, "m"),
    MHT_PARAM("setpoint.height_max", posture_limits.height_max, 0.05, 2.0, "m"),
    MHT_PARAM("setpoint.separation_min", posture_limits.separation_min, 0.0, 3.0, "m"),
    MHT_PARAM("setpoint.separation_max", posture_limits.separation_max, 0.0, 3.0, "m"),
    MHT_PARAM("posture.k_pitch", posture.k_pitch, 0.0, 20.0, "1/s"),
    MHT_PARAM("posture.k_roll", posture.k_roll, 0.0, 20.0, "1/s"),
    MHT_PARAM("posture.k_height", posture.k_height, 0.0, 20.0, "1/s"),
    MHT_PARAM("posture.k_wheel_x", posture.k_wheel_x, 0.0, 20.0, "1/s"),
    MHT_PARAM("posture.hip_rate_max", posture.hip_rate_max, 0.01, 5.0, "rad/s"),
    MHT_PARAM("posture.knee_rate_max", posture.knee_rate_max, 0.01, 5.0, "rad/s"),
    MHT_PARAM("posture.singular_threshold", posture.damping.singular_threshold, 0.01, 0.9, "1"),
    MHT_PARAM("posture.damping_max", posture.damping.damping_max, 0.0, 1.0, "1"),
    MHT_PARAM("limits.hip_min", posture.limits.hip_min, -kPi, kPi, "rad"),
    MHT_PARAM("limits.hip_max", posture.limits.hip_max, -kPi, kPi, "rad"),
    MHT_PARAM("limits.knee_min", posture.limits.knee_min, -kPi, 0.0, "rad"),
    MHT_PARAM("limits.knee_max", posture.limits.knee_max, -kPi, 0.0, "rad"),
    MHT_PARAM("imu.time_constant", attitude.time_constant, 0.01, 100.0, "s"),
    MHT_PARAM("imu.accel_gate", attitude.accel_gate, 0.01, 1.0, "1"),
    MHT_PARAM("imu.gravity", attitude.gravity, 9.0, 10.5, "m/s^2"),
    MHT_PARAM("lf.kp_x", lf.kp_x, 0.0, 100.0, "1/s"),
    MHT_PARAM("lf.ki_x", lf.ki_x, 0.0, 100.0, "1/s^2"),
    MHT_PARAM("lf.kd_x", lf.kd_x, 0.0, 100.0, "1"),
    MHT_PARAM("lf.kp_y", lf.kp_y, 0.0, 100.0, "rad/(m s)"),
    MHT_PARAM("lf.ki_y", lf.ki_y, 0.0, 100.0, "rad/(m s^2)"),
    MHT_PARAM("lf.kd_y", lf.kd_y, 0.0, 100.0, "rad/m"),
    MHT_PARAM("lf.dead_zone_x", lf.dead_zone_x, 0.0, 5.0, "m"),
    MHT_PARAM("lf.dead_zone_y", lf.dead_zone_y, 0.0, 5.0, "m"),
    MHT_PARAM("lf.max_speed", lf.max_speed, 0.0, 5.0, "m/s"),
    MHT_PARAM("lf.max_turn_rate", lf.max_turn_rate, 0.0, 3.0, "rad/s"),
    MHT_PARAM("lf.derivative_tau", lf.derivative_tau, 0.0, 10.0, "s"),
    MHT_PARAM("stop.max_accel", stop.max_accel, 0.01, 10.0, "m/s^2"),
    MHT_PARAM("stop.max_turn_accel", stop.max_turn_accel, 0.01, 20.0, "rad/s^2"),
    MHT_PARAM("pid.hip.kp", pid.hip.kp, 0.0, 1000.0, "V/(rad/s)"),
    MHT_PARAM("pid.hip.ki", pid.hip.ki, 0.0, 10000.0, "V/rad"),
    MHT_PARAM("pid.hip.kd", pid.hip.kd, 0.0, 100.0, "V/(rad/s^2)"),
    MHT_PARAM("pid.hip.tau", pid.hip.derivative_tau, 0.0, 10.0, "s"),
    MHT_PARAM("pid.knee.kp", pid.knee.kp, 0.0, 1000.0, "V/(rad/s)"),
    MHT_PARAM("pid.knee.ki", pid.knee.ki, 0.0, 10000.0, "V/rad"),
    MHT_PARAM("pid.knee.kd", pid.knee.kd, 0.0, 100.0, "V/(rad/s^2)"),
    MHT_PARAM("pid.knee.tau", pid.knee.derivative_tau, 0.0, 10.0, "s"),
    MHT_PARAM("pid.wheel.kp", pid.wheel.kp, 0.0, 1000.0, "V/(rad/s)"),
    MHT_PARAM("pid.wheel.ki", pid.wheel.ki, 0.0, 10000.0, "V/rad"),
    MHT_PARAM("pid.wheel.kd", pid.wheel.kd, 0.0, 100.0, "V/(rad/s^2)"),
    MHT_PARAM("pid.wheel.tau", pid.wheel.derivative_tau, 0.0, 10.0, "s"),
    MHT_PARAM("pid.v_max", pid.max_voltage, 0.1, 48.0, "V"),
    MHT_PARAM("timeout.joints", timeout.joints, 0.005, 1.0, "s"),
    MHT_PARAM("timeout.imu", timeout.imu, 0.005, 1.0, "s"),
    MHT_PARAM("timeout.leader", timeout.leader, 0.02, 10.0, "s"),
    MHT_PARAM("timeout.command", timeout.command, 0.02, 60.0, "s"),
    MHT_PARAM("stuck.rate", stuck.rate_threshold, 0.0, 10.0, "rad/s"),
    MHT_PARAM("stuck.time", stuck.time, 0.02, 10.0, "s"),
    MHT_PARAM("enh.est.alpha", enh.estimator.alpha, 0.01, 1.0, "1"),
    MHT_PARAM("enh.est.beta", enh.estimator.beta, 0.0, 1.0, "1"),
    MHT_PARAM("enh.est.gate", enh.estimator.gate, 0.05, 10.0, "m"),
    MHT_PARAM("enh.est.max_speed", enh.estimator.max_speed, 0.0, 10.0, "m/s"),
    MHT_PARAM("enh.kp_x", enh.kp_x, 0.0, 20.0, "1/s"),
    MHT_PARAM("enh.brake_decel", enh.brake_decel, 0.0, 10.0, "m/s^2"),
    MHT_PARAM("enh.kp_y", enh.kp_y, 0.0, 20.0, "1/s"),
    MHT_PARAM("enh.dead_zone_x", enh.dead_zone_x, 0.0, 1.0, "m"),
    MHT_PARAM("enh.dead_zone_y", enh.dead_zone_y, 0.0, 1.0, "m"),
    MHT_PARAM("enh.lever_min", enh.lever_min, 0.05, 5.0, "m"),
    MHT_PARAM("enh.ff_speed_min", enh.ff_speed_min, 0.0, 2.0, "m/s"),
    MHT_PARAM("enh.ff_speed_full", enh.ff_speed_full, 0.0, 2.0, "m/s"),
    MHT_PARAM("enh.still_time", enh.still_time, 0.0, 10.0, "s"),
    MHT_PARAM("enh.skid_per_separation", enh.skid_per_separation, 0.0, 10.0, "1/m"),
    MHT_PARAM("enh.separation_ref", enh.separation_ref, 0.0, 3.0, "m"),
    MHT_PARAM("enh.turn_kp", enh.turn_kp, 0.0, 20.0, "1"),
    MHT_PARAM("enh.turn_ki", enh.turn_ki, 0.0, 100.0, "1/s"),
    MHT_PARAM("enh.turn_cmd_max", enh.turn_cmd_max, 0.0, 5.0, "rad/s"),
    MHT_PARAM("enh.integral_bleed_tau", enh.integral_bleed_tau, 0.01, 100.0, "s"),
    MHT_PARAM("enh.max_speed", enh.max_speed, 0.0, 5.0, "m/s"),
    MHT_PARAM("enh.max_turn_rate", enh.max_turn_rate, 0.0, 3.0, "rad/s"),
    MHT_PARAM("enh.max_accel", enh.max_accel, 0.01, 20.0, "m/s^2"),
    MHT_PARAM("enh.max_brake", enh.max_brake, 0.01, 20.0, "m/s^2"),
    MHT_PARAM("enh.max_jerk", enh.max_jerk, 0.1, 1000.0, "m/s^3"),
    MHT_PARAM("enh.max_turn_accel", enh.max_turn_accel, 0.01, 50.0, "rad/s^2"),
    MHT_PARAM("enh.max_turn_brake", enh.max_turn_brake, 0.01, 50.0, "rad/s^2"),
    MHT_PARAM("enh.max_turn_jerk", enh.max_turn_jerk, 0.1, 1000.0, "rad/s^3"),
    MHT_PARAM("enh.k_track", enh.k_track, 0.1, 100.0, "1/s"),
    MHT_PARAM("enh.est.alpha_still", enh.estimator.alpha_still, 0.01, 1.0, "1"),
    MHT_PARAM("enh.est.beta_still", enh.estimator.beta_still, 0.0, 1.0, "1"),
    MHT_PARAM("enh.turn_servo_full", enh.turn_servo_full, 0.0, 1.0, "rad/s"),
    MHT_PARAM("enh.est.manoeuvre", enh.estimator.manoeuvre, 0.0, 1.0, "m"),
    MHT_PARAM("enh.est.manoeuvre_lateral", enh.estimator.manoeuvre_lateral, 0.0, 1.0, "m"),
    MHT_PARAM("stuck.command_rate", stuck.command_rate, 0.01, 10.0, "rad/s"),
    MHT_PARAM("stuck.voltage", stuck.voltage, 0.1, 48.0, "V"),
    MHT_PARAM("imu.gyro_max", imu_check.gyro_max, 0.5, 30.0, "rad/s"),
    MHT_PARAM("imu.accel_min", imu_check.accel_min, 0.0, 9.0, "m/s^2"),
    MHT_PARAM("imu.accel_max", imu_check.accel_max, 10.5, 100.0, "m/s^2"),
    MHT_PARAM("gate.range", gate.range_tol, 0.01, 100.0, "m"),
    MHT_PARAM("gate.bearing", gate.bearing_tol, 0.01, 10.0, "rad"),
    MHT_PARAM("gate.range_rate", gate.range_rate, 0.0, 100.0, "m/s"),
    MHT_PARAM("gate.bearing_rate", gate.bearing_rate, 0.0, 100.0, "rad/s"),
    MHT_PARAM("enh.lateral_first", enh.lateral_first, 0.0, 1.0, "m"),
    MHT_PARAM("enh.turn_servo_band", enh.turn_servo_band, 0.0, 1.0, "rad/s"),
};

#undef MHT_PARAM
// NOLINTEND(cppcoreguidelines-macro-usage)

// NOLINTBEGIN(bugprone-sizeof-expression): clang-tidy 14 sees the variable template as
// sizeof(T)/sizeof(T); it is an array's size over its element's.
template <class T>
inline constexpr int kParamFieldCount =
    static_cast<int>(sizeof(kParamFields<T>) / sizeof(kParamFields<T>[0]));
// NOLINTEND(bugprone-sizeof-expression)

namespace param_detail {
constexpr bool same_name(const char* a, const char* b) {
    while (*a != '\0' && *a == *b) {
        ++a;
        ++b;
    }
    return *a == *b;
}
}  // namespace param_detail

// Index of the field called name, or -1.
template <class T>
constexpr int find_param_field(const char* name) {
    if (name == nullptr) return -1;
    for (int i = 0; i < kParamFieldCount<T>; ++i) {
        if (param_detail::same_name(kParamFields<T>[i].name, name)) return i;
    }
    return -1;
}

// nullptr for an index out of range.
template <class T>
constexpr const char* param_field_name(int index) {
    return index >= 0 && index < kParamFieldCount<T> ? kParamFields<T>[index].name : nullptr;
}

}  // namespace mht
