// The MuJoCo plant open loop: straight speed calibrated to the calibration's target, turn rate
// against the paper's kinematic prediction (eq. 2) in both postures, creep of a braked robot
// on the 10 deg ramp. Each figure is printed; the kinematic plant's are printed beside them.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/host_sim/mujoco/mujoco_test_support.hpp"

namespace {

using namespace mht;
using namespace mht::sim;
using namespace mht::mujoco;
using namespace mht::mujoco::testing;

TEST(MujocoOpenLoop, FullCommandStraightSpeedMatchesThePhysicalCalibration) {
    const PlantCalibration physical = physical_calibration();
    MujocoPlant plant(mujoco_calibration(physical), kDefaultGeometry, TerrainProfile::flat(), kSteeringPosture);
    const OpenLoopMeans m = run_open_loop(plant, wheel_volts(kFullVolts, kFullVolts), 1.5, 1.0);
    std::printf("mujoco physical straight: %.4f m/s (target %.2f), yaw %.4f deg/s\n", m.v_mps,
                physical.target_speed_mps, m.omega_radps * kRadToDeg);
    EXPECT_NEAR(m.v_mps, physical.target_speed_mps, 0.02 * physical.target_speed_mps);
    EXPECT_NEAR(m.omega_radps * kRadToDeg, 0.0, 0.1);
}

TEST(MujocoOpenLoop, ReverseIsTheMirrorOfForward) {
    MujocoPlant plant(mujoco_calibration(physical_calibration()), kDefaultGeometry, TerrainProfile::flat(),
                      kSteeringPosture);
    const OpenLoopMeans m = run_open_loop(plant, wheel_volts(-kFullVolts, -kFullVolts), 1.5, 0.5);
    EXPECT_NEAR(m.v_mps, -physical_calibration().target_speed_mps, 0.02 * 0.44);
}

struct TurnFigures {
    double mujoco_ratio;
    double kinematic_ratio;
    double mujoco_dps;
};

// Opposite half-scale commands, turning in place: achieved yaw rate / eq. 2's prediction
// from the wheels' measured rolling rates.
TurnFigures turn_in_place(const PostureSpec& posture) {
    const PlantCalibration physical = physical_calibration();
    const JointArray volts = wheel_volts(-0.5 * kFullVolts, 0.5 * kFullVolts);
    MujocoPlant mj(mujoco_calibration(physical), kDefaultGeometry, TerrainProfile::flat(), posture);
    const OpenLoopMeans m = run_open_loop(mj, volts, 1.0, 2.0);
    SkidSteerPlant kin(physical, kDefaultGeometry, TerrainProfile::flat(), posture);
    const OpenLoopMeans k = run_open_loop(kin, volts, 1.0, 2.0);
    std::printf("separation %.3f m: mujoco %.2f deg/s, eq. 2 %.2f deg/s, ratio %.3f; kinematic plant "
                "%.2f deg/s, eq. 2 %.2f deg/s, ratio %.3f\n",
                posture.wheel_separation_m, m.omega_radps * kRadToDeg, m.eq2_omega_radps * kRadToDeg,
                m.turn_ratio(), k.omega_radps * kRadToDeg, k.eq2_omega_radps * kRadToDeg, k.turn_ratio());
    return {m.turn_ratio(), k.turn_ratio(), m.omega_radps * kRadToDeg};
}

TEST(MujocoOpenLoop, TheLongWheelSeparationTurnsMarkedlyWorse) {
    const TurnFigures steering = turn_in_place(kSteeringPosture);  // 0.450 m
    const TurnFigures ramp = turn_in_place(kRampPosture);          // 0.930 m
    // Both postures turn (counter-clockwise, left wheels back), neither as eq. 2 says.
    EXPECT_GT(steering.mujoco_dps, 1.0);
    EXPECT_GT(ramp.mujoco_dps, 0.1);
    EXPECT_LT(steering.mujoco_ratio, 0.9);
    // Markedly: the long separation achieves under half the short one's fraction.
    EXPECT_LT(ramp.mujoco_ratio, 0.5 * steering.mujoco_ratio);
    EXPECT_GT(ramp.mujoco_ratio, 0.0);
}

TEST(MujocoOpenLoop, BrakedRobotOnTheRampCreepsAtMostOneMillimetrePerSecond) {
    // The whole robot on the slope: foot 2 m behind it, 6 m long. Valves closed.
    MujocoPlant plant(mujoco_calibration(physical_calibration()), kDefaultGeometry,
                      TerrainProfile::ramp(-2.0, 10.0, 6.0), kRampPosture);
    EXPECT_LT(plant.state().attitude.pitch_rad, -0.15);  // it stands on the slope, nose up
    const JointArray closed{};
    for (int k = 0; k < 50; ++k) plant.advance(0.01);  // the settle's transient
    const PlantState before = plant.state();
    const double seconds = 2.0;
    run_open_loop(plant, closed, 0.0, seconds);
    const PlantState& after = plant.state();
    const double creep = std::hypot(after.x_m - before.x_m, after.y_m - before.y_m) / seconds;
    std::printf("braked on the 10 deg ramp: creep %.3f mm/s (x %+.4f mm)\n", creep * 1e3,
                (after.x_m - before.x_m) * 1e3);
    EXPECT_LE(creep, 1e-3);
}

}  // namespace
