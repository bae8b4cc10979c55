// Sensors: the camera's rate, latency, noise and pan limit; encoder quantisation; and --seed
// repeatability (one stream per sensor). The IMU's noise model: imu_noise_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "host_sim/sensors/imu_sensor.hpp"
#include "host_sim/sensors/joint_encoders.hpp"
#include "host_sim/sensors/leader_camera.hpp"

namespace {

using namespace mht;
using namespace mht::sim;

constexpr double kDeg = M_PI / 180.0;

TEST(LeaderCamera, ThirtyFramesASecondFiftyMillisecondsLate) {
    LeaderCamera cam(1, 0.0);
    std::vector<CameraFrame> seen;
    uint32_t last_sequence = 0;
    for (int tick = 0; tick <= 100; ++tick) {  // 1 s at 100 Hz
        const double t = tick * 0.01;
        while (cam.next_capture_time() <= t + 1e-12) cam.capture(2.0, 0.1);
        const auto f = cam.newest_delivered(t);
        if (!f) {
            EXPECT_LT(t, 0.05 + 1e-9) << "the first frame arrives after the latency";
            continue;
        }
        const double age = t - f->capture_time_s;
        EXPECT_GE(age, 0.05 - 1e-9);
        EXPECT_LT(age, 0.05 + 1.0 / 30.0 + 1e-9);
        if (f->sequence != last_sequence) {
            EXPECT_EQ(f->sequence, last_sequence + 1);
            seen.push_back(*f);
            last_sequence = f->sequence;
        }
    }
    // Frames captured at 0, 1/30, ... 0.95 s are delivered by 1 s: 29 of them.
    EXPECT_EQ(seen.size(), 29u);
}

TEST(LeaderCamera, NoiseHasThePaperSigmas) {
    LeaderCamera cam(7, 0.0);
    const double range = 3.0, bearing = 20 * kDeg;
    double sr = 0, sr2 = 0, sb = 0, sb2 = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
        cam.capture(range, bearing);
        const auto f = cam.newest_delivered(1e9);
        sr += f->range_m - range;
        sr2 += (f->range_m - range) * (f->range_m - range);
        sb += f->bearing_rad - bearing;
        sb2 += (f->bearing_rad - bearing) * (f->bearing_rad - bearing);
    }
    EXPECT_NEAR(std::sqrt(sr2 / n), 0.01 * range + 0.01, 0.002);
    EXPECT_NEAR(std::sqrt(sb2 / n), 0.5 * kDeg, 0.05 * kDeg);
    EXPECT_NEAR(sr / n, 0.0, 0.001);
    EXPECT_NEAR(sb / n, 0.0, 0.0005);
}

TEST(LeaderCamera, SeesTheBallOnlyInsideTheFieldOfViewAboutThePanAngle) {
    LeaderCamera cam(1, 0.0);
    const CameraParams& p = cam.params();
    cam.capture(2.0, 0.9 * p.half_field_of_view_rad);  // in view: seen
    EXPECT_GT(cam.newest_delivered(10.0)->quality, 0);
    cam.capture(2.0, 1.2 * p.half_field_of_view_rad);  // the pan has slewed 2 deg: still out of view
    EXPECT_EQ(cam.newest_delivered(20.0)->quality, 0);
}

TEST(LeaderCamera, PanSlewsAtItsRateLimitAndStopsAtItsRange) {
    LeaderCamera cam(1, 0.0);
    const CameraParams& p = cam.params();
    const double step = p.pan_rate_limit_radps / p.frame_rate_hz;  // per frame
    // A leader that walks round the robot slower than the pan can slew stays in view.
    double bearing = 0.0;
    int frames = 0;
    while (bearing < p.pan_limit_rad) {
        cam.capture(2.0, bearing);
        ASSERT_GT(cam.newest_delivered(1e6)->quality, 0) << "lost at " << bearing / kDeg << " deg";
        bearing += 0.8 * step;
        ++frames;
    }
    EXPECT_NEAR(cam.pan_rad(), p.pan_limit_rad, 2.0 * step);
    // Beyond the pan's range plus half the field of view, no ball is seen.
    cam.capture(2.0, p.pan_limit_rad + 1.1 * p.half_field_of_view_rad);
    EXPECT_EQ(cam.newest_delivered(1e7)->quality, 0);
    EXPECT_GT(frames, 90);  // the walk really went round
}

TEST(Seed, SameSeedSameNoiseOtherSeedOtherNoise) {
    auto draws = [](uint64_t seed) {
        LeaderCamera cam(seed, 0.0);
        ImuSensor imu(seed);
        std::vector<double> out;
        for (int i = 0; i < 5; ++i) {
            cam.capture(2.0, 0.0);
            out.push_back(cam.newest_delivered(1e9)->range_m);
            out.push_back(imu.measure({{0, 0, 0}, {0, 0, 9.81}}).gyro_radps[0]);
        }
        return out;
    };
    EXPECT_EQ(draws(42), draws(42));
    EXPECT_NE(draws(42), draws(43));
}

TEST(JointEncoders, QuantiseAnglesAndDifferenceRates) {
    JointEncoders enc(4096.0);
    const double count = 2 * M_PI / 4096.0;
    std::array<double, kJointCount> q{};
    q[0] = 10.4 * count;
    q[2] = 7.0;  // a wheel: reported wrapped
    EncoderReading r = enc.read(q, 0.01);
    EXPECT_DOUBLE_EQ(r.angle_rad[0], 10 * count);
    EXPECT_EQ(r.rate_radps[0], 0.0);  // no previous sample yet
    EXPECT_NEAR(r.angle_rad[2], 7.0 - 2 * M_PI, count);
    q[0] += 3.2 * count;
    r = enc.read(q, 0.01);
    EXPECT_DOUBLE_EQ(r.angle_rad[0], 14 * count);
    EXPECT_NEAR(r.rate_radps[0], 4 * count / 0.01, 1e-12);
}

}  // namespace
