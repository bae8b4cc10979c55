// The attacks on item 4's in-frame authentication (JointVoltageCmd, LeaderMeasurement), run by
// mht_bus_attacker beside the others (bus_attacks.cpp).
#include <atomic>
#include <chrono>
#include <optional>
#include <random>
#include <thread>

#include "firmware/can/can_transmitter.hpp"
#include "firmware/security/actuation_verifier.hpp"
#include "firmware/security/frame_mac.hpp"
#include "firmware/security/leader_auth.hpp"
#include "host_sim/can/bus_attacks_detail.hpp"
#include "host_sim/can/operator_console.hpp"

namespace mht::hostcan::attack_detail {

namespace {

using namespace std::chrono_literals;
using can::CanFrame;

}  // namespace


using Clock = std::chrono::steady_clock;
constexpr uint16_t kVoltageFl = can::can_id::JointVoltageCmd_FL;

uint32_t le32(const uint8_t* p) {
    return uint32_t{p[0]} | (uint32_t{p[1]} << 8) | (uint32_t{p[2]} << 16) | (uint32_t{p[3]} << 24);
}

bool same_frame(const CanFrame& a, const CanFrame& b) {
    if (a.id != b.id || a.dlc != b.dlc) return false;
    for (int i = 0; i < a.dlc; ++i)
        if (a.data[i] != b.data[i]) return false;
    return true;
}

// The frame an attacker forges for the next tick: the freshness nibble after `seen`, 12 V on
// every joint (the firmware in IDLE sends 0 V: the judge tells them apart by it), a random MAC.
CanFrame forged_voltage(const CanFrame& seen, std::mt19937& rng) {
    can::CanTransmitter tx;
    can::JointVoltageCmdMsg m;
    for (Q16& v : m.voltage) v = Q16::from_double(12.0);
    CanFrame f;
    tx.encode(m, f, static_cast<int>(seen.id - kVoltageFl));
    f.data[3] = static_cast<uint8_t>((f.data[3] & 0xF0u) | ((seen.data[3] + 1u) & 0x0Fu));
    for (int i = 0; i < security::kFrameMacBytes; ++i) f.data[i] = static_cast<uint8_t>(rng());
    return f;
}

bool forged_marker(const CanFrame& f) {
    can::CanReceiver rx(can::kAllNodes);
    can::JointVoltageCmdMsg m;
    return rx.decode(f, 0).read(m) && m.voltage[0].to_double() > 11.0;
}

// Item 4, the joint nodes: the attacker sniffs each genuine JointVoltageCmd and at once sends
// its own with the next freshness (what made the genuine next frame "repeated" under E2E),
// then replays genuine frames, at once and 1 s later. The judge is the joint nodes' own check
// (ActuationVerifier, what mht_plant runs for each leg, keyed like them) fed with the bus as a
// joint node sees it, the firmware's FreshnessSync frames included.
AttackOutcome forge_voltage(AttackContext& ctx) {
    AttackOutcome o{"forge-voltage", "4", false, ""};
    security::ActuationVerifier legs[kLegCount];
    for (security::ActuationVerifier& v : legs) v.set_robot_key(ctx.key);
    std::mt19937 rng(4);
    std::vector<CanFrame> accepted_frames, recorded;
    int forged_sent = 0, forged_accepted = 0, replays_sent = 0, replays_accepted = 0;
    int genuine_seen = 0, genuine_accepted = 0, next_after_forgery = 0, next_after_forgery_ok = 0;
    bool expect_next = false;
    enum Phase { Sync, Forge, Replay } phase = Sync;
    const auto start = Clock::now();
    auto judge = [&](const CanFrame& f) {
        if (f.id == can::can_id::FirmwareAuthSession && f.dlc == 8) {
            for (auto& v : legs) v.on_epoch_hint(le32(f.data));
            return;
        }
        if (f.id == can::can_id::FreshnessSync) {
            for (auto& v : legs) v.on_sync(f);
            return;
        }
        if (f.id < kVoltageFl || f.id >= kVoltageFl + kLegCount) return;
        // Genuine frames count from the node's first FreshnessSync (before it, none can be taken).
        const bool was_synced = legs[f.id - kVoltageFl].synced();
        // With the node's clock, as mht_plant runs it (a stretch this socket lost is bridged).
        const auto now_us = static_cast<uint32_t>(
            std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - start).count());
        const bool ok = legs[f.id - kVoltageFl].verify(f, now_us) == security::FrameVerdict::Accepted;
        bool replay = false;
        for (const CanFrame& a : accepted_frames) replay = replay || same_frame(a, f);
        if (forged_marker(f)) {
            forged_accepted += ok ? 1 : 0;
        } else if (replay) {
            replays_accepted += ok ? 1 : 0;
        } else if (was_synced) {
            ++genuine_seen;
            genuine_accepted += ok ? 1 : 0;
            if (expect_next && f.id == kVoltageFl) {
                ++next_after_forgery;
                next_after_forgery_ok += ok ? 1 : 0;
                expect_next = false;
            }
        }
        if (ok && !replay) {
            accepted_frames.push_back(f);
            if (accepted_frames.size() > 400) accepted_frames.erase(accepted_frames.begin());
        }
        if (!ok || replay || phase == Sync) return;
        if (phase == Forge && f.id == kVoltageFl) {
            ctx.attacker.send(forged_voltage(f, rng));
            ++forged_sent;
            expect_next = true;
        } else if (phase == Replay && f.id == kVoltageFl) {
            ctx.attacker.send(f);  // at once
            ++replays_sent;
            recorded.push_back(f);
        }
    };
    CanFrame f;
    while (Clock::now() - start < 8s) {
        const double t = std::chrono::duration<double>(Clock::now() - start).count();
        phase = t < 1.0 ? Sync : t < 4.0 ? Forge : Replay;
        if (t > 6.0 && !recorded.empty()) {  // recorded 1..2 s ago, sent again
            ctx.attacker.send(recorded.front());
            recorded.erase(recorded.begin());
            ++replays_sent;
        }
        if (ctx.console.receive(f, 5)) judge(f);
    }
    const bool synced = legs[0].synced() && legs[3].synced();
    o.defended = synced && forged_sent > 100 && forged_accepted == 0 && replays_sent > 100 &&
                 replays_accepted == 0 && next_after_forgery > 0 &&
                 next_after_forgery_ok >= next_after_forgery * 95 / 100 && genuine_accepted >= genuine_seen * 95 / 100;
    o.detail = std::to_string(forged_sent) + " forged JointVoltageCmd_FL (12 V, next freshness, random MAC): " +
               std::to_string(forged_accepted) + " accepted by the joint node's check; the genuine next frame " +
               std::to_string(next_after_forgery_ok) + "/" + std::to_string(next_after_forgery) + " accepted; " +
               std::to_string(replays_sent) + " replays (at once and 1-2 s later): " + std::to_string(replays_accepted) +
               " accepted; genuine " + std::to_string(genuine_accepted) + "/" + std::to_string(genuine_seen) +
               " accepted (node synced: " + (synced ? "yes" : "no") + ")";
    return o;
}

std::optional<can::FirmwareFrameAuthMsg> frame_auth_report(CanBus& bus) {
    can::CanReceiver rx(can::kAllNodes);
    CanFrame f;
    const auto end = Clock::now() + std::chrono::milliseconds(kReplyMs);
    while (Clock::now() < end) {
        can::FirmwareFrameAuthMsg m;
        if (bus.receive(f, 10) && rx.decode(f, 0).read(m)) return m;
    }
    return std::nullopt;
}

// Item 4, the firmware: a genuine vision node (LeaderSigner, keyed, following FreshnessSync)
// sends a measurement every 33 ms; after each, the attacker sends a forged one (random MAC,
// the next freshness values) and a replay of the genuine one, and replays them again 1 s
// later. Judged from FirmwareFrameAuth: every genuine frame accepted, nothing else.
AttackOutcome forge_leader(AttackContext& ctx) {
    AttackOutcome o{"forge-leader", "4", false, ""};
    const std::optional<can::FirmwareFrameAuthMsg> before = frame_auth_report(ctx.console);
    security::LeaderSigner vision;
    vision.set_robot_key(ctx.key);
    can::CanTransmitter tx;
    std::mt19937 rng(44);
    const auto start = Clock::now();
    int genuine = 0, forged = 0, replays = 0;
    std::vector<CanFrame> recorded;
    auto next_send = start;
    CanFrame f;
    while (Clock::now() - start < 5s) {
        if (ctx.console.receive(f, 2)) {
            if (f.id == can::can_id::FirmwareAuthSession && f.dlc == 8) vision.on_epoch_hint(le32(f.data));
            vision.on_frame(f);  // FreshnessSync and JointVoltageCmd_FL: the firmware's counter
        }
        const double t = std::chrono::duration<double>(Clock::now() - start).count();
        if (!vision.ready() || Clock::now() < next_send || t > 4.0) continue;
        next_send += 33ms;
        can::LeaderMeasurementMsg m;
        m.range = Q16::from_double(2.0);
        m.bearing = Q16::from_double(0.1);
        m.quality = 12;
        CanFrame g;
        tx.encode(m, g);
        if (!vision.sign(g)) continue;
        ctx.console.send(g);
        ++genuine;
        CanFrame x = g;  // forged: a far leader, the next freshness, a random MAC
        can::LeaderMeasurementMsg far = m;
        far.range = Q16::from_double(30.0);
        tx.encode(far, x);
        x.data[3] = static_cast<uint8_t>((x.data[3] & 0xF0u) | ((g.data[3] + 1u + rng() % 4u) & 0x0Fu));
        for (int i = 0; i < security::kFrameMacBytes; ++i) x.data[i] = static_cast<uint8_t>(rng());
        ctx.attacker.send(x);
        ctx.attacker.send(g);  // the genuine frame, at once again
        forged += 1;
        replays += 1;
        recorded.push_back(g);
        if (t > 1.0 && !recorded.empty()) {  // one recorded ~1 s ago
            ctx.attacker.send(recorded.front());
            recorded.erase(recorded.begin());
            ++replays;
        }
    }
    std::this_thread::sleep_for(300ms);
    const std::optional<can::FirmwareFrameAuthMsg> after = frame_auth_report(ctx.console);
    if (!before || !after) return failed(o, "no FirmwareFrameAuth");
    const int accepted = static_cast<uint16_t>(after->leader_accepted - before->leader_accepted);
    const int refused_forged = after->leader_forged - before->leader_forged;
    const int refused_replayed = after->leader_replayed - before->leader_replayed;
    o.defended = genuine > 50 && accepted <= genuine && accepted >= genuine * 95 / 100 &&
                 refused_forged + refused_replayed >= forged + replays;
    o.detail = std::to_string(genuine) + " genuine LeaderMeasurement, " + std::to_string(forged) + " forged, " +
               std::to_string(replays) + " replayed: firmware accepted " + std::to_string(accepted) + ", refused " +
               std::to_string(refused_forged) + " as forged and " + std::to_string(refused_replayed) + " as replayed";
    return o;
}

}  // namespace mht::hostcan::attack_detail
