// The proximity guard (firmware/control/proximity_guard.hpp): v <= sqrt(2 a (r - r_stop))
// while the leader is ahead; never limits reversing, a leader behind, or r_stop = 0.
#include <gtest/gtest.h>

#include <cmath>

#include "firmware/control/proximity_guard.hpp"

namespace {

using mht::ProximityGuardParams;
using mht::proximity_guard;
using mht::Q16;

TEST(ProximityGuard, CapsForwardSpeedToTheBrakingProfile) {
    const ProximityGuardParams<double> p{1.0, 0.5};
    double v = 0.44;
    EXPECT_TRUE(proximity_guard(p, 1.09, 0.1, v));  // 0.09 m out: sqrt(2 x 0.5 x 0.09) = 0.3
    EXPECT_NEAR(v, 0.3, 1e-12);
    v = 0.2;
    EXPECT_FALSE(proximity_guard(p, 1.09, 0.1, v));  // already slower than the cap
    EXPECT_DOUBLE_EQ(v, 0.2);
}

TEST(ProximityGuard, StopsAtAndInsideTheStopRange) {
    const ProximityGuardParams<double> p{1.0, 1.0};
    for (double r : {1.0, 0.9, 0.0}) {
        double v = 0.3;
        EXPECT_TRUE(proximity_guard(p, r, 0.0, v)) << r;
        EXPECT_EQ(v, 0.0) << r;
    }
}

TEST(ProximityGuard, NeverLimitsBackingAwayALeaderBehindOrWhenOff) {
    double v = -0.3;
    EXPECT_FALSE(proximity_guard(ProximityGuardParams<double>{1.0, 1.0}, 0.5, 0.0, v));
    EXPECT_EQ(v, -0.3);
    v = 0.3;
    EXPECT_FALSE(proximity_guard(ProximityGuardParams<double>{1.0, 1.0}, 0.5, 1.6, v));  // behind (> 90 deg)
    EXPECT_FALSE(proximity_guard(ProximityGuardParams<double>{1.0, 1.0}, 0.5, -1.6, v));
    EXPECT_FALSE(proximity_guard(ProximityGuardParams<double>{0.0, 1.0}, 0.1, 0.0, v));  // off
    EXPECT_EQ(v, 0.3);
}

// A robot braking at a from the cap's speed stops before r_stop (the profile's reason):
// integrate the closing distance with the cap applied every 10 ms.
TEST(ProximityGuard, ARobotObeyingTheCapStopsBeforeTheStopRange) {
    const ProximityGuardParams<double> p{1.24, 1.0};
    double r = 2.0, v = 0.44;
    for (int i = 0; i < 2000; ++i) {
        double cmd = 0.44;
        proximity_guard(p, r, 0.0, cmd);
        v = std::max(cmd, v - 1.0 * 0.01);  // the robot slows no faster than a
        if (cmd > v) v = cmd;
        r -= v * 0.01;
    }
    EXPECT_GE(r, 1.24 - 0.01);  // within one step's travel
    EXPECT_LT(v, 1e-3);
}

TEST(ProximityGuard, Q16MatchesDoubleWithinSqrtAccuracy) {
    const ProximityGuardParams<Q16> q{Q16::from_double(0.75), Q16::from_double(1.0)};
    const ProximityGuardParams<double> d{0.75, 1.0};
    for (double r = 0.7; r < 1.0; r += 0.013) {
        Q16 vq = Q16::from_double(0.44);
        double vd = 0.44;
        proximity_guard(q, Q16::from_double(r), Q16::from_double(0.05), vq);
        proximity_guard(d, r, 0.05, vd);
        EXPECT_NEAR(vq.to_double(), vd, 5e-4) << r;
    }
}

}  // namespace
