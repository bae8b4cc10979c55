// A formation's figures (host_sim/README.md, "Formations"): each follower's metrics as a
// single run's (errors against its own setpoint from its own leader), its closest approach to
// any other robot's footprint or the leader's disc, and the string gain of the range error
// along each chain (behind / ahead, for every follower that follows a follower).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "host_sim/scenario/leader_path.hpp"
#include "host_sim/sim/metrics.hpp"
#include "host_sim/sim/sample_row.hpp"

namespace mht::sim {

struct FormationMember {
    std::string name, follows;
    int leader_index = -1;  // -1 = the scenario's leader
    const std::vector<SampleRow>* rows = nullptr;  // one per tick, the same times for every member
};

struct FollowerMetrics {
    std::string name, follows;
    RunMetrics run;
    double min_clearance_m = 0;  // over the whole run, to every other footprint and the leader
    std::optional<double> string_gain_range;  // its max range error / its leader's; followers of followers
};

struct FormationMetrics {
    std::vector<FollowerMetrics> followers;
    double min_clearance_m = 0;
    std::optional<double> string_gain_range;  // the largest of the followers'
};

// leader[i]: the scenario's leader at rows[i]'s time (every member's rows have one per tick).
FormationMetrics compute_formation_metrics(const std::vector<FormationMember>& members,
                                           const std::vector<LeaderPose>& leader, const MetricsContext& ctx);

// metrics.json's "followers", "min_clearance_m", "string_gain_range".
void add_formation_json(const FormationMetrics& m, nlohmann::json& out);

}  // namespace mht::sim
