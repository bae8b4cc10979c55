// The truth is the plant's, not the firmware's (issue 14): a run recorded with a deliberately
// biased firmware estimate.
//
// 1. Only the reported estimate is biased (the telemetry the step hands the bus, after the step
//    has used its estimate): the controller behaves bit for bit the same, so height_m, pitch_deg,
//    roll_deg and every metric computed from them stay unchanged, while height_est_m,
//    pitch_est_deg and roll_est_deg move by the bias.
// 2. The estimate the controller itself uses is biased (the firmware's wheel radius 1 cm too
//    large: its height estimate, hip-to-wheel depth + r_w, reads 1 cm high): the controller holds
//    the wrong estimate on the setpoint, and the truth-based height figure shows the 1 cm.
//
// Each run is mht_sim's computation in-process: SimSession, the in-memory bus with the plant's
// CAN node, and the firmware's CanIo and ControlStep, ticked as App::tick() does.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include "firmware/app/can_io.hpp"
#include "firmware/app/control_step.hpp"
#include "firmware/params/params.hpp"
#include "host_sim/can/command_key.hpp"
#include "host_sim/can/in_process_bus.hpp"
#include "host_sim/plant/calibration.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "host_sim/sim/metrics.hpp"
#include "host_sim/sim/sim_session.hpp"

namespace {

using namespace mht;
using namespace mht::sim;

constexpr double kRadToDeg = 180.0 / M_PI;

struct Recorded {
    std::vector<SampleRow> rows;
    RunMetrics metrics;
};

// `report` may change the outputs the bus carries (telemetry only, in these tests). The loop is
// App::tick() on sim_hal.cpp's board (RAM key, every report every tick), with the step and its
// CAN I/O owned here so the outputs can be reached between the step and the frames.
Recorded run(const std::string& scenario, const Params<Q16>& params,
        const std::function<void(StepOutputs<Q16>&)>& report = nullptr) {
    SimConfig config{load_builtin_scenario(scenario), physical_calibration(), 1};
    SimSession session(config);
    auto step = std::make_unique<ControlStep<Q16>>(params);
    EXPECT_TRUE(step->init_status().ok());
    hostcan::InProcessBus bus(session);
    auto io = std::make_unique<CanIo>();
    io->use_posture_default(step->params().posture_default);
    io->set_report_every_tick(true);
    io->set_auth_key(hostcan::kDevelopmentKey, hostcan::kInProcessEpoch);
    auto in = std::make_unique<StepInputs<Q16>>();
    auto out = std::make_unique<StepOutputs<Q16>>();
    can::CanFrame frames[CanIo::kMaxTxFrames];
    for (;;) {  // run_app()'s loop: hal::running() ends the last tick, then asks the session
        bus.end_tick();
        if (!session.running()) break;
        session.advance_tick();
        bus.begin_tick();
        can::CanFrame frame;
        uint32_t rx_us = 0;
        while (bus.receive(frame, rx_us)) io->receive(frame, rx_us);
        io->set_bus_off(bus.bus_off(), session.now_us());
        io->serve_params(*step);
        io->fill_inputs(*in, session.now_us());
        step->run(*in, *out);
        if (report) report(*out);
        const int n = io->make_frames(*out, 0, frames, CanIo::kMaxTxFrames);
        for (int i = 0; i < n; ++i) bus.send(frames[i]);
    }
    return {session.rows(), compute_metrics(session.rows(), {session.config().scenario.leader.last_stop_time_s()})};
}

TEST(TruthIndependence, ABiasedReportedEstimateMovesOnlyTheEstimateColumns) {
    constexpr double kHeightBias = 0.02, kPitchBiasDeg = 1.5, kRollBiasDeg = -1.0;
    const Recorded clean = run("ramp", default_params<Q16>());
    const Recorded biased = run("ramp", default_params<Q16>(), [](StepOutputs<Q16>& out) {
        PostureEstimate<Q16>& e = out.telemetry.posture;
        e.height += Q16::from_double(kHeightBias);
        e.pitch += Q16::from_double(kPitchBiasDeg / kRadToDeg);
        e.roll += Q16::from_double(kRollBiasDeg / kRadToDeg);
    });
    ASSERT_EQ(clean.rows.size(), biased.rows.size());
    ASSERT_GT(clean.rows.size(), 2000u);
    size_t moved = 0;
    for (size_t i = 0; i < clean.rows.size(); ++i) {
        const SampleRow &a = clean.rows[i], &b = biased.rows[i];
        // The truth and the robot's behaviour: identical, bit for bit.
        ASSERT_EQ(a.height_m, b.height_m) << "t " << a.t_s;
        ASSERT_EQ(a.pitch_deg, b.pitch_deg) << "t " << a.t_s;
        ASSERT_EQ(a.roll_deg, b.roll_deg) << "t " << a.t_s;
        ASSERT_EQ(a.x_m, b.x_m) << "t " << a.t_s;
        ASSERT_EQ(a.joint_voltage, b.joint_voltage) << "t " << a.t_s;
        // The estimate columns: moved by the bias, to the telemetry's quantum (0.1 mm,
        // 0.1 mrad) and Q16's.
        if (std::abs(b.height_est_m - a.height_est_m - kHeightBias) < 2e-4 &&
            std::abs(b.pitch_est_deg - a.pitch_est_deg - kPitchBiasDeg) < 0.012 &&
            std::abs(b.roll_est_deg - a.roll_est_deg - kRollBiasDeg) < 0.012)
            ++moved;
    }
    // Every row carries the telemetry of its own tick (lockstep reporting, from the first tick).
    EXPECT_EQ(moved, clean.rows.size());
    for (auto figure : {&RunMetrics::height_error_ss_m, &RunMetrics::max_height_error_m,
                        &RunMetrics::max_pitch_error_deg, &RunMetrics::max_roll_error_deg,
                        &RunMetrics::max_range_error_m, &RunMetrics::max_slip_long_mps})
        EXPECT_EQ(clean.metrics.*figure, biased.metrics.*figure);
    // The estimate's error against the truth is what moved: on the ramp's platform the estimate
    // already reads above the truth, so by the whole bias.
    EXPECT_NEAR(biased.metrics.height_estimate_error_ss_m - clean.metrics.height_estimate_error_ss_m, kHeightBias, 2e-4);
    std::printf("ramp: height_error_ss_m %.4f m both; height_estimate_error_ss_m %.4f -> %.4f m; "
                "max_pitch_estimate_error_deg %.2f -> %.2f\n",
                clean.metrics.height_error_ss_m, clean.metrics.height_estimate_error_ss_m,
                biased.metrics.height_estimate_error_ss_m, clean.metrics.max_pitch_estimate_error_deg,
                biased.metrics.max_pitch_estimate_error_deg);
}

TEST(TruthIndependence, AWrongEstimateTheControllerUsesShowsInTheTruthBasedHeight) {
    constexpr double kRadiusError = 0.01;
    Params<Q16> wrong = default_params<Q16>();
    wrong.geometry.wheel_radius += Q16::from_double(kRadiusError);
    const Recorded clean = run("linear", default_params<Q16>());
    const Recorded biased = run("linear", wrong);
    std::printf("linear, firmware r_w +%.0f mm: height_error_ss_m %.4f -> %.4f m, "
                "height_estimate_error_ss_m %.4f -> %.4f m\n",
                kRadiusError * 1e3, clean.metrics.height_error_ss_m, biased.metrics.height_error_ss_m,
                clean.metrics.height_estimate_error_ss_m, biased.metrics.height_estimate_error_ss_m);
    // Flat ground: the clean estimate is the truth to encoder and IMU noise.
    EXPECT_LT(clean.metrics.height_error_ss_m, 0.0005);
    EXPECT_LT(clean.metrics.height_estimate_error_ss_m, 0.0005);
    // The wrong one sits on the setpoint, the robot 1 cm below it.
    EXPECT_NEAR(biased.metrics.height_error_ss_m, kRadiusError, 0.001);
    EXPECT_NEAR(biased.metrics.height_estimate_error_ss_m, kRadiusError, 0.001);
    EXPECT_NEAR(biased.rows.back().height_est_m, biased.rows.back().height_cmd_m, 0.001);
}

}  // namespace
