// A formation's world: the scenario's leader and N MHT robots, each with its own session
// (plant, sensors, operator, faults) and its own leader sensor, which sees only its designated
// leader, and only while no other robot (or the leader's disc) stands in the line of sight.
// The world holds no firmware: in mht_sim each robot's App ticks in process
// (formation_in_process.hpp); in mht_plant each robot's firmware is its own mht_fw_host on its
// own CAN bus (host_sim/can/README.md, "Formations over vcan").
//
// One control tick of the world: begin_tick(), then every robot advances its session one
// period, in Formation::order (each after the one it follows), and is marked advanced(). A
// robot's camera captures inside the tick see its leader where the leader is at that instant:
// the leader has already advanced through the tick, and its pose is interpolated between the
// tick's start and end (10 ms apart, < 1 mm at the robot's speed); a robot that has not
// advanced yet stands where the tick began. What a robot does with its firmware's outputs
// after its advance (take_outputs) moves no robot within the tick, so the world is one
// deterministic computation, whoever exchanges the frames (mht_sim, mht_plant).
#pragma once

#include <memory>
#include <vector>

#include "host_sim/sim/formation_spec.hpp"
#include "host_sim/sim/sim_session.hpp"

namespace mht::sim {

class FormationWorld {
public:
    // configs[k]: follower k's run (file order), its start and setpoints already set; the
    // world sets each one's leader link.
    FormationWorld(const Formation& formation, std::vector<SimConfig> configs);
    ~FormationWorld();
    FormationWorld(const FormationWorld&) = delete;
    FormationWorld& operator=(const FormationWorld&) = delete;

    const Formation& formation() const { return formation_; }
    int size() const { return static_cast<int>(robots_.size()); }
    SimSession& session(int k) { return *robots_[static_cast<size_t>(k)].session; }
    const SimSession& session(int k) const { return *robots_[static_cast<size_t>(k)].session; }
    double session_time_s() const { return robots_.front().session->session_time_s(); }
    bool running() const;
    void stop();  // every robot's run ends after the tick in progress

    // The tick's bookkeeping (see above): begin_tick() before any robot advances, advanced(k)
    // once robot k's session has advanced through it.
    void begin_tick();
    void advanced(int k) { advanced_[static_cast<size_t>(k)] = true; }

    // Robot k's pose at manoeuvre time t in the tick in progress (for the leader links).
    Pose2 pose_at(int k, double manoeuvre_t) const;

private:
    class Link;
    struct Robot {
        std::unique_ptr<Link> link;
        std::unique_ptr<SimSession> session;
    };
    const Formation& formation_;
    std::vector<Robot> robots_;
    std::vector<Pose2> tick_start_;  // every robot's pose when the tick in progress began
    std::vector<bool> advanced_;     // which robots have advanced through it
    double tick_start_s_ = 0;        // session time
};

}  // namespace mht::sim
