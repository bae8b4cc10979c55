// A plausibility gate on leader measurements, in front of the paper's leader-follower law
// (the enhanced follower's estimator has its own). A wrong blob in the camera image gives a
// range or bearing far from where the leader can be one frame later; the law would turn that
// into a speed and turn-rate kick (its derivative term especially). The gate drops such a
// frame, so the law holds its command as for a lost frame.
//
// Accept a frame when both hold, with dt the capture-to-capture time since the last accepted
// frame:
//   |range - range_ref|     <= range_tol   + range_rate   * dt
//   |bearing - bearing_ref| <= bearing_tol + bearing_rate * dt
// The tolerances grow with dt because the leader (and the follower) keep moving while frames
// are lost or rejected; the defaults cover the leader's 0.5 m/s and the follower's turn rate
// with a wide margin, and camera noise (~1 cm, ~1 mrad) is far inside range_tol/bearing_tol.
//
// Re-acquisition: a leader that genuinely jumped (it reappeared elsewhere after a short
// occlusion, or the gate locked onto a wild first frame) fails the test against the old
// reference forever. Rejected frames therefore form a candidate track: each one is compared
// with the previous rejected frame by the same rule; kConfirmFrames mutually consistent
// rejected frames in a row replace the reference (the last of them is accepted). Independent
// wild values (outliers=P) almost never agree with each other: that needs kConfirmFrames
// outliers in a row (P^3) that also land within the tolerances of one another.
// With no accepted frame for longer than unlock_us (the leader timeout: the step is in
// LEADER_LOST by then) the reference says nothing any more: the next frame is accepted as it is.
#pragma once

#include <cstdint>

#include "firmware/core/time_units.hpp"
#include "firmware/math/scalar.hpp"

namespace mht {

template <class T>
struct LeaderGateParams {
    T range_tol = num<T>(0.25);    // m
    T bearing_tol = num<T>(0.2);   // rad (wild bearings are >= 20 deg = 0.35 rad off)
    T range_rate = num<T>(1.0);    // m/s: relative radial speed the tolerance grows by
    T bearing_rate = num<T>(2.0);  // rad/s: bearing rate the tolerance grows by
};

template <class T>
class LeaderMeasurementGate {
public:
    static constexpr int kConfirmFrames = 3;

    void reset() { *this = LeaderMeasurementGate{}; }

    // capture_us: the frame's capture time on any free-running microsecond clock (wraps).
    // Returns true when the law may act on the frame.
    bool accept(T range, T bearing, uint32_t capture_us, const LeaderGateParams<T>& p,
                uint32_t unlock_us) {
        const bool stale = !locked_ || capture_us - ref_.capture_us > unlock_us;
        const Sample s{range, bearing, capture_us};
        if (stale || consistent(ref_, s, p)) {
            lock(s);
            return true;
        }
        ++rejected_;
        // The candidate track: consistent with the previous rejected frame, or a new start.
        if (candidates_ > 0 && capture_us - candidate_.capture_us <= unlock_us &&
            consistent(candidate_, s, p)) {
            ++candidates_;
        } else {
            candidates_ = 1;
        }
        candidate_ = s;
        if (candidates_ >= kConfirmFrames) {
            lock(s);
            ++reacquired_;
            return true;
        }
        return false;
    }

    bool locked() const { return locked_; }
    uint32_t rejected() const { return rejected_; }
    uint32_t reacquired() const { return reacquired_; }

private:
    struct Sample {
        T range{};
        T bearing{};
        uint32_t capture_us = 0;
    };

    static bool consistent(const Sample& ref, const Sample& s, const LeaderGateParams<T>& p) {
        // Integer microseconds to seconds once per frame (us_to_seconds: exact for Q16, no
        // 64-bit division); dt <= unlock_us, a few seconds at most.
        const T dt = us_to_seconds<T>(s.capture_us - ref.capture_us);
        return !(abs_of(s.range - ref.range) > p.range_tol + p.range_rate * dt) &&
               !(abs_of(s.bearing - ref.bearing) > p.bearing_tol + p.bearing_rate * dt);
    }

    void lock(const Sample& s) {
        ref_ = s;
        locked_ = true;
        candidates_ = 0;
    }

    Sample ref_{};
    Sample candidate_{};
    int candidates_ = 0;
    bool locked_ = false;
    uint32_t rejected_ = 0;
    uint32_t reacquired_ = 0;
};

}  // namespace mht
