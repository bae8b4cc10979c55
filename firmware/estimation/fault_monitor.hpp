// Input faults the control step watches while it drives the joints: stale or invalid sensor
// groups (decided by age, never by "no news"), implausible IMU samples, the command watchdog,
// and stuck joints.
//
// Priority when several hold in one tick (the first is latched):
//   JointFeedbackStale, EncoderDropout + j (lowest j), ImuDropout, CommandWatchdog,
//   JointStuck + j (lowest j; the stuck check, then the following error of following_error.hpp),
//   InvalidInput (IMU implausible too long).
//
// Stuck: in the previous tick joint j was commanded to move at |rate| >= stuck.command_rate
// and driven towards it with at least stuck.voltage, and its measured |rate| is below
// stuck.rate now, in consecutive ticks for stuck.time (0.1 s). Not "saturated at V_max": the
// rate PID is integral-dominant, so a jammed joint reaches +-V_max only after ~1 s. A healthy
// hydraulic joint driven with 2 V moves: 2 V is 7x the plant's valve dead-band (0.3 V),
// worth >= 0.14 rad/s for a hip or knee and ~0.6 rad/s for a wheel, reached through the valve's
// 0.03-0.04 s lag, so its rate passes 0.05 rad/s within about two ticks. The voltage condition
// is what keeps a reversal from looking stuck: when the command changes sign the integral
// unwinds slowly and the joint crawls through rate 0 for ~0.15 s, but with the voltage still
// on the old side, not pushing towards the new command. A joint asked to stay put is never
// judged: a jam is only visible when the joint is asked to move. A wheel is judged against
// its same-side partner (partner_moves below).
#pragma once

#include <cstdint>

#include "firmware/core/modes.hpp"
#include "firmware/core/step_io.hpp"
#include "firmware/math/scalar.hpp"
#include "firmware/robot/conventions.hpp"

namespace mht {

struct InputTimeoutsUs {
    uint32_t joints = 0;
    uint32_t imu = 0;
    uint32_t leader = 0;
    uint32_t command = 0;
    uint32_t stuck = 0;
    uint32_t following = 0;  // following_error.hpp: driven this long before it is judged
};

template <class V>
constexpr bool is_fresh(const Input<V>& in, uint32_t timeout_us) {
    return in.present && in.age_us <= timeout_us;
}

template <class T>
struct StuckLimits {
    T command_rate{};    // rad/s: |desired rate| at least this
    T voltage{};         // V: drive towards the desired rate at least this
    T rate_threshold{};  // rad/s: |measured rate| below this
};

template <class T>
class StuckJointDetector {
public:
    void reset() { *this = StuckJointDetector{}; }

    // command, voltage: last tick's desired joint rates and the voltages that drove them;
    // rate: the rates measured now. Returns the lowest stuck joint index, or -1.
    int update(const T (&command)[kJointCount], const T (&voltage)[kJointCount],
               const T (&rate)[kJointCount], const StuckLimits<T>& limits, uint32_t period_us,
               uint32_t stuck_us) {
        int stuck = -1;
        for (int j = 0; j < kJointCount; ++j) {
            const bool commanded = !(abs_of(command[j]) < limits.command_rate);
            const T push = command[j] < zero<T>() ? -voltage[j] : voltage[j];
            const bool pushed = !(push < limits.voltage);
            if (commanded && pushed && abs_of(rate[j]) < limits.rate_threshold &&
                partner_moves(j, rate, limits)) {
                const uint32_t t = time_us_[j] + period_us;
                time_us_[j] = t < time_us_[j] ? UINT32_MAX : t;
            } else {
                time_us_[j] = 0;
            }
            if (stuck < 0 && time_us_[j] >= stuck_us) stuck = j;
        }
        return stuck;
    }

private:
    // A wheel is judged only while the other wheel on its side turns: the two share one track
    // of ground, so a jammed wheel stands still beside a turning partner; both still is a
    // stalled side (reversing in a skid turn, firmware/TUNING.md), not a jam. Legs: FL=0,
    // FR=1, RL=2, RR=3, so the same-side partner of leg l is l ^ 2. Hips and knees have no
    // partner and are judged alone.
    static bool partner_moves(int j, const T (&rate)[kJointCount], const StuckLimits<T>& limits) {
        if (j % kJointsPerLeg != static_cast<int>(JointKind::Wheel)) return true;
        const int partner = ((j / kJointsPerLeg) ^ 2) * kJointsPerLeg + static_cast<int>(JointKind::Wheel);
        return !(abs_of(rate[partner]) < limits.command_rate);
    }

    uint32_t time_us_[kJointCount]{};
};

// IMU plausibility: limits no sample from a working IMU on this machine can exceed. The robot
// turns at < 0.5 rad/s and tilts slowly; |gyro| beyond gyro_max on any axis is a spike or a
// broken sensor. A ground vehicle's specific force is near g: below accel_min it would be
// falling freely, above accel_max it would be crashing.
template <class T>
struct ImuPlausibilityParams {
    T gyro_max = num<T>(5.0);    // rad/s, per axis
    T accel_min = num<T>(2.0);   // m/s^2, |f|
    T accel_max = num<T>(40.0);  // m/s^2, |f| (~4 g)
};

template <class T>
bool imu_plausible(const ImuSample<T>& s, const ImuPlausibilityParams<T>& p) {
    for (int i = 0; i < 3; ++i) {
        if (abs_of(s.gyro[i]) > p.gyro_max) return false;
    }
    // Per-axis bound first, so the squares below stay inside Q16's range (40^2 x 3 < 32768).
    for (int i = 0; i < 3; ++i) {
        if (abs_of(s.accel[i]) > p.accel_max) return false;
    }
    const T n2 = s.accel[0] * s.accel[0] + s.accel[1] * s.accel[1] + s.accel[2] * s.accel[2];
    return !(n2 < p.accel_min * p.accel_min) && !(n2 > p.accel_max * p.accel_max);
}

// The sensor and watchdog faults of one tick (no stuck check); 0 when none.
// stale_excused: the CAN bus was off within a sensor timeout, so staleness is not a sensor
// fault (the validity flags of a fresh joint group still count).
template <class T>
FaultCode input_fault(const StepInputs<T>& in, const InputTimeoutsUs& t,
                      bool stale_excused = false) {
    const bool joints_fresh = is_fresh(in.joints, t.joints);
    if (!joints_fresh && !stale_excused) return fault_code(FaultFamily::JointFeedbackStale);
    for (int j = 0; j < kJointCount && joints_fresh; ++j) {
        if (!in.joints.value.valid[j]) return fault_code(FaultFamily::EncoderDropout, j);
    }
    if (!is_fresh(in.imu, t.imu) && !stale_excused) return fault_code(FaultFamily::ImuDropout);
    if (in.command_age_us > t.command) return fault_code(FaultFamily::CommandWatchdog);
    return 0;
}

}  // namespace mht
