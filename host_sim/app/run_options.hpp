// The options mht_sim and mht_plant share (DESIGN.md section 7): how they are declared on the
// command line, how they become a scenario and a SimConfig, and how they are recorded in
// metrics.json. One definition, so the in-process and the HIL programs cannot drift apart.
#pragma once

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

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
                   "quarter_circle|linear|corner|perpendicular|ramp or a scenario FILE.json")
        ->required();
    app.add_option("--leader-csv", o.leader_csv, "leader path, columns t,x,y (s, m, world frame)");
    app.add_option("--range", o.range_m, "formation setpoint r_d, m");
    app.add_option("--bearing", o.bearing_deg, "formation setpoint gamma_d, deg");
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
    app.add_option("--seed", o.seed, "sensor noise seed (runs are repeatable)");
    app.add_option("--duration", o.duration_s, "manoeuvre duration after the set-up, s");
    app.add_option("--fault", o.faults,
                   "inject a fault (repeatable): occlusion@T+D, frame-loss=P, outliers=P, latency=S, "
                   "stuck-joint=NAME@T, encoder-dropout=NAME@T, imu-dropout@T, heartbeat-loss@T, bus-off@T+D "
                   "(T manoeuvre time s, NAME FL_hip..RR_wheel)");
    app.add_option("--out", o.out, out_help);
}

inline bool looks_like_scenario_file(const std::string& s) {
    return s.find('/') != std::string::npos || (s.size() > 5 && s.compare(s.size() - 5, 5, ".json") == 0);
}

// The scenario with the command line's overrides and the run's configuration. On a bad option
// value returns nullopt with `error` set; a bad file throws InputError (file, line, field).
inline std::optional<SimConfig> build_run_config(const RunOptions& o, std::string& error) {
    auto fail = [&error](std::string message) {
        error = std::move(message);
        return std::optional<SimConfig>{};
    };
    std::vector<FaultSpec> faults;
    try {
        faults = parse_fault_specs(o.faults);
    } catch (const FaultSpecError& e) {
        return fail(e.what());
    }
    for (const FaultSpec& f : faults)
        if (f.kind == FaultKind::StuckJoint && o.plant != "kinematic")
            return fail("--fault '" + f.text + "': the " + o.plant + " plant cannot jam a joint; use --plant kinematic");
    if (!o.out.empty() && std::filesystem::exists(o.out) && !std::filesystem::is_directory(o.out))
        return fail("--out " + o.out + ": exists and is not a directory");
    const std::optional<PlantCalibration> calibration = calibration_by_name(o.calibration);
    if (!calibration) return fail("--calibration " + o.calibration + ": expected physical, lms or a FILE.json");

    Scenario scenario = looks_like_scenario_file(o.scenario) ? load_scenario_file(o.scenario)
                                                             : load_builtin_scenario(o.scenario);
    if (!o.leader_csv.empty()) scenario.leader = load_leader_csv(o.leader_csv);
    if (o.range_m) {
        if (!(std::isfinite(*o.range_m) && *o.range_m > 0.0)) return fail("--range: must be a number > 0");
        scenario.range_d_m = *o.range_m;
    }
    if (o.bearing_deg) {
        if (!std::isfinite(*o.bearing_deg)) return fail("--bearing: must be a finite number");
        scenario.bearing_d_rad = *o.bearing_deg * M_PI / 180.0;
    }
    if (o.duration_s) {
        if (!(std::isfinite(*o.duration_s) && *o.duration_s > 0.0)) return fail("--duration: must be > 0");
        scenario.duration_s = *o.duration_s;
    }
    SimConfig config{scenario, *calibration, o.seed};
    config.controller = o.controller == "enhanced" ? ControllerKind::Enhanced : ControllerKind::Paper;
    if (o.sensor == "vision") {
        const std::optional<vision::ImageSize> size = vision::parse_image_size(o.vision_size);
        if (!size) return fail("--vision-size " + o.vision_size + ": expected WxH, 16..4096 px each (e.g. 640x480)");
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

// What metrics.json records about the run beside the metrics.
inline nlohmann::json run_info_json(const RunOptions& o, const Scenario& scenario) {
    return {{"scenario", scenario.name},          {"scenario_source", scenario.source},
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
