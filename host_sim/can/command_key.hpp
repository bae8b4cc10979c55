// The command key on the host (firmware/security/README.md): the file format every host
// program reads with --key FILE, and the development key they use without one.
//
// Key file: 32 hexadecimal digits (the 16 key bytes, first byte first); blanks, newlines and
// lines starting with '#' are ignored. Anything else, or another number of digits, is refused
// with the file named. The fingerprint (key_fingerprint(), printed by `mht_ctl key`) names a
// key without revealing it.
//
// The development key is public (it is in this file): mht_sim, mht_plant, mht_fw_host and
// mht_ctl use it when no --key is given, so simulated runs and the HIL tests need no set-up.
// A robot is provisioned with its own key (mht_ctl provision), never with this one.
#pragma once

#include <stdexcept>
#include <string>

#include "host_sim/cli/errors.hpp"
#include "firmware/security/siphash.hpp"

namespace mht::hostcan {

// ASCII "mht-dev-key-sim!" - public, for simulation only.
inline constexpr security::SipHashKey kDevelopmentKey{
    {'m', 'h', 't', '-', 'd', 'e', 'v', '-', 'k', 'e', 'y', '-', 's', 'i', 'm', '!'}};

// The epoch the in-process run (mht_sim) uses: one boot, no flash.
inline constexpr uint32_t kInProcessEpoch = 1;

struct KeyFileError : cli::BadInput {
    using cli::BadInput::BadInput;
};

// Throws KeyFileError ("FILE: ...") on a missing file or a malformed key.
security::SipHashKey read_key_file(const std::string& path);
// The key from --key FILE, or the development key when path is empty.
security::SipHashKey key_or_development(const std::string& path);
// 32 lowercase hex digits.
std::string key_hex(const security::SipHashKey& key);

}  // namespace mht::hostcan
