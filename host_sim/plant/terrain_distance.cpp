#include "host_sim/plant/terrain_distance.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace mht::sim {

namespace {

constexpr int kDiscSteps = 16;         // grid samples per disc radius, at least
constexpr int kMaxStarts = 8;          // refined grid minima
constexpr double kResolutionM = 1e-5;  // compass search stops below this step
constexpr int kMaxMoves = 10000;       // a bound for one search, never reached on a sane field

struct Sample {
    double d2, u, v;
};

}  // namespace

TerrainFoot search_nearest_terrain_point(const HeightField& terrain, const Vec3& p) {
    const double below = terrain.height_at(p.x, p.y);
    const double vertical = p.z - below;
    if (!(vertical > 0.0)) return foot_from(p, p.x, p.y, below, vertical);

    auto dist2 = [&](double u, double v) {
        const double dz = p.z - terrain.height_at(u, v);
        return (u - p.x) * (u - p.x) + (v - p.y) * (v - p.y) + dz * dz;
    };
    // The disc's grid, (2n+1)^2 with the corners outside the disc never better than straight below.
    const double step = std::min(vertical / kDiscSteps, 0.5 * terrain.feature_size_m());
    const int n = static_cast<int>(std::ceil(vertical / step));
    const int side = 2 * n + 1;
    std::vector<double> grid(static_cast<size_t>(side) * static_cast<size_t>(side));
    auto at = [&](int i, int j) -> double& { return grid[static_cast<size_t>((i + n) * side + (j + n))]; };
    for (int i = -n; i <= n; ++i)
        for (int j = -n; j <= n; ++j)
            at(i, j) = i * i + j * j > n * n ? vertical * vertical * 4.0 : dist2(p.x + i * step, p.y + j * step);
    std::vector<Sample> starts;
    for (int i = -n; i <= n; ++i)
        for (int j = -n; j <= n; ++j) {
            const double d = at(i, j);
            bool minimum = true;
            for (int di = -1; di <= 1 && minimum; ++di)
                for (int dj = -1; dj <= 1 && minimum; ++dj) {
                    const int a = i + di, b = j + dj;
                    if ((di != 0 || dj != 0) && a >= -n && a <= n && b >= -n && b <= n && at(a, b) < d) minimum = false;
                }
            if (minimum) starts.push_back({d, p.x + i * step, p.y + j * step});
        }
    std::sort(starts.begin(), starts.end(), [](const Sample& a, const Sample& b) { return a.d2 < b.d2; });
    if (starts.size() > static_cast<size_t>(kMaxStarts)) starts.resize(static_cast<size_t>(kMaxStarts));

    // Compass search in eight directions (diagonals too: an edge of a map may run diagonally).
    static constexpr double kDirs[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1},
                                           {M_SQRT1_2, M_SQRT1_2}, {-M_SQRT1_2, M_SQRT1_2},
                                           {M_SQRT1_2, -M_SQRT1_2}, {-M_SQRT1_2, -M_SQRT1_2}};
    Sample best{vertical * vertical, p.x, p.y};
    for (Sample s : starts) {
        double h = step;
        for (int moves = 0; h > kResolutionM && moves < kMaxMoves; ++moves) {
            bool moved = false;
            for (const auto& d : kDirs) {
                const double u = s.u + h * d[0], v = s.v + h * d[1];
                const double value = dist2(u, v);
                if (value < s.d2) {
                    s = {value, u, v};
                    moved = true;
                    break;
                }
            }
            if (!moved) h *= 0.5;
        }
        if (s.d2 < best.d2) best = s;
    }
    return foot_from(p, best.u, best.v, terrain.height_at(best.u, best.v), std::sqrt(best.d2));
}

}  // namespace mht::sim
