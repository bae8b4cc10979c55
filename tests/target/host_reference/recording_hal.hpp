// The PIL recorder's HAL tap (recording_hal.cpp).
#pragma once

#include <cstdint>
#include <cstdio>

namespace mht::pil {

// Writes the headers; from then on every tick of the App appends one record to each.
void start_recording(std::FILE* inputs, std::FILE* outputs);
uint32_t ticks_recorded();
// Also the CAN path (tests/target/pil/can_log.hpp): the rx log QEMU replays and the tx log it
// must reproduce. Call after start_recording().
void record_can(std::FILE* rx, std::FILE* tx);

}  // namespace mht::pil
