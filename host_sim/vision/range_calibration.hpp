// Range from the ball's apparent radius.
//
// The radius r is the on-axis-equivalent apparent radius in pixels, r = fx * tan(alpha), where
// alpha is the ball's angular radius measured by the edge fit (so it does not grow when the
// ball is off-axis). The result is the line-of-sight distance from the camera to the ball's
// centre; the tracker turns it into a horizontal range with the elevation.
//
// Calibration model: range = c0 + c1 / r + c2 / r^2 (+ ... up to c3 / r^3), fitted from
// (range, radius) pairs. Why a low-order polynomial in 1/r:
//   - an ideal pinhole sees a sphere of radius R at distance D with tan(alpha) = R / sqrt(D^2 -
//     R^2), i.e. D = R sqrt(1 + (fx / r)^2) = fx R / r + R r / (2 fx) + ...: c1 = fx R;
//   - a constant offset c0 absorbs where the calibration ranges were measured from (tape
//     measure to the robot's front, not the optical centre);
//   - a constant bias d in the measured radius (edge threshold, blur, the ball's seam)
//     gives fx R / (r - d) = fx R / r + fx R d / r^2 + ...: the c2 term.
// Higher degrees fit noise; degree 2 is the default, degree 1 with few pairs.
#pragma once

#include <string>
#include <vector>

namespace mht::vision {

// Without a calibration: the exact pinhole sphere, distance = R sqrt(1 + (fx / r)^2), which
// is fx * R / r for a ball small against its distance (0.5% apart at 1 m for a 0.1 m ball).
double pinhole_distance(double ball_radius_m, double fx, double radius_px);

struct RangeCalibration {
    std::vector<double> coefficients;  // c0, c1, ...: range = sum c_k / r^k
    double radius_min_px = 0, radius_max_px = 0;  // the calibrated span (extrapolation warned)
    double fx = 0;  // focal length the radii were measured with (0 = unknown)
    double rms_residual_m = 0, max_abs_residual_m = 0, max_abs_residual_percent = 0;
    int points = 0;

    double distance(double radius_px) const;
};

// Throws InputError for a calibration that cannot be used: no span, or a range that is not
// positive and decreasing with radius over [radius_min_px, radius_max_px].
RangeCalibration load_range_calibration(const std::string& path);
void check_range_calibration(const RangeCalibration& calibration, const std::string& source);
void save_range_calibration(const RangeCalibration& calibration, const std::string& path);

}  // namespace mht::vision
