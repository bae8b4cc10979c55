// One control tick of a run, as recorded for timeseries.csv and the metrics. All "true"
// quantities come from the plant, not from the sensors.
#pragma once

#include <array>
#include <cstdint>

#include "firmware/core/modes.hpp"
#include "firmware/robot/conventions.hpp"

namespace mht::sim {

struct SampleRow {
    double t_s;  // manoeuvre time: negative during the posture set-up
    double leader_x_m, leader_y_m;
    double x_m, y_m, heading_deg;
    double range_m, bearing_deg;            // true, horizontal plane
    double range_meas_m, bearing_meas_deg;  // newest delivered camera frame; NaN if none
    double leader_age_ms;                   // its age (NaN if none)
    double range_error_m, bearing_error_deg;
    double v_cmd_mps, omega_cmd_dps;  // the leader-follower's v_xd, omega_d (telemetry)
    double v_mps, omega_dps;          // true
    // True posture: pitch, roll and height from the plant's ground truth
    // (host_sim/plant/ground_truth.hpp: height along the terrain normal); the separation as the
    // controller defines it, from the plant's legs.
    double pitch_deg, roll_deg, height_m, wheel_separation_m;
    double pitch_cmd_deg, roll_cmd_deg, height_cmd_m, wheel_separation_cmd_m;
    double pitch_est_deg, roll_est_deg, height_est_m;  // the firmware's estimate
    double e_x_m, e_y_m;  // telemetry, eqs. 5-6
    Mode mode;
    uint16_t fault;
    uint32_t limit_flags;
    uint8_t bus_off_count;  // the firmware's reported bus-off events (FirmwareStatus)
    std::array<double, kJointCount> joint_rate_cmd{};  // rad/s, telemetry
    std::array<double, kJointCount> joint_rate{};      // rad/s, true
    std::array<double, kJointCount> joint_voltage{};   // V, the step's output
    // Per wheel FL FR RL RR, true: the contact's slip velocity (m/s; NaN off the ground) and
    // the contact point (world, m).
    std::array<double, kLegCount> slip_long_mps{}, slip_lat_mps{};
    std::array<double, kLegCount> contact_x_m{}, contact_y_m{}, contact_z_m{};
};

}  // namespace mht::sim
