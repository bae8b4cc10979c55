// One substep of a hydraulic wheel drive against the ground, solved implicitly.
//
// The wheel's speed after the step and the motor's load pressure p must satisfy together
//   J (w_new - w_old) / dt = p tau_stall - tau_ext(w_new),   w_new = hydraulic_rate(x, p)
// with tau_ext the ground's reaction (traction times r_w plus rolling resistance), which grows
// with w_new. The residual falls strictly with p, so it has one root in the relief's range
// [-1, 1] (found by regula falsi, Illinois variant); if the load needs more than the relief
// allows, the relief caps the torque and the wheel is driven back by the excess.
// Implicit because a closed valve is a brake of stiffness tau_stall / w_leak (~10^3 N m s):
// an explicit step at 1 kHz would be unstable by four orders of magnitude.
#pragma once

#include <cmath>

#include "host_sim/plant/hydraulic_actuator.hpp"
#include "host_sim/plant/illinois_root.hpp"

namespace mht::sim {

struct WheelDriveStep {
    double rate_radps;  // after the step
    double pressure;    // normalised load pressure, -1..1
};

// tau_ext(w): the ground's reaction torque on the wheel at wheel rate w.
template <class ExternalTorque>
WheelDriveStep step_wheel_drive(const HydraulicParams& h, double opening, double rate_old, double inertia,
                                double dt, const ExternalTorque& tau_ext) {
    const double tau_stall = h.stall_torque_nm;
    auto residual = [&](double p) {
        const double w = hydraulic_rate(h, opening, p);
        return inertia * (w - rate_old) / dt - p * tau_stall + tau_ext(w);
    };
    double a = -1.0, b = 1.0;
    double fa = residual(a), fb = residual(b);
    if (fb >= 0.0 || fa <= 0.0) {
        // Relief: the torque is capped; the excess load drives the wheel (explicit: at a
        // constant torque the step is not stiff).
        const double p = fb >= 0.0 ? 1.0 : -1.0;
        return {rate_old + dt * (p * tau_stall - tau_ext(rate_old)) / inertia, p};
    }
    const double p = illinois_root(residual, a, b, fa, fb, 1e-10 * tau_stall);
    return {hydraulic_rate(h, opening, p), p};
}

}  // namespace mht::sim
