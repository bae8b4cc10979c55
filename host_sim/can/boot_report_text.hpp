// FirmwareBootReport (0x408, every 1 s from a board with flash) as one readable line for the
// operator (`mht_ctl boot`): how the last boot began and which command key the robot runs
// with, e.g.
//   last reset: hard fault at pc 0x012345 | key: present, fingerprint 0x1A2B3C4D | provision strap: set
// The fingerprint is the one `mht_ctl --key FILE key` prints for the key file, so an operator
// can check the robot holds the key they provisioned without the key being sent.
#pragma once

#include <string>

#include "firmware/can/can_catalogue.hpp"

namespace mht::hostcan {

const char* reset_reason_text(can::ResetReason r);
const char* key_state_text(can::KeyState s);
std::string boot_report_line(const can::FirmwareBootReportMsg& m);

}  // namespace mht::hostcan
