// host_sim/sim/metrics.cpp on synthetic rows whose figures are known by construction: settle
// and reach times, max and RMS errors, the truth-based posture figures (height, pitch, roll,
// the estimate's error against the truth, wheel slip), and the set-up never counting.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "host_sim/sim/metrics.hpp"

namespace {

using mht::Mode;
using mht::sim::compute_metrics;
using mht::sim::RunMetrics;
using mht::sim::SampleRow;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// Rows every 10 ms from t = -1 s (the set-up) to t = end_s, all errors 0, posture on its
// setpoint and the estimate equal to the truth, FOLLOW from t = 0; `shape` then sets each row.
std::vector<SampleRow> rows(double end_s, const std::function<void(SampleRow&)>& shape) {
    std::vector<SampleRow> out;
    for (int i = -100; i <= static_cast<int>(std::lround(end_s * 100)); ++i) {
        SampleRow r{};
        r.t_s = i / 100.0;
        r.range_m = 1.0;
        r.mode = r.t_s < 0 ? Mode::Posture : Mode::Follow;
        r.height_cmd_m = r.height_m = r.height_est_m = 0.409;
        shape(r);
        out.push_back(r);
    }
    return out;
}

TEST(SimMetrics, SettleTimeIsWhenTheErrorsEnterTheBandForGood) {
    // Leader stops at 2 s; range error 0.2 m until 3 s, then 0.01 m: settled 1.00 s after.
    auto settled = rows(8.0, [](SampleRow& r) { r.range_error_m = r.t_s < 2.995 ? 0.2 : 0.01; });
    RunMetrics m = compute_metrics(settled, {2.0});
    ASSERT_TRUE(m.settle_time_s.has_value());
    EXPECT_NEAR(*m.settle_time_s, 1.0, 1e-9);

    // One bearing excursion (3 deg, band 2) at 4.00 s: in the band for good only from 4.01 s.
    auto relapse = rows(8.0, [](SampleRow& r) {
        r.range_error_m = r.t_s < 2.995 ? 0.2 : 0.01;
        r.bearing_error_deg = std::abs(r.t_s - 4.0) < 0.001 ? -3.0 : 0.5;
    });
    m = compute_metrics(relapse, {2.0});
    ASSERT_TRUE(m.settle_time_s.has_value());
    EXPECT_NEAR(*m.settle_time_s, 2.01, 1e-9);

    // Out of the band at the end: never settled.
    auto never = rows(8.0, [](SampleRow& r) { r.range_error_m = r.t_s < 7.995 ? 0.01 : 0.06; });
    EXPECT_FALSE(compute_metrics(never, {2.0}).settle_time_s.has_value());

    // In the band from before the stop: settled at once.
    auto always = rows(8.0, [](SampleRow& r) { r.range_error_m = 0.01; });
    EXPECT_NEAR(compute_metrics(always, {2.0}).settle_time_s.value_or(-1), 0.0, 1e-9);
}

TEST(SimMetrics, ReachTimeIsTheFirstManoeuvreRowInsideTheRangeBand) {
    // In the band during the set-up (ignored), 0.5 m off from 0 s, 0.04 m from 4.20 s.
    auto r = rows(10.0, [](SampleRow& row) {
        row.range_error_m = row.t_s < 0 ? 0.0 : (row.t_s < 4.195 ? 0.5 : 0.04);
    });
    const RunMetrics m = compute_metrics(r, {0.0});
    ASSERT_TRUE(m.reach_time_s.has_value());
    EXPECT_NEAR(*m.reach_time_s, 4.2, 1e-9);
    auto never = rows(5.0, [](SampleRow& row) { row.range_error_m = -0.051; });
    EXPECT_FALSE(compute_metrics(never, {0.0}).reach_time_s.has_value());
}

TEST(SimMetrics, MaxAndRmsErrorsOverTheManoeuvreOnly) {
    // Manoeuvre rows alternate +0.3 / -0.4 m (1001 rows: 501 of +0.3, 500 of -0.4); bearing
    // -3 deg everywhere but 7 deg at 6.00 s; the set-up's 5 m and 90 deg do not count.
    auto r = rows(10.0, [](SampleRow& row) {
        if (row.t_s < 0) {
            row.range_error_m = 5.0;
            row.bearing_error_deg = 90.0;
            return;
        }
        const long i = std::lround(row.t_s * 100);
        row.range_error_m = i % 2 == 0 ? 0.3 : -0.4;
        row.bearing_error_deg = i == 600 ? 7.0 : -3.0;
    });
    const RunMetrics m = compute_metrics(r, {10.0});
    EXPECT_NEAR(m.max_range_error_m, 0.4, 1e-12);
    EXPECT_NEAR(m.max_range_error_time_s, 0.01, 1e-9);  // the first -0.4
    EXPECT_NEAR(m.rms_range_error_m, std::sqrt((501 * 0.09 + 500 * 0.16) / 1001.0), 1e-12);
    EXPECT_NEAR(m.max_bearing_error_deg, 7.0, 1e-12);
    EXPECT_NEAR(m.max_bearing_error_time_s, 6.0, 1e-9);
    EXPECT_NEAR(m.rms_bearing_error_deg, std::sqrt((1000 * 9.0 + 49.0) / 1001.0), 1e-12);
    EXPECT_NEAR(m.final_range_error_m, 0.3, 1e-12);
    EXPECT_NEAR(m.final_bearing_error_deg, -3.0, 1e-12);
    EXPECT_NEAR(m.min_range_m, 1.0, 1e-12);
}

TEST(SimMetrics, HeightErrorIsTheTruthAgainstTheSetpointOverTheLastFiveSeconds) {
    // Truth 1 cm high until 4 s, then 3 mm low (the last 5 s of a 10 s run lie after 4 s);
    // the estimate sits on the setpoint all along, so it is 3 mm off the truth at the end.
    auto r = rows(10.0, [](SampleRow& row) {
        row.height_m = row.height_cmd_m + (row.t_s < 4.0 ? 0.01 : -0.003);
        if (row.t_s < 0) row.height_m = 0.38;  // the set-up's 2.9 cm do not count
    });
    const RunMetrics m = compute_metrics(r, {0.0});
    EXPECT_NEAR(m.height_error_ss_m, 0.003, 1e-12);
    EXPECT_NEAR(m.max_height_error_m, 0.01, 1e-12);
    EXPECT_NEAR(m.height_estimate_error_ss_m, 0.003, 1e-12);
}

TEST(SimMetrics, PitchAndRollFiguresCompareTheTruthWithSetpointAndEstimate) {
    auto r = rows(10.0, [](SampleRow& row) {
        const long i = std::lround(row.t_s * 100);
        row.pitch_cmd_deg = 2.0;
        row.pitch_deg = i == 300 ? 4.5 : 2.2;  // 2.5 deg off the setpoint once
        row.pitch_est_deg = row.pitch_deg + (i == 700 ? -1.25 : 0.5);
        row.roll_deg = -0.4;
        row.roll_est_deg = 0.1;
        if (row.t_s < 0) row.pitch_deg = row.roll_deg = 30.0;  // the set-up does not count
    });
    const RunMetrics m = compute_metrics(r, {0.0});
    EXPECT_NEAR(m.max_pitch_error_deg, 2.5, 1e-12);
    EXPECT_NEAR(m.max_roll_error_deg, 0.4, 1e-12);
    EXPECT_NEAR(m.max_pitch_estimate_error_deg, 1.25, 1e-12);
    EXPECT_NEAR(m.max_roll_estimate_error_deg, 0.5, 1e-12);
}

TEST(SimMetrics, SlipIsTheLargestOfAnyWheelOnTheGround) {
    auto r = rows(5.0, [](SampleRow& row) {
        const long i = std::lround(row.t_s * 100);
        row.slip_long_mps = {0.01, -0.02, 0.0, 0.0};
        row.slip_lat_mps = {0.0, 0.0, 0.03, -0.01};
        if (i == 250) row.slip_long_mps[3] = -0.2;
        if (i == 100) row.slip_lat_mps = {kNan, kNan, kNan, kNan};  // all off the ground
        if (i == 101) row.slip_lat_mps[2] = kNan;
        if (row.t_s < 0) row.slip_long_mps[0] = 9.0;
    });
    const RunMetrics m = compute_metrics(r, {0.0});
    EXPECT_NEAR(m.max_slip_long_mps, 0.2, 1e-12);
    EXPECT_NEAR(m.max_slip_lat_mps, 0.03, 1e-12);
}

TEST(SimMetrics, TurnRateRatioIsTheLeastSquaresGainWhileTheLeaderMoves) {
    // While the leader moves (to 5 s) the robot turns at half the command; after, at 3x.
    auto r = rows(10.0, [](SampleRow& row) {
        row.omega_cmd_dps = row.t_s < 0 ? 20.0 : 4.0 + std::sin(row.t_s);
        row.omega_dps = row.t_s <= 5.0 ? 0.5 * row.omega_cmd_dps : 3.0 * row.omega_cmd_dps;
        if (row.t_s < 0) row.omega_dps = 0.0;  // not FOLLOW
    });
    const RunMetrics m = compute_metrics(r, {5.0});
    ASSERT_TRUE(m.turn_rate_ratio.has_value());
    EXPECT_NEAR(*m.turn_rate_ratio, 0.5, 1e-12);
}

TEST(SimMetrics, NoRowsGiveZerosAndNoTimes) {
    const RunMetrics m = compute_metrics({}, {1.0});
    EXPECT_FALSE(m.settle_time_s.has_value());
    EXPECT_FALSE(m.reach_time_s.has_value());
    EXPECT_EQ(m.height_error_ss_m, 0.0);
    EXPECT_EQ(m.leader_stop_time_s, 1.0);
}

}  // namespace
