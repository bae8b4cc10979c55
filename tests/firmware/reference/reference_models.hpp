// Independent double-precision models of the paper's kinematics (eqs. 1, 2, 9, 10), the
// leader-follower law (eqs. 5-8 with the firmware's documented dead-zones, saturation,
// anti-windup, filtered derivative and override) and the joint-rate PID, written with Eigen.
//
// Independent on purpose: nothing here includes firmware/control. The law is written from its
// specification (the firmware headers' comments), in vector form: the two leader-follower axes
// as Eigen 2-vectors, the 12 joints as Eigen 12-arrays, and the wheel-rate inverse (eqs. 9-10)
// obtained by inverting the 2x2 matrix of eqs. 1-2 rather than by writing eqs. 9-10 out.
#pragma once

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <optional>

namespace mht_ref {

// The documented bounds that are part of the law's definition (firmware/control headers).
inline constexpr double kTermLimit = 1024.0;
inline constexpr double kDerivativeLimit = 8192.0;
inline constexpr double kMaxLeaderRange = 1000.0;

// --- Differential drive (eqs. 1, 2 as a matrix; 9, 10 as its inverse) ----------------------

// [v; omega] = M [omega_l; omega_r]
inline Eigen::Matrix2d body_from_wheel_matrix(double r_w, double c) {
    Eigen::Matrix2d m;
    m << r_w / 2.0, r_w / 2.0, -r_w / (2.0 * c), r_w / (2.0 * c);
    return m;
}

inline Eigen::Vector2d body_from_wheels(double r_w, double c, const Eigen::Vector2d& wheels_lr) {
    return body_from_wheel_matrix(r_w, c) * wheels_lr;
}

inline Eigen::Vector2d wheels_from_body(double r_w, double c, const Eigen::Vector2d& v_omega) {
    return body_from_wheel_matrix(r_w, c).inverse() * v_omega;
}

// --- Shared pieces --------------------------------------------------------------------------

inline double dead_zone(double e, double w) {
    return std::abs(e) <= w ? 0.0 : e - std::copysign(w, e);
}

inline double sgn(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }

// Filtered derivative s / (tau s + 1), backward Euler: with the difference quotient clamped,
//   q = clamp(dx / dt),  d_k (tau + dt) = tau d_{k-1} + dt q.
inline double filtered_derivative_step(double previous, double difference, double tau,
                                       double dt) {
    if (!(dt > 0.0)) return 0.0;
    const double quotient = std::clamp(difference / dt, -kDerivativeLimit, kDerivativeLimit);
    const double t = std::max(tau, 0.0);
    return (t * previous + dt * quotient) / (t + dt);
}

// Anti-windup correction: moves an integral towards zero by the correction, never past zero.
inline double unwind(double integral, double correction) {
    if (correction < 0.0 && integral > 0.0) return std::max(integral + correction, 0.0);
    if (correction > 0.0 && integral < 0.0) return std::min(integral + correction, 0.0);
    return integral;
}

// --- Leader-follower law -------------------------------------------------------------------

struct LawParams {
    Eigen::Vector2d kp{0, 0}, ki{0, 0}, kd{0, 0};  // (x, y)
    Eigen::Vector2d dead_zone{0, 0};
    Eigen::Vector2d limit{1, 1};  // (max speed, max turn rate)
    double tau = 0.0;
    double dt = 0.01;
};

struct LawInput {
    double range = 0, bearing = 0, range_d = 0, bearing_d = 0;
    bool turn_override = false;
};

struct LawOutput {
    Eigen::Vector2d error{0, 0};       // (e_x, e_y) before the dead-zone
    Eigen::Vector2d error_used{0, 0};  // after the dead-zone
    Eigen::Vector2d command{0, 0};     // (v_xd, omega_d)
};

class LeaderFollowerRef {
public:
    void reset() { *this = LeaderFollowerRef{}; }

    // sign_y_override: when given, eq. 8 uses it as sign(e_y) instead of the sign this model
    // computes. The reference test sets it only on ticks where e_y sits within rounding of the
    // discontinuity of eq. 8 and the firmware saw the other side; everything else is computed
    // here.
    LawOutput step(const LawParams& p, const LawInput& in,
                   std::optional<double> sign_y_override = std::nullopt) {
        auto unit = [](double angle) { return Eigen::Vector2d(std::cos(angle), std::sin(angle)); };
        const double r_a = std::clamp(in.range, 0.0, kMaxLeaderRange);
        const double r_d = std::clamp(in.range_d, 0.0, kMaxLeaderRange);
        LawOutput out;
        out.error = r_a * unit(in.bearing) - r_d * unit(in.bearing_d);  // eqs. 5, 6
        const Eigen::Vector2d width = p.dead_zone.cwiseAbs();
        const Eigen::Vector2d e(dead_zone(out.error.x(), width.x()),
                                dead_zone(out.error.y(), width.y()));
        out.error_used = e;

        const bool setpoint_moved =
            started_ && (in.range_d != last_setpoint_.x() || in.bearing_d != last_setpoint_.y());
        const Eigen::Vector2d difference =
            (started_ && !setpoint_moved) ? Eigen::Vector2d(e - last_error_) : Eigen::Vector2d(0, 0);
        for (int axis = 0; axis < 2; ++axis) {
            derivative_(axis) =
                filtered_derivative_step(derivative_(axis), difference(axis), p.tau, p.dt);
        }
        started_ = true;
        last_error_ = e;
        last_setpoint_ = Eigen::Vector2d(in.range_d, in.bearing_d);

        const Eigen::Vector2d limit = p.limit.cwiseAbs();
        auto term = [](double v) { return std::clamp(v, -kTermLimit, kTermLimit); };

        // Eq. 7: ordinary integral of e_x.
        integral_(0) = std::clamp(integral_(0) + term(p.ki(0) * e(0)) * p.dt, -limit(0), limit(0));
        const double v_raw = term(p.kp(0) * e(0)) + integral_(0) + term(p.kd(0) * derivative_(0));
        out.command(0) = std::clamp(v_raw, -limit(0), limit(0));
        if (out.command(0) != v_raw) integral_(0) = unwind(integral_(0), out.command(0) - v_raw);

        // Eq. 8: K_Iy sign(e_y) Int(e_y sign(e_y) dt).
        if (in.turn_override) return out;
        const double s = sign_y_override.value_or(sgn(e(1)));
        integral_(1) = std::clamp(integral_(1) + term(p.ki(1) * e(1) * sgn(e(1))) * p.dt,
                                  -limit(1), limit(1));
        const double w_raw =
            term(p.kp(1) * e(1)) + s * integral_(1) + term(p.kd(1) * derivative_(1));
        out.command(1) = std::clamp(w_raw, -limit(1), limit(1));
        if (out.command(1) != w_raw) {
            integral_(1) = unwind(integral_(1), s * (out.command(1) - w_raw));
        }
        return out;
    }

    const Eigen::Vector2d& integrals() const { return integral_; }

private:
    Eigen::Vector2d integral_{0, 0};  // output units: (K_Ix Int e_x, K_Iy Int |e_y|)
    Eigen::Vector2d derivative_{0, 0};
    Eigen::Vector2d last_error_{0, 0};
    Eigen::Vector2d last_setpoint_{0, 0};
    bool started_ = false;
};

// --- Joint-rate PID -------------------------------------------------------------------------

using JointArray = Eigen::Array<double, 12, 1>;
using JointMask = Eigen::Array<bool, 12, 1>;

struct PidGainsByJoint {
    JointArray kp = JointArray::Zero(), ki = JointArray::Zero(), kd = JointArray::Zero();
    JointArray tau = JointArray::Zero();
    double v_max = 12.0;
    double dt = 0.01;
};

class JointPidRef {
public:
    void reset() { *this = JointPidRef{}; }

    // Returns the 12 voltages; `clamped` tells which joints hit +-V_max.
    JointArray step(const PidGainsByJoint& g, const JointArray& desired, const JointArray& measured,
                    const JointMask& valid, JointMask* clamped) {
        const double v_max = std::abs(g.v_max);
        auto term = [](const JointArray& a) { return a.max(-kTermLimit).min(kTermLimit); };
        const JointArray error = desired - measured;
        const JointArray increment = term(g.ki * error) * g.dt;
        JointArray accel = JointArray::Zero();
        for (int j = 0; j < 12; ++j) {
            const double difference = primed_(j) ? measured(j) - last_measured_(j) : 0.0;
            accel(j) = valid(j) ? filtered_derivative_step(acceleration_(j), difference,
                                                           g.tau(j), g.dt)
                                : acceleration_(j);
        }
        JointArray voltage = JointArray::Zero();
        JointMask hit = JointMask::Constant(false);
        for (int j = 0; j < 12; ++j) {
            if (!valid(j)) {
                primed_(j) = false;  // integral and filter state held, no difference next time
                continue;
            }
            acceleration_(j) = accel(j);
            last_measured_(j) = measured(j);
            primed_(j) = true;
            integral_(j) = std::clamp(integral_(j) + increment(j), -v_max, v_max);
            const double raw = std::clamp(g.kp(j) * error(j), -kTermLimit, kTermLimit) +
                               integral_(j) -
                               std::clamp(g.kd(j) * acceleration_(j), -kTermLimit, kTermLimit);
            voltage(j) = std::clamp(raw, -v_max, v_max);
            hit(j) = voltage(j) != raw;
            if (hit(j)) integral_(j) = unwind(integral_(j), voltage(j) - raw);
        }
        if (clamped != nullptr) *clamped = hit;
        return voltage;
    }

    const JointArray& integrals() const { return integral_; }

private:
    JointArray integral_ = JointArray::Zero();  // volts
    JointArray acceleration_ = JointArray::Zero();
    JointArray last_measured_ = JointArray::Zero();
    JointMask primed_ = JointMask::Constant(false);
};

}  // namespace mht_ref
