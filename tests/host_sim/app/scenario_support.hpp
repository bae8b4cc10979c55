// Runs mht_sim (the real program: CLI, HAL, exit codes) and reads what it wrote.
#pragma once

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <utility>
#include <vector>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace mht::scenario_test {

struct SimRun {
    int exit_code = -1;
    std::string output;  // stdout and stderr
    std::string out_dir;
};

inline std::string out_dir_for(const std::string& name) {
    return std::string(MHT_SCENARIO_OUT) + "/" + name;
}

// `args` are appended to mht_sim; --out is added when `name` is not empty (the directory is
// emptied first, so a test never reads a previous run's files).
inline SimRun run_sim(const std::string& args, const std::string& name = "") {
    SimRun r;
    std::string cmd = std::string(MHT_SIM_PATH) + " " + args;
    if (!name.empty()) {
        r.out_dir = out_dir_for(name);
        std::filesystem::remove_all(r.out_dir);
        cmd += " --out " + r.out_dir;
    }
    cmd += " 2>&1";
    FILE* pipe = popen(cmd.c_str(), "r");
    if (pipe == nullptr) return r;
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) r.output.append(buf, n);
    const int status = pclose(pipe);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

inline nlohmann::json read_metrics(const SimRun& r) {
    std::ifstream f(r.out_dir + "/metrics.json");
    if (!f) return nlohmann::json();
    return nlohmann::json::parse(f);
}

inline std::string read_text(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

inline void write_text(const std::string& path, const std::string& text) {
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    std::ofstream(path, std::ios::binary) << text;
}

// Mean |height_est_m - height_cmd_m| over the last 5 s of the time series: how well the
// posture controller holds the height it measures.
inline double regulation_error_ss_m(const std::string& dir) {
    std::ifstream f(dir + "/timeseries.csv");
    std::string line;
    std::getline(f, line);
    std::vector<std::string> names;
    for (std::stringstream ss(line); std::getline(ss, line, ',');) names.push_back(line);
    const auto col = [&](const char* n) { return std::find(names.begin(), names.end(), n) - names.begin(); };
    const long it = col("t"), ie = col("height_est_m"), ic = col("height_cmd_m");
    std::vector<std::pair<double, double>> rows;  // t, |error|
    while (std::getline(f, line)) {
        std::vector<std::string> v;
        for (std::stringstream ss(line); std::getline(ss, line, ',');) v.push_back(line);
        if (static_cast<long>(v.size()) <= std::max({it, ie, ic})) continue;
        rows.emplace_back(std::stod(v[it]), std::abs(std::stod(v[ie]) - std::stod(v[ic])));
    }
    if (rows.empty()) return 1e9;
    const double from = rows.back().first - 5.0;
    double sum = 0.0;
    int n = 0;
    for (const auto& [t, e] : rows)
        if (t >= from) sum += e, ++n;
    return sum / n;
}

}  // namespace mht::scenario_test
