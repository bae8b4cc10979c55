#include "host_sim/mujoco/mujoco_plant.hpp"

#include "host_sim/cli/errors.hpp"
#include "host_sim/plant/height_map.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "host_sim/mujoco/mjcf_model.hpp"
#include "host_sim/mujoco/tyre_contact.hpp"
#include "host_sim/plant/leg_kinematics.hpp"

namespace mht::mujoco {

namespace {

const char* const kThighNames[kLegCount] = {"FL_thigh", "FR_thigh", "RL_thigh", "RR_thigh"};
const char* const kWheelNames[kLegCount] = {"FL_wheel", "FR_wheel", "RL_wheel", "RR_wheel"};

}  // namespace

MujocoPlant::MujocoPlant(const MujocoCalibration& calibration, const RobotGeometry& geometry,
                         mht::sim::TerrainProfile terrain, const PostureSpec& initial_posture)
    : calibration_(calibration), geometry_(geometry), terrain_(terrain) {
    // Not yet an hfield: refused rather than run on the flat ground an empty profile would build.
    if (terrain_.map())
        throw mht::cli::BadInput("--plant mujoco: height-map terrain is not supported yet (use --plant kinematic)");
    install_mujoco_error_handlers();
    MjcfSpec spec;
    spec.geometry = geometry_;
    spec.calibration = calibration_;
    spec.terrain = std::move(terrain);
    model_ = load_model_from_string(generate_mjcf(spec), "the generated MHT model");
    data_ = make_data(model_.get());
    const mjModel* m = model_.get();

    chassis_body_ = require_id(m, mjOBJ_BODY, kChassisBody);
    leader_mocap_ = m->body_mocapid[require_id(m, mjOBJ_BODY, kLeaderBody)];
    gyro_adr_ = m->sensor_adr[require_id(m, mjOBJ_SENSOR, kGyroSensor)];
    accel_adr_ = m->sensor_adr[require_id(m, mjOBJ_SENSOR, kAccelSensor)];
    for (int j = 0; j < kJointCount; ++j) {
        const int id = require_id(m, mjOBJ_JOINT, joint_name(j));
        qpos_adr_[static_cast<size_t>(j)] = m->jnt_qposadr[id];
        dof_adr_[static_cast<size_t>(j)] = m->jnt_dofadr[id];
        if (require_id(m, mjOBJ_ACTUATOR, joint_name(j)) != j)
            throw MujocoError(std::string("actuator ") + joint_name(j) + " is not in joint order");
    }
    for (int leg = 0; leg < kLegCount; ++leg) {
        thigh_body_[static_cast<size_t>(leg)] = require_id(m, mjOBJ_BODY, kThighNames[leg]);
        wheel_body_[static_cast<size_t>(leg)] = require_id(m, mjOBJ_BODY, kWheelNames[leg]);
    }

    // Initial pose: legs in the posture (same inverse as the kinematic plant), the chassis
    // placed by the kinematic plant's four-contact fit so every wheel rests on the terrain
    // (on the ramp the chassis starts pitched); then settle with the valves closed.
    mjData* d = data_.get();
    std::array<Vec3, kLegCount> wheels{};
    for (int leg = 0; leg < kLegCount; ++leg) {
        const Leg l = static_cast<Leg>(leg);
        const mht::sim::LegAngles a =
            mht::sim::leg_inverse(geometry_, mht::sim::posture_wheel_point(geometry_, initial_posture, is_front(l)));
        d->qpos[qpos_adr_[static_cast<size_t>(3 * leg)]] = a.hip_rad;
        d->qpos[qpos_adr_[static_cast<size_t>(3 * leg + 1)]] = a.knee_rad;
        joints_[static_cast<size_t>(3 * leg)].reset(a.hip_rad);
        joints_[static_cast<size_t>(3 * leg + 1)].reset(a.knee_rad);
        const mht::sim::LegPoint p = mht::sim::leg_forward(geometry_, a.hip_rad, a.knee_rad);
        wheels[static_cast<size_t>(leg)] = {(is_front(l) ? geometry_.hip_x_m : -geometry_.hip_x_m) + p.x_m,
                                            (is_left(l) ? geometry_.hip_y_m : -geometry_.hip_y_m), p.z_m};
    }
    const mht::sim::ContactFit fit = mht::sim::fit_chassis(
        spec.terrain, geometry_.wheel_radius_m, 0.0, 0.0, 0.0, wheels, {initial_posture.height_m, 0.0, 0.0});
    const int free_adr = m->jnt_qposadr[m->body_jntadr[chassis_body_]];
    d->qpos[free_adr + 0] = 0.0;
    d->qpos[free_adr + 1] = 0.0;
    d->qpos[free_adr + 2] = fit.attitude.height_m + 0.0005;  // just clear of the ground
    // Quaternion of Rz(0) Ry(pitch) Rx(roll).
    const double hp = 0.5 * fit.attitude.pitch_rad, hr = 0.5 * fit.attitude.roll_rad;
    d->qpos[free_adr + 3] = std::cos(hp) * std::cos(hr);
    d->qpos[free_adr + 4] = std::cos(hp) * std::sin(hr);
    d->qpos[free_adr + 5] = std::sin(hp) * std::cos(hr);
    d->qpos[free_adr + 6] = -std::sin(hp) * std::sin(hr);
    const int settle_steps = static_cast<int>(std::lround(calibration_.settle_s / calibration_.timestep_s));
    for (int i = 0; i < settle_steps; ++i) step_once(calibration_.timestep_s);
    sample_slip();
    d->time = 0.0;
    refresh_state(0.0);
    state_.accel_mps2 = 0.0;
}

void MujocoPlant::require_usable() const {
    if (failed_) throw MujocoError("the plant stopped after an earlier MuJoCo error");
}

void MujocoPlant::step_once(double h) {
    mjModel* m = model_.get();
    mjData* d = data_.get();
    const auto& base = calibration_.base;
    m->opt.timestep = h;
    for (size_t j = 0; j < static_cast<size_t>(kJointCount); ++j) {
        const double q = d->qpos[qpos_adr_[j]];
        const double qdot = d->qvel[dof_adr_[j]];
        const JointKind kind = static_cast<JointKind>(j % kJointsPerLeg);
        if (kind == JointKind::Wheel) {
            d->ctrl[j] = joints_[j].step(volts_[j], calibration_.wheel_drive, calibration_.columns.wheel, q, qdot, h);
            continue;
        }
        const bool hip = kind == JointKind::Hip;
        d->ctrl[j] = joints_[j].step(volts_[j], base.leg.hydraulic, calibration_.columns.leg, q, qdot, h,
                                     hip ? base.leg.hip_min_rad : base.leg.knee_min_rad,
                                     hip ? base.leg.hip_max_rad : base.leg.knee_max_rad);
    }
    try {
        if (calibration_.contact.slip_dependent_lateral) {
            // Collision, then the wheels' contacts rewritten to the tyre law (tyre_contact.hpp),
            // then the constraint rows rebuilt from them, as mj_fwdPosition/mj_fwdVelocity would.
            mj_step1(m, d);
            const auto& g = base.ground;
            if (apply_tyre_law(m, d, wheel_body_, {g.mu_long, g.mu_turn, g.turn_slide_scale_mps}) > 0) {
                mj_makeConstraint(m, d);
                mj_projectConstraint(m, d);
                mj_referenceConstraint(m, d);
            }
            mj_step2(m, d);
        } else {
            mj_step(m, d);
        }
        check_step_warnings(d, warnings_, d->time);
    } catch (...) {
        failed_ = true;
        throw;
    }
    std::array<double, 6>& sample = imu_ring_[static_cast<size_t>(imu_next_)];
    for (size_t i = 0; i < 3; ++i) {
        sample[i] = d->sensordata[gyro_adr_ + static_cast<int>(i)];
        sample[3 + i] = d->sensordata[accel_adr_ + static_cast<int>(i)];
    }
    imu_next_ = (imu_next_ + 1) % kImuWindow;
    imu_count_ = std::min(imu_count_ + 1, kImuWindow);
}

void MujocoPlant::advance(double dt_s) {
    require_usable();
    // As the kinematic plant: a sliver of time (a camera capture on a tick) does nothing.
    if (!(dt_s > 1e-6)) return;
    const double nominal = calibration_.timestep_s;
    const int steps = std::max(1, static_cast<int>(std::ceil(dt_s / nominal - 1e-9)));
    const double h = dt_s / steps;
    for (int i = 0; i < steps; ++i) {
        step_once(h);
        sample_slip();
    }
    refresh_state(dt_s);
}

void MujocoPlant::refresh_state(double dt_s) {
    const mjModel* m = model_.get();
    mjData* d = data_.get();
    // mj_step leaves positions integrated but xpos/xmat from before the integration.
    mj_kinematics(m, d);
    const mjtNum* R = d->xmat + 9 * chassis_body_;  // row-major, columns = chassis axes in world
    const mjtNum* p = d->xpos + 3 * chassis_body_;
    PlantState& s = state_;
    const double v_before = s.v_mps;
    s.time_s = d->time;
    s.x_m = p[0];
    s.y_m = p[1];
    // R = Rz(heading) Ry(pitch) Rx(roll) (conventions.hpp).
    s.heading_rad = std::atan2(R[3], R[0]);
    const double pitch = std::asin(std::clamp(-R[6], -1.0, 1.0));
    const double roll = std::atan2(R[7], R[8]);
    s.attitude = {p[2], pitch, roll};

    const int dof = m->jnt_dofadr[m->body_jntadr[chassis_body_]];
    const double vx = d->qvel[dof + 0], vy = d->qvel[dof + 1], vz = d->qvel[dof + 2];
    const double wx = d->qvel[dof + 3], wy = d->qvel[dof + 4], wz = d->qvel[dof + 5];  // body frame
    const double ch = std::cos(s.heading_rad), sh = std::sin(s.heading_rad);
    s.v_mps = vx * ch + vy * sh;
    const double cr = std::cos(roll), sr = std::sin(roll), cp = std::cos(pitch);
    s.omega_radps = (wy * sr + wz * cr) / cp;
    s.pitch_rate_radps = wy * cr - wz * sr;
    s.roll_rate_radps = wx + (wy * sr + wz * cr) * std::tan(pitch);
    s.height_rate_mps = vz;
    s.accel_mps2 = dt_s > 0.0 ? (s.v_mps - v_before) / dt_s : 0.0;
    for (size_t j = 0; j < static_cast<size_t>(kJointCount); ++j) {
        s.q[j] = d->qpos[qpos_adr_[j]];
        s.qdot[j] = d->qvel[dof_adr_[j]];
        s.valve[j] = joints_[j].opening();
        s.pressure[j] = joints_[j].pressure();
    }
    for (size_t leg = 0; leg < static_cast<size_t>(kLegCount); ++leg)
        s.drive_torque_nm[leg] = d->actuator_force[3 * leg + 2];
}

std::array<Vec3, kLegCount> MujocoPlant::wheel_centres_chassis() const {
    const mjData* d = data_.get();
    const mjtNum* R = d->xmat + 9 * chassis_body_;
    const mjtNum* p = d->xpos + 3 * chassis_body_;
    std::array<Vec3, kLegCount> out{};
    for (size_t leg = 0; leg < out.size(); ++leg) {
        const mjtNum* w = d->xpos + 3 * wheel_body_[leg];
        const double dx = w[0] - p[0], dy = w[1] - p[1], dz = w[2] - p[2];
        // R^T (w - p): the world offset in chassis axes.
        out[leg] = {R[0] * dx + R[3] * dy + R[6] * dz, R[1] * dx + R[4] * dy + R[7] * dz,
                    R[2] * dx + R[5] * dy + R[8] * dz};
    }
    return out;
}

double MujocoPlant::posture_height_m() const {
    const mjData* d = data_.get();
    double sum = 0.0;
    for (size_t leg = 0; leg < static_cast<size_t>(kLegCount); ++leg)
        sum += d->xpos[3 * thigh_body_[leg] + 2] - d->xpos[3 * wheel_body_[leg] + 2];
    return sum / kLegCount + geometry_.wheel_radius_m;
}

double MujocoPlant::wheel_separation_m() const {
    const auto w = wheel_centres_chassis();
    return 0.5 * (w[0].x + w[1].x) - 0.5 * (w[2].x + w[3].x);
}

ImuTruth MujocoPlant::imu_truth() const {
    std::array<double, 6> mean{};
    for (int k = 0; k < imu_count_; ++k)
        for (size_t i = 0; i < 6; ++i) mean[i] += imu_ring_[static_cast<size_t>(k)][i];
    for (double& v : mean) v /= std::max(1, imu_count_);
    ImuTruth t{};
    t.gyro_radps = {mean[0], mean[1], mean[2]};
    t.specific_force_mps2 = {mean[3], mean[4], mean[5]};
    return t;
}

void MujocoPlant::set_leader_position(double x_m, double y_m) {
    mjData* d = data_.get();
    d->mocap_pos[3 * leader_mocap_ + 0] = x_m;
    d->mocap_pos[3 * leader_mocap_ + 1] = y_m;
}

std::vector<double> MujocoPlant::snapshot() const {
    const mjModel* m = model_.get();
    const mjData* d = data_.get();
    std::vector<double> out(d->qpos, d->qpos + m->nq);
    out.insert(out.end(), d->qvel, d->qvel + m->nv);
    out.insert(out.end(), d->qacc_warmstart, d->qacc_warmstart + m->nv);
    for (const HydraulicJoint& j : joints_) {
        out.push_back(j.opening());
        out.push_back(j.oil_position());
        out.push_back(j.pressure());
    }
    out.push_back(d->time);
    return out;
}

}  // namespace mht::mujoco
