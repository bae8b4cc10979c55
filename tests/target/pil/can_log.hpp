// The CAN-path PIL's files (words, little-endian; both ends include this header):
//
//   rx log (host -> QEMU): header {kCanLogMagic, kCanLogVersion, epoch, 0, key as 4 words},
//     then per tick {now_us, bus_off, n}, then n frames of {rx_us, id, dlc, data[0..3],
//     data[4..7]} - what the App received that tick, in order.
//   tx log (host and QEMU, compared byte for byte): header {kCanLogMagic, kCanLogVersion, 0, 0},
//     then per frame sent {tick, id, dlc, data[0..3], data[4..7]}.
#pragma once

#include <cstdint>

#include "firmware/can/can_frame.hpp"

namespace mht::pil {

inline constexpr uint32_t kCanLogMagic = 0x4E41434Du;  // "MCAN"
inline constexpr uint32_t kCanLogVersion = 1;
inline constexpr int kCanLogHeaderWords = 8;
inline constexpr int kTxHeaderWords = 4;
inline constexpr int kTickWords = 3;
inline constexpr int kFrameWords = 5;

inline uint32_t pack4(const uint8_t* b) {
    return uint32_t{b[0]} | uint32_t{b[1]} << 8 | uint32_t{b[2]} << 16 | uint32_t{b[3]} << 24;
}
inline void unpack4(uint32_t w, uint8_t* b) {
    for (int i = 0; i < 4; ++i) b[i] = static_cast<uint8_t>(w >> (8 * i));
}

// {first, id, dlc, data0-3, data4-7}: first is rx_us (rx log) or the tick (tx log).
inline void encode_frame(uint32_t first, const can::CanFrame& f, uint32_t (&w)[kFrameWords]) {
    w[0] = first;
    w[1] = f.id;
    w[2] = f.dlc;
    w[3] = pack4(f.data);
    w[4] = pack4(f.data + 4);
}
inline void decode_frame(const uint32_t (&w)[kFrameWords], can::CanFrame& f) {
    f = can::CanFrame{};
    f.id = w[1];
    f.dlc = static_cast<uint8_t>(w[2]);
    unpack4(w[3], f.data);
    unpack4(w[4], f.data + 4);
}

}  // namespace mht::pil
