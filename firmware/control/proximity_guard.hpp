// The proximity guard: the follower never drives into what it follows. From the measured
// range r to the leader (the only thing the robot senses), while the leader is ahead
// (|bearing| < 90 deg), the forward command is capped at
//     v <= sqrt(2 a (r - r_stop))   (0 at or inside r_stop)
// the speed from which braking at a stops the robot at r_stop: it slows as it closes and
// stops at r_stop; moving away (v < 0) is never limited. r_stop = 0 turns it off.
// Why the defaults (firmware/TUNING.md, "Proximity guard"): r_stop 0.75 m keeps a 0.10 m
// clearance from a person-sized leader (0.25 m disc) ahead of the 0.80 m-long chassis; a
// formation's follower of a robot uses 1.24 m: two 0.80 x 0.66 m footprints, whatever their
// headings, keep 0.20 m apart (half-diagonals 0.52 m each).
#pragma once

#include "firmware/math/fixed_math.hpp"
#include "firmware/math/float_math.hpp"
#include "firmware/math/q16.hpp"
#include "firmware/math/scalar.hpp"

namespace mht {

template <class T>
struct ProximityGuardParams {
    T stop_range = num<T>(0.75);  // m, r_stop; 0 = off
    T brake = num<T>(1.0);        // m/s^2, a
};

// Caps v_cmd; returns true when it did (the caller reports kLimitProximity).
template <class T>
bool proximity_guard(const ProximityGuardParams<T>& p, T range, T bearing, T& v_cmd) {
    if (p.stop_range <= zero<T>() || v_cmd <= zero<T>()) return false;
    if (abs_of(bearing) >= num<T>(1.5707963267948966)) return false;  // the leader is behind
    const T gap = range - p.stop_range;
    const T cap = gap > zero<T>() ? sqrt(num<T>(2.0) * p.brake * gap) : zero<T>();
    if (v_cmd <= cap) return false;
    v_cmd = cap;
    return true;
}

extern template bool proximity_guard(const ProximityGuardParams<Q16>&, Q16, Q16, Q16&);
extern template bool proximity_guard(const ProximityGuardParams<float>&, float, float, float&);
extern template bool proximity_guard(const ProximityGuardParams<double>&, double, double, double&);

}  // namespace mht
