#include "host_sim/plant/skid_steer_plant.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "host_sim/plant/leg_kinematics.hpp"
#include "host_sim/plant/tyre_traction.hpp"
#include "host_sim/plant/wheel_drive_step.hpp"

namespace mht::sim {

namespace {

constexpr double kGravity = 9.81;

double lateral_offset(int leg) { return is_left(static_cast<Leg>(leg)) ? 1.0 : -1.0; }

}  // namespace

SkidSteerPlant::SkidSteerPlant(const PlantCalibration& calibration, const RobotGeometry& geometry,
                               TerrainProfile terrain, const PostureSpec& initial_posture,
                               double substep_s)
    : calibration_(calibration),
      geometry_(geometry),
      terrain_(std::move(terrain)),
      substep_s_(substep_s) {
    for (int leg = 0; leg < kLegCount; ++leg) {
        const bool front = is_front(static_cast<Leg>(leg));
        const LegAngles a = leg_inverse(geometry_, posture_wheel_point(geometry_, initial_posture, front));
        state_.q[static_cast<size_t>(3 * leg)] = a.hip_rad;
        state_.q[static_cast<size_t>(3 * leg + 1)] = a.knee_rad;
    }
    state_.attitude = {initial_posture.height_m, 0.0, 0.0};
    refit(0.0);
}

std::array<Vec3, kLegCount> SkidSteerPlant::wheel_centres_chassis() const {
    std::array<Vec3, kLegCount> out{};
    for (int leg = 0; leg < kLegCount; ++leg) {
        const Leg l = static_cast<Leg>(leg);
        const LegPoint p = leg_forward(geometry_, state_.q[static_cast<size_t>(3 * leg)],
                                       state_.q[static_cast<size_t>(3 * leg + 1)]);
        const double hip_x = is_front(l) ? geometry_.hip_x_m : -geometry_.hip_x_m;
        out[static_cast<size_t>(leg)] = {hip_x + p.x_m, lateral_offset(leg) * geometry_.hip_y_m, p.z_m};
    }
    return out;
}

double SkidSteerPlant::posture_height_m() const {
    // World z of a chassis vector: -sin(p) x + cos(p) (sin(r) y + cos(r) z); the hip-to-wheel
    // vector of each leg is (x, 0, z) in the chassis frame.
    const auto wheels = wheel_centres_chassis();
    const double sp = std::sin(state_.attitude.pitch_rad), cp = std::cos(state_.attitude.pitch_rad);
    const double cr = std::cos(state_.attitude.roll_rad);
    double sum = 0.0;
    for (int leg = 0; leg < kLegCount; ++leg) {
        const Leg l = static_cast<Leg>(leg);
        const Vec3& w = wheels[static_cast<size_t>(leg)];
        const double dx = w.x - (is_front(l) ? geometry_.hip_x_m : -geometry_.hip_x_m);
        sum -= -sp * dx + cp * cr * w.z;
    }
    return sum / kLegCount + geometry_.wheel_radius_m;
}

double SkidSteerPlant::wheel_separation_m() const {
    const auto w = wheel_centres_chassis();
    return 0.5 * (w[0].x + w[1].x) - 0.5 * (w[2].x + w[3].x);
}

ImuTruth SkidSteerPlant::imu_truth() const {
    const PlantState& s = state_;
    const double cr = std::cos(s.attitude.roll_rad), sr = std::sin(s.attitude.roll_rad);
    const double cp = std::cos(s.attitude.pitch_rad), sp = std::sin(s.attitude.pitch_rad);
    const double yaw_rate = s.omega_radps + yaw_drift_radps_;
    ImuTruth t{};
    // ZYX Euler rates -> body rates.
    t.gyro_radps = {s.roll_rate_radps - yaw_rate * sp,
                    s.pitch_rate_radps * cr + yaw_rate * cp * sr,
                    -s.pitch_rate_radps * sr + yaw_rate * cp * cr};
    // Specific force in the heading frame (forward, left, up), then R^T = Rx^T Ry^T.
    const double fx = s.accel_mps2;
    const double fy = s.v_mps * s.omega_radps;  // centripetal
    const double fz = kGravity;
    const double x1 = cp * fx - sp * fz;  // Ry(pitch)^T
    const double z1 = sp * fx + cp * fz;
    t.specific_force_mps2 = {x1, cr * fy + sr * z1, -sr * fy + cr * z1};  // Rx(roll)^T
    return t;
}

void SkidSteerPlant::advance(double dt_s) {
    // A sliver of time (a camera capture landing on a tick) only refits: a rate differenced
    // over it would be noise.
    if (!(dt_s > 1e-6)) return;
    const int steps = std::max(1, static_cast<int>(std::ceil(dt_s / substep_s_ - 1e-9)));
    const double h = dt_s / steps;
    for (size_t leg = 0; leg < static_cast<size_t>(kLegCount); ++leg) {
        const double hip = state_.q[3 * leg], knee = state_.q[3 * leg + 1];
        leg_trig_[leg] = {std::sin(hip), std::cos(hip), std::sin(hip + knee), std::cos(hip + knee)};
    }
    for (int i = 0; i < steps; ++i) substep(h);
    refit(dt_s);
}

void SkidSteerPlant::substep(double dt) {
    PlantState& s = state_;
    const PlantCalibration& cal = calibration_;
    const GroundParams& gp = cal.ground;
    const RobotGeometry& g = geometry_;
    const double r = g.wheel_radius_m;
    for (size_t j = 0; j < static_cast<size_t>(kJointCount); ++j) {
        const bool wheel = j % 3 == 2;
        s.valve[j] = spools_[j].advance(volts_[j], wheel ? cal.wheel.hydraulic.valve : cal.leg.hydraulic.valve, dt);
    }

    double force_x = 0.0, moment_z = 0.0;
    for (int leg = 0; leg < kLegCount; ++leg) {
        const size_t hip = static_cast<size_t>(3 * leg), knee = hip + 1, wj = hip + 2;
        const size_t li = static_cast<size_t>(leg);
        // The leg's sines and cosines are taken once per advance(): legs turn < 0.01 rad in a
        // control period.
        const double s1 = leg_trig_[li][0], c1 = leg_trig_[li][1];
        const double s12 = leg_trig_[li][2], c12 = leg_trig_[li][3];
        const double cos_a = slope_cos_[li], sin_a = slope_sin_[li];
        const double normal = cal.mass_kg * kGravity * 0.25 * cos_a;

        // Hip and knee: the contact force of the last substep loads them. Its torque about
        // each joint is f . d(rim point)/d(q) (the wheel turns with the shank while its motor
        // holds it); the cylinder must deliver the opposite.
        const double f_x = s.traction_n[li] * cos_a - normal * sin_a;
        const double f_z = s.traction_n[li] * sin_a + normal * cos_a;
        const double load[2] = {f_x * (g.thigh_m * c1 + g.shank_m * c12 + r) + f_z * (g.thigh_m * s1 + g.shank_m * s12),
                                f_x * (g.shank_m * c12 + r) + f_z * g.shank_m * s12};
        const double lo[2] = {cal.leg.hip_min_rad, cal.leg.knee_min_rad};
        const double hi[2] = {cal.leg.hip_max_rad, cal.leg.knee_max_rad};
        for (size_t k = 0; k < 2; ++k) {
            const size_t j = hip + k;
            s.pressure[j] = std::clamp(-load[k] / cal.leg.hydraulic.stall_torque_nm, -1.0, 1.0);
            const double rate = jammed_[j] ? 0.0 : hydraulic_rate(cal.leg.hydraulic, s.valve[j], s.pressure[j]);
            const double next = std::clamp(s.q[j] + rate * dt, lo[k], hi[k]);
            s.qdot[j] = (next - s.q[j]) / dt;
            s.q[j] = next;
        }
        // Wheel centre (chassis frame) and its velocity from the legs.
        const double wheel_x = (is_front(static_cast<Leg>(leg)) ? g.hip_x_m : -g.hip_x_m) + g.thigh_m * s1 + g.shank_m * s12;
        const double leg_rate_x = g.thigh_m * c1 * s.qdot[hip] + g.shank_m * c12 * (s.qdot[hip] + s.qdot[knee]);

        // Wheel on the ground: the drive and the contact solved together.
        const double y_i = lateral_offset(leg) * g.hip_y_m;
        const double carried_spin = s.pitch_rate_radps - s.qdot[hip] - s.qdot[knee];
        const double centre_speed = (s.v_mps - s.omega_radps * y_i + leg_rate_x) / cos_a;
        auto tread_at = [&](double wheel_rate) {
            return step_tread(gp, normal, s.tread_deflection_m[li], r * (carried_spin + wheel_rate) - centre_speed, dt);
        };
        auto traction_at = [&](double wheel_rate) { return tread_at(wheel_rate).force_n; };
        auto rolling_at = [&](double wheel_rate) {
            return r * gp.rolling_coeff * normal * smooth_sign(r * (carried_spin + wheel_rate) / gp.rolling_scale_mps);
        };
        if (jammed_[wj]) {
            s.qdot[wj] = 0.0;
            s.pressure[wj] = 0.0;
        } else {
            const WheelDriveStep w = step_wheel_drive(cal.wheel.hydraulic, s.valve[wj], s.qdot[wj], cal.wheel.inertia_kgm2, dt,
                                                      [&](double rate) { return r * traction_at(rate) + rolling_at(rate); });
            s.qdot[wj] = w.rate_radps;
            s.pressure[wj] = w.pressure;
        }
        const TreadStep tread = tread_at(s.qdot[wj]);
        const double traction = tread.force_n;
        s.tread_deflection_m[li] = tread.deflection_m;
        s.q[wj] += s.qdot[wj] * dt;
        s.traction_n[li] = traction;
        s.drive_torque_nm[li] = s.pressure[wj] * cal.wheel.hydraulic.stall_torque_nm;

        force_x += traction * cos_a - normal * sin_a;
        const double lever = std::abs(wheel_x);
        moment_z += -y_i * traction * cos_a -
                    gp.mu_turn * normal * lever * smooth_sign(lever * s.omega_radps / gp.turn_slide_scale_mps);
    }

    s.accel_mps2 = force_x / cal.mass_kg;
    s.v_mps += dt * s.accel_mps2;
    s.omega_radps += dt * moment_z / cal.yaw_inertia_kgm2;
    s.x_m += dt * s.v_mps * heading_cos_;
    s.y_m += dt * s.v_mps * heading_sin_;
    s.heading_rad += dt * (s.omega_radps + yaw_drift_radps_);
    if (std::abs(s.heading_rad) > M_PI) s.heading_rad = std::remainder(s.heading_rad, 2.0 * M_PI);
    heading_cos_ = std::cos(s.heading_rad);
    heading_sin_ = std::sin(s.heading_rad);
    s.time_s += dt;
}

void SkidSteerPlant::refit(double dt) {
    PlantState& s = state_;
    const ChassisAttitude before = s.attitude;
    const ContactFit fit = fit_chassis(terrain_, geometry_.wheel_radius_m, s.x_m, s.y_m,
                                       s.heading_rad, wheel_centres_chassis(), before);
    s.attitude = fit.attitude;
    // A profile slopes along world X; a wheel heading elsewhere climbs only part of it. A map's
    // contact angle is already along the heading.
    const double along = terrain_.map() ? 1.0 : std::cos(s.heading_rad);
    for (size_t i = 0; i < static_cast<size_t>(kLegCount); ++i) {
        s.wheel_slope_rad[i] = fit.support[i].slope_rad == 0.0 ? 0.0 : std::atan(std::tan(fit.support[i].slope_rad) * along);
        slope_cos_[i] = std::cos(s.wheel_slope_rad[i]);
        slope_sin_[i] = std::sin(s.wheel_slope_rad[i]);
    }
    heading_cos_ = std::cos(s.heading_rad);
    heading_sin_ = std::sin(s.heading_rad);
    if (dt > 0.0) {
        s.pitch_rate_radps = (s.attitude.pitch_rad - before.pitch_rad) / dt;
        s.roll_rate_radps = (s.attitude.roll_rad - before.roll_rad) / dt;
        s.height_rate_mps = (s.attitude.height_m - before.height_m) / dt;
    }
}

}  // namespace mht::sim
