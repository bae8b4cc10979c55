// Independent double/Eigen model of the MHT's legs and chassis, for the reference tests.
//
// Written from the joint conventions as 3D rigid-body transforms (conventions.hpp): hip and
// knee rotate about the chassis -y axis (a positive angle swings the wheel forward, +x), the
// wheel rotates about +y relative to the shank (positive rolls the robot forward). Nothing here
// uses the firmware's closed-form expressions; the Jacobian is obtained by finite differences,
// the damped inverse by an Eigen linear solve, the attitude as a rotation matrix.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>

namespace mht::ref {

struct Geometry {
    double wheel_radius = 0.10;
    double half_track = 0.28;
    double hip_x = 0.30;
    double hip_y = 0.28;
    double thigh = 0.28;
    double shank = 0.28;
};

inline Eigen::Matrix3d rotation_about(const Eigen::Vector3d& axis, double angle) {
    return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

// Joint rotations are about -y (hip, knee) and +y (wheel), in the chassis frame.
inline Eigen::Matrix3d joint_rotation(double q) { return rotation_about(-Eigen::Vector3d::UnitY(), q); }

// Wheel centre relative to the hip, chassis frame.
inline Eigen::Vector3d wheel_centre(const Geometry& g, double hip, double knee) {
    const Eigen::Matrix3d thigh_r = joint_rotation(hip);
    const Eigen::Matrix3d shank_r = thigh_r * joint_rotation(knee);
    return thigh_r * Eigen::Vector3d(0, 0, -g.thigh) + shank_r * Eigen::Vector3d(0, 0, -g.shank);
}

inline Eigen::Vector2d wheel_xz(const Geometry& g, double hip, double knee) {
    const Eigen::Vector3d p = wheel_centre(g, hip, knee);
    return Eigen::Vector2d(p.x(), p.z());
}

// d(x, z) / d(hip, knee) by central differences.
inline Eigen::Matrix2d jacobian_fd(const Geometry& g, double hip, double knee, double h = 1e-6) {
    Eigen::Matrix2d j;
    j.col(0) = (wheel_xz(g, hip + h, knee) - wheel_xz(g, hip - h, knee)) / (2 * h);
    j.col(1) = (wheel_xz(g, hip, knee + h) - wheel_xz(g, hip, knee - h)) / (2 * h);
    return j;
}

inline bool is_front(int leg) { return leg == 0 || leg == 1; }
inline bool is_left(int leg) { return leg == 0 || leg == 2; }
inline Eigen::Vector3d hip_position(const Geometry& g, int leg) {
    return Eigen::Vector3d(is_front(leg) ? g.hip_x : -g.hip_x, is_left(leg) ? g.hip_y : -g.hip_y, 0);
}

// Chassis attitude without yaw: R = Ry(pitch) Rx(roll) (pitch about +y, roll about +x).
inline Eigen::Matrix3d attitude(double pitch, double roll) {
    return rotation_about(Eigen::Vector3d::UnitY(), pitch) *
           rotation_about(Eigen::Vector3d::UnitX(), roll);
}

struct LegQ {
    double hip = 0;
    double knee = 0;
};

struct Posture {
    double pitch = 0, roll = 0, height = 0;
    std::array<double, 4> wheel_x{};
};

// Height: mean depth of the four contacts (r_w straight below each wheel centre in the world)
// under the chassis origin; wheel x: chassis-frame x of each wheel centre.
inline Posture estimate(const Geometry& g, double pitch, double roll, const std::array<LegQ, 4>& q) {
    Posture p;
    p.pitch = pitch;
    p.roll = roll;
    const Eigen::Matrix3d r = attitude(pitch, roll);
    double depth = 0;
    for (int i = 0; i < 4; ++i) {
        const Eigen::Vector3d centre = hip_position(g, i) + wheel_centre(g, q[i].hip, q[i].knee);
        p.wheel_x[i] = centre.x();
        const Eigen::Vector3d contact = r * centre - Eigen::Vector3d(0, 0, g.wheel_radius);
        depth += -contact.z();
    }
    p.height = depth / 4;
    return p;
}

struct LawParams {
    double k_pitch = 2, k_roll = 2, k_height = 2, k_wheel_x = 1;
    double hip_rate_max = 0.6, knee_rate_max = 0.6;
    double singular_threshold = 0.2, damping_max = 0.1;  // damping in units of the thigh
    double hip_min = -100 * M_PI / 180, hip_max = 100 * M_PI / 180;
    double knee_min = -170 * M_PI / 180, knee_max = 0;
};

struct Setpoint {
    double pitch = 0, roll = 0, height = 0.409, separation = 0.45;
};

struct LawResult {
    std::array<Eigen::Vector2d, 4> rates;  // (hip, knee) per leg
    std::array<double, 4> wheel_xdot{};
    bool rate_limited = false, range_limited = false, damped = false;
};

// Hylos-style velocity IK: the chassis twist the errors ask for, the velocity each wheel centre
// must have relative to its hip so the contacts stay put, a damped least-squares solve per leg,
// one common scale for the rate limits, then the joint ranges.
inline LawResult posture_law(const Geometry& g, const LawParams& p, const Setpoint& s,
                             const Posture& e, const std::array<LegQ, 4>& q, double dt) {
    LawResult out;
    // Chassis velocity (up) and angular velocity (about +x roll, +y pitch).
    const Eigen::Vector3d chassis_v(0, 0, p.k_height * (s.height - e.height));
    const Eigen::Vector3d chassis_w(p.k_roll * (s.roll - e.roll), p.k_pitch * (s.pitch - e.pitch), 0);
    double worst = 0;
    for (int i = 0; i < 4; ++i) {
        const Eigen::Vector3d hip_v = chassis_v + chassis_w.cross(hip_position(g, i));
        const double desired_x = (is_front(i) ? 0.5 : -0.5) * s.separation;
        const Eigen::Vector2d v(p.k_wheel_x * (desired_x - e.wheel_x[i]), -hip_v.z());
        const Eigen::Matrix2d j = jacobian_fd(g, q[i].hip, q[i].knee);
        const double sk = std::abs(std::sin(q[i].knee));
        double lambda = 0;
        if (sk < p.singular_threshold) {
            lambda = p.damping_max * g.thigh * std::sqrt(1 - (sk / p.singular_threshold) * (sk / p.singular_threshold));
            out.damped = true;
        }
        const Eigen::Matrix2d m = j * j.transpose() + lambda * lambda * Eigen::Matrix2d::Identity();
        out.rates[i] = j.transpose() * m.fullPivLu().solve(v);
        worst = std::max({worst, std::abs(out.rates[i](0)) / p.hip_rate_max,
                          std::abs(out.rates[i](1)) / p.knee_rate_max});
    }
    if (worst > 1) {
        for (auto& r : out.rates) r /= worst;
        out.rate_limited = true;
    }
    for (int i = 0; i < 4; ++i) {
        const double next_hip = q[i].hip + out.rates[i](0) * dt;
        const double next_knee = q[i].knee + out.rates[i](1) * dt;
        auto limit = [&](double angle, double next, double lo, double hi, double& rate) {
            if (next > hi && rate > 0) { rate = std::max(0.0, (hi - angle) / dt); out.range_limited = true; }
            if (next < lo && rate < 0) { rate = std::min(0.0, (lo - angle) / dt); out.range_limited = true; }
        };
        limit(q[i].hip, next_hip, p.hip_min, p.hip_max, out.rates[i](0));
        limit(q[i].knee, next_knee, p.knee_min, p.knee_max, out.rates[i](1));
        out.wheel_xdot[i] = (jacobian_fd(g, q[i].hip, q[i].knee) * out.rates[i])(0);
    }
    return out;
}

// The horizontal velocity of the wheel's material point at the ground contact (the point r_w
// straight below the centre), chassis still and level, by finite differences of the rigid-body
// pose over dt: positive = the contact slides forward. Rolling without sliding gives 0.
inline double contact_slip_speed(const Geometry& g, const LegQ& q0, double wheel0, const LegQ& q1,
                                 double wheel1, double dt) {
    auto wheel_pose = [&](const LegQ& q, double wheel) {
        const Eigen::Matrix3d shank_r = joint_rotation(q.hip) * joint_rotation(q.knee);
        const Eigen::Matrix3d wheel_r = shank_r * rotation_about(Eigen::Vector3d::UnitY(), wheel);
        return std::make_pair(wheel_centre(g, q.hip, q.knee), wheel_r);
    };
    const auto [c0, r0] = wheel_pose(q0, wheel0);
    const auto [c1, r1] = wheel_pose(q1, wheel1);
    // The material point at the contact at time 0, in wheel coordinates.
    const Eigen::Vector3d material = r0.transpose() * Eigen::Vector3d(0, 0, -g.wheel_radius);
    const Eigen::Vector3d p0 = c0 + r0 * material;
    const Eigen::Vector3d p1 = c1 + r1 * material;
    return (p1 - p0).x() / dt;
}

}  // namespace mht::ref
