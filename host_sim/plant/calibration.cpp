#include "host_sim/plant/calibration.hpp"

#include <cmath>
#include <stdexcept>

#include "host_sim/plant/calibration_file.hpp"
#include "host_sim/plant/hydraulic_actuator.hpp"
#include "host_sim/scenario/input_error.hpp"

namespace mht::sim {

namespace {
constexpr double kGravity = 9.81;
}  // namespace

void derive_drive_limits(PlantCalibration& cal, const RobotGeometry& g) {
    const GroundParams& gp = cal.ground;
    HydraulicParams& h = cal.wheel.hydraulic;
    const double normal = cal.mass_kg * kGravity / 4.0;  // equal load on the four wheels
    const double r = g.wheel_radius_m;
    const double c = g.half_track_m;
    const double half_sep = 0.5 * kSteeringPosture.wheel_separation_m;

    // Straight, steady, flat, full opening: the chassis needs no traction; the motor only
    // overcomes the rolling resistance, which costs it a little flow (orifice law).
    const double v = cal.target_speed_mps;
    const double rolling_torque = r * gp.rolling_coeff * normal * smooth_sign(v / gp.rolling_scale_mps);

    // Turning in place, steady, full opposite openings: the four traction forces' moment
    // balances the turning resistance, and the motors turn at the surface speed plus slip.
    const double w = cal.target_turn_rate_radps;
    const double resist = 4.0 * gp.mu_turn * normal * half_sep * smooth_sign(w * half_sep / gp.turn_slide_scale_mps);
    const double traction = resist / (4.0 * c);
    if (traction >= gp.mu_long * normal)
        throw std::logic_error("calibration " + cal.name + ": turning needs more than mu N");
    // Steady sliding: traction = mu N g(slip) (tyre_traction.hpp); below the static share the
    // tread holds without sliding.
    const double share = traction / (gp.mu_long * normal);
    const double sliding = (share - gp.static_share) / (1.0 - gp.static_share);
    const double slip = sliding > 0.0 ? gp.long_slip_scale_mps * smooth_sign_inverse(sliding) : 0.0;
    const double surface_speed = c * w + slip;
    const double turn_torque =
        r * traction + r * gp.rolling_coeff * normal * smooth_sign(surface_speed / gp.rolling_scale_mps);

    // Two equations in w_0 and tau_stall:
    //   v / r         = w_0 sqrt(1 - p_roll) - w_leak p_roll,  p_roll = rolling_torque / tau_stall
    //   surface / r   = w_0 sqrt(1 - p_turn) - w_leak p_turn,  p_turn = turn_torque / tau_stall
    // Fixed point on tau_stall (p_roll is small, so it converges in a few rounds).
    h.stall_torque_nm = 1.5 * turn_torque;
    for (int i = 0; i < 50; ++i) {
        const double p_roll = rolling_torque / h.stall_torque_nm;
        h.no_load_rate_radps = (v / r + h.leak_rate_radps * p_roll) / std::sqrt(1.0 - p_roll);
        const double p_turn = hydraulic_pressure_for_rate(h, 1.0, surface_speed / r);
        if (!(p_turn > 0.0 && p_turn < 1.0))
            throw std::logic_error("calibration " + cal.name + ": the turn target needs no load or more than stall");
        const double next = turn_torque / p_turn;
        if (std::abs(next - h.stall_torque_nm) < 1e-12 * next) break;
        h.stall_torque_nm = next;
    }
}

std::optional<PlantCalibration> calibration_by_name(const std::string& name) {
    for (const BuiltinCalibration& b : builtin_calibrations())
        if (name == b.name) return parse_calibration(b.text, std::string("host_sim/plant/calibrations/") + b.name + ".json");
    const bool file = name.find('/') != std::string::npos ||
                      (name.size() > 5 && name.compare(name.size() - 5, 5, ".json") == 0);
    if (file) return load_calibration_file(name);
    return std::nullopt;
}

std::vector<std::string> builtin_calibration_names() {
    std::vector<std::string> names;
    for (const BuiltinCalibration& b : builtin_calibrations()) names.emplace_back(b.name);
    return names;
}

PlantCalibration physical_calibration() { return *calibration_by_name("physical"); }
PlantCalibration lms_calibration() { return *calibration_by_name("lms"); }

}  // namespace mht::sim
