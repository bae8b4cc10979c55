// Scenario files and leader CSVs: the built-ins load and mean what host_sim/README.md says; bad input
// is refused with the file, line and field named.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "host_sim/scenario/input_error.hpp"
#include "host_sim/scenario/json_locate.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace {

using namespace mht;
using namespace mht::sim;

constexpr double kDeg = M_PI / 180.0;

TEST(BuiltinScenarios, AllFiveLoad) {
    for (const char* name : {"quarter_circle", "linear", "corner", "perpendicular", "ramp"}) {
        const Scenario s = load_builtin_scenario(name);
        EXPECT_EQ(s.name, name);
        EXPECT_NEAR(s.range_d_m, 1.0, 1e-12);
        EXPECT_FALSE(s.description.empty());
    }
    EXPECT_THROW(load_builtin_scenario("no_such"), InputError);
}

TEST(BuiltinScenarios, QuarterCircleIsTheDesignOne) {
    const Scenario s = load_builtin_scenario("quarter_circle");
    EXPECT_DOUBLE_EQ(s.setup_duration_s, 5.0);
    EXPECT_DOUBLE_EQ(s.posture.wheel_separation_m, kSteeringPosture.wheel_separation_m);
    EXPECT_NEAR(s.leader.last_stop_time_s(), 18.0, 1e-9);
    const LeaderPose start = s.leader.at(-3.0), end = s.leader.at(30.0);
    EXPECT_NEAR(start.x_m, 1.0, 1e-12);
    EXPECT_NEAR(start.y_m, 0.0, 1e-12);
    // 0.2818 m/s at 5 deg/s: radius 3.229 m, a quarter turn in 18 s, centre (1, R).
    const double radius = 0.2818 / (5 * kDeg);
    EXPECT_NEAR(end.x_m, 1.0 + radius, 1e-6);
    EXPECT_NEAR(end.y_m, radius, 1e-6);
    const LeaderPose mid = s.leader.at(9.0);
    EXPECT_NEAR(std::hypot(mid.x_m - 1.0, mid.y_m - radius), radius, 1e-6);
}

TEST(BuiltinScenarios, RampIsTheDesignOne) {
    const Scenario s = load_builtin_scenario("ramp");
    EXPECT_DOUBLE_EQ(s.setup_duration_s, 7.0);
    EXPECT_TRUE(s.turn_override);
    EXPECT_DOUBLE_EQ(s.posture.wheel_separation_m, 0.93);
    EXPECT_DOUBLE_EQ(s.leader.at(0).x_m, 3.5);
    EXPECT_DOUBLE_EQ(s.leader.last_stop_time_s(), 0.0);
    EXPECT_NEAR(s.terrain.height_at(5.0), 1.42 * std::sin(10 * kDeg), 1e-12);
    EXPECT_DOUBLE_EQ(s.terrain.height_at(0.8), 0.0);
}

TEST(BuiltinScenarios, CornerTurnsOnTheSpot) {
    const Scenario s = load_builtin_scenario("corner");
    const LeaderPose corner = s.leader.at(8.0), end = s.leader.at(100.0);
    EXPECT_NEAR(corner.x_m, 3.0, 1e-9);
    EXPECT_NEAR(corner.y_m, 0.0, 1e-9);
    EXPECT_NEAR(end.x_m, 3.0, 1e-9);
    EXPECT_NEAR(end.y_m, 2.0, 1e-9);
    EXPECT_NEAR(s.leader.last_stop_time_s(), 16.0, 1e-9);
}

const char* kGood = R"({
  "name": "t",
  "setup": {"posture": "steering", "duration_s": 1},
  "formation": {"range_m": 1.0, "bearing_deg": 0},
  "duration_s": 10,
  "leader": {"waypoints": [
    {"t_s": 0, "x_m": 1, "y_m": 0},
    {"t_s": 2, "x_m": 2, "y_m": 0}
  ]}
})";

InputError scenario_error(const std::string& text) {
    try {
        parse_scenario(text, "s.json");
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return InputError("", -1, "", "");
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
    const size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
}

TEST(ScenarioJson, GoodFileParses) {
    const Scenario s = parse_scenario(kGood, "s.json");
    EXPECT_NEAR(s.leader.at(1.0).x_m, 1.5, 1e-12);
    EXPECT_DOUBLE_EQ(s.leader.last_stop_time_s(), 2.0);
}

TEST(ScenarioJson, MissingFieldNamesTheObjectsLine) {
    const InputError e = scenario_error(replace(kGood, R"("range_m": 1.0, )", ""));
    EXPECT_EQ(e.file(), "s.json");
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.field(), "/formation/range_m");
}

TEST(ScenarioJson, TextInANumberFieldNamesItsLine) {
    const InputError e = scenario_error(replace(kGood, R"("x_m": 2,)", R"("x_m": "two",)"));
    EXPECT_EQ(e.line(), 8);
    EXPECT_EQ(e.field(), "/leader/waypoints/1/x_m");
    EXPECT_NE(std::string(e.what()).find("expected a number"), std::string::npos) << e.what();
}

TEST(ScenarioJson, NonIncreasingTimeNamesTheRow) {
    const InputError e = scenario_error(replace(kGood, R"("t_s": 2)", R"("t_s": 0)"));
    EXPECT_EQ(e.line(), 8);
    EXPECT_EQ(e.field(), "/leader/waypoints/1/t_s");
}

TEST(ScenarioJson, NanIsASyntaxErrorWithItsLine) {
    const InputError e = scenario_error(replace(kGood, R"("bearing_deg": 0)", R"("bearing_deg": NaN)"));
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.field(), "bearing_deg");
}

TEST(ScenarioJson, UnknownFieldIsRefused) {
    const InputError e = scenario_error(replace(kGood, R"("duration_s": 10,)", R"("duration_s": 10, "durashun": 3,)"));
    EXPECT_EQ(e.field(), "/durashun");
    EXPECT_EQ(e.line(), 5);
}

TEST(JsonLocate, FindsNestedValues) {
    EXPECT_EQ(json_line_of(kGood, ""), 1);
    EXPECT_EQ(json_line_of(kGood, "/setup/duration_s"), 3);
    EXPECT_EQ(json_line_of(kGood, "/leader/waypoints/0"), 7);
    EXPECT_EQ(json_line_of(kGood, "/leader/waypoints/1/y_m"), 8);
    EXPECT_EQ(json_line_of(kGood, "/leader/nothing"), 6);  // the deepest part that exists
}

InputError csv_error(const std::string& text) {
    try {
        parse_leader_csv(text, "l.csv");
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return InputError("", -1, "", "");
}

TEST(LeaderCsv, ParsesAnyColumnOrderAndComments) {
    const LeaderPath p = parse_leader_csv("# a path\ny,t,x\n0,0,1\n\n1,2,1\n1,3,1\n", "l.csv");
    EXPECT_NEAR(p.at(1.0).y_m, 0.5, 1e-12);
    EXPECT_DOUBLE_EQ(p.at(-5.0).x_m, 1.0);  // before the first row: the first position
    EXPECT_DOUBLE_EQ(p.at(99.0).y_m, 1.0);
    EXPECT_DOUBLE_EQ(p.last_stop_time_s(), 2.0);
}

TEST(LeaderCsv, BadInputNamesLineAndField) {
    InputError e = csv_error("t,x\n0,1\n");
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.field(), "y");
    e = csv_error("t,x,y\n0,1,0\n0,2,0\n");
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.field(), "t");
    e = csv_error("t,x,y\n0,1,0\n1,nan,0\n");
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.field(), "x");
    e = csv_error("t,x,y\n0,1,0\n1,2,zero\n");
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.field(), "y");
    e = csv_error("t,x,y\n0,1\n");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.field(), "y");
    e = csv_error("t,x,y\n0,1e999,0\n");
    EXPECT_EQ(e.field(), "x");
    EXPECT_EQ(csv_error("t,x,y\n").field(), "t");
}

}  // namespace
