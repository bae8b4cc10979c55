// Tick stage 1, the input monitor: which inputs are usable this tick, and the one place the
// step raises a fault. Rules (fault_monitor.hpp has the thresholds' reasons):
//   - CAN bus-off (StepInputs::bus_off): while off, and for one sensor timeout after, stale
//     sensors are the bus's doing: no sensor fault, the step holds its mode with zero volts
//     (bus_hold); the command watchdog alone ends a bus-off that outlasts it.
//   - Staleness by age, encoder validity, the command watchdog, stuck joints and following
//     errors (both judged on last tick's drive, both JointStuck + j), an IMU implausible for longer than its timeout, and an IMU that has never
//     looked like gravity (no attitude): judged only while the step drives the joints or is
//     asked to start driving them (`monitoring`).
#pragma once

#include <cstdint>

#include "firmware/params/params.hpp"
#include "firmware/core/step_io.hpp"
#include "firmware/core/time_units.hpp"
#include "firmware/estimation/fault_monitor.hpp"
#include "firmware/estimation/following_error.hpp"

namespace mht {

struct InputHealth {
    bool imu_fresh = false;
    bool imu_ok = false;        // fresh and plausible: the estimator may use it
    bool joints_fresh = false;
    bool stale_excused = false;  // within one sensor timeout of a bus-off
    bool bus_hold = false;       // bus-off, or staleness it excuses: hold the mode, zero volts
    FaultCode fault = 0;         // this tick's fault (judge()); 0 = none
};

template <class T>
class InputMonitor {
public:
    // Before the estimator: freshness, plausibility and the bus-off excuse.
    const InputHealth& observe(const StepInputs<T>& in, const Params<T>& p, const InputTimeoutsUs& t) {
        h_ = InputHealth{};
        since_bus_off_us_ = in.bus_off ? 0 : saturating_add(since_bus_off_us_, kControlPeriodUs);
        h_.imu_fresh = is_fresh(in.imu, t.imu);
        h_.imu_ok = h_.imu_fresh && imu_plausible(in.imu.value, p.imu_check);
        imu_implausible_us_ =
            h_.imu_fresh && !h_.imu_ok ? saturating_add(imu_implausible_us_, kControlPeriodUs) : 0;
        h_.joints_fresh = is_fresh(in.joints, t.joints);
        h_.stale_excused = since_bus_off_us_ <= (t.joints > t.imu ? t.joints : t.imu);
        h_.bus_hold = in.bus_off || (h_.stale_excused && (!h_.joints_fresh || !h_.imu_fresh));
        return h_;
    }

    // After the estimator: the tick's fault, in priority order (the first is latched).
    FaultCode judge(const StepInputs<T>& in, bool monitoring, bool attitude_ready, const Params<T>& p,
                    const InputTimeoutsUs& t) {
        FaultCode f = 0;
        if (!monitoring || h_.bus_hold) {
            stuck_.reset();
            following_.reset();
            if (monitoring && in.command_age_us > t.command) f = fault_code(FaultFamily::CommandWatchdog);
        } else {
            f = input_fault(in, t, h_.stale_excused);
            if (f == 0) f = stuck_fault(in, p, t);
            if (f == 0) f = following_fault(in, p, t);
            // An IMU that keeps sending nonsense is as good as silent: the same timeout.
            if (f == 0 && imu_implausible_us_ > t.imu) f = fault_code(FaultFamily::InvalidInput);
            // A fresh IMU whose specific force has never been near g gives no attitude: at
            // rest that is a broken sensor, not a tilt of 0.
            if (f == 0 && !attitude_ready) f = fault_code(FaultFamily::InvalidInput);
        }
        h_.fault = f;
        return f;
    }

    // The drive the stuck check judges next tick: desired joint rates and their voltages.
    void record_drive(const T (&rate)[kJointCount], const T (&voltage)[kJointCount]) {
        for (int j = 0; j < kJointCount; ++j) {
            rate_cmd_last_[j] = rate[j];
            voltage_last_[j] = voltage[j];
        }
    }
    void record_stop() {
        for (T& r : rate_cmd_last_) r = zero<T>();
        for (T& v : voltage_last_) v = zero<T>();
    }

    const InputHealth& output() const { return h_; }

private:
    static constexpr uint32_t saturating_add(uint32_t a, uint32_t b) {
        return a > UINT32_MAX - b ? UINT32_MAX : a + b;
    }

    FaultCode stuck_fault(const StepInputs<T>& in, const Params<T>& p, const InputTimeoutsUs& t) {
        const StuckLimits<T> limits{p.stuck.command_rate, p.stuck.voltage, p.stuck.rate_threshold};
        const int j = stuck_.update(rate_cmd_last_, voltage_last_, in.joints.value.rate, limits,
                                    kControlPeriodUs, t.stuck);
        return j >= 0 ? fault_code(FaultFamily::JointStuck, j) : FaultCode{0};
    }

    // A driven joint that does not move, whatever its rate (following_error.hpp).
    FaultCode following_fault(const StepInputs<T>& in, const Params<T>& p, const InputTimeoutsUs& t) {
        const int j = following_.update(rate_cmd_last_, voltage_last_, in.joints.value.rate, p.follow, t.following);
        return j >= 0 ? fault_code(FaultFamily::JointStuck, j) : FaultCode{0};
    }

    InputHealth h_{};
    StuckJointDetector<T> stuck_{};
    FollowingErrorDetector<T> following_{};
    T rate_cmd_last_[kJointCount]{};  // the desired joint rates of the previous tick
    T voltage_last_[kJointCount]{};   // and the voltages that drove them
    uint32_t imu_implausible_us_ = 0;  // consecutive time the IMU sample was implausible
    // Since the last tick that was bus-off. Boot counts as one (0): the firmware has just
    // joined the bus, and a sensor not heard from yet has a sensor timeout to speak before
    // its silence is a fault.
    uint32_t since_bus_off_us_ = 0;
};

}  // namespace mht
