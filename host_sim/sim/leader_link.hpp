// What a formation's robot needs from the world beyond its own plant (formation_world.hpp):
// where its designated leader is and whether the line of sight to it is clear. A SimSession
// without a link follows the scenario's leader and always sees it (a single-follower run).
#pragma once

#include "host_sim/scenario/leader_path.hpp"

namespace mht::sim {

class LeaderLink {
public:
    virtual ~LeaderLink() = default;
    // This robot's leader at manoeuvre time t (t within the tick in progress).
    virtual LeaderPose leader_at(double manoeuvre_t) const = 0;
    // Whether the line from this robot at (x, y) to its leader at (lx, ly) passes clear of every
    // other robot's footprint (and of the leader's disc, when the leader is not the one seen).
    virtual bool line_of_sight(double manoeuvre_t, double x_m, double y_m, double lx_m, double ly_m) const = 0;
};

}  // namespace mht::sim
