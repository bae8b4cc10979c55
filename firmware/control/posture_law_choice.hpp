// Which posture laws this build carries. The stacked contact law after Hylos
// (posture_law_contact.hpp) is ~8.5 KB of Q16 code (its damped least-squares solve alone
// 4.6 KB): with it the K64F image is 71.5 KB against its 64 KiB flash budget
// (ctest k64f_image_budget). It is not the default law (README "Posture control": it meets
// none of its terrain bounds yet), so the cross builds leave it out (MHT_CONTACT_POSTURE_LAW=0
// from the top CMakeLists.txt) and refuse posture.law 1 as inconsistent (param_validation.hpp);
// host builds (mht_sim, mht_fw_host, the tests) carry both.
#pragma once

#ifndef MHT_CONTACT_POSTURE_LAW
#define MHT_CONTACT_POSTURE_LAW 1
#endif

namespace mht {

inline constexpr bool kHasContactPostureLaw = MHT_CONTACT_POSTURE_LAW != 0;

}  // namespace mht
