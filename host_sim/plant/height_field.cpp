#include "host_sim/plant/height_field.hpp"

#include <algorithm>
#include <cmath>

#include "host_sim/plant/terrain_distance.hpp"

namespace mht::sim {

TerrainFoot foot_from(const Vec3& p, double u, double v, double z, double distance) {
    TerrainFoot f;
    f.point = {u, v, z};
    f.distance_m = distance;
    if (distance > 0.0) f.normal = {(p.x - u) / distance, (p.y - v) / distance, (p.z - z) / distance};
    return f;
}

TerrainFoot HeightField::nearest_point(const Vec3& p) const { return search_nearest_terrain_point(*this, p); }

TerrainFoot ProfileHeightField::nearest_point(const Vec3& p) const {
    const double below = profile_.height_at(p.x);
    if (!(p.z - below > 0.0)) return foot_from(p, p.x, p.y, below, p.z - below);
    const auto& v = profile_.vertices();
    if (v.empty()) return foot_from(p, p.x, p.y, 0.0, p.z);
    // In the XZ plane through p (moving across Y only adds distance).
    double best_x = std::min(p.x, v.front().x_m), best_z = v.front().z_m;  // the flat before
    double best = std::hypot(p.x - best_x, p.z - best_z);
    auto consider = [&](double x, double z) {
        const double d = std::hypot(p.x - x, p.z - z);
        if (d < best) best = d, best_x = x, best_z = z;
    };
    consider(std::max(p.x, v.back().x_m), v.back().z_m);  // the flat after
    for (size_t i = 0; i + 1 < v.size(); ++i) {
        const double dx = v[i + 1].x_m - v[i].x_m, dz = v[i + 1].z_m - v[i].z_m;
        const double s = std::clamp(((p.x - v[i].x_m) * dx + (p.z - v[i].z_m) * dz) / (dx * dx + dz * dz), 0.0, 1.0);
        consider(v[i].x_m + s * dx, v[i].z_m + s * dz);
    }
    return foot_from(p, best_x, p.y, best_z, best);
}

}  // namespace mht::sim
