// Parameters of the MuJoCo plant ("--plant mujoco"): what the multibody model needs on top of
// the calibration file (host_sim/plant/calibration.hpp), which it reuses for everything both
// models share: the valves (rail, dead-band, spool bandwidth), the legs' hydraulics and joint
// limits, the leakages, the wheel inertia, the ground's friction and rolling resistance, the
// open-loop targets. Its own: body masses, the oil columns, the contact solver's settings, and
// the wheel motors' no-load rate and stall torque solved for its contact.
//
// Masses: the robot weighs RobotGeometry::mass_kg (40 kg) in total, split into the chassis and
// four legs (thigh, shank, wheel); the plant checks the sum against the model.
#pragma once

#include "firmware/robot/robot_model.hpp"
#include "host_sim/mujoco/hydraulic_joint.hpp"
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

// Hips, knees and wheel motors are the calibration's electro-hydraulic joints (valve, orifice
// law, leakage, relief at the stall torque: hydraulic_joint.hpp). What MuJoCo adds is the oil
// column between valve and joint, a spring k with a damper b (hydraulic_joint.hpp):
//   * legs: k = 2e4 N m/rad (the robot's weight deflects a joint by ~1 mrad), b = 500 N m s/rad;
//     the shank's reflected cylinder inertia as the joint's armature;
//   * wheels: k = 500 N m/rad (a 1.7 N m ramp load winds the column 3 mrad, 0.3 mm at the
//     rim), b = 12 N m s/rad (damping ratio ~0.7 of the wheel + a quarter of the robot on it).
// Both keep the explicit pressure feedback stable at 1 ms: k dt w_0 / (2 tau_stall) ~ 0.1-0.4.
struct JointColumns {
    OilColumnParams leg{20000.0, 500.0};
    OilColumnParams wheel{500.0, 12.0};
    double leg_armature_kgm2 = 0.02;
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
    // The wheels' lateral friction follows the kinematic plant's skid law, mu_turn S(v_lat /
    // v_turn), instead of Coulomb at slide_friction (tyre_contact.hpp says why).
    bool slip_dependent_lateral = true;
};

struct MujocoCalibration {
    mht::sim::PlantCalibration base;  // the calibration file: valves, legs, leakage, limits, targets
    // The wheel motors: base.wheel.hydraulic with the no-load rate and stall torque solved for
    // MuJoCo's Coulomb contact from the same open-loop targets (mujoco_drive_limits()).
    mht::sim::HydraulicParams wheel_drive;
    BodyMasses masses;
    JointColumns columns;
    ContactParams contact;
    double timestep_s = 0.001;
    double settle_s = 1.0;  // at construction, valves closed, before time 0
    int max_contacts = 64;
    int max_constraint_rows = 600;
};

// Solves the wheel motors' no-load rate and stall torque for an ideal Coulomb contact so the
// open-loop targets hold (steering posture, full command): straight at base.target_speed_mps,
// turning in place at base.target_turn_rate_radps (mujoco_calibration.cpp gives the equations).
// The starting point of fit_mujoco_drive() (mujoco_drive_fit.hpp).
mht::sim::HydraulicParams mujoco_drive_limits(const mht::sim::PlantCalibration& base, const ContactParams& contact,
                                              const RobotGeometry& geometry);

// The no-load rate at which the motor, at stall torque h.stall_torque_nm, drives straight at
// `speed_mps` against the rolling torque.
double mujoco_no_load_rate(const mht::sim::HydraulicParams& h, double speed_mps, double rolling_torque_nm,
                           const RobotGeometry& geometry);

// The MuJoCo counterpart of a calibration file: same valves, legs and targets, its own contact
// and oil columns, the wheel drive re-derived for the contact (fitted by simulation to the turn
// target: mujoco_drive_fit.hpp; ~0.5 s of CPU the first time per calibration and process).
MujocoCalibration mujoco_calibration(const mht::sim::PlantCalibration& base,
                                     const RobotGeometry& geometry = kDefaultGeometry);

}  // namespace mht::mujoco
