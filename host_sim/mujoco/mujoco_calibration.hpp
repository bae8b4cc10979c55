// Parameters of the MuJoCo plant ("--plant mujoco"): what the multibody model needs on top of
// the kinematic plant's calibration (host_sim/plant/calibration.hpp), which it reuses for
// everything both models share: the valves (full scale, dead-band, lag), the legs' full-valve
// rate and joint limits, the wheel drives' stiffness and no-load rate (so the open-loop
// straight speed is the calibration's target), the ground's friction and rolling resistance.
//
// Masses: the robot weighs RobotGeometry::mass_kg (40 kg) in total, split into the chassis and
// four legs (thigh, shank, wheel); the plant checks the sum against the model.
#pragma once

#include "firmware/robot/robot_model.hpp"
#include "host_sim/plant/calibration.hpp"

namespace mht::mujoco {

struct BodyMasses {
    double thigh_kg = 0.8;
    double shank_kg = 0.7;
    double wheel_kg = 1.5;
    // The chassis takes the rest of RobotGeometry::mass_kg.
    double chassis_half_size_m[3] = {0.40, 0.20, 0.06};
    double wheel_half_width_m = 0.03;
    double limb_radius_m = 0.025;
};

// Hips and knees: a hydraulic cylinder behind a flow valve moves its joint at a rate set by
// the valve opening whatever the load, up to the relief pressure; with the valve closed the
// trapped oil holds the joint. The cylinder's position is the integral of the flow, so in
// MuJoCo the servo tracks an integrated reference q_ref (q_ref += rate_target dt, stopped at
// the joint limits and never more than the relief deflection away from q):
//   torque = kp (q_ref - q) + kv (rate_target - qdot), clamped at the relief torque.
// kp is the oil column's stiffness (the robot's weight deflects a joint by ~1 mrad, and does
// not make it drift as a pure velocity servo would); kv damps it.
struct LegServoParams {
    double kp_nm_per_rad = 20000.0;
    double kv_nms = 500.0;
    double torque_limit_nm = 400.0;  // relief valve
    double armature_kgm2 = 0.02;     // reflected inertia of the cylinder
    double damping_nms = 0.0;
};

// Wheel drives: the kinematic plant's hydraulic motor (stiffness, no-load rate, relief torque),
// with one addition the multibody model needs: the valve's flow-pressure coefficient scales
// with its opening (a closed-centre valve's flow is q = K_q x sqrt(dP)), so the droop
// stiffness is stiffness / |opening|, capped at closed_stiffness_nms. A closed valve
// therefore locks the motor up to its leakage, which is what holds a stopped robot on the
// ramp; at full opening the drive is exactly the kinematic plant's.
struct WheelServoParams {
    double closed_stiffness_nms = 400.0;
    double stiffness_nms = 4.0;    // droop stiffness at full opening
    double max_rate_radps = 0.0;   // no-load rate at full opening (mujoco_calibration())
    double torque_limit_nm = 0.0;  // relief torque (mujoco_calibration())
    // (The wheel joint's armature makes wheel + motor the calibration's inertia_kgm2.)
};

// What meets the ground: see mjcf_model.cpp.
enum class TyreShape { Sphere, Capsule, Cylinder };

// Wheel-ground contact. See mjcf_model.cpp for why each value.
struct ContactParams {
    TyreShape tyre = TyreShape::Sphere;
    double slide_friction = 0.8;     // mu, both tangent directions (rubber on a lab floor)
    double torsional_friction_m = 0.005;  // spin resistance of the tyre patch, per N of load
    // Rolling resistance torque at each wheel joint (MuJoCo frictionloss): coefficient x r_w x
    // nominal load (mjcf_model.cpp says why not condim 6's rolling friction).
    double rolling_torque_nm = 0.196;
    int condim = 4;
    double impratio = 10.0;
    int noslip_iterations = 0;
    bool multiccd = false;
    double solref_timeconst_s = 0.01;
    double solref_dampratio = 1.0;
    double solimp[3] = {0.95, 0.99, 0.001};
};

struct MujocoCalibration {
    mht::sim::PlantCalibration base;  // valves, limits, drive, targets (physical or lms)
    BodyMasses masses;
    LegServoParams leg;
    WheelServoParams wheel;
    ContactParams contact;
    double timestep_s = 0.001;
    double settle_s = 1.0;  // at construction, wheels locked, before time 0
    int max_contacts = 64;
    int max_constraint_rows = 600;
};

// Relief torque over what a Coulomb skid-steer turn needs in the ramp posture.
inline constexpr double kReliefMargin = 1.5;

// The MuJoCo counterpart of a kinematic calibration: same targets, same hydraulics, its
// own contact model; the wheel drives' no-load rate is re-derived for the contact's rolling
// resistance so the open-loop straight speed is base.target_speed_mps, and their relief
// torque is sized for Coulomb skid-steering (mujoco_calibration.cpp).
MujocoCalibration mujoco_calibration(const mht::sim::PlantCalibration& base,
                                     const RobotGeometry& geometry = kDefaultGeometry);

}  // namespace mht::mujoco
