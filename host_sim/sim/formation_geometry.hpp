// The shapes robots take up in a formation's world, seen from above: an MHT's footprint (an
// oriented rectangle from the robot model) and the leader's (a disc), the clearance between
// two shapes and whether a shape blocks a line of sight. Host-side geometry for the world and
// its metrics; the firmware knows none of it.
#pragma once

#include "firmware/robot/robot_model.hpp"

namespace mht::sim {

struct Pose2 {
    double x_m = 0, y_m = 0, heading_rad = 0;
};

// The MHT's footprint: the hips at +-hip_x plus a wheel radius ahead and behind (the wheels
// reach past the hips in the steering and neutral postures), the track plus half an assumed
// 0.1 m wheel width each side. kDefaultGeometry: 0.80 m x 0.66 m.
inline constexpr double kAssumedWheelWidthM = 0.10;
inline constexpr double kFootprintHalfLengthM = kDefaultGeometry.hip_x_m + kDefaultGeometry.wheel_radius_m;
inline constexpr double kFootprintHalfWidthM = kDefaultGeometry.half_track_m + kAssumedWheelWidthM / 2.0;
// The leader (a walking person carrying the target): a disc of this radius; assumed.
inline constexpr double kLeaderRadiusM = 0.25;

// The clearance a formation keeps between robots, and the proximity guard's stop range
// (guard.stop_range) the world gives a follower of a robot: two footprints whose centres are
// r apart are at least r - 2 x half-diagonal (2 x 0.519 m) apart whatever their headings, so
// 1.24 m keeps kFormationClearanceM (0.2 m, the bound). A follower of the leader keeps
// the firmware's default (0.75 m: 0.10 m from the leader's disc straight ahead).
inline constexpr double kFormationClearanceM = 0.2;
inline constexpr double kRobotStopRangeM = 1.24;

// Distance between two robots' footprints; 0 when they touch or overlap.
double footprint_clearance_m(const Pose2& a, const Pose2& b);
// Distance between a robot's footprint and the leader's disc about (x, y); 0 when they touch.
double leader_clearance_m(const Pose2& robot, double leader_x_m, double leader_y_m);
// Whether the segment (x0, y0) -> (x1, y1) crosses a robot's footprint / the leader's disc.
bool segment_hits_footprint(const Pose2& robot, double x0, double y0, double x1, double y1);
bool segment_hits_leader(double leader_x_m, double leader_y_m, double x0, double y0, double x1, double y1);

}  // namespace mht::sim
