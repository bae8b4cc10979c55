// Both plant calibrations reproduce the paper's open-loop figures in the steering posture
// (full command straight: 0.44 / 1.4 m/s; full opposite commands: 18 / 22 deg/s, +-10%), and
// the skid-steer model behaves as its references say it should.
#include <gtest/gtest.h>

#include <cmath>

#include "host_sim/plant/skid_steer_plant.hpp"

namespace {

using namespace mht;
using namespace mht::sim;

constexpr double kRadToDeg = 180.0 / M_PI;

// Wheel voltages: left and right sides.
JointArray wheel_volts(double left, double right) {
    JointArray v{};
    for (int leg = 0; leg < kLegCount; ++leg)
        v[static_cast<size_t>(3 * leg + 2)] = is_left(static_cast<Leg>(leg)) ? left : right;
    return v;
}

struct Steady {
    double v_mps;
    double omega_dps;
};

Steady run_open_loop(const PlantCalibration& cal, const PostureSpec& posture, double left_v,
                     double right_v, double substep = 0.001, double seconds = 8.0) {
    SkidSteerPlant plant(cal, kDefaultGeometry, TerrainProfile::flat(), posture, substep);
    plant.set_voltages(wheel_volts(left_v, right_v));
    for (int k = 0; k < static_cast<int>(seconds / 0.01); ++k) plant.advance(0.01);
    return {plant.state().v_mps, plant.state().omega_radps * kRadToDeg};
}

constexpr double kFull = 12.0;  // the firmware's voltage limit, the valves' full scale

TEST(PlantCalibration, PhysicalOpenLoopFiguresInSteeringPosture) {
    const PlantCalibration cal = physical_calibration();
    const Steady straight = run_open_loop(cal, kSteeringPosture, kFull, kFull);
    const Steady turn = run_open_loop(cal, kSteeringPosture, -kFull, kFull);
    EXPECT_NEAR(straight.v_mps, 0.44, 0.044);
    EXPECT_NEAR(straight.omega_dps, 0.0, 1e-6);
    EXPECT_NEAR(turn.omega_dps, 18.0, 1.8);
    // Turning in place does not translate the robot. Not exactly 0: the closed hip and knee
    // valves leak under load (front and rear legs are not mirror images), moving the wheel
    // centres by a fraction of a mm/s; the creep requirement (<= 1 mm/s) bounds it.
    EXPECT_NEAR(turn.v_mps, 0.0, 1e-3);
    std::printf("physical open loop: %.4f m/s, %.3f deg/s\n", straight.v_mps, turn.omega_dps);
}

TEST(PlantCalibration, LmsOpenLoopFiguresInSteeringPosture) {
    const PlantCalibration cal = lms_calibration();
    const Steady straight = run_open_loop(cal, kSteeringPosture, kFull, kFull);
    const Steady turn = run_open_loop(cal, kSteeringPosture, kFull, -kFull);
    EXPECT_NEAR(straight.v_mps, 1.4, 0.14);
    EXPECT_NEAR(turn.omega_dps, -22.0, 2.2);  // right turn: clockwise
    std::printf("lms open loop: %.4f m/s, %.3f deg/s\n", straight.v_mps, turn.omega_dps);
}

TEST(PlantCalibration, FiguresDoNotDependOnTheSubstep) {
    const PlantCalibration cal = physical_calibration();
    const Steady coarse = run_open_loop(cal, kSteeringPosture, -kFull, kFull, 0.001);
    const Steady fine = run_open_loop(cal, kSteeringPosture, -kFull, kFull, 0.0002);
    EXPECT_NEAR(coarse.omega_dps, fine.omega_dps, 0.01 * std::abs(fine.omega_dps));
}

// A small differential command: how much of the kinematic turn rate (eq. 2 of the paper) the
// robot achieves. The LMS model's high skid resistance makes it much lower.
double turn_efficiency(const PlantCalibration& cal) {
    const double volts = 1.5;  // a few percent of full scale, above the dead-band
    SkidSteerPlant plant(cal, kDefaultGeometry, TerrainProfile::flat(), kSteeringPosture);
    plant.set_voltages(wheel_volts(-volts, volts));
    for (int k = 0; k < 800; ++k) plant.advance(0.01);
    const PlantState& s = plant.state();
    const double r = kDefaultGeometry.wheel_radius_m, c = kDefaultGeometry.half_track_m;
    const double kinematic = r * (s.qdot[3 * 1 + 2] - s.qdot[3 * 0 + 2]) / (2.0 * c);  // eq. 2
    return s.omega_radps / kinematic;
}

TEST(PlantCalibration, LmsTurnsWithMoreSkidResistance) {
    const double physical = turn_efficiency(physical_calibration());
    const double lms = turn_efficiency(lms_calibration());
    std::printf("turn efficiency (actual / kinematic) at a small command: physical %.2f, lms %.2f\n",
                physical, lms);
    EXPECT_GT(physical, 0.5);
    EXPECT_LT(physical, 1.0);  // a skid-steer robot never turns at the kinematic rate
    // The paper: the LMS model's skid resistance is "more substantial" than the robot's. By how
    // much the fit decides (host_sim/plant/calibrations/FIT_REPORT.md); in the closed loop the
    // lms robot turns at 0.69 of omega_d against the robot's 0.86 (paper_quarter_circle_test).
    EXPECT_LT(lms, physical);
}

TEST(PlantCalibration, TurningResistanceGrowsWithWheelSeparation) {
    const PlantCalibration cal = physical_calibration();
    const Steady steering = run_open_loop(cal, kSteeringPosture, -kFull, kFull);
    const Steady ramp = run_open_loop(cal, kRampPosture, -kFull, kFull);
    EXPECT_GT(ramp.omega_dps, 0.0);
    EXPECT_LT(ramp.omega_dps, 0.5 * steering.omega_dps);
}

TEST(PlantCalibration, DerivationRefusesAnUnturnableRobot) {
    PlantCalibration cal = physical_calibration();
    cal.ground.mu_turn = 5.0;  // lateral friction the traction can never overcome
    EXPECT_THROW(derive_drive_limits(cal, kDefaultGeometry), std::logic_error);
}

}  // namespace
