// Issue 19 item 2: with --sensor vision the pan-tilt unit searches for a leader the tracker
// has not locked on, and acquires it: at start-up (a leader partly or wholly outside the
// 62 deg image, inside the +-60 deg bearings the sensor covers) and after the ball left the
// view (LEADER_LOST, then FOLLOW again). Requirement: the follower then closes the gap to the
// settle band (|range error| <= 0.05 m, |bearing error| <= 2 deg; host_sim/README.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/host_sim/app/scenario_support.hpp"

namespace {

using namespace mht::scenario_test;

const std::string kVision = " --sensor vision --vision-size 320x240";

struct StillLeader {
    double x, y;  // m, world; the robot starts at the origin heading +x
};

class VisionAcquisition : public ::testing::TestWithParam<StillLeader> {};

TEST_P(VisionAcquisition, SearchFindsAndSettles) {
    const StillLeader l = GetParam();
    char name[64];
    std::snprintf(name, sizeof name, "vision_acquire_%g_%g", l.x, l.y);
    char csv[128];
    // 40 s: the paper law on the twin turns onto a still leader 27-60 deg off in up to ~25 s.
    std::snprintf(csv, sizeof csv, "t,x,y\n0,%g,%g\n40,%g,%g\n", l.x, l.y, l.x, l.y);
    const std::string path = out_dir_for("vision_acquire_inputs") + "/" + name + ".csv";
    write_text(path, csv);
    const SimRun r = run_sim("--leader-csv " + path + " --range 1 --bearing 0 --duration 40" + kVision, name);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const nlohmann::json m = read_metrics(r);
    ASSERT_FALSE(m["settle_time_s"].is_null()) << r.output;
    EXPECT_LE(std::fabs(m["final_range_error_m"].get<double>()), 0.05) << r.output;
    EXPECT_LE(std::fabs(m["final_bearing_error_deg"].get<double>()), 2.0) << r.output;
    EXPECT_EQ(m["mode_changes"].back()["to"], "FOLLOW") << m["mode_changes"].dump();
}

std::string case_name(const ::testing::TestParamInfo<StillLeader>& info) {
    static const char* names[] = {"edge_left_27deg", "edge_right_27deg", "outside_left_60deg", "outside_right_60deg"};
    return names[info.index];
}

// (1, +-0.5): 26.6 deg, the ball cut by the image's edge (half-width 31 deg); (1, +-1.73):
// 60 deg at 2 m, wholly outside the image.
INSTANTIATE_TEST_SUITE_P(OutOfTheImage, VisionAcquisition,
                         ::testing::Values(StillLeader{1, 0.5}, StillLeader{1, -0.5}, StillLeader{1, 1.732},
                                           StillLeader{1, -1.732}),
                         case_name);

// The leader leaps 100 deg to the left 2 s in (faster than the unit follows): LEADER_LOST,
// then the search finds it and the firmware follows again.
TEST(VisionSearch, ReacquiresALeaderThatLeftTheView) {
    const std::string csv = out_dir_for("vision_reacquire") + "_leader.csv";
    write_text(csv, "t,x,y\n0,1.5,0\n2.0,1.5,0\n2.05,-0.35,2.0\n12,-0.35,2.0\n");
    const SimRun r = run_sim("--scenario quarter_circle --duration 12 --leader-csv " + csv + kVision, "vision_reacquire");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const nlohmann::json m = read_metrics(r);
    double lost_at = -1, back_at = -1;
    for (const auto& c : m["mode_changes"]) {
        if (c["to"] == "LEADER_LOST" && lost_at < 0) lost_at = c["t_s"].get<double>();
        if (c["to"] == "FOLLOW" && lost_at >= 0) back_at = c["t_s"].get<double>();
    }
    EXPECT_GT(lost_at, 2.0) << m["mode_changes"].dump();
    ASSERT_GT(back_at, lost_at) << "never re-acquired: " << m["mode_changes"].dump();
    // One round of looks covers +-159 deg: 1 s wait + 9 looks of 0.3 s dwell and < 0.5 s slew.
    EXPECT_LT(back_at - 2.0, 1.0 + 9 * 0.8) << m["mode_changes"].dump();
    EXPECT_EQ(m["mode_changes"].back()["to"], "FOLLOW");
}

}  // namespace
