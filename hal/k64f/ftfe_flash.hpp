// storage::FlashDevice over the K64F's FTFE: the sectors reserved for the firmware's records
// at the top of program flash block 1 (toolchain/k64f.ld, region FLASH_STORAGE).
//
// Device-relative layout (sector n of the device = address kStorageBase + n * 4 KiB):
//   sector 0  key record            (firmware/security/key_record.hpp)
//   sectors 1, 2  boot epoch log    (firmware/security/boot_epoch.hpp)
//   sectors 3, 4  parameter log     (firmware/params/param_store.hpp; loaded at boot, ParamSave)
//
// Why block 1: the code runs from block 0 (0x00000..0x7FFFF). The FTFE allows reading one
// block while it erases or programs the other, so a command on block 1 runs while the CPU
// keeps fetching from block 0 - no RAM-resident code is needed. A command on block 0 would
// stall or fault the fetches (RDCOLERR), so the driver refuses every address outside the
// window.
#pragma once

#include <cstdint>

#include "firmware/storage/flash.hpp"

namespace mht::k64f {

inline constexpr uint32_t kFlashBlock1Start = 0x80000u;
inline constexpr uint32_t kFlashEnd = 0x100000u;
inline constexpr uint32_t kStorageSectors = 5;
inline constexpr uint32_t kStorageBase = kFlashEnd - kStorageSectors * storage::kSectorBytes;
static_assert(kStorageBase == 0xFB000u, "must match FLASH_STORAGE in toolchain/k64f.ld");
static_assert(kStorageBase >= kFlashBlock1Start, "the storage window must lie in block 1");

inline constexpr uint32_t kKeySector = 0;
inline constexpr uint32_t kEpochSectors[2] = {1, 2};
inline constexpr uint32_t kParamSectors[2] = {3, 4};

// The FTFE device over the window. Each erase or program launches one FTFE command and polls
// CCIF to completion before returning (see ftfe_flash.cpp for the watchdog while it waits).
storage::FlashDevice ftfe_flash_device();

}  // namespace mht::k64f
