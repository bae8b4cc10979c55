// The command watchdog: the operator must keep talking, or the robot stops.
//
// Fed only by accepted setpoint and heartbeat frames (MessageSpec::feeds_watchdog, from the
// catalogue): a joint driver, the IMU or a rejected frame cannot keep a robot moving whose
// operator has gone. On by default, 0.5 s. What expiry does (wheels decelerate to zero,
// posture held, FaultFamily::CommandWatchdog reported) belongs to the control step; this class
// only says whether the time is up and how old the newest command is.
//
// Times are hal::now_us() values, which wrap every ~71 minutes: ages are unsigned differences,
// and once expired the watchdog stays expired until the next feed, so a feed more than one
// wrap ago never looks fresh again.
#pragma once

#include <cstdint>

#include "firmware/core/modes.hpp"
#include "firmware/can/can_receiver.hpp"

namespace mht::can {

class CommandWatchdog {
public:
    static constexpr uint32_t kDefaultTimeoutUs = 500000;
    static constexpr FaultCode kFaultCode = fault_code(FaultFamily::CommandWatchdog);

    explicit CommandWatchdog(uint32_t timeout_us = kDefaultTimeoutUs) : timeout_us_(timeout_us) {}

    // A command arrived now.
    void feed(uint32_t now_us);
    // Feeds when r is an accepted frame of a message that feeds the watchdog; true if it did.
    bool feed_if_command(const RxResult& r, uint32_t now_us);

    // True once timeout_us has passed since the last feed (age >= timeout), and before the
    // first feed. Call at least once per control tick: it latches.
    bool expired(uint32_t now_us);

    // Microseconds since the last feed; UINT32_MAX before the first feed and once expired
    // (StepInputs::command_age_us).
    uint32_t age_us(uint32_t now_us);

    uint32_t timeout_us() const { return timeout_us_; }

private:
    uint32_t timeout_us_;
    uint32_t last_feed_us_ = 0;
    bool fed_ = false;  // false: never fed, or expired since the last feed
};

}  // namespace mht::can
