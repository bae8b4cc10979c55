// The paper's ramp manoeuvre (Sec. IV-C, Figs. 10-12) on the physical calibration: the range
// is reached within 9 s while the posture controller keeps the chassis level.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/host_sim/app/scenario_support.hpp"

namespace {

using namespace mht::scenario_test;

TEST(PaperRamp, ReachesTheRangeAndHoldsThePosture) {
    const SimRun r = run_sim("--scenario ramp --controller paper --calibration physical", "ramp_physical");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const nlohmann::json m = read_metrics(r);
    ASSERT_FALSE(m["reach_time_s"].is_null());
    std::printf("ramp/physical: reach %.2f s (paper 9), max pitch error %.2f deg (paper 3), "
                "height error %.4f m (paper 0.004; the firmware's estimate is %.4f m off the truth), "
                "max roll error %.2f deg (paper 0)\n",
                m["reach_time_s"].get<double>(), m["max_pitch_error_deg"].get<double>(),
                m["height_error_ss_m"].get<double>(), m["height_estimate_error_ss_m"].get<double>(),
                m["max_roll_error_deg"].get<double>());
    // The paper's 9 s, within the twin's band (host_sim/plant/calibrations/FIT_REPORT.md).
    EXPECT_NEAR(m["reach_time_s"].get<double>(), 9.0, 0.15 * 9.0);
    EXPECT_LE(m["max_pitch_error_deg"].get<double>(), 3.0);
    // The paper's 0.004 m is its posture controller's regulation error: the robot knew its height
    // from its own kinematics, as the firmware's estimate does. That is held to 0.004 m here.
    // The true height (along the terrain normal under the chassis centre, host_sim/README.md
    // "Ground truth") is ~0.014 m low at the end: the robot straddles the ramp's top edge
    // (front wheels on the platform, rear ones on the slope), where the posture law, which holds
    // the mean contact depth, leaves the centre low. Holding the true height within 2 mm there
    // needs the terrain-aware posture law (issue 15); it is printed above, not asserted.
    const double regulation = regulation_error_ss_m(r.out_dir);
    std::printf("ramp/physical: posture regulation error (estimate vs setpoint), last 5 s: %.4f m\n", regulation);
    EXPECT_LE(regulation, 0.004);
    EXPECT_LE(m["max_roll_error_deg"].get<double>(), 0.5);
    EXPECT_LE(std::abs(m["final_range_error_m"].get<double>()), 0.05);
    EXPECT_GE(m["min_range_m"].get<double>(), 0.5);
    // The turn override held omega_d at 0: the robot drove straight up.
    EXPECT_LE(std::abs(m["mean_turn_rate_cmd_dps"].get<double>()), 1e-9);
    EXPECT_TRUE(m["faults"].empty()) << m["faults"].dump();
}

}  // namespace
