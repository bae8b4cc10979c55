// Joint-rate PID for the 12 joints (paper Fig. 4, last block): desired joint rate -> voltage.
//
// Per joint j (conventions.hpp numbering; gains per kind: hip, knee, wheel):
//   e_j = rate_desired_j - rate_measured_j
//   V_j = clamp(K_P e_j + K_I Int(e_j dt) - K_D d/dt(rate_measured_j), -V_max, V_max)
// After PX4's src/lib/pid:
// - Derivative on the measurement, not the error: a step of the desired rate (the posture
//   controller and the leader-follower law both step it) gives no derivative kick. It is
//   low-passed, s / (tau s + 1), and the first sample after reset or after a dropout adds no
//   difference.
// - The integral is kept in volts (K_I folded in per step, so retuning K_I does not bump the
//   output), clamped to +-V_max, and updated only while the joint's feedback is valid.
// - The clamped output is stored, and anti-windup is deadbeat back-calculation on it: when the
//   voltage is clamped, the integral is moved by the excess (clamped - unclamped) in the same
//   tick, only towards zero and never past it. The integral never holds more than the clamp
//   lets through, it unwinds the tick the error changes sign, and the law stays continuous in
//   its inputs (no on/off decision at the limit for rounding to flip).
// A joint whose feedback is not valid outputs 0 V; its integral holds its value, and its
// derivative restarts from the next valid sample.
// Voltages: positive drives the joint's angle positive (conventions.hpp).
#pragma once

#include <cstdint>

#include "firmware/core/modes.hpp"
#include "firmware/control/filtered_derivative.hpp"
#include "firmware/control/pid_terms.hpp"
#include "firmware/math/q16.hpp"
#include "firmware/math/scalar.hpp"
#include "firmware/robot/conventions.hpp"
#include "firmware/robot/robot_model.hpp"

namespace mht {

template <class T>
struct JointPidGains {
    T kp{};              // V / (rad/s)
    T ki{};              // V / rad
    T kd{};              // V / (rad/s^2)
    T derivative_tau{};  // s, low-pass on the measured acceleration
};

// Plain aggregate, embedded in the firmware's parameter set. Placeholder gains, to be tuned on
// the plant.
template <class T>
struct JointPidParams {
    JointPidGains<T> hip{num<T>(4.0), num<T>(10.0), num<T>(0.02), num<T>(0.02)};
    JointPidGains<T> knee{num<T>(4.0), num<T>(10.0), num<T>(0.02), num<T>(0.02)};
    JointPidGains<T> wheel{num<T>(2.0), num<T>(5.0), num<T>(0.0), num<T>(0.02)};
    T max_voltage = num<T>(12.0);    // V_max, V
    T dt = num<T>(kControlPeriodS);  // s, > 0

    constexpr const JointPidGains<T>& gains(int joint) const {
        switch (joint % kJointsPerLeg) {
            case static_cast<int>(JointKind::Hip): return hip;
            case static_cast<int>(JointKind::Knee): return knee;
            default: return wheel;
        }
    }
};

template <class T>
struct JointPidOutput {
    T voltage[kJointCount]{};     // V, within +-V_max; 0 for a joint with invalid feedback
    uint16_t clamped_mask = 0;    // bit j: joint j's voltage was clamped this tick
    uint32_t limit_flags = kLimitNone;  // kLimitVoltage if any joint was clamped
};

template <class T>
class JointRatePid {
public:
    JointPidOutput<T> step(const JointPidParams<T>& p, const T (&rate_desired)[kJointCount],
                           const T (&rate_measured)[kJointCount],
                           const bool (&valid)[kJointCount]);
    void reset();

    // Integral term of joint j, V.
    T integral(int joint) const { return joint_[joint].integral.value(); }
    // The voltage commanded to joint j last tick (after the clamp).
    T clamped_output(int joint) const { return joint_[joint].clamped_output; }

private:
    // The derivative coefficients (a division and a 33-step ratio per joint kind) depend only
    // on tau and dt: recomputed when those change, not every tick.
    class CoefficientCache {
    public:
        const DerivativeCoefficients<T> (&of(const JointPidParams<T>& p))[kJointsPerLeg] {
            const T taus[kJointsPerLeg] = {p.hip.derivative_tau, p.knee.derivative_tau,
                                           p.wheel.derivative_tau};
            bool same = valid_ && p.dt == dt_;
            for (int k = 0; k < kJointsPerLeg; ++k) same = same && taus[k] == tau_[k];
            if (!same) {
                for (int k = 0; k < kJointsPerLeg; ++k) {
                    tau_[k] = taus[k];
                    value_[k] = derivative_coefficients(taus[k], p.dt);
                }
                dt_ = p.dt;
                valid_ = true;
            }
            return value_;
        }

    private:
        bool valid_ = false;
        T dt_{};
        T tau_[kJointsPerLeg]{};
        DerivativeCoefficients<T> value_[kJointsPerLeg]{};
    };

    struct JointState {
        Integrator<T> integral{};
        FilteredDerivative<T> acceleration{};
        T clamped_output{};  // the voltage actually commanded last tick
    };
    JointState joint_[kJointCount]{};
    CoefficientCache coefficients_{};
};

template <class T>
void JointRatePid<T>::reset() {
    const CoefficientCache keep = coefficients_;  // still valid: it is keyed on its inputs
    *this = JointRatePid<T>{};
    coefficients_ = keep;
}

template <class T>
JointPidOutput<T> JointRatePid<T>::step(const JointPidParams<T>& p,
                                        const T (&rate_desired)[kJointCount],
                                        const T (&rate_measured)[kJointCount],
                                        const bool (&valid)[kJointCount]) {
    JointPidOutput<T> out{};
    const T v_max = abs_of(p.max_voltage);
    const DerivativeCoefficients<T>(&coefficients)[kJointsPerLeg] = coefficients_.of(p);
    const JointPidGains<T>* const gains[kJointsPerLeg] = {&p.hip, &p.knee, &p.wheel};
    // kind = j % kJointsPerLeg (conventions.hpp numbering), stepped rather than divided.
    for (int j = 0, kind = 0; j < kJointCount; ++j, kind = kind + 1 == kJointsPerLeg ? 0 : kind + 1) {
        JointState& s = joint_[j];
        if (!valid[j]) {
            s.acceleration.reprime();
            s.clamped_output = zero<T>();
            out.voltage[j] = zero<T>();
            continue;
        }
        const JointPidGains<T>& g = *gains[kind];
        const T error = rate_desired[j] - rate_measured[j];
        s.integral.add(clamp_term(g.ki * error), p.dt);
        s.integral.clamp_to(v_max);
        const T acceleration =
            s.acceleration.update(rate_measured[j], coefficients[kind]);
        const T raw = clamp_term(g.kp * error) + s.integral.value() -
                      clamp_term(g.kd * acceleration);
        const ClampedValue<T> v = clamp_with_side(raw, v_max);
        s.clamped_output = v.value;
        out.voltage[j] = v.value;
        if (v.saturation != 0) {
            s.integral.unwind_by(v.value - raw);
            out.clamped_mask = static_cast<uint16_t>(out.clamped_mask | (1u << j));
            out.limit_flags |= kLimitVoltage;
        }
    }
    return out;
}

extern template class JointRatePid<Q16>;
extern template class JointRatePid<float>;
extern template class JointRatePid<double>;

}  // namespace mht
