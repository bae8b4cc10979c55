// The mode machine: every mode x every event against a transition table written out here,
// through the pure function and through the per-tick class; then the order of events within
// a tick and the latched fault code.
#include "firmware/app/mode_machine.hpp"

#include <gtest/gtest.h>

#include <array>

namespace {

using mht::FaultFamily;
using mht::LeaderEvent;
using mht::Mode;
using mht::ModeEvent;
using mht::ModeMachine;
using mht::ModeRequest;
using mht::TickEvents;

constexpr std::array<Mode, 6> kModes = {Mode::Idle,       Mode::Posture, Mode::Follow,
                                        Mode::LeaderLost, Mode::Fault,   Mode::Estop};
constexpr std::array<ModeEvent, mht::kModeEventCount> kEvents = {
    ModeEvent::None,          ModeEvent::Reset,          ModeEvent::Estop,
    ModeEvent::Fault,         ModeEvent::RequestIdle,    ModeEvent::RequestPosture,
    ModeEvent::RequestFollow, ModeEvent::LeaderFresh,    ModeEvent::LeaderTimeout};

constexpr Mode I = Mode::Idle, P = Mode::Posture, F = Mode::Follow, L = Mode::LeaderLost,
               X = Mode::Fault, E = Mode::Estop;

// kTable[mode][event]: columns None, Reset, Estop, Fault, RequestIdle, RequestPosture,
// RequestFollow, LeaderFresh, LeaderTimeout.
constexpr Mode kTable[6][mht::kModeEventCount] = {
    /* IDLE        */ {I, I, E, X, I, P, F, I, I},
    /* POSTURE     */ {P, I, E, X, I, P, F, P, P},
    /* FOLLOW      */ {F, I, E, X, I, P, F, F, L},
    /* LEADER_LOST */ {L, I, E, X, I, P, L, F, L},
    /* FAULT       */ {X, I, E, X, X, X, X, X, X},
    /* ESTOP       */ {E, I, E, E, E, E, E, E, E},
};

const char* event_name(ModeEvent e) {
    constexpr const char* kNames[] = {"None",           "Reset",         "Estop",
                                      "Fault",          "RequestIdle",   "RequestPosture",
                                      "RequestFollow",  "LeaderFresh",   "LeaderTimeout"};
    return kNames[static_cast<int>(e)];
}

TEST(ModeMachine, TransitionFunctionMatchesTheTableForEveryModeAndEvent) {
    int checked = 0;
    for (size_t m = 0; m < kModes.size(); ++m) {
        for (size_t e = 0; e < kEvents.size(); ++e) {
            EXPECT_EQ(mht::transition(kModes[m], kEvents[e]), kTable[m][e])
                << mht::mode_name(kModes[m]) << " x " << event_name(kEvents[e]);
            ++checked;
        }
    }
    EXPECT_EQ(checked, 6 * 9);
}

// Drives a fresh machine into `target` through its public interface only.
ModeMachine machine_in(Mode target) {
    ModeMachine m;
    TickEvents ev;
    switch (target) {
        case Mode::Idle: break;
        case Mode::Posture: ev.request = ModeRequest::Posture; break;
        case Mode::Follow: ev.request = ModeRequest::Follow; break;
        case Mode::LeaderLost:
            ev.request = ModeRequest::Follow;
            ev.leader = LeaderEvent::Timeout;
            break;
        case Mode::Fault:
            ev.request = ModeRequest::Posture;
            ev.fault = mht::fault_code(FaultFamily::ImuDropout);
            break;
        case Mode::Estop: ev.estop = true; break;
    }
    m.step(ev);
    EXPECT_EQ(m.mode(), target);
    return m;
}

TickEvents single(ModeEvent e) {
    TickEvents ev;
    switch (e) {
        case ModeEvent::None: break;
        case ModeEvent::Reset: ev.request = ModeRequest::Reset; break;
        case ModeEvent::Estop: ev.estop = true; break;
        case ModeEvent::Fault: ev.fault = mht::fault_code(FaultFamily::EncoderDropout, 4); break;
        case ModeEvent::RequestIdle: ev.request = ModeRequest::Idle; break;
        case ModeEvent::RequestPosture: ev.request = ModeRequest::Posture; break;
        case ModeEvent::RequestFollow: ev.request = ModeRequest::Follow; break;
        case ModeEvent::LeaderFresh: ev.leader = LeaderEvent::Fresh; break;
        case ModeEvent::LeaderTimeout: ev.leader = LeaderEvent::Timeout; break;
    }
    return ev;
}

TEST(ModeMachine, TickClassMatchesTheTableForEveryModeAndEvent) {
    for (size_t m = 0; m < kModes.size(); ++m) {
        for (size_t e = 0; e < kEvents.size(); ++e) {
            ModeMachine machine = machine_in(kModes[m]);
            const mht::FaultCode before = machine.fault();
            EXPECT_EQ(machine.step(single(kEvents[e])), kTable[m][e])
                << mht::mode_name(kModes[m]) << " x " << event_name(kEvents[e]);
            // The fault code: set when a fault enters FAULT, cleared only by reset, else kept.
            if (kEvents[e] == ModeEvent::Reset) {
                EXPECT_EQ(machine.fault(), 0);
            } else if (kEvents[e] == ModeEvent::Fault && kTable[m][e] == Mode::Fault &&
                       kModes[m] != Mode::Fault) {
                EXPECT_EQ(machine.fault(), mht::fault_code(FaultFamily::EncoderDropout, 4));
            } else {
                EXPECT_EQ(machine.fault(), before);
            }
        }
    }
}

TEST(ModeMachine, FirstFaultStaysLatchedUntilReset) {
    ModeMachine m = machine_in(Mode::Follow);
    TickEvents ev;
    ev.fault = mht::fault_code(FaultFamily::JointStuck, 7);
    EXPECT_EQ(m.step(ev), Mode::Fault);
    ev.fault = mht::fault_code(FaultFamily::ImuDropout);
    EXPECT_EQ(m.step(ev), Mode::Fault);
    EXPECT_EQ(m.fault(), mht::fault_code(FaultFamily::JointStuck, 7));
    EXPECT_EQ(m.step(TickEvents{}), Mode::Fault);  // the condition gone: still latched
    TickEvents reset;
    reset.request = ModeRequest::Reset;
    EXPECT_EQ(m.step(reset), Mode::Idle);
    EXPECT_EQ(m.fault(), 0);
}

TEST(ModeMachine, ResetWhileTheEstopIsHeldStaysInEstop) {
    ModeMachine m = machine_in(Mode::Estop);
    TickEvents ev;
    ev.request = ModeRequest::Reset;
    ev.estop = true;
    EXPECT_EQ(m.step(ev), Mode::Estop);
    ev.estop = false;
    EXPECT_EQ(m.step(ev), Mode::Idle);
}

TEST(ModeMachine, ResetWhileTheFaultPersistsLatchesItAgain) {
    ModeMachine m = machine_in(Mode::Fault);
    TickEvents ev;
    ev.request = ModeRequest::Reset;
    ev.fault = mht::fault_code(FaultFamily::JointFeedbackStale);
    EXPECT_EQ(m.step(ev), Mode::Fault);
    EXPECT_EQ(m.fault(), mht::fault_code(FaultFamily::JointFeedbackStale));
}

TEST(ModeMachine, EstopOutranksAFaultInTheSameTickAndKeepsNoCode) {
    ModeMachine m = machine_in(Mode::Follow);
    TickEvents ev;
    ev.estop = true;
    ev.fault = mht::fault_code(FaultFamily::ImuDropout);
    EXPECT_EQ(m.step(ev), Mode::Estop);
    EXPECT_EQ(m.fault(), 0);
}

TEST(ModeMachine, EstopWhileInFaultKeepsTheFaultCode) {
    ModeMachine m = machine_in(Mode::Fault);
    TickEvents ev;
    ev.estop = true;
    EXPECT_EQ(m.step(ev), Mode::Estop);
    EXPECT_EQ(m.fault(), mht::fault_code(FaultFamily::ImuDropout));
}

TEST(ModeMachine, RequestFollowAndLeaderTimeoutInOneTickEndInLeaderLost) {
    ModeMachine m = machine_in(Mode::Posture);
    TickEvents ev;
    ev.request = ModeRequest::Follow;
    ev.leader = LeaderEvent::Timeout;
    EXPECT_EQ(m.step(ev), Mode::LeaderLost);
}

TEST(ModeMachine, ResetThenARequestOnTheNextTick) {
    ModeMachine m = machine_in(Mode::Estop);
    TickEvents ev;
    ev.request = ModeRequest::Reset;
    EXPECT_EQ(m.step(ev), Mode::Idle);
    // A reset is itself the tick's request; the next tick's request is acted on.
    ev.request = ModeRequest::Posture;
    EXPECT_EQ(m.step(ev), Mode::Posture);
}

}  // namespace
