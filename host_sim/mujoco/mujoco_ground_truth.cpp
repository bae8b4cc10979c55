// MujocoPlant::ground_truth() (ground_truth.hpp), from MuJoCo's state:
//   * chassis: the chassis body's pose (its origin is the centre of the hip-axes plane,
//     mjcf_model.cpp) after refresh_state();
//   * wheels: the terrain point nearest the wheel centre; on the ground when that point is
//     within kWheelContactToleranceM of the tyre (MuJoCo's own contact list flickers: a skidding
//     wheel hops by micrometres, in and out of contact from one 1 ms step to the next);
//   * slip: the velocity of the wheel's material point at the contact, from the wheel body's
//     spatial velocity, sampled after every step (sample_slip) and averaged over the last
//     kImuWindow steps in which the wheel was on the ground; NaN if it was in none.
#include <algorithm>
#include <cmath>

#include "host_sim/mujoco/mujoco_plant.hpp"
#include "host_sim/plant/height_map.hpp"

namespace mht::mujoco {

namespace {
Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
}  // namespace

void MujocoPlant::sample_slip() {
    const mjModel* m = model_.get();
    const mjData* d = data_.get();
    const mht::sim::TerrainField terrain(terrain_);
    const mht::sim::HeightField& field = terrain.get();
    std::array<double, 2 * kLegCount>& sample = slip_ring_[static_cast<size_t>(slip_next_)];
    for (size_t leg = 0; leg < static_cast<size_t>(kLegCount); ++leg) {
        const int body = wheel_body_[leg];
        const mjtNum* w = d->xpos + 3 * body;
        const Vec3 centre{w[0], w[1], w[2]};
        const mht::sim::TerrainFoot contact = field.nearest_point(centre);
        sample[2 * leg] = sample[2 * leg + 1] = std::nan("");
        if (!(contact.distance_m <= geometry_.wheel_radius_m + mht::sim::kWheelContactToleranceM)) continue;
        // Spatial velocity at the body's origin (the wheel centre), world axes: angular, linear.
        mjtNum vel[6];
        mj_objectVelocity(m, d, mjOBJ_XBODY, body, vel, 0);
        const Vec3 omega{vel[0], vel[1], vel[2]};
        const Vec3 arm{contact.point.x - centre.x, contact.point.y - centre.y, contact.point.z - centre.z};
        const Vec3 spin = cross(omega, arm);
        const Vec3 v{vel[3] + spin.x, vel[4] + spin.y, vel[5] + spin.z};
        const mjtNum* R = d->xmat + 9 * body;  // row-major: column 1 is the wheel's y axis, its axle
        const mht::sim::ContactSlip slip = mht::sim::contact_slip(v, contact.normal, {R[1], R[4], R[7]});
        sample[2 * leg] = slip.long_mps;
        sample[2 * leg + 1] = slip.lat_mps;
    }
    slip_next_ = (slip_next_ + 1) % kImuWindow;
    slip_count_ = std::min(slip_count_ + 1, kImuWindow);
}

mht::sim::GroundTruth MujocoPlant::ground_truth() const {
    require_usable();
    const mjData* d = data_.get();
    const mht::sim::TerrainField terrain(terrain_);
    const mht::sim::HeightField& field = terrain.get();
    mht::sim::GroundTruth t;
    const mjtNum* c = d->xpos + 3 * chassis_body_;
    t.centre_world = {c[0], c[1], c[2]};
    const mht::sim::TerrainFoot foot = field.nearest_point(t.centre_world);
    t.foot_world = foot.point;
    t.height_m = foot.distance_m;
    t.pitch_rad = state_.attitude.pitch_rad;
    t.roll_rad = state_.attitude.roll_rad;

    for (size_t leg = 0; leg < static_cast<size_t>(kLegCount); ++leg) {
        const mjtNum* w = d->xpos + 3 * wheel_body_[leg];
        const mht::sim::TerrainFoot contact = field.nearest_point({w[0], w[1], w[2]});
        mht::sim::WheelTruth& wt = t.wheels[leg];
        wt.contact_world = contact.point;
        wt.normal = contact.normal;
        wt.in_contact = contact.distance_m <= geometry_.wheel_radius_m + mht::sim::kWheelContactToleranceM;
        double sum_long = 0.0, sum_lat = 0.0;
        int n = 0;
        for (int k = 0; k < slip_count_; ++k) {
            const auto& sample = slip_ring_[static_cast<size_t>(k)];
            if (std::isnan(sample[2 * leg])) continue;
            sum_long += sample[2 * leg];
            sum_lat += sample[2 * leg + 1];
            ++n;
        }
        if (n > 0) {
            wt.slip_long_mps = sum_long / n;
            wt.slip_lat_mps = sum_lat / n;
        }
    }
    return t;
}

}  // namespace mht::mujoco
