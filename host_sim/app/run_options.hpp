// The options mht_sim and mht_plant share (host_sim/README.md, "Command line"): how they are
// declared on the command line, how they become a scenario and a SimConfig, and how they are
// recorded in metrics.json. One definition, so the in-process and the HIL programs cannot
// drift apart. What each option accepts: option_limits.hpp.
#pragma once

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "host_sim/app/option_limits.hpp"
#include "host_sim/cli/errors.hpp"
#include "host_sim/faults/fault_spec_parser.hpp"
#include "host_sim/plant/calibration.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "host_sim/sim/metrics.hpp"
#include "host_sim/sim/sim_session.hpp"
#include "host_sim/vision/vision_leader_sensor.hpp"

namespace mht::sim {

struct RunOptions {
    std::string scenario;
    std::string leader_csv;
    std::optional<double> range_m;
    std::optional<double> bearing_deg;
    std::string plant = "kinematic";
    std::string calibration = "physical";
    std::string controller = "paper";
    std::string sensor = "model";
    std::string vision_size = "640x480";
    uint64_t seed = 1;
    std::optional<double> duration_s;
    std::vector<std::string> faults;
    std::string params;
    std::string out;
};

inline void add_run_options(CLI::App& app, RunOptions& o, const std::string& out_help) {
    app.add_option("--scenario", o.scenario,
                   "quarter_circle|linear|corner|perpendicular|ramp or a scenario FILE.json "
                   "(default with --leader-csv: flat ground, the linear scenario's set-up)");
    app.add_option("--leader-csv", o.leader_csv,
                   "leader path, columns t,x,y (s, m, world frame); sets the run's length unless --duration");
    app.add_option("--range", o.range_m, "formation setpoint r_d, m (default: the scenario's)")
        ->check(finite_in(kMinRangeM, kMaxRangeM, "m"));
    app.add_option("--bearing", o.bearing_deg,
                   "formation setpoint gamma_d, deg, + = leader to the left (default: the scenario's)")
        ->check(finite_in(-kMaxBearingDeg, kMaxBearingDeg, "deg"));
    app.add_option("--plant", o.plant, "kinematic|mujoco")->check(CLI::IsMember({"kinematic", "mujoco"}));
    app.add_option("--calibration", o.calibration,
                   "plant calibration: physical | lms (built in) | FILE.json (host_sim/plant/calibrations/ shows the format)");
    app.add_option("--params", o.params,
                   "firmware parameter FILE.json, {\"name\": value, ...} (names as mht_ctl param list), written before the run");
    app.add_option("--controller", o.controller, "paper|enhanced")->check(CLI::IsMember({"paper", "enhanced"}));
    app.add_option("--sensor", o.sensor,
                   "leader sensor: model (range/bearing noise model) | vision (synthetic camera, tracker, pan-tilt)")
        ->check(CLI::IsMember({"model", "vision"}));
    app.add_option("--vision-size", o.vision_size, "--sensor vision: camera image WxH, px (62 deg field of view)");
    app.add_option("--seed", o.seed, "sensor noise seed (runs are repeatable)")->check(unsigned_integer());
    app.add_option("--duration", o.duration_s,
                   "manoeuvre duration after the set-up, s (default: the leader CSV's last time, else the scenario's)")
        ->check(finite_above(0.0, kMaxDurationS, "s"));
    app.add_option("--fault", o.faults,
                   "inject a fault (repeatable): occlusion@T+D, frame-loss=P, outliers=P, latency=S, "
                   "stuck-joint=NAME@T, encoder-dropout=NAME@T, imu-dropout@T, heartbeat-loss@T, bus-off@T+D "
                   "(T manoeuvre time s within the run, D s, P in [0, 1], NAME FL_hip..RR_wheel)");
    app.add_option("--out", o.out, out_help + " (checked before the run; default: no files)");
}

inline bool looks_like_scenario_file(const std::string& s) {
    return s.find('/') != std::string::npos || (s.size() > 5 && s.compare(s.size() - 5, 5, ".json") == 0);
}

// A fault that starts outside the run would silently do nothing: refused.
inline void check_fault_times(const std::vector<FaultSpec>& faults, const Scenario& scenario) {
    for (const FaultSpec& f : faults) {
        if (!std::isfinite(f.t_s)) continue;  // a rate: the whole run
        if (f.t_s < -scenario.setup_duration_s || f.t_s >= scenario.duration_s) {
            char b[200];
            std::snprintf(b, sizeof b, "starts at %g s, outside the run (manoeuvre time %g .. %g s)", f.t_s,
                          -scenario.setup_duration_s, scenario.duration_s);
            throw cli::BadInput("--fault '" + f.text + "': " + b);
        }
    }
}

// The scenario with the command line's overrides and the run's configuration. Throws
// cli::BadInput (a bad option) or InputError (a bad file: file, line, field). `note` gets a
// line for the user when the run's length came from the leader CSV.
inline SimConfig build_run_config(const RunOptions& o, std::string* note = nullptr) {
    std::vector<FaultSpec> faults = parse_fault_specs(o.faults);
    for (const FaultSpec& f : faults)
        if (f.kind == FaultKind::StuckJoint && o.plant != "kinematic")
            throw cli::BadInput("--fault '" + f.text + "': the " + o.plant +
                                " plant cannot jam a joint; use --plant kinematic");
    const std::optional<PlantCalibration> calibration = calibration_by_name(o.calibration);
    if (!calibration) throw cli::BadInput("--calibration " + o.calibration + ": expected physical, lms or a FILE.json");
    if (o.scenario.empty() && o.leader_csv.empty())
        throw cli::BadInput("give --scenario NAME|FILE.json, or --leader-csv FILE (flat ground)");

    const std::string scenario_name = o.scenario.empty() ? "linear" : o.scenario;
    Scenario scenario = looks_like_scenario_file(scenario_name) ? load_scenario_file(scenario_name)
                                                                : load_builtin_scenario(scenario_name);
    if (o.scenario.empty()) scenario.name = "leader_csv";
    if (!o.leader_csv.empty()) {
        scenario.leader = load_leader_csv(o.leader_csv);
        const double end = scenario.leader.knots().back().t_s;
        if (!o.duration_s && end > 0.0) {
            if (end > kMaxDurationS)
                throw cli::BadInput("--leader-csv " + o.leader_csv + ": the path lasts " + number_text(end) +
                                    " s, more than the " + number_text(kMaxDurationS) +
                                    " s a run may last; give --duration");
            scenario.duration_s = end;
            if (note) *note = "--leader-csv " + o.leader_csv + ": the run lasts the path's " + number_text(end) +
                              " s (--duration to change)";
        }
    }
    if (o.range_m) scenario.range_d_m = *o.range_m;
    if (o.bearing_deg) scenario.bearing_d_rad = *o.bearing_deg * M_PI / 180.0;
    if (o.duration_s) scenario.duration_s = *o.duration_s;
    if (scenario.duration_s > kMaxDurationS)
        throw cli::BadInput(scenario.source + ": duration " + number_text(scenario.duration_s) +
                            " s is more than the " + number_text(kMaxDurationS) +
                            " s a run may last");
    check_fault_times(faults, scenario);
    SimConfig config{scenario, *calibration, o.seed};
    config.controller = o.controller == "enhanced" ? ControllerKind::Enhanced : ControllerKind::Paper;
    if (o.sensor == "vision") {
        const std::optional<vision::ImageSize> size = vision::parse_image_size(o.vision_size);
        if (!size) throw cli::BadInput("--vision-size " + o.vision_size + ": expected WxH, 16..4096 px each (e.g. 640x480)");
        config.make_leader_sensor = vision::vision_leader_sensor_factory(*size);
    }
    config.faults = std::move(faults);
    config.param_writes = resolve_param_writes(calibration->controller_conditions, calibration->source_file);
    if (!o.params.empty()) {
        const ParamWrites extra = resolve_param_writes(load_param_file(o.params), o.params);
        config.param_writes.insert(config.param_writes.end(), extra.begin(), extra.end());
    }
    return config;
}

// metrics.json's record of the injected faults; a fault that acts for the whole run (a rate)
// is dated at the run's start (manoeuvre time -setup).
inline std::vector<InjectedFault> injected_faults(const SimConfig& config) {
    std::vector<InjectedFault> out;
    for (const FaultSpec& f : config.faults)
        out.push_back({f.text, fault_kind_name(f.kind), std::max(f.t_s, -config.scenario.setup_duration_s)});
    return out;
}

// The ground's height along X where the run goes (every 5 cm from 1 m behind the start to 2 m
// beyond the leader's farthest point), for tools/plot's side view; null on flat ground.
inline nlohmann::json terrain_json(const Scenario& scenario) {
    double far = 0;
    for (const LeaderKnot& k : scenario.leader.knots()) far = std::max(far, k.x_m);
    std::vector<double> xs, zs;
    bool flat = true;
    for (double x = -1.0; x <= far + 2.0 && xs.size() < 2000; x += 0.05) {
        xs.push_back(x);
        zs.push_back(scenario.terrain.height_at(x));
        flat = flat && zs.back() == 0.0;
    }
    if (flat) return nullptr;
    return {{"x_m", xs}, {"z_m", zs}};
}

// What metrics.json records about the run beside the metrics.
inline nlohmann::json run_info_json(const RunOptions& o, const Scenario& scenario) {
    return {{"terrain", terrain_json(scenario)},
            {"scenario", scenario.name},          {"scenario_source", scenario.source},
            {"plant", o.plant},                    {"calibration", o.calibration},
            {"controller", o.controller},          {"seed", o.seed},
            {"sensor", o.sensor},
            {"vision_size", o.sensor == "vision" ? nlohmann::json(o.vision_size) : nlohmann::json()},
            {"setup_duration_s", scenario.setup_duration_s},
            {"duration_s", scenario.duration_s},   {"range_d_m", scenario.range_d_m},
            {"bearing_d_deg", scenario.bearing_d_rad * 180.0 / M_PI},
            {"turn_override", scenario.turn_override},
            {"leader", o.leader_csv.empty() ? "scenario" : o.leader_csv},
            {"params", o.params.empty() ? nlohmann::json() : nlohmann::json(o.params)}};
}

}  // namespace mht::sim
