// Tick stage 4, the leader front end: is there a NEW leader frame to act on, and over what
// interval. A frame is new when its sequence number was not seen before, its quality is > 0,
// its age <= timeout.leader and, in front of the paper's law, the plausibility gate
// (leader_measurement_gate.hpp) passed it; a rejected frame is then a lost frame. The
// interval is capture to capture (from the ages). No new frame for timeout.leader: Timeout.
#pragma once

#include <cstdint>

#include "firmware/app/mode_machine.hpp"
#include "firmware/params/params.hpp"
#include "firmware/control/leader_measurement_gate.hpp"
#include "firmware/core/step_io.hpp"
#include "firmware/core/time_units.hpp"
#include "firmware/estimation/fault_monitor.hpp"

namespace mht {

struct LeaderUpdate {
    bool new_frame = false;
    LeaderEvent event = LeaderEvent::None;
    uint32_t frame_dt_us = 0;  // capture-to-capture time since the last acted frame
};

template <class T>
class LeaderFrontEnd {
public:
    // Once per tick (it keeps the tick clock the gate's capture times use).
    const LeaderUpdate& update(const Input<LeaderMeasurement<T>>& leader, bool gated,
                               const LeaderGateParams<T>& gate, uint32_t timeout_us) {
        clock_us_ += kControlPeriodUs;
        u_ = LeaderUpdate{};
        const bool usable = is_fresh(leader, timeout_us) && leader.value.quality > 0;
        bool is_new = usable && (!seen_ || leader.value.sequence != last_sequence_);
        if (is_new && gated) {
            // Each frame meets the gate once.
            if (!gate_seen_ || leader.value.sequence != gated_sequence_) {
                gate_seen_ = true;
                gated_sequence_ = leader.value.sequence;
                gate_ok_ = gate_.accept(leader.value.range, leader.value.bearing, clock_us_ - leader.age_us,
                                        gate, timeout_us);
            }
            is_new = gate_ok_;
        }
        const uint32_t since = since_frame_us_ > UINT32_MAX - kControlPeriodUs ? UINT32_MAX
                                                                              : since_frame_us_ + kControlPeriodUs;
        if (is_new) {
            u_.new_frame = true;
            // Capture-to-capture: the old capture was `since` ago, the new one `age` ago.
            u_.frame_dt_us = since > leader.age_us ? since - leader.age_us : kControlPeriodUs;
            since_frame_us_ = leader.age_us;
            seen_ = true;
            last_sequence_ = leader.value.sequence;
            u_.event = LeaderEvent::Fresh;
        } else {
            since_frame_us_ = since;
            if (since_frame_us_ > timeout_us) u_.event = LeaderEvent::Timeout;
        }
        return u_;
    }

    // The interval a follower integrates and differentiates over: capture to capture, at
    // least one period, at most the leader timeout; one period for the first frame of an
    // episode (the frame before it belongs to another one).
    uint32_t law_dt_us(bool first, uint32_t timeout_us) const {
        if (first || u_.frame_dt_us < kControlPeriodUs) return kControlPeriodUs;
        return u_.frame_dt_us > timeout_us ? timeout_us : u_.frame_dt_us;
    }

    const LeaderUpdate& output() const { return u_; }

private:
    LeaderUpdate u_{};
    LeaderMeasurementGate<T> gate_{};
    uint32_t clock_us_ = 0;  // ticks x period, wraps: capture times for the gate
    bool gate_seen_ = false;
    uint32_t gated_sequence_ = 0;
    bool gate_ok_ = false;
    bool seen_ = false;  // a frame has been acted on since boot
    uint32_t last_sequence_ = 0;
    uint32_t since_frame_us_ = UINT32_MAX;  // since the capture of the last usable frame
};

}  // namespace mht
