// The wheel motors' stall torque for MuJoCo's contact, fitted by simulation to the open-loop
// turn target.
//
// mujoco_drive_limits() (mujoco_calibration.hpp) solves the drive for an ideal Coulomb contact,
// whose wheels slip along (x, c) in a turn in place (achieved / eq. 2 turn rate
// c^2 / (c^2 + x^2) = 0.61 in the steering posture). MuJoCo's soft, regularised contact slips
// more (0.39-0.41 measured, tests/mujoco/mujoco_open_loop_test.cpp), so with that drive the
// robot turns at 12.5 deg/s instead of 18 (physical). The straight target is exact (no
// traction), so only the stall torque is refitted: the turn rate at full opposite command rises
// monotonically with it; a secant search from the Coulomb solution, each trial a turn in place
// on flat ground in the steering posture, finds the stall torque that turns at the target within
// kTurnFitTolerance, and the no-load rate is re-solved for it from the straight target.
// Deterministic (the same model every time) and cached per calibration in the process.
#pragma once

#include "host_sim/mujoco/mujoco_calibration.hpp"

namespace mht::mujoco {

inline constexpr double kTurnFitTolerance = 0.01;  // of the target turn rate

// The yaw rate of `cal` turning in place at full opposite command (steering posture, flat):
// averaged over 1 s after a 1 s spin-up.
double mujoco_open_loop_turn_rate(const MujocoCalibration& cal, const RobotGeometry& geometry);

// Returns cal.wheel_drive with the stall torque (and the no-load rate it implies) fitted.
mht::sim::HydraulicParams fit_mujoco_drive(const MujocoCalibration& cal, const RobotGeometry& geometry);

}  // namespace mht::mujoco
