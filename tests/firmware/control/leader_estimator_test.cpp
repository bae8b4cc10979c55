// LeaderEstimator against an independent world-frame simulation (double): a leader and a
// robot move in the plane, a 30 Hz camera sees the leader's range and bearing with a latency,
// and the estimate (chassis frame) is compared with the truth now.
#include "firmware/control/leader_estimator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace {

using mht::EgoMotion;
using mht::LeaderEstimator;
using mht::LeaderEstimatorParams;
using mht::LeaderFix;
using mht::num;
using mht::Q16;

struct Truth {
    double rx = 0, ry = 0, heading = 0;  // robot, world
    double lx = 1, ly = 0;               // leader, world
    // The leader relative to the robot, chassis axes.
    void relative(double& x, double& y) const {
        const double dx = lx - rx, dy = ly - ry;
        x = std::cos(heading) * dx + std::sin(heading) * dy;
        y = -std::sin(heading) * dx + std::cos(heading) * dy;
    }
};

struct Scenario {
    double robot_v = 0, robot_omega = 0;      // robot, constant
    double leader_vx = 0, leader_vy = 0;      // leader, world, constant
    double latency = 0.05;                    // s
    double range_sigma = 0, bearing_sigma = 0;
    double duration = 4.0;
    double told_age_factor = 1.0;  // 0: the estimator is told the frames are fresh
    bool told_standing = false;    // the follower's verdict, passed to correct()
    // Wild frames as host_sim/faults/leader_fault_filter.hpp makes them: with this
    // probability a frame's range moves by 0.5..3 m (clamped to >= 0.05 m) and its bearing
    // by 20..90 deg, either sign. Drawn from their own stream: the noise stays the same.
    double outlier_p = 0;
};

struct Outcome {
    double pos_error = 0;  // at the end, m
    double vel_error = 0;  // m/s, chassis axes
    double rms_pos_error = 0;  // over the last second
    double max_pos_error = 0;  // after the first second, m
    int outliers = 0, reacquired = 0;
    int wild_used = 0, clean_unused = 0;  // frames the estimator took / left (candidates too)
};

template <class T>
Outcome simulate(const Scenario& s, const LeaderEstimatorParams<T>& p, unsigned seed = 1) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> unit(0.0, 1.0);
    std::mt19937 wild_rng(seed + 1000);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const double dt = 0.01, frame = 1.0 / 30.0;
    Truth truth;
    LeaderEstimator<T> est;
    struct Frame { double capture, range, bearing; bool wild; };
    Frame pending[8];
    int n_pending = 0;
    double next_capture = 0.0, last_capture = -frame;
    double sum2 = 0;
    int n2 = 0;
    Outcome out;
    const int ticks = static_cast<int>(s.duration / dt);
    for (int k = 1; k <= ticks; ++k) {
        const double t = k * dt;
        // Advance the world by one tick (exact arcs for the robot).
        if (std::abs(s.robot_omega) > 1e-12) {
            const double h1 = truth.heading + s.robot_omega * dt;
            truth.rx += s.robot_v / s.robot_omega * (std::sin(h1) - std::sin(truth.heading));
            truth.ry -= s.robot_v / s.robot_omega * (std::cos(h1) - std::cos(truth.heading));
            truth.heading = h1;
        } else {
            truth.rx += s.robot_v * std::cos(truth.heading) * dt;
            truth.ry += s.robot_v * std::sin(truth.heading) * dt;
        }
        truth.lx += s.leader_vx * dt;
        truth.ly += s.leader_vy * dt;
        const EgoMotion<T> ego{num<T>(s.robot_v), num<T>(s.robot_omega)};
        est.predict(ego, num<T>(dt));
        if (t >= next_capture - 1e-9) {
            double x, y;
            truth.relative(x, y);
            double r = std::hypot(x, y) * (1 + s.range_sigma * unit(rng));
            double b = std::atan2(y, x) + s.bearing_sigma * unit(rng);
            const bool wild = u01(wild_rng) < s.outlier_p;
            const double sr = u01(wild_rng) < 0.5 ? -1.0 : 1.0, sb = u01(wild_rng) < 0.5 ? -1.0 : 1.0;
            const double dr = 0.5 + 2.5 * u01(wild_rng), db = (20.0 + 70.0 * u01(wild_rng)) * M_PI / 180.0;
            if (wild) {
                r = std::max(r + sr * dr, 0.05);
                b += sb * db;
                ++out.outliers;
            }
            pending[n_pending++] = Frame{t, r, b, wild};
            next_capture += frame;
        }
        if (n_pending > 0 && t - pending[0].capture >= s.latency - 1e-9) {
            const Frame f = pending[0];
            for (int i = 1; i < n_pending; ++i) pending[i - 1] = pending[i];
            --n_pending;
            const double age = (t - f.capture) * s.told_age_factor;
            const LeaderFix fix = est.correct(p, num<T>(f.range), num<T>(f.bearing), num<T>(age),
                                              num<T>(f.capture - last_capture), ego, s.told_standing);
            const bool used = fix != LeaderFix::Rejected && fix != LeaderFix::Candidate;
            if (f.wild && used) ++out.wild_used;
            if (!f.wild && !used) ++out.clean_unused;
            if (fix == LeaderFix::Reacquired) ++out.reacquired;
            last_capture = f.capture;  // as the control step counts frame_dt: every frame
        }
        double x, y;
        truth.relative(x, y);
        const double ex = mht::NumTraits<T>::to_double(est.state().x) - x;
        const double ey = mht::NumTraits<T>::to_double(est.state().y) - y;
        if (t > s.duration - 1.0) {
            sum2 += ex * ex + ey * ey;
            ++n2;
        }
        out.pos_error = std::hypot(ex, ey);
        if (t > 1.0) out.max_pos_error = std::max(out.max_pos_error, out.pos_error);
        // The leader's ground velocity in chassis axes.
        const double c = std::cos(truth.heading), sn = std::sin(truth.heading);
        const double vx = c * s.leader_vx + sn * s.leader_vy;
        const double vy = -sn * s.leader_vx + c * s.leader_vy;
        out.vel_error = std::hypot(mht::NumTraits<T>::to_double(est.state().vx) - vx,
                                   mht::NumTraits<T>::to_double(est.state().vy) - vy);
    }
    out.rms_pos_error = n2 > 0 ? std::sqrt(sum2 / n2) : 0.0;
    return out;
}

template <class T>
class LeaderEstimatorTyped : public ::testing::Test {};
using NumberTypes = ::testing::Types<Q16, float, double>;
TYPED_TEST_SUITE(LeaderEstimatorTyped, NumberTypes);

// Ego-motion compensation and latency: the robot drives and turns, the leader walks across;
// without noise the estimate tracks the truth now, not the 50 ms old frame.
TYPED_TEST(LeaderEstimatorTyped, TracksAMovingLeaderFromATurningRobot) {
    Scenario s;
    s.robot_v = 0.3;
    s.robot_omega = 0.2;
    s.leader_vx = 0.25;
    s.leader_vy = 0.15;
    const Outcome o = simulate<TypeParam>(s, LeaderEstimatorParams<TypeParam>{});
    EXPECT_LT(o.pos_error, 0.01);
    EXPECT_LT(o.vel_error, 0.03);
}

// The same run told that every frame is fresh lags by about the leader's relative speed times
// the latency: the age is what removes it.
TYPED_TEST(LeaderEstimatorTyped, TheAgeRemovesTheLatencyLag) {
    Scenario s;
    s.leader_vx = 0.3;
    s.latency = 0.1;
    const Outcome told = simulate<TypeParam>(s, LeaderEstimatorParams<TypeParam>{});
    s.told_age_factor = 0.0;
    const Outcome blind = simulate<TypeParam>(s, LeaderEstimatorParams<TypeParam>{});
    std::printf("leader at 0.3 m/s, 100 ms latency: error %.4f m with the age (velocity %.4f), %.4f m without\n",
                told.pos_error, told.vel_error, blind.pos_error);
    EXPECT_LT(told.pos_error, 0.005);
    EXPECT_GT(blind.pos_error, 0.02);  // ~0.3 m/s * 0.1 s
}

// Camera noise (1 % range, 0.5 deg) on a standing leader: the estimate is quieter than a
// frame, and much quieter once the follower says the leader stands (its longer memory).
TYPED_TEST(LeaderEstimatorTyped, FiltersNoiseOfAStandingLeader) {
    Scenario s;
    s.range_sigma = 0.02;  // 2 cm at 1 m, the camera's 1 % + 1 cm
    s.bearing_sigma = 0.5 * M_PI / 180.0;
    s.duration = 6.0;
    const double raw = std::hypot(0.02, 0.0087);
    const Outcome moving_gains = simulate<TypeParam>(s, LeaderEstimatorParams<TypeParam>{});
    EXPECT_LT(moving_gains.rms_pos_error, 0.7 * raw);
    EXPECT_LT(moving_gains.vel_error, 0.1);
    s.told_standing = true;
    const Outcome standing = simulate<TypeParam>(s, LeaderEstimatorParams<TypeParam>{});
    EXPECT_LT(standing.rms_pos_error, 0.3 * raw);
    EXPECT_LT(standing.vel_error, 0.03);
}

// A leader already walking at the first frame: the start-up gains know its speed in 0.5 s.
TYPED_TEST(LeaderEstimatorTyped, LearnsTheSpeedQuicklyAtStartUp) {
    Scenario s;
    s.leader_vx = 0.3;
    s.duration = 0.5;
    const Outcome o = simulate<TypeParam>(s, LeaderEstimatorParams<TypeParam>{});
    EXPECT_LT(o.vel_error, 0.05);
}

TYPED_TEST(LeaderEstimatorTyped, GatesAWildFrameAndReacquiresAJump) {
    using T = TypeParam;
    const LeaderEstimatorParams<T> p;
    LeaderEstimator<T> est;
    const EgoMotion<T> still{};
    const T dt = num<T>(1.0 / 30.0);
    for (int i = 0; i < 30; ++i) est.correct(p, num<T>(1.0), num<T>(0.0), num<T>(0.05), dt, still);
    const double x0 = mht::NumTraits<T>::to_double(est.state().x);
    EXPECT_EQ(est.correct(p, num<T>(4.0), num<T>(0.0), num<T>(0.05), dt, still), LeaderFix::Rejected);
    EXPECT_EQ(mht::NumTraits<T>::to_double(est.state().x), x0);
    EXPECT_EQ(est.correct(p, num<T>(1.0), num<T>(0.0), num<T>(0.05), dt, still), LeaderFix::Accepted);
    // The leader really is 2 m away now: after reacquire_frames rejections the track restarts.
    LeaderFix last = LeaderFix::Accepted;
    for (int i = 0; i < p.reacquire_frames; ++i)
        last = est.correct(p, num<T>(3.0), num<T>(0.3), num<T>(0.05), dt, still);
    EXPECT_EQ(last, LeaderFix::Reacquired);
    EXPECT_NEAR(mht::NumTraits<T>::to_double(est.state().x), 3.0 * std::cos(0.3), 1e-3);
    EXPECT_NEAR(mht::NumTraits<T>::to_double(est.state().y), 3.0 * std::sin(0.3), 1e-3);
    EXPECT_EQ(mht::NumTraits<T>::to_double(est.state().vx), 0.0);
}

// A wild first frame starts no track: the start waits for two frames in a row that agree.
TYPED_TEST(LeaderEstimatorTyped, StartsOnlyOnTwoFramesThatAgree) {
    using T = TypeParam;
    const LeaderEstimatorParams<T> p;
    LeaderEstimator<T> est;
    const EgoMotion<T> still{};
    const T dt = num<T>(1.0 / 30.0);
    EXPECT_EQ(est.correct(p, num<T>(3.0), num<T>(0.8), num<T>(0.05), dt, still), LeaderFix::Candidate);
    EXPECT_FALSE(est.initialized());
    EXPECT_EQ(est.correct(p, num<T>(1.0), num<T>(0.0), num<T>(0.05), dt, still), LeaderFix::Candidate);
    EXPECT_EQ(est.correct(p, num<T>(1.01), num<T>(0.0), num<T>(0.05), dt, still), LeaderFix::Initialized);
    EXPECT_NEAR(mht::NumTraits<T>::to_double(est.state().x), 1.01, 1e-3);
    EXPECT_NEAR(mht::NumTraits<T>::to_double(est.state().y), 0.0, 1e-3);
}

// Rejected frames that scatter (wild values) never restart the track, however many in a row.
TYPED_TEST(LeaderEstimatorTyped, ScatteredRejectionsDoNotReacquire) {
    using T = TypeParam;
    const LeaderEstimatorParams<T> p;
    LeaderEstimator<T> est;
    const EgoMotion<T> still{};
    const T dt = num<T>(1.0 / 30.0);
    for (int i = 0; i < 30; ++i) est.correct(p, num<T>(1.0), num<T>(0.0), num<T>(0.05), dt, still);
    for (int i = 0; i < 3 * p.reacquire_frames; ++i) {
        const double r = i % 2 == 0 ? 3.0 : 0.2, b = i % 3 == 0 ? 0.9 : -0.7;
        EXPECT_EQ(est.correct(p, num<T>(r), num<T>(b), num<T>(0.05), dt, still), LeaderFix::Rejected) << i;
    }
    EXPECT_NEAR(mht::NumTraits<T>::to_double(est.state().x), 1.0, 1e-3);
}

// The gate is on the innovation's length: a jump of 0.5 m (the smallest wild value the fault
// injection makes) at 45 deg is only 0.354 m a side, and with a little noise it would slip
// under a per-axis gate of 0.35 m.
TYPED_TEST(LeaderEstimatorTyped, GatesADiagonalJump) {
    using T = TypeParam;
    const LeaderEstimatorParams<T> p;
    LeaderEstimator<T> est;
    const EgoMotion<T> still{};
    const T dt = num<T>(1.0 / 30.0);
    for (int i = 0; i < 30; ++i) est.correct(p, num<T>(1.0), num<T>(0.0), num<T>(0.05), dt, still);
    // 0.34 m forward and 0.34 m left of the leader: 0.48 m away, each axis inside the gate.
    const double zx = 1.34, zy = 0.34;
    EXPECT_EQ(est.correct(p, num<T>(std::hypot(zx, zy)), num<T>(std::atan2(zy, zx)), num<T>(0.05),
                          dt, still),
              LeaderFix::Rejected);
    EXPECT_NEAR(mht::NumTraits<T>::to_double(est.state().x), 1.0, 1e-3);
    EXPECT_NEAR(mht::NumTraits<T>::to_double(est.state().y), 0.0, 1e-3);
}

// 5 % wild frames (the fault injection's outliers=0.05) while robot and leader move: no wild
// frame is used, no clean one is left but the first (the start waits for a second frame that
// agrees), the track never restarts, and the estimate stays as good as without them (max
// error <= 1.2 x the clean run's, plus 1 mm for Q16's rounding).
TYPED_TEST(LeaderEstimatorTyped, RejectsEveryWildFrameAtFivePercent) {
    using T = TypeParam;
    const LeaderEstimatorParams<T> p;
    Scenario s;
    s.robot_v = 0.25;
    s.robot_omega = 0.02;
    s.leader_vx = 0.25;
    s.leader_vy = 0.03;
    s.range_sigma = 0.01;
    s.bearing_sigma = 0.5 * M_PI / 180.0;
    s.duration = 20.0;
    for (unsigned seed = 1; seed <= 5; ++seed) {
        const Outcome clean = simulate<T>(s, p, seed);
        Scenario wild = s;
        wild.outlier_p = 0.05;
        const Outcome o = simulate<T>(wild, p, seed);
        std::printf("seed %u: %d wild of 600 frames, %d used, %d clean left; max error clean %.4f m, "
                    "wild %.4f m\n",
                    seed, o.outliers, o.wild_used, o.clean_unused, clean.max_pos_error, o.max_pos_error);
        EXPECT_GT(o.outliers, 15) << seed;
        EXPECT_EQ(o.wild_used, 0) << seed;
        EXPECT_LE(o.clean_unused, 1) << seed;
        EXPECT_EQ(o.reacquired, 0) << seed;
        EXPECT_LE(o.max_pos_error, 1.2 * clean.max_pos_error + 1e-3) << seed;
    }
}

}  // namespace
