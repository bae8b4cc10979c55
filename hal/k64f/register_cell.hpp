// The type of a 32-bit peripheral register in k64f_registers.hpp. On the board: volatile
// uint32_t at its fixed address. In the host tests of the drivers (MHT_K64F_REGISTER_MODEL,
// tests/hal/k64f/register_model.hpp) a cell whose every read and write goes to a model, so a
// driver's register sequence runs unchanged against a simulated peripheral (acknowledge
// bits that follow requests, buses that do not ACK, abort handshakes).
#pragma once

#include <cstdint>

namespace mht::k64f {

#ifdef MHT_K64F_REGISTER_MODEL

struct RegisterHooks {
    void* context;
    // The value a read returns; `stored` is the cell's content (the model may change it).
    uint32_t (*read)(void* context, const void* cell, uint32_t& stored);
    void (*write)(void* context, const void* cell, uint32_t value, uint32_t& stored);
};

// Set by the test; nullptr: plain memory.
inline RegisterHooks* g_register_hooks = nullptr;

class Reg32 {
public:
    operator uint32_t() const {
        return g_register_hooks != nullptr
                   ? g_register_hooks->read(g_register_hooks->context, this, value_)
                   : value_;
    }
    Reg32& operator=(uint32_t v) {
        if (g_register_hooks != nullptr) {
            g_register_hooks->write(g_register_hooks->context, this, v, value_);
        } else {
            value_ = v;
        }
        return *this;
    }
    Reg32& operator=(const Reg32& other) { return *this = static_cast<uint32_t>(other); }
    // The content without going through the model (test set-up and inspection).
    uint32_t& raw() { return value_; }

private:
    mutable uint32_t value_ = 0;
};
static_assert(sizeof(Reg32) == 4, "a register cell is one word");

#else

using Reg32 = volatile uint32_t;

#endif

// Reads a register for its side effect only (FlexCAN's TIMER unlocks the Rx FIFO).
inline void touch(const Reg32& reg) { static_cast<void>(static_cast<uint32_t>(reg)); }

}  // namespace mht::k64f
