// The FRDM-K64F RGB LED (active low): red PTB22, green PTE26, blue PTB21.
// Mode colours: IDLE blue, POSTURE cyan, FOLLOW green, LEADER_LOST yellow, FAULT red,
// ESTOP magenta.
#pragma once

#include "firmware/core/modes.hpp"

namespace mht::k64f {

void led_init();
void led_show(Mode mode);

}  // namespace mht::k64f
