#include "host_sim/mujoco/mujoco_drive_fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "host_sim/mujoco/mujoco_plant.hpp"

namespace mht::mujoco {

namespace {

// Everything the fit's result depends on, as text (the cache's key).
std::string fit_key(const MujocoCalibration& c, const RobotGeometry& g) {
    std::vector<double> v = {g.wheel_radius_m, g.half_track_m, g.hip_x_m, g.hip_y_m, g.thigh_m, g.shank_m, g.mass_kg,
                             c.base.target_speed_mps, c.base.target_turn_rate_radps, c.base.mass_kg,
                             c.wheel_drive.valve.rail_v, c.wheel_drive.valve.dead_band_v, c.wheel_drive.valve.bandwidth_hz,
                             c.wheel_drive.leak_rate_radps, c.wheel_drive.stall_torque_nm, c.wheel_drive.no_load_rate_radps,
                             c.base.wheel.inertia_kgm2, c.columns.leg.stiffness_nm_per_rad, c.columns.leg.damping_nms,
                             c.columns.wheel.stiffness_nm_per_rad, c.columns.wheel.damping_nms, c.columns.leg_armature_kgm2,
                             c.masses.thigh_kg, c.masses.shank_kg, c.masses.wheel_kg, c.contact.slide_friction,
                             c.contact.torsional_friction_m, c.contact.rolling_torque_nm, c.contact.impratio,
                             c.contact.solref_timeconst_s, c.contact.solref_dampratio, c.contact.solimp[0],
                             c.contact.solimp[1], c.contact.solimp[2], c.timestep_s};
    for (const auto& e : c.base.entries) v.push_back(e.value);  // the legs, valves, limits of the file
    std::string key = std::to_string(static_cast<int>(c.contact.tyre)) + " " + std::to_string(c.contact.condim) + " " +
                      std::to_string(c.contact.noslip_iterations) + " " + std::to_string(c.contact.slip_dependent_lateral);
    char b[32];
    for (double x : v) {
        std::snprintf(b, sizeof b, " %.17g", x);
        key += b;
    }
    return key;
}

}  // namespace

double mujoco_open_loop_turn_rate(const MujocoCalibration& cal, const RobotGeometry& g) {
    MujocoCalibration trial = cal;
    trial.settle_s = 0.5;
    MujocoPlant plant(trial, g, mht::sim::TerrainProfile::flat(), kSteeringPosture);
    const double volts = cal.base.wheel.hydraulic.valve.rail_v;
    mht::sim::JointArray v{};
    for (int leg = 0; leg < kLegCount; ++leg)
        v[static_cast<size_t>(3 * leg + 2)] = is_left(static_cast<Leg>(leg)) ? -volts : volts;
    plant.set_voltages(v);
    for (int k = 0; k < 100; ++k) plant.advance(0.01);
    const double h0 = plant.state().heading_rad, t0 = plant.state().time_s;
    for (int k = 0; k < 100; ++k) plant.advance(0.01);
    return std::remainder(plant.state().heading_rad - h0, 2.0 * M_PI) / (plant.state().time_s - t0);
}

mht::sim::HydraulicParams fit_mujoco_drive(const MujocoCalibration& cal, const RobotGeometry& g) {
    static std::map<std::string, mht::sim::HydraulicParams> cache;  // one fit per calibration per process
    const std::string key = fit_key(cal, g);
    if (const auto it = cache.find(key); it != cache.end()) return it->second;

    const double target = cal.base.target_turn_rate_radps;
    MujocoCalibration trial = cal;
    auto turn_at = [&](double stall) {
        trial.wheel_drive.stall_torque_nm = stall;
        trial.wheel_drive.no_load_rate_radps =
            mujoco_no_load_rate(trial.wheel_drive, cal.base.target_speed_mps, cal.contact.rolling_torque_nm, g);
        return mujoco_open_loop_turn_rate(trial, g) - target;
    };
    // Secant from the Coulomb solution; the turn rate rises with the stall torque.
    double a = cal.wheel_drive.stall_torque_nm, fa = turn_at(a);
    double b = a * (fa < 0.0 ? 1.2 : 0.9), fb = turn_at(b);
    for (int i = 0; i < 12 && std::abs(fb) > kTurnFitTolerance * target; ++i) {
        if (fb == fa) break;
        const double next = std::clamp(b - fb * (b - a) / (fb - fa), 0.5 * b, 2.0 * b);
        a = b;
        fa = fb;
        b = next;
        fb = turn_at(b);
    }
    if (!(std::abs(fb) <= kTurnFitTolerance * target)) {
        char what[200];
        std::snprintf(what, sizeof what,
                      "calibration %s: no wheel-drive stall torque turns the MuJoCo robot in place at %.1f deg/s "
                      "(the target; %.1f deg/s at %.1f N m)",
                      cal.base.name.c_str(), target * 180.0 / M_PI, (fb + target) * 180.0 / M_PI, b);
        throw MujocoError(what);
    }
    turn_at(b);
    cache.emplace(key, trial.wheel_drive);
    return trial.wheel_drive;
}

}  // namespace mht::mujoco
