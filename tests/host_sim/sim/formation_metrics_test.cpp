// A formation's metrics (host_sim/sim/formation_metrics.hpp) on synthetic rows whose answers
// are worked out by hand: per-follower errors, clearance to footprints and the leader's disc,
// string gain along a chain.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "host_sim/sim/formation_geometry.hpp"
#include "host_sim/sim/formation_metrics.hpp"

namespace {

using namespace mht::sim;

// n rows 0.01 s apart from t = 0, the robot at (x, y) heading 0, range error `err(i)`.
template <class F>
std::vector<SampleRow> rows(size_t n, double x, double y, F err) {
    std::vector<SampleRow> out(n);
    for (size_t i = 0; i < n; ++i) {
        SampleRow& r = out[i];
        r.t_s = 0.01 * static_cast<double>(i);
        r.x_m = x;
        r.y_m = y;
        r.range_m = 1.5 + err(i);
        r.range_error_m = err(i);
        r.mode = mht::Mode::Follow;
    }
    return out;
}

TEST(FormationMetrics, StringGainIsTheLargestBehindOverAheadRatio) {
    const size_t n = 100;
    // A chain leader -> a -> b -> c with max range errors 0.2, 0.1, 0.15: gains 0.5 and 1.5.
    const auto a = rows(n, -0.5, 0, [](size_t i) { return i == 10 ? 0.2 : 0.0; });
    const auto b = rows(n, -2.0, 0, [](size_t i) { return i == 20 ? -0.1 : 0.0; });
    const auto c = rows(n, -3.5, 0, [](size_t i) { return i == 30 ? 0.15 : 0.0; });
    const std::vector<LeaderPose> leader(n, LeaderPose{1.0, 0.0});
    const FormationMetrics m =
        compute_formation_metrics({{"a", "leader", -1, &a}, {"b", "a", 0, &b}, {"c", "b", 1, &c}}, leader, {100.0});
    ASSERT_EQ(m.followers.size(), 3u);
    EXPECT_DOUBLE_EQ(m.followers[0].run.max_range_error_m, 0.2);
    EXPECT_FALSE(m.followers[0].string_gain_range);  // follows the leader
    EXPECT_DOUBLE_EQ(*m.followers[1].string_gain_range, 0.5);
    EXPECT_DOUBLE_EQ(*m.followers[2].string_gain_range, 1.5);
    EXPECT_DOUBLE_EQ(*m.string_gain_range, 1.5);
}

TEST(FormationMetrics, ClearanceCountsEveryOtherFootprintAndTheLeader) {
    const size_t n = 10;
    // a 1.5 m behind the leader's disc; b beside a, 0.9 m centre to centre, for one row only.
    const auto a = rows(n, -0.5, 0, [](size_t) { return 0.0; });
    auto b = rows(n, -0.5, -3.0, [](size_t) { return 0.0; });
    b[5].y_m = -0.9;
    const std::vector<LeaderPose> leader(n, LeaderPose{1.0, 0.0});
    const FormationMetrics m = compute_formation_metrics({{"a", "leader", -1, &a}, {"b", "leader", -1, &b}}, leader, {0.0});
    const double to_leader = 1.5 - kFootprintHalfLengthM - kLeaderRadiusM;  // 0.85
    const double side = 0.9 - 2 * kFootprintHalfWidthM;                       // 0.24
    EXPECT_NEAR(m.followers[0].min_clearance_m, std::min(to_leader, side), 1e-12);
    EXPECT_NEAR(m.followers[1].min_clearance_m, side, 1e-12);
    EXPECT_NEAR(m.min_clearance_m, side, 1e-12);
    EXPECT_FALSE(m.string_gain_range);  // no follower follows a follower
}

TEST(FormationMetrics, AFlawlessLeaderGivesNoRatio) {
    const size_t n = 10;
    const auto a = rows(n, -0.5, 0, [](size_t) { return 0.0; });
    const auto b = rows(n, -2.0, 0, [](size_t) { return 0.1; });
    const std::vector<LeaderPose> leader(n, LeaderPose{1.0, 0.0});
    const FormationMetrics m = compute_formation_metrics({{"a", "leader", -1, &a}, {"b", "a", 0, &b}}, leader, {0.0});
    EXPECT_FALSE(m.followers[1].string_gain_range);
    EXPECT_FALSE(m.string_gain_range);
}

TEST(FormationMetrics, JsonHasTheIssuesKeys) {
    const size_t n = 10;
    const auto a = rows(n, -0.5, 0, [](size_t) { return 0.1; });
    const auto b = rows(n, -2.0, 0, [](size_t) { return 0.05; });
    const std::vector<LeaderPose> leader(n, LeaderPose{1.0, 0.0});
    nlohmann::json j;
    add_formation_json(compute_formation_metrics({{"a", "leader", -1, &a}, {"b", "a", 0, &b}}, leader, {0.0}), j);
    ASSERT_EQ(j["followers"].size(), 2u);
    for (const char* key : {"name", "follows", "max_range_error_m", "max_bearing_error_deg", "settle_time_s",
                            "min_range_m", "min_clearance_m"})
        EXPECT_TRUE(j["followers"][1].contains(key)) << key;
    EXPECT_EQ(j["followers"][1]["follows"], "a");
    EXPECT_DOUBLE_EQ(j["string_gain_range"].get<double>(), 0.5);
    EXPECT_TRUE(j.contains("min_clearance_m"));
}

TEST(FormationMetrics, RowsOfDifferentLengthsAreRefused) {
    const auto a = rows(10, -0.5, 0, [](size_t) { return 0.0; });
    const std::vector<LeaderPose> leader(9, LeaderPose{1.0, 0.0});
    EXPECT_THROW(compute_formation_metrics({{"a", "leader", -1, &a}}, leader, {0.0}), std::invalid_argument);
}

}  // namespace
