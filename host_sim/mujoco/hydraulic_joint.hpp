// One electro-hydraulic joint of the MuJoCo plant: the kinematic plant's valve and orifice law
// (host_sim/plant/hydraulic_actuator.hpp) driving a MuJoCo position actuator through the oil
// column between the valve and the joint.
//
// The valve meters a flow; divided by the displacement it is the rate the oil moves the
// actuator at, qdot_oil = hydraulic_rate(x, p), with p the load pressure: the torque the
// actuator delivers over its stall torque (p = tau / tau_stall). The oil's position q_oil
// integrates that rate, and the trapped oil column between it and the joint is a spring (the
// oil's bulk modulus over the trapped volume, times the displacement squared):
//   tau = k (q_oil - q) + b (qdot_oil - qdot),  |tau| <= tau_stall (cross-port relief)
// which is the classic valve-controlled actuator (Merritt ch. 6: the load pressure rises with
// the flow into the column and falls with the joint's motion out of it). In steady state
// qdot = qdot_oil, so the orifice law alone sets the rate for the load; b damps the column's
// resonance where the valve's own flow-pressure slope does not (a closed valve). A closed valve
// (x = 0) passes only the leakage, -w_leak p: the joint holds and creeps at the leakage rate.
//
// The pressure of a step is the one the step delivers: tau and qdot_oil depend on each other
// (through the orifice law, and through b at once), so p solves
//   p tau_stall = k (q_oil + dt qdot_oil(p) - q) + b (qdot_oil(p) - qdot)
// for the joint's q and qdot at the start of the step (the state MuJoCo computes the actuator
// force from). The right side falls as p rises, so the root is unique; taking p from the last
// step's force instead is unstable once b w_0 / (2 tau_stall) > 1. q_oil stops at the joint's
// range and never runs further from q than the relief deflection tau_stall / k (beyond it the
// relief valve spills the flow). MuJoCo realises tau as the actuator force k ctrl - k q - b qdot
// with ctrl = q_oil + b / k qdot_oil.
#pragma once

#include <limits>

#include "host_sim/plant/hydraulic_actuator.hpp"

namespace mht::mujoco {

// The oil column of one kind of joint (MuJoCo-only: the kinematic plant has no compliance).
struct OilColumnParams {
    double stiffness_nm_per_rad;  // k
    double damping_nms;           // b
};

class HydraulicJoint {
public:
    // Starts with the oil column relaxed at angle q.
    void reset(double q) { q_oil_ = q; }

    // Advances the spool and the oil by dt for `volts`, given the joint's angle and rate at the
    // start of the step; returns MuJoCo's ctrl for this step.
    double step(double volts, const mht::sim::HydraulicParams& h, const OilColumnParams& column, double q,
                double qdot, double dt_s, double q_min = -std::numeric_limits<double>::infinity(),
                double q_max = std::numeric_limits<double>::infinity());

    double opening() const { return spool_.opening(); }
    double pressure() const { return pressure_; }  // the load pressure of the last step
    double oil_position() const { return q_oil_; }

private:
    mht::sim::ValveSpool spool_;
    double q_oil_ = 0.0;
    double pressure_ = 0.0;
};

}  // namespace mht::mujoco
