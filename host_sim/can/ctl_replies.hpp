// mht_ctl's answers to the user when a command cannot be carried out: bad input (exit 2), no
// reply from the firmware or no session to sign with (exit 1). Shared by its command files.
#pragma once

#include <iostream>
#include <string>

namespace mht::ctl {

inline constexpr int kReplyTimeoutMs = 1500;

inline int bad_input(const std::string& m) {
    std::cerr << "mht_ctl: " << m << "\n";
    return 2;
}
inline int no_answer(const std::string& what) {
    std::cerr << "mht_ctl: no " << what << " from the firmware within " << kReplyTimeoutMs << " ms\n";
    return 1;
}

inline int unsigned_command() {
    std::cerr << "mht_ctl: no FirmwareAuthSession from the firmware: cannot sign the command\n";
    return 1;
}

}  // namespace mht::ctl
