// The firmware's main loop, the same on every board: boots the App (app.hpp) and ticks it
// while hal::running(). The board (HAL and BoardConfig) is chosen at link time.
#pragma once

namespace mht {

// Never returns on a board; returns when a host harness's hal::running() turns false.
void run_app();

}  // namespace mht
