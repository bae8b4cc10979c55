// mht_sim --formation FORMATION.json (host_sim/README.md, "Formations"): the scenario's leader
// and the file's followers in one world (host_sim/sim/formation_world.hpp), each robot its own
// firmware. Writes DIR/metrics.json (the first follower's keys as a single run's, plus
// "followers", "min_clearance_m", "string_gain_range"), DIR/timeseries.csv (the first
// follower's) and DIR/timeseries_<name>.csv per follower.
#pragma once

#include <string>

#include "host_sim/app/run_options.hpp"
#include "host_sim/cli/front_door.hpp"

namespace mht::sim {

int run_formation(cli::FrontDoor& door, const RunOptions& o, const std::string& formation_path);

}  // namespace mht::sim
