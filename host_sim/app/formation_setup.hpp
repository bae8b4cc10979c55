// What mht_sim --formation and mht_plant --formation share (host_sim/README.md, "Formations"):
// the robots' runs built from the options and FORMATION.json, and the run's results from the
// world's recorded rows: DIR/metrics.json (the first follower's keys as a single run's, plus
// "formation", "followers", "min_clearance_m", "string_gain_range"), DIR/timeseries.csv (the
// first follower's), DIR/timeseries_<name>.csv per follower, and the summary lines. One
// definition, so the in-process and the HIL runs of a formation cannot drift apart.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "host_sim/app/run_options.hpp"
#include "host_sim/cli/front_door.hpp"
#include "host_sim/sim/formation_spec.hpp"
#include "host_sim/sim/formation_world.hpp"
#include "host_sim/sim/run_output_writer.hpp"

namespace mht::sim {

struct FormationSetup {
    std::string path;              // as given on the command line (metrics.json "formation")
    SimConfig base;                // the options' run (the first follower's but for its setpoint)
    Formation formation;
    std::vector<SimConfig> configs;  // per follower, file order
};

// Throws cli::BadInput: an option formations do not take (--plant mujoco, --sensor vision,
// --range, --bearing, terrain), a bad file (file:line:field), a follower's bad fault or params.
FormationSetup prepare_formation(const RunOptions& o, const std::string& path);

// The writer for --out (null without): checks DIR before the run (RunOutputWriter).
std::unique_ptr<RunOutputWriter> formation_output_writer(const RunOptions& o, const FormationSetup& setup);

// After the run: metrics and files (writer may be null), then one summary line per follower
// and one for the run on stdout unless --quiet. Returns the exit status.
int finish_formation(cli::FrontDoor& door, const RunOptions& o, const FormationSetup& setup,
                     const FormationWorld& world, RunOutputWriter* writer, double wall_time_s, bool interrupted);

}  // namespace mht::sim
