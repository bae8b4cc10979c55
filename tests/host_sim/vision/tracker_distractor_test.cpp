// No false lock on distractors of another colour: balls and panels of other hues, some only
// 35 deg of hue from the ball's (yellow-orange and crimson-magenta next to an orange ball).
#include <cstdio>

#include <gtest/gtest.h>

#include "tests/host_sim/vision/vision_test_support.hpp"

namespace mht::vision::test {
namespace {

std::vector<SphereObject> near_hue_balls(double ball_hue_deg) {
    std::vector<SphereObject> balls;
    const double hues[] = {ball_hue_deg + 35.0, ball_hue_deg - 35.0 + 360.0, ball_hue_deg + 60.0};
    const double bearings[] = {0.15, -0.2, 0.3};
    for (int i = 0; i < 3; ++i) {
        const double range = 1.6 + 0.7 * i;
        balls.push_back({{range * std::cos(bearings[i]), range * std::sin(bearings[i]), 0.45},
                         0.1, bgr_from_hsv(hues[i], 0.85, 0.9), 0.15});
    }
    return balls;
}

SequenceOptions busy_scene() {
    SequenceOptions o;
    o.script.path = "tour";
    o.script.duration_s = 4;
    o.script.distractors = 8;
    o.script.lighting_change = 0.35;
    o.effects.noise_sigma = 5;
    o.effects.blur_sigma_px = 1.0;
    o.fps = 15;
    o.extra_spheres = near_hue_balls(o.script.ball_hue_deg);
    return o;
}

TEST(TrackerDistractors, NoLockWhenOnlyOtherColoursAreInView) {
    SequenceOptions o = busy_scene();
    o.ball_present = false;
    int locked = 0;
    for (const auto& r : run_sequence(o)) locked += r.measurement.valid();
    std::printf("[figures] distractors only: %d false locks in %d frames\n", locked,
                static_cast<int>(o.script.duration_s * o.fps));
    EXPECT_EQ(locked, 0);
}

TEST(TrackerDistractors, LocksOnTheBallAndNeverOnADistractor) {
    const auto records = run_sequence(busy_scene());
    int clean = 0, measured = 0;
    for (const auto& r : records) {
        if (r.measurement.valid()) {
            // Every measurement is the ball's: centre on the ball, range right.
            EXPECT_LT(cv::norm(r.measured_centre_px - r.truth.centre_px), 0.3 * r.truth.radius_px) << "frame " << r.frame;
            EXPECT_LT(r.range_error_fraction(), 0.08) << "frame " << r.frame;
        }
        if (r.truth.ball_inside_frame && r.truth.visible_fraction > 0.99) {
            ++clean;
            measured += r.measurement.valid();
        }
    }
    std::printf("[figures] with 11 distractors: %d of %d clean frames measured\n", measured, clean);
    EXPECT_GE(measured, 0.95 * clean);
}

TEST(TrackerDistractors, LearnedHistogramStillIgnoresOtherColours) {
    SequenceOptions o = busy_scene();
    o.tracker.learn_histogram = true;
    const auto records = run_sequence(o);
    for (const auto& r : records) {
        if (r.measurement.valid()) {
            EXPECT_LT(cv::norm(r.measured_centre_px - r.truth.centre_px), 0.3 * r.truth.radius_px) << "frame " << r.frame;
        }
    }
    EXPECT_TRUE(records.back().measurement.valid() || records.back().truth.visible_fraction < 0.99);
}

}  // namespace
}  // namespace mht::vision::test
