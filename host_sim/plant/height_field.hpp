// The terrain as the ground truth reads it: a surface z(x, y), so the truth works unchanged on
// any terrain a plant can stand on (today's profile along X; a height map later).
//
// nearest_point(P): the terrain point F nearest P. There the terrain normal passes through P (on
// a smooth patch; at an edge P lies in the edge's cone of normals), so |P - F| is P's height
// above the terrain along its normal: on a plane the perpendicular distance, and continuous as
// P passes over an edge (where "the normal straight below P" would jump).
#pragma once

#include <cstddef>
#include <limits>

#include "host_sim/plant/chassis_contact.hpp"
#include "host_sim/plant/terrain.hpp"

namespace mht::sim {

struct TerrainFoot {
    Vec3 point{};                // the terrain point nearest the query point
    Vec3 normal{0.0, 0.0, 1.0};  // unit, from `point` towards the query point
    double distance_m = 0.0;     // |query - point|; negative (straight down) if below the terrain
};

// The foot at terrain point (u, v, z), `distance` from p (the normal from it towards p).
TerrainFoot foot_from(const Vec3& p, double u, double v, double z, double distance);

class HeightField {
public:
    virtual ~HeightField() = default;
    // Terrain height (world z) at a horizontal point.
    virtual double height_at(double x_m, double y_m) const = 0;
    // Below this horizontal scale the surface has no feature (a profile's shortest segment, a
    // map's cell): the numeric search samples at least this finely.
    virtual double feature_size_m() const = 0;
    // The nearest terrain point. A point at or below the terrain gets the point straight below,
    // a vertical normal and the (non-positive) vertical distance. The default is the numeric
    // search of terrain_distance.hpp; a field with a closed form overrides it.
    virtual TerrainFoot nearest_point(const Vec3& p) const;
};

// TerrainProfile (uniform across Y) as a height field, with its exact nearest point: in the
// query's own XZ plane, the nearest of every segment, vertex and the two flat half-lines.
class ProfileHeightField final : public HeightField {
public:
    explicit ProfileHeightField(const TerrainProfile& profile) : profile_(profile) {
        const auto& v = profile.vertices();
        for (std::size_t i = 0; i + 1 < v.size(); ++i)
            if (v[i + 1].x_m - v[i].x_m < feature_) feature_ = v[i + 1].x_m - v[i].x_m;
    }
    double height_at(double x_m, double /*y_m*/) const override { return profile_.height_at(x_m); }
    double feature_size_m() const override { return feature_; }
    TerrainFoot nearest_point(const Vec3& p) const override;

private:
    const TerrainProfile& profile_;
    double feature_ = std::numeric_limits<double>::infinity();
};

}  // namespace mht::sim
