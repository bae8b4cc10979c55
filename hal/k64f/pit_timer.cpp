#include "hal/k64f/pit_timer.hpp"

#include "hal/k64f/clock.hpp"
#include "hal/k64f/k64f_registers.hpp"

namespace mht::k64f {

void pit_init(uint32_t control_rate_hz) {
    sim().SCGC6 = sim().SCGC6 | kScgc6Pit;
    Pit& p = pit();
    // Errata e7914: a write to PIT_MCR within two bus clocks of ungating the PIT clock is
    // ignored (the PIT stays disabled); a read of PIT_MCR first gives those two clocks.
    touch(p.MCR);
    p.MCR = kPitMcrFrz;  // MDIS = 0 enables the module; FRZ stops it under the debugger

    PitChannel& microseconds = p.CH[2];
    microseconds.TCTRL = 0;
    microseconds.LDVAL = 0xFFFFFFFFu;
    microseconds.TCTRL = kPitTctrlChn | kPitTctrlTen;

    PitChannel& prescaler = p.CH[1];
    prescaler.TCTRL = 0;
    prescaler.LDVAL = kBusClockHz / 1'000'000u - 1u;
    prescaler.TCTRL = kPitTctrlTen;

    PitChannel& period = p.CH[0];
    period.TCTRL = 0;
    period.LDVAL = kBusClockHz / control_rate_hz - 1u;
    period.TFLG = kPitTflgTif;
    period.TCTRL = kPitTctrlTen;
}

uint32_t pit_now_us() { return 0xFFFFFFFFu - pit().CH[2].CVAL; }

bool pit_wait_period() {
    PitChannel& period = pit().CH[0];
    const bool on_time = (period.TFLG & kPitTflgTif) == 0;
    while ((period.TFLG & kPitTflgTif) == 0) {
    }
    period.TFLG = kPitTflgTif;
    return on_time;
}

}  // namespace mht::k64f
