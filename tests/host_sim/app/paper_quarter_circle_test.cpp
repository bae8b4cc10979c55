// The paper's flat-terrain manoeuvre (Sec. IV-B): the quarter circle with the paper's
// controller, on the physical calibration (the robot, Fig. 9) and on lms (the LMS model,
// Fig. 8). Each figure is printed next to the paper's.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/host_sim/app/scenario_support.hpp"

namespace {

using namespace mht::scenario_test;
using nlohmann::json;

// `tag` keeps the output directories of tests running in parallel apart.
json run_quarter_circle(const std::string& calibration, const std::string& tag) {
    const SimRun r = run_sim("--scenario quarter_circle --controller paper --calibration " + calibration,
                             "quarter_circle_" + calibration + "_" + tag);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return read_metrics(r);
}

TEST(PaperQuarterCircle, PhysicalSettlesAndErrorsGrowThenFall) {
    const json m = run_quarter_circle("physical", "settle");
    ASSERT_TRUE(m.is_object());
    std::printf("quarter_circle/physical: max range error %.3f m (paper robot 0.42), max bearing "
                "error %.1f deg (paper robot 22), settle %s s after the stop (paper robot 10)\n",
                m["max_range_error_m"].get<double>(), m["max_bearing_error_deg"].get<double>(),
                m["settle_time_s"].dump().c_str());
    ASSERT_FALSE(m["settle_time_s"].is_null());
    EXPECT_LE(std::abs(m["final_range_error_m"].get<double>()), 0.05);
    EXPECT_LE(std::abs(m["final_bearing_error_deg"].get<double>()), 2.0);
    // The range error grows while the leader moves: its maximum comes well after the start,
    // and at the leader's stop the error is still most of it; then it falls.
    const double stop = m["leader_stop_time_s"].get<double>();
    EXPECT_NEAR(stop, 18.0, 1e-6);
    EXPECT_GT(m["max_range_error_time_s"].get<double>(), 2.0);
    EXPECT_LE(m["max_range_error_time_s"].get<double>(), stop + 0.5);
    EXPECT_GT(m["range_error_at_leader_stop_m"].get<double>(), 0.15);
    EXPECT_GT(m["range_error_at_leader_stop_m"].get<double>(), 0.5 * m["max_range_error_m"].get<double>());
    EXPECT_LT(std::abs(m["final_range_error_m"].get<double>()),
              0.2 * m["range_error_at_leader_stop_m"].get<double>());
    EXPECT_GE(m["min_range_m"].get<double>(), 0.5);
    EXPECT_TRUE(m["faults"].empty()) << m["faults"].dump();
}

TEST(PaperQuarterCircle, LmsTurnsShortOfTheCommandAndLagsMoreInBearing) {
    const json phys = run_quarter_circle("physical", "compare");
    const json lms = run_quarter_circle("lms", "compare");
    ASSERT_TRUE(phys.is_object());
    ASSERT_TRUE(lms.is_object());
    ASSERT_FALSE(lms["turn_rate_ratio"].is_null());
    const double ratio_lms = lms["turn_rate_ratio"].get<double>();
    const double ratio_phys = phys["turn_rate_ratio"].get<double>();
    std::printf("quarter_circle/lms: actual/desired turning rate %.2f (physical %.2f); max range "
                "error %.3f m (paper sim 0.46), max bearing error %.1f deg (paper sim 37; physical "
                "%.1f), settle %s s (paper sim 19)\n",
                ratio_lms, ratio_phys, lms["max_range_error_m"].get<double>(),
                lms["max_bearing_error_deg"].get<double>(), phys["max_bearing_error_deg"].get<double>(),
                lms["settle_time_s"].dump().c_str());
    // The paper: the LMS model's "actual turning rate was significantly lower than the desired
    // turning rate" (taken as more than 20% short), lower than the robot's, and it lagged more
    // in bearing (37 against 22 deg, 1.7x; the twin's lms reaches 1.2x: host_sim/plant/
    // calibrations/FIT_REPORT.md, its bearing band is not met).
    EXPECT_LT(ratio_lms, 0.8);
    EXPECT_LT(ratio_lms, ratio_phys);
    EXPECT_GT(lms["max_bearing_error_deg"].get<double>(), 1.1 * phys["max_bearing_error_deg"].get<double>());
    EXPECT_GE(lms["min_range_m"].get<double>(), 0.5);
}

}  // namespace
