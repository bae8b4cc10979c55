// The virtual MHT: a skid-steer chassis on hydraulic wheel-legs ("--plant kinematic").
//
// Horizontal motion is dynamic, posture is quasi-static:
//   * chassis: forward speed v and yaw rate omega (no lateral slip: the instantaneous centre of
//     rotation stays on the chassis' lateral axis, as for a symmetric skid-steer vehicle),
//       m dv/dt     = sum_i (F_i cos a_i - N_i sin a_i)
//       I_z domega/dt = sum_i (-y_i F_i cos a_i) - M_r
//     with N_i = m g cos(a_i) / 4 (equal loads), a_i the ground slope under wheel i;
//   * turning resistance (Kozłowski & Pazderski 2004, "Modeling and control of a 4-wheel
//     skid-steering mobile robot", Int. J. Appl. Math. Comput. Sci. 14(4); Yu, Chuy, Collins &
//     Hollis 2010, "Analysis and experimental verification for dynamic modeling of a
//     skid-steered wheeled vehicle", IEEE T-RO 26(2)): each wheel slides sideways at x_i omega
//     and lateral friction resists it,
//       M_r = sum_i mu_turn N_i |x_i| S(|x_i| omega / v_turn),
//     so the moment grows with the wheel separation (|x_i| = separation / 2); S(x) =
//     x / sqrt(1 + x^2) is the smooth Coulomb sign (Yu et al.'s shear-deformation model makes
//     friction grow continuously with slide speed at small speeds);
//   * traction: F_i from a LuGre tread (tyre_traction.hpp) driven by s_i = r_w spin_i -
//     v_i / cos(a_i), the longitudinal slip speed; sliding at mu_long N_i g(s_i), holding
//     without sliding below a static share of it, v_i = v - omega y_i + (leg-driven wheel-centre speed);
//   * joints (hydraulic_actuator.hpp): each joint's valve spool lags its dead-banded,
//     saturated voltage; the flow through it, less the load pressure's effect (orifice law)
//     and the actuator's leakage, is the joint rate. The load on a hip or knee is the torque
//     its wheel's contact force (N_i along the normal, F_i along the ground) exerts about it
//     (virtual work through the rim point's velocity); joint limits stop the joint;
//   * wheel drives: J_w d(qdot_w)/dt = tau_i - r_w F_i - tau_roll, tau_roll =
//     r_w mu_roll N_i S(r_w spin_i / v_roll), with the motor's torque tau_i = p_i tau_stall at
//     the load pressure p_i at which the valve's flow turns the wheel at qdot_w. Solved
//     implicitly per substep (a closed valve is a very stiff brake: it holds the wheel against
//     the slope and lets it creep at the leakage rate);
//   * height, pitch and roll: chassis_contact.hpp's four-contact fit, every advance().
// Semi-implicit Euler at a fixed substep (1 kHz by default; the fastest mode, wheel slip
// against the chassis, has a time constant of ~2 ms).
#pragma once

#include <array>

#include "firmware/robot/conventions.hpp"
#include "firmware/robot/robot_model.hpp"
#include "host_sim/plant/calibration.hpp"
#include "host_sim/plant/chassis_contact.hpp"
#include "host_sim/plant/terrain.hpp"

namespace mht::sim {

using JointArray = std::array<double, kJointCount>;

struct PlantState {
    double time_s = 0.0;
    double x_m = 0.0, y_m = 0.0, heading_rad = 0.0;  // chassis centre, world
    double v_mps = 0.0;          // forward speed, horizontal
    double omega_radps = 0.0;    // yaw rate
    double accel_mps2 = 0.0;     // dv/dt over the last substep
    ChassisAttitude attitude;
    double pitch_rate_radps = 0.0, roll_rate_radps = 0.0, height_rate_mps = 0.0;
    JointArray q{};      // joint angles (wheel: relative to its shank, unwrapped)
    JointArray qdot{};   // joint rates
    JointArray valve{};     // spool openings, -1..1
    JointArray pressure{};  // load pressure over supply pressure, -1..1 (torque / stall torque)
    std::array<double, kLegCount> wheel_slope_rad{};
    std::array<double, kLegCount> traction_n{};
    std::array<double, kLegCount> tread_deflection_m{};  // LuGre z (tyre_traction.hpp)
    std::array<double, kLegCount> drive_torque_nm{};
};

// What an IMU at the chassis centre would ideally measure.
struct ImuTruth {
    Vec3 gyro_radps;          // body rates about chassis x, y, z
    Vec3 specific_force_mps2;  // chassis frame; level and still: (0, 0, +g)
};

class SkidSteerPlant {
public:
    SkidSteerPlant(const PlantCalibration& calibration, const RobotGeometry& geometry,
                   TerrainProfile terrain, const PostureSpec& initial_posture,
                   double substep_s = 0.001);

    void set_voltages(const JointArray& volts) { volts_ = volts; }
    // Fault injection: joint j (0..11) jams from now on: rate 0, angle frozen (a jammed wheel
    // skids on the ground).
    void jam_joint(int joint) {
        if (joint >= 0 && joint < kJointCount) jammed_[static_cast<size_t>(joint)] = true;
    }
    // A prescribed yaw rate on top of the dynamics (the LMS reference model's set-up rotation,
    // calibration.hpp's setup_yaw_rad); 0 = none.
    void set_yaw_drift(double radps) { yaw_drift_radps_ = radps; }
    // Integrates dt seconds (split into substeps), then refits the chassis on the terrain.
    void advance(double dt_s);

    const PlantState& state() const { return state_; }
    const RobotGeometry& geometry() const { return geometry_; }
    const PlantCalibration& calibration() const { return calibration_; }
    const TerrainProfile& terrain() const { return terrain_; }

    // Wheel centres in the chassis frame, FL FR RL RR.
    std::array<Vec3, kLegCount> wheel_centres_chassis() const;
    // Posture as the controller defines it: height = mean vertical hip-to-wheel-centre
    // distance (levelled by the true attitude) + r_w; separation = mean front x - mean rear x.
    double posture_height_m() const;
    double wheel_separation_m() const;
    ImuTruth imu_truth() const;

private:
    void substep(double dt);
    void refit(double dt);

    PlantCalibration calibration_;
    RobotGeometry geometry_;
    TerrainProfile terrain_;
    double substep_s_;
    PlantState state_;
    JointArray volts_{};
    std::array<bool, kJointCount> jammed_{};
    std::array<ValveSpool, kJointCount> spools_{};
    // Cached per refit / per substep: trigonometry the substep would otherwise repeat.
    std::array<double, kLegCount> slope_cos_{1.0, 1.0, 1.0, 1.0};
    std::array<double, kLegCount> slope_sin_{};
    double heading_cos_ = 1.0, heading_sin_ = 0.0;
    std::array<std::array<double, 4>, kLegCount> leg_trig_{};  // sin, cos of hip and hip+knee
    double yaw_drift_radps_ = 0.0;
};

}  // namespace mht::sim
