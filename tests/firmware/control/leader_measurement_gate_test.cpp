// The leader measurement gate (firmware/control/leader_measurement_gate.hpp) alone and in front
// of the paper's law in the control step: wild values (the outliers fault: range off by
// 0.5..3 m and bearing by 20..90 deg) are dropped, a genuine jump is re-acquired after
// kConfirmFrames consistent frames, an occlusion gives LEADER_LOST, a stop and FOLLOW again.
#include "firmware/control/leader_measurement_gate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "tests/firmware/app/control_step_rig.hpp"

namespace {

using namespace mht;
using mht::test::dbl;
using mht::test::Rig;

template <class T>
class GateTyped : public ::testing::Test {};
using NumberTypes = ::testing::Types<Q16, double>;
TYPED_TEST_SUITE(GateTyped, NumberTypes);

constexpr uint32_t kFrameUs = 33333;
constexpr uint32_t kUnlockUs = 300000;

// A leader walking a slow curve, with camera noise, and wild frames mixed in as the
// simulator's outliers fault makes them.
struct Track {
    std::mt19937 rng{7};
    std::normal_distribution<double> noise{0.0, 1.0};
    std::uniform_real_distribution<double> u{0.0, 1.0};
    double range(int k) const { return 1.2 + 0.4 * std::sin(k * 0.02); }
    double bearing(int k) const { return 0.3 * std::sin(k * 0.013); }
    void wild(double& r, double& b) {
        const double dr = (0.5 + 2.5 * u(rng)) * (u(rng) < 0.5 ? -1.0 : 1.0);
        const double db = (20.0 + 70.0 * u(rng)) * kDegToRad * (u(rng) < 0.5 ? -1.0 : 1.0);
        r = std::max(0.05, r + dr);
        b = std::remainder(b + db, 2.0 * M_PI);
    }
};

TYPED_TEST(GateTyped, RejectsWildValuesAndKeepsEveryCleanFrame) {
    using T = TypeParam;
    LeaderMeasurementGate<T> gate;
    const LeaderGateParams<T> p;
    Track track;
    int wild = 0, wild_accepted = 0, clean_rejected = 0;
    for (int k = 0; k < 20000; ++k) {
        double r = track.range(k) + 0.01 * track.noise(track.rng);
        double b = track.bearing(k) + 0.002 * track.noise(track.rng);
        const bool is_wild = k > 0 && track.u(track.rng) < 0.05;
        if (is_wild) track.wild(r, b);
        const bool ok = gate.accept(num<T>(r), num<T>(b), static_cast<uint32_t>(k) * kFrameUs, p, kUnlockUs);
        wild += is_wild;
        wild_accepted += is_wild && ok;
        clean_rejected += !is_wild && !ok;
    }
    std::printf("gate: %d wild frames, %d accepted; %d clean rejected\n", wild, wild_accepted,
                clean_rejected);
    EXPECT_GT(wild, 800);
    EXPECT_EQ(wild_accepted, 0);
    EXPECT_EQ(clean_rejected, 0);
}

TYPED_TEST(GateTyped, AGenuineJumpIsReacquiredAfterThreeConsistentFrames) {
    using T = TypeParam;
    LeaderMeasurementGate<T> gate;
    const LeaderGateParams<T> p;
    uint32_t t = 0;
    for (int k = 0; k < 10; ++k, t += kFrameUs) ASSERT_TRUE(gate.accept(num<T>(1.0), num<T>(0.0), t, p, kUnlockUs));
    // The leader is now 1.2 m further and 0.5 rad to the left (it reappeared elsewhere).
    EXPECT_FALSE(gate.accept(num<T>(2.2), num<T>(0.5), t, p, kUnlockUs));
    t += kFrameUs;
    EXPECT_FALSE(gate.accept(num<T>(2.21), num<T>(0.5), t, p, kUnlockUs));
    t += kFrameUs;
    EXPECT_TRUE(gate.accept(num<T>(2.22), num<T>(0.51), t, p, kUnlockUs)) << "third consistent frame";
    t += kFrameUs;
    EXPECT_TRUE(gate.accept(num<T>(2.23), num<T>(0.51), t, p, kUnlockUs)) << "the new reference";
    EXPECT_FALSE(gate.accept(num<T>(1.0), num<T>(0.0), t + kFrameUs, p, kUnlockUs)) << "the old place is wild now";
    EXPECT_EQ(gate.reacquired(), 1u);
}

TYPED_TEST(GateTyped, InconsistentWildFramesNeverFormACandidateTrack) {
    using T = TypeParam;
    LeaderMeasurementGate<T> gate;
    const LeaderGateParams<T> p;
    uint32_t t = 0;
    ASSERT_TRUE(gate.accept(num<T>(1.0), num<T>(0.0), t, p, kUnlockUs));
    // Five wild frames in a row, each far from the previous one.
    const double wild[5][2] = {{2.5, 0.6}, {0.4, -0.9}, {3.5, 1.2}, {1.0, 0.8}, {2.0, -0.5}};
    for (const auto& w : wild) {
        t += kFrameUs;
        EXPECT_FALSE(gate.accept(num<T>(w[0]), num<T>(w[1]), t, p, kUnlockUs));
    }
    t += kFrameUs;
    EXPECT_TRUE(gate.accept(num<T>(1.02), num<T>(0.01), t, p, kUnlockUs)) << "the leader, where it was";
}

TYPED_TEST(GateTyped, AfterALongGapTheNextFrameIsTakenAsItIs) {
    using T = TypeParam;
    LeaderMeasurementGate<T> gate;
    const LeaderGateParams<T> p;
    ASSERT_TRUE(gate.accept(num<T>(1.0), num<T>(0.0), 0, p, kUnlockUs));
    EXPECT_TRUE(gate.accept(num<T>(3.0), num<T>(-0.8), kUnlockUs + 1, p, kUnlockUs));
    // Growing tolerance: 0.2 s after the last frame, 0.25 + 1.0 x 0.2 = 0.45 m passes.
    EXPECT_TRUE(gate.accept(num<T>(3.4), num<T>(-0.8), kUnlockUs + 200001, p, kUnlockUs));
}

// ---- In the control step, in front of the paper's law ----

struct StepRun {
    double max_abs_v = 0, max_abs_omega = 0;
    double max_dv = 0, max_domega = 0;  // against the clean run
};

// FOLLOW (paper) for 20 s with the leader on the Track; outliers with probability p_wild.
template <class T>
StepRun follow_track(double p_wild, bool gate_on, const double* clean_v = nullptr,
                     const double* clean_w = nullptr, double* v_out = nullptr, double* w_out = nullptr) {
    Rig<T> rig;
    if (!gate_on) {
        Params<T> p = rig.step.params();
        p.gate.range_tol = num<T>(100.0);
        p.gate.bearing_tol = num<T>(10.0);
        EXPECT_TRUE(rig.step.set_params(p).ok());
    }
    Track track;
    rig.leader_present = true;
    rig.tick(ModeRequest::Follow);
    StepRun run;
    for (int i = 0; i < 2000; ++i) {
        const int k = i / 3;
        if (i % 3 == 0) {
            rig.leader_range = track.range(k);
            rig.leader_bearing = track.bearing(k);
            if (track.u(track.rng) < p_wild) track.wild(rig.leader_range, rig.leader_bearing);
        }
        const auto& out = rig.tick_with_frames();
        EXPECT_EQ(out.status.mode, Mode::Follow);
        const double v = dbl(out.telemetry.v_cmd), w = dbl(out.telemetry.omega_cmd);
        run.max_abs_v = std::max(run.max_abs_v, std::abs(v));
        run.max_abs_omega = std::max(run.max_abs_omega, std::abs(w));
        if (clean_v != nullptr) {
            run.max_dv = std::max(run.max_dv, std::abs(v - clean_v[i]));
            run.max_domega = std::max(run.max_domega, std::abs(w - clean_w[i]));
        }
        if (v_out != nullptr) {
            v_out[i] = v;
            w_out[i] = w;
        }
    }
    return run;
}

TYPED_TEST(GateTyped, InTheStepOutliersBarelyChangeThePaperLawsCommands) {
    static double v[2000], w[2000];
    const StepRun clean = follow_track<TypeParam>(0.0, true, nullptr, nullptr, v, w);
    const StepRun gated = follow_track<TypeParam>(0.05, true, v, w);
    const StepRun open = follow_track<TypeParam>(0.05, false, v, w);
    std::printf("clean max |v| %.3f |w| %.3f; 5%% outliers gated: max dv %.3f dw %.3f; "
                "ungated: max dv %.3f dw %.3f\n",
                clean.max_abs_v, clean.max_abs_omega, gated.max_dv, gated.max_domega, open.max_dv,
                open.max_domega);
    // Gated, a dropped frame only delays the next command by a frame.
    EXPECT_LT(gated.max_dv, 0.2 * clean.max_abs_v);
    EXPECT_LT(gated.max_domega, 0.2 * clean.max_abs_omega);
    // Without the gate the wild frames drive the law (so the test can tell the difference).
    EXPECT_GT(open.max_dv, 3.0 * gated.max_dv);
}

TYPED_TEST(GateTyped, AnOcclusionStopsTheRobotAndTheLeaderIsFollowedAgainWhereverItReappears) {
    Rig<TypeParam> rig;
    rig.leader_present = true;
    rig.leader_range = 1.5;
    rig.tick(ModeRequest::Follow);
    for (int i = 0; i < 200; ++i) rig.tick_with_frames();
    ASSERT_EQ(rig.out.status.mode, Mode::Follow);
    ASSERT_GT(dbl(rig.out.telemetry.v_cmd), 0.1);
    // Occluded for 2 s: the last frame stays on the bus, ageing.
    int lost_at = -1, stopped_at = -1;
    for (int i = 1; i <= 200; ++i) {
        rig.leader_age_us += kControlPeriodUs;
        const auto& out = rig.tick();
        if (lost_at < 0 && out.status.mode == Mode::LeaderLost) lost_at = i;
        if (stopped_at < 0 && std::abs(dbl(out.telemetry.v_cmd)) <= 0.02) stopped_at = i;
        ASSERT_EQ(out.status.fault, 0);
    }
    std::printf("occlusion: LEADER_LOST after %d ms, v_cmd <= 0.02 after %d ms\n", lost_at * 10,
                stopped_at * 10);
    ASSERT_GT(lost_at, 0);
    EXPECT_LE(lost_at, 50);
    ASSERT_GT(stopped_at, 0);
    EXPECT_LE(stopped_at, 150);
    // It reappears 1 m further and to the side: FOLLOW with the first frame.
    rig.leader_age_us = 40000;
    rig.leader_range = 2.5;
    rig.leader_bearing = 0.6;
    int follow_at = -1;
    for (int i = 1; i <= 50 && follow_at < 0; ++i) {
        if (rig.tick_with_frames().status.mode == Mode::Follow) follow_at = i;
    }
    std::printf("reappearance elsewhere: FOLLOW after %d ms\n", follow_at * 10);
    ASSERT_GT(follow_at, 0);
    EXPECT_LE(follow_at, 50);
}

}  // namespace
