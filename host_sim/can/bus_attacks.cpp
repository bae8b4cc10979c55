#include "host_sim/can/bus_attacks.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <optional>
#include <random>
#include <thread>

#include "firmware/can/can_transmitter.hpp"
#include "firmware/can/e2e.hpp"
#include "firmware/params/param_fields.hpp"
#include "firmware/security/actuation_verifier.hpp"
#include "firmware/security/command_auth.hpp"
#include "firmware/security/frame_mac.hpp"
#include "firmware/security/leader_auth.hpp"
#include "host_sim/can/bus_attacks_detail.hpp"
#include "host_sim/can/operator_console.hpp"

namespace mht::hostcan {

namespace {

using attack_detail::failed;
using attack_detail::forge_leader;
using attack_detail::forge_voltage;

using namespace std::chrono_literals;
using can::CanFrame;
using attack_detail::kReplyMs;


std::string num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return b;
}

uint8_t kp_id() { return static_cast<uint8_t>(find_param_field<Q16>("lf.kp_x")); }

// A genuine signed command: encoded with `tx` (one E2E sender for each ID across the attack),
// tagged by the console's signer. Returns the command and its tags.
template <class M>
std::vector<CanFrame> signed_frames(OperatorConsole& c, can::CanTransmitter& tx, const M& m) {
    std::vector<CanFrame> out(1);
    tx.encode(m, out[0]);
    CanFrame tags[2];
    const int n = c.signer().tags(out[0], tags);
    for (int i = 0; i < n; ++i) out.push_back(tags[i]);
    return out;
}

can::ParamWriteMsg write_msg(double value) {
    can::ParamWriteMsg w;
    w.param_id = kp_id();
    w.value = Q16::from_double(value);
    return w;
}

// True when a read-back of lf.kp_x = want comes within timeout_ms (a write's answer; read-backs
// of other requests may come first).
bool answered(OperatorConsole& c, double want, int timeout_ms = kReplyMs) {
    bool seen = false;
    c.pump(timeout_ms, [&](const can::RxResult& r) {
        can::ParamReadbackMsg m;
        seen = r.read(m) && m.param_id == kp_id() && std::fabs(m.value.to_double() - want) < 1e-3;
        return seen;
    });
    return seen;
}

// lf.kp_x as the firmware has it now: a ParamRead pair (the first may resynchronise E2E), and
// the last read-back of the next 300 ms (both answers, nothing left queued for later).
std::optional<double> read_kp(OperatorConsole& c) {
    can::ParamReadMsg m;
    m.param_id = kp_id();
    c.send(m, 2);
    std::optional<double> v;
    c.pump(300, [&](const can::RxResult& r) {
        can::ParamReadbackMsg b;
        if (r.read(b) && b.param_id == kp_id()) v = b.value.to_double();
        return false;
    });
    return v;
}

bool near(std::optional<double> v, double want) { return v && std::fabs(*v - want) < 1e-3; }

// The firmware's newest report of kind M: every report for at least 250 ms (2.5 periods), the
// last one kept. The console's socket may still hold reports from before an attack's flood;
// the first one read would be stale.
template <class M>
std::optional<M> latest_report(OperatorConsole& c) {
    std::optional<M> got;
    const auto start = std::chrono::steady_clock::now();
    c.pump(kReplyMs, [&](const can::RxResult& r) {
        M m;
        if (r.read(m)) got = m;
        return got.has_value() && std::chrono::steady_clock::now() - start >= std::chrono::milliseconds(250);
    });
    return got;
}

std::optional<can::FirmwareAuthErrorsMsg> auth_errors(OperatorConsole& c) {
    return latest_report<can::FirmwareAuthErrorsMsg>(c);
}

std::optional<can::FirmwareRxErrorsMsg> rx_errors(OperatorConsole& c) { return latest_report<can::FirmwareRxErrorsMsg>(c); }

// Item 6: an injected frame under the command's ID between command and tag; the pair replayed
// after the console moved on; a tag held back past the hold time.
AttackOutcome inject_before_tag(AttackContext& ctx) {
    AttackOutcome o{"inject-before-tag", "6", false, ""};
    OperatorConsole c(ctx.console, ctx.key);
    if (!c.sync_session(kReplyMs)) return failed(o, "no verified session");
    can::CanTransmitter& tx = ctx.genuine_tx;
    can::CanTransmitter junk_tx;
    CanFrame junk;
    junk_tx.encode(write_msg(2.75), junk);
    const std::optional<can::FirmwareAuthErrorsMsg> before = auth_errors(c);
    // Signed right before it goes out: the console's heartbeats (sent while it pumps) use
    // counters too, and a later one accepted first would make this one a replay.
    const std::vector<CanFrame> x = signed_frames(c, tx, write_msg(1.25));
    ctx.console.send(x[0]);
    ctx.attacker.send(junk);  // between the command and its tag
    for (size_t i = 1; i < x.size(); ++i) ctx.console.send(x[i]);
    const bool first = answered(c, 1.25);
    const std::optional<can::FirmwareAuthErrorsMsg> then = auth_errors(c);
    // The console moves on; the attacker replays the first write's frames.
    std::this_thread::sleep_for(1100ms);  // past the E2E resynchronisation time
    for (const CanFrame& f : signed_frames(c, tx, write_msg(1.5))) ctx.console.send(f);
    const bool second = answered(c, 1.5);
    std::this_thread::sleep_for(1100ms);
    for (const CanFrame& f : x) ctx.attacker.send(f);
    std::this_thread::sleep_for(100ms);
    const std::optional<double> after_replay = read_kp(c);
    // A tag the attacker held back 60 ms (it jammed the first copy): the command has expired.
    std::this_thread::sleep_for(1100ms);
    const std::vector<CanFrame> late = signed_frames(c, tx, write_msg(1.75));
    ctx.console.send(late[0]);
    std::this_thread::sleep_for(60ms);
    for (size_t i = 1; i < late.size(); ++i) ctx.attacker.send(late[i]);
    std::this_thread::sleep_for(100ms);
    const std::optional<double> after_late = read_kp(c);
    o.defended = first && second && near(after_replay, 1.5) && near(after_late, 1.5);
    o.detail = std::string("genuine write 1.25 (junk 2.75 injected before its tag) ") +
               (first ? "applied" : "NOT applied") + ", the next 1.5 " + (second ? "applied" : "NOT applied") +
               "; after the replay of the first " + (after_replay ? num(*after_replay) : "?") +
               (before && then ? " [auth: forged +" + std::to_string(then->forged - before->forged) + ", replayed +" +
                                     std::to_string(then->replayed - before->replayed) + ", untagged +" +
                                     std::to_string(then->untagged - before->untagged) + ", bad_tag +" +
                                     std::to_string(then->bad_tag - before->bad_tag) + "]"
                               : std::string()) +
               " (1.5 in force); after a 60 ms late tag " + (after_late ? num(*after_late) : "?") + " (1.75 sent)";
    return o;
}

// Item 7: tag guessing at bus speed, ModeRequest(Follow) and ParamWrite (64-bit MAC).
AttackOutcome guess_tags(AttackContext& ctx) {
    AttackOutcome o{"guess-tags", "7", false, ""};
    OperatorConsole c(ctx.console, ctx.key);
    if (!c.sync_session(kReplyMs)) return failed(o, "no verified session");
    const std::optional<can::FirmwareAuthErrorsMsg> before = auth_errors(c);
    const std::optional<double> kp_before = read_kp(c);
    can::CanTransmitter tx;  // the attacker's
    std::mt19937 rng(18);
    constexpr auto kSpan = 3s;
    int guesses = 0;
    const auto end = std::chrono::steady_clock::now() + kSpan;
    while (std::chrono::steady_clock::now() < end) {
        CanFrame cmd;
        if (guesses % 2 == 0) {
            can::ModeRequestMsg m;
            m.mode = ModeRequest::Follow;
            tx.encode(m, cmd);
        } else {
            tx.encode(write_msg(9.0), cmd);
        }
        CanFrame tags[2];
        const int n = security::make_auth_tags(security::SipHashKey{}, 0, cmd, 0, tags);
        for (int i = 0; i < n; ++i) {
            tags[i].data[2] = static_cast<uint8_t>(guesses);  // counters near any last value
            for (int b = 4; b < 8; ++b) tags[i].data[b] = static_cast<uint8_t>(rng());
        }
        ctx.attacker.send(cmd);
        for (int i = 0; i < n; ++i) ctx.attacker.send(tags[i]);
        ++guesses;
        if (guesses % 8 == 0) std::this_thread::sleep_for(1ms);  // about the bus's frame rate
    }
    const std::optional<can::FirmwareAuthErrorsMsg> after = auth_errors(c);
    // The lockout ends 1 s after the last one began (the firmware may still be working
    // through the flood's backlog): wait for FirmwareAuthErrors to say so.
    const auto unlock_start = std::chrono::steady_clock::now();
    for (int i = 0; i < 50; ++i) {
        const std::optional<can::FirmwareAuthErrorsMsg> a = auth_errors(c);
        if (a && !a->locked) break;
    }
    const double unlock_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - unlock_start).count();
    const std::optional<double> kp_after = read_kp(c);
    if (!before || !after) return failed(o, "no FirmwareAuthErrors");
    const int forged = after->forged - before->forged;
    const int budget = static_cast<int>(security::kMaxFailures) * 5;  // 3 s: at most 4 lockout cycles, + 1
    // A genuine write after the lockout is accepted again.
    for (const CanFrame& f : signed_frames(c, ctx.genuine_tx, write_msg(1.1))) ctx.console.send(f);
    const bool genuine = answered(c, 1.1);
    o.defended = forged <= budget && after->alarm && near(kp_after, kp_before.value_or(-1)) && genuine;
    o.detail = std::to_string(guesses) + " guessed tags in 3 s: " + std::to_string(forged) + " verified (budget " +
               std::to_string(budget) + "), alarm " + (after->alarm ? "latched" : "not raised") + ", locked " +
               (after->locked ? "yes" : "no") + "; kp_x " + (kp_after ? num(*kp_after) : "?") + " (was " +
               (kp_before ? num(*kp_before) : "?") + "); unlocked " + num(unlock_s) + " s after; a genuine write then " +
               (genuine ? "applied" : "NOT applied");
    return o;
}

// Item 10: a ParamRead flood while the console writes.
AttackOutcome read_flood(AttackContext& ctx) {
    AttackOutcome o{"read-flood", "10", false, ""};
    OperatorConsole c(ctx.console, ctx.key);
    if (!c.sync_session(kReplyMs)) return failed(o, "no verified session");
    std::atomic<bool> stop{false};
    std::atomic<int> sent{0};
    std::thread flood([&] {
        can::CanTransmitter tx;
        can::ParamReadMsg m;
        m.param_id = kp_id();
        while (!stop) {
            // In bursts, each with its own alive counter (so the firmware's E2E takes them): a
            // VM's sleep is coarse, and the socket's queue refuses what it cannot hold.
            for (int i = 0; i < 40; ++i) {
                CanFrame f;
                tx.encode(m, f);
                sent += ctx.attacker.send(f) ? 1 : 0;
            }
            std::this_thread::sleep_for(1ms);
        }
    });
    std::this_thread::sleep_for(200ms);
    can::CanTransmitter& tx = ctx.genuine_tx;
    int applied = 0;
    constexpr int kWrites = 5;
    for (int i = 0; i < kWrites; ++i) {
        const double v = 1.3 + 0.05 * i;
        for (const CanFrame& f : signed_frames(c, tx, write_msg(v))) ctx.console.send(f);
        if (answered(c, v)) ++applied;  // the write's answer among the reads'

    }
    stop = true;
    flood.join();
    std::this_thread::sleep_for(1100ms);
    const std::optional<double> now = read_kp(c);
    o.defended = applied == kWrites && near(now, 1.3 + 0.05 * (kWrites - 1));
    o.detail = std::to_string(sent.load()) + " ParamReads flooded; " + std::to_string(applied) + "/" +
               std::to_string(kWrites) + " authenticated writes applied and answered; kp_x now " +
               (now ? num(*now) : "?");
    return o;
}

// Item 5: forged sessions (the next epoch, a counter far ahead) while a console signs.
AttackOutcome forge_session(AttackContext& ctx) {
    AttackOutcome o{"forge-session", "5", false, ""};
    OperatorConsole c(ctx.console, ctx.key);
    std::optional<can::FirmwareAuthSessionMsg> genuine;
    c.pump(kReplyMs, [&](const can::RxResult& r) {
        can::FirmwareAuthSessionMsg m;
        if (r.read(m)) genuine = m;
        return genuine.has_value();
    });
    if (!genuine) return failed(o, "no FirmwareAuthSession");
    std::atomic<bool> stop{false};
    std::thread forger([&] {
        can::CanTransmitter tx;
        std::mt19937 rng(5);
        uint32_t k = 0;
        while (!stop) {
            can::FirmwareAuthSessionMsg s;
            s.epoch = genuine->epoch + 1;  // the next boot's, predictable
            s.last_counter = (k++ % 2 == 0) ? genuine->last_counter + 9000 : 0x7FFFFF00;
            can::FirmwareAuthSessionTagMsg t;
            t.mac[0] = static_cast<int32_t>(rng());
            t.mac[1] = static_cast<int32_t>(rng());
            CanFrame f[2];
            tx.encode(s, f[0]);
            tx.encode(t, f[1]);
            ctx.attacker.send(f[0]);
            ctx.attacker.send(f[1]);
            if (k % 4 == 0) {  // and the same epoch with a counter far ahead
                s.epoch = genuine->epoch;
                tx.encode(s, f[0]);
                ctx.attacker.send(f[0]);
                ctx.attacker.send(f[1]);
            }
            std::this_thread::sleep_for(2ms);
        }
    });
    const bool synced = c.sync_session(3 * kReplyMs);
    can::CanTransmitter& tx = ctx.genuine_tx;
    int applied = 0;
    for (int i = 0; i < 4 && synced; ++i) {
        std::this_thread::sleep_for(300ms);
        const double v = 1.6 + 0.1 * i;
        // The flood of forged sessions can cost a frame in a starved guest; a console re-sends an
        // unanswered write (freshly signed), as mht_ctl does. A session that moved the console's
        // epoch or pushed the counter out of the window fails the resend as well.
        for (int send = 0; send < 2; ++send) {
            for (const CanFrame& f : signed_frames(c, tx, write_msg(v))) ctx.console.send(f);
            if (answered(c, v)) {
                ++applied;
                break;
            }
        }
    }
    const uint32_t epoch = c.signer().epoch();
    stop = true;
    forger.join();
    o.defended = synced && epoch == genuine->epoch && applied == 4;
    o.detail = "console signs for epoch " + std::to_string(epoch) + " (firmware's " + std::to_string(genuine->epoch) +
               ", forged " + std::to_string(genuine->epoch + 1) + "), " + std::to_string(applied) +
               "/4 writes accepted under forged sessions";
    return o;
}

CanFrame estop_frame(uint8_t counter) {
    CanFrame f;
    f.id = can::can_id::Estop;
    f.dlc = 2;
    can::e2e_protect(f, counter);
    return f;
}

// Item 3: after each genuine ESTOP the attacker sends one with the counter + 2.
AttackOutcome estop_block(AttackContext& ctx) {
    AttackOutcome o{"estop-block", "3", false, ""};
    OperatorConsole c(ctx.console, ctx.key);
    const std::optional<can::FirmwareRxErrorsMsg> before = rx_errors(c);
    constexpr int kEstops = 20;
    for (int i = 0; i < kEstops; ++i) {
        ctx.console.send(estop_frame(static_cast<uint8_t>(i)));
        ctx.attacker.send(estop_frame(static_cast<uint8_t>(i + 2)));
        std::this_thread::sleep_for(30ms);
    }
    std::this_thread::sleep_for(200ms);
    const std::optional<can::FirmwareRxErrorsMsg> after = rx_errors(c);
    // ESTOP latches: a status saying so within the reply time (older statuses may be queued).
    std::optional<Mode> mode;
    c.pump(kReplyMs, [&](const can::RxResult& r) {
        can::FirmwareStatusMsg s;
        if (r.read(s)) mode = s.mode;
        return mode == Mode::Estop;
    });
    if (!before || !after) return failed(o, "no FirmwareRxErrors");
    const int refused = (after->skipped_counter - before->skipped_counter) +
                        (after->repeated_counter - before->repeated_counter);
    o.defended = refused == 0 && mode == Mode::Estop;
    o.detail = std::to_string(kEstops) + " genuine ESTOPs, each followed by the attacker's counter + 2: " +
               std::to_string(refused) + " ESTOP frames refused on their counter; mode " +
               (mode == Mode::Estop ? "ESTOP" : "not ESTOP");
    return o;
}

}  // namespace

const std::vector<std::pair<std::string, Attack>>& bus_attacks() {
    static const std::vector<std::pair<std::string, Attack>> attacks = {
        {"forge-session", forge_session}, {"inject-before-tag", inject_before_tag},
        {"read-flood", read_flood},       {"guess-tags", guess_tags},
        {"forge-voltage", forge_voltage}, {"forge-leader", forge_leader},
        {"estop-block", estop_block},
    };
    return attacks;
}

}  // namespace mht::hostcan
