// The terrain as the ground truth reads it: a surface z(x, y), so the truth works unchanged on
// any terrain a plant can stand on (today's profile along X; a height map later).
#pragma once

#include <cstddef>
#include <limits>

#include "host_sim/plant/terrain.hpp"

namespace mht::sim {

class HeightField {
public:
    virtual ~HeightField() = default;
    // Terrain height (world z) at a horizontal point.
    virtual double height_at(double x_m, double y_m) const = 0;
    // Below this horizontal scale the surface has no feature (a profile's shortest segment, a
    // map's cell): a search for the nearest terrain point samples at least this finely.
    virtual double feature_size_m() const = 0;
};

// TerrainProfile (uniform across Y) as a height field.
class ProfileHeightField final : public HeightField {
public:
    explicit ProfileHeightField(const TerrainProfile& profile) : profile_(profile) {
        const auto& v = profile.vertices();
        for (std::size_t i = 0; i + 1 < v.size(); ++i)
            if (v[i + 1].x_m - v[i].x_m < feature_) feature_ = v[i + 1].x_m - v[i].x_m;
    }
    double height_at(double x_m, double /*y_m*/) const override { return profile_.height_at(x_m); }
    double feature_size_m() const override { return feature_; }

private:
    const TerrainProfile& profile_;
    double feature_ = std::numeric_limits<double>::infinity();
};

}  // namespace mht::sim
