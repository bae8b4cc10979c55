// The operator's node on the bus (mht_ctl): sends commands through the firmware's codec and
// reads the firmware's reports, keeping the operator heartbeat going (every 100 ms) while it
// waits, so the command watchdog sees a live operator for as long as mht_ctl runs.
//
// Event frames (mode request, parameter write/read) go out as a pair with consecutive alive
// counters: a new mht_ctl process starts its counters at 0, and if an earlier one used the
// same ID less than 1 s ago the firmware rejects the first frame (repeated or skipped
// counter) and resynchronises, so the second is accepted. The firmware's handling of each of
// these frames is idempotent, so acting on both is harmless.
//
// Authenticated commands (the catalogue's `authenticated` messages: mode requests, the
// heartbeat, setpoints, parameter writes) are each followed by their AuthTag, signed with the
// robot's key (CommandSigner) for the boot epoch and counter the firmware reports in
// FirmwareAuthSession, trusted only when its FirmwareAuthSessionTag verifies over this
// console's AuthChallenge nonce: the console challenges and waits for that answer before its
// first such command (and sends no heartbeat until it has it), and challenges again when a
// session names another epoch (a reboot).
#pragma once

#include <chrono>
#include <functional>

#include "firmware/can/can_receiver.hpp"
#include "firmware/can/can_transmitter.hpp"
#include "firmware/can/message_table.hpp"
#include "host_sim/can/can_bus.hpp"
#include "host_sim/can/command_signer.hpp"

namespace mht::hostcan {

class OperatorConsole {
public:
    using Clock = std::chrono::steady_clock;

    OperatorConsole(CanBus& bus, const security::SipHashKey& key);

    // False if a frame could not be sent, or an authenticated one could not be signed (no
    // FirmwareAuthSession from the firmware within the reply timeout).
    template <class M>
    bool send(const M& msg, int copies = 1) {
        bool ok = true;
        for (int i = 0; i < copies; ++i) {
            can::CanFrame f;
            tx_.encode(msg, f);
            ok = send_frame(f) && ok;
        }
        return ok;
    }
    bool send_frame(const can::CanFrame& f);

    // Waits (up to timeout_ms) for the firmware's FirmwareAuthSession; true once it is known.
    bool sync_session(int timeout_ms);
    const CommandSigner& signer() const { return signer_; }
    CommandSigner& signer() { return signer_; }  // to sign frames encoded elsewhere

    // Receives frames (heartbeat going) until on_frame returns true or timeout_ms passes;
    // true if on_frame said done. timeout_ms < 0: until on_frame says done or stop() is set.
    bool pump(int timeout_ms, const std::function<bool(const can::RxResult&)>& on_frame);

    static void request_stop() { stop_ = true; }

private:
    void heartbeat_if_due();
    void challenge_if_due();
    can::RxResult decode(const can::CanFrame& f);

    CanBus& bus_;
    can::CanTransmitter tx_;
    can::CanReceiver rx_;
    CommandSigner signer_;
    Clock::time_point next_heartbeat_;
    Clock::time_point next_challenge_{};
    static inline volatile bool stop_ = false;
};

}  // namespace mht::hostcan
