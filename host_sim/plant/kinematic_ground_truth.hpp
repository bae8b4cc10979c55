// Ground truth (ground_truth.hpp) of the kinematic plant, from its state after an advance().
//
// Chassis: the four-contact fit's pose. Wheels: the contact is the terrain point nearest the
// wheel centre; the plant loads every wheel (N = m g cos(a) / 4), so every wheel is in contact.
// Slip, from the plant's own wheel kinematics (skid_steer_plant.hpp): longitudinal
// v_i / cos(a_i) - r_w spin_i (v_i the wheel centre's horizontal speed along the heading, legs
// included; a_i the slope under it), lateral omega x_i (the chassis has no lateral slip, so a
// wheel slides sideways only by the yaw rate times its lever x_i).
#pragma once

#include "host_sim/plant/ground_truth.hpp"
#include "host_sim/plant/skid_steer_plant.hpp"

namespace mht::sim {

GroundTruth kinematic_ground_truth(const SkidSteerPlant& plant);

}  // namespace mht::sim
