// Plant calibrations: the physical parameters of the skid-steer and hydraulic model.
//
// Two calibrations reproduce the paper's open-loop figures in the steering posture (full
// command straight ahead, and full opposite commands turning in place):
//   physical  0.44 m/s, 18 deg/s (the robot in the lab)
//   lms       1.40 m/s, 22 deg/s (the LMS Virtual.Lab model: high skid resistance)
// The ground, turning-resistance and drive-stiffness constants are chosen; the wheel drive's
// no-load rate and its torque limit are then solved from the two targets by
// derive_drive_limits() from the model's steady-state equations, so the targets are met by
// construction and tests/host_sim/plant/plant_calibration_test.cpp checks them by simulation.
#pragma once

#include <cmath>
#include <optional>
#include <string>

#include "firmware/robot/robot_model.hpp"

namespace mht::sim {

// Voltage -> flow valve of a hydraulic actuator: dead-band, linear, saturated at full scale,
// with a first-order lag on the resulting rate.
struct ValveParams {
    double full_scale_v;  // |V| at which the valve is fully open
    double dead_band_v;   // |V| below which nothing flows
    double lag_s;         // time constant of the rate response
};

struct LegActuatorParams {
    ValveParams valve;
    double max_rate_radps;  // joint rate at full valve
    double hip_min_rad, hip_max_rad;
    double knee_min_rad, knee_max_rad;
};

// Hydraulic wheel motor: the valve sets a rate target, the motor tracks it with a finite
// stiffness (speed droops under load) and a torque limit (relief pressure).
struct WheelDriveParams {
    ValveParams valve;
    double inertia_kgm2;         // wheel + motor, about its axle
    double stiffness_nms;        // torque per rad/s of rate error
    double max_rate_radps;       // no-load rate at full valve (derived)
    double torque_limit_nm;      // relief-valve torque (derived)
};

// Wheel-ground contact (after Kozłowski & Pazderski 2004, Yu et al. 2010; see
// skid_steer_plant.hpp for the equations).
struct GroundParams {
    double mu_long;               // longitudinal friction coefficient
    double long_slip_scale_mps;   // slip speed at which traction reaches 71% of mu N
    double mu_turn;               // lateral (skid) friction coefficient
    double turn_slide_scale_mps;  // lateral sliding speed at which skid friction is 71%
    double rolling_coeff;         // rolling resistance / normal load
    double rolling_scale_mps;     // smoothing of the rolling resistance's sign
};

struct PlantCalibration {
    std::string name;
    double mass_kg;
    double yaw_inertia_kgm2;
    GroundParams ground;
    WheelDriveParams wheel;
    LegActuatorParams leg;
    // The open-loop targets the wheel drive is solved for.
    double target_speed_mps;
    double target_turn_rate_radps;
};

// The smooth Coulomb sign used by the contact model: x / sqrt(1 + x^2) (slope 1 at 0, -> +-1;
// an algebraic sigmoid: as smooth as tanh at a fraction of its cost), and its inverse.
inline double smooth_sign(double x) { return x / std::sqrt(1.0 + x * x); }
inline double smooth_sign_inverse(double y) { return y / std::sqrt(1.0 - y * y); }

// Solves wheel.max_rate_radps and wheel.torque_limit_nm from the targets (steering posture).
void derive_drive_limits(PlantCalibration& cal, const RobotGeometry& geometry);

PlantCalibration physical_calibration();
PlantCalibration lms_calibration();
// "physical" or "lms"; nullopt for any other name.
std::optional<PlantCalibration> calibration_by_name(const std::string& name);

}  // namespace mht::sim
