// Longitudinal tyre force with pre-sliding: a LuGre bristle model (Canudas de Wit, Olsson,
// Åström & Lischinsky, "A new model for control of systems with friction", IEEE TAC 40(3),
// 1995), per unit normal load:
//   dz/dt = v - sigma0 |v| z / g(v),   F / N = sigma0 z + sigma1 dz/dt
// with v the contact's slip speed, z the tread's deflection and g the sliding friction curve
//   g(v) = mu (s + (1 - s) |S(v / v_slip)|),  S(x) = x / sqrt(1 + x^2),
// s the share of mu available at zero slip. At steady sliding F = N g(v) sign(v); below
// s mu N the tread deflects and does not slide, so a braked wheel holds the robot on a slope
// (a purely viscous slip curve lets it slide at any load: 11 mm/s on the 10 deg ramp).
// z is advanced implicitly (stable at any step: the tread is stiff).
#pragma once

#include <cmath>

#include "host_sim/plant/calibration.hpp"

namespace mht::sim {

// g(v) / mu at slip speed v.
inline double sliding_share(const GroundParams& gp, double slip_mps) {
    return gp.static_share + (1.0 - gp.static_share) * std::abs(smooth_sign(slip_mps / gp.long_slip_scale_mps));
}

struct TreadStep {
    double deflection_m;  // z after the step
    double force_n;       // on the wheel, along the ground, forward positive
};

inline TreadStep step_tread(const GroundParams& gp, double normal_n, double deflection_m, double slip_mps, double dt) {
    const double g = gp.mu_long * sliding_share(gp, slip_mps);
    const double sigma0 = gp.tread_stiffness_per_m;
    // Ground pushes the wheel against the slip: a wheel spinning forward (slip > 0) is driven
    // backwards at the contact, so the chassis is pushed forward (traction > 0).
    const double z = (deflection_m + dt * slip_mps) / (1.0 + dt * sigma0 * std::abs(slip_mps) / g);
    const double z_rate = (z - deflection_m) / dt;
    return {z, normal_n * (sigma0 * z + gp.tread_damping_s_per_m * z_rate)};
}

}  // namespace mht::sim
