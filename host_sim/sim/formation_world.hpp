// A formation's world: the scenario's leader and N MHT robots, each its own firmware (an App of
// its own: parameters, modes, faults), its own in-process CAN bus, plant and leader sensor,
// which sees only its designated leader, and only while no other robot (or the leader's disc)
// stands in the line of sight.
//
// One control tick of the world: every robot's App ticks once, in Formation::order (each after
// the one it follows). A robot's camera captures inside the tick see its leader where the
// leader is at that instant: the leader has already advanced through the tick, and its pose
// is interpolated between the tick's start and end (10 ms apart, < 1 mm at the robot's speed).
// So the world is one deterministic computation, whatever runs it (mht_sim, mht_plant).
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "firmware/app/app.hpp"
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

    // Boots every robot's firmware and runs the world to the end (or stop()); after_tick is
    // called once per world tick.
    void run(const std::function<void()>& after_tick = {});
    void stop();

    int size() const { return static_cast<int>(robots_.size()); }
    const SimSession& session(int k) const { return *robots_[static_cast<size_t>(k)].session; }
    double session_time_s() const { return robots_.front().session->session_time_s(); }

    // Robot k's pose at manoeuvre time t in the tick in progress (for the leader links).
    Pose2 pose_at(int k, double manoeuvre_t) const;

private:
    class Link;
    // An App in zeroed storage, as a board's static one is (zero-initialised, then
    // constructed): the firmware may rely on it, and a formation must run what a board runs.
    struct AppDeleter {
        void operator()(App* app) const;
    };
    struct Robot {
        std::unique_ptr<Link> link;
        std::unique_ptr<SimSession> session;
        std::unique_ptr<App, AppDeleter> app;
    };
    const Formation& formation_;
    std::vector<Robot> robots_;
    std::vector<Pose2> tick_start_;  // every robot's pose when the tick in progress began
    std::vector<bool> advanced_;     // which robots have advanced through it
    double tick_start_s_ = 0;        // session time
};

}  // namespace mht::sim
