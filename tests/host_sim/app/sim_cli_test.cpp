// mht_sim's command line: bad input exits 2 naming file, line and field, and leaves nothing in
// --out; refusals are clear; --seed repeats a run exactly; --leader-csv drives the leader;
// the outputs hold the columns and keys host_sim/README.md ("Command line") promises.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <sstream>

#include "tests/host_sim/app/scenario_support.hpp"

namespace {

using namespace mht::scenario_test;
namespace fs = std::filesystem;

const char* kScenario = R"({
  "name": "cli_case",
  "setup": {"posture": "steering", "duration_s": 1.0},
  "formation": {"range_m": 1.0, "bearing_deg": 0.0},
  "duration_s": 3.0,
  "leader": {"waypoints": [
    {"t_s": 0.0, "x_m": 1.0, "y_m": 0.0},
    {"t_s": 2.0, "x_m": 1.5, "y_m": 0.0}
  ]}
})";

std::string edited(const std::string& from, const std::string& to) {
    std::string s = kScenario;
    const size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
}

// Runs a bad input and checks the refusal: exit 2, the message names file:line and field,
// and the --out directory holds no output.
void expect_refused(const std::string& args, const std::string& file, int line, const std::string& field,
                    const std::string& case_name) {
    const SimRun r = run_sim(args, case_name);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(file + ":" + std::to_string(line) + ":"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("'" + field + "'"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(r.out_dir + "/metrics.json")) << case_name;
    EXPECT_FALSE(fs::exists(r.out_dir + "/timeseries.csv")) << case_name;
}

std::string case_file(const std::string& name, const std::string& text) {
    const std::string path = out_dir_for("inputs") + "/" + name;
    write_text(path, text);
    return path;
}

TEST(SimCliBadInput, ScenarioFile) {
    std::string f = case_file("missing.json", edited(R"("range_m": 1.0, )", ""));
    expect_refused("--scenario " + f, f, 4, "/formation/range_m", "bad_missing");
    f = case_file("time.json", edited(R"("t_s": 2.0)", R"("t_s": 0.0)"));
    expect_refused("--scenario " + f, f, 8, "/leader/waypoints/1/t_s", "bad_time");
    f = case_file("nan.json", edited(R"("x_m": 1.5)", R"("x_m": NaN)"));
    expect_refused("--scenario " + f, f, 8, "x_m", "bad_nan");
    f = case_file("text.json", edited(R"("duration_s": 3.0)", R"("duration_s": "three")"));
    expect_refused("--scenario " + f, f, 5, "/duration_s", "bad_text");
}

TEST(SimCliBadInput, LeaderCsv) {
    std::string f = case_file("missing.csv", "t,x\n0,1\n");
    expect_refused("--scenario linear --leader-csv " + f, f, 1, "y", "csv_missing");
    f = case_file("time.csv", "t,x,y\n0,1,0\n1,1.2,0\n1,1.4,0\n");
    expect_refused("--scenario linear --leader-csv " + f, f, 4, "t", "csv_time");
    f = case_file("nan.csv", "t,x,y\n0,1,0\n1,NaN,0\n");
    expect_refused("--scenario linear --leader-csv " + f, f, 3, "x", "csv_nan");
    f = case_file("text.csv", "t,x,y\n0,1,0\n1,1.2,north\n");
    expect_refused("--scenario linear --leader-csv " + f, f, 3, "y", "csv_text");
}

TEST(SimCliBadInput, BadInputKeepsAnEarlierRunsFilesWhole) {
    const std::string good = case_file("good.json", kScenario);
    const SimRun first = run_sim("--scenario " + good, "keep");
    ASSERT_EQ(first.exit_code, 0) << first.output;
    const std::string before = read_text(first.out_dir + "/timeseries.csv");
    const std::string bad = case_file("bad.csv", "t,x,y\n0,1,0\n0,1,0\n");
    const std::string cmd = std::string(MHT_SIM_PATH) + " --scenario " + good + " --leader-csv " + bad +
                            " --out " + first.out_dir + " >/dev/null 2>&1";
    EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 2);
    EXPECT_EQ(read_text(first.out_dir + "/timeseries.csv"), before);
    for (const auto& entry : fs::directory_iterator(first.out_dir))
        EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
}

TEST(SimCliRefusals, UnavailableOptionsSayWhy) {
    SimRun r = run_sim("--scenario linear --fault joint:3");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("--fault 'joint:3': unknown fault kind 'joint:3'"), std::string::npos) << r.output;
    r = run_sim("--scenario no_such_manoeuvre");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("quarter_circle"), std::string::npos) << r.output;
    r = run_sim("--scenario linear --calibration moon");
    EXPECT_EQ(r.exit_code, 2);
    r = run_sim("--scenario linear --seed many");
    EXPECT_EQ(r.exit_code, 2);
    r = run_sim("--scenario " + out_dir_for("inputs") + "/absent.json");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("cannot be read"), std::string::npos) << r.output;
}

TEST(SimCliSeed, SameSeedSameRunOtherSeedOtherNoise) {
    const std::string args = "--scenario perpendicular --duration 3";
    const SimRun a = run_sim(args + " --seed 5", "seed_a");
    const SimRun b = run_sim(args + " --seed 5", "seed_b");
    const SimRun c = run_sim(args + " --seed 6", "seed_c");
    ASSERT_EQ(a.exit_code, 0) << a.output;
    const std::string ta = read_text(a.out_dir + "/timeseries.csv");
    EXPECT_GT(ta.size(), 1000u);
    EXPECT_EQ(ta, read_text(b.out_dir + "/timeseries.csv"));
    EXPECT_NE(ta, read_text(c.out_dir + "/timeseries.csv"));
}

TEST(SimCliOutputs, ColumnsKeysAndLeaderCsv) {
    const std::string csv = case_file("leader.csv", "t,x,y\n0,2,0\n4,2,1\n");
    const SimRun r = run_sim("--scenario linear --duration 6 --leader-csv " + csv + " --range 1.5", "outputs");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::istringstream ts(read_text(r.out_dir + "/timeseries.csv"));
    std::string header, line, last;
    std::getline(ts, header);
    for (const char* col : {"t", "leader_x", "leader_y", "x", "y", "heading_deg", "range_m", "bearing_deg",
                            "range_meas_m", "bearing_meas_deg", "range_error_m", "bearing_error_deg",
                            "v_cmd_mps", "omega_cmd_dps", "v_mps", "omega_dps", "pitch_deg", "roll_deg",
                            "height_m", "mode", "FL_hip_rate_radps", "RR_wheel_voltage_v"})
        EXPECT_TRUE(std::regex_search(header, std::regex("(^|,)" + std::string(col) + "(,|$)"))) << col;
    int rows = 0;
    while (std::getline(ts, line)) last = line, ++rows;
    EXPECT_EQ(rows, 500 + 600);  // 5 s set-up + 6 s at 100 Hz
    EXPECT_EQ(last.rfind("6.00,2,1,", 0), 0u) << last;  // the leader stood at the last row
    EXPECT_NE(last.find(",FOLLOW,"), std::string::npos) << last;
    const nlohmann::json m = read_metrics(r);
    for (const char* key : {"max_range_error_m", "max_bearing_error_deg", "rms_range_error_m",
                            "rms_bearing_error_deg", "settle_time_s", "reach_time_s", "final_range_error_m",
                            "final_bearing_error_deg", "min_range_m", "max_pitch_error_deg",
                            "max_roll_error_deg", "height_error_ss_m", "faults", "mode_changes",
                            "sim_time_s", "wall_time_s"})
        EXPECT_TRUE(m.contains(key)) << key;
    EXPECT_DOUBLE_EQ(m["range_d_m"].get<double>(), 1.5);
    EXPECT_DOUBLE_EQ(m["leader_stop_time_s"].get<double>(), 4.0);
    EXPECT_EQ(m["mode_changes"][0]["mode"], "POSTURE");
    EXPECT_EQ(m["mode_changes"][1]["mode"], "FOLLOW");
    EXPECT_DOUBLE_EQ(m["sim_time_s"].get<double>(), 11.0);
}

}  // namespace
