// The terrain point nearest a point in space: how far a chassis or a wheel centre is from the
// ground, measured along the terrain normal, on any height field.
//
// The nearest point F of the surface to P is where the terrain normal passes through P (on a
// smooth patch; at an edge, P lies in the edge's cone of normals), so |P - F| is P's height
// above the terrain along its normal: on a plane the perpendicular distance, and continuous as
// P passes over an edge (where "the normal under P" would jump).
#pragma once

#include "host_sim/plant/chassis_contact.hpp"
#include "host_sim/plant/height_field.hpp"

namespace mht::sim {

struct TerrainFoot {
    Vec3 point{};                // the terrain point nearest the query point
    Vec3 normal{0.0, 0.0, 1.0};  // unit, from `point` towards the query point
    double distance_m = 0.0;     // |query - point|; negative (straight down) if below the terrain
};

// Samples the disc in which the nearest point must lie (within the vertical distance of the
// point straight below), at the field's feature size or finer, then refines the best sample by
// a compass search to < 1 um. A point at or below the terrain gets the point straight below,
// a vertical normal and the (non-positive) vertical distance.
TerrainFoot nearest_terrain_point(const HeightField& terrain, const Vec3& p);

}  // namespace mht::sim
