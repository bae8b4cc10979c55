// The high-fidelity MHT ("--plant mujoco"): a MuJoCo multibody model with real wheel-ground
// contact, behind the same interface and voltage inputs as the kinematic SkidSteerPlant.
//
// Per MuJoCo step (1 ms, or dt / ceil(dt / 1 ms) so an advance() lands exactly on its end
// time as the kinematic plant's substeps do):
//   * all 12 joints are the calibration's electro-hydraulic joints (hydraulic_joint.hpp): the
//     spool lags its dead-banded, saturated voltage; the orifice law gives the oil's rate for
//     the load pressure the joint's torque on the last step implies, less the leakage; the oil
//     column turns it into the actuator's torque, relieved at the stall torque. Hips and knees
//     use the file's leg hydraulics, wheels the file's valve and leakage with the no-load rate
//     and stall torque solved for this contact (mujoco_calibration.hpp); the joint limits are
//     MuJoCo joint ranges;
//   * everything else (traction, skid, rolling resistance, the chassis' height, pitch and roll,
//     the loads on the joints) is the contact solver's.
// Truth for the sensors: the chassis pose from the free joint; body rates and specific force
// from MuJoCo's gyro and accelerometer at the chassis centre, averaged over the last 10 ms
// (a MEMS IMU's digital low-pass; the raw accelerometer carries the contact's 1 kHz chatter).
//
// Any MuJoCo error or warning that invalidates the run throws MujocoError (mujoco_errors.hpp);
// the plant is unusable after that and says so on every later call.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "firmware/robot/robot_model.hpp"
#include "host_sim/mujoco/mujoco_calibration.hpp"
#include "host_sim/mujoco/hydraulic_joint.hpp"
#include "host_sim/mujoco/mujoco_errors.hpp"
#include "host_sim/mujoco/mujoco_model.hpp"
#include "host_sim/plant/plant.hpp"
#include "host_sim/plant/skid_steer_plant.hpp"
#include "host_sim/plant/terrain.hpp"

namespace mht::mujoco {

using mht::sim::ImuTruth;
using mht::sim::JointArray;
using mht::sim::PlantState;
using mht::sim::Vec3;

class MujocoPlant final : public mht::sim::Plant {
public:
    // Builds the model for `terrain`, puts the robot in `initial_posture` at the origin heading
    // +X and lets it settle for calibration.settle_s (valves closed); time starts at 0 after.
    MujocoPlant(const MujocoCalibration& calibration, const RobotGeometry& geometry,
                mht::sim::TerrainProfile terrain, const PostureSpec& initial_posture);

    void set_voltages(const JointArray& volts) override { volts_ = volts; }
    void advance(double dt_s) override;

    const PlantState& state() const override { return state_; }
    std::array<Vec3, kLegCount> wheel_centres_chassis() const override;
    double posture_height_m() const override;
    // mujoco_ground_truth.cpp: the chassis body's pose, the wheels' contacts, and their slip
    // velocities from MuJoCo's kinematics, averaged over the last 10 steps as the IMU is (the
    // soft contact makes a wheel's slip oscillate at ~100 Hz: a dragged wheel's by +-0.06 m/s).
    mht::sim::GroundTruth ground_truth() const override;
    double wheel_separation_m() const override;
    ImuTruth imu_truth() const override;
    void set_leader_position(double x_m, double y_m) override;

    const MujocoCalibration& calibration() const { return calibration_; }
    const mjModel* model() const { return model_.get(); }
    const mjData* data() const { return data_.get(); }
    // Full-state snapshot, for bit-identity checks: qpos, qvel, warm start, and each joint's
    // spool opening, oil position and load pressure.
    std::vector<double> snapshot() const;

private:
    void step_once(double h);
    void refresh_state(double dt_s);
    void require_usable() const;
    // The wheels' slip at the state mj_step just used (its kinematics and velocities agree),
    // into the slip ring (mujoco_ground_truth.cpp).
    void sample_slip();

    MujocoCalibration calibration_;
    RobotGeometry geometry_;
    mht::sim::TerrainProfile terrain_;  // what the model's terrain geoms were built from
    ModelPtr model_;
    DataPtr data_;
    WarningCounts warnings_;
    bool failed_ = false;

    int chassis_body_ = -1, leader_mocap_ = -1;
    int gyro_adr_ = -1, accel_adr_ = -1;
    std::array<int, kJointCount> qpos_adr_{}, dof_adr_{};
    std::array<int, kLegCount> thigh_body_{}, wheel_body_{};

    PlantState state_;
    JointArray volts_{};
    std::array<HydraulicJoint, kJointCount> joints_{};
    // The last 10 IMU samples (gyro xyz, accel xyz), a ring.
    static constexpr int kImuWindow = 10;
    std::array<std::array<double, 6>, kImuWindow> imu_ring_{};
    int imu_next_ = 0, imu_count_ = 0;
    // The last kImuWindow steps' slip per wheel (longitudinal, lateral; NaN off the ground).
    std::array<std::array<double, 2 * kLegCount>, kImuWindow> slip_ring_{};
    int slip_next_ = 0, slip_count_ = 0;
};

}  // namespace mht::mujoco
