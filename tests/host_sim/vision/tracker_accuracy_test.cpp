// Done-when figures of issue 10 on synthetic sequences at 1-4 m: median range error <= 3%,
// p95 <= 8%, median bearing error <= 0.5 deg. The sequences are hard on purpose: the ball in
// front of a checkered floor, sensor noise, blur, a lighting swing, distractors of other colours.
#include <cstdio>

#include <gtest/gtest.h>

#include "host_sim/vision/calibration_fit.hpp"
#include "tests/host_sim/vision/vision_test_support.hpp"

namespace mht::vision::test {
namespace {

SequenceOptions hard_tour(unsigned seed) {
    SequenceOptions o;
    o.script.path = "tour";
    o.script.duration_s = 8;
    o.script.range_from_m = 1.0;
    o.script.range_to_m = 4.0;
    o.script.bearing_amplitude_deg = 20;
    o.script.ball_height_m = 0.35;  // below the camera: the floor is behind the ball
    o.script.distractors = 4;
    o.script.lighting_change = 0.35;
    o.script.seed = seed;
    o.effects.noise_sigma = 4;
    o.effects.blur_sigma_px = 1.0;
    o.fps = 15;
    return o;
}

struct Figures {
    double median_range_pct, p95_range_pct, median_bearing_deg, p95_bearing_deg;
    int clean_frames, measured_frames;
};

// Over the frames where the whole ball is in view and unhidden (>= 99% visible).
Figures figures_of(const std::vector<FrameRecord>& records) {
    std::vector<double> range, bearing;
    int clean = 0;
    for (const auto& r : records) {
        if (!r.truth.ball_inside_frame || r.truth.visible_fraction < 0.99) continue;
        ++clean;
        if (!r.measurement.valid()) continue;
        range.push_back(100.0 * r.range_error_fraction());
        bearing.push_back(r.bearing_error_deg());
    }
    return {quantile(range, 0.5), quantile(range, 0.95), quantile(bearing, 0.5), quantile(bearing, 0.95), clean,
            static_cast<int>(range.size())};
}

void report(const char* name, const Figures& f) {
    std::printf("[figures] %s: range error median %.2f%% p95 %.2f%%, bearing error median %.3f deg p95 %.3f deg, "
                "%d/%d clean frames measured\n",
                name, f.median_range_pct, f.p95_range_pct, f.median_bearing_deg, f.p95_bearing_deg,
                f.measured_frames, f.clean_frames);
}

void expect_done_when(const Figures& f, int min_clean_frames = 60) {
    EXPECT_LE(f.median_range_pct, 3.0);
    EXPECT_LE(f.p95_range_pct, 8.0);
    EXPECT_LE(f.median_bearing_deg, 0.5);
    EXPECT_GE(f.clean_frames, min_clean_frames);
    EXPECT_GE(f.measured_frames, 0.97 * f.clean_frames);  // a clean ball is (nearly) always measured
}

TEST(TrackerAccuracy, FixedCameraPinholeRangeOneToFourMetres) {
    const Figures f = figures_of(run_sequence(hard_tour(3)));
    report("fixed camera, pinhole range", f);
    expect_done_when(f);
}

TEST(TrackerAccuracy, FixedCameraCalibratedRange) {
    // Calibrate on one sequence (an approach 0.9 -> 4.5 m), measure on another.
    SequenceOptions calibration_run = hard_tour(11);
    calibration_run.script.path = "approach";
    calibration_run.script.range_from_m = 0.9;
    calibration_run.script.range_to_m = 4.5;
    calibration_run.script.duration_s = 4;
    std::vector<CalibrationPair> pairs;
    for (const auto& r : run_sequence(calibration_run)) {
        if (r.measurement.quality >= 120 && r.truth.visible_fraction > 0.99) {
            pairs.push_back({r.truth.distance_m, r.measured_radius_px});
        }
    }
    ASSERT_GE(pairs.size(), 40u);
    const CalibrationFit fit = fit_range_calibration(pairs, 2, default_intrinsics_640x480().fx);
    std::printf("[figures] calibration from %zu frames: rms residual %.4f m, max %.2f%%\n", pairs.size(),
                fit.calibration.rms_residual_m, fit.calibration.max_abs_residual_percent);
    EXPECT_LT(fit.calibration.max_abs_residual_percent, 8.0);

    SequenceOptions run = hard_tour(5);
    run.calibration = fit.calibration;
    const Figures f = figures_of(run_sequence(run));
    report("fixed camera, calibrated range", f);
    expect_done_when(f);
}

TEST(TrackerAccuracy, PanTiltFollowsBallBeyondTheFieldOfView) {
    // +-70 deg of bearing at 2.5 m: a fixed 62 deg camera loses it, the pan-tilt unit does not.
    SequenceOptions o = hard_tour(7);
    o.script.path = "lateral";
    o.script.range_from_m = 2.5;
    o.script.bearing_amplitude_deg = 70;
    o.script.duration_s = 8;  // peak bearing rate 55 deg/s
    o.fps = 30;
    o.pan_follow = true;
    const auto records = run_sequence(o);
    const Figures f = figures_of(records);
    report("pan-tilt following +-70 deg", f);
    double max_pan = 0;
    for (const auto& r : records) max_pan = std::max(max_pan, std::abs(r.pan_deg));
    EXPECT_GT(max_pan, 50.0);
    EXPECT_LE(max_pan, 159.0);
    // Clean = whole ball in view and not behind a distractor: the unit keeps it in the frame.
    EXPECT_GE(f.clean_frames, static_cast<int>(0.9 * static_cast<double>(records.size())));
    expect_done_when(f);
}

TEST(TrackerAccuracy, HarshImagesStillMeetTheFiguresAndNeverGoWild) {
    // Twice the blur and noise, a +-50% light swing, eight distractors that cross the ball.
    SequenceOptions o = hard_tour(13);
    o.script.duration_s = 6;
    o.script.distractors = 8;
    o.script.lighting_change = 0.5;
    o.script.ball_height_m = 0.3;
    o.effects.noise_sigma = 10;
    o.effects.blur_sigma_px = 2.0;
    o.fps = 10;
    const auto records = run_sequence(o);
    const Figures f = figures_of(records);
    report("harsh images", f);
    expect_done_when(f, 40);  // 60 frames, a third with the ball crossed by distractors
    // Any measurement at all, even of a half-hidden ball, is within 15%.
    double worst = 0;
    for (const auto& r : records) {
        if (r.measurement.valid()) worst = std::max(worst, r.range_error_fraction());
    }
    std::printf("[figures] harsh images: worst range error of any measurement %.1f%%\n", 100 * worst);
    EXPECT_LT(worst, 0.15);
}

}  // namespace
}  // namespace mht::vision::test
