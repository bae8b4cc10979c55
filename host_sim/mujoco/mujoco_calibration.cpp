#include "host_sim/mujoco/mujoco_calibration.hpp"

#include <cmath>

#include "firmware/robot/conventions.hpp"
#include "host_sim/mujoco/mujoco_drive_fit.hpp"
#include "host_sim/mujoco/mujoco_errors.hpp"

namespace mht::mujoco {

namespace {
constexpr double kGravity = 9.81;
}  // namespace

mht::sim::HydraulicParams mujoco_drive_limits(const mht::sim::PlantCalibration& base, const ContactParams& contact,
                                              const RobotGeometry& g) {
    mht::sim::HydraulicParams h = base.wheel.hydraulic;  // valve and leakage from the file
    const double normal = base.mass_kg * kGravity / kLegCount;
    const double r = g.wheel_radius_m;
    const double c = g.half_track_m;
    const double x = 0.5 * kSteeringPosture.wheel_separation_m;
    const double mu = contact.slide_friction;

    // Straight, steady, flat, full opening: the motor only turns against the rolling
    // resistance (the wheel joint's frictionloss), the ground needs no traction.
    const double v = base.target_speed_mps;
    const double rolling = contact.rolling_torque_nm;

    // Turning in place at w with Coulomb friction (MuJoCo's elliptic cone): every tyre slides
    // at mu N against its slip velocity, whose lateral part is w x (the chassis' rotation) and
    // whose longitudinal part is r spin - w c. The yaw moment balances when the longitudinal
    // share of each force is x / sqrt(x^2 + c^2) (c F_long = x F_lat), i.e. when the slip
    // points along (x, c): longitudinal slip w x^2 / c. So each motor turns at
    // w (c^2 + x^2) / (c r) against r mu N x / sqrt(x^2 + c^2) plus the rolling resistance,
    // whatever the rate. (MuJoCo's soft contact slips more: fit_mujoco_drive() starts here.)
    const double w = base.target_turn_rate_radps;
    const double turn_rate = w * (c * c + x * x) / (c * r);
    const double turn_torque = r * mu * normal * x / std::hypot(x, c) + rolling;

    // Two equations in w_0 and tau_stall, as derive_drive_limits solves them for the
    // kinematic plant's tread:
    //   v / r      = w_0 sqrt(1 - p_roll) - w_leak p_roll,  p_roll = rolling / tau_stall
    //   turn_rate  = w_0 sqrt(1 - p_turn) - w_leak p_turn,  p_turn = turn_torque / tau_stall
    h.stall_torque_nm = 1.5 * turn_torque;
    for (int i = 0; i < 100; ++i) {
        h.no_load_rate_radps = mujoco_no_load_rate(h, v, rolling, g);
        const double p_turn = mht::sim::hydraulic_pressure_for_rate(h, 1.0, turn_rate);
        if (!(p_turn > 0.0 && p_turn < 1.0))
            throw MujocoError("calibration " + base.name + ": the turn target needs no load or more than stall on MuJoCo");
        const double next = turn_torque / p_turn;
        if (std::abs(next - h.stall_torque_nm) < 1e-12 * next) break;
        h.stall_torque_nm = next;
    }
    return h;
}

double mujoco_no_load_rate(const mht::sim::HydraulicParams& h, double speed_mps, double rolling_torque_nm,
                           const RobotGeometry& g) {
    const double p_roll = rolling_torque_nm / h.stall_torque_nm;
    return (speed_mps / g.wheel_radius_m + h.leak_rate_radps * p_roll) / std::sqrt(1.0 - p_roll);
}

MujocoCalibration mujoco_calibration(const mht::sim::PlantCalibration& base, const RobotGeometry& g) {
    MujocoCalibration c;
    c.base = base;
    c.contact.slide_friction = base.ground.mu_long;
    // The kinematic plant's rolling torque, r_w * coeff * N, at the nominal load.
    c.contact.rolling_torque_nm = g.wheel_radius_m * base.ground.rolling_coeff * base.mass_kg * kGravity / kLegCount;
    c.wheel_drive = mujoco_drive_limits(base, c.contact, g);
    c.wheel_drive = fit_mujoco_drive(c, g);
    return c;
}

}  // namespace mht::mujoco
