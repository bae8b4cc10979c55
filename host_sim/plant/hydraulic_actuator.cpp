#include "host_sim/plant/hydraulic_actuator.hpp"

#include <algorithm>
#include <cmath>

namespace mht::sim {

namespace {
constexpr double kTwoPi = 6.283185307179586;
}  // namespace

double valve_command(double volts, const ValveParams& valve) {
    const double magnitude = std::abs(volts);
    if (!(magnitude > valve.dead_band_v)) return 0.0;  // also catches NaN
    const double open = std::min(1.0, (magnitude - valve.dead_band_v) / (valve.rail_v - valve.dead_band_v));
    return volts < 0.0 ? -open : open;
}

double ValveSpool::advance(double volts, const ValveParams& valve, double dt_s) {
    // The lag's discrete factor depends only on dt and the bandwidth.
    if (dt_s != alpha_dt_ || valve.bandwidth_hz != alpha_bw_) {
        alpha_dt_ = dt_s;
        alpha_bw_ = valve.bandwidth_hz;
        alpha_ = 1.0 - std::exp(-dt_s * kTwoPi * valve.bandwidth_hz);
    }
    opening_ += alpha_ * (valve_command(volts, valve) - opening_);
    return opening_;
}

double hydraulic_rate(const HydraulicParams& h, double opening, double pressure) {
    const double p = std::clamp(pressure, -1.0, 1.0);
    const double x = std::clamp(opening, -1.0, 1.0);
    const double metering = x >= 0.0 ? 1.0 - p : 1.0 + p;  // 0..2
    return h.no_load_rate_radps * x * std::sqrt(metering) - h.leak_rate_radps * p;
}

double hydraulic_pressure_for_rate(const HydraulicParams& h, double opening, double rate_radps) {
    const double x = std::clamp(opening, -1.0, 1.0);
    // Odd symmetry: rate(-x, -p) = -rate(x, p).
    if (x < 0.0) return -hydraulic_pressure_for_rate(h, -x, -rate_radps);
    const double wl = h.leak_rate_radps;
    const double a = h.no_load_rate_radps * x;
    if (a <= 0.0) return wl > 0.0 ? std::clamp(-rate_radps / wl, -1.0, 1.0) : (rate_radps > 0.0 ? -1.0 : 1.0);
    // With s = sqrt(1 - p): rate = a s - wl (1 - s^2), a quadratic in s whose root >= 0 is
    // written in the form that stays accurate as wl -> 0.
    const double b = wl + rate_radps;
    if (b <= 0.0) return 1.0;  // slower than the stall creep: the load is at the relief
    const double s = 2.0 * b / (a + std::sqrt(a * a + 4.0 * wl * b));
    return std::clamp(1.0 - s * s, -1.0, 1.0);
}

}  // namespace mht::sim
