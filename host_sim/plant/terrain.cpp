#include "host_sim/plant/terrain.hpp"

#include "host_sim/plant/height_map.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace mht::sim {

TerrainProfile::TerrainProfile(std::vector<TerrainVertex> vertices)
    : vertices_(std::move(vertices)) {}

TerrainProfile TerrainProfile::ramp(double foot_x_m, double slope_deg, double length_m) {
    const double slope = slope_deg * M_PI / 180.0;
    const double top_x = foot_x_m + length_m * std::cos(slope);
    const double top_z = length_m * std::sin(slope);
    return TerrainProfile({{foot_x_m, 0.0}, {top_x, top_z}});
}

TerrainProfile TerrainProfile::from_map(std::shared_ptr<const HeightMap> map) {
    TerrainProfile t;
    t.map_ = std::move(map);
    return t;
}

double TerrainProfile::height_at(double x, double y) const {
    return map_ ? map_->height_at(x, y) : height_at(x);
}

WheelSupport TerrainProfile::support(double x, double y, double heading, double r) const {
    return map_ ? map_->support(x, y, heading, r) : support(x, r);
}

double TerrainProfile::height_at(double x) const {
    if (map_) return map_->height_at(x, 0.0);
    if (vertices_.empty()) return 0.0;
    if (x <= vertices_.front().x_m) return vertices_.front().z_m;
    if (x >= vertices_.back().x_m) return vertices_.back().z_m;
    const auto upper = std::upper_bound(vertices_.begin(), vertices_.end(), x,
                                        [](double v, const TerrainVertex& p) { return v < p.x_m; });
    const TerrainVertex& b = *upper;
    const TerrainVertex& a = *(upper - 1);
    return a.z_m + (b.z_m - a.z_m) * (x - a.x_m) / (b.x_m - a.x_m);
}

namespace {

// A wheel resting on the line through (x0, z0) with slope angle `slope`, restricted to
// contact points in [lo, hi]. Returns false if the tangent point falls outside.
bool rest_on_line(double xc, double r, double x0, double z0, double slope, double lo, double hi,
                  WheelSupport& out) {
    const double contact_x = xc + r * std::sin(slope);
    if (contact_x < lo || contact_x > hi) return false;
    const double contact_z = z0 + std::tan(slope) * (contact_x - x0);
    out = {contact_z + r * std::cos(slope), slope};
    return true;
}

}  // namespace

WheelSupport TerrainProfile::support(double xc, double r) const {
    if (map_) return map_->support(xc, 0.0, 0.0, r);
    if (vertices_.empty()) return {r, 0.0};
    WheelSupport best{-1e300, 0.0};
    WheelSupport candidate{};
    auto consider = [&](const WheelSupport& c) {
        if (c.centre_z_m > best.centre_z_m) best = c;
    };
    const double inf = 1e300;
    // The two flat half-lines at the ends.
    if (rest_on_line(xc, r, vertices_.front().x_m, vertices_.front().z_m, 0.0, -inf,
                     vertices_.front().x_m, candidate))
        consider(candidate);
    if (rest_on_line(xc, r, vertices_.back().x_m, vertices_.back().z_m, 0.0,
                     vertices_.back().x_m, inf, candidate))
        consider(candidate);
    for (size_t i = 0; i + 1 < vertices_.size(); ++i) {
        const TerrainVertex& a = vertices_[i];
        const TerrainVertex& b = vertices_[i + 1];
        if (b.x_m < xc - r || a.x_m > xc + r) continue;
        const double slope = std::atan2(b.z_m - a.z_m, b.x_m - a.x_m);
        if (rest_on_line(xc, r, a.x_m, a.z_m, slope, a.x_m, b.x_m, candidate)) consider(candidate);
    }
    // Edges: the wheel resting on a vertex; the contact normal points from it to the centre.
    for (const TerrainVertex& v : vertices_) {
        const double dx = xc - v.x_m;
        if (std::abs(dx) > r) continue;
        const double dz = std::sqrt(r * r - dx * dx);
        consider({v.z_m + dz, std::asin(-dx / r)});
    }
    return best;
}

}  // namespace mht::sim
