// What the simulator needs from a plant, so SimSession can drive either model:
// SkidSteerPlant ("--plant kinematic", skid_steer_plant.hpp) or MujocoPlant ("--plant mujoco",
// host_sim/mujoco/mujoco_plant.hpp). Both take the 12 joint voltages, advance in time and
// expose the same truth the sensors (host_sim/sensors/) and the metrics read.
#pragma once

#include <array>

#include "firmware/robot/conventions.hpp"
#include "host_sim/plant/chassis_contact.hpp"
#include "host_sim/plant/ground_truth.hpp"

namespace mht::sim {

using JointArray = std::array<double, kJointCount>;
struct PlantState;  // skid_steer_plant.hpp
struct ImuTruth;

class Plant {
public:
    virtual ~Plant() = default;

    virtual void set_voltages(const JointArray& volts) = 0;
    // Integrates dt seconds of plant time.
    virtual void advance(double dt_s) = 0;

    virtual const PlantState& state() const = 0;
    // Wheel centres in the chassis frame, FL FR RL RR.
    virtual std::array<Vec3, kLegCount> wheel_centres_chassis() const = 0;
    // Posture as the controller defines it (skid_steer_plant.hpp).
    virtual double posture_height_m() const = 0;
    // The chassis pose above the terrain and the wheels' contacts, from the plant's own state
    // (ground_truth.hpp): what the metrics and timeseries.csv record as true.
    virtual GroundTruth ground_truth() const = 0;
    virtual double wheel_separation_m() const = 0;
    virtual ImuTruth imu_truth() const = 0;

    // Where the leader is, for plants that show it (MuJoCo's mocap body); others ignore it.
    virtual void set_leader_position(double /*x_m*/, double /*y_m*/) {}

    // A prescribed yaw rate on top of the dynamics (the LMS model's set-up rotation,
    // PlantCalibration::setup_yaw_rad); plants that cannot impose one ignore it.
    virtual void set_yaw_drift(double /*radps*/) {}

    // Fault injection (stuck-joint, host_sim/faults/): joint j jams from now on, its rate 0 and
    // its angle frozen whatever the voltage. Returns false if this plant cannot jam a joint
    // (the default; the programs refuse stuck-joint for such a plant before the run).
    virtual bool jam_joint(int /*joint*/) { return false; }
};

}  // namespace mht::sim
