// Issue 18 item 1, the false-alarm side: with no fault injected, no run of any built-in
// scenario (a scenario added to host_sim/scenarios/ joins by itself) x calibration x controller
// x seeds 1-10 latches a fault or leaves its active modes. The following-error detector
// (firmware/estimation/following_error.hpp) is what this guards: a healthy hydraulic joint at its
// relief pressure, in a skid-turn reversal or creeping behind a closed valve must not look
// jammed. mht_sim runs two at a time (the CI machine's two cores).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "host_sim/plant/calibration.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "tests/host_sim/app/scenario_support.hpp"

namespace {

using namespace mht::scenario_test;

constexpr int kSeeds = 10;
constexpr int kWorkers = 2;

struct Case {
    std::string scenario, calibration, controller;
    int seed;
    std::string args() const {
        return "--scenario " + scenario + " --calibration " + calibration + " --controller " + controller +
               " --seed " + std::to_string(seed) + " --quiet";
    }
};

// Empty when the run is clean; else what went wrong.
std::string judge(const SimRun& r) {
    if (r.exit_code != 0) return "exit " + std::to_string(r.exit_code) + ": " + r.output;
    const nlohmann::json m = read_metrics(r);
    if (!m.is_object()) return "no metrics.json";
    std::string why;
    for (const auto& f : m["faults"])
        if (f["source"] == "firmware") why += " firmware fault " + f.dump();
    // The first record of a run is its start (IDLE to IDLE); IDLE later is a step that quit.
    for (const auto& ch : m["mode_changes"])
        if (ch["to"] == "FAULT" || ch["to"] == "ESTOP" || (ch["to"] == "IDLE" && ch["from"] != "IDLE"))
            why += " mode change " + ch.dump();
    return why;
}

TEST(FollowingErrorSweep, NoFalseAlarmInAnyScenarioCalibrationControllerAndSeed) {
    std::vector<Case> cases;
    const std::vector<std::string> scenarios = mht::sim::builtin_scenario_names();
    const std::vector<std::string> calibrations = mht::sim::builtin_calibration_names();
    ASSERT_GE(scenarios.size(), 5u);
    ASSERT_EQ(calibrations.size(), 2u) << "physical and lms";
    for (const std::string& s : scenarios)
        for (const std::string& cal : calibrations)
            for (const char* ctl : {"paper", "enhanced"})
                for (int seed = 1; seed <= kSeeds; ++seed) cases.push_back({s, cal, ctl, seed});

    std::atomic<size_t> next{0};
    std::mutex mu;
    std::vector<std::string> failures;
    const auto start = std::chrono::steady_clock::now();
    auto worker = [&](int id) {
        const std::string name = "following_error_sweep_" + std::to_string(id);
        for (size_t i; (i = next.fetch_add(1)) < cases.size();) {
            const SimRun r = run_sim(cases[i].args(), name);
            const std::string why = judge(r);
            if (!why.empty()) {
                std::lock_guard<std::mutex> lock(mu);
                failures.push_back(cases[i].args() + ":" + why);
            }
        }
        std::filesystem::remove_all(out_dir_for(name));
    };
    std::vector<std::thread> pool;
    for (int w = 0; w < kWorkers; ++w) pool.emplace_back(worker, w);
    for (std::thread& t : pool) t.join();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    std::printf("%zu runs (%zu scenarios x %zu calibrations x 2 controllers x %d seeds), %zu with a fault, %.0f s wall\n",
                cases.size(), scenarios.size(), calibrations.size(), kSeeds, failures.size(), wall);
    for (const std::string& f : failures) ADD_FAILURE() << f;
}

}  // namespace
