// The paper's other flat manoeuvres (linear, corner, perpendicular; defined in
// host_sim/scenarios/): the follower converges to the formation and never runs into the leader.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/host_sim/app/scenario_support.hpp"

namespace {

using namespace mht::scenario_test;

class FlatManoeuvre : public ::testing::TestWithParam<const char*> {};

TEST_P(FlatManoeuvre, ConvergesWithoutCollision) {
    const std::string name = GetParam();
    const SimRun r = run_sim("--scenario " + name + " --controller paper --calibration physical", name);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const nlohmann::json m = read_metrics(r);
    std::printf("%s/physical: max range error %.3f m, max bearing error %.1f deg, settle %s s, "
                "min range %.2f m\n",
                name.c_str(), m["max_range_error_m"].get<double>(), m["max_bearing_error_deg"].get<double>(),
                m["settle_time_s"].dump().c_str(), m["min_range_m"].get<double>());
    ASSERT_FALSE(m["settle_time_s"].is_null());
    EXPECT_LE(m["settle_time_s"].get<double>(), 15.0);
    EXPECT_LE(std::abs(m["final_range_error_m"].get<double>()), 0.05);
    EXPECT_LE(std::abs(m["final_bearing_error_deg"].get<double>()), 2.0);
    EXPECT_GE(m["min_range_m"].get<double>(), 0.5);
    EXPECT_GT(m["max_range_error_m"].get<double>(), 0.1) << "the leader did move away";
    EXPECT_TRUE(m["faults"].empty()) << m["faults"].dump();
}

INSTANTIATE_TEST_SUITE_P(Paper, FlatManoeuvre, ::testing::Values("linear", "corner", "perpendicular"));

}  // namespace
