// A model of the K64F FTFE flash controller (K64 RM ch. 29) over the 20 KiB storage window
// 0xFB000..0xFFFFF, as the Port of hal/k64f/ftfe_sequence.hpp, so the board's command sequence
// runs on the host. What it models:
//   - FSTAT: writing 1 to CCIF launches the command in FCCOB0..B, unless ACCERR or FPVIOL is
//     still set (then the launch is ignored, RM 29.4.10.1); CCIF reads 0 while the command
//     runs and 1 once it is done; ACCERR, FPVIOL and RDCOLERR are sticky and cleared by
//     writing 1; MGSTAT0 is the last command's verify result (cleared at launch).
//   - FCCOB writes are ignored while a command runs.
//   - Erase Flash Sector (0x09): sector-aligned address in the window -> the sector 0xFF.
//     (The RM accepts any 128-bit aligned address inside the sector; the model is stricter so
//     a driver that computes a wrong address inside the sector fails.)
//   - Program Phrase (0x07): 8-byte aligned address in the window; AND-programs the bytes in
//     the RM's order: FCCOB7..4 = bytes 0..3 (address + 0..3), FCCOBB..8 = bytes 4..7.
//   - ACCERR for a misaligned or out-of-window address or an unknown command; FPVIOL for a
//     protected sector; MGSTAT0 on a configured verify failure.
//   - Time: a simulated microsecond clock that advances by poll_us at every FSTAT read (the
//     driver's wait loop), so a command "takes" its duration in polls; a watchdog model that
//     resets the chip when not fed for watchdog_timeout_us (0 = off).
//   - Power cut at a chosen command: a program leaves bytes [0, progress) programmed, an
//     erase (progress >= 1) leaves the sector erased; the command never reports completion
//     (the driver sees ACCERR, standing for "the CPU stopped") and every later command is
//     refused. A reboot is a new FakeFtfe over image().
// What it does not model: the real timing, the flash cache, read collisions other than a
// window read while a command runs (RDCOLERR), bits torn by a cut (host_sim/flash_emulator
// does that for the storage code).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "firmware/storage/flash.hpp"
#include "hal/k64f/ftfe_flash.hpp"
#include "hal/k64f/ftfe_sequence.hpp"
#include "hal/k64f/k64f_registers.hpp"

namespace mht::k64f::test {

inline constexpr uint32_t kNoCommand = 0xFFFFFFFFu;
inline constexpr uint32_t kNever = 0xFFFFFFFFu;  // a command duration: it never completes

struct FtfeLaunch {
    uint8_t command = 0;
    uint32_t address = 0;    // FCCOB1..3
    uint8_t fccob[12] = {};  // FCCOB0..B as written
    uint32_t start_us = 0;
    uint32_t feeds = 0;            // watchdog feeds while it ran
    uint32_t last_feed_us = 0;     // the last feed, relative to start_us (0 when none)
    uint32_t max_feed_gap_us = 0;  // longest time without a feed while it ran
    bool completed = false;
};

class FakeFtfe {
public:
    // Configuration (set before use).
    uint32_t erase_us = 14'000;  // typical sector erase (datasheet)
    uint32_t program_us = 60;    // typical phrase program
    uint32_t poll_us = 10;       // simulated time per FSTAT read
    uint32_t watchdog_timeout_us = 0;
    bool protected_sector[kStorageSectors] = {};
    uint32_t slow_command = kNoCommand;  // index of the launch that takes slow_us instead
    uint32_t slow_us = 0;
    uint32_t verify_fail_command = kNoCommand;  // its completion sets MGSTAT0
    uint32_t error_command = kNoCommand;        // its completion sets error_bits
    uint8_t error_bits = 0;
    uint32_t cut_command = kNoCommand;  // the power cut: at this launch, after cut_progress
    uint32_t cut_progress = 0;

    explicit FakeFtfe(std::vector<uint8_t> image = std::vector<uint8_t>(kWindowBytes, 0xFF),
                      uint32_t start_us = 0)
        : image_(std::move(image)), now_(start_us), last_feed_(start_us) {
        image_.resize(kWindowBytes, 0xFF);
    }

    storage::FlashDevice device() { return ftfe_device(this); }

    // Sets error bits as a previous command (or a debugger) might have left them.
    void set_stale_status(uint8_t bits) { fstat_ = static_cast<uint8_t>(fstat_ | bits); }

    // ---- Port (hal/k64f/ftfe_sequence.hpp) ----
    uint8_t fstat() {
        ++fstat_reads_;
        now_ += poll_us;
        if (running_) {
            const uint32_t elapsed = now_ - current().start_us;
            if (duration_ != kNever && elapsed >= duration_) complete();
        }
        if (watchdog_timeout_us != 0 && !reset_ && now_ - last_feed_ > watchdog_timeout_us) {
            // The chip resets: the command is abandoned and nothing runs any more. CCIF reads
            // 1 only so the test's call returns.
            reset_ = true;
            reset_at_ = now_;
            running_ = false;
            power_lost_ = true;
            fstat_ = static_cast<uint8_t>(fstat_ | kFstatCcif | kFstatAccerr);
        }
        if (running_ && now_ - current().start_us > kGiveUpUs) {  // a test bug, not the driver
            gave_up_ = true;
            running_ = false;
            fstat_ = static_cast<uint8_t>(fstat_ | kFstatCcif | kFstatAccerr);
        }
        return fstat_;
    }

    void write_fstat(uint8_t v) {
        fstat_writes_.push_back(v);
        fstat_ =
            static_cast<uint8_t>(fstat_ & ~(v & (kFstatAccerr | kFstatFpviol | kFstatRdcolerr)));
        if ((v & kFstatCcif) == 0 || (fstat_ & kFstatCcif) == 0) return;
        if ((fstat_ & (kFstatAccerr | kFstatFpviol)) != 0) {
            ++ignored_launches_;
            return;
        }
        launch();
    }

    void write_fccob(uint8_t index, uint8_t v) {
        if ((fstat_ & kFstatCcif) == 0 || index >= 12) {
            ++ignored_fccob_writes_;
            return;
        }
        fccob_[index] = v;
    }

    uint8_t window_byte(uint32_t offset) {
        ++window_reads_;
        if (offset >= kWindowBytes) {
            ++bad_window_reads_;
            return 0;
        }
        if (running_) {
            fstat_ = static_cast<uint8_t>(fstat_ | kFstatRdcolerr);
            return 0x5A;  // the data of a colliding read is not valid
        }
        return image_[offset];
    }

    uint32_t now_us() const { return now_; }

    void feed_watchdog() {
        ++feeds_;
        if (running_) {
            FtfeLaunch& l = current();
            ++l.feeds;
            note_gap(l);
            l.last_feed_us = now_ - l.start_us;
        }
        last_feed_ = now_;
    }

    void invalidate_cache() { ++cache_invalidations_; }

    // ---- Observation ----
    const std::vector<uint8_t>& image() const { return image_; }
    std::vector<uint8_t>& image() { return image_; }
    const std::vector<FtfeLaunch>& launches() const { return launches_; }
    const std::vector<uint8_t>& fstat_writes() const { return fstat_writes_; }
    uint8_t status() const { return fstat_; }
    uint32_t feeds() const { return feeds_; }
    uint32_t cache_invalidations() const { return cache_invalidations_; }
    uint32_t ignored_launches() const { return ignored_launches_; }
    uint32_t ignored_fccob_writes() const { return ignored_fccob_writes_; }
    uint32_t bad_window_reads() const { return bad_window_reads_; }
    bool power_lost() const { return power_lost_; }
    bool watchdog_reset() const { return reset_; }
    uint32_t reset_at_us() const { return reset_at_; }
    bool gave_up() const { return gave_up_; }
    bool running() const { return running_; }

private:
    static constexpr uint32_t kGiveUpUs = 10'000'000;

    FtfeLaunch& current() { return launches_.back(); }

    // The time since the command's last feed (or its start) becomes a candidate gap.
    void note_gap(FtfeLaunch& l) const {
        const uint32_t since = (now_ - l.start_us) - l.last_feed_us;
        if (since > l.max_feed_gap_us) l.max_feed_gap_us = since;
    }

    void launch() {
        const auto index = static_cast<uint32_t>(launches_.size());
        FtfeLaunch l;
        l.command = fccob_[0];
        l.address = (uint32_t{fccob_[1]} << 16) | (uint32_t{fccob_[2]} << 8) | fccob_[3];
        for (int i = 0; i < 12; ++i) l.fccob[i] = fccob_[i];
        l.start_us = now_;
        launches_.push_back(l);
        fstat_ = static_cast<uint8_t>(fstat_ & ~kFstatMgstat0);
        if (power_lost_) {
            fstat_ = static_cast<uint8_t>(fstat_ | kFstatAccerr);
            return;
        }
        const bool erase = l.command == kFtfeCmdEraseSector;
        const bool program = l.command == kFtfeCmdProgramPhrase;
        const uint32_t alignment = erase ? storage::kSectorBytes : storage::kPhraseBytes;
        if ((!erase && !program) || l.address < kStorageBase ||
            l.address >= kStorageBase + kWindowBytes || l.address % alignment != 0) {
            fstat_ = static_cast<uint8_t>(fstat_ | kFstatAccerr);
            return;
        }
        if (protected_sector[(l.address - kStorageBase) / storage::kSectorBytes]) {
            fstat_ = static_cast<uint8_t>(fstat_ | kFstatFpviol);
            return;
        }
        if (index == cut_command) {
            apply(cut_progress);
            power_lost_ = true;
            fstat_ = static_cast<uint8_t>(fstat_ | kFstatAccerr);
            return;
        }
        running_ = true;
        fstat_ = static_cast<uint8_t>(fstat_ & ~kFstatCcif);
        duration_ = index == slow_command ? slow_us : (erase ? erase_us : program_us);
    }

    // The command's effect on the cells; a program's first `bytes` bytes (8 = all).
    void apply(uint32_t bytes) {
        const FtfeLaunch& l = current();
        const uint32_t offset = l.address - kStorageBase;
        if (l.command == kFtfeCmdEraseSector) {
            if (bytes == 0) return;
            for (uint32_t i = 0; i < storage::kSectorBytes; ++i) image_[offset + i] = 0xFF;
            return;
        }
        // Address order: FCCOB7, 6, 5, 4, B, A, 9, 8.
        static constexpr int kOrder[storage::kPhraseBytes] = {7, 6, 5, 4, 11, 10, 9, 8};
        for (uint32_t i = 0; i < bytes && i < storage::kPhraseBytes; ++i) {
            image_[offset + i] = static_cast<uint8_t>(image_[offset + i] & l.fccob[kOrder[i]]);
        }
    }

    void complete() {
        FtfeLaunch& l = current();
        note_gap(l);
        apply(storage::kPhraseBytes);
        l.completed = true;
        const auto index = static_cast<uint32_t>(launches_.size() - 1);
        if (index == verify_fail_command) fstat_ = static_cast<uint8_t>(fstat_ | kFstatMgstat0);
        if (index == error_command) fstat_ = static_cast<uint8_t>(fstat_ | error_bits);
        fstat_ = static_cast<uint8_t>(fstat_ | kFstatCcif);
        running_ = false;
    }

    std::vector<uint8_t> image_;
    uint8_t fstat_ = kFstatCcif;
    uint8_t fccob_[12] = {};
    bool running_ = false;
    uint32_t duration_ = 0;
    uint32_t now_;
    uint32_t last_feed_;
    std::vector<FtfeLaunch> launches_;
    std::vector<uint8_t> fstat_writes_;
    uint32_t fstat_reads_ = 0;
    uint32_t window_reads_ = 0;
    uint32_t bad_window_reads_ = 0;
    uint32_t feeds_ = 0;
    uint32_t cache_invalidations_ = 0;
    uint32_t ignored_launches_ = 0;
    uint32_t ignored_fccob_writes_ = 0;
    bool power_lost_ = false;
    bool reset_ = false;
    uint32_t reset_at_ = 0;
    bool gave_up_ = false;
};

}  // namespace mht::k64f::test
