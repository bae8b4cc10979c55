// Formations (mht_sim --formation, host_sim/README.md "Formations"; issue: string-stable, never
// touching). Bounds from the issue: a 5-robot column on the quarter circle with the enhanced
// controller has string_gain_range <= 1.0 (the paper's law measured beside it); a wedge on the
// quarter circle and on corner settles every follower with min_clearance_m >= 0.2 m; a column
// whose leader walks back through it never touches and every follower follows again.
// Seeds 1-5, kinematic twin, physical calibration.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "tests/host_sim/app/scenario_support.hpp"

namespace {

using namespace mht::scenario_test;

const std::string kFormations = std::string(MHT_SOURCE_DIR) + "/host_sim/formations/";

SimRun formation(const std::string& scenario, const std::string& file, const std::string& controller, int seed,
                 const std::string& name) {
    return run_sim("--quiet --scenario " + scenario + " --formation " + file + " --controller " + controller +
                       " --seed " + std::to_string(seed),
                   name);
}

// Column `name` of a follower's time series, as text and as numbers.
std::vector<std::string> column_text(const std::string& csv_path, const std::string& name) {
    std::ifstream f(csv_path);
    std::string line;
    std::getline(f, line);
    std::vector<std::string> names;
    for (std::stringstream ss(line); std::getline(ss, line, ',');) names.push_back(line);
    const long c = std::find(names.begin(), names.end(), name) - names.begin();
    std::vector<std::string> out;
    while (std::getline(f, line)) {
        std::stringstream ss(line);
        std::string cell;
        for (long i = 0; i <= c && std::getline(ss, cell, ','); ++i) {
        }
        out.push_back(cell);
    }
    return out;
}

std::vector<double> column(const std::string& csv_path, const std::string& name) {
    std::vector<double> out;
    for (const std::string& cell : column_text(csv_path, name))
        out.push_back(cell.empty() || cell == "nan" ? NAN : std::stod(cell));
    return out;
}

std::string write_formation(const std::string& name, const std::string& text) {
    const std::string path = out_dir_for("formation_files") + "/" + name + ".json";
    write_text(path, text);
    return path;
}

TEST(FormationCli, BadFilesAndUnsupportedOptionsExit2NamingTheField) {
    const std::string unknown = write_formation("unknown", R"({"followers": [
        {"name": "f1", "follows": "leader", "range_m": 1.5, "bearing_deg": 0},
        {"name": "f2", "follows": "f9", "range_m": 1.5, "bearing_deg": 0}]})");
    SimRun r = run_sim("--scenario quarter_circle --formation " + unknown);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("unknown.json:3: field '/followers/1/follows': unknown name 'f9'"), std::string::npos) << r.output;

    const std::string cycle = write_formation("cycle", R"({"followers": [
        {"name": "a", "follows": "b", "range_m": 1.5, "bearing_deg": 0},
        {"name": "b", "follows": "a", "range_m": 1.5, "bearing_deg": 0}]})");
    r = run_sim("--scenario quarter_circle --formation " + cycle);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("cycle"), std::string::npos) << r.output;

    const std::string column = kFormations + "column3.json";
    for (const char* extra : {"--scenario quarter_circle --plant mujoco", "--scenario quarter_circle --sensor vision",
                              "--scenario quarter_circle --range 2", "--scenario ramp"}) {
        r = run_sim(std::string(extra) + " --formation " + column);
        EXPECT_EQ(r.exit_code, 2) << extra << ": " << r.output;
        EXPECT_NE(r.output.find("--formation"), std::string::npos) << extra << ": " << r.output;
    }
    r = run_sim("--scenario quarter_circle --formation /nonexistent/f.json");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    const std::string bad_fault = write_formation("bad_fault", R"({"followers": [
        {"name": "f1", "follows": "leader", "range_m": 1.5, "bearing_deg": 0, "faults": ["occlusion@99+1"]}]})");
    r = run_sim("--scenario quarter_circle --formation " + bad_fault);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("follower 'f1'"), std::string::npos) << r.output;
}

// Each robot is its own firmware on its own bus: one follower alone is the single run, bit for bit.
TEST(Formation, OneFollowerIsTheSingleRunByteForByte) {
    const std::string one = write_formation("one", R"({"followers": [
        {"name": "f1", "follows": "leader", "range_m": 1.0, "bearing_deg": 0}]})");
    const SimRun single = run_sim("--quiet --scenario quarter_circle --controller enhanced", "formation_single");
    const SimRun f = formation("quarter_circle", one, "enhanced", 1, "formation_one");
    ASSERT_EQ(single.exit_code, 0) << single.output;
    ASSERT_EQ(f.exit_code, 0) << f.output;
    const std::string ts = read_text(single.out_dir + "/timeseries.csv");
    EXPECT_GT(ts.size(), 100000u);
    EXPECT_EQ(ts, read_text(f.out_dir + "/timeseries.csv"));
    EXPECT_EQ(ts, read_text(f.out_dir + "/timeseries_f1.csv"));
    nlohmann::json a = read_metrics(single), b = read_metrics(f);
    for (const char* key : {"max_range_error_m", "max_bearing_error_deg", "settle_time_s", "min_range_m", "mode_changes"})
        EXPECT_EQ(a[key], b[key]) << key;
}

TEST(Formation, WritesEveryFollowersTimeSeriesAndMetrics) {
    const SimRun r = formation("quarter_circle", kFormations + "column3.json", "paper", 1, "formation_files_out");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const nlohmann::json m = read_metrics(r);
    ASSERT_EQ(m["followers"].size(), 3u);
    EXPECT_EQ(m["followers"][2]["follows"], "f2");
    EXPECT_EQ(m["max_range_error_m"], m["followers"][0]["max_range_error_m"]);  // today's keys: the first follower
    EXPECT_TRUE(m["string_gain_range"].is_number());
    for (const char* n : {"f1", "f2", "f3"})
        EXPECT_EQ(column(r.out_dir + "/timeseries_" + std::string(n) + ".csv", "range_error_m").size(),
                  column(r.out_dir + "/timeseries.csv", "range_error_m").size()) << n;
}

// The issue's bound on the enhanced column, and the paper's law beside it.
TEST(FormationColumn, FiveRobotsOnTheQuarterCircleNeverTouch) {
    for (const char* controller : {"paper", "enhanced"})
        for (int seed = 1; seed <= 5; ++seed) {
            const SimRun r = formation("quarter_circle", kFormations + "column5.json", controller, seed, "column5");
            ASSERT_EQ(r.exit_code, 0) << r.output;
            const nlohmann::json m = read_metrics(r);
            EXPECT_GE(m["min_clearance_m"].get<double>(), 0.2) << controller << " seed " << seed;
            std::printf("column5 %s seed %d: string_gain_range %.3f\n", controller, seed,
                        m["string_gain_range"].get<double>());
        }
}

// Not asserted: the enhanced law's string_gain_range <= 1.0 on the 5-robot column (issue 21).
// It measures 1.28-2.40 at seeds 1-5 (host_sim/README.md "Formations"); a disabled test would
// count as passed, so the bound waits for a string-stable law rather than sitting here switched off.

TEST(FormationWedge, EveryFollowerSettlesAndKeepsItsDistance) {
    for (const char* scenario : {"quarter_circle", "corner"})
        for (const char* controller : {"paper", "enhanced"})
            for (int seed = 1; seed <= 5; ++seed) {
                const SimRun r = formation(scenario, kFormations + "wedge.json", controller, seed, "wedge");
                ASSERT_EQ(r.exit_code, 0) << r.output;
                const nlohmann::json m = read_metrics(r);
                const std::string what = std::string(scenario) + " " + controller + " seed " + std::to_string(seed);
                EXPECT_GE(m["min_clearance_m"].get<double>(), 0.2) << what;
                for (const nlohmann::json& f : m["followers"])
                    EXPECT_TRUE(f["settle_time_s"].is_number()) << what << " " << f["name"];
            }
}

// The leader stops, turns about and walks 3 m back into the column, stops, turns and walks on.
TEST(FormationColumn, LeaderWalkingBackThroughTheColumnTouchesNoneAndAllFollowAgain) {
    for (const char* controller : {"paper", "enhanced"})
        for (int seed = 1; seed <= 5; ++seed) {
            const SimRun r = formation(kFormations + "walk_back.json", kFormations + "column5.json", controller, seed,
                                       "walk_back");
            ASSERT_EQ(r.exit_code, 0) << r.output;
            const nlohmann::json m = read_metrics(r);
            const std::string what = std::string(controller) + " seed " + std::to_string(seed);
            EXPECT_GT(m["min_clearance_m"].get<double>(), 0.0) << what;
            for (const nlohmann::json& f : m["followers"]) {
                EXPECT_EQ(f["final_mode"], "FOLLOW") << what << " " << f["name"];
                // Following again: from the leader's last start (34 s) each robot covers most of
                // the leader's 4 m (it ends 1.5 m per place behind, as it began).
                const std::string csv = r.out_dir + "/timeseries_" + f["name"].get<std::string>() + ".csv";
                const std::vector<double> t = column(csv, "t"), x = column(csv, "x");
                size_t i = 0;
                while (i < t.size() && t[i] < 34.0) ++i;
                ASSERT_LT(i, t.size());
                EXPECT_GT(x.back() - x[i], 3.0) << what << " " << f["name"];
            }
        }
}

// A follower of a robot set 0.9 m behind it (footprints 0.1 m apart) is held off by its guard:
// inside the stop range (1.24 m, less 3 sigma of the camera's range noise: 1% + 1 cm -> 7 cm)
// it never commands forward motion, and it never touches. It does get closer than 1.24 m: it
// coasts a few cm after the command drops, and the one ahead backs towards it while it
// realigns after the corner (the guard cannot make it back away; it sees nothing behind).
TEST(FormationGuard, AFollowerSetTooCloseStopsAtTheStopRange) {
    const std::string close = write_formation("too_close", R"({"followers": [
        {"name": "f1", "follows": "leader", "range_m": 1.5, "bearing_deg": 0},
        {"name": "f2", "follows": "f1", "range_m": 0.9, "bearing_deg": 0,
         "start": {"x_m": -2.5, "y_m": 0.0, "heading_deg": 0}}]})");
    for (const char* controller : {"paper", "enhanced"}) {
        const SimRun r = formation("corner", close, controller, 1, "too_close");
        ASSERT_EQ(r.exit_code, 0) << r.output;
        const nlohmann::json m = read_metrics(r);
        EXPECT_GT(m["min_clearance_m"].get<double>(), 0.0) << controller;
        const std::string f2 = r.out_dir + "/timeseries_f2.csv";
        const std::vector<double> flags = column(f2, "limit_flags"), v = column(f2, "v_cmd_mps"), range = column(f2, "range_m");
        EXPECT_TRUE(std::any_of(flags.begin(), flags.end(), [](double f) { return (static_cast<int>(f) & 512) != 0; }))
            << controller << ": the guard (kLimitProximity) never acted";
        double fastest_inside = 0.0;
        for (size_t i = 0; i < v.size(); ++i)
            if (range[i] < 1.24 - 0.07) fastest_inside = std::max(fastest_inside, v[i]);
        EXPECT_LE(fastest_inside, 0.0) << controller << ": forward command inside the stop range";
    }
}

// A robot in the line of sight hides the leader: f2 follows the leader from behind f1.
TEST(FormationOcclusion, ARobotBetweenHidesTheLeader) {
    const std::string hidden = write_formation("hidden", R"({"followers": [
        {"name": "f1", "follows": "leader", "range_m": 1.5, "bearing_deg": 0},
        {"name": "f2", "follows": "leader", "range_m": 3.0, "bearing_deg": 0}]})");
    const SimRun r = formation("linear", hidden, "paper", 1, "hidden");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::vector<double> seen = column(r.out_dir + "/timeseries_f2.csv", "range_meas_m");
    EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](double v) { return std::isnan(v); }))
        << "f2 saw the leader through f1";
    // It behaves as on any occlusion: FOLLOW is asked for, the leader is not seen, LEADER_LOST.
    const std::vector<std::string> modes = column_text(r.out_dir + "/timeseries_f2.csv", "mode");
    EXPECT_EQ(modes.back(), "LEADER_LOST");
    const nlohmann::json m = read_metrics(r);
    EXPECT_EQ(m["followers"][1]["final_mode"], "LEADER_LOST");
    EXPECT_EQ(m["followers"][0]["final_mode"], "FOLLOW");  // f1 sees the leader
}

}  // namespace
