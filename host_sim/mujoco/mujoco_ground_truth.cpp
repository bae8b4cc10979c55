// MujocoPlant::ground_truth() (ground_truth.hpp), from MuJoCo's state after refresh_state():
// the chassis body's pose (its origin is the centre of the hip-axes plane, mjcf_model.cpp);
// per wheel the terrain point nearest its centre, in contact when MuJoCo's contact list holds
// the wheel's tyre geom (the list of the last step), and the velocity of the wheel's material
// point at the contact from the wheel body's spatial velocity.
#include <cmath>

#include "host_sim/mujoco/mujoco_plant.hpp"
#include "host_sim/plant/height_field.hpp"
#include "host_sim/plant/terrain_distance.hpp"

namespace mht::mujoco {

namespace {
Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
}  // namespace

mht::sim::GroundTruth MujocoPlant::ground_truth() const {
    require_usable();
    const mjModel* m = model_.get();
    const mjData* d = data_.get();
    const mht::sim::ProfileHeightField field(terrain_);
    mht::sim::GroundTruth t;
    const mjtNum* c = d->xpos + 3 * chassis_body_;
    t.centre_world = {c[0], c[1], c[2]};
    const mht::sim::TerrainFoot foot = field.nearest_point(t.centre_world);
    t.foot_world = foot.point;
    t.height_m = foot.distance_m;
    t.pitch_rad = state_.attitude.pitch_rad;
    t.roll_rad = state_.attitude.roll_rad;

    for (size_t leg = 0; leg < static_cast<size_t>(kLegCount); ++leg) {
        const int body = wheel_body_[leg];
        const mjtNum* w = d->xpos + 3 * body;
        const Vec3 centre{w[0], w[1], w[2]};
        const mht::sim::TerrainFoot contact = field.nearest_point(centre);
        mht::sim::WheelTruth& wt = t.wheels[leg];
        wt.contact_world = contact.point;
        wt.normal = contact.normal;
        for (int i = 0; i < d->ncon && !wt.in_contact; ++i)
            wt.in_contact = d->contact[i].geom1 == tyre_geom_[leg] || d->contact[i].geom2 == tyre_geom_[leg];
        if (!wt.in_contact) continue;
        // Spatial velocity at the body's origin (the wheel centre), world axes: angular, linear.
        mjtNum vel[6];
        mj_objectVelocity(m, d, mjOBJ_XBODY, body, vel, 0);
        const Vec3 omega{vel[0], vel[1], vel[2]};
        const Vec3 arm{contact.point.x - centre.x, contact.point.y - centre.y, contact.point.z - centre.z};
        const Vec3 spin = cross(omega, arm);
        const Vec3 v{vel[3] + spin.x, vel[4] + spin.y, vel[5] + spin.z};
        const mjtNum* R = d->xmat + 9 * body;  // row-major: column 1 is the wheel's y axis, its axle
        const mht::sim::ContactSlip slip = mht::sim::contact_slip(v, contact.normal, {R[1], R[4], R[7]});
        wt.slip_long_mps = slip.long_mps;
        wt.slip_lat_mps = slip.lat_mps;
    }
    return t;
}

}  // namespace mht::mujoco
