// Issue 19 item 1: both controllers close any gap the sensor can see. A leader standing at
// ranges 2-20 m (the sensor's span) and bearings -60..60 deg, formation r_d = 1 m, gamma_d = 0:
// the follower must reach the settle band (|range error| <= 0.05 m, |bearing error| <= 2 deg,
// host_sim/README.md) and stay in FOLLOW, without coming closer than half the setpoint.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "tests/host_sim/app/scenario_support.hpp"

namespace {

using namespace mht::scenario_test;

struct FarCase {
    double range_m;
    double bearing_deg;
    const char* controller;
};

class FarLeader : public ::testing::TestWithParam<FarCase> {};

TEST_P(FarLeader, GapIsClosed) {
    const FarCase c = GetParam();
    char name[64];
    std::snprintf(name, sizeof name, "far_%s_%g_%g", c.controller, c.range_m, c.bearing_deg);
    const double b = c.bearing_deg * M_PI / 180.0;
    char csv[160];
    std::snprintf(csv, sizeof csv, "t,x,y\n0,%.6f,%.6f\n90,%.6f,%.6f\n", c.range_m * std::cos(b),
                  c.range_m * std::sin(b), c.range_m * std::cos(b), c.range_m * std::sin(b));
    const std::string path = out_dir_for("far_inputs") + "/" + name + ".csv";
    write_text(path, csv);
    const SimRun r = run_sim("--leader-csv " + path + " --range 1 --bearing 0 --controller " + c.controller, name);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const nlohmann::json m = read_metrics(r);
    ASSERT_FALSE(m["settle_time_s"].is_null()) << r.output;
    EXPECT_LE(std::fabs(m["final_range_error_m"].get<double>()), 0.05) << r.output;
    EXPECT_LE(std::fabs(m["final_bearing_error_deg"].get<double>()), 2.0) << r.output;
    EXPECT_GE(m["min_range_m"].get<double>(), 0.5) << r.output;
    ASSERT_FALSE(m["mode_changes"].empty());
    EXPECT_EQ(m["mode_changes"].back()["to"], "FOLLOW") << m["mode_changes"].dump();
}

std::vector<FarCase> cases() {
    std::vector<FarCase> out;
    for (const char* controller : {"paper", "enhanced"})
        for (double range : {2.0, 5.0, 12.0, 20.0})
            for (double bearing : {-60.0, 0.0, 60.0}) out.push_back({range, bearing, controller});
    return out;
}

INSTANTIATE_TEST_SUITE_P(SensorSpan, FarLeader, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<FarCase>& info) {
                             char b[64];
                             std::snprintf(b, sizeof b, "%s_%dm_%sdeg", info.param.controller,
                                           static_cast<int>(info.param.range_m),
                                           info.param.bearing_deg < 0 ? ("m" + std::to_string(static_cast<int>(-info.param.bearing_deg))).c_str()
                                                                      : std::to_string(static_cast<int>(info.param.bearing_deg)).c_str());
                             return std::string(b);
                         });

}  // namespace
