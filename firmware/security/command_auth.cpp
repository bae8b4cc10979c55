#include "firmware/security/command_auth.hpp"

#include "firmware/can/message_table.hpp"

namespace mht::security {

namespace {

uint16_t get_u16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }
uint32_t get_u32(const uint8_t* p) {
    return uint32_t{p[0]} | (uint32_t{p[1]} << 8) | (uint32_t{p[2]} << 16) | (uint32_t{p[3]} << 24);
}
void put_u16(uint8_t* p, uint32_t v) {
    p[0] = static_cast<uint8_t>(v);
    p[1] = static_cast<uint8_t>(v >> 8);
}
void put_u32(uint8_t* p, uint32_t v) {
    for (unsigned i = 0; i < 4; ++i) p[i] = static_cast<uint8_t>(v >> (8u * i));
}

CommandMacInput mac_input(uint32_t epoch, const can::CanFrame& command, uint32_t counter) {
    CommandMacInput in;
    in.epoch = epoch;
    in.can_id = command.id;
    in.dlc = command.dlc;
    in.data = command.data;
    in.counter = counter;
    return in;
}

// The full counter from its 16 wire bits: the value nearest the last accepted one (a replay
// of an older counter lands below it, a fresh one above).
uint32_t rebuild_counter(uint32_t last, uint16_t wire) {
    const auto delta = static_cast<int16_t>(static_cast<uint16_t>(wire - static_cast<uint16_t>(last)));
    return last + static_cast<uint32_t>(static_cast<int32_t>(delta));
}

}  // namespace

bool requires_authentication(uint32_t can_id) {
    const int i = can::find_message(can_id);
    return i >= 0 && can::kMessages[i].authenticated;
}

void CommandAuthenticator::set_key(const SipHashKey& key, uint32_t epoch) {
    key_ = key;
    has_key_ = true;
    epoch_ = epoch;
    last_counter_ = 0;
    for (Held& h : held_) h.used = false;
    for (PendingLow& p : pending_) p.used = false;
}

AuthVerdict CommandAuthenticator::check_freshness(uint32_t counter) {
    if (counter <= last_counter_) {
        ++counts_.replayed;
        return AuthVerdict::Replayed;
    }
    if (counter - last_counter_ > kFreshnessWindow) {
        ++counts_.stale;
        return AuthVerdict::Stale;
    }
    last_counter_ = counter;
    ++counts_.accepted;
    return AuthVerdict::Accepted;
}

AuthVerdict CommandAuthenticator::verify(const can::CanFrame& command, uint32_t counter, uint32_t tag) {
    if (!has_key_) {
        ++counts_.no_key;
        return AuthVerdict::NoKey;
    }
    if (command.dlc > can::kMaxDlc || requires_long_mac(command.id) ||
        !tags_equal(command_mac(key_, mac_input(epoch_, command, counter)), tag)) {
        ++counts_.forged;
        return AuthVerdict::Forged;
    }
    return check_freshness(counter);
}

void CommandAuthenticator::expire(uint32_t now_us) {
    for (Held& h : held_) {
        if (h.used && now_us - h.rx_us > kHoldTimeoutUs) {
            h.used = false;
            ++counts_.untagged;
        }
    }
    for (PendingLow& p : pending_)
        if (p.used && now_us - p.rx_us > kHoldTimeoutUs) p.used = false;
}

void CommandAuthenticator::hold(const can::CanFrame& frame, uint32_t now_us) {
    Held* slot = nullptr;
    for (Held& h : held_) {
        if (!h.used) {
            slot = &h;
            break;
        }
        if (slot == nullptr || h.seq - slot->seq > 0x80000000u) slot = &h;  // the oldest
    }
    if (slot->used) ++counts_.untagged;  // all slots full: the oldest gives way
    *slot = Held{frame, now_us, next_seq_++, true};
}

void CommandAuthenticator::count_failures(uint32_t n, uint32_t now_us) {
    if (now_us - failure_window_start_us_ > kFailureWindowUs) {
        failure_window_start_us_ = now_us;
        failures_ = 0;
    }
    failures_ += n;
    if (failures_ >= kMaxFailures) {
        locked_ = true;
        locked_since_us_ = now_us;
        ++counts_.lockouts;
        failures_ = 0;
        failure_window_start_us_ = now_us;
    }
}

GateResult CommandAuthenticator::on_tag(uint16_t id, uint16_t counter_low, const uint64_t* macs, int n,
                                        bool long_mac, can::CanFrame& released, uint32_t now_us) {
    if (locked(now_us)) {
        ++counts_.throttled;
        return GateResult::Rejected;
    }
    locked_ = false;
    if (!has_key_) {
        ++counts_.no_key;
        return GateResult::Rejected;
    }
    const uint32_t counter = rebuild_counter(last_counter_, counter_low);
    // Every held command of the named ID, newest first (the genuine one is usually the last).
    Held* candidates[kHeldSlots];
    uint32_t tried = 0;
    for (Held& h : held_) {
        if (!h.used || h.frame.id != id) continue;
        uint32_t at = tried++;
        for (; at > 0 && h.seq - candidates[at - 1]->seq < 0x80000000u; --at) candidates[at] = candidates[at - 1];
        candidates[at] = &h;
    }
    Held* match = nullptr;
    for (uint32_t i = 0; i < tried && match == nullptr; ++i) {
        const uint64_t expected = command_mac64(key_, mac_input(epoch_, candidates[i]->frame, counter));
        for (int k = 0; k < n && match == nullptr; ++k) {
            const bool ok = long_mac ? tags_equal64(expected, macs[k])
                                     : tags_equal(static_cast<uint32_t>(expected), static_cast<uint32_t>(macs[k]));
            if (ok && candidates[i]->frame.dlc <= can::kMaxDlc) match = candidates[i];
        }
    }
    tried *= static_cast<uint32_t>(n);  // MACs compared
    if (tried == 0) {
        ++counts_.orphan_tag;
        return GateResult::Rejected;
    }
    if (match == nullptr) {
        ++counts_.forged;
        count_failures(tried, now_us);
        return GateResult::Rejected;
    }
    match->used = false;  // one tag, one verdict: a second tag for it is an orphan
    if (check_freshness(counter) != AuthVerdict::Accepted) return GateResult::Rejected;
    released = match->frame;
    return GateResult::Released;
}

GateResult CommandAuthenticator::on_frame(const can::CanFrame& frame, can::CanFrame& released, uint32_t now_us) {
    if (frame.id == kEstopId) {
        ++counts_.estop;
        return GateResult::Estop;
    }
    expire(now_us);
    if (requires_authentication(frame.id)) {
        hold(frame, now_us);
        return GateResult::Held;
    }
    if (frame.id != kAuthTagId && frame.id != kAuthTagExtId) return GateResult::PassThrough;
    if (frame.dlc != 8) {
        ++counts_.malformed_tag;
        return GateResult::Rejected;
    }
    const uint16_t id = get_u16(&frame.data[0]);
    const uint16_t counter_low = get_u16(&frame.data[2]);
    const uint32_t mac_part = get_u32(&frame.data[4]);
    if (frame.id == kAuthTagId) {
        if (!requires_long_mac(id)) {
            const uint64_t mac = mac_part;
            return on_tag(id, counter_low, &mac, 1, false, released, now_us);
        }
        PendingLow* slot = &pending_[0];  // a free one, else the oldest
        for (PendingLow& p : pending_) {
            if (!p.used) {
                slot = &p;
                break;
            }
            if (slot->used && p.rx_us - slot->rx_us > 0x80000000u) slot = &p;
        }
        *slot = PendingLow{id, counter_low, mac_part, now_us, true};
        return GateResult::Held;  // the extension carries the verdict
    }
    uint64_t macs[kHeldSlots];
    int n = 0;
    for (PendingLow& p : pending_) {
        if (!p.used || p.id != id || p.counter != counter_low) continue;
        macs[n++] = (uint64_t{mac_part} << 32) | p.mac_low;
        p.used = false;
    }
    if (n == 0) {
        ++counts_.orphan_tag;
        return GateResult::Rejected;
    }
    return on_tag(id, counter_low, macs, n, true, released, now_us);
}

int make_auth_tags(const SipHashKey& key, uint32_t epoch, const can::CanFrame& command, uint32_t counter,
                   can::CanFrame (&tags)[2]) {
    const uint64_t mac = command_mac64(key, mac_input(epoch, command, counter));
    for (int i = 0; i < 2; ++i) {
        tags[i] = can::CanFrame{};
        tags[i].id = i == 0 ? kAuthTagId : kAuthTagExtId;
        tags[i].dlc = 8;
        put_u16(&tags[i].data[0], command.id);
        put_u16(&tags[i].data[2], counter);
        put_u32(&tags[i].data[4], static_cast<uint32_t>(mac >> (32 * i)));
    }
    return requires_long_mac(command.id) ? 2 : 1;
}

can::CanFrame make_auth_tag(const SipHashKey& key, uint32_t epoch, const can::CanFrame& command,
                            uint32_t counter) {
    can::CanFrame tags[2];
    make_auth_tags(key, epoch, command, counter, tags);
    return tags[0];
}

}  // namespace mht::security
