// The fault injectors (host_sim/faults/): the leader filter's occlusion window and outlier
// fraction, frame-loss's rate and its reach (sensor frames only), all repeatable from the seed.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "firmware/can/can_catalogue.hpp"
#include "host_sim/faults/fault_plan.hpp"
#include "host_sim/faults/fault_spec_parser.hpp"
#include "host_sim/faults/frame_loss.hpp"
#include "host_sim/faults/leader_fault_filter.hpp"

namespace {

using namespace mht;
using namespace mht::sim;

CameraFrame frame(uint32_t seq) { return {seq / 30.0, 1.0, 0.1, seq}; }

TEST(FaultInjectors, OcclusionDropsFramesFirstDeliveredInTheWindow) {
    const FaultPlan plan(parse_fault_specs({"occlusion@1+0.5"}));
    LeaderFaultFilter filter(plan, 1);
    // Before the window: passed on, and still passed on while the same frame is re-read.
    EXPECT_TRUE(filter.apply(frame(1), 0.99).has_value());
    EXPECT_TRUE(filter.apply(frame(1), 1.01).has_value());
    // A new frame inside the window is never passed on, even after the window ends.
    EXPECT_FALSE(filter.apply(frame(2), 1.02).has_value());
    EXPECT_FALSE(filter.apply(frame(3), 1.49).has_value());
    EXPECT_FALSE(filter.apply(frame(3), 1.51).has_value());
    // The first frame after the window is a fresh image.
    const std::optional<CameraFrame> after = filter.apply(frame(4), 1.52);
    ASSERT_TRUE(after.has_value());
    EXPECT_EQ(after->sequence, 4u);
    EXPECT_EQ(filter.frames_occluded(), 2u);
    EXPECT_FALSE(filter.apply(std::nullopt, 2.0).has_value());
}

TEST(FaultInjectors, OutliersReplaceTheGivenFractionWithWildValues) {
    const FaultPlan plan(parse_fault_specs({"outliers=0.05"}));
    LeaderFaultFilter a(plan, 7), b(plan, 7), c(plan, 8);
    int wild = 0, differs = 0;
    const int n = 20000;
    for (uint32_t s = 1; s <= static_cast<uint32_t>(n); ++s) {
        const CameraFrame in = frame(s);
        const CameraFrame out = *a.apply(in, 0.0);
        EXPECT_EQ(out.range_m, a.apply(in, 0.01)->range_m) << "one decision per frame";
        EXPECT_EQ(out.range_m, b.apply(in, 0.0)->range_m) << "same seed, same outliers";
        if (out.range_m != c.apply(in, 0.0)->range_m) ++differs;
        if (out.range_m != in.range_m) {
            ++wild;
            EXPECT_GE(std::abs(out.range_m - in.range_m), 0.5 - 1e-9);  // 1 m true range: never clamped
            EXPECT_GE(std::abs(std::remainder(out.bearing_rad - in.bearing_rad, 2 * M_PI)), 20.0 * M_PI / 180 - 1e-9);
        }
    }
    EXPECT_NEAR(wild / static_cast<double>(n), 0.05, 0.006);
    EXPECT_GT(differs, n / 20) << "another seed picks other frames";
}

TEST(FaultInjectors, LatencyAsksTheSensorForAnOlderFrame) {
    const FaultPlan plan(parse_fault_specs({"latency=0.2"}));
    const LeaderFaultFilter filter(plan, 1);
    EXPECT_DOUBLE_EQ(filter.sensor_query_time(3.0), 2.8);
    const FaultPlan none;
    EXPECT_DOUBLE_EQ(LeaderFaultFilter(none, 1).sensor_query_time(3.0), 3.0);
}

TEST(FaultInjectors, FrameLossDropsOnlySensorFramesAtTheGivenRate) {
    SensorFrameLoss loss(0.2, 3), same(0.2, 3);
    can::CanFrame f;
    int dropped = 0;
    const int n = 50000;
    const uint32_t sensor_ids[] = {can::can_id::JointAngles_FL, can::can_id::JointRates_RR, can::can_id::ImuGyro,
                                   can::can_id::ImuAccel, can::can_id::LeaderMeasurement};
    for (int i = 0; i < n; ++i) {
        f.id = sensor_ids[i % 5];
        const bool d = loss.drops(f);
        EXPECT_EQ(d, same.drops(f));
        dropped += d ? 1 : 0;
    }
    EXPECT_NEAR(dropped / static_cast<double>(n), 0.2, 0.01);
    for (const uint32_t id : {can::can_id::FormationSetpoint, can::can_id::ModeRequest, can::can_id::Estop,
                              can::can_id::JointVoltageCmd_FL, can::can_id::FirmwareStatus}) {
        f.id = id;
        for (int i = 0; i < 100; ++i) EXPECT_FALSE(loss.drops(f)) << std::hex << id;
    }
    SensorFrameLoss off(0.0, 3);
    f.id = can::can_id::ImuAccel;
    for (int i = 0; i < 100; ++i) EXPECT_FALSE(off.drops(f));
}

TEST(FaultInjectors, PlanWindowsAndOnsets) {
    const FaultPlan plan(parse_fault_specs({"bus-off@2+0.5", "encoder-dropout=FR_hip@3", "heartbeat-loss@4"}));
    EXPECT_FALSE(plan.bus_off(1.999));
    EXPECT_TRUE(plan.bus_off(2.0));
    EXPECT_TRUE(plan.bus_off(2.499));
    EXPECT_FALSE(plan.bus_off(2.5));
    EXPECT_FALSE(plan.encoder_invalid(3, 2.99));
    EXPECT_TRUE(plan.encoder_invalid(3, 3.0));
    EXPECT_TRUE(plan.encoder_invalid(3, 100.0));
    EXPECT_FALSE(plan.encoder_invalid(4, 100.0));
    EXPECT_FALSE(plan.operator_silent(3.99));
    EXPECT_TRUE(plan.operator_silent(4.0));
    EXPECT_FALSE(plan.imu_dropped(100.0));
    EXPECT_DOUBLE_EQ(plan.frame_loss(), 0.0);
}

}  // namespace
