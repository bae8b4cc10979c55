#include "host_sim/mujoco/mujoco_calibration.hpp"

#include <cmath>

#include "firmware/robot/conventions.hpp"

namespace mht::mujoco {

MujocoCalibration mujoco_calibration(const mht::sim::PlantCalibration& base, const RobotGeometry& g) {
    MujocoCalibration c;
    c.base = base;
    c.contact.slide_friction = base.ground.mu_long;
    // The kinematic plant's rolling torque, r_w * coeff * N, at the nominal load.
    const double normal = base.mass_kg * 9.81 / kLegCount;
    c.contact.rolling_torque_nm = g.wheel_radius_m * base.ground.rolling_coeff * normal;
    // Straight, steady, flat: the drive only overcomes rolling resistance and droops by
    // torque / stiffness, so the no-load rate that gives the target speed is (as in
    // derive_drive_limits) v / r + rolling torque / stiffness.
    c.wheel.max_rate_radps =
        base.target_speed_mps / g.wheel_radius_m + c.contact.rolling_torque_nm / c.wheel.stiffness_nms;
    // Relief torque: the one drive figure the kinematic calibration cannot lend. Its
    // torque_limit_nm was solved for its own smooth skid model (mu_turn 0.5); with Coulomb
    // friction at mu, a skid-steer turn (spot or while rolling, at any rate) needs each wheel
    // to push r mu N x / sqrt(x^2 + c^2) (x = half the wheel separation: the slip direction
    // that balances the yaw moment), 4.9 Nm in the steering posture and 6.7 Nm in the ramp
    // posture at mu 0.8, above its 3.7 Nm. Sized with a 1.5 margin for the ramp posture, so the
    // robot can skid-steer in both postures, as the real MHT does.
    const double x_ramp = 0.5 * kRampPosture.wheel_separation_m;
    const double turn_torque = g.wheel_radius_m * c.contact.slide_friction * normal * x_ramp /
                                   std::hypot(x_ramp, g.half_track_m) +
                               c.contact.rolling_torque_nm;
    c.wheel.torque_limit_nm = kReliefMargin * turn_torque;
    return c;
}

}  // namespace mht::mujoco
