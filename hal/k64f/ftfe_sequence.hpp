// The FTFE command sequence (K64 RM ch. 29.4.10), apart from the registers it drives, so the
// host can run it against a model of the controller (tests/hal/k64f/ftfe_fake.hpp) and the board
// against the real one (ftfe_flash.cpp binds it to k64f_registers.hpp). Header-only: on the
// target everything inlines into the three FlashDevice functions as before.
//
// Sequence: wait until no command runs (CCIF = 1), clear the sticky ACCERR/FPVIOL/RDCOLERR
// errors by writing 1 to them (the FTFE refuses to launch while ACCERR or FPVIOL is set),
// load FCCOB0 (command), FCCOB1..3 (24-bit address, big-endian) and the command's data,
// launch by writing CCIF = 1, wait for CCIF = 1, invalidate the flash cache, then read the
// result: ACCERR (bad address/alignment/command), FPVIOL (protected region), MGSTAT0 (the
// command's own verify failed), RDCOLERR (a read hit the block while it ran).
//
// Watchdog: the wait for CCIF feeds it, but only for kCommandBudgetUs per command (the reason
// is in ftfe_flash.cpp): a controller that never completes makes the loop spin unfed and the
// watchdog resets the board.
//
// A Port provides (all may be static; the sequence calls them through an object):
//   uint8_t fstat();                          read FSTAT
//   void write_fstat(uint8_t v);              write FSTAT (1 bits launch / clear, 0 bits no effect)
//   void write_fccob(uint8_t index, uint8_t v);  write FCCOB<index>, index 0x0..0xB
//   uint8_t window_byte(uint32_t offset);     read the storage window at kStorageBase + offset
//   uint32_t now_us();                        free-running microseconds (wraps modulo 2^32)
//   void feed_watchdog();
//   void invalidate_cache();                  FMC cache and prefetch buffers
// Nothing here includes a host header or allocates.
#pragma once

#include <cstdint>

#include "firmware/storage/flash.hpp"
#include "hal/k64f/ftfe_flash.hpp"
#include "hal/k64f/k64f_registers.hpp"

namespace mht::k64f {

inline constexpr uint32_t kWindowBytes = kStorageSectors * storage::kSectorBytes;
// Twice the datasheet's worst-case sector erase (~115 ms).
inline constexpr uint32_t kCommandBudgetUs = 250'000;
inline constexpr uint8_t kFstatErrors =
    static_cast<uint8_t>(kFstatAccerr | kFstatFpviol | kFstatMgstat0 | kFstatRdcolerr);

namespace ftfe_detail {

template <typename Port>
void set_address(Port& port, uint32_t flash_address) {
    port.write_fccob(0x1, static_cast<uint8_t>(flash_address >> 16));
    port.write_fccob(0x2, static_cast<uint8_t>(flash_address >> 8));
    port.write_fccob(0x3, static_cast<uint8_t>(flash_address));
}

// Called with no command running (every command here completes before returning, but a
// debugger may have left one): wait for it, then clear the sticky errors.
template <typename Port>
void prepare(Port& port) {
    while ((port.fstat() & kFstatCcif) == 0) {
    }
    port.write_fstat(static_cast<uint8_t>(kFstatAccerr | kFstatFpviol | kFstatRdcolerr));
}

// FCCOB0..B loaded by the caller; launches, waits and maps the status.
template <typename Port>
storage::FlashResult launch_and_wait(Port& port) {
    port.write_fstat(
        kFstatCcif);  // launch (write 1 to CCIF; the other bits written 0 are unchanged)
    const uint32_t start = port.now_us();
    while ((port.fstat() & kFstatCcif) == 0) {
        if (port.now_us() - start < kCommandBudgetUs) port.feed_watchdog();
    }
    port.invalidate_cache();
    if ((port.fstat() & kFstatErrors) != 0) return storage::FlashResult::DeviceError;
    return storage::FlashResult::Ok;
}

}  // namespace ftfe_detail

template <typename Port>
storage::FlashResult ftfe_erase_sector(Port& port, uint32_t sector) {
    if (sector >= kStorageSectors) return storage::FlashResult::OutOfRange;
    ftfe_detail::prepare(port);
    port.write_fccob(0x0, kFtfeCmdEraseSector);
    ftfe_detail::set_address(port, kStorageBase + sector * storage::kSectorBytes);
    return ftfe_detail::launch_and_wait(port);
}

template <typename Port>
storage::FlashResult ftfe_program_phrase(Port& port, uint32_t address, const uint8_t* phrase) {
    if (address >= kWindowBytes || kWindowBytes - address < storage::kPhraseBytes) {
        return storage::FlashResult::OutOfRange;
    }
    if (address % storage::kPhraseBytes != 0) return storage::FlashResult::Misaligned;
    // A phrase may be programmed once per erase (the FTFE does not refuse a second program,
    // but it over-stresses the cells and can only clear bits): refuse one that is not blank,
    // as the host emulator does. A phrase programmed to all 0xFF passes, which is harmless.
    for (uint32_t i = 0; i < storage::kPhraseBytes; ++i) {
        if (port.window_byte(address + i) != storage::kErasedByte) {
            return storage::FlashResult::NotErased;
        }
    }
    ftfe_detail::prepare(port);
    port.write_fccob(0x0, kFtfeCmdProgramPhrase);
    ftfe_detail::set_address(port, kStorageBase + address);
    // Byte k of the phrase goes to flash address + k: FCCOB7..4 hold bytes 0..3 and
    // FCCOBB..8 bytes 4..7 (RM Program Phrase; the FCCOB words are big-endian).
    port.write_fccob(0x7, phrase[0]);
    port.write_fccob(0x6, phrase[1]);
    port.write_fccob(0x5, phrase[2]);
    port.write_fccob(0x4, phrase[3]);
    port.write_fccob(0xB, phrase[4]);
    port.write_fccob(0xA, phrase[5]);
    port.write_fccob(0x9, phrase[6]);
    port.write_fccob(0x8, phrase[7]);
    return ftfe_detail::launch_and_wait(port);
}

template <typename Port>
storage::FlashResult ftfe_read(Port& port, uint32_t address, uint8_t* out, uint32_t n) {
    if (address > kWindowBytes || kWindowBytes - address < n) {
        return storage::FlashResult::OutOfRange;
    }
    for (uint32_t i = 0; i < n; ++i) out[i] = port.window_byte(address + i);
    return storage::FlashResult::Ok;
}

// The FlashDevice over a Port; `port` must outlive the device (its context).
template <typename Port>
storage::FlashDevice ftfe_device(Port* port) {
    struct Thunks {
        static storage::FlashResult erase(void* context, uint32_t sector) {
            return ftfe_erase_sector(*static_cast<Port*>(context), sector);
        }
        static storage::FlashResult program(void* context, uint32_t address,
                                            const uint8_t* phrase) {
            return ftfe_program_phrase(*static_cast<Port*>(context), address, phrase);
        }
        static storage::FlashResult read(void* context, uint32_t address, uint8_t* out,
                                         uint32_t n) {
            return ftfe_read(*static_cast<Port*>(context), address, out, n);
        }
    };
    return storage::FlashDevice{port, &Thunks::erase, &Thunks::program, &Thunks::read};
}

}  // namespace mht::k64f
