// FORMATION.json (mht_sim --formation; host_sim/README.md, "Formations"): the followers, each
// with the robot it follows ("leader" = the scenario's leader, or another follower), its
// setpoint (range, bearing) and optionally its start pose and its own injected faults:
//
//   {"followers": [
//     {"name": "f1", "follows": "leader", "range_m": 1.5, "bearing_deg": 0.0},
//     {"name": "f2", "follows": "f1", "range_m": 1.5, "bearing_deg": 0.0,
//      "start": {"x_m": -1.5, "y_m": 0.0, "heading_deg": 0.0}, "faults": ["occlusion@5+1"],
//      "params": {"lf.kp_x": 0.8}}
//   ]}
//
// Without "start" a follower starts at its setpoint behind its leader's start, facing the way
// its leader faces; the scenario's leader counts as facing +x, the way a single run's robot
// starts (at the origin, its leader ahead), so a one-follower formation is the single run. Refused (InputError: file, line, field): an unknown field or name, a name
// used twice or "leader", more than kMaxFollowers, a range or bearing outside the --range /
// --bearing limits, a cycle of "follows", and starts whose footprints overlap (or touch the
// leader's disc).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "host_sim/scenario/scenario.hpp"
#include "host_sim/sim/formation_geometry.hpp"

namespace mht::sim {

inline constexpr int kMaxFollowers = 8;

struct FollowerSpec {
    std::string name, follows;
    int leader_index = -1;  // index into Formation::followers; -1 = the scenario's leader
    double range_m = 1.0, bearing_rad = 0.0;
    Pose2 start;
    std::vector<std::string> faults;  // --fault SPECs for this robot alone
    std::map<std::string, double> params;  // firmware parameters for this robot alone (--params' format)
};

struct Formation {
    std::string source;
    std::vector<FollowerSpec> followers;  // file order; followers[0] is "the first follower"
    std::vector<int> order;               // every follower after the one it follows
};

// `scenario` gives the leader's start (for starts left out). Throws InputError.
Formation parse_formation(const std::string& text, const std::string& source, const Scenario& scenario);
Formation load_formation_file(const std::string& path, const Scenario& scenario);

// The scenario leader's start, facing +x (see above).
Pose2 leader_start_pose(const Scenario& scenario);

}  // namespace mht::sim
