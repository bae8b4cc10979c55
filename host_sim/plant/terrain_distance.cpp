#include "host_sim/plant/terrain_distance.hpp"

#include <algorithm>
#include <cmath>

namespace mht::sim {

namespace {

constexpr int kDiscSteps = 4;         // samples per disc radius, at least
constexpr double kResolutionM = 1e-5;  // compass search stops below this step
constexpr int kMaxMoves = 10000;       // a bound for the search, never reached on a sane field

}  // namespace

TerrainFoot nearest_terrain_point(const HeightField& terrain, const Vec3& p) {
    const double below = terrain.height_at(p.x, p.y);
    const double vertical = p.z - below;
    TerrainFoot foot;
    foot.point = {p.x, p.y, below};
    foot.distance_m = vertical;
    if (!(vertical > 0.0)) return foot;

    // Squared distance from p to the terrain point over (u, v).
    auto dist2 = [&](double u, double v) {
        const double dz = p.z - terrain.height_at(u, v);
        return (u - p.x) * (u - p.x) + (v - p.y) * (v - p.y) + dz * dz;
    };
    // Any point farther than `vertical` horizontally is farther than the one straight below.
    const double step = std::min(vertical / kDiscSteps, 0.5 * terrain.feature_size_m());
    const int n = static_cast<int>(std::ceil(vertical / step));
    double best_u = p.x, best_v = p.y, best = vertical * vertical;
    for (int i = -n; i <= n; ++i)
        for (int j = -n; j <= n; ++j) {
            if (i * i + j * j > n * n) continue;
            const double u = p.x + i * step, v = p.y + j * step;
            const double d = dist2(u, v);
            if (d < best) best = d, best_u = u, best_v = v;
        }
    // Compass search in eight directions (diagonals too: an edge of a map may run diagonally).
    static constexpr double kDirs[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1},
                                           {M_SQRT1_2, M_SQRT1_2}, {-M_SQRT1_2, M_SQRT1_2},
                                           {M_SQRT1_2, -M_SQRT1_2}, {-M_SQRT1_2, -M_SQRT1_2}};
    double s = step;
    for (int moves = 0; s > kResolutionM && moves < kMaxMoves; ++moves) {
        bool moved = false;
        for (const auto& d : kDirs) {
            const double u = best_u + s * d[0], v = best_v + s * d[1];
            const double value = dist2(u, v);
            if (value < best) {
                best = value, best_u = u, best_v = v;
                moved = true;
                break;
            }
        }
        if (!moved) s *= 0.5;
    }
    foot.point = {best_u, best_v, terrain.height_at(best_u, best_v)};
    foot.distance_m = std::sqrt(best);
    if (foot.distance_m > 0.0) {
        foot.normal = {(p.x - foot.point.x) / foot.distance_m, (p.y - foot.point.y) / foot.distance_m,
                       (p.z - foot.point.z) / foot.distance_m};
    }
    return foot;
}

}  // namespace mht::sim
