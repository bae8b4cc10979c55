#include "host_sim/sim/formation_world.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "host_sim/sim/formation_geometry.hpp"

namespace mht::sim {

class FormationWorld::Link final : public LeaderLink {
public:
    Link(const FormationWorld& world, int self, int leader, LeaderPath path)
        : world_(world), self_(self), leader_(leader), path_(std::move(path)) {}

    LeaderPose leader_at(double t) const override {
        if (leader_ < 0) return path_.at(t);
        const Pose2 p = world_.pose_at(leader_, t);
        return {p.x_m, p.y_m};
    }
    bool line_of_sight(double t, double x, double y, double lx, double ly) const override {
        for (int m = 0; m < world_.size(); ++m)
            if (m != self_ && m != leader_ && segment_hits_footprint(world_.pose_at(m, t), x, y, lx, ly)) return false;
        if (leader_ >= 0) {
            const LeaderPose l = path_.at(t);
            if (segment_hits_leader(l.x_m, l.y_m, x, y, lx, ly)) return false;
        }
        return true;
    }

private:
    const FormationWorld& world_;
    int self_, leader_;
    LeaderPath path_;  // its own copy: the path's cursor serves one reader's forward queries
};

FormationWorld::FormationWorld(const Formation& formation, std::vector<SimConfig> configs) : formation_(formation) {
    robots_.resize(configs.size());
    for (size_t k = 0; k < configs.size(); ++k) {
        Robot& r = robots_[k];
        r.link = std::make_unique<Link>(*this, static_cast<int>(k), formation.followers[k].leader_index,
                                        configs[k].scenario.leader);
        configs[k].leader_link = r.link.get();
        r.session = std::make_unique<SimSession>(std::move(configs[k]));
    }
    tick_start_.resize(robots_.size());
    advanced_.assign(robots_.size(), false);
    for (size_t k = 0; k < robots_.size(); ++k) tick_start_[k] = robots_[k].session->world_pose();
}

FormationWorld::~FormationWorld() = default;

bool FormationWorld::running() const {
    return std::all_of(robots_.begin(), robots_.end(), [](const Robot& r) { return r.session->running(); });
}

void FormationWorld::begin_tick() {
    tick_start_s_ = session_time_s();
    for (size_t k = 0; k < robots_.size(); ++k) {
        tick_start_[k] = robots_[k].session->world_pose();
        advanced_[k] = false;
    }
}

Pose2 FormationWorld::pose_at(int k, double manoeuvre_t) const {
    const size_t i = static_cast<size_t>(k);
    const SimSession& s = *robots_[i].session;
    if (!advanced_[i]) return tick_start_[i];
    const double t = manoeuvre_t + s.config().scenario.setup_duration_s;
    const double a = std::clamp((t - tick_start_s_) / kControlPeriodS, 0.0, 1.0);
    const Pose2 b = s.world_pose(), p = tick_start_[i];
    return {p.x_m + a * (b.x_m - p.x_m), p.y_m + a * (b.y_m - p.y_m),
            p.heading_rad + a * std::remainder(b.heading_rad - p.heading_rad, 2.0 * M_PI)};
}

void FormationWorld::stop() {
    for (Robot& r : robots_) r.session->stop();
}

}  // namespace mht::sim
