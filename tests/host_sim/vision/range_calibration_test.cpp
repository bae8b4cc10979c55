// The range calibration: the fit recovers a known model, minimises relative error, reports
// honest residuals, rejects too little data, and round-trips through JSON.
#include <fstream>

#include <gtest/gtest.h>

#include "host_sim/vision/calibration_fit.hpp"
#include "host_sim/vision/input_error.hpp"
#include "tests/host_sim/vision/vision_test_support.hpp"

namespace mht::vision::test {
namespace {

TEST(RangeCalibration, PinholeDistanceIsTheExactSphere) {
    // A ball of radius R at distance D subtends asin(R/D); on axis its image radius is
    // fx tan(asin(R/D)); pinhole_distance inverts that exactly.
    const double fx = 530, R = 0.1;
    for (double d : {0.5, 1.0, 2.5, 4.0}) {
        const double radius_px = fx * std::tan(std::asin(R / d));
        EXPECT_NEAR(pinhole_distance(R, fx, radius_px), d, 1e-12);
        if (d >= 1.0) {
            EXPECT_NEAR(fx * R / radius_px, d, 0.006 * d);  // the small-ball form: 0.5% from 1 m
        }
    }
}

TEST(RangeCalibration, FitRecoversAKnownModel) {
    // range = 0.05 + 53 / r + 12 / r^2, sampled from 12 to 60 px.
    std::vector<CalibrationPair> pairs;
    for (double r = 12; r <= 60; r += 4) pairs.push_back({0.05 + 53.0 / r + 12.0 / (r * r), r});
    const CalibrationFit fit = fit_range_calibration(pairs, 2, 530);
    ASSERT_EQ(fit.calibration.coefficients.size(), 3u);
    EXPECT_NEAR(fit.calibration.coefficients[0], 0.05, 1e-9);
    EXPECT_NEAR(fit.calibration.coefficients[1], 53.0, 1e-7);
    EXPECT_NEAR(fit.calibration.coefficients[2], 12.0, 1e-6);
    EXPECT_LT(fit.calibration.max_abs_residual_m, 1e-9);
    EXPECT_EQ(fit.calibration.points, static_cast<int>(pairs.size()));
    EXPECT_DOUBLE_EQ(fit.calibration.radius_min_px, 12);
    EXPECT_DOUBLE_EQ(fit.calibration.radius_max_px, 60);
}

TEST(RangeCalibration, ResidualsAreReportedAndTheFitBeatsThePinholeOnBiasedRadii) {
    // Radii measured 0.6 px too small (an edge threshold bias) plus alternating noise: the
    // degree-2 model absorbs the bias, the bare pinhole cannot.
    const double fx = 530, R = 0.1;
    std::vector<CalibrationPair> pairs;
    int i = 0;
    for (double d = 1.0; d <= 4.0; d += 0.25, ++i) {
        const double r = fx * std::tan(std::asin(R / d)) - 0.6 + (i % 2 ? 0.05 : -0.05);
        pairs.push_back({d, r});
    }
    const CalibrationFit fit = fit_range_calibration(pairs, 2, fx);
    ASSERT_EQ(fit.residual_m.size(), pairs.size());
    double worst_pinhole = 0;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        EXPECT_NEAR(fit.residual_m[k], fit.calibration.distance(pairs[k].radius_px) - pairs[k].range_m, 1e-12);
        worst_pinhole = std::max(worst_pinhole, std::abs(pinhole_distance(R, fx, pairs[k].radius_px) - pairs[k].range_m) /
                                                    pairs[k].range_m);
    }
    EXPECT_GT(worst_pinhole, 0.04);
    EXPECT_LT(fit.calibration.max_abs_residual_percent, 1.0);
    EXPECT_GT(fit.calibration.rms_residual_m, 0.0);  // the noise shows
}

TEST(RangeCalibration, TooFewOrDegeneratePairsAreInputErrors) {
    EXPECT_THROW(fit_range_calibration({{1, 50}, {2, 25}, {3, 17}}, 2, 530), InputError);
    EXPECT_THROW(fit_range_calibration({{1, 50}, {2, 50}, {3, 50}, {4, 50}}, 2, 530), InputError);
    EXPECT_THROW(fit_range_calibration({{1, 50}, {2, -25}, {3, 17}, {4, 12}}, 2, 530), InputError);
    EXPECT_THROW(fit_range_calibration({{1, 50}, {2, 25}, {3, 17}, {4, 12}}, 4, 530), InputError);
    EXPECT_NO_THROW(fit_range_calibration({{1, 50}, {2, 25}, {3, 17}}, 1, 530));
}

TEST(RangeCalibration, JsonRoundTripAndErrors) {
    TempDir dir("calibration");
    std::vector<CalibrationPair> pairs;
    for (double r = 10; r <= 50; r += 5) pairs.push_back({53.0 / r + 0.02, r});
    const RangeCalibration written = fit_range_calibration(pairs, 1, 530).calibration;
    save_range_calibration(written, dir.file("c.json"));
    const RangeCalibration read = load_range_calibration(dir.file("c.json"));
    ASSERT_EQ(read.coefficients.size(), written.coefficients.size());
    for (double r : {11.0, 23.0, 47.0}) EXPECT_DOUBLE_EQ(read.distance(r), written.distance(r));
    EXPECT_EQ(read.points, written.points);
    EXPECT_DOUBLE_EQ(read.fx, 530);

    std::ofstream(dir.file("bad.json")) << R"({"coefficients": []})";
    EXPECT_THROW(load_range_calibration(dir.file("bad.json")), InputError);
    EXPECT_THROW(load_range_calibration(dir.file("none.json")), InputError);
}

}  // namespace
}  // namespace mht::vision::test
