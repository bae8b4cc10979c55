// Authenticated operator commands: who may move the robot.
//
// Wire format. The operator's command frames keep their catalogue layout (ModeRequest,
// OperatorHeartbeat, FormationSetpoint, PostureSetpoint, ParamWrite, ParamSave, with their
// E2E CRC and alive counter): their 2..8 bytes leave no room for a counter and a MAC. Each one
// is followed, within kHoldTimeoutUs, by an authentication tag frame
//   ID kAuthTagId, DLC 8: bytes 0..1 command CAN ID u16 LE | 2..3 counter bits 0..15 LE |
//                         4..7 MAC bits 0..31 LE
// and ParamWrite/ParamSave (what survives a reboot) also by
//   ID kAuthTagExtId, DLC 8: bytes 0..1 command CAN ID | 2..3 counter bits 0..15 |
//                            4..7 MAC bits 32..63
// The MAC is over the full 32-bit counter (command_mac.hpp); the receiver rebuilds it from
// its last accepted counter and the 16 wire bits (last + int16(wire - last), a window far wider
// than kFreshnessWindow). kAuthTagId is above every command ID, so a command queued with its
// tag wins arbitration and arrives first.
//
// Holding. Up to kHeldSlots commands wait for their tags at once; a tag is tried against every
// held command of the ID it names, newest first, so a frame an attacker injects under a
// command's ID between the command and its tag neither drops the genuine command nor leaves it
// unconsumed (replayable later). Likewise up to kHeldSlots AuthTags of long-MAC commands wait
// for their AuthTagExt, which is tried with each of them (so an AuthTag injected between the two
// drops nothing); the two halves are only ever verified together (no 32-bit oracle). A command
// or AuthTag whose tag does not come within kHoldTimeoutUs is dropped (untagged).
//
// Checks, in order (each failure counted by reason):
//   locked out           -> Throttled (see below; nothing is verified)
//   no key provisioned   -> NoKey    (commands are refused until a key is; ESTOP still works)
//   MAC wrong            -> Forged   (checked first: a replay or stale verdict means genuine)
//   counter <= last      -> Replayed (one monotonic counter across all command IDs)
//   counter > last + kFreshnessWindow -> Stale
// A frame that passes sets last = counter. kFreshnessWindow = 10000: the console may lose up
// to 10000 commands (over 5 minutes at 30 frames/s) before it must resynchronise from the
// robot's authenticated FirmwareAuthSession; beyond it a frame is refused so a leaked future
// frame cannot burn the counter space. Counters start at 1 each boot: the MAC covers the
// robot's boot epoch, so frames recorded in an earlier boot fail as Forged.
//
// Throttling. kMaxFailures wrong MACs (each held candidate a tag was tried against counts)
// within kFailureWindowUs lock the gate for kLockoutUs: every tag is refused unverified and
// counted `throttled`, and a latched security event (alarm()) is raised for FirmwareAuthErrors.
// That bounds guessing to ~8 MACs/s: a 32-bit tag takes ~8 years per expected forgery, the
// 64-bit one far beyond any lifetime. The price is that a forger also locks out the genuine
// console for a second at a time (the command watchdog then stops the robot: the safe side,
// and anyone on a CAN bus can deny service by flooding it anyway).
//
// ESTOP (CAN ID 0x000) is always accepted, with no MAC, counter or tag: stopping must never
// depend on a key, a lost tag frame or a counter out of step. The price is that anyone on the
// bus can stop the robot - the safe direction. Leaving ESTOP needs an authenticated
// ModeRequest(Reset).
#pragma once

#include <cstdint>

#include "firmware/can/can_catalogue.hpp"
#include "firmware/can/can_frame.hpp"
#include "firmware/security/command_mac.hpp"
#include "firmware/security/siphash.hpp"

namespace mht::security {

inline constexpr uint32_t kAuthTagId = can::can_id::AuthTag;  // tools/can/messages.py
inline constexpr uint32_t kAuthTagExtId = can::can_id::AuthTagExt;
inline constexpr uint32_t kEstopId = can::can_id::Estop;
inline constexpr uint32_t kFreshnessWindow = 10000;
inline constexpr int kHeldSlots = 4;
// A console sends the tag right after its command (arbitration keeps them in order: ~0.3 ms
// for the two frames on a 1 Mbit/s bus). 20 ms, two control periods: the K64F stamps frames
// when it drains the FlexCAN FIFO at the start of a tick, so a command at the end of one tick
// and its tag at the start of the next are stamped a period apart; the second period covers a
// console's scheduling delay between the two sends.
inline constexpr uint32_t kHoldTimeoutUs = 20000;
inline constexpr uint32_t kMaxFailures = 8;
inline constexpr uint32_t kFailureWindowUs = 1000000;
inline constexpr uint32_t kLockoutUs = 1000000;

// ParamWrite and ParamSave change what the robot keeps across reboots: a 64-bit MAC.
constexpr bool requires_long_mac(uint32_t can_id) {
    return can_id == can::can_id::ParamWrite || can_id == can::can_id::ParamSave;
}

// The catalogue's authenticated messages (MessageSpec::authenticated): ModeRequest,
// OperatorHeartbeat (it feeds the command watchdog, so a forged one could keep a robot running
// without its operator), FormationSetpoint, PostureSetpoint, ParamWrite.
bool requires_authentication(uint32_t can_id);

enum class AuthVerdict : uint8_t { Accepted, NoKey, Forged, Replayed, Stale, Throttled };

struct AuthCounts {
    uint32_t accepted = 0;
    uint32_t estop = 0;        // ESTOP frames passed without a MAC
    uint32_t no_key = 0;
    uint32_t forged = 0;
    uint32_t replayed = 0;
    uint32_t stale = 0;
    uint32_t untagged = 0;     // a held command whose tag did not come in time (or pushed out)
    uint32_t orphan_tag = 0;   // a tag naming no held command (or an extension with no AuthTag)
    uint32_t malformed_tag = 0;  // a tag frame whose DLC is not 8
    uint32_t throttled = 0;    // tags refused unverified during a lockout
    uint32_t lockouts = 0;     // times kMaxFailures wrong MACs locked the gate
};

enum class GateResult : uint8_t {
    PassThrough,  // not an operator command: the caller handles it as before
    Estop,        // ESTOP: act on it now
    Held,         // an authenticated command, waiting for its tag
    Released,     // the held command's tag verified: `released` holds the command to act on
    Rejected,     // a tag that failed (see counts()) or was malformed/orphaned
};

class CommandAuthenticator {
public:
    // No key: every authenticated command is refused (NoKey).
    CommandAuthenticator() = default;
    CommandAuthenticator(const SipHashKey& key, uint32_t epoch) { set_key(key, epoch); }

    void set_key(const SipHashKey& key, uint32_t epoch);

    // The MAC and freshness checks for one command with its full counter and 32-bit tag (a
    // long-MAC command needs all 64 bits: on_frame). Counts as on_frame does, unthrottled.
    AuthVerdict verify(const can::CanFrame& command, uint32_t counter, uint32_t tag);

    // The receive path: every incoming frame goes through here, with its receive time.
    GateResult on_frame(const can::CanFrame& frame, can::CanFrame& released, uint32_t now_us = 0);

    const AuthCounts& counts() const { return counts_; }
    uint32_t last_counter() const { return last_counter_; }
    bool has_key() const { return has_key_; }
    bool alarm() const { return counts_.lockouts != 0; }  // latched until reboot
    bool locked(uint32_t now_us) const { return locked_ && now_us - locked_since_us_ < kLockoutUs; }

private:
    struct Held {
        can::CanFrame frame{};
        uint32_t rx_us = 0;
        uint32_t seq = 0;  // arrival order: newest first when a tag is tried
        bool used = false;
    };
    struct PendingLow {  // a long-MAC command's AuthTag, waiting for its AuthTagExt
        uint16_t id = 0;
        uint16_t counter = 0;
        uint32_t mac_low = 0;
        uint32_t rx_us = 0;
        bool used = false;
    };

    void expire(uint32_t now_us);
    void hold(const can::CanFrame& frame, uint32_t now_us);
    // Tries every held command of `id` against each of the n MACs (n > 1: AuthTagExt with
    // several AuthTags pending for it, one maybe the attacker's).
    GateResult on_tag(uint16_t id, uint16_t counter_low, const uint64_t* macs, int n, bool long_mac,
                      can::CanFrame& released, uint32_t now_us);
    void count_failures(uint32_t n, uint32_t now_us);
    AuthVerdict check_freshness(uint32_t counter);

    SipHashKey key_{};
    bool has_key_ = false;
    uint32_t epoch_ = 0;
    uint32_t last_counter_ = 0;
    Held held_[kHeldSlots]{};
    uint32_t next_seq_ = 0;
    PendingLow pending_[kHeldSlots]{};
    uint32_t failures_ = 0;
    uint32_t failure_window_start_us_ = 0;
    bool locked_ = false;
    uint32_t locked_since_us_ = 0;
    AuthCounts counts_{};
};

// What the operator console sends after `command`: its AuthTag for counter `counter`, and for
// a long-MAC command (requires_long_mac) the AuthTagExt after it. Returns how many (1 or 2).
int make_auth_tags(const SipHashKey& key, uint32_t epoch, const can::CanFrame& command, uint32_t counter,
                   can::CanFrame (&tags)[2]);
// The AuthTag alone (the first of make_auth_tags).
can::CanFrame make_auth_tag(const SipHashKey& key, uint32_t epoch, const can::CanFrame& command,
                            uint32_t counter);

}  // namespace mht::security
