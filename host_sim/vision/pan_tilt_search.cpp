#include "host_sim/vision/pan_tilt_search.hpp"

#include <algorithm>
#include <cmath>

namespace mht::vision {

double PanTiltSearch::look_angle(int index, const PanTiltLimits& limits) const {
    // 0, +1, -1, +2, -2 ... steps from the centre, skipping looks beyond the travel on one
    // side (they are the travel's end, already covered).
    const int k = (index + 1) / 2;
    const double side = index % 2 == 1 ? 1.0 : -1.0;
    return std::clamp(centre_deg_ + side * k * config_.step_deg, limits.pan_min_deg, limits.pan_max_deg);
}

bool PanTiltSearch::update(bool locked, double dt_s, PanTiltUnit& unit) {
    if (locked) {
        ever_locked_ = true;
        searching_ = false;
        unlocked_s_ = 0;
        centre_deg_ = unit.pan_deg();
        return false;
    }
    unlocked_s_ += dt_s;
    if (!searching_) {
        if (ever_locked_ && unlocked_s_ < config_.search_after_s) return false;
        searching_ = true;
        index_ = 0;
        looks_ = 0;
        dwelt_s_ = 0;
    }
    const PanTiltLimits& limits = unit.limits();
    // The number of looks that covers the travel on both sides; then the pattern repeats.
    const double reach = std::max(limits.pan_max_deg - centre_deg_, centre_deg_ - limits.pan_min_deg);
    const int per_round = 2 * static_cast<int>(std::ceil(reach / config_.step_deg)) + 1;
    const double target = look_angle(index_, limits);
    const double error = target - unit.pan_deg();
    if (std::abs(error) <= config_.arrived_deg && std::abs(unit.pan_rate_dps()) < 5.0) {
        unit.command_rates(0, -config_.slew_gain_per_s * unit.tilt_deg());
        dwelt_s_ += dt_s;
        if (dwelt_s_ >= config_.dwell_s) {
            index_ = (index_ + 1) % per_round;
            ++looks_;
            dwelt_s_ = 0;
        }
    } else {
        unit.command_rates(config_.slew_gain_per_s * error, -config_.slew_gain_per_s * unit.tilt_deg());
    }
    return true;
}

}  // namespace mht::vision
