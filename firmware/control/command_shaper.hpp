// Command shaping for one axis (forward speed or turn rate): a value that follows a target
// with bounded rate of change (acceleration) and bounded change of that rate (jerk), inside
// +-max_value. Braking (|value| shrinking, or the target on the other side of zero) may use a
// harder limit than accelerating: a follower that stops late runs into its leader, one that
// starts late only lags.
//
// Per tick:
//   wanted = clamp(k_track (target - value), +-limit)   limit = brake or accel as above
//   accel  moves towards wanted by at most max_jerk * dt
//   value += accel * dt, clamped to +-max_value
// k_track makes the approach to a target exponential instead of bang-bang (no limit cycle
// around a noisy target). If a step would carry the value across the target, the value lands
// on the target and the acceleration is zeroed there (the one place the jerk limit yields:
// otherwise a jerk-limited value always overshoots), and so does one that stalls within
// kStuckNear of it.
// A target of exactly zero is reached exactly (the standstill test counts on
// it: no residual creep from rounding).
#pragma once

#include "firmware/math/q16.hpp"
#include "firmware/math/scalar.hpp"

namespace mht {

template <class T>
struct ShaperLimits {
    T max_value{};  // m/s or rad/s
    T max_accel{};  // per s, speeding up
    T max_brake{};  // per s, slowing down (>= max_accel in practice)
    T max_jerk{};   // per s^2
    T k_track{};    // 1/s
};

template <class T>
class CommandShaper {
public:
    static constexpr double kArrive = 1e-4;  // m/s or rad/s
    // m/s or rad/s: a step that rounds to nothing this close to the target is arrival. Beyond
    // it k_track (>= 1/s) times the gap is an acceleration whose step is a whole Q16 LSB
    // within a tick or two of jerk.
    static constexpr double kStuckNear = 1e-3;

    void reset() { *this = CommandShaper<T>{}; }
    T value() const { return value_; }
    T accel() const { return accel_; }

    // Returns true when a limit acted this tick (rate, jerk or value).
    bool step(const ShaperLimits<T>& l, T target, T dt) {
        const T max_value = abs_of(l.max_value);
        const T goal = clamp_abs(target, max_value);
        bool limited = goal != target;
        const T gap = goal - value_;
        const bool braking = (value_ > zero<T>() && gap < zero<T>()) ||
                             (value_ < zero<T>() && gap > zero<T>());
        const T rate_limit = abs_of(braking ? l.max_brake : l.max_accel);
        const T raw = l.k_track * gap;
        const T wanted = clamp_abs(raw, rate_limit);
        const T jerk_step = abs_of(l.max_jerk) * dt;
        // Also within the limit that applies now: braking through zero into the other
        // direction must not carry the braking rate into the acceleration.
        const T next_accel = clamp_abs(accel_ + clamp_abs(wanted - accel_, jerk_step), rate_limit);
        if (wanted != raw || next_accel != wanted) limited = true;
        accel_ = next_accel;
        const T next = value_ + accel_ * dt;
        // Within kArrive of the target is arrived (float would approach it forever). So is no
        // progress (Q16 rounds a tiny step to nothing) near the target, so a value never sticks
        // a few LSB short of it. Only near it: where a reversal has just brought the jerk-
        // limited acceleration through zero the step rounds to nothing too, and taking that
        // for arrival jumped the turn rate 0.19 rad/s in one tick (the overflow property test:
        // a wheel voltage of the opposite sign to the double build's).
        const T near = num<T>(kStuckNear);
        const bool crosses = (gap > zero<T>() && next >= goal) || (gap < zero<T>() && next <= goal) ||
                             (next == value_ && abs_of(gap) <= near) ||
                             abs_of(goal - next) <= num<T>(kArrive);
        if (crosses) {
            value_ = goal;
            accel_ = zero<T>();
        } else {
            value_ = clamp_abs(next, max_value);
        }
        return limited;
    }

private:
    T value_{};
    T accel_{};
};

extern template class CommandShaper<Q16>;
extern template class CommandShaper<float>;
extern template class CommandShaper<double>;

}  // namespace mht
