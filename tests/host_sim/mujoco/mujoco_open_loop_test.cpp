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

// The calibrations' open-loop targets (steering posture, full command; paper section IV.A):
// physical 0.44 m/s, 18 deg/s; lms 1.4 m/s, 22 deg/s. The straight speed is solved exactly
// (2%, as the drive's rolling-resistance equation is exact); the turn rate is fitted by
// simulation (mujoco_drive_fit.hpp) and held here to the kinematic plant's 10% on a separate run.
TEST(MujocoOpenLoop, FullCommandStraightSpeedMatchesEachCalibration) {
    for (const PlantCalibration& base : {physical_calibration(), lms_calibration()}) {
        MujocoPlant plant(mujoco_calibration(base), kDefaultGeometry, TerrainProfile::flat(), kSteeringPosture);
        const OpenLoopMeans m = run_open_loop(plant, wheel_volts(kFullVolts, kFullVolts), 1.5, 1.0);
        std::printf("mujoco %s straight: %.4f m/s (target %.2f), yaw %.4f deg/s\n", base.name.c_str(), m.v_mps,
                    base.target_speed_mps, m.omega_radps * kRadToDeg);
        EXPECT_NEAR(m.v_mps, base.target_speed_mps, 0.02 * base.target_speed_mps) << base.name;
        EXPECT_NEAR(m.omega_radps * kRadToDeg, 0.0, 0.1) << base.name;
    }
}

TEST(MujocoOpenLoop, FullCommandTurnInPlaceMatchesEachCalibration) {
    for (const PlantCalibration& base : {physical_calibration(), lms_calibration()})
        for (const double left : {-kFullVolts, kFullVolts}) {  // left turn, then right turn
            const MujocoCalibration cal = mujoco_calibration(base);
            MujocoPlant plant(cal, kDefaultGeometry, TerrainProfile::flat(), kSteeringPosture);
            const OpenLoopMeans m = run_open_loop(plant, wheel_volts(left, -left), 1.5, 2.0);
            std::printf("mujoco %s turn in place: %+.2f deg/s (target %.1f), achieved / eq. 2 %.3f; drive: no-load "
                        "%.3f rad/s, stall %.3f N m\n",
                        base.name.c_str(), m.omega_radps * kRadToDeg, base.target_turn_rate_radps * kRadToDeg,
                        m.turn_ratio(), cal.wheel_drive.no_load_rate_radps, cal.wheel_drive.stall_torque_nm);
            const double expected = (left < 0.0 ? 1.0 : -1.0) * base.target_turn_rate_radps;
            EXPECT_NEAR(m.omega_radps, expected, 0.1 * base.target_turn_rate_radps) << base.name;
        }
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

// The paper chose the steering posture "since it allows the robot to turn in both simulation and
// experiments" (section IV.A): the long separation turns far worse, or not at all.
TEST(MujocoOpenLoop, TheLongWheelSeparationTurnsMarkedlyWorse) {
    const TurnFigures steering = turn_in_place(kSteeringPosture);  // 0.450 m
    const TurnFigures ramp = turn_in_place(kRampPosture);          // 0.930 m
    // The steering posture turns (counter-clockwise, left wheels back), not as eq. 2 says.
    EXPECT_GT(steering.mujoco_dps, 1.0);
    EXPECT_LT(steering.mujoco_ratio, 0.9);
    // Markedly: the long separation turns at under half the short one's rate for the same
    // command, and does not turn the wrong way.
    EXPECT_LT(ramp.mujoco_dps, 0.5 * steering.mujoco_dps);
    EXPECT_GE(ramp.mujoco_dps, 0.0);
}

// A closed valve holds (issue 14, Done when): with no command on the 10 deg ramp the robot
// creeps <= 1 mm/s and sinks <= 1 mm/s, both calibrations, ramp and steering postures. Only the
// valves' leakage lets it move (hydraulic_actuator.hpp).
TEST(MujocoClosedValves, HoldTheRobotOnTheRamp) {
    for (const PlantCalibration& base : {physical_calibration(), lms_calibration()})
        for (const PostureSpec& posture : {kRampPosture, kSteeringPosture}) {
            // The whole robot on the slope: foot 2 m behind it, 6 m long.
            MujocoPlant plant(mujoco_calibration(base), kDefaultGeometry, TerrainProfile::ramp(-2.0, 10.0, 6.0),
                              posture);
            EXPECT_LT(plant.state().attitude.pitch_rad, -0.15) << base.name;  // it stands on the slope, nose up
            const JointArray closed{};
            run_open_loop(plant, closed, 2.0, 0.0);  // the settle's transient
            const PlantState before = plant.state();
            const double height0 = plant.posture_height_m();
            const double seconds = 5.0;
            run_open_loop(plant, closed, 0.0, seconds);
            const PlantState& after = plant.state();
            const double creep = std::hypot(after.x_m - before.x_m, after.y_m - before.y_m,
                                            after.attitude.height_m - before.attitude.height_m) / seconds;
            // Sinking: the chassis coming down towards the slope, its height above the ground
            // under the hips (posture height) falling.
            const double sink = std::abs(plant.posture_height_m() - height0) / seconds;
            std::printf("%s sep %.2f, valves closed on the 10 deg ramp: creep %.3f mm/s (x %+.4f mm), sink %.3f mm/s\n",
                        base.name.c_str(), posture.wheel_separation_m, creep * 1e3, (after.x_m - before.x_m) * 1e3,
                        sink * 1e3);
            EXPECT_LE(creep, 1e-3) << base.name << " sep " << posture.wheel_separation_m;
            EXPECT_LE(sink, 1e-3) << base.name << " sep " << posture.wheel_separation_m;
        }
}

}  // namespace
