// The kinematic plant's tyre law in MuJoCo's contact. MuJoCo's friction is Coulomb at a point:
// a wheel that skids sideways meets mu N at any slide speed, so every rolling turn of a
// skid-steer robot costs the full skid torque (README: the paper controller then lags 65 deg).
// A tyre's lateral force grows with its slip; the kinematic plant models it as
// mu_turn N S(v_lat / v_turn), S(x) = x / sqrt(1 + x^2) (skid_steer_plant.hpp). Here each wheel
// contact's frame is turned so its first tangent is the wheel's rolling direction, which keeps
// Coulomb friction at mu_long (traction, and a braked wheel holds on the ramp), and its second
// tangent's coefficient becomes mu_turn S(v_lat / v_turn) of the wheel's lateral slide speed at
// the contact, evaluated at the step's start (its time constant, ~20 ms, is far above 1 ms).
#pragma once

#include <mujoco/mujoco.h>

#include <array>

#include "firmware/robot/conventions.hpp"

namespace mht::mujoco {

struct TyreLaw {
    double mu_long;               // along the rolling direction (the file's ground.mu_long)
    double mu_turn;               // lateral, at full slide (ground.mu_turn)
    double turn_slide_scale_mps;  // lateral slide speed at which it reaches 71% (ground.turn_slide_scale_mps)
};

// The lateral coefficient for a lateral slide speed (never below a floor that keeps MuJoCo's
// elliptic cone well conditioned).
double tyre_lateral_mu(const TyreLaw& law, double lateral_slide_mps);

// Rewrites the contacts of d that involve a wheel body (after collision, before the constraint
// rows are built from them): frame along the wheel, friction (mu_long, lateral law, spin as
// given). Returns how many contacts it rewrote.
int apply_tyre_law(const mjModel* m, mjData* d, const std::array<int, kLegCount>& wheel_bodies, const TyreLaw& law);

}  // namespace mht::mujoco
