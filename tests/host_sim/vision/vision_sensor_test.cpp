// The closed-loop vision sensor (the seam for mht_sim --sensor vision): the robot drives, the
// leader walks a quarter circle, the camera on its pan-tilt unit follows, and the
// measurements about the chassis centre match the true relative position.
#include <cstdio>

#include <gtest/gtest.h>

#include "host_sim/vision/vision_sensor.hpp"
#include "tests/host_sim/vision/vision_test_support.hpp"

namespace mht::vision::test {
namespace {

TEST(VisionSensor, MeasuresTheLeaderAboutTheChassisWhileBothMove) {
    VisionSensorConfig config;
    config.effects.noise_sigma = 4;
    config.effects.blur_sigma_px = 1.0;
    VisionSensor sensor(config);

    // The paper's quarter circle, roughly: leader starts 1.5 m ahead and turns left at
    // 5 deg/s on a 3.23 m radius; the robot drives forward at 0.2 m/s turning 3 deg/s.
    const double radius = 3.23, turn = 5.0 * M_PI / 180.0;  // 0.2818 m/s
    std::vector<double> range_errors, bearing_errors;
    int frames = 0, measured = 0;
    RobotPose robot;
    for (int tick = 0; tick <= 600; ++tick) {  // 6 s at 100 Hz
        const double t = tick * 0.01;
        robot.heading = 3.0 * M_PI / 180.0 * t;
        robot.x = 0.2 * t;  // (straight-line approximation is fine: truth uses the same pose)
        const double angle = turn * t;
        const cv::Vec3d leader(1.5 + radius * std::sin(angle), radius * (1 - std::cos(angle)), 0.6);
        const VisionReading reading = sensor.update(t, robot, leader);
        if (!reading.new_frame) continue;
        ++frames;
        EXPECT_LE(std::abs(reading.pan_deg), 159.0);
        if (!reading.leader.valid()) continue;
        ++measured;
        const double dx = leader[0] - robot.x, dy = leader[1] - robot.y;
        const double true_range = std::hypot(dx, dy);
        const double true_bearing = wrap_angle(std::atan2(dy, dx) - robot.heading);
        range_errors.push_back(std::abs(reading.leader.range_m - true_range) / true_range);
        bearing_errors.push_back(std::abs(wrap_angle(reading.leader.bearing_rad - true_bearing)) * 180.0 / M_PI);
    }
    EXPECT_NEAR(frames, 181, 1);  // 30 fps over 6 s
    EXPECT_GE(measured, frames - 2);
    std::printf("[figures] vision sensor, moving robot: range error median %.2f%% max %.2f%%, "
                "bearing error median %.3f max %.3f deg\n",
                100 * quantile(range_errors, 0.5), 100 * quantile(range_errors, 1.0), quantile(bearing_errors, 0.5),
                quantile(bearing_errors, 1.0));
    EXPECT_LT(quantile(range_errors, 0.5), 0.03);
    EXPECT_LT(quantile(range_errors, 0.95), 0.08);
    EXPECT_LT(quantile(bearing_errors, 0.5), 0.5);
    // The unit points the camera at the leader (bearing from the camera, about the heading).
    const double cx = robot.x + 0.25 * std::cos(robot.heading), cy = robot.y + 0.25 * std::sin(robot.heading);
    const double t_end = 6.0, angle = turn * t_end;
    const double from_camera = wrap_angle(std::atan2(radius * (1 - std::cos(angle)) - cy,
                                                     1.5 + radius * std::sin(angle) - cx) - robot.heading);
    EXPECT_NEAR(sensor.pan_tilt().pan_deg(), from_camera * 180.0 / M_PI, 2.0);
    EXPECT_GT(std::abs(sensor.pan_tilt().pan_deg()), 3.0);
}

TEST(VisionSensor, ConvertsToTheFirmwaresLeaderInput) {
    TrackerMeasurement m;
    m.range_m = 1.25;
    m.bearing_rad = -0.2;
    m.quality = 200;
    const LeaderMeasurement<double> in = to_leader_measurement(m, 42);
    EXPECT_DOUBLE_EQ(in.range, 1.25);
    EXPECT_DOUBLE_EQ(in.bearing, -0.2);
    EXPECT_EQ(in.quality, 200);
    EXPECT_EQ(in.sequence, 42u);
    m.quality = 0;
    EXPECT_EQ(to_leader_measurement(m, 43).quality, 0);
    EXPECT_DOUBLE_EQ(to_leader_measurement(m, 43).range, 0.0);
}

}  // namespace
}  // namespace mht::vision::test
