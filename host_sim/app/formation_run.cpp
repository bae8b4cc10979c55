#include "host_sim/app/formation_run.hpp"

#include <chrono>

#include "host_sim/app/formation_setup.hpp"
#include "host_sim/cli/progress.hpp"
#include "host_sim/cli/stop_signals.hpp"
#include "host_sim/sim/formation_in_process.hpp"
#include "host_sim/sim/formation_world.hpp"

namespace mht::sim {

int run_formation(cli::FrontDoor& door, const RunOptions& o, const std::string& formation_path) {
    const FormationSetup setup = prepare_formation(o, formation_path);
    std::unique_ptr<RunOutputWriter> writer = formation_output_writer(o, setup);

    FormationWorld world(setup.formation, setup.configs);
    const Scenario& scenario = setup.base.scenario;
    cli::Progress progress(door.err(), "mht_sim", door.verbosity() != cli::Verbosity::Quiet && cli::stderr_is_terminal(),
                           scenario.setup_duration_s + scenario.duration_s);
    cli::install_stop_signals();
    const auto start = std::chrono::steady_clock::now();
    run_formation_in_process(world, [&] {
        progress.update(world.session_time_s());
        if (cli::stop_requested()) world.stop();
    });
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    progress.finish();
    return finish_formation(door, o, setup, world, writer.get(), wall, cli::stop_requested());
}

}  // namespace mht::sim
