// timeseries.csv and metrics.json carry the plant's ground truth beside the firmware's estimate
// (host_sim/README.md, "Ground truth"), and no column stands for data not recorded: every
// joint's rate command reaches the CSV over the bus (TelemetryRateCmd) and moves.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/host_sim/app/scenario_support.hpp"

namespace {

using namespace mht::scenario_test;

struct Table {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    int column(const std::string& name) const {
        for (size_t i = 0; i < header.size(); ++i)
            if (header[i] == name) return static_cast<int>(i);
        return -1;
    }
};

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) out.push_back(cell);
    if (!line.empty() && line.back() == ',') out.push_back("");
    return out;
}

Table read_csv(const std::string& path) {
    Table t;
    std::istringstream in(read_text(path));
    std::string line;
    std::getline(in, line);
    t.header = split(line);
    while (std::getline(in, line)) t.rows.push_back(split(line));
    return t;
}

TEST(SimTruthColumns, TruthBesideEstimateSlipPerWheelAndEveryRateCommandRecorded) {
    // Linear: the set-up moves every hip and knee (neutral -> steering posture), then the drive
    // turns every wheel.
    const SimRun r = run_sim("--scenario linear --duration 6", "truth_columns");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Table t = read_csv(r.out_dir + "/timeseries.csv");
    ASSERT_EQ(t.rows.size(), 1100u);
    const char* legs[] = {"FL", "FR", "RL", "RR"};
    std::vector<std::string> wanted = {"height_m", "height_est_m", "pitch_deg", "pitch_est_deg", "roll_deg", "roll_est_deg"};
    for (const char* leg : legs)
        for (const char* kind : {"slip_long_", "slip_lat_"}) wanted.push_back(std::string(kind) + leg + "_mps");
    for (const char* leg : legs)
        for (const char* kind : {"contact_x_", "contact_y_", "contact_z_"}) wanted.push_back(std::string(kind) + leg + "_m");
    for (const std::string& name : wanted) ASSERT_GE(t.column(name), 0) << name;
    for (const auto& row : t.rows) ASSERT_EQ(row.size(), t.header.size());

    // Every *_rate_cmd_radps column: the firmware commanded that joint to move at some time
    // (>= 0.05 rad/s), and the joint followed in sign (the true rate column beside it).
    int rate_columns = 0;
    for (size_t c = 0; c < t.header.size(); ++c) {
        const std::string& name = t.header[c];
        const size_t at = name.find("_rate_cmd_radps");
        if (at == std::string::npos) continue;
        ++rate_columns;
        const int actual = t.column(name.substr(0, at) + "_rate_radps");
        ASSERT_GE(actual, 0) << name;
        double largest = 0.0, agree = 0.0, total = 0.0;
        for (const auto& row : t.rows) {
            const double cmd = std::stod(row[c]), rate = std::stod(row[static_cast<size_t>(actual)]);
            largest = std::max(largest, std::abs(cmd));
            if (std::abs(cmd) >= 0.05) {
                total += 1.0;
                agree += cmd * rate > 0.0 ? 1.0 : 0.0;
            }
        }
        EXPECT_GE(largest, 0.05) << name << " never moves: a column standing for nothing recorded";
        EXPECT_GE(agree, 0.8 * total) << name << ": the joint turns against its command";
    }
    EXPECT_EQ(rate_columns, 12);

    // Flat ground: the truth and the estimate agree to the sensors' noise; the wheels touch the
    // ground under their centres (z = 0).
    const int h = t.column("height_m"), he = t.column("height_est_m"), z = t.column("contact_z_FL_m");
    const int slip = t.column("slip_long_RR_mps");
    for (const auto& row : t.rows) {
        EXPECT_NEAR(std::stod(row[static_cast<size_t>(h)]), std::stod(row[static_cast<size_t>(he)]), 0.002);
        EXPECT_EQ(std::stod(row[static_cast<size_t>(z)]), 0.0);
        EXPECT_LT(std::abs(std::stod(row[static_cast<size_t>(slip)])), 0.1);
    }
    const nlohmann::json m = read_metrics(r);
    for (const char* key : {"height_error_ss_m", "max_height_error_m", "height_estimate_error_ss_m",
                            "max_pitch_estimate_error_deg", "max_roll_estimate_error_deg", "max_slip_long_mps",
                            "max_slip_lat_mps"})
        EXPECT_TRUE(m.contains(key)) << key;
}

}  // namespace
