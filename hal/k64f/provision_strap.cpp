#include "hal/k64f/provision_strap.hpp"

#include <cstdint>

#include "hal/k64f/k64f_registers.hpp"

namespace mht::k64f {

namespace {
constexpr uint32_t kStrapPin = 6;  // PTC6: SW2
constexpr uint32_t kGpioAlt = 1;
constexpr uint32_t kSettleReads = 64;  // > 1 us at 120 MHz for the pull-up to charge the pin
}  // namespace

bool provision_strap_set() {
    sim().SCGC5 = sim().SCGC5 | kScgc5PortC;
    port_c().PCR[kStrapPin] = port_pcr_mux(kGpioAlt) | kPortPcrPe | kPortPcrPs;
    gpio_c().PDDR = gpio_c().PDDR & ~(1u << kStrapPin);
    uint32_t level = 0;
    for (uint32_t i = 0; i < kSettleReads; ++i) level = gpio_c().PDIR;
    return (level & (1u << kStrapPin)) == 0;
}

}  // namespace mht::k64f
