// The pan-tilt unit's limits (travel, rate, acceleration, resolution) and the centring loop
// closed through the synthetic camera and the tracker.
#include <fstream>

#include <gtest/gtest.h>

#include "host_sim/vision/pan_tilt.hpp"
#include "tests/host_sim/vision/vision_test_support.hpp"

namespace mht::vision::test {
namespace {

TEST(PanTiltUnit, RespectsRateAccelerationAndTravel) {
    PanTiltUnit unit;
    const PanTiltLimits& l = unit.limits();
    unit.command_rates(1000, -1000);  // beyond the maximum rate
    double previous_rate = 0;
    for (int i = 0; i < 100; ++i) {
        unit.step(0.01);
        EXPECT_LE(unit.pan_rate_dps(), l.max_rate_dps + 1e-9);
        EXPECT_LE(unit.pan_rate_dps() - previous_rate, l.max_accel_dps2 * 0.01 + 1e-9);
        previous_rate = unit.pan_rate_dps();
    }
    // 1 s: 0.3 s accelerating to 300 deg/s then full speed would pass 159: it stops there.
    EXPECT_DOUBLE_EQ(unit.pan_deg(), std::round(159.0 / l.resolution_deg) * l.resolution_deg);
    EXPECT_EQ(unit.pan_rate_dps(), 0.0);
    EXPECT_NEAR(unit.tilt_deg(), -47.0, l.resolution_deg);
    // It can drive back off the stop.
    unit.command_rates(-50, 0);
    unit.step(0.2);
    EXPECT_LT(unit.pan_deg(), 159.0);
}

TEST(PanTiltUnit, FeedbackIsQuantisedToTheResolution) {
    PanTiltUnit unit;
    unit.set_position(10.02, 0);
    const double steps = unit.pan_deg() / unit.limits().resolution_deg;
    EXPECT_NEAR(steps, std::round(steps), 1e-9);
    EXPECT_NEAR(unit.pan_deg(), 10.02, unit.limits().resolution_deg / 2);
}

TEST(PanTiltController, HoldsStillWithoutALockAndInsideTheDeadBand) {
    PanTiltUnit unit;
    const PanTiltController controller;
    controller.update(false, 20.0, 5.0, unit);
    unit.step(0.1);
    EXPECT_EQ(unit.pan_deg(), 0.0);
    controller.update(true, 0.1, -0.1, unit);
    unit.step(0.1);
    EXPECT_EQ(unit.pan_deg(), 0.0);
    controller.update(true, 5.0, 0.0, unit);
    unit.step(0.1);
    EXPECT_GT(unit.pan_deg(), 0.0);  // left offset -> pan left (positive)
}

TEST(PanTiltController, CentresAStillBallThroughTheCamera) {
    // A ball 25 deg left and a little high: within 2 s the loop (camera -> tracker ->
    // controller -> unit) points at it to within the dead band and a pixel or two.
    SequenceOptions o;
    o.script.path = "lateral";
    o.script.bearing_amplitude_deg = 0;
    o.script.range_from_m = 2.0;
    o.script.duration_s = 2.0;
    o.script.ball_height_m = 0.75;
    o.pan_follow = true;
    // Move the still ball to 25 deg left through a CSV-free path: the script's lateral path
    // with zero sway sits at bearing 0, so start the unit instead 25 deg to the right.
    const auto records = [&] {
        SequenceOptions shifted = o;
        const double b = 25.0 * M_PI / 180.0;
        shifted.extra_spheres = {};
        TempDir dir("pan_path");
        const std::string path = dir.file("still.csv");
        std::ofstream(path) << "t,x,y\n0," << 2.0 * std::cos(b) << "," << 2.0 * std::sin(b) << "\n";
        shifted.script.path = path;
        return run_sequence(shifted);
    }();
    const FrameRecord& last = records.back();
    ASSERT_TRUE(last.measurement.valid());
    EXPECT_NEAR(last.pan_deg, 25.0, 0.6);
    EXPECT_NEAR(last.measurement.bearing_rad * 180.0 / M_PI, 25.0, 0.3);
    const Intrinsics k = default_intrinsics_640x480();
    EXPECT_LT(std::abs(last.measured_centre_px.x - k.cx), 0.6 * k.fx * M_PI / 180.0);
    EXPECT_LT(std::abs(last.measured_centre_px.y - k.cy), 0.6 * k.fy * M_PI / 180.0);
    // Bearing = pan + pixel bearing all along, while the unit is moving too.
    for (const auto& r : records) {
        if (r.measurement.valid()) {
            EXPECT_LT(r.bearing_error_deg(), 0.3) << "frame " << r.frame;
        }
    }
}

}  // namespace
}  // namespace mht::vision::test
