// The numeric nearest terrain point of any height field (height_field.hpp's default).
//
// The nearest point lies within the vertical distance d of the point straight below, so the
// search samples that disc on a grid of step h = min(d / 16, feature / 2), then refines every
// grid sample that is a local minimum of its 3x3 neighbourhood (the best eight) by a compass
// search to < 10 um steps (distance error ~1e-10 m on a smooth patch). Its limit: a basin
// narrower than the grid can be missed; the worst case is a concave edge (the foot of a ramp),
// where the miss is at most ~h^2 (1 + s^2) / (8 d), s the steeper slope: < 0.1 mm at
// d = 0.4 m and 45 deg. Cost: ~800 samples plus ~150 per refined start.
#pragma once

#include "host_sim/plant/height_field.hpp"

namespace mht::sim {

TerrainFoot search_nearest_terrain_point(const HeightField& terrain, const Vec3& p);

}  // namespace mht::sim
