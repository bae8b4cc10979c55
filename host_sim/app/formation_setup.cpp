#include "host_sim/app/formation_setup.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "host_sim/sim/formation_metrics.hpp"
#include "host_sim/sim/run_outputs.hpp"

namespace mht::sim {

namespace {

// Follower k's noise streams: the run's seed for the first (so a one-follower formation is the
// single run), a distinct one for each other robot.
uint64_t robot_seed(uint64_t seed, size_t k) { return seed + 0x9E3779B97F4A7C15ull * k; }

void refuse_unsupported(const RunOptions& o, const Scenario& scenario, const std::string& path) {
    const std::string name = "--formation " + path;
    if (o.plant != "kinematic")
        throw cli::BadInput(name + ": formations run on the kinematic plant only (--plant " + o.plant +
                            " is not built for several robots yet)");
    if (o.sensor != "model")
        throw cli::BadInput(name + ": formations use the camera model (--sensor model); the synthetic camera draws one leader only");
    if (o.range_m || o.bearing_deg)
        throw cli::BadInput(name + ": each follower's setpoint is in the file (range_m, bearing_deg); drop --range/--bearing");
    for (const TerrainVertex& v : scenario.terrain.vertices())
        if (v.z_m != 0.0)
            throw cli::BadInput(name + ": formations need flat ground; scenario '" + scenario.name + "' has terrain");
}

void write_csv(const std::filesystem::path& dir, const std::string& name, const std::vector<SampleRow>& rows) {
    const std::filesystem::path final_path = dir / name;
    const std::filesystem::path tmp = dir / (name + ".tmp." + std::to_string(::getpid()));
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    const std::string text = timeseries_csv(rows);
    const bool ok = f != nullptr && std::fwrite(text.data(), 1, text.size(), f) == text.size();
    const int error = errno;
    if (f != nullptr && std::fclose(f) != 0 && ok) throw cli::RunFailure("cannot write " + tmp.string() + ": " + std::strerror(errno));
    if (!ok) {
        std::filesystem::remove(tmp);
        throw cli::RunFailure("cannot write " + tmp.string() + ": " + std::strerror(error));
    }
    std::filesystem::rename(tmp, final_path);
}

}  // namespace

FormationSetup prepare_formation(const RunOptions& o, const std::string& path) {
    FormationSetup setup{path, build_run_config(o), {}, {}};
    refuse_unsupported(o, setup.base.scenario, path);
    setup.formation = load_formation_file(path, setup.base.scenario);

    for (size_t k = 0; k < setup.formation.followers.size(); ++k) {
        const FollowerSpec& f = setup.formation.followers[k];
        SimConfig c = setup.base;
        c.seed = robot_seed(o.seed, k);
        c.scenario.range_d_m = f.range_m;
        c.scenario.bearing_d_rad = f.bearing_rad;
        c.start = f.start;
        std::vector<FaultSpec> own;
        try {
            own = parse_fault_specs(f.faults);
            check_fault_times(own, c.scenario);
        } catch (const cli::BadInput& e) {
            throw cli::BadInput(path + ": follower '" + f.name + "': faults: " + e.what());
        }
        c.faults.insert(c.faults.end(), own.begin(), own.end());
        // A follower of a robot stops farther out (formation_geometry.hpp); --params and the
        // follower's own "params" come after, so either can say otherwise.
        if (f.leader_index >= 0) {
            const ParamWrites guard = resolve_param_writes({{"guard.stop_range", kRobotStopRangeM}}, "formation");
            c.param_writes.insert(c.param_writes.begin(), guard.begin(), guard.end());
        }
        if (!f.params.empty()) {
            const ParamWrites mine = resolve_param_writes(f.params, path + ": follower '" + f.name + "' params");
            c.param_writes.insert(c.param_writes.end(), mine.begin(), mine.end());
        }
        setup.configs.push_back(std::move(c));
    }
    return setup;
}

std::unique_ptr<RunOutputWriter> formation_output_writer(const RunOptions& o, const FormationSetup& setup) {
    if (o.out.empty()) return nullptr;
    const Scenario& scenario = setup.base.scenario;
    const double total_s = scenario.setup_duration_s + scenario.duration_s;
    return std::make_unique<RunOutputWriter>(o.out, static_cast<size_t>(total_s / 0.01) + 1);
}

int finish_formation(cli::FrontDoor& door, const RunOptions& o, const FormationSetup& setup,
                     const FormationWorld& world, RunOutputWriter* writer, double wall, bool interrupted) {
    const Formation& formation = setup.formation;
    const Scenario& scenario = setup.base.scenario;
    std::vector<FormationMember> members;
    for (size_t k = 0; k < formation.followers.size(); ++k) {
        const FollowerSpec& f = formation.followers[k];
        members.push_back({f.name, f.follows, f.leader_index, &world.session(static_cast<int>(k)).rows()});
    }
    std::vector<LeaderPose> leader;
    for (const SampleRow& r : world.session(0).rows()) leader.push_back(scenario.leader.at(r.t_s));
    const MetricsContext ctx{scenario.leader.last_stop_time_s()};
    const FormationMetrics fm = compute_formation_metrics(members, leader, ctx);

    RunMetrics first = fm.followers.front().run;
    first.sim_time_s = world.session_time_s();
    first.wall_time_s = wall;
    first.injected_faults = injected_faults(setup.configs.front());
    RunOptions first_options = o;
    first_options.range_m = formation.followers.front().range_m;
    first_options.bearing_deg = formation.followers.front().bearing_rad * 180.0 / M_PI;
    nlohmann::json metrics = metrics_json(first, run_info_json(first_options, setup.configs.front().scenario));
    metrics["formation"] = setup.path;
    add_formation_json(fm, metrics);
    metrics["interrupted"] = interrupted;
    if (writer) {
        for (const SampleRow& r : world.session(0).rows()) writer->append(r);
        for (size_t k = 0; k < formation.followers.size(); ++k)
            write_csv(o.out, "timeseries_" + formation.followers[k].name + ".csv", world.session(static_cast<int>(k)).rows());
        writer->finish(metrics);
    }

    if (door.verbosity() == cli::Verbosity::Quiet) return cli::kExitOk;
    for (const FollowerMetrics& f : fm.followers) {
        char settle[32] = "null";
        if (f.run.settle_time_s) std::snprintf(settle, sizeof settle, "%.2f", *f.run.settle_time_s);
        std::printf("%s (follows %s): max range err %.3f m, max bearing err %.1f deg, settle %s s, min clearance %.2f m",
                    f.name.c_str(), f.follows.c_str(), f.run.max_range_error_m, f.run.max_bearing_error_deg, settle,
                    f.min_clearance_m);
        if (f.string_gain_range) std::printf(", string gain %.2f", *f.string_gain_range);
        std::printf("\n");
    }
    std::printf("%s/%s/%s seed %llu, %zu followers: min clearance %.2f m, string gain (range) %s, %.0fx real time%s\n",
                scenario.name.c_str(), o.calibration.c_str(), o.controller.c_str(),
                static_cast<unsigned long long>(o.seed), fm.followers.size(), fm.min_clearance_m,
                fm.string_gain_range ? std::to_string(*fm.string_gain_range).c_str() : "null",
                wall > 0 ? first.sim_time_s / wall : 0.0, interrupted ? " (interrupted)" : "");
    return cli::kExitOk;
}

}  // namespace mht::sim
