// Plant calibrations: the physical parameters of the hydraulic twin.
//
// One file per calibration (host_sim/plant/calibrations/NAME.json, compiled in; any other
// FILE.json by path), each parameter with its meaning, unit, plausible bounds and source
// (calibration_file.hpp reads them and refuses a value outside its bounds). Two calibrations:
//   physical  the robot in the lab: 0.44 m/s, 18 deg/s open loop in the steering posture
//   lms       the paper's LMS Virtual.Lab model: 1.40 m/s, 22 deg/s, high skid resistance
// The wheel motors' no-load rate and stall torque are not in the file: derive_drive_limits()
// solves them from the open-loop targets with the model's own steady-state equations, so the
// targets hold by construction (tests/host_sim/plant/plant_calibration_test.cpp checks by simulation).
#pragma once

#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "firmware/robot/robot_model.hpp"
#include "host_sim/plant/hydraulic_actuator.hpp"

namespace mht::sim {

struct LegActuatorParams {
    HydraulicParams hydraulic;  // hips and knees: the same cylinders
    double hip_min_rad, hip_max_rad;
    double knee_min_rad, knee_max_rad;
};

// Hydraulic wheel motor: the valve meters the flow, the motor turns at the flow's rate less
// the load's effect (hydraulic_actuator.hpp); the wheel has inertia and meets the ground.
struct WheelDriveParams {
    HydraulicParams hydraulic;  // no_load_rate_radps and stall_torque_nm derived
    double inertia_kgm2;        // wheel + motor, about its axle
};

// Wheel-ground contact (after Kozłowski & Pazderski 2004, Yu et al. 2010; see
// skid_steer_plant.hpp for the equations).
struct GroundParams {
    double mu_long;               // longitudinal friction coefficient
    double long_slip_scale_mps;   // slip speed at which sliding traction gains 71% of the rest
    double static_share;          // share of mu N the tread holds without sliding
    double tread_stiffness_per_m; // LuGre sigma0: tread force per N of load per m deflected
    double tread_damping_s_per_m; // LuGre sigma1: per N of load per m/s of deflection rate
    double mu_turn;               // lateral (skid) friction coefficient
    double turn_slide_scale_mps;  // lateral sliding speed at which skid friction is 71%
    double rolling_coeff;         // rolling resistance / normal load
    double rolling_scale_mps;     // smoothing of the rolling resistance's sign
};

// One entry of a calibration file, as read (for reports and the fit tool).
struct CalibrationEntry {
    std::string name, unit, meaning, source;
    double value, min, max;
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
    // Yaw the posture set-up leaves the robot with (the LMS model turned 3 deg while it
    // reconfigured, paper section IV.B); 0 on the robot. Applied over the set-up.
    double setup_yaw_rad = 0.0;
    // The controller conditions of this calibration's reference run, written to the firmware
    // as parameters before the run (the LMS simulation ran without dead-zones at its own
    // limits): parameter name -> value.
    std::map<std::string, double> controller_conditions;
    std::vector<CalibrationEntry> entries;  // the file as read
    std::string source_file;
};

// The smooth Coulomb sign used by the contact model: x / sqrt(1 + x^2) (slope 1 at 0, -> +-1;
// an algebraic sigmoid: as smooth as tanh at a fraction of its cost), and its inverse.
inline double smooth_sign(double x) { return x / std::sqrt(1.0 + x * x); }
inline double smooth_sign_inverse(double y) { return y / std::sqrt(1.0 - y * y); }

// Solves the wheel motors' no-load rate and stall torque from the targets (steering posture).
void derive_drive_limits(PlantCalibration& cal, const RobotGeometry& geometry);

PlantCalibration physical_calibration();
PlantCalibration lms_calibration();
// "physical", "lms" (built in) or a calibration FILE.json; nullopt for an unknown name.
// A bad file throws InputError (file, line, field).
std::optional<PlantCalibration> calibration_by_name(const std::string& name);
std::vector<std::string> builtin_calibration_names();

}  // namespace mht::sim
