#include "host_sim/sim/formation_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "host_sim/sim/formation_geometry.hpp"

namespace mht::sim {

namespace {
constexpr double kDegToRadians = M_PI / 180.0;
Pose2 pose_of(const SampleRow& r) { return {r.x_m, r.y_m, r.heading_deg * kDegToRadians}; }
}  // namespace

FormationMetrics compute_formation_metrics(const std::vector<FormationMember>& members,
                                           const std::vector<LeaderPose>& leader, const MetricsContext& ctx) {
    FormationMetrics out;
    for (const FormationMember& m : members)
        if (m.rows == nullptr || m.rows->size() != leader.size())
            throw std::invalid_argument("formation metrics: every member needs one row per leader sample");
    for (size_t k = 0; k < members.size(); ++k) {
        FollowerMetrics f;
        f.name = members[k].name;
        f.follows = members[k].follows;
        f.run = compute_metrics(*members[k].rows, ctx);
        double clearance = INFINITY;
        for (size_t i = 0; i < leader.size(); ++i) {
            const Pose2 me = pose_of((*members[k].rows)[i]);
            clearance = std::min(clearance, leader_clearance_m(me, leader[i].x_m, leader[i].y_m));
            for (size_t j = 0; j < members.size(); ++j)
                if (j != k) clearance = std::min(clearance, footprint_clearance_m(me, pose_of((*members[j].rows)[i])));
        }
        f.min_clearance_m = std::isfinite(clearance) ? clearance : 0.0;
        out.followers.push_back(f);
    }
    out.min_clearance_m = INFINITY;
    for (size_t k = 0; k < members.size(); ++k) {
        FollowerMetrics& f = out.followers[k];
        out.min_clearance_m = std::min(out.min_clearance_m, f.min_clearance_m);
        const int j = members[k].leader_index;
        if (j < 0) continue;
        const double ahead = out.followers[static_cast<size_t>(j)].run.max_range_error_m;
        // A leader that never erred gives no ratio (0/0 or x/0): left out, not infinite.
        if (ahead > 1e-9) f.string_gain_range = f.run.max_range_error_m / ahead;
        if (f.string_gain_range)
            out.string_gain_range = std::max(out.string_gain_range.value_or(0.0), *f.string_gain_range);
    }
    if (!std::isfinite(out.min_clearance_m)) out.min_clearance_m = 0.0;
    return out;
}

void add_formation_json(const FormationMetrics& m, nlohmann::json& out) {
    using nlohmann::json;
    auto opt = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
    json list = json::array();
    for (const FollowerMetrics& f : m.followers)
        list.push_back({{"name", f.name},
                        {"follows", f.follows},
                        {"max_range_error_m", f.run.max_range_error_m},
                        {"max_bearing_error_deg", f.run.max_bearing_error_deg},
                        {"rms_range_error_m", f.run.rms_range_error_m},
                        {"settle_time_s", opt(f.run.settle_time_s)},
                        {"final_range_error_m", f.run.final_range_error_m},
                        {"min_range_m", f.run.min_range_m},
                        {"min_clearance_m", f.min_clearance_m},
                        {"string_gain_range", opt(f.string_gain_range)},
                        {"final_mode", f.run.mode_changes.empty() ? json(nullptr)
                                                                  : json(mode_name(f.run.mode_changes.back().to))}});
    out["followers"] = list;
    out["min_clearance_m"] = m.min_clearance_m;
    out["string_gain_range"] = opt(m.string_gain_range);
}

}  // namespace mht::sim
