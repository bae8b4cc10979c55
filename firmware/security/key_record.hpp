// The robot's command key in flash, and how it gets there.
//
// Storage: one committed record (firmware/storage/record.hpp: its own CRC-32 and commit
// phrase) in a sector of its own next to the two parameter banks, magic kKeyMagic, payload
//   key 16 bytes | fingerprint u32 LE (key_fingerprint(): a check value that names the key
//   without revealing it, shown by the provisioning tool and compared after the write).
// It is written once, so it is not double-banked: a write torn by a power cut leaves no valid
// key (KeyStatus::Corrupt), which counts as "no key" and may be provisioned again.
//
// Provisioning (the rule provision_key() enforces):
//   - key sector blank (never provisioned): a key may be written (first provisioning);
//   - a valid key, or a record that is there but not valid (torn write, changed cells):
//     refused unless the physical condition holds - on the board the PROVISION strap (SW2
//     held at reset, read once, so it cannot be asserted over the bus), or a debugger on SWD,
//     which can rewrite flash anyway. A corrupt record counts as absent only with the strap:
//     otherwise whoever could corrupt it (a glitch, a torn rotation) could install a key;
//   - at most one write per boot (KeyProvisioning): a strapped boot installs one key, and a
//     bus attacker cannot replace it later in the same boot.
// An all-zero or all-0xFF key is refused (an unwritten buffer, not a secret), and so is the
// public development key (host_sim/can/command_key.hpp) on a board that says so
// (ProvisioningCondition::refuse_development_key: the K64F); boot_command_auth() also leaves
// the gate unkeyed when such a board finds it in flash.
// The key travels over CAN only in provisioning, in three KeyProvision frames assembled by
// KeyProvisioning (key_provisioning.hpp); rotation is a new key with the strap set.
#pragma once

#include <cstdint>

#include "firmware/security/siphash.hpp"
#include "firmware/storage/flash.hpp"

namespace mht::security {

inline constexpr uint32_t kKeyMagic = 0x4B52484Du;  // "MHRK" little-endian
inline constexpr uint16_t kKeyFormatVersion = 1;
inline constexpr uint32_t kKeyPayloadBytes = kSipHashKeyBytes + 4;

// Low 32 bits of SipHash-2-4(key, "K").
uint32_t key_fingerprint(const SipHashKey& key);

// key_fingerprint() of the public development key "mht-dev-key-sim!"
// (tests/firmware/security/key_record_test.cpp checks it against host_sim's kDevelopmentKey).
inline constexpr uint32_t kDevelopmentKeyFingerprint = 0x5C1100B3u;

enum class KeyStatus : uint8_t {
    Present = 0,
    Absent = 1,   // sector blank: never provisioned
    Corrupt = 2,  // something there, but not a committed record with a right CRC/fingerprint
};

KeyStatus load_key(const storage::FlashDevice& flash, uint32_t sector, SipHashKey& key);

struct ProvisioningCondition {
    bool physical_override = false;  // PROVISION strap set at reset (or a debugger attached)
    bool refuse_development_key = false;  // a real robot: never keyed with the public key
};

enum class ProvisionResult : uint8_t {
    Written = 0,
    RefusedKeyPresent = 1,  // a valid key is there and the physical condition does not hold
    RefusedWeakKey = 2,     // all 0x00 or all 0xFF
    FlashError = 3,
    RefusedCorruptKey = 4,      // a record is there but not valid, and no strap
    RefusedDevelopmentKey = 5,  // the public development key, on a board that refuses it
    RefusedOncePerBoot = 6,     // a key was already written this boot (KeyProvisioning)
};

ProvisionResult provision_key(const storage::FlashDevice& flash, uint32_t sector,
                              const SipHashKey& key, ProvisioningCondition condition);

}  // namespace mht::security
