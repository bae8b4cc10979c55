// The figures of a run (host_sim/README.md, "Metrics" and "Ground truth"), from the recorded rows. Every error is
// computed from the plant's true poses and ground truth (pitch, roll, height: the plant's
// ground_truth(), never the firmware's estimate); the *_estimate_error_* figures measure the
// firmware's estimate against that truth. Times are manoeuvre times (0 = the end of the set-up).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "host_sim/sim/sample_row.hpp"

namespace mht::sim {

struct TimedCode {
    double t_s;
    std::string value;  // fault code "0x0105" or mode name
};

// A change of the firmware's mode, with the fault code it reported in that tick (0 = none).
struct ModeChange {
    double t_s;
    Mode from, to;
    uint16_t fault;
};

// A fault injected with --fault (host_sim/faults/): the SPEC, its kind, when it starts.
struct InjectedFault {
    std::string spec, kind;
    double t_s;
};

struct RunMetrics {
    double max_range_error_m = 0, max_bearing_error_deg = 0;  // |.|, over the manoeuvre
    double max_range_error_time_s = 0, max_bearing_error_time_s = 0;
    double rms_range_error_m = 0, rms_bearing_error_deg = 0;
    std::optional<double> settle_time_s;  // after the leader's last stop; into 0.05 m, 2 deg for good
    std::optional<double> reach_time_s;   // first |range error| <= 0.05 m
    double final_range_error_m = 0, final_bearing_error_deg = 0;
    double min_range_m = 0;  // over the whole run, set-up included
    double max_pitch_error_deg = 0, max_roll_error_deg = 0;  // over the manoeuvre
    double height_error_ss_m = 0;  // mean |true height - setpoint| over the last 5 s
    double max_height_error_m = 0;  // max |true height - setpoint| over the manoeuvre
    // The firmware's estimate (telemetry) against the truth: mean |height_est - height| over
    // the last 5 s, max |pitch_est - pitch|, |roll_est - roll| over the manoeuvre.
    double height_estimate_error_ss_m = 0;
    double max_pitch_estimate_error_deg = 0, max_roll_estimate_error_deg = 0;
    // Largest |slip velocity| of any wheel in contact over the manoeuvre, m/s.
    double max_slip_long_mps = 0, max_slip_lat_mps = 0;
    double leader_stop_time_s = 0;
    double range_error_at_leader_stop_m = 0;
    // Turning: least-squares gain of the true yaw rate on the commanded omega_d while the
    // leader moves (1 = the robot turns as asked), and the two mean rates.
    std::optional<double> turn_rate_ratio;
    double mean_turn_rate_cmd_dps = 0, mean_turn_rate_dps = 0;
    std::vector<TimedCode> faults;  // fault codes the firmware reported, when they appeared
    std::vector<ModeChange> mode_changes;
    std::vector<InjectedFault> injected_faults;  // set by the program, not computed from rows
    double sim_time_s = 0, wall_time_s = 0;
};

struct MetricsContext {
    double leader_stop_time_s;
    double range_band_m = 0.05;
    double bearing_band_deg = 2.0;
};

RunMetrics compute_metrics(const std::vector<SampleRow>& rows, const MetricsContext& ctx);

// metrics.json's object; `run` adds the run's identity (scenario, calibration, seed ...).
nlohmann::json metrics_json(const RunMetrics& m, const nlohmann::json& run);

}  // namespace mht::sim
