#include "host_sim/can/operator_console.hpp"

#include "firmware/can/message_table.hpp"

namespace mht::hostcan {

namespace {
constexpr auto kHeartbeatPeriod = std::chrono::milliseconds(100);
// A challenge unanswered (lost, or another console's came in the same tick) is repeated.
constexpr auto kChallengeRetry = std::chrono::milliseconds(200);
// FirmwareAuthSession comes every 100 ms: a few periods on a loaded machine.
constexpr int kSessionTimeoutMs = 1500;
}

OperatorConsole::OperatorConsole(CanBus& bus, const security::SipHashKey& key)
    : bus_(bus), rx_(can::node_bit(can::Node::OPERATOR)), signer_(key), next_heartbeat_(Clock::now()) {}

can::RxResult OperatorConsole::decode(const can::CanFrame& f) {
    const auto us = std::chrono::duration_cast<std::chrono::microseconds>(Clock::now().time_since_epoch()).count();
    const can::RxResult r = rx_.decode(f, static_cast<uint32_t>(us));
    can::FirmwareAuthSessionMsg m;
    if (r.read(m)) signer_.on_session(m.epoch, m.last_counter);
    can::FirmwareAuthSessionTagMsg t;
    if (r.read(t))
        signer_.on_session_tag((uint64_t{static_cast<uint32_t>(t.mac[1])} << 32) | static_cast<uint32_t>(t.mac[0]));
    return r;
}

void OperatorConsole::challenge_if_due() {
    const auto now = Clock::now();
    if (!signer_.wants_challenge() || now < next_challenge_) return;
    bus_.send(signer_.challenge());
    next_challenge_ = now + kChallengeRetry;
}

bool OperatorConsole::sync_session(int timeout_ms) {
    const auto end = Clock::now() + std::chrono::milliseconds(timeout_ms);
    while (!signer_.ready() && Clock::now() < end && !stop_) {
        challenge_if_due();
        can::CanFrame f;
        if (bus_.receive(f, 10)) decode(f);
    }
    return signer_.ready();
}

bool OperatorConsole::send_frame(const can::CanFrame& f) {
    const int i = can::find_message(f.id);
    if (i < 0 || !can::kMessages[i].authenticated) return bus_.send(f);
    if (!sync_session(kSessionTimeoutMs)) return false;
    // Back to back: the firmware holds the command until its tag (5 ms at most).
    can::CanFrame tags[2];
    const int n = signer_.tags(f, tags);
    bool sent = bus_.send(f);
    for (int k = 0; k < n; ++k) sent = bus_.send(tags[k]) && sent;
    return sent;
}

void OperatorConsole::heartbeat_if_due() {
    const auto now = Clock::now();
    if (now < next_heartbeat_) return;
    // Unsigned heartbeats would only be refused: none until the session is known.
    if (signer_.ready()) send(can::OperatorHeartbeatMsg{});
    next_heartbeat_ = now + kHeartbeatPeriod;
}

bool OperatorConsole::pump(int timeout_ms, const std::function<bool(const can::RxResult&)>& on_frame) {
    const auto end = Clock::now() + std::chrono::milliseconds(timeout_ms < 0 ? 0 : timeout_ms);
    for (;;) {
        heartbeat_if_due();
        challenge_if_due();
        if (stop_) return false;
        const auto now = Clock::now();
        if (timeout_ms >= 0 && now >= end) return false;
        auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(next_heartbeat_ - now).count();
        if (timeout_ms >= 0) {
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - now).count();
            if (left < wait) wait = left;
        }
        can::CanFrame f;
        if (!bus_.receive(f, static_cast<int>(wait < 1 ? 1 : wait))) continue;
        const can::RxResult r = decode(f);
        if (r.accepted() && on_frame(r)) return true;
    }
}

}  // namespace mht::hostcan
