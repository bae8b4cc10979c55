// The PROVISION strap on the FRDM-K64F: SW2 (PTC6, active low) held while the board comes out
// of reset. Read once, at boot, so it cannot be asserted over the bus; it allows one key to be
// provisioned over a present or corrupt one (firmware/security/key_record.hpp). PTC6 gets
// its internal pull-up, so an open pin reads "not set".
#pragma once

namespace mht::k64f {

bool provision_strap_set();

}  // namespace mht::k64f
