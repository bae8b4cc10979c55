// Shared by the MuJoCo plant tests: open-loop drives of either plant and their averages.
#pragma once

#include <cmath>

#include "host_sim/mujoco/mujoco_plant.hpp"
#include "host_sim/plant/skid_steer_plant.hpp"

namespace mht::mujoco::testing {

using mht::sim::JointArray;
using mht::sim::Plant;

inline constexpr double kFullVolts = 12.0;
inline constexpr double kRadToDeg = 180.0 / M_PI;

// Wheel voltages: left side, right side; hips and knees closed.
inline JointArray wheel_volts(double left, double right) {
    JointArray v{};
    for (int leg = 0; leg < kLegCount; ++leg)
        v[static_cast<size_t>(3 * leg + 2)] = is_left(static_cast<Leg>(leg)) ? left : right;
    return v;
}

// Means over a window of an open-loop run: speed, yaw rate, and the paper's eq. 2 applied to
// the measured wheel rolling rates (omega = r_w (w_r - w_l) / (2c)).
struct OpenLoopMeans {
    double v_mps = 0.0;
    double omega_radps = 0.0;
    double eq2_omega_radps = 0.0;
    double turn_ratio() const { return omega_radps / eq2_omega_radps; }
};

// Runs `plant` with `volts` for settle_s, then averages over measure_s (10 ms ticks).
template <class AnyPlant>  // MujocoPlant or SkidSteerPlant
OpenLoopMeans run_open_loop(AnyPlant& plant, const JointArray& volts, double settle_s, double measure_s) {
    const RobotGeometry& g = kDefaultGeometry;
    plant.set_voltages(volts);
    const double tick = 0.01;
    for (int k = 0; k < static_cast<int>(std::lround(settle_s / tick)); ++k) plant.advance(tick);
    OpenLoopMeans m;
    const int n = static_cast<int>(std::lround(measure_s / tick));
    for (int k = 0; k < n; ++k) {
        plant.advance(tick);
        const mht::sim::PlantState& s = plant.state();
        // Rolling rate of a wheel relative to the chassis (conventions.hpp).
        auto roll = [&](int leg) {
            const size_t b = static_cast<size_t>(3 * leg);
            return s.qdot[b + 2] - s.qdot[b] - s.qdot[b + 1];
        };
        const double w_l = 0.5 * (roll(0) + roll(2)), w_r = 0.5 * (roll(1) + roll(3));
        m.v_mps += s.v_mps / n;
        m.omega_radps += s.omega_radps / n;
        m.eq2_omega_radps += g.wheel_radius_m * (w_r - w_l) / (2.0 * g.half_track_m) / n;
    }
    return m;
}

}  // namespace mht::mujoco::testing
