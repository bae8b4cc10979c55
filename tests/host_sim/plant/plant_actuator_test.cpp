// Electro-hydraulic joints (host_sim/plant/hydraulic_actuator.hpp): valve dead-band, rail
// saturation and spool lag; the orifice law's load effect; a closed valve holds against the
// load; joint limits stop a joint.
#include <gtest/gtest.h>

#include <cmath>

#include "host_sim/plant/hydraulic_actuator.hpp"
#include "host_sim/plant/skid_steer_plant.hpp"

namespace {

using namespace mht;
using namespace mht::sim;

constexpr size_t kHip = 0;  // FL_hip

SkidSteerPlant standing_plant() {
    return SkidSteerPlant(physical_calibration(), kDefaultGeometry, TerrainProfile::flat(), kNeutralPosture);
}

double hip_rate_after(double volts, double seconds) {
    SkidSteerPlant plant = standing_plant();
    JointArray v{};
    v[kHip] = volts;
    plant.set_voltages(v);
    const int steps = static_cast<int>(std::lround(seconds / 0.001));
    for (int k = 0; k < steps; ++k) plant.advance(0.001);
    return plant.state().qdot[kHip];
}

TEST(HydraulicValve, DeadBandAndRailSaturation) {
    const ValveParams v{12.0, 0.3, 5.0};
    EXPECT_EQ(valve_command(0.29, v), 0.0);
    EXPECT_EQ(valve_command(-0.29, v), 0.0);
    EXPECT_EQ(valve_command(std::nan(""), v), 0.0);
    EXPECT_NEAR(valve_command(0.3 + 0.5 * 11.7, v), 0.5, 1e-12);
    EXPECT_EQ(valve_command(12.0, v), 1.0);
    EXPECT_EQ(valve_command(48.0, v), 1.0);
    EXPECT_EQ(valve_command(-48.0, v), -1.0);
}

TEST(HydraulicValve, SpoolIsAFirstOrderLagOfItsBandwidth) {
    const ValveParams v{12.0, 0.0, 5.0};
    const double tau = 1.0 / (2.0 * M_PI * v.bandwidth_hz);
    ValveSpool spool;
    const int steps = static_cast<int>(std::lround(tau / 1e-4));
    for (int k = 0; k < steps; ++k) spool.advance(12.0, v, 1e-4);
    EXPECT_NEAR(spool.opening(), 1.0 - std::exp(-1.0), 2e-3);
}

TEST(HydraulicFlow, OrificeLawLoadSlowsAndAssistingLoadSpeeds) {
    const HydraulicParams h{{12.0, 0.3, 5.0}, 2.0, 50.0, 0.01};
    EXPECT_DOUBLE_EQ(hydraulic_rate(h, 1.0, 0.0), 2.0);                   // no load: w_0
    EXPECT_NEAR(hydraulic_rate(h, 1.0, 0.75), 2.0 * 0.5 - 0.0075, 1e-12);  // sqrt(1 - 3/4)
    EXPECT_NEAR(hydraulic_rate(h, 1.0, 1.0), -0.01, 1e-12);                // stall: only the leak
    EXPECT_GT(hydraulic_rate(h, 0.5, -0.5), hydraulic_rate(h, 0.5, 0.0));  // the load helps
    EXPECT_NEAR(hydraulic_rate(h, -0.5, -0.3), -hydraulic_rate(h, 0.5, 0.3), 1e-15);  // odd
    EXPECT_NEAR(hydraulic_rate(h, 0.0, 0.4), -0.004, 1e-15);  // closed: creeps with the load
}

TEST(HydraulicFlow, PressureForRateInvertsTheRate) {
    const HydraulicParams h{{12.0, 0.3, 5.0}, 2.0, 50.0, 0.01};
    for (double x : {-1.0, -0.4, 0.0, 0.3, 1.0})
        for (double p : {-0.9, -0.2, 0.0, 0.5, 0.95}) {
            const double rate = hydraulic_rate(h, x, p);
            EXPECT_NEAR(hydraulic_pressure_for_rate(h, x, rate), p, 1e-9) << "x " << x << " p " << p;
        }
    EXPECT_EQ(hydraulic_pressure_for_rate(h, 1.0, -5.0), 1.0);   // beyond stall: relief
    EXPECT_EQ(hydraulic_pressure_for_rate(h, 1.0, 50.0), -1.0);  // overrun: relief
}

TEST(LegActuator, DeadBandPassesOnlyTheLeak) {
    const PlantCalibration cal = physical_calibration();
    const double db = cal.leg.hydraulic.valve.dead_band_v;
    // Inside the dead-band the valve is closed: the joint creeps at most at the leakage rate.
    EXPECT_LE(std::abs(hip_rate_after(0.9 * db, 1.0)), cal.leg.hydraulic.leak_rate_radps);
    EXPECT_LE(std::abs(hip_rate_after(-0.9 * db, 1.0)), cal.leg.hydraulic.leak_rate_radps);
    EXPECT_GT(hip_rate_after(2.0 * db, 1.0), 10.0 * cal.leg.hydraulic.leak_rate_radps);
}

TEST(LegActuator, FullOpeningUnderLoadIsSlowerThanNoLoad) {
    const PlantCalibration cal = physical_calibration();
    const double up = hip_rate_after(12.0, 0.5);
    EXPECT_GT(up, 0.3 * cal.leg.hydraulic.no_load_rate_radps);
    EXPECT_LT(up, cal.leg.hydraulic.no_load_rate_radps * std::sqrt(2.0));
    EXPECT_DOUBLE_EQ(hip_rate_after(24.0, 0.5), up);  // the rail saturates the valve
}

TEST(LegActuator, JointLimitStopsTheJoint) {
    const PlantCalibration cal = physical_calibration();
    SkidSteerPlant plant = standing_plant();
    JointArray v{};
    v[kHip] = 12.0;
    plant.set_voltages(v);
    for (int k = 0; k < 500; ++k) plant.advance(0.01);
    EXPECT_DOUBLE_EQ(plant.state().q[kHip], cal.leg.hip_max_rad);
    EXPECT_EQ(plant.state().qdot[kHip], 0.0);
}

TEST(WheelDrive, ReliefCapsTheDriveAgainstAWall) {
    // Climbing a wall-steep profile is impossible: the drive saturates at its relief torque.
    const PlantCalibration cal = physical_calibration();
    SkidSteerPlant plant(cal, kDefaultGeometry, TerrainProfile::ramp(0.5, 40.0, 1.0), kSteeringPosture);
    JointArray v{};
    for (int leg = 0; leg < kLegCount; ++leg) v[static_cast<size_t>(3 * leg + 2)] = 12.0;
    plant.set_voltages(v);
    for (int k = 0; k < 1000; ++k) plant.advance(0.01);
    for (double torque : plant.state().drive_torque_nm)
        EXPECT_LE(torque, cal.wheel.hydraulic.stall_torque_nm + 1e-9);
    EXPECT_LT(plant.state().x_m, 1.0);  // did not get up the 40 deg slope
}

// The requirement: a hydraulic joint with a closed valve holds; with no command on the ramp
// the robot creeps <= 1 mm/s (both calibrations, both postures, facing up and down).
TEST(ClosedValves, HoldTheRobotOnTheRamp) {
    for (const PlantCalibration& cal : {physical_calibration(), lms_calibration()})
        for (const PostureSpec& posture : {kRampPosture, kSteeringPosture}) {
            // The whole robot on the 10 deg slope: foot far behind, slope long.
            SkidSteerPlant plant(cal, kDefaultGeometry, TerrainProfile::ramp(-5.0, 10.0, 20.0), posture);
            plant.set_voltages(JointArray{});
            for (int k = 0; k < 200; ++k) plant.advance(0.01);  // settle the 2 s transient
            const double x0 = plant.state().x_m, h0 = plant.state().attitude.height_m;
            for (int k = 0; k < 1000; ++k) plant.advance(0.01);
            const double creep_mps = std::abs(plant.state().x_m - x0) / 10.0;
            const double sink_mps = std::abs(plant.state().attitude.height_m - h0) / 10.0;
            std::printf("%s sep %.2f: creep %.3f mm/s, sink %.3f mm/s\n", cal.name.c_str(),
                        posture.wheel_separation_m, 1e3 * creep_mps, 1e3 * sink_mps);
            EXPECT_LE(creep_mps, 1e-3) << cal.name;
            EXPECT_LE(sink_mps, 1e-3) << cal.name;
        }
}

TEST(WheelDrive, SymmetricLegSpreadLeavesTheChassisInPlace) {
    // Spread the wheels symmetrically with the wheel valves closed: the contacts drag, but
    // front and rear drag cancel, so the chassis is pushed less than a millimetre.
    const PlantCalibration cal = physical_calibration();
    SkidSteerPlant plant(cal, kDefaultGeometry, TerrainProfile::flat(), kNeutralPosture);
    JointArray v{};
    for (int leg = 0; leg < kLegCount; ++leg)
        v[static_cast<size_t>(3 * leg)] = is_front(static_cast<Leg>(leg)) ? 3.0 : -3.0;
    plant.set_voltages(v);
    const double sep0 = plant.wheel_separation_m();
    for (int k = 0; k < 50; ++k) plant.advance(0.01);
    EXPECT_GT(plant.wheel_separation_m(), sep0 + 0.02);
    EXPECT_NEAR(plant.state().x_m, 0.0, 1e-3);
}

}  // namespace

namespace {

// The ramp manoeuvre's physical limit on the twin: every wheel at the 12 V rail from rest in
// the ramp posture, legs held, over the scenario's terrain (10 deg, foot 0.8 m ahead, 1.42 m
// long): the time the chassis takes to close the 2.45 m from the leader's 3.5 m to 1.05 m
// (the reach band). No controller can reach the range earlier; the enhanced follower's ramp
// bound is taken from it (tests/host_sim/app/enhanced_vs_paper_test.cpp).
double ramp_closing_time_s(const mht::sim::PlantCalibration& cal) {
    using namespace mht;
    using namespace mht::sim;
    SkidSteerPlant plant(cal, kDefaultGeometry, TerrainProfile::ramp(0.8, 10.0, 1.42), kRampPosture);
    JointArray v{};
    for (int leg = 0; leg < kLegCount; ++leg) v[static_cast<size_t>(3 * leg + 2)] = 12.0;
    plant.set_voltages(v);
    for (int k = 1; k <= 3000; ++k) {
        plant.advance(0.01);
        if (plant.state().x_m >= 2.45) return 0.01 * k;
    }
    return 1e9;
}

}  // namespace

TEST(RampLimit, FullCommandClosesTheGapNoFasterThanThePhysics) {
    const double physical = ramp_closing_time_s(mht::sim::physical_calibration());
    const double lms = ramp_closing_time_s(mht::sim::lms_calibration());
    std::printf("ramp, full command from rest: 2.45 m in %.2f s (physical), %.2f s (lms)\n", physical, lms);
    // At the speed limits a kinematic robot would need 2.45 / 0.44 = 5.6 s and 2.45 / 1.4 = 1.75 s;
    // the hydraulic motors slow under the slope's load and from rest, so the twin needs longer.
    EXPECT_GT(physical, 2.45 / 0.44);
    EXPECT_GT(lms, 2.45 / 1.4);
    EXPECT_LT(physical, 9.0);  // the paper's robot reached its range in 9 s under the paper law
}
