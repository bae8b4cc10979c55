// The hydraulic twin reproduces the paper's figures with the paper's controller and one gain
// set (host_sim/README.md, "The twin"): each band below holds for every seed 1-5; the worst
// and the median seed are printed beside the paper's figure.
//   physical (the robot, Figs. 9, 11, 12): quarter circle 0.42 m +-15%, 22 deg +-20%, back at
//     the setpoint 10 s +-30% after the leader stops; ramp: range reached after 9 s +-15%,
//     max pitch error 3 deg +-30%
//   lms (the LMS simulation, Fig. 8): quarter circle 0.46 m +-15%, 37 deg +-20%, back at the
//     setpoint 19 s +-30% after the leader stops
//   and the shape: the range error is at its largest when the leader stops (0.42 / 0.46 m)
// Every run selects the paper's posture law (host_sim/params/paper_posture_law.json,
// posture.law 0): the paper's robot and its simulation ran that law, so the figures are its.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "tests/host_sim/app/scenario_support.hpp"

namespace {

using namespace mht::scenario_test;
using nlohmann::json;

// `tag` keeps the output folders of tests that ctest runs in parallel apart.
std::vector<json> runs(const std::string& scenario, const std::string& calibration, const std::string& tag = "") {
    std::vector<json> out;
    for (int seed = 1; seed <= 5; ++seed) {
        const SimRun r = run_sim("--scenario " + scenario + " --controller paper --calibration " + calibration +
                                     " --params " + MHT_SOURCE_DIR + "/host_sim/params/paper_posture_law.json" +
                                     " --seed " + std::to_string(seed),
                                 "twin_" + scenario + "_" + calibration + tag + "_" + std::to_string(seed));
        EXPECT_EQ(r.exit_code, 0) << r.output;
        out.push_back(read_metrics(r));
    }
    return out;
}

// Every seed's figure within target +-tolerance (relative); a run that never reaches or
// settles (null) is out of every band.
void expect_band(const std::vector<json>& ms, const char* key, double target, double tolerance,
                 const char* what) {
    std::vector<double> v;
    for (const json& m : ms) {
        ASSERT_TRUE(m.is_object());
        ASSERT_FALSE(m[key].is_null()) << what << ": " << key << " is null (never reached)";
        v.push_back(m[key].get<double>());
    }
    std::vector<double> sorted = v;
    std::sort(sorted.begin(), sorted.end());
    const double worst = *std::max_element(v.begin(), v.end(), [&](double a, double b) {
        return std::abs(a - target) < std::abs(b - target);
    });
    std::printf("%s %s: paper %g, band +-%.0f%%; median %.3f, worst %.3f (seeds 1-5: %.3f %.3f %.3f %.3f %.3f)\n",
                what, key, target, 100.0 * tolerance, sorted[2], worst, v[0], v[1], v[2], v[3], v[4]);
    for (size_t i = 0; i < v.size(); ++i)
        EXPECT_NEAR(v[i], target, tolerance * target) << what << " " << key << ", seed " << i + 1;
}

TEST(TwinCalibration, PhysicalQuarterCircleIsThePapersRobot) {
    const std::vector<json> ms = runs("quarter_circle", "physical");
    expect_band(ms, "max_range_error_m", 0.42, 0.15, "quarter_circle/physical");
    expect_band(ms, "max_bearing_error_deg", 22.0, 0.20, "quarter_circle/physical");
    expect_band(ms, "settle_time_s", 10.0, 0.30, "quarter_circle/physical");
    expect_band(ms, "range_error_at_leader_stop_m", 0.42, 0.15, "quarter_circle/physical");
    // As on the robot: the errors grow while the leader moves and fall after it stops.
    for (const json& m : ms) {
        const double stop = m["leader_stop_time_s"].get<double>();
        EXPECT_GT(m["max_range_error_time_s"].get<double>(), 2.0);
        EXPECT_LE(m["max_range_error_time_s"].get<double>(), stop + 1.0);
        EXPECT_LE(std::abs(m["final_range_error_m"].get<double>()), 0.05);
    }
}

TEST(TwinCalibration, PhysicalRampIsThePapersRobot) {
    const std::vector<json> ms = runs("ramp", "physical");
    expect_band(ms, "reach_time_s", 9.0, 0.15, "ramp/physical");
    expect_band(ms, "max_pitch_error_deg", 3.0, 0.30, "ramp/physical");
}

// The LMS run (no dead-zones, the model's 1.4 m/s and 22 deg/s, the set-up's 3 deg turn), and
// the paper's own comparison: with the same gains the high-skid model lags more in bearing and
// settles later than the robot. The twin's bearing lag per metre of range lag is ~57 deg/m
// whatever the plant parameter (the paper's LMS run: 80), so range and bearing can both be in
// band only near the range band's top and the bearing band's bottom (FIT_REPORT.md).
TEST(TwinCalibration, LmsQuarterCircleIsThePapersSimulation) {
    const std::vector<json> ms = runs("quarter_circle", "lms");
    expect_band(ms, "max_range_error_m", 0.46, 0.15, "quarter_circle/lms");
    expect_band(ms, "range_error_at_leader_stop_m", 0.46, 0.15, "quarter_circle/lms");
    expect_band(ms, "max_bearing_error_deg", 37.0, 0.20, "quarter_circle/lms");
    expect_band(ms, "settle_time_s", 19.0, 0.30, "quarter_circle/lms");
    const std::vector<json> phys = runs("quarter_circle", "physical", "_vs_lms");
    for (size_t i = 0; i < ms.size(); ++i) {
        const json& m = ms[i];
        ASSERT_FALSE(m["settle_time_s"].is_null());
        EXPECT_GT(m["max_bearing_error_deg"].get<double>(), 1.1 * phys[i]["max_bearing_error_deg"].get<double>());
        EXPECT_GT(m["settle_time_s"].get<double>(), phys[i]["settle_time_s"].get<double>());
    }
}

}  // namespace
