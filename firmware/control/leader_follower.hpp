// The paper's leader-follower law (eqs. 5-8): range and bearing of the leader -> desired
// forward speed v_xd and turn rate omega_d. Eqs. 9-10 (wheel rates) are in diff_drive.hpp.
//
//   (5) e_x = r_a cos(gamma_a) - r_d cos(gamma_d)
//   (6) e_y = r_a sin(gamma_a) - r_d sin(gamma_d)
//   (7) v_xd    = K_Px e_x + K_Ix Int(e_x dt) + K_Dx de_x/dt
//   (8) omega_d = K_Py e_y + K_Iy sign(e_y) Int(e_y sign(e_y) dt) + K_Dy de_y/dt
// In (8) the integrand e_y sign(e_y) = |e_y| is taken with the sign at each instant, so the
// integral only grows; the current sign(e_y) then points it. It is zero when e_y is zero.
//
// Signs (conventions.hpp): bearing positive = leader to the LEFT; omega positive =
// counter-clockwise. So a leader too far ahead (e_x > 0) gives v_xd > 0 and a leader too far
// to the left (e_y > 0) gives omega_d > 0, for positive gains. Gains are expected >= 0.
//
// What the paper leaves open, decided here:
// - Dead-zones (the paper's robot used them "in the positioning errors computation stage"):
//   each error goes through the continuous dead-zone dz(e) = e -+ w outside [-w, w], 0 inside,
//   and the dead-zoned error is THE error of eqs. 7-8: P, I (the integrators see the
//   dead-zoned error, so they hold still inside the dead-zone) and D. With K_I = 0 the output
//   is exactly zero inside the dead-zones. The reported e_x, e_y are before the dead-zone.
// - Derivative: of the (dead-zoned) error, as the paper writes, through the first-order
//   low-pass s / (tau s + 1) (filtered_derivative.hpp). The first tick after reset() and the first tick
//   after the formation setpoint (r_d, gamma_d) changes add no difference, so neither a reset
//   nor an operator's setpoint step kicks; a moving leader is differentiated as the paper does.
// - Saturation: |v_xd| <= max_speed, |omega_d| <= max_turn_rate. The integral terms
//   K_I Int(.) are kept in output units (K_I folded into each step) and clamped to the output
//   limit. Anti-windup by deadbeat back-calculation: when an output is clamped, its integral
//   term is moved by the excess (clamped - unclamped) the same tick, but only towards zero and
//   never past it. So the integral never holds more than the output can use, it unwinds the
//   tick the error changes sign, and a P-only law (K_I = 0) never acquires an integral.
//   Unlike conditional integration this keeps the law continuous in its inputs (no on/off
//   decision at the limit), so fixed-point rounding cannot flip it into a different state.
//   Eq. 8's integral only grows otherwise (its integrand is |e_y|): this is what bounds it.
// - Turning-rate override (the ramp manoeuvre): omega_d = 0, its integrator frozen, its
//   derivative filter still tracking e_y so releasing the override does not kick.
// - Q16 range: ranges are clamped to [0, kMaxLeaderRange] so |e| <= 2000 m; every term is
//   clamped to +-kPidTermLimit before summing, the derivative state to +-kDerivativeLimit, the
//   integrals to the output limits; nothing reaches the Q16 rails unnoticed.
// - Q16 precision: integrals and the derivative state are held in Q32.32, so neither loses
//   small steps nor accumulates rounding. What remains is e_x, e_y's rounding (sin/cos times
//   the ranges: ~4 LSB at 5 m), which K_P and, through the derivative, ~2 K_D / (tau + dt)
//   pass to the output. Measured against an exact model: tests/firmware/reference/
//   leader_follower_reference_test.cpp.
#pragma once

#include <cstdint>

#include "firmware/core/modes.hpp"
#include "firmware/control/filtered_derivative.hpp"
#include "firmware/control/pid_terms.hpp"
#include "firmware/math/q16.hpp"
#include "firmware/math/scalar.hpp"
#include "firmware/robot/robot_model.hpp"

namespace mht {

// Anything farther is a measurement glitch; the clamp keeps e_x, e_y well inside Q16.
inline constexpr double kMaxLeaderRange = 1000.0;

// a * b - c * d. The Q16 overload rounds once instead of three times (1.5 LSB -> 0.5 LSB),
// which matters because the derivative term multiplies the error's rounding by 1 / dt.
template <class T>
constexpr T products_difference(T a, T b, T c, T d) {
    return a * b - c * d;
}

constexpr Q16 products_difference(Q16 a, Q16 b, Q16 c, Q16 d) {
    // Exact in int64 while each product stays below 2^62 in magnitude, i.e. unless an operand
    // pair is at the rails; here |a|, |c| <= kMaxLeaderRange and |b|, |d| <= 1 (< 2^43).
    const int64_t wide = int64_t{a.raw()} * b.raw() - int64_t{c.raw()} * d.raw();
    return Q16::from_wide((wide + (int64_t{1} << (Q16::kFracBits - 1))) >> Q16::kFracBits);
}

// Plain aggregate, embedded in the firmware's parameter set. The four gains were fitted once,
// jointly with the hydraulic twin's plant parameters, to the paper's robot and LMS figures
// (tools/calibrate-twin; host_sim/README.md, "The hydraulic twin"), and serve both
// calibrations, as the paper's robot gains served its simulation.
template <class T>
struct LeaderFollowerParams {
    T kp_x = num<T>(0.989);     // K_Px, (m/s)/m
    T ki_x = num<T>(0.001357);  // K_Ix, (m/s)/(m s)
    T kd_x = num<T>(0.0);   // K_Dx, (m/s)/(m/s)
    T kp_y = num<T>(0.2062);    // K_Py, (rad/s)/m
    T ki_y = num<T>(0.0008623); // K_Iy, (rad/s)/(m s)
    T kd_y = num<T>(0.0);   // K_Dy, (rad/s)/(m/s)
    T dead_zone_x = num<T>(0.03075);  // m
    T dead_zone_y = num<T>(0.03233);  // m (2 deg at 1 m)
    T max_speed = num<T>(kPhysicalEnvelope.max_speed_mps);           // m/s
    T max_turn_rate = num<T>(kPhysicalEnvelope.max_turn_rate_radps);  // rad/s
    T derivative_tau = num<T>(0.05);  // s, low-pass on de/dt
    T dt = num<T>(kControlPeriodS);   // s, > 0
};

template <class T>
struct LeaderFollowerInput {
    T range{};      // r_a, m
    T bearing{};    // gamma_a, rad, positive = leader to the left
    T range_d{};    // r_d, m
    T bearing_d{};  // gamma_d, rad
    bool turn_override = false;  // hold omega_d at 0
};

template <class T>
struct LeaderFollowerOutput {
    T v_xd{};     // m/s, clamped
    T omega_d{};  // rad/s, clamped; 0 under the override
    T e_x{};      // m, eq. 5, before the dead-zone
    T e_y{};      // m, eq. 6, before the dead-zone
    uint32_t limit_flags = kLimitNone;  // kLimitSpeed, kLimitTurnRate, kLimitDeadZone,
                                        // kLimitTurnOverride
};

template <class T>
class LeaderFollowerLaw {
public:
    LeaderFollowerOutput<T> step(const LeaderFollowerParams<T>& p,
                                 const LeaderFollowerInput<T>& in);
    // Clears both integrals and both derivative filters.
    void reset();

    // The integral terms, in output units: K_Ix Int(e_x dt) and K_Iy Int(|e_y| dt) (>= 0 for
    // K_Iy >= 0; omega_d uses sign(e_y) times it).
    T speed_integral() const { return speed_integral_.value(); }
    T turn_integral() const { return turn_integral_.value(); }

private:
    Integrator<T> speed_integral_{};
    Integrator<T> turn_integral_{};
    FilteredDerivative<T> derivative_x_{};
    FilteredDerivative<T> derivative_y_{};
    bool have_setpoint_ = false;
    T last_range_d_{};
    T last_bearing_d_{};
};

template <class T>
void LeaderFollowerLaw<T>::reset() {
    *this = LeaderFollowerLaw<T>{};
}

template <class T>
LeaderFollowerOutput<T> LeaderFollowerLaw<T>::step(const LeaderFollowerParams<T>& p,
                                                   const LeaderFollowerInput<T>& in) {
    const T max_range = num<T>(kMaxLeaderRange);
    const T r_a = clamp(in.range, zero<T>(), max_range);
    const T r_d = clamp(in.range_d, zero<T>(), max_range);
    LeaderFollowerOutput<T> out{};
    out.e_x = products_difference(r_a, cos(in.bearing), r_d, cos(in.bearing_d));  // eq. 5
    out.e_y = products_difference(r_a, sin(in.bearing), r_d, sin(in.bearing_d));  // eq. 6

    const T width_x = abs_of(p.dead_zone_x);
    const T width_y = abs_of(p.dead_zone_y);
    const T e_x = dead_zone(out.e_x, width_x);
    const T e_y = dead_zone(out.e_y, width_y);
    if (abs_of(out.e_x) <= width_x && abs_of(out.e_y) <= width_y) {
        out.limit_flags |= kLimitDeadZone;
    }

    // A setpoint step is not motion: differentiate from the next tick on.
    if (have_setpoint_ && (in.range_d != last_range_d_ || in.bearing_d != last_bearing_d_)) {
        derivative_x_.reprime();
        derivative_y_.reprime();
    }
    have_setpoint_ = true;
    last_range_d_ = in.range_d;
    last_bearing_d_ = in.bearing_d;
    const DerivativeCoefficients<T> dc = derivative_coefficients(p.derivative_tau, p.dt);
    const T de_x = derivative_x_.update(e_x, dc);
    const T de_y = derivative_y_.update(e_y, dc);

    // Eq. 7.
    const T speed_limit = abs_of(p.max_speed);
    speed_integral_.add(clamp_term(p.ki_x * e_x), p.dt);
    speed_integral_.clamp_to(speed_limit);
    const T v_raw = clamp_term(p.kp_x * e_x) + speed_integral_.value() +
                    clamp_term(p.kd_x * de_x);
    const ClampedValue<T> v = clamp_with_side(v_raw, speed_limit);
    if (v.saturation != 0) {
        speed_integral_.unwind_by(v.value - v_raw);
        out.limit_flags |= kLimitSpeed;
    }
    out.v_xd = v.value;

    // Eq. 8.
    if (in.turn_override) {
        out.limit_flags |= kLimitTurnOverride;
        return out;  // omega_d = 0, turn integral untouched
    }
    const T turn_limit = abs_of(p.max_turn_rate);
    const T sign_y = sign_of(e_y);
    turn_integral_.add(clamp_term(p.ki_y * abs_of(e_y)), p.dt);
    turn_integral_.clamp_to(turn_limit);
    const T omega_raw = clamp_term(p.kp_y * e_y) + sign_y * turn_integral_.value() +
                        clamp_term(p.kd_y * de_y);
    const ClampedValue<T> omega = clamp_with_side(omega_raw, turn_limit);
    if (omega.saturation != 0) {
        // The integral enters as sign_y * Int, so the excess is mapped back through sign_y.
        turn_integral_.unwind_by(sign_y * (omega.value - omega_raw));
        out.limit_flags |= kLimitTurnRate;
    }
    out.omega_d = omega.value;
    return out;
}

extern template class LeaderFollowerLaw<Q16>;
extern template class LeaderFollowerLaw<float>;
extern template class LeaderFollowerLaw<double>;

}  // namespace mht
