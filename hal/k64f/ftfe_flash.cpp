// The FTFE device on the board: the command sequence of ftfe_sequence.hpp (tested on the host
// against tests/hal/k64f/ftfe_fake.hpp) bound to the real registers of k64f_registers.hpp.
//
// Interrupts: the HAL polls everything and enables no interrupt, so nothing can read block 1
// (the window) while a command runs there; only this file reads the window, and only between
// commands. Should an ISR ever touch the window, it must be masked around a command.
//
// Watchdog: it is started at reset with a 100 ms timeout and locked (ALLOWUPDATE = 0,
// watchdog.hpp), so boot-time flash work cannot run before it. An Erase Flash Sector takes
// typically ~14 ms but up to ~115 ms by the K64 datasheet (Program Phrase up to ~150 us);
// the boot epoch erases a bank at every boot and KeyProvision erases the key sector from the
// control loop. So the wait for CCIF feeds the watchdog, but only for kCommandBudgetUs per
// command: a controller that never completes makes the loop spin unfed and the watchdog
// resets the board. A runtime erase (provisioning) stalls the control loop by that time:
// provision with the robot idle.
#include "hal/k64f/ftfe_flash.hpp"

#include "hal/k64f/ftfe_sequence.hpp"
#include "hal/k64f/k64f_registers.hpp"
#include "hal/k64f/pit_timer.hpp"
#include "hal/k64f/watchdog.hpp"

namespace mht::k64f {
namespace {

static_assert(kFlashStorageAddress == kStorageBase, "the register header's window address");

// Stateless: every access goes to the peripheral, so one static instance is the context.
struct RegisterPort {
    static uint8_t fstat() { return ftfe().FSTAT; }
    static void write_fstat(uint8_t v) { ftfe().FSTAT = v; }
    static void write_fccob(uint8_t index, uint8_t v) {
        // FCCOB0..B by number (their addresses are not in number order, k64f_registers.hpp).
        static constexpr volatile uint8_t Ftfe::*kFccob[12] = {
            &Ftfe::FCCOB0, &Ftfe::FCCOB1, &Ftfe::FCCOB2, &Ftfe::FCCOB3,
            &Ftfe::FCCOB4, &Ftfe::FCCOB5, &Ftfe::FCCOB6, &Ftfe::FCCOB7,
            &Ftfe::FCCOB8, &Ftfe::FCCOB9, &Ftfe::FCCOBA, &Ftfe::FCCOBB};
        if (index < 12) ftfe().*kFccob[index] = v;
    }
    static uint8_t window_byte(uint32_t offset) { return flash_storage()[offset]; }
    static uint32_t now_us() { return pit_now_us(); }
    static void feed_watchdog() { watchdog_feed(); }
    static void invalidate_cache() {
        Fmc& f = fmc();
        f.PFB0CR = f.PFB0CR | kFmcPfb0crCinvWay | kFmcPfb0crSBInv;
    }
};

RegisterPort g_port;

}  // namespace

storage::FlashDevice ftfe_flash_device() { return ftfe_device(&g_port); }

}  // namespace mht::k64f
