#include "host_sim/vision/range_calibration.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "host_sim/vision/input_error.hpp"

namespace mht::vision {

double pinhole_distance(double ball_radius_m, double fx, double radius_px) {
    const double ratio = fx / radius_px;
    return ball_radius_m * std::sqrt(1.0 + ratio * ratio);
}

double RangeCalibration::distance(double radius_px) const {
    double sum = 0, inverse_power = 1;
    for (double c : coefficients) {
        sum += c * inverse_power;
        inverse_power /= radius_px;
    }
    return sum;
}

RangeCalibration load_range_calibration(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError("cannot read calibration file '" + path + "'");
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        throw InputError(path + ": not valid JSON: " + e.what());
    }
    if (!j.is_object() || !j.contains("coefficients") || !j["coefficients"].is_array() ||
        j["coefficients"].empty()) {
        throw InputError(path + ": missing field 'coefficients' (array of numbers)");
    }
    if (j.value("model", std::string("inverse_radius_polynomial")) != "inverse_radius_polynomial") {
        throw InputError(path + ": field 'model' must be \"inverse_radius_polynomial\"");
    }
    RangeCalibration c;
    for (const auto& value : j["coefficients"]) {
        if (!value.is_number()) throw InputError(path + ": field 'coefficients' holds a non-number");
        c.coefficients.push_back(value.get<double>());
    }
    c.radius_min_px = j.value("radius_min_px", 0.0);
    c.radius_max_px = j.value("radius_max_px", 0.0);
    c.fx = j.value("fx", 0.0);
    c.rms_residual_m = j.value("rms_residual_m", 0.0);
    c.max_abs_residual_m = j.value("max_abs_residual_m", 0.0);
    c.max_abs_residual_percent = j.value("max_abs_residual_percent", 0.0);
    c.points = j.value("points", 0);
    check_range_calibration(c, path);
    return c;
}

void check_range_calibration(const RangeCalibration& c, const std::string& source) {
    if (!(std::isfinite(c.radius_min_px) && c.radius_min_px > 0 && std::isfinite(c.radius_max_px) &&
          c.radius_max_px > c.radius_min_px))
        throw InputError(source + ": fields 'radius_min_px' < 'radius_max_px' must give the calibrated span, px > 0");
    for (double k : c.coefficients)
        if (!std::isfinite(k)) throw InputError(source + ": field 'coefficients' holds a non-finite number");
    // A range must shrink as the ball looks bigger, and stay positive, everywhere in the span.
    constexpr int kSamples = 64;
    double previous = 0;
    for (int i = 0; i <= kSamples; ++i) {
        const double r = c.radius_min_px + (c.radius_max_px - c.radius_min_px) * i / kSamples;
        const double range = c.distance(r);
        char b[200];
        if (!(range > 0)) {
            std::snprintf(b, sizeof b, ": range %.4g m at radius %.4g px: a range must be positive over the span", range, r);
            throw InputError(source + b);
        }
        if (i > 0 && !(range < previous)) {
            std::snprintf(b, sizeof b, ": range %.4g m at radius %.4g px is not below %.4g m at a smaller radius: "
                                       "the range must decrease with radius over the span", range, r, previous);
            throw InputError(source + b);
        }
        previous = range;
    }
}

void save_range_calibration(const RangeCalibration& c, const std::string& path) {
    nlohmann::json j{
        {"model", "inverse_radius_polynomial"},
        {"formula", "range_m = sum_k coefficients[k] / radius_px^k"},
        {"radius", "on-axis-equivalent apparent radius fx*tan(angular radius), pixels"},
        {"coefficients", c.coefficients},
        {"radius_min_px", c.radius_min_px},
        {"radius_max_px", c.radius_max_px},
        {"fx", c.fx},
        {"points", c.points},
        {"rms_residual_m", c.rms_residual_m},
        {"max_abs_residual_m", c.max_abs_residual_m},
        {"max_abs_residual_percent", c.max_abs_residual_percent}};
    std::ofstream out(path);
    if (!out) throw InputError("cannot write calibration file '" + path + "'");
    out << j.dump(2) << "\n";
}

}  // namespace mht::vision
