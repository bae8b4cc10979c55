// The PIL recorder's HAL tap (recording_hal.cpp).
#pragma once

#include <cstdint>
#include <cstdio>

namespace mht::pil {

// Writes the headers; from then on every tick of the App appends one record to each.
void start_recording(std::FILE* inputs, std::FILE* outputs);
uint32_t ticks_recorded();

}  // namespace mht::pil
