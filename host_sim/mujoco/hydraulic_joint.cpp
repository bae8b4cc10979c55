#include "host_sim/mujoco/hydraulic_joint.hpp"

#include "host_sim/plant/illinois_root.hpp"

#include <algorithm>
#include <cmath>

namespace mht::mujoco {

namespace {

// The p in [-1, 1] at which p tau_stall = e + g qdot_oil(p) (hydraulic_joint.hpp), by regula
// falsi (Illinois); the residual rises strictly with p. Outside the relief's range: +-1.
double solve_pressure(const mht::sim::HydraulicParams& h, double opening, double e, double g) {
    const double tau = h.stall_torque_nm;
    auto residual = [&](double p) { return p * tau - e - g * mht::sim::hydraulic_rate(h, opening, p); };
    double a = -1.0, b = 1.0;
    double fa = residual(a), fb = residual(b);
    if (fb <= 0.0) return 1.0;
    if (fa >= 0.0) return -1.0;
    return mht::sim::illinois_root(residual, a, b, fa, fb, 1e-10 * tau);
}

}  // namespace

double HydraulicJoint::step(double volts, const mht::sim::HydraulicParams& h, const OilColumnParams& column, double q,
                            double qdot, double dt_s, double q_min, double q_max) {
    const double opening = spool_.advance(volts, h.valve, dt_s);
    const double k = column.stiffness_nm_per_rad, b = column.damping_nms;
    pressure_ = solve_pressure(h, opening, k * (q_oil_ - q) - b * qdot, k * dt_s + b);
    const double rate = mht::sim::hydraulic_rate(h, opening, pressure_);
    const double slack = h.stall_torque_nm / k;
    q_oil_ = std::clamp(std::clamp(q_oil_ + rate * dt_s, q_min, q_max), q - slack, q + slack);
    return q_oil_ + b / k * rate;
}

}  // namespace mht::mujoco
