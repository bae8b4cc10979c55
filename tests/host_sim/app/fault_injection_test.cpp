// Issue 8's required fault behaviour (README "Faults"), one test per table row: mht_sim runs
// with --fault SPEC and the test reads metrics.json and timeseries.csv. Detection times are
// measured from the injection instant (or the last leader measurement) to the first recorded
// tick showing the reaction; the recorded mode, fault and voltages are what the plant's CAN
// nodes received from the firmware.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/host_sim/app/scenario_support.hpp"
#include "tests/host_sim/app/sim_series.hpp"

namespace {

using namespace mht::scenario_test;

constexpr double kWatchdogS = 0.5;        // firmware/params/params.hpp TimeoutParams::command
constexpr double kPeriodS = 0.01;         // control period
constexpr double kActuatorTimeoutS = 0.05;  // host_sim/can/plant_node.hpp kActuatorTimeoutUs
constexpr double kTick = 1e-6;            // slack for printed times

struct FaultRun {
    SimRun sim;
    nlohmann::json metrics;
    Series series;
};

FaultRun run(const std::string& args, const std::string& name) {
    SimRun s = run_sim(args, name);
    EXPECT_EQ(s.exit_code, 0) << args << "\n" << s.output;
    return {s, read_metrics(s), Series(s.out_dir + "/timeseries.csv")};
}

std::vector<nlohmann::json> firmware_faults(const nlohmann::json& m) {
    std::vector<nlohmann::json> out;
    for (const auto& f : m["faults"])
        if (f["source"] == "firmware") out.push_back(f);
    return out;
}

// The latched-fault rows: FAULT within 200 ms of the injection at t_inject with `code`, every
// voltage 0 from then on, FAULT to the end of the run, and the fault listed in metrics.json.
void expect_latched_fault(const FaultRun& r, double t_inject, int code, const char* what) {
    const size_t f = r.series.first_mode("FAULT");
    ASSERT_LT(f, r.series.size()) << what << ": no FAULT";
    const double detect = r.series.t(f) - t_inject;
    std::printf("%s: FAULT 0x%04X after %.0f ms\n", what, static_cast<unsigned>(r.series.num(f, "fault")),
                detect * 1e3);
    EXPECT_GE(detect, -kTick) << what << ": FAULT before the fault";
    EXPECT_LE(detect, 0.2 + kTick) << what;
    EXPECT_EQ(static_cast<int>(r.series.num(f, "fault")), code) << what;
    for (size_t i = f; i < r.series.size(); ++i) {
        ASSERT_EQ(r.series.text(i, "mode"), "FAULT") << what << " left FAULT at t=" << r.series.t(i);
        ASSERT_EQ(r.series.max_abs_voltage(i), 0.0) << what << ": a voltage at t=" << r.series.t(i);
    }
    const auto fw = firmware_faults(r.metrics);
    ASSERT_FALSE(fw.empty()) << r.metrics["faults"].dump();
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%04X", code);
    EXPECT_EQ(fw.front()["code"], hex);
    EXPECT_EQ(r.metrics["faults"][0]["source"], "injected");
    EXPECT_NEAR(r.metrics["faults"][0]["t_s"].get<double>(), t_inject, 1e-9);
    const auto& last = r.metrics["mode_changes"].back();
    EXPECT_EQ(last["to"], "FAULT");
    EXPECT_EQ(last["fault"], hex);
}

TEST(FaultInjection, OcclusionStopsAndResumesWithoutFault) {
    const double t0 = 5.0, d = 2.0;
    const FaultRun r = run("--scenario quarter_circle --duration 9 --fault occlusion@5+2", "fault_occlusion");
    const Series& s = r.series;
    // The last measurement: the last new frame (its age drops) delivered before the window.
    double t_last = -1;
    for (size_t i = 1; i < s.size() && s.t(i) < t0; ++i)
        if (s.num(i, "leader_age_ms") < s.num(i - 1, "leader_age_ms")) t_last = s.t(i);
    ASSERT_GT(t_last, t0 - 0.1);
    const size_t lost = s.first_mode("LEADER_LOST", t_last);
    ASSERT_LT(lost, s.size());
    // Stopped: |v| <= 0.02 m/s from some instant to the leader's reappearance.
    size_t reappear = s.size();
    for (size_t i = 0; i < s.size(); ++i)
        if (s.t(i) >= t0 + d - kTick && !std::isnan(s.num(i, "range_meas_m"))) {
            reappear = i;
            break;
        }
    ASSERT_LT(reappear, s.size());
    double t_stopped = NAN;
    for (size_t i = reappear; i-- > lost;) {
        if (std::abs(s.num(i, "v_mps")) > 0.02) break;
        t_stopped = s.t(i);
    }
    const size_t back = s.first_mode("FOLLOW", s.t(reappear));
    ASSERT_LT(back, s.size());
    std::printf("occlusion: last measurement %.2f s, LEADER_LOST +%.0f ms, |v|<=0.02 +%.2f s, "
                "reappears %.2f s, FOLLOW +%.0f ms\n",
                t_last, (s.t(lost) - t_last) * 1e3, t_stopped - t_last, s.t(reappear),
                (s.t(back) - s.t(reappear)) * 1e3);
    EXPECT_LE(s.t(lost) - t_last, 0.5 + kTick);
    ASSERT_FALSE(std::isnan(t_stopped)) << "never stopped";
    EXPECT_LE(t_stopped - t_last, 1.5 + kTick);
    EXPECT_LE(s.t(back) - s.t(reappear), 0.5 + kTick);
    EXPECT_TRUE(firmware_faults(r.metrics).empty()) << r.metrics["faults"].dump();
    EXPECT_EQ(s.first_mode("FAULT"), s.size());
    EXPECT_EQ(s.text(s.size() - 1, "mode"), "FOLLOW");
}

TEST(FaultInjection, FrameLossStillSettles) {
    const FaultRun clean = run("--scenario quarter_circle", "fault_frame_loss_clean");
    const FaultRun lossy = run("--scenario quarter_circle --fault frame-loss=0.2", "fault_frame_loss");
    const nlohmann::json &c = clean.metrics, &l = lossy.metrics;
    std::printf("frame-loss=0.2: max range error %.3f m (clean %.3f), max bearing error %.2f deg (clean %.2f), "
                "settle %s s (clean %s)\n",
                l["max_range_error_m"].get<double>(), c["max_range_error_m"].get<double>(),
                l["max_bearing_error_deg"].get<double>(), c["max_bearing_error_deg"].get<double>(),
                l["settle_time_s"].dump().c_str(), c["settle_time_s"].dump().c_str());
    EXPECT_TRUE(firmware_faults(l).empty()) << l["faults"].dump();
    EXPECT_FALSE(l["settle_time_s"].is_null());
    EXPECT_LE(l["max_range_error_m"].get<double>(), 1.5 * c["max_range_error_m"].get<double>());
    EXPECT_LE(l["max_bearing_error_deg"].get<double>(), 1.5 * c["max_bearing_error_deg"].get<double>());
}

// Seeds 1-5 for each controller, each seed paired with itself without outliers. A rejected
// wild frame is a lost frame, so from the first one the closed loop runs on another noise
// realisation of the camera, and that is all an outlier may change: a wild frame that reached
// a law would move it by its own size (tens of cm or deg). So per seed, |max error with
// outliers - max error clean| <= one sigma of the camera's noise at the formation's 1 m range
// (sensors/leader_camera.hpp: 1% of range + 1 cm = 2 cm; 0.5 deg): the noise floor. Each
// seed's figures are printed.
TEST(FaultInjection, OutliersBarelyMoveEitherController) {
    constexpr double kRangeD = 1.0;                         // m, quarter_circle's formation range
    constexpr double kRangeNoiseM = 0.01 * kRangeD + 0.01;  // camera sigma at that range
    constexpr double kBearingNoiseDeg = 0.5;                // camera sigma
    for (const std::string controller : {"paper", "enhanced"}) {
        double worst_delta[2] = {};  // range m, bearing deg
        constexpr int kSeeds = 5;
        for (int seed = 1; seed <= kSeeds; ++seed) {
            const std::string base = "--scenario quarter_circle --controller " + controller +
                                     " --seed " + std::to_string(seed);
            const std::string tag = controller + "_" + std::to_string(seed);
            const FaultRun clean = run(base, "fault_outliers_clean_" + tag);
            const FaultRun wild = run(base + " --fault outliers=0.05", "fault_outliers_" + tag);
            const double range[2] = {clean.metrics["max_range_error_m"].get<double>(),
                                     wild.metrics["max_range_error_m"].get<double>()};
            const double bearing[2] = {clean.metrics["max_bearing_error_deg"].get<double>(),
                                       wild.metrics["max_bearing_error_deg"].get<double>()};
            std::printf("outliers=0.05 %s seed %d: max range error %.3f m (clean %.3f), max bearing "
                        "error %.2f deg (clean %.2f)\n",
                        controller.c_str(), seed, range[1], range[0], bearing[1], bearing[0]);
            worst_delta[0] = std::max(worst_delta[0], std::abs(range[1] - range[0]));
            worst_delta[1] = std::max(worst_delta[1], std::abs(bearing[1] - bearing[0]));
            EXPECT_LE(std::abs(range[1] - range[0]), kRangeNoiseM) << controller << " seed " << seed;
            EXPECT_LE(std::abs(bearing[1] - bearing[0]), kBearingNoiseDeg) << controller << " seed " << seed;
            EXPECT_TRUE(firmware_faults(wild.metrics).empty())
                << controller << " seed " << seed << " " << wild.metrics["faults"].dump();
        }
        std::printf("outliers=0.05 %s, seeds 1-%d: largest paired change %.3f m (bound %.3f), %.2f deg "
                    "(bound %.2f)\n",
                    controller.c_str(), kSeeds, worst_delta[0], kRangeNoiseM, worst_delta[1], kBearingNoiseDeg);
    }
}

// Jammed while commanded to move: FL_hip early in the set-up (the posture moves it at
// ~0.2 rad/s), RR_wheel while following (it drives the robot).
TEST(FaultInjection, StuckJointLatchesFault) {
    const FaultRun hip = run("--scenario quarter_circle --duration 0.5 --fault stuck-joint=FL_hip@-4.8", "fault_stuck_hip");
    expect_latched_fault(hip, -4.8, 0x0100, "stuck-joint=FL_hip@-4.8");
    const FaultRun wheel = run("--scenario quarter_circle --duration 2 --fault stuck-joint=RR_wheel@1", "fault_stuck_wheel");
    expect_latched_fault(wheel, 1.0, 0x010B, "stuck-joint=RR_wheel@1");
}

TEST(FaultInjection, EncoderDropoutLatchesFault) {
    const FaultRun r = run("--scenario quarter_circle --duration 2 --fault encoder-dropout=FL_knee@1", "fault_encoder");
    expect_latched_fault(r, 1.0, 0x0201, "encoder-dropout=FL_knee@1");
}

TEST(FaultInjection, ImuDropoutLatchesFault) {
    const FaultRun r = run("--scenario quarter_circle --duration 2 --fault imu-dropout@1", "fault_imu");
    expect_latched_fault(r, 1.0, 0x0400, "imu-dropout@1");
}

// The simulated operator sends its setpoints/heartbeat every 50 ms from the first tick (the
// quarter circle's set-up is 5 s: manoeuvre times -4.99 + 0.05 n); the last one before T is the
// watchdog's start. The safe stop (FAULT, zero voltages) must come within the watchdog time +
// 1 control period of it.
TEST(FaultInjection, HeartbeatLossSafeStop) {
    const double t0 = 1.0;
    const FaultRun r = run("--scenario quarter_circle --duration 2 --fault heartbeat-loss@1", "fault_heartbeat");
    const double last_heartbeat = -4.99 + 0.05 * std::ceil((t0 - kTick - (-4.99)) / 0.05 - 1.0);
    ASSERT_LT(last_heartbeat, t0);
    ASSERT_GE(last_heartbeat, t0 - 0.05);
    const size_t f = r.series.first_mode("FAULT");
    ASSERT_LT(f, r.series.size());
    const double after = r.series.t(f) - last_heartbeat;
    std::printf("heartbeat-loss@1: last heartbeat %.2f s, FAULT 0x%04X %.0f ms after it (watchdog %.0f ms)\n",
                last_heartbeat, static_cast<unsigned>(r.series.num(f, "fault")), after * 1e3, kWatchdogS * 1e3);
    EXPECT_LE(after, kWatchdogS + kPeriodS + kTick);
    EXPECT_GE(after, kWatchdogS - kTick) << "earlier than the watchdog: not the watchdog";
    EXPECT_EQ(static_cast<int>(r.series.num(f, "fault")), 0x0500);
    for (size_t i = f; i < r.series.size(); ++i) {
        ASSERT_EQ(r.series.text(i, "mode"), "FAULT");
        ASSERT_EQ(r.series.max_abs_voltage(i), 0.0) << "t=" << r.series.t(i);
    }
}

// Shorter than the watchdog: ridden through, reported (FirmwareStatus.bus_off_count), no
// latched fault, FOLLOW again soon after the bus is back and to the end.
TEST(FaultInjection, ShortBusOffRiddenThrough) {
    const double t0 = 3.0, d = 0.3;
    const FaultRun r = run("--scenario quarter_circle --duration 6 --fault bus-off@3+0.3", "fault_bus_off_short");
    const Series& s = r.series;
    EXPECT_TRUE(firmware_faults(r.metrics).empty()) << r.metrics["faults"].dump();
    EXPECT_EQ(s.first_mode("FAULT"), s.size());
    size_t follow = s.size();  // FOLLOW for good from here
    for (size_t i = s.size(); i-- > 0 && s.text(i, "mode") == "FOLLOW";) follow = i;
    ASSERT_LT(follow, s.size());
    size_t reported = s.size();
    for (size_t i = 0; i < s.size(); ++i)
        if (s.num(i, "bus_off_count") >= 1) {
            reported = i;
            break;
        }
    ASSERT_LT(reported, s.size()) << "the bus-off was never reported";
    std::printf("bus-off@3+0.3: reported at %.2f s, FOLLOW for good from %.2f s (bus back at %.2f s)\n",
                s.t(reported), s.t(follow), t0 + d);
    EXPECT_GE(s.t(reported), t0 + d - kTick);
    EXPECT_LE(s.t(follow), t0 + d + 0.5 + kTick);
    EXPECT_EQ(s.num(s.size() - 1, "bus_off_count"), 1);
}

// Longer than the watchdog: the safe stop. The actuator nodes zero the voltages 50 ms after
// the last command frame; the firmware latches the command watchdog fault, which the plant
// sees as soon as the bus is back.
TEST(FaultInjection, LongBusOffSafeStop) {
    const double t0 = 3.0, d = 1.0;
    const FaultRun r = run("--scenario quarter_circle --duration 5 --fault bus-off@3+1", "fault_bus_off_long");
    const Series& s = r.series;
    const size_t f = s.first_mode("FAULT");
    ASSERT_LT(f, s.size());
    double zero_from = NAN;
    for (size_t i = s.size(); i-- > 0 && s.max_abs_voltage(i) == 0.0;) zero_from = s.t(i);
    std::printf("bus-off@3+1: voltages 0 from %.2f s, FAULT 0x%04X seen at %.2f s (bus back at %.2f s)\n",
                zero_from, static_cast<unsigned>(s.num(f, "fault")), s.t(f), t0 + d);
    EXPECT_EQ(static_cast<int>(s.num(f, "fault")), 0x0500);
    EXPECT_LE(zero_from, t0 + kActuatorTimeoutS + kPeriodS + kTick);
    EXPECT_LE(s.t(f), t0 + d + 0.05 + kTick);
    for (size_t i = f; i < s.size(); ++i) ASSERT_EQ(s.text(i, "mode"), "FAULT");
}

// Not a behaviour row: the latency fault reaches the recorded measurement age (camera 50 ms +
// up to one 10 ms tick of waiting, + the injected 100 ms).
TEST(FaultInjection, LatencyAgesEveryMeasurement) {
    const FaultRun r = run("--scenario linear --duration 1 --fault latency=0.1", "fault_latency");
    double lo = 1e9, hi = 0;
    for (size_t i = 0; i < r.series.size(); ++i) {
        const double a = r.series.num(i, "leader_age_ms");
        if (std::isnan(a) || r.series.t(i) < -4.5) continue;
        lo = std::min(lo, a);
        hi = std::max(hi, a);
    }
    std::printf("latency=0.1: leader age %.0f..%.0f ms\n", lo, hi);
    EXPECT_GE(lo, 150.0 - 1e-6);
    EXPECT_LE(hi, 150.0 + 1000.0 / 30.0 + 10.0 + 1e-6);
}

TEST(FaultInjection, BadSpecExitsTwoNamingIt) {
    const SimRun r = run_sim("--scenario linear --fault stuck-joint=FL_kne@1");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("--fault 'stuck-joint=FL_kne@1': unknown joint 'FL_kne'"), std::string::npos) << r.output;
}

}  // namespace
