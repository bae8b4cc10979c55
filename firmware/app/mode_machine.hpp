// The operating-mode machine (modes.hpp): a pure transition function, tested as a full
// mode x event table, and a small class that applies one tick's events in a fixed order and
// holds the latched fault code.
//
// Transitions (anything not listed keeps the mode):
//   any mode    --Reset-->            IDLE, latched fault cleared (the only way out of FAULT
//                                     and ESTOP)
//   not ESTOP   --Estop-->            ESTOP
//   IDLE, POSTURE, FOLLOW, LEADER_LOST
//               --Fault-->            FAULT (code latched)
//   IDLE, POSTURE, FOLLOW, LEADER_LOST
//               --RequestIdle-->      IDLE
//               --RequestPosture-->   POSTURE
//   IDLE, POSTURE, FOLLOW
//               --RequestFollow-->    FOLLOW (from IDLE too: FOLLOW controls the posture as
//                                     well, so skipping POSTURE is the operator's choice)
//   FOLLOW      --LeaderTimeout-->    LEADER_LOST
//   LEADER_LOST --LeaderFresh-->      FOLLOW
// RequestFollow in LEADER_LOST keeps LEADER_LOST: following resumes when the leader is seen.
// FAULT and ESTOP ignore everything but Reset (and FAULT yields to Estop: the operator's
// stop outranks a fault; the fault code stays latched and reported).
//
// Order within a tick (ModeMachine::step): Reset, Estop, Fault, operator request, leader. So a
// reset while the e-stop is still pressed or the fault condition persists lands back in ESTOP
// or FAULT in the same tick. (A reset is itself the tick's operator request.)
#pragma once

#include <cstdint>

#include "firmware/core/modes.hpp"
#include "firmware/core/step_io.hpp"

namespace mht {

enum class ModeEvent : uint8_t {
    None = 0,
    Reset,
    Estop,
    Fault,
    RequestIdle,
    RequestPosture,
    RequestFollow,
    LeaderFresh,    // a new leader measurement, young enough to act on
    LeaderTimeout,  // the newest leader measurement is older than the timeout (or none yet)
};
inline constexpr int kModeEventCount = 9;

constexpr bool is_latched(Mode m) { return m == Mode::Fault || m == Mode::Estop; }
// Modes that drive the joints (and so watch the sensors).
constexpr bool is_active(Mode m) {
    return m == Mode::Posture || m == Mode::Follow || m == Mode::LeaderLost;
}

constexpr Mode transition(Mode mode, ModeEvent event) {
    if (event == ModeEvent::Reset) return Mode::Idle;
    if (mode == Mode::Estop) return Mode::Estop;
    if (event == ModeEvent::Estop) return Mode::Estop;
    if (mode == Mode::Fault) return Mode::Fault;
    switch (event) {
        case ModeEvent::Fault: return Mode::Fault;
        case ModeEvent::RequestIdle: return Mode::Idle;
        case ModeEvent::RequestPosture: return Mode::Posture;
        case ModeEvent::RequestFollow: return mode == Mode::LeaderLost ? Mode::LeaderLost
                                                                        : Mode::Follow;
        case ModeEvent::LeaderFresh: return mode == Mode::LeaderLost ? Mode::Follow : mode;
        case ModeEvent::LeaderTimeout: return mode == Mode::Follow ? Mode::LeaderLost : mode;
        default: return mode;
    }
}

constexpr ModeEvent request_event(ModeRequest r) {
    switch (r) {
        case ModeRequest::Idle: return ModeEvent::RequestIdle;
        case ModeRequest::Posture: return ModeEvent::RequestPosture;
        case ModeRequest::Follow: return ModeEvent::RequestFollow;
        case ModeRequest::Reset: return ModeEvent::Reset;
        default: return ModeEvent::None;
    }
}

enum class LeaderEvent : uint8_t { None = 0, Fresh, Timeout };

// One tick's worth of events.
struct TickEvents {
    ModeRequest request = ModeRequest::None;  // Reset included
    bool estop = false;                       // the e-stop level
    FaultCode fault = 0;                      // a fault detected this tick; 0 = none
    LeaderEvent leader = LeaderEvent::None;
};

class ModeMachine {
public:
    Mode mode() const { return mode_; }
    FaultCode fault() const { return fault_; }

    // Returns the mode for this tick.
    Mode step(const TickEvents& ev) {
        if (ev.request == ModeRequest::Reset) {
            mode_ = transition(mode_, ModeEvent::Reset);
            fault_ = 0;
        }
        if (ev.estop) mode_ = transition(mode_, ModeEvent::Estop);
        if (ev.fault != 0 && mode_ != Mode::Estop && mode_ != Mode::Fault) {
            mode_ = transition(mode_, ModeEvent::Fault);
            fault_ = ev.fault;
        }
        if (ev.request != ModeRequest::Reset) mode_ = transition(mode_, request_event(ev.request));
        if (ev.leader == LeaderEvent::Fresh) mode_ = transition(mode_, ModeEvent::LeaderFresh);
        if (ev.leader == LeaderEvent::Timeout) mode_ = transition(mode_, ModeEvent::LeaderTimeout);
        return mode_;
    }

private:
    Mode mode_ = Mode::Idle;
    FaultCode fault_ = 0;
};

}  // namespace mht
