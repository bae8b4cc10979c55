// The plant's own truth about the chassis and its wheels, from the plant's state alone (never
// from the firmware's estimate): what every pitch, roll and height figure of a run is measured
// against (host_sim/README.md, "Ground truth").
//
//   height   the chassis centre (the centre of the hip-axes plane) above the terrain, measured
//            along the terrain normal: the distance to the nearest terrain point
//            (terrain_distance.hpp). On flat ground the hip height; on a slope the
//            perpendicular distance; across an edge it changes continuously.
//   pitch, roll  of the chassis in the world (conventions.hpp: R = Rz(heading) Ry(pitch) Rx(roll),
//            pitch positive nose down, roll positive left side up).
//   wheels   each wheel's contact point (world): the terrain point nearest its centre; and the
//            slip velocity there, the velocity of the wheel's material point at the contact over
//            the ground (Pacejka's V_s = V_x - r Omega): longitudinal along the wheel's rolling
//            direction (axle x normal; positive = the contact slides forward, the wheel
//            spinning slower than it rolls; negative = drive slip), lateral along normal x
//            longitudinal (positive = sliding to the wheel's left). NaN when the wheel is off
//            the ground: its tyre more than kWheelContactToleranceM above the terrain (the
//            kinematic plant loads every wheel, so there none ever is).
#pragma once

#include <array>
#include <limits>

#include "firmware/robot/conventions.hpp"
#include "host_sim/plant/chassis_contact.hpp"

namespace mht::sim {

inline constexpr double kWheelContactToleranceM = 0.001;

struct WheelTruth {
    Vec3 contact_world{};        // terrain point under the wheel (nearest its centre)
    Vec3 normal{0.0, 0.0, 1.0};  // terrain normal there
    bool in_contact = false;
    double slip_long_mps = std::numeric_limits<double>::quiet_NaN();
    double slip_lat_mps = std::numeric_limits<double>::quiet_NaN();
};

struct GroundTruth {
    double height_m = 0.0;     // chassis centre above the terrain, along the terrain normal
    double pitch_rad = 0.0, roll_rad = 0.0;
    Vec3 centre_world{};       // the chassis centre (hip-axes plane)
    Vec3 foot_world{};         // the terrain point nearest it
    std::array<WheelTruth, kLegCount> wheels{};
};

struct ContactSlip {
    double long_mps, lat_mps;
};

// Splits the contact point's velocity over the ground (world) into the longitudinal and lateral
// slip above, for terrain normal `normal` and the wheel's spin axis `axle` (both world, unit;
// the axle need not lie in the ground's tangent plane).
ContactSlip contact_slip(const Vec3& velocity, const Vec3& normal, const Vec3& axle);

}  // namespace mht::sim
