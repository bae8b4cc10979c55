#include "host_sim/plant/kinematic_ground_truth.hpp"

#include <cmath>

#include "host_sim/plant/height_map.hpp"
#include "host_sim/plant/leg_kinematics.hpp"
#include "host_sim/plant/terrain_distance.hpp"

namespace mht::sim {

GroundTruth kinematic_ground_truth(const SkidSteerPlant& plant) {
    const PlantState& s = plant.state();
    const RobotGeometry& g = plant.geometry();
    const TerrainField terrain(plant.terrain());
    const HeightField& field = terrain.get();
    GroundTruth t;
    t.centre_world = {s.x_m, s.y_m, s.attitude.height_m};
    const TerrainFoot foot = field.nearest_point(t.centre_world);
    t.foot_world = foot.point;
    t.height_m = foot.distance_m;
    t.pitch_rad = s.attitude.pitch_rad;
    t.roll_rad = s.attitude.roll_rad;

    const auto centres = plant.wheel_centres_chassis();
    for (int leg = 0; leg < kLegCount; ++leg) {
        const size_t li = static_cast<size_t>(leg);
        const size_t hip = 3 * li, knee = hip + 1, wheel = hip + 2;
        const Vec3 centre = chassis_to_world(centres[li], s.x_m, s.y_m, s.heading_rad, s.attitude);
        const TerrainFoot contact = field.nearest_point(centre);
        WheelTruth& w = t.wheels[li];
        w.contact_world = contact.point;
        w.normal = contact.normal;
        w.in_contact = true;
        const LegPoint leg_rate = leg_velocity(g, s.q[hip], s.q[knee], s.qdot[hip], s.qdot[knee]);
        const double y_i = centres[li].y;
        const double centre_speed = s.v_mps - s.omega_radps * y_i + leg_rate.x_m;
        const double spin = s.pitch_rate_radps + s.qdot[wheel] - s.qdot[hip] - s.qdot[knee];
        w.slip_long_mps = centre_speed / std::cos(s.wheel_slope_rad[li]) - g.wheel_radius_m * spin;
        w.slip_lat_mps = s.omega_radps * centres[li].x;
    }
    return t;
}

}  // namespace mht::sim
