// Hydraulic joint actuators: voltage -> rate with a dead-band, saturation and a first-order
// lag; joint limits stop a joint.
#include <gtest/gtest.h>

#include <cmath>

#include "host_sim/plant/skid_steer_plant.hpp"

namespace {

using namespace mht;
using namespace mht::sim;

constexpr size_t kHip = 0;  // FL_hip

SkidSteerPlant lifted_plant() {
    return SkidSteerPlant(physical_calibration(), kDefaultGeometry, TerrainProfile::flat(), kNeutralPosture);
}

double hip_rate_after(double volts, double seconds) {
    SkidSteerPlant plant = lifted_plant();
    JointArray v{};
    v[kHip] = volts;
    plant.set_voltages(v);
    const int steps = static_cast<int>(std::lround(seconds / 0.001));
    for (int k = 0; k < steps; ++k) plant.advance(0.001);
    return plant.state().qdot[kHip];
}

TEST(LegActuator, DeadBandPassesNothing) {
    const PlantCalibration cal = physical_calibration();
    EXPECT_EQ(hip_rate_after(0.9 * cal.leg.valve.dead_band_v, 1.0), 0.0);
    EXPECT_EQ(hip_rate_after(-0.9 * cal.leg.valve.dead_band_v, 1.0), 0.0);
    EXPECT_GT(hip_rate_after(2.0 * cal.leg.valve.dead_band_v, 1.0), 0.0);
}

TEST(LegActuator, SaturatesAtFullScale) {
    const PlantCalibration cal = physical_calibration();
    const double full = hip_rate_after(cal.leg.valve.full_scale_v, 0.5);
    EXPECT_NEAR(full, cal.leg.max_rate_radps, 0.01 * cal.leg.max_rate_radps);
    EXPECT_DOUBLE_EQ(hip_rate_after(2.0 * cal.leg.valve.full_scale_v, 0.5), full);
    EXPECT_NEAR(hip_rate_after(-cal.leg.valve.full_scale_v, 0.5), -full, 1e-12);
}

TEST(LegActuator, FirstOrderLag) {
    const PlantCalibration cal = physical_calibration();
    const double tau = cal.leg.valve.lag_s;
    const double v = 0.5 * (cal.leg.valve.full_scale_v + cal.leg.valve.dead_band_v);
    const double final_rate = hip_rate_after(v, 20 * tau);
    EXPECT_NEAR(hip_rate_after(v, tau) / final_rate, 1.0 - std::exp(-1.0), 0.01);
    EXPECT_NEAR(hip_rate_after(v, 3 * tau) / final_rate, 1.0 - std::exp(-3.0), 0.01);
}

TEST(LegActuator, JointLimitStopsTheJoint) {
    const PlantCalibration cal = physical_calibration();
    SkidSteerPlant plant = lifted_plant();
    JointArray v{};
    v[kHip] = cal.leg.valve.full_scale_v;
    plant.set_voltages(v);
    for (int k = 0; k < 500; ++k) plant.advance(0.01);
    EXPECT_DOUBLE_EQ(plant.state().q[kHip], cal.leg.hip_max_rad);
    EXPECT_EQ(plant.state().qdot[kHip], 0.0);
}

TEST(WheelDrive, TorqueLimitCapsTheDriveAgainstAWall) {
    // Climbing a wall-steep profile is impossible: the drive saturates at its torque limit.
    const PlantCalibration cal = physical_calibration();
    SkidSteerPlant plant(cal, kDefaultGeometry, TerrainProfile::ramp(0.5, 40.0, 1.0), kSteeringPosture);
    JointArray v{};
    for (int leg = 0; leg < kLegCount; ++leg) v[static_cast<size_t>(3 * leg + 2)] = cal.wheel.valve.full_scale_v;
    plant.set_voltages(v);
    for (int k = 0; k < 1000; ++k) plant.advance(0.01);
    for (double torque : plant.state().drive_torque_nm) EXPECT_LE(torque, cal.wheel.torque_limit_nm + 1e-9);
    EXPECT_LT(plant.state().x_m, 1.0);  // did not get up the 40 deg slope
}

TEST(WheelDrive, SymmetricLegSpreadLeavesTheChassisInPlace) {
    // Spread the wheels symmetrically with the wheel drives holding: the contacts slide and
    // drag, but front and rear drag cancel, so the chassis is pushed less than a millimetre.
    const PlantCalibration cal = physical_calibration();
    SkidSteerPlant plant(cal, kDefaultGeometry, TerrainProfile::flat(), kNeutralPosture);
    JointArray v{};
    // Front hips forward and rear hips back by the same voltage: symmetric spread.
    for (int leg = 0; leg < kLegCount; ++leg)
        v[static_cast<size_t>(3 * leg)] = is_front(static_cast<Leg>(leg)) ? 3.0 : -3.0;
    plant.set_voltages(v);
    const double sep0 = plant.wheel_separation_m();
    for (int k = 0; k < 50; ++k) plant.advance(0.01);
    EXPECT_GT(plant.wheel_separation_m(), sep0 + 0.02);
    EXPECT_NEAR(plant.state().x_m, 0.0, 1e-3);  // front and rear drag cancel
}

}  // namespace
