#include "firmware/security/key_record.hpp"

#include "firmware/storage/record.hpp"

namespace mht::security {

uint32_t key_fingerprint(const SipHashKey& key) {
    const uint8_t domain[1] = {'K'};
    return static_cast<uint32_t>(siphash24(key, domain, 1));
}

namespace {

uint32_t get_u32(const uint8_t* p) {
    return uint32_t{p[0]} | (uint32_t{p[1]} << 8) | (uint32_t{p[2]} << 16) | (uint32_t{p[3]} << 24);
}

bool weak(const SipHashKey& key) {
    bool zeros = true;
    bool ones = true;
    for (uint8_t b : key.bytes) {
        zeros = zeros && b == 0x00;
        ones = ones && b == 0xFF;
    }
    return zeros || ones;
}

}  // namespace

KeyStatus load_key(const storage::FlashDevice& flash, uint32_t sector, SipHashKey& key) {
    storage::RecordHeader header{};
    uint8_t payload[kKeyPayloadBytes];
    const storage::RecordStatus s = storage::read_record(flash, sector, kKeyMagic, kKeyFormatVersion,
                                                         header, payload, kKeyPayloadBytes);
    if (s == storage::RecordStatus::Blank) return KeyStatus::Absent;
    if (s != storage::RecordStatus::Valid || header.length != kKeyPayloadBytes) {
        return KeyStatus::Corrupt;
    }
    SipHashKey k{};
    for (uint32_t i = 0; i < kSipHashKeyBytes; ++i) k.bytes[i] = payload[i];
    if (key_fingerprint(k) != get_u32(&payload[kSipHashKeyBytes]) || weak(k)) {
        return KeyStatus::Corrupt;
    }
    key = k;
    return KeyStatus::Present;
}

ProvisionResult provision_key(const storage::FlashDevice& flash, uint32_t sector,
                              const SipHashKey& key, ProvisioningCondition condition) {
    if (weak(key)) return ProvisionResult::RefusedWeakKey;
    if (condition.refuse_development_key && key_fingerprint(key) == kDevelopmentKeyFingerprint) {
        return ProvisionResult::RefusedDevelopmentKey;
    }
    SipHashKey existing{};
    const KeyStatus there = load_key(flash, sector, existing);
    if (there != KeyStatus::Absent && !condition.physical_override) {
        return there == KeyStatus::Present ? ProvisionResult::RefusedKeyPresent
                                           : ProvisionResult::RefusedCorruptKey;
    }
    uint8_t payload[kKeyPayloadBytes];
    for (uint32_t i = 0; i < kSipHashKeyBytes; ++i) payload[i] = key.bytes[i];
    const uint32_t fp = key_fingerprint(key);
    for (uint32_t i = 0; i < 4; ++i) payload[kSipHashKeyBytes + i] = static_cast<uint8_t>(fp >> (8u * i));
    storage::RecordHeader header;
    header.magic = kKeyMagic;
    header.sequence = 0;
    header.version = kKeyFormatVersion;
    header.length = static_cast<uint16_t>(kKeyPayloadBytes);
    if (storage::write_record(flash, sector, header, payload) != storage::FlashResult::Ok) {
        return ProvisionResult::FlashError;
    }
    SipHashKey back{};
    return load_key(flash, sector, back) == KeyStatus::Present ? ProvisionResult::Written
                                                               : ProvisionResult::FlashError;
}

}  // namespace mht::security
