// mht_sim: the firmware's control step, closed around the virtual plant (host_sim/README.md,
// "Command line": options, outputs, exit status).
//
//   mht_sim [--scenario quarter_circle|linear|corner|perpendicular|ramp|FILE.json]
//           [--leader-csv FILE] [--range M] [--bearing DEG]
//           [--plant kinematic|mujoco] [--calibration physical|lms]
//           [--controller paper|enhanced] [--seed N] [--duration S] [--fault SPEC]...
//           [--out DIR] [--quiet|--verbose] [--version]
// Exit status: 0 success (also after SIGINT/SIGTERM: the files say "interrupted": true),
// 2 bad input (the message names file, line and field), 1 a failed write or internal error.
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "firmware/app/app_loop.hpp"
#include "host_sim/app/run_options.hpp"
#include "host_sim/cli/front_door.hpp"
#include "host_sim/cli/progress.hpp"
#include "host_sim/cli/stop_signals.hpp"
#include "host_sim/mujoco/plant_selection.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "host_sim/sim/metrics.hpp"
#include "host_sim/sim/run_output_writer.hpp"
#include "host_sim/sim/sim_session.hpp"

namespace {

using namespace mht::sim;
namespace cli = mht::cli;

std::string two_decimals(const std::optional<double>& v) {
    if (!v) return "null";
    char b[32];
    std::snprintf(b, sizeof b, "%.2f", *v);
    return b;
}

int run(cli::FrontDoor& door, const RunOptions& o) {
    std::string note;
    SimConfig config = build_run_config(o, &note);
    if (const std::string e = select_plant(o.plant, config); !e.empty()) return door.refuse(e);
    const Scenario& scenario = config.scenario;
    if (!note.empty() && door.verbosity() != cli::Verbosity::Quiet) door.err() << "mht_sim: " << note << "\n";
    if (door.verbosity() == cli::Verbosity::Verbose)
        door.err() << "mht_sim: run " << run_info_json(o, scenario).dump() << "\n";
    const double total_s = scenario.setup_duration_s + scenario.duration_s;
    std::unique_ptr<RunOutputWriter> writer;
    if (!o.out.empty()) writer = std::make_unique<RunOutputWriter>(o.out, static_cast<size_t>(total_s / 0.01) + 1);

    SimSession session(config);
    cli::Progress progress(door.err(), "mht_sim", door.verbosity() != cli::Verbosity::Quiet && cli::stderr_is_terminal(),
                           total_s);
    session.set_row_hook([&](const SampleRow& row) {
        if (writer) writer->append(row);
        progress.update(session.session_time_s());
        if (cli::stop_requested()) session.stop();
    });
    cli::install_stop_signals();
    install_session(&session);
    const auto start = std::chrono::steady_clock::now();
    mht::run_app();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    install_session(nullptr);
    progress.finish();
    const bool interrupted = cli::stop_requested();

    RunMetrics m = compute_metrics(session.rows(), {scenario.leader.last_stop_time_s()});
    m.sim_time_s = session.session_time_s();
    m.wall_time_s = wall;
    m.injected_faults = injected_faults(config);
    nlohmann::json metrics = metrics_json(m, run_info_json(o, scenario));
    metrics["interrupted"] = interrupted;
    if (writer) writer->finish(metrics);

    if (door.verbosity() == cli::Verbosity::Quiet) return cli::kExitOk;
    std::printf("%s/%s/%s seed %llu: max range err %.3f m, max bearing err %.1f deg, settle %s s, "
                "final %.3f m %.2f deg, min range %.2f m, %.0fx real time%s\n",
                scenario.name.c_str(), o.calibration.c_str(), o.controller.c_str(),
                static_cast<unsigned long long>(o.seed), m.max_range_error_m, m.max_bearing_error_deg,
                two_decimals(m.settle_time_s).c_str(), m.final_range_error_m, m.final_bearing_error_deg,
                m.min_range_m, wall > 0 ? m.sim_time_s / wall : 0.0,
                interrupted ? " (interrupted: the files hold the run up to here)" : "");
    return cli::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
    cli::FrontDoor door("mht_sim", "mht_sim: the MHT firmware's control step against the virtual plant");
    RunOptions o;
    add_run_options(door.app(), o, "write DIR/timeseries.csv and DIR/metrics.json");
    door.add_verbosity_flags();
    return door.run(argc, argv, [&] {
#ifdef MHT_WITH_MUJOCO
        try {
            return run(door, o);
        } catch (const mht::mujoco::MujocoError& e) {
            throw cli::BadInput(std::string("--plant mujoco: ") + e.what());
        }
#else
        return run(door, o);
#endif
    });
}
