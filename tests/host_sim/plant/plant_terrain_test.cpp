// Terrain contact and the four-wheel chassis fit: where a wheel rests, and the chassis
// height, pitch and roll that the wheels' contacts give.
#include <gtest/gtest.h>

#include <cmath>

#include "host_sim/plant/chassis_contact.hpp"
#include "host_sim/plant/leg_kinematics.hpp"
#include "host_sim/plant/skid_steer_plant.hpp"
#include "host_sim/plant/terrain.hpp"

namespace {

using namespace mht;
using namespace mht::sim;

constexpr double kDeg = M_PI / 180.0;
constexpr double kR = 0.1;

TEST(Terrain, WheelOnFlatGroundRestsOneRadiusUp) {
    const TerrainProfile flat = TerrainProfile::flat();
    EXPECT_DOUBLE_EQ(flat.support(3.0, kR).centre_z_m, kR);
    EXPECT_DOUBLE_EQ(flat.support(3.0, kR).slope_rad, 0.0);
}

TEST(Terrain, RampMatchesThePaperDimensions) {
    const TerrainProfile ramp = TerrainProfile::ramp(0.8, 10.0, 1.42);
    const double top_x = 0.8 + 1.42 * std::cos(10 * kDeg);
    EXPECT_NEAR(ramp.height_at(top_x + 1.0), 1.42 * std::sin(10 * kDeg), 1e-12);
    EXPECT_NEAR(ramp.height_at(0.8), 0.0, 1e-12);
    EXPECT_NEAR(ramp.height_at(0.8 + 0.5), 0.5 * std::tan(10 * kDeg), 1e-12);
    // On the slope's interior the centre is r / cos(slope) above the surface under it.
    const WheelSupport mid = ramp.support(1.5, kR);
    EXPECT_NEAR(mid.centre_z_m, ramp.height_at(1.5) + kR / std::cos(10 * kDeg), 1e-12);
    EXPECT_NEAR(mid.slope_rad, 10 * kDeg, 1e-12);
}

TEST(Terrain, WheelRollsOverTheTopEdgeContinuously) {
    const TerrainProfile ramp = TerrainProfile::ramp(0.8, 10.0, 1.42);
    double previous = ramp.support(1.9, kR).centre_z_m;
    double previous_slope = 10 * kDeg;
    for (double x = 1.9; x < 2.5; x += 0.001) {
        const WheelSupport s = ramp.support(x, kR);
        EXPECT_NEAR(s.centre_z_m, previous, 0.0015) << "at x = " << x;
        EXPECT_LE(s.slope_rad, previous_slope + 1e-9) << "slope only eases over the top";
        EXPECT_GE(s.centre_z_m, previous - 1e-12) << "never dips";
        previous = s.centre_z_m;
        previous_slope = s.slope_rad;
    }
    EXPECT_NEAR(previous_slope, 0.0, 1e-12);
}

std::array<Vec3, 4> level_wheels(double separation, double hip_to_wheel_z) {
    const double half = 0.5 * separation, c = 0.28;
    return {{{half, c, -hip_to_wheel_z}, {half, -c, -hip_to_wheel_z}, {-half, c, -hip_to_wheel_z},
             {-half, -c, -hip_to_wheel_z}}};
}

TEST(ChassisFit, FlatGroundGivesTheLegHeight) {
    const ContactFit fit = fit_chassis(TerrainProfile::flat(), kR, 0.0, 0.0, 0.3,
                                       level_wheels(0.45, 0.309), {0.3, 0.05, -0.05});
    EXPECT_NEAR(fit.attitude.height_m, 0.409, 1e-9);
    EXPECT_NEAR(fit.attitude.pitch_rad, 0.0, 1e-9);
    EXPECT_NEAR(fit.attitude.roll_rad, 0.0, 1e-9);
}

TEST(ChassisFit, WholeChassisOnTheSlopePitchesNoseUpByTheSlope) {
    const TerrainProfile ramp = TerrainProfile::ramp(-5.0, 10.0, 20.0);
    const ContactFit fit = fit_chassis(ramp, kR, 0.0, 0.0, 0.0, level_wheels(0.93, 0.309), {});
    EXPECT_NEAR(fit.attitude.pitch_rad, -10 * kDeg, 1e-6);  // nose up is negative pitch
    EXPECT_NEAR(fit.attitude.roll_rad, 0.0, 1e-9);
    EXPECT_LT(fit.max_residual_m, 1e-6);
}

TEST(ChassisFit, LongerLeftLegsRollTheChassisRight) {
    std::array<Vec3, 4> w = level_wheels(0.6, 0.28);
    w[0].z -= 0.02;  // left legs 2 cm longer: the left side rises
    w[2].z -= 0.02;
    const ContactFit fit = fit_chassis(TerrainProfile::flat(), kR, 0.0, 0.0, 0.0, w, {});
    EXPECT_NEAR(fit.attitude.roll_rad, std::asin(0.02 / 0.56), 1e-4);  // left side up: positive
    EXPECT_NEAR(fit.attitude.pitch_rad, 0.0, 1e-9);
}

TEST(LegKinematics, PostureRoundTripAndKneeForward) {
    for (const PostureSpec& p : {kNeutralPosture, kSteeringPosture, kRampPosture}) {
        for (bool front : {true, false}) {
            const LegPoint target = posture_wheel_point(kDefaultGeometry, p, front);
            const LegAngles a = leg_inverse(kDefaultGeometry, target);
            const LegPoint back = leg_forward(kDefaultGeometry, a.hip_rad, a.knee_rad);
            EXPECT_NEAR(back.x_m, target.x_m, 1e-12);
            EXPECT_NEAR(back.z_m, target.z_m, 1e-12);
            EXPECT_LT(a.knee_rad, 0.0);
        }
    }
}

TEST(Plant, StartsInTheNeutralPostureAtRest) {
    SkidSteerPlant plant(physical_calibration(), kDefaultGeometry, TerrainProfile::flat(), kNeutralPosture);
    EXPECT_NEAR(plant.posture_height_m(), 0.38, 1e-9);
    EXPECT_NEAR(plant.wheel_separation_m(), 0.60, 1e-9);
    // Zero volts: the closed valves hold. Not exactly still: the loaded hips and knees leak
    // (front and rear legs are not mirror images), so the chassis creeps, within the twin's
    // closed-valve requirement of 1 mm/s.
    for (int k = 0; k < 100; ++k) plant.advance(0.01);
    EXPECT_NEAR(plant.state().x_m, 0.0, 1e-3);
    const ImuTruth imu = plant.imu_truth();
    EXPECT_NEAR(imu.specific_force_mps2.z, 9.81, 1e-9);
}

TEST(Plant, ImuSeesTheRampPitch) {
    SkidSteerPlant plant(physical_calibration(), kDefaultGeometry,
                         TerrainProfile::ramp(-5.0, 10.0, 20.0), kRampPosture);
    const ImuTruth imu = plant.imu_truth();
    // Nose up (pitch -10 deg): gravity's reaction has a forward component +g sin(10 deg).
    EXPECT_NEAR(imu.specific_force_mps2.x, 9.81 * std::sin(10 * kDeg), 1e-6);
}

}  // namespace
