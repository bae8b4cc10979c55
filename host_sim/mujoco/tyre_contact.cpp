#include "host_sim/mujoco/tyre_contact.hpp"

#include <algorithm>
#include <cmath>

#include "host_sim/plant/calibration.hpp"

namespace mht::mujoco {

namespace {

constexpr double kMinLateralMu = 1e-3;

void normalise(mjtNum v[3]) {
    const mjtNum n = mju_norm3(v);
    if (n > 0.0) mju_scl3(v, v, 1.0 / n);
}

}  // namespace

double tyre_lateral_mu(const TyreLaw& law, double lateral_slide_mps) {
    return std::max(kMinLateralMu, law.mu_turn * std::abs(mht::sim::smooth_sign(lateral_slide_mps / law.turn_slide_scale_mps)));
}

int apply_tyre_law(const mjModel* m, mjData* d, const std::array<int, kLegCount>& wheel_bodies, const TyreLaw& law) {
    int rewritten = 0;
    for (int i = 0; i < d->ncon; ++i) {
        mjContact& c = d->contact[i];
        int wheel = -1;
        for (int b : wheel_bodies)
            if (m->geom_bodyid[c.geom1] == b || m->geom_bodyid[c.geom2] == b) wheel = b;
        if (wheel < 0 || c.dim < 3) continue;
        // Tangent 1 along the rolling direction: the axle (the wheel body's y axis) x normal.
        const mjtNum* R = d->xmat + 9 * wheel;
        const mjtNum axle[3] = {R[1], R[4], R[7]};
        mjtNum* n = c.frame;
        mjtNum* t1 = c.frame + 3;
        mjtNum* t2 = c.frame + 6;
        mju_cross(t1, axle, n);
        if (mju_norm3(t1) < 1e-6) continue;  // the axle along the normal: the wheel lies flat
        normalise(t1);
        mju_cross(t2, n, t1);
        normalise(t2);
        // The wheel's material point at the contact: v_centre + w x (p - centre), world frame.
        mjtNum vel[6];
        mj_objectVelocity(m, d, mjOBJ_BODY, wheel, vel, 0);
        mjtNum arm[3], spin[3];
        mju_sub3(arm, c.pos, d->xpos + 3 * wheel);
        mju_cross(spin, vel, arm);
        const mjtNum v_lat = mju_dot3(vel + 3, t2) + mju_dot3(spin, t2);
        c.friction[0] = law.mu_long;
        c.friction[1] = tyre_lateral_mu(law, v_lat);
        ++rewritten;
    }
    return rewritten;
}

}  // namespace mht::mujoco
