// Lost-ball detection and re-acquisition: after a 1 s occlusion the tracker measures the ball
// again within 5 frames (done-when of issue 10), and while the ball is hidden it reports
// nothing (quality 0) rather than locking on the occluder or a distractor.
#include <cstdio>

#include <gtest/gtest.h>

#include "tests/host_sim/vision/vision_test_support.hpp"

namespace mht::vision::test {
namespace {

SequenceOptions lateral_walk() {
    SequenceOptions o;
    o.script.path = "lateral";
    o.script.range_from_m = 2.5;
    o.script.bearing_amplitude_deg = 15;
    o.script.duration_s = 5;
    o.script.distractors = 4;
    o.script.lighting_change = 0.2;
    o.effects.noise_sigma = 4;
    o.effects.blur_sigma_px = 1.0;
    o.fps = 30;
    return o;
}

bool good(const FrameRecord& r) {
    return r.measurement.valid() && r.range_error_fraction() < 0.08 && r.bearing_error_deg() < 1.0;
}

// Frames from the first clean frame after `hidden_until` to the first good measurement.
int frames_to_reacquire(const std::vector<FrameRecord>& records, std::size_t hidden_until) {
    std::size_t clean = hidden_until;
    while (clean < records.size() && records[clean].truth.visible_fraction < 0.999) ++clean;
    for (std::size_t i = clean; i < records.size(); ++i) {
        if (good(records[i])) return static_cast<int>(i - clean);
    }
    return 1000;
}

TEST(TrackerReacquisition, SomeoneStepsInFrontForOneSecond) {
    SequenceOptions o = lateral_walk();
    o.script.occlusions = {{2.0, 1.0}};
    const auto records = run_sequence(o);
    std::size_t last_hidden = 0;
    int hidden_frames = 0;
    for (std::size_t i = 0; i < records.size(); ++i) {
        if (!records[i].occluded_by_script) continue;
        ++hidden_frames;
        last_hidden = i;
        EXPECT_EQ(records[i].truth.visible_fraction, 0.0) << "frame " << i;
        EXPECT_FALSE(records[i].measurement.valid()) << "false lock while hidden, frame " << i;
    }
    EXPECT_EQ(hidden_frames, 30);
    // Tracking before the occlusion was good.
    for (std::size_t i = 10; i < 60; ++i) EXPECT_TRUE(good(records[i])) << "frame " << i;
    const int frames = frames_to_reacquire(records, last_hidden + 1);
    std::printf("[figures] re-acquisition after a 1 s occlusion: %d frames\n", frames);
    EXPECT_LE(frames, 5);
}

TEST(TrackerReacquisition, BallWalksBehindAPanelAndOutAgain) {
    // The ball sways to +15 deg and back; a panel at 1.5 m hides bearings above ~10 deg, i.e.
    // about 1 s around the peak, and the ball slides out from behind its edge.
    SequenceOptions o = lateral_walk();
    o.script.distractors = 0;
    PanelObject panel;
    const double bearing = 20.0 * M_PI / 180.0, range = 1.5;
    panel.centre = {range * std::cos(bearing), range * std::sin(bearing), o.script.ball_height_m};
    panel.width = 2.0 * range * std::tan(10.2 * M_PI / 180.0);
    panel.height = 1.0;
    panel.facing_rad = bearing + M_PI;
    panel.albedo = {0.2, 0.25, 0.3};
    o.extra_panels = {panel};
    const auto records = run_sequence(o);

    std::size_t first_hidden = records.size(), last_hidden = 0;
    for (std::size_t i = 0; i < records.size(); ++i) {
        if (records[i].truth.visible_fraction == 0.0) {
            first_hidden = std::min(first_hidden, i);
            last_hidden = i;
            EXPECT_FALSE(records[i].measurement.valid()) << "false lock while hidden, frame " << i;
        }
    }
    ASSERT_LT(first_hidden, records.size());
    const double hidden_s = static_cast<double>(last_hidden - first_hidden + 1) / o.fps;
    EXPECT_NEAR(hidden_s, 1.0, 0.25);
    // Whatever it reports while the ball is half out from behind the panel must still be
    // usable: a partly seen rim gives a lower quality, not a wrong range.
    for (const auto& r : records) {
        if (r.measurement.valid() && r.truth.visible_fraction > 0.0) {
            EXPECT_LT(r.range_error_fraction(), 0.08) << "frame " << r.frame << " visible " << r.truth.visible_fraction;
        }
    }
    const int frames = frames_to_reacquire(records, last_hidden + 1);
    std::printf("[figures] re-acquisition after %.2f s behind a panel: %d frames after the ball is fully out\n",
                hidden_s, frames);
    EXPECT_LE(frames, 5);
}

}  // namespace
}  // namespace mht::vision::test
