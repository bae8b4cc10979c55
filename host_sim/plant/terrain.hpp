// Terrain: a height profile along world X, uniform across Y, piecewise linear; or a height map
// (height_map.hpp), a surface z(x, y), held here so every plant and tool takes one terrain type.
//
// The paper's manoeuvres need flat ground and a ramp that runs straight ahead of the robot
// (perpendicular to its start heading), so a 2-D profile is enough. Before the first vertex
// and after the last one the ground is flat at that vertex's height. The ramp is taken as
// wide as needed (the paper's is "not much wider than the MHT"; the turn override keeps the
// robot on it).
#pragma once

#include <memory>
#include <vector>

namespace mht::sim {

class HeightMap;

struct TerrainVertex {
    double x_m;
    double z_m;
};

// Where a wheel of a given radius rests: its centre height and the slope of the contact
// normal (0 on flat ground, the ramp angle on the ramp, in between on an edge).
struct WheelSupport {
    double centre_z_m;
    double slope_rad;  // positive = ground rising towards +X
};

class TerrainProfile {
public:
    TerrainProfile() = default;  // flat at z = 0
    // Vertices must have strictly increasing x (checked by the scenario loader).
    explicit TerrainProfile(std::vector<TerrainVertex> vertices);

    static TerrainProfile flat() { return TerrainProfile(); }
    // Flat to foot_x, then a slope of slope_deg for length_m measured along the slope, then a
    // flat platform at the top.
    static TerrainProfile ramp(double foot_x_m, double slope_deg, double length_m);

    // A height map instead of a profile (vertices() is then empty).
    static TerrainProfile from_map(std::shared_ptr<const HeightMap> map);
    const HeightMap* map() const { return map_.get(); }

    // Height along the line y = 0 (a profile's height everywhere across Y).
    double height_at(double x_m) const;
    double height_at(double x_m, double y_m) const;
    // The wheel touches the highest point of the terrain under its circle: on a segment's
    // interior (centre r/cos(slope) above the line) or on a vertex (an edge).
    WheelSupport support(double x_centre_m, double radius_m) const;
    // A wheel at (x, y) rolling along `heading`: on a map, its rest on the surface with the
    // contact angle along the heading; on a profile, support(x, r) (the X section; the plant
    // projects its slope onto the heading).
    WheelSupport support(double x_centre_m, double y_centre_m, double heading_rad, double radius_m) const;

    const std::vector<TerrainVertex>& vertices() const { return vertices_; }

private:
    std::vector<TerrainVertex> vertices_;
    std::shared_ptr<const HeightMap> map_;
};

}  // namespace mht::sim
