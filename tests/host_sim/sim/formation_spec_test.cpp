// FORMATION.json's reading and refusals (host_sim/sim/formation_spec.hpp): each bad file names
// the field at fault (and the line), starts are worked out behind the leader, order puts every
// follower after the one it follows.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "host_sim/scenario/input_error.hpp"
#include "host_sim/sim/formation_spec.hpp"

namespace {

using namespace mht::sim;

Scenario quarter_circle() { return load_builtin_scenario("quarter_circle"); }  // leader starts at (1, 0)

std::string field_of(const std::string& text) {
    try {
        parse_formation(text, "f.json", quarter_circle());
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("f.json:"), std::string::npos) << e.what();
        return e.field();
    }
    return "(accepted)";
}

TEST(FormationSpec, ColumnStartsBehindEachOtherAndKeepsFileOrder) {
    const Formation f = parse_formation(R"({"followers": [
        {"name": "a", "follows": "leader", "range_m": 1.5, "bearing_deg": 0},
        {"name": "b", "follows": "a", "range_m": 1.5, "bearing_deg": 0}]})",
                                        "f.json", quarter_circle());
    ASSERT_EQ(f.followers.size(), 2u);
    EXPECT_NEAR(f.followers[0].start.x_m, -0.5, 1e-12);
    EXPECT_NEAR(f.followers[1].start.x_m, -2.0, 1e-12);
    EXPECT_EQ(f.followers[1].leader_index, 0);
    EXPECT_EQ(f.order, (std::vector<int>{0, 1}));
}

TEST(FormationSpec, BearingPlacesTheFollowerSoTheLeaderIsAtThatBearing) {
    // bearing +30 deg: the leader 30 deg to the follower's left, so the follower is behind-right.
    const Formation f = parse_formation(
        R"({"followers": [{"name": "a", "follows": "leader", "range_m": 1.5, "bearing_deg": 30}]})", "f.json",
        quarter_circle());
    const Pose2 s = f.followers[0].start;
    EXPECT_NEAR(std::atan2(0.0 - s.y_m, 1.0 - s.x_m) - s.heading_rad, M_PI / 6, 1e-12);
    EXPECT_LT(s.y_m, 0.0);
    EXPECT_NEAR(std::hypot(1.0 - s.x_m, s.y_m), 1.5, 1e-12);
}

TEST(FormationSpec, AFollowerListedBeforeTheOneItFollowsRunsAfterIt) {
    const Formation f = parse_formation(R"({"followers": [
        {"name": "b", "follows": "a", "range_m": 1.5, "bearing_deg": 0},
        {"name": "a", "follows": "leader", "range_m": 1.5, "bearing_deg": 0}]})",
                                        "f.json", quarter_circle());
    EXPECT_EQ(f.order, (std::vector<int>{1, 0}));
    EXPECT_NEAR(f.followers[0].start.x_m, -2.0, 1e-12);
}

TEST(FormationSpec, RefusalsNameTheField) {
    EXPECT_EQ(field_of(R"({"followers": [{"name": "a", "follows": "nobody", "range_m": 1.5, "bearing_deg": 0}]})"),
              "/followers/0/follows");
    EXPECT_EQ(field_of(R"({"followers": [
        {"name": "a", "follows": "b", "range_m": 1.5, "bearing_deg": 0},
        {"name": "b", "follows": "a", "range_m": 1.5, "bearing_deg": 0}]})"),
              "/followers/0/follows");  // a cycle
    EXPECT_EQ(field_of(R"({"followers": [{"name": "a", "follows": "a", "range_m": 1.5, "bearing_deg": 0}]})"),
              "/followers/0/follows");
    EXPECT_EQ(field_of(R"({"followers": [
        {"name": "a", "follows": "leader", "range_m": 1.5, "bearing_deg": 0},
        {"name": "a", "follows": "leader", "range_m": 3.0, "bearing_deg": 0}]})"),
              "/followers/1/name");
    EXPECT_EQ(field_of(R"({"followers": [{"name": "leader", "follows": "leader", "range_m": 1.5, "bearing_deg": 0}]})"),
              "/followers/0/name");
    EXPECT_EQ(field_of(R"({"followers": [{"name": "a", "follows": "leader", "range_m": 0.1, "bearing_deg": 0}]})"),
              "/followers/0/range_m");
    EXPECT_EQ(field_of(R"({"followers": [{"name": "a", "follows": "leader", "range_m": "far", "bearing_deg": 0}]})"),
              "/followers/0/range_m");
    EXPECT_EQ(field_of(R"({"followers": [{"name": "a", "follows": "leader", "range_m": 1.5, "bearing_deg": 170}]})"),
              "/followers/0/bearing_deg");
    EXPECT_EQ(field_of(R"({"followers": [{"name": "a", "follows": "leader", "range_m": 1.5}]})"),
              "/followers/0/bearing_deg");
    EXPECT_EQ(field_of(R"({"followers": [{"name": "a", "follows": "leader", "range_m": 1.5, "bearing_deg": 0, "colour": 1}]})"),
              "/followers/0/colour");
    EXPECT_EQ(field_of(R"({"followers": []})"), "/followers");
    EXPECT_EQ(field_of(R"({"robots": []})"), "/robots");
    EXPECT_EQ(field_of(R"({"followers": [{"name": "a", "follows": "leader", "range_m": 1.5, "bearing_deg": 0,
        "params": {"lf.kp_x": "x"}}]})"),
              "/followers/0/params/lf.kp_x");
}

TEST(FormationSpec, OverlappingStartsAreRefused) {
    // b's given start is 0.5 m behind a's: 0.8 m-long footprints overlap.
    EXPECT_EQ(field_of(R"({"followers": [
        {"name": "a", "follows": "leader", "range_m": 1.5, "bearing_deg": 0},
        {"name": "b", "follows": "a", "range_m": 1.5, "bearing_deg": 0,
         "start": {"x_m": -1.0, "y_m": 0.0, "heading_deg": 0}}]})"),
              "/followers/1/start");
    // Two followers of the leader at the same setpoint start on top of each other.
    EXPECT_EQ(field_of(R"({"followers": [
        {"name": "a", "follows": "leader", "range_m": 1.5, "bearing_deg": 0},
        {"name": "b", "follows": "leader", "range_m": 1.6, "bearing_deg": 0}]})"),
              "/followers/1");
    // A start on the leader.
    EXPECT_EQ(field_of(R"({"followers": [{"name": "a", "follows": "leader", "range_m": 1.5, "bearing_deg": 0,
         "start": {"x_m": 1.2, "y_m": 0.0, "heading_deg": 0}}]})"),
              "/followers/0/start");
}

TEST(FormationSpec, AtMostEightFollowers) {
    std::string text = R"({"followers": [)";
    for (int i = 0; i < 9; ++i)
        text += std::string(i ? "," : "") + R"({"name": "f)" + std::to_string(i) + R"(", "follows": ")" +
                (i ? "f" + std::to_string(i - 1) : std::string("leader")) + R"(", "range_m": 1.5, "bearing_deg": 0})";
    EXPECT_EQ(field_of(text + "]}"), "/followers");
}

}  // namespace
