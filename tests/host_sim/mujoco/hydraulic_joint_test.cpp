// The MuJoCo plant's hydraulic joint (host_sim/mujoco/hydraulic_joint.hpp) on a lone inertia
// with a constant load, stepped as MuJoCo steps its actuator (force = k ctrl - k q - b qdot,
// clamped at the relief): in steady state the joint turns at the orifice law's rate for its load
// (hydraulic_actuator.hpp) whatever the oil column, a closed valve creeps at the leakage rate,
// and a load beyond the stall torque drives the joint back through the relief.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "host_sim/mujoco/hydraulic_joint.hpp"

namespace {

using mht::mujoco::HydraulicJoint;
using mht::mujoco::OilColumnParams;
using mht::sim::HydraulicParams;

// A wheel motor of the physical calibration's size (mujoco_calibration.hpp's wheel column).
const HydraulicParams kMotor{{12.0, 0.3, 5.0}, 4.465, 6.8, 0.005};
const OilColumnParams kColumn{500.0, 12.0};
constexpr double kInertia = 0.15;  // wheel + a quarter of the robot at the rim, kg m^2
constexpr double kDt = 0.001;

struct JointRun {
    double rate_radps;  // mean over the last second
    double pressure;
    double max_torque_nm;
};

// `load_nm` acts on the joint against positive motion (the actuator must deliver +load to hold).
JointRun drive(double volts, double load_nm, double seconds) {
    HydraulicJoint joint;
    joint.reset(0.0);
    double q = 0.0, qdot = 0.0, max_torque = 0.0, rate_sum = 0.0;
    const int steps = static_cast<int>(std::lround(seconds / kDt));
    const int window = static_cast<int>(std::lround(1.0 / kDt));
    for (int i = 0; i < steps; ++i) {
        const double ctrl = joint.step(volts, kMotor, kColumn, q, qdot, kDt);
        const double torque = std::clamp(kColumn.stiffness_nm_per_rad * (ctrl - q) - kColumn.damping_nms * qdot,
                                         -kMotor.stall_torque_nm, kMotor.stall_torque_nm);
        max_torque = std::max(max_torque, std::abs(torque));
        qdot += kDt * (torque - load_nm) / kInertia;  // semi-implicit Euler
        q += kDt * qdot;
        if (i >= steps - window) rate_sum += qdot;
    }
    return {rate_sum / window, joint.pressure(), max_torque};
}

TEST(HydraulicJoint, TurnsAtTheOrificeLawsRateForItsLoad) {
    for (const double share : {0.0, 0.5, 0.9, -0.5}) {  // resisting, and (negative) aiding loads
        const JointRun r = drive(12.0, share * kMotor.stall_torque_nm, 4.0);
        const double expected = mht::sim::hydraulic_rate(kMotor, 1.0, share);
        EXPECT_NEAR(r.rate_radps, expected, 1e-3 * kMotor.no_load_rate_radps) << "load share " << share;
        EXPECT_NEAR(r.pressure, share, 1e-3) << "load share " << share;
    }
}

TEST(HydraulicJoint, AClosedValveHoldsAndCreepsAtTheLeakageRate) {
    const JointRun r = drive(0.0, 0.5 * kMotor.stall_torque_nm, 4.0);
    EXPECT_NEAR(r.rate_radps, -0.5 * kMotor.leak_rate_radps, 0.01 * kMotor.leak_rate_radps);
    // Inside the dead-band the valve is closed too.
    const JointRun db = drive(0.25, 0.5 * kMotor.stall_torque_nm, 4.0);
    EXPECT_NEAR(db.rate_radps, -0.5 * kMotor.leak_rate_radps, 0.01 * kMotor.leak_rate_radps);
}

TEST(HydraulicJoint, ALoadBeyondStallDrivesTheJointBackThroughTheRelief) {
    const JointRun r = drive(12.0, 1.5 * kMotor.stall_torque_nm, 2.0);
    EXPECT_LE(r.max_torque_nm, kMotor.stall_torque_nm);
    EXPECT_NEAR(r.pressure, 1.0, 1e-9);
    // The excess 0.5 stall torque accelerates the inertia backwards: ~ -0.5 tau_stall / J t.
    EXPECT_LT(r.rate_radps, -0.5 * 0.5 * kMotor.stall_torque_nm / kInertia);
}

}  // namespace
