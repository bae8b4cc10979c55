// The vision sensor in a closed loop on the paper's quarter circle, with a plain follower law
// (v = k_r (r - r_d), omega = k_g gamma) on a unicycle standing in for the firmware and plant
// (the firmware's loop is tests/host_sim/app/vision_closed_loop_test.cpp): camera -> tracker -> pan-tilt -> measurement (50 ms
// late) -> follower. It settles like the paper's run: back within 5 cm and 2 deg of the
// setpoint after the leader stops. Camera 320x240 here to keep the test quick.
#include <cstdio>

#include <gtest/gtest.h>

#include "host_sim/vision/vision_leader_camera.hpp"
#include "tests/host_sim/vision/vision_test_support.hpp"

namespace mht::vision::test {
namespace {

VisionSensorConfig small_camera() {
    VisionSensorConfig c;
    Intrinsics k;
    k.width = 320;
    k.height = 240;
    k.fx = k.fy = 160.0 / std::tan(31.0 * M_PI / 180.0);
    k.cx = 159.5;
    k.cy = 119.5;
    c.intrinsics = k;
    c.effects.noise_sigma = 3;
    c.effects.blur_sigma_px = 0.7;
    return c;
}

TEST(VisionLeaderCamera, DeliversFramesLateAndInOrder) {
    VisionLeaderCamera camera(small_camera(), 0.0, 0.05);
    const RobotPose robot;
    for (int i = 0; i < 3; ++i) camera.capture(robot, {1.5, 0.0});
    EXPECT_NEAR(camera.next_capture_time(), 0.1, 1e-12);
    EXPECT_FALSE(camera.newest_delivered(0.049).has_value());
    auto first = camera.newest_delivered(0.05);
    ASSERT_TRUE(first.has_value());
    EXPECT_EQ(first->sequence, 1u);
    auto third = camera.newest_delivered(0.12);
    ASSERT_TRUE(third.has_value());
    EXPECT_EQ(third->sequence, 3u);
    EXPECT_GT(third->quality, 0);
    EXPECT_NEAR(third->range_m, 1.5, 0.03);
    EXPECT_NEAR(third->bearing_rad, 0.0, 0.005);
}

TEST(VisionLeaderCamera, QuarterCircleClosedLoopSettles) {
    VisionLeaderCamera camera(small_camera(), 0.0, 0.05);
    // The leader starts 1 m ahead of the chassis centre, drives left at 0.2818 m/s and 5 deg/s
    // for 18 s (radius 3.23 m), then stops. r_d = 1 m, gamma_d = 0.
    const double speed = 0.2818, turn = 5.0 * M_PI / 180.0, radius = speed / turn;
    auto leader_at = [&](double t) {
        const double a = turn * std::min(t, 18.0);
        return LeaderXY{1.0 + radius * std::sin(a), radius * (1.0 - std::cos(a))};
    };
    RobotPose robot;
    const double dt = 0.01, stop = 18.0, end = 32.0;
    double max_range_error = 0, settle_time = -1;
    int frames_without_lock = 0, frames = 0;
    uint32_t last_sequence = 0;
    for (double t = 0; t < end; t += dt) {
        while (camera.next_capture_time() <= t + 1e-9) {
            camera.capture(robot, leader_at(camera.next_capture_time()));
            ++frames;
        }
        double v = 0, omega = 0;
        const auto frame = camera.newest_delivered(t);
        if (frame && frame->quality > 0) {
            v = std::clamp(0.8 * (frame->range_m * std::cos(frame->bearing_rad) - 1.0), -0.5, 1.4);
            omega = std::clamp(1.5 * frame->bearing_rad, -0.6, 0.6);
        }
        if (frame && frame->sequence != last_sequence) {
            frames_without_lock += frame->quality == 0;
            last_sequence = frame->sequence;
        }
        robot.x += v * std::cos(robot.heading) * dt;
        robot.y += v * std::sin(robot.heading) * dt;
        robot.heading += omega * dt;

        const LeaderXY l = leader_at(t);
        const double dx = l.x_m - robot.x, dy = l.y_m - robot.y;
        const double range_error = std::hypot(dx, dy) - 1.0;
        const double bearing_error = wrap_angle(std::atan2(dy, dx) - robot.heading);
        max_range_error = std::max(max_range_error, std::abs(range_error));
        const bool good = std::abs(range_error) <= 0.05 && std::abs(bearing_error) <= 2.0 * M_PI / 180.0;
        if (t >= stop && good && settle_time < 0) settle_time = t - stop;
        if (!good) settle_time = -1;
    }
    std::printf("[figures] quarter circle, vision in the loop: %d frames, %d without a lock, max range error "
                "%.3f m, settled %.2f s after the leader stopped\n",
                frames, frames_without_lock, max_range_error, settle_time);
    EXPECT_EQ(frames_without_lock, 0);
    EXPECT_GE(settle_time, 0.0);
    EXPECT_LT(settle_time, 10.0);
}

}  // namespace
}  // namespace mht::vision::test
