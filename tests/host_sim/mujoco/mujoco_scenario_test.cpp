// mht_sim --plant mujoco closed loop: the paper's manoeuvres with the paper's and the enhanced
// controller settle on the multibody plant, and a run is repeatable byte for byte (same seed -> same
// timeseries.csv and metrics.json, wall time aside).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "tests/host_sim/app/scenario_support.hpp"

namespace {

using namespace mht::scenario_test;
using nlohmann::json;

json run_ok(const std::string& args, const std::string& name) {
    const SimRun r = run_sim(args, name);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return read_metrics(r);
}

double num(const json& m, const char* key) { return m[key].get<double>(); }

TEST(MujocoScenario, QuarterCircleWithThePaperControllerSettles) {
    // 80 s: room for a plant that turns worse than the robot (with Coulomb tyres the paper law
    // was back at the setpoint only ~36 s after the stop); with the twin's tyre law
    // (tyre_contact.hpp) it is back 12.4 s after (seed 1).
    const json m = run_ok("--scenario quarter_circle --plant mujoco --controller paper --duration 80",
                          "mujoco_quarter_circle");
    ASSERT_TRUE(m.is_object());
    EXPECT_EQ(m["plant"], "mujoco");
    std::printf("quarter_circle/mujoco: max range error %.3f m, max bearing error %.1f deg, settle %s s "
                "(paper sim 0.46 m, 37 deg, 19 s; robot 0.42 m, 22 deg, 10 s), %.1fx real time\n",
                num(m, "max_range_error_m"), num(m, "max_bearing_error_deg"), m["settle_time_s"].dump().c_str(),
                num(m, "sim_time_s") / num(m, "wall_time_s"));
    ASSERT_FALSE(m["settle_time_s"].is_null());
    EXPECT_LE(std::abs(num(m, "final_range_error_m")), 0.05);
    EXPECT_LE(std::abs(num(m, "final_bearing_error_deg")), 2.0);
    EXPECT_GE(num(m, "min_range_m"), 0.5);
    EXPECT_TRUE(m["faults"].empty()) << m["faults"].dump();
    // The multibody robot resists skid-steering: it lags the leader by more than it reaches
    // the setpoint by, as the paper's simulation did.
    EXPECT_GT(num(m, "max_bearing_error_deg"), 10.0);
}

// Issue 14, item 3: the paper's controller on the MuJoCo twin lands within +-30% of the
// physical robot's quarter circle (paper Fig. 9: max range error 0.42 m, max bearing error
// 22 deg, back at the setpoint 10 s after the leader stops), every seed 1-5.
TEST(MujocoScenario, QuarterCircleWithThePaperControllerIsWithinThirtyPercentOfTheRobot) {
    struct Band {
        const char* key;
        double paper;
    };
    const Band bands[] = {{"max_range_error_m", 0.42}, {"max_bearing_error_deg", 22.0}, {"settle_time_s", 10.0}};
    std::vector<std::vector<double>> figures(3);
    for (int seed = 1; seed <= 5; ++seed) {
        const json m = run_ok("--scenario quarter_circle --plant mujoco --controller paper --calibration physical --seed " +
                                  std::to_string(seed),
                              "mujoco_quarter_circle_band_" + std::to_string(seed));
        ASSERT_TRUE(m.is_object());
        for (size_t i = 0; i < 3; ++i) {
            const json& v = m[bands[i].key];
            const double x = v.is_null() ? INFINITY : v.get<double>();  // never settled
            figures[i].push_back(x);
            EXPECT_NEAR(x, bands[i].paper, 0.3 * bands[i].paper) << bands[i].key << ", seed " << seed;
        }
    }
    for (size_t i = 0; i < 3; ++i) {
        std::vector<double> f = figures[i];
        std::sort(f.begin(), f.end());
        std::printf("quarter_circle/mujoco/paper %s: median %.3f, worst %.3f (robot %.2f +-30%%)\n", bands[i].key, f[2],
                    std::abs(f.front() - bands[i].paper) > std::abs(f.back() - bands[i].paper) ? f.front() : f.back(),
                    bands[i].paper);
    }
}

TEST(MujocoScenario, RampWithThePaperControllerSettlesLevelAndAtHeight) {
    const json m = run_ok("--scenario ramp --plant mujoco --controller paper", "mujoco_ramp");
    ASSERT_TRUE(m.is_object());
    std::printf("ramp/mujoco: reach %s s (paper robot 9), settle %s s, max pitch error %.2f deg (paper 3), "
                "max roll error %.2f deg, height ss error %.4f m (paper 0.004)\n",
                m["reach_time_s"].dump().c_str(), m["settle_time_s"].dump().c_str(), num(m, "max_pitch_error_deg"),
                num(m, "max_roll_error_deg"), num(m, "height_error_ss_m"));
    ASSERT_FALSE(m["settle_time_s"].is_null());
    EXPECT_LE(std::abs(num(m, "final_range_error_m")), 0.05);
    EXPECT_LE(num(m, "max_roll_error_deg"), 1.0);
    EXPECT_LE(num(m, "max_pitch_error_deg"), 6.0);
    // The posture controller holds the height it measures within the paper's 0.004 m. The true
    // height is low where the robot straddles the ramp's top: the rear wheels sit ~0.035 m
    // below the platform, the mean contact depth the law holds half that (paper_ramp_test.cpp;
    // the terrain-aware posture law is issue 15's): bounded by that geometry, 0.02 m.
    EXPECT_LE(regulation_error_ss_m(out_dir_for("mujoco_ramp")), 0.004);
    EXPECT_LE(num(m, "height_error_ss_m"), 0.02);
    EXPECT_TRUE(m["faults"].empty()) << m["faults"].dump();
}

// The enhanced controller (firmware/control/enhanced_*) against physics it was not tuned on: its
// turn-rate servo pushes the skid-resisting multibody robot round the quarter circle, and it
// settles long before the paper controller does on this plant (16.9 s, seed 1). Until bb22ea7
// it parked with the lateral error inside 2.5 x dead_zone_y (2.9 deg at 1 m), and on MuJoCo the
// robot, still turning for ~2 s after it parked, rested at 2.17 deg: never settled.
TEST(MujocoScenario, QuarterCircleWithTheEnhancedControllerSettles) {
    const json m = run_ok("--scenario quarter_circle --plant mujoco --controller enhanced", "mujoco_quarter_circle_enh");
    ASSERT_TRUE(m.is_object());
    EXPECT_EQ(m["controller"], "enhanced");
    std::printf("quarter_circle/mujoco/enhanced: max range error %.3f m, max bearing error %.1f deg, settle %s s, "
                "final %.3f m %.2f deg, turn rate ratio %.2f\n",
                num(m, "max_range_error_m"), num(m, "max_bearing_error_deg"), m["settle_time_s"].dump().c_str(),
                num(m, "final_range_error_m"), num(m, "final_bearing_error_deg"), num(m, "turn_rate_ratio"));
    ASSERT_FALSE(m["settle_time_s"].is_null());
    EXPECT_LE(num(m, "settle_time_s"), 8.0);
    EXPECT_LE(std::abs(num(m, "final_range_error_m")), 0.05);
    EXPECT_LE(std::abs(num(m, "final_bearing_error_deg")), 2.0);
    EXPECT_LE(num(m, "max_range_error_m"), 0.8);
    EXPECT_GE(num(m, "min_range_m"), 0.5);
    EXPECT_TRUE(m["faults"].empty()) << m["faults"].dump();
}

TEST(MujocoScenario, RampWithTheEnhancedControllerSettlesLevelAndAtHeight) {
    const json m = run_ok("--scenario ramp --plant mujoco --controller enhanced", "mujoco_ramp_enh");
    ASSERT_TRUE(m.is_object());
    std::printf("ramp/mujoco/enhanced: reach %s s (paper robot 9), settle %s s, max pitch error %.2f deg, "
                "max roll error %.2f deg, height ss error %.4f m\n",
                m["reach_time_s"].dump().c_str(), m["settle_time_s"].dump().c_str(), num(m, "max_pitch_error_deg"),
                num(m, "max_roll_error_deg"), num(m, "height_error_ss_m"));
    ASSERT_FALSE(m["settle_time_s"].is_null());
    EXPECT_LE(num(m, "settle_time_s"), 9.0);
    EXPECT_LE(std::abs(num(m, "final_range_error_m")), 0.05);
    EXPECT_GE(num(m, "min_range_m"), 0.5);
    EXPECT_LE(num(m, "max_roll_error_deg"), 1.0);
    EXPECT_LE(num(m, "max_pitch_error_deg"), 6.0);
    EXPECT_LE(regulation_error_ss_m(out_dir_for("mujoco_ramp_enh")), 0.004);
    EXPECT_LE(num(m, "height_error_ss_m"), 0.02);  // the straddle geometry, as above
    EXPECT_TRUE(m["faults"].empty()) << m["faults"].dump();
}

TEST(MujocoScenario, SameSeedGivesByteIdenticalOutputs) {
    const std::string args = "--scenario quarter_circle --plant mujoco --duration 4 --seed ";
    const SimRun a = run_sim(args + "3", "mujoco_repeat_a");
    const SimRun b = run_sim(args + "3", "mujoco_repeat_b");
    const SimRun c = run_sim(args + "4", "mujoco_repeat_c");
    ASSERT_EQ(a.exit_code, 0) << a.output;
    ASSERT_EQ(b.exit_code, 0) << b.output;
    ASSERT_EQ(c.exit_code, 0) << c.output;
    const std::string ta = read_text(a.out_dir + "/timeseries.csv");
    ASSERT_GT(ta.size(), 1000u);
    EXPECT_TRUE(ta == read_text(b.out_dir + "/timeseries.csv"));
    EXPECT_FALSE(ta == read_text(c.out_dir + "/timeseries.csv"));  // the seed matters
    json ma = read_metrics(a), mb = read_metrics(b);
    ma.erase("wall_time_s");
    mb.erase("wall_time_s");
    EXPECT_EQ(ma.dump(), mb.dump());
}

}  // namespace
