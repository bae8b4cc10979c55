// A manoeuvre: the posture set-up, the formation setpoint, the terrain and the leader's path.
// Loaded from JSON (host_sim/scenarios/*.json are built in; see host_sim/README.md for the
// format). Times count from the start of the manoeuvre, after the set-up.
#pragma once

#include <string>
#include <vector>

#include "firmware/robot/robot_model.hpp"
#include "host_sim/plant/terrain.hpp"
#include "host_sim/scenario/leader_path.hpp"

namespace mht::sim {

struct Scenario {
    std::string name;
    std::string description;
    std::string source;  // where it was loaded from, for messages
    PostureSpec posture = kSteeringPosture;  // held from the set-up on
    double setup_duration_s = 5.0;           // mode POSTURE, then FOLLOW
    double range_d_m = 1.0;
    double bearing_d_rad = 0.0;
    bool turn_override = false;
    double duration_s = 40.0;  // of the manoeuvre, after the set-up
    TerrainProfile terrain;
    LeaderPath leader;
};

// Parses scenario JSON. `source` names the file in error messages; a height map's `file` is
// read relative to base_dir (the form without it: source's folder). Throws InputError.
Scenario parse_scenario(const std::string& text, const std::string& source);
Scenario parse_scenario(const std::string& text, const std::string& source, const std::string& base_dir);
// Reads and parses a file. Throws InputError (also when the file cannot be read).
Scenario load_scenario_file(const std::string& path);

// The scenarios shipped in host_sim/scenarios/, compiled in.
std::vector<std::string> builtin_scenario_names();
// Throws InputError if there is no such built-in scenario.
Scenario load_builtin_scenario(const std::string& name);

// A leader CSV with columns t,x,y (s, m; any order, extra columns ignored). Throws InputError
// naming the line and column for a missing column, a field that is not a finite number, or a
// time that does not increase.
LeaderPath load_leader_csv(const std::string& path);
LeaderPath parse_leader_csv(const std::string& text, const std::string& source);

}  // namespace mht::sim
