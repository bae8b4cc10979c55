// Following-error fault, as servo drives have it: a joint whose drive asks it to move and
// whose encoder says it does not. Unlike the stuck check (fault_monitor.hpp) it needs neither
// a fast command nor a strong voltage, so a jam is seen whatever the commanded rate.
//
// Per joint, judged on last tick's drive (desired rate c, voltage V) and this tick's measured
// rate w. The joint is *driven* while its valve is open towards the command:
//   V sign(c) >= open_voltage (per kind: hip and knee, or wheel).
// Over a driven episode the detector sums the commanded travel |c| dt and the measured travel
// |w| dt (any direction: a joint reversing or slowing moves, a jammed one does not). The
// episode restarts when the measured travel passes `travel` (the joint moves: it follows), and
// ends when the drive stops. The commanded travel counts at most error / time per second (a
// command that has just stepped up is not owed yet: the spool lags it). A joint that has been
// driven for `time`, was commanded to move `error` and moved less than `travel` is not
// following: it latches JointStuck + j.
//
// Why these numbers (tools/params/params.py has the rows; the hydraulic twin's physics,
// host_sim/plant/hydraulic_actuator.hpp):
// - Closed-valve creep: inside the valve's dead-band (0.3 V hip/knee; 0.16-0.56 V for the
//   fitted wheel valves) no flow passes and a joint creeps only at its leakage rate, whatever
//   the command. open_voltage sits above the dead-band (0.45 V legs, 0.75 V wheels), so creep
//   is never judged; above it a healthy joint's valve passes at least w_0 (V - V_db) / (12 - V_db)
//   at no load: 0.0064 rad/s for a hip or knee (w_0 >= 0.5 rad/s), 0.2 rad/s for a wheel
//   (fitted w_0 4.4 and 14 rad/s).
// - Spool lag: the spool follows the voltage with tau = 1 / (2 pi f_v). A healthy unloaded leg
//   opened just past open_voltage covers `travel` (0.0003 rad, 3 counts of the 16-bit encoder)
//   0.065 s after the crossing as fitted (w_0 1 rad/s, 4 Hz), 0.11 s at the plausible extreme
//   (0.5 rad/s, 2 Hz); `time` = 0.15 s. A PID still winding up only opens the valve further.
// - Relief stall: a joint whose load reaches the relief pressure stands still (back-driven at
//   the leakage rate, <= 0.002 rad/s, under 3 counts in `time`) however it is driven: to the
//   encoder it is a jam, and it is latched as one (a servo drive faults on a stall too). Over
//   every scenario x calibration x controller x seeds 1-10 no driven joint stands for `time`
//   (tests/host_sim/app/following_error_sweep_test.cpp).
// - error = 10 x travel (0.003 rad): a joint that moved less than a tenth of what it was asked
//   is not following. The weakest healthy follower of the twin: the front wheel motors at the
//   top of the ramp hold the robot at their relief pressure and follow 0.009 rad/s commands
//   at 10-50 %. Commands slower than error / time (0.02 rad/s) take longer than `time` to be
//   owed `error` (0.01 rad/s: 0.3 s); a hip asked for less than ~0.01 rad/s stays inside its
//   dead-band for longer than that anyway (its PID winds at K_I x rate).
// Detection time of a jam while driven: `time` after the jam (or after the PID's voltage
// crosses open_voltage), plus one tick.
#pragma once

#include <cstdint>

#include "firmware/core/time_units.hpp"
#include "firmware/math/scalar.hpp"
#include "firmware/robot/conventions.hpp"

namespace mht {

template <class T>
struct FollowingErrorParams {
    T open_voltage_leg{};    // V: a hip or knee is driven at |V| >= this towards its command
    T open_voltage_wheel{};  // V: the same for a wheel motor (its valve's dead-band is wider)
    T travel{};              // rad: measured travel that shows the joint is moving
    T error{};               // rad: commanded travel not followed that latches
    T time{};                // s: driven for at least this long before it is judged
};

template <class T>
class FollowingErrorDetector {
public:
    void reset() { *this = FollowingErrorDetector{}; }

    // command, voltage: last tick's desired joint rates and the voltages that drove them;
    // rate: the rates measured now (one call per control period, kControlPeriodUs);
    // judge_us: p.time in microseconds.
    // Returns the lowest joint not following, or -1.
    int update(const T (&command)[kJointCount], const T (&voltage)[kJointCount],
               const T (&rate)[kJointCount], const FollowingErrorParams<T>& p, uint32_t judge_us) {
        constexpr uint32_t period_us = kControlPeriodUs;
        const Thresholds& th = thresholds(p);
        const T travel_sum = th.travel_sum;
        const T error_sum = th.error_sum;
        const T owed_rate = th.owed_rate;
        int lowest = -1;
        for (int j = 0; j < kJointCount; ++j) {
            Episode& e = episode_[j];
            const bool wheel = j % kJointsPerLeg == static_cast<int>(JointKind::Wheel);
            if (!driven(command[j], voltage[j], wheel, p)) {
                e = Episode{};
                continue;
            }
            e.moved = e.moved + abs_of(rate[j]);
            if (!(e.moved < travel_sum)) {
                e = Episode{};  // it moves: follows
                continue;
            }
            // At most error / time a second: a command that has just stepped up is not yet owed
            // (the spool lags it), so `error` is asked over `time` at the least.
            if (e.asked < error_sum) e.asked = e.asked + min_of(abs_of(command[j]), owed_rate);
            e.time_us = e.time_us > UINT32_MAX - period_us ? UINT32_MAX : e.time_us + period_us;
            if (lowest < 0 && e.time_us >= judge_us && !(e.asked < error_sum)) lowest = j;
        }
        return lowest;
    }

private:
    // What the parameters imply, recomputed only when they change (no divide on a steady tick).
    // Travels are sums of rates over ticks (rad/s x ticks): no per-tick rounding of rate x dt.
    struct Thresholds {
        T travel{}, error{}, time{};  // the parameters these were computed from
        T travel_sum{}, error_sum{}, owed_rate{};
        bool valid = false;
    };
    const Thresholds& thresholds(const FollowingErrorParams<T>& p) {
        Thresholds& th = thresholds_;
        if (th.valid && th.travel == p.travel && th.error == p.error && th.time == p.time) return th;
        constexpr T kTicksPerSecond = num<T>(static_cast<double>(kControlRateHz));
        th.travel = p.travel;
        th.error = p.error;
        th.time = p.time;
        th.travel_sum = p.travel * kTicksPerSecond;
        th.error_sum = p.error * kTicksPerSecond;
        th.owed_rate = p.error / p.time;  // rad/s
        th.valid = true;
        return th;
    }

    struct Episode {
        T asked{};   // commanded travel, rad/s x ticks
        T moved{};   // measured travel, rad/s x ticks
        uint32_t time_us = 0;
    };

    // The valve is open towards the command. Wheels need no partner rule here (the stuck check
    // has one): reversing in a skid turn the stalled inner wheels still creep at ~0.04 rad/s,
    // four counts a tick, so they pass `travel` at once; a jammed wheel's encoder stands.
    static bool driven(T command, T voltage, bool wheel, const FollowingErrorParams<T>& p) {
        const T push = command < zero<T>() ? -voltage : voltage;
        return !(command == zero<T>()) && !(push < (wheel ? p.open_voltage_wheel : p.open_voltage_leg));
    }

    Episode episode_[kJointCount]{};
    Thresholds thresholds_{};
};

}  // namespace mht
