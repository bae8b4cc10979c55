// EnhancedFollower closed around an independent unicycle (double): the robot's speed follows
// v_cmd with a 0.1 s lag, its yaw rate is `turn_efficiency` times omega_cmd (skid), a 30 Hz
// camera with 50 ms latency sees the leader. Compared with the paper's law on the same model.
#include "firmware/control/enhanced_follower.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "firmware/control/leader_follower.hpp"

namespace {

using mht::EnhancedFollower;
using mht::EnhancedFollowerInput;
using mht::EnhancedFollowerParams;
using mht::num;
using mht::Q16;

template <class T>
double d(T v) {
    return mht::NumTraits<T>::to_double(v);
}

struct World {
    double leader_speed = 0.0, leader_turn = 0.0;  // the leader's path: speed, turn rate
    double leader_stop = 1e9;                      // s
    double turn_efficiency = 1.0;
    double range_sigma = 0.0, bearing_sigma = 0.0;
    bool turn_override = false;
    double duration = 12.0;
};

struct Run {
    double max_range_error_after_3s = 0, final_range_error = 0, final_bearing_error_deg = 0;
    double max_abs_bearing_deg_after_3s = 0;
    double max_abs_v_last_4s = 0, max_abs_omega_last_4s = 0;  // commands
    double max_abs_omega_cmd = 0;
};

// controller: 0 = enhanced, 1 = the paper's law (once per frame, held between frames).
template <class T>
Run simulate(const World& w, int controller, unsigned seed = 3) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> unit(0.0, 1.0);
    const double dt = 0.01, frame = 1.0 / 30.0, latency = 0.05;
    double rx = 0, ry = 0, rh = 0, rv = 0;
    double lx = 1, ly = 0, lh = 0;
    EnhancedFollower<T> enh;
    const EnhancedFollowerParams<T> ep;
    mht::LeaderFollowerLaw<T> paper;
    mht::LeaderFollowerParams<T> pp;
    pp.dt = num<T>(frame);
    struct Frame { double capture, range, bearing; uint32_t seq; };
    Frame queue[8];
    int queued = 0;
    uint32_t seq = 0;
    double next_capture = 0, last_capture = -frame;
    double v_cmd = 0, omega_cmd = 0, gyro = 0;
    Run out;
    for (int k = 1; k <= static_cast<int>(w.duration / dt); ++k) {
        const double t = k * dt;
        // World.
        const double omega = w.turn_efficiency * omega_cmd;
        rv += (v_cmd - rv) * dt / 0.1;
        rh += omega * dt;
        rx += rv * std::cos(rh) * dt;
        ry += rv * std::sin(rh) * dt;
        gyro = omega;
        if (t < w.leader_stop) {
            lh += w.leader_turn * dt;
            lx += w.leader_speed * std::cos(lh) * dt;
            ly += w.leader_speed * std::sin(lh) * dt;
        }
        const double dx = lx - rx, dy = ly - ry;
        const double true_x = std::cos(rh) * dx + std::sin(rh) * dy;
        const double true_y = -std::sin(rh) * dx + std::cos(rh) * dy;
        const double range = std::hypot(true_x, true_y), bearing = std::atan2(true_y, true_x);
        if (t >= next_capture - 1e-9) {
            queue[queued++] = Frame{t, range * (1 + w.range_sigma * unit(rng)),
                                    bearing + w.bearing_sigma * unit(rng), ++seq};
            next_capture += frame;
        }
        bool fresh = false;
        Frame f{};
        if (queued > 0 && t - queue[0].capture >= latency - 1e-9) {
            f = queue[0];
            for (int i = 1; i < queued; ++i) queue[i - 1] = queue[i];
            --queued;
            fresh = true;
        }
        // Controller.
        if (controller == 0) {
            EnhancedFollowerInput<T> in;
            in.new_frame = fresh;
            in.range = num<T>(f.range);
            in.bearing = num<T>(f.bearing);
            in.age = num<T>(fresh ? t - f.capture : 0.0);
            in.frame_dt = num<T>(fresh ? f.capture - last_capture : frame);
            in.range_d = num<T>(1.0);
            in.turn_override = w.turn_override;
            in.v_odometry = num<T>(rv);
            in.gyro_z = num<T>(gyro);
            in.wheel_separation = num<T>(0.45);
            const auto o = enh.step(ep, in);
            v_cmd = d(o.v_cmd);
            omega_cmd = d(o.omega_cmd);
        } else if (fresh) {
            mht::LeaderFollowerInput<T> in{num<T>(f.range), num<T>(f.bearing), num<T>(1.0),
                                           num<T>(0.0), w.turn_override};
            const auto o = paper.step(pp, in);
            v_cmd = d(o.v_xd);
            omega_cmd = d(o.omega_d);
        }
        if (fresh) last_capture = f.capture;
        // Record.
        const double range_error = range - 1.0;
        const double bearing_deg = bearing * 180.0 / M_PI;
        out.max_abs_omega_cmd = std::max(out.max_abs_omega_cmd, std::abs(omega_cmd));
        if (t > 3.0) {
            out.max_range_error_after_3s = std::max(out.max_range_error_after_3s, std::abs(range_error));
            out.max_abs_bearing_deg_after_3s = std::max(out.max_abs_bearing_deg_after_3s, std::abs(bearing_deg));
        }
        if (t > w.duration - 4.0) {
            out.max_abs_v_last_4s = std::max(out.max_abs_v_last_4s, std::abs(v_cmd));
            out.max_abs_omega_last_4s = std::max(out.max_abs_omega_last_4s, std::abs(omega_cmd));
        }
        out.final_range_error = range_error;
        out.final_bearing_error_deg = bearing_deg;
    }
    return out;
}

template <class T>
class EnhancedFollowerTyped : public ::testing::Test {};
using NumberTypes = ::testing::Types<Q16, float, double>;
TYPED_TEST_SUITE(EnhancedFollowerTyped, NumberTypes);

// Feed-forward: a leader walking straight at 0.28 m/s is followed with a few cm of range
// error, where the paper's P law lags by v / K_Px ~ 0.28 m.
TYPED_TEST(EnhancedFollowerTyped, FeedForwardRemovesTheFollowingLag) {
    World w;
    w.leader_speed = 0.28;
    const Run enh = simulate<TypeParam>(w, 0);
    const Run paper = simulate<TypeParam>(w, 1);
    EXPECT_LT(enh.max_range_error_after_3s, 0.04);
    EXPECT_GT(paper.max_range_error_after_3s, 0.2);
}

// Turning authority: the chassis turns at 0.25 of the kinematic rate (LMS-like skid); on a
// circling leader the gyro servo still holds the bearing within a few degrees.
TYPED_TEST(EnhancedFollowerTyped, HoldsTheBearingOfACirclingLeaderDespiteSkid) {
    World w;
    w.leader_speed = 0.28;
    w.leader_turn = 5.0 * M_PI / 180.0;
    w.turn_efficiency = 0.25;
    w.duration = 15.0;
    const Run enh = simulate<TypeParam>(w, 0);
    const Run paper = simulate<TypeParam>(w, 1);
    EXPECT_LT(enh.max_abs_bearing_deg_after_3s, 3.0);
    EXPECT_LT(enh.max_range_error_after_3s, 0.06);
    EXPECT_GT(paper.max_abs_bearing_deg_after_3s, 2.0 * enh.max_abs_bearing_deg_after_3s);
}

// Stationary leader, camera noise: once settled the commands are exactly zero (no creep, no
// hunting at the dead-zone's edge).
TYPED_TEST(EnhancedFollowerTyped, ParksExactlyBehindAStoppedLeader) {
    World w;
    w.leader_speed = 0.25;
    w.leader_stop = 4.0;
    w.range_sigma = 0.02;
    w.bearing_sigma = 0.5 * M_PI / 180.0;
    w.duration = 16.0;
    const Run enh = simulate<TypeParam>(w, 0);
    EXPECT_EQ(enh.max_abs_v_last_4s, 0.0);
    EXPECT_EQ(enh.max_abs_omega_last_4s, 0.0);
    EXPECT_LT(std::abs(enh.final_range_error), 0.05);
    EXPECT_LT(std::abs(enh.final_bearing_error_deg), 2.0);
}

TYPED_TEST(EnhancedFollowerTyped, TurnOverrideHoldsOmegaAtZero) {
    World w;
    w.leader_speed = 0.2;
    w.leader_turn = 0.2;
    w.turn_override = true;
    w.duration = 5.0;
    const Run enh = simulate<TypeParam>(w, 0);
    EXPECT_EQ(enh.max_abs_omega_cmd, 0.0);
}

// The lateral gain is scheduled with the leader's r cos(gamma): the same lateral offset asks
// for half the turn rate when the leader is twice as far ahead.
TYPED_TEST(EnhancedFollowerTyped, LateralGainFallsWithTheLeadersDistance) {
    using T = TypeParam;
    auto omega_target_after = [](double x, double y) {
        EnhancedFollower<T> f;
        EnhancedFollowerParams<T> p;
        p.max_turn_accel = num<T>(50.0);  // let the shaper through quickly: the law is tested
        p.max_turn_brake = num<T>(50.0);
        p.max_turn_jerk = num<T>(1000.0);
        p.k_track = num<T>(100.0);
        p.max_turn_rate = num<T>(3.0);
        p.turn_kp = num<T>(0.0);
        p.turn_ki = num<T>(0.0);
        p.skid_per_separation = num<T>(0.0);
        EnhancedFollowerInput<T> in;
        in.range_d = num<T>(x);  // the formation point straight ahead at the leader's x
        in.range = num<T>(std::hypot(x, y));
        in.bearing = num<T>(std::atan2(y, x));
        in.frame_dt = num<T>(1.0 / 30.0);
        double omega = 0;
        for (int k = 0; k < 60; ++k) {
            in.new_frame = k % 3 == 0;
            omega = d(f.step(p, in).omega_d);
        }
        return omega;
    };
    const double near = omega_target_after(1.0, 0.1);
    const double far = omega_target_after(2.0, 0.1);
    EXPECT_GT(near, 0.1);
    EXPECT_NEAR(far / near, 0.5, 0.03);
}

// Lateral first: the speed target shrinks with the lateral error, max_speed (1 - |e_y| /
// lateral_first), so a hard turn keeps the wheels' torque. The leader 0.3 m too far (the
// feedback alone asks for more than max_speed) and 0, 5 or 8 cm to the side; 0 turns it off.
TYPED_TEST(EnhancedFollowerTyped, SpeedGivesWayToALateralError) {
    using T = TypeParam;
    auto v_after = [](double y, double lateral_first = 0.07) {
        EnhancedFollower<T> f;
        EnhancedFollowerParams<T> p;
        p.lateral_first = num<T>(lateral_first);
        EnhancedFollowerInput<T> in;
        in.range_d = num<T>(1.0);
        in.range = num<T>(std::hypot(1.3, y));
        in.bearing = num<T>(std::atan2(y, 1.3));
        in.frame_dt = num<T>(1.0 / 30.0);
        double v = 0;
        for (int k = 0; k < 200; ++k) {
            in.new_frame = k % 3 == 0;
            v = d(f.step(p, in).v_cmd);
        }
        return v;
    };
    const double max_speed = d(EnhancedFollowerParams<T>{}.max_speed);
    const double scale = 0.07;
    EXPECT_NEAR(d(EnhancedFollowerParams<T>{}.lateral_first), scale, 1e-4);
    EXPECT_NEAR(v_after(0.0), max_speed, 2e-3);
    EXPECT_NEAR(v_after(0.05), max_speed * (1.0 - 0.05 / scale), 5e-3);
    EXPECT_EQ(v_after(0.08), 0.0);
    EXPECT_NEAR(v_after(0.05, 0.0), max_speed, 2e-3);
}

}  // namespace
