// mht_ctl's answers to the user when a command cannot be carried out: bad input (exit 2), no
// reply from the firmware or no session to sign with (exit 1). Shared by its command files.
#pragma once

#include <iostream>
#include <string>

namespace mht::ctl {

inline constexpr int kReplyTimeoutMs = 1500;
inline constexpr int kParamAttempts = 3;  // param get / set: sends before "no answer"

inline int bad_input(const std::string& m) {
    std::cerr << "mht_ctl: " << m << "\n";
    return 2;
}
inline int no_answer(const std::string& what, int attempts = 1) {
    std::cerr << "mht_ctl: no " << what << " from the firmware within " << kReplyTimeoutMs << " ms";
    if (attempts > 1) std::cerr << " of each of " << attempts << " requests";
    std::cerr << "\n";
    return 1;
}

// refused: sessions came, but none verified with this key (the robot holds another, or none).
inline int unsigned_command(bool refused = false) {
    if (refused) {
        std::cerr << "mht_ctl: the firmware's FirmwareAuthSession does not verify with this key (the robot holds "
                     "another key, or none): cannot sign the command\n";
    } else {
        std::cerr << "mht_ctl: no FirmwareAuthSession from the firmware: cannot sign the command\n";
    }
    return 1;
}

}  // namespace mht::ctl
