// Runs mht_sim (the real program: CLI, HAL, exit codes) and reads what it wrote.
#pragma once

#include <sys/wait.h>

#include <cstdio>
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

}  // namespace mht::scenario_test
