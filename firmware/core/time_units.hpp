// Durations: parameters are seconds in the number type T (what an operator writes); ages and
// timers are integer microseconds (what the inputs carry). Converting a parameter once, when
// it is set, keeps every per-tick comparison an integer one and needs no 64-bit division.
#pragma once

#include <cstdint>

#include "firmware/math/q16.hpp"
#include "firmware/robot/robot_model.hpp"

namespace mht {

inline constexpr uint32_t kControlPeriodUs = static_cast<uint32_t>(1e6 / kControlRateHz + 0.5);

// Negative gives 0; beyond UINT32_MAX saturates.
// Q16: us = raw * 1e6 / 2^16 = raw * 15625 / 2^10, exact in 64 bits.
constexpr uint32_t seconds_to_us(Q16 s) {
    if (s.raw() <= 0) return 0;
    const uint64_t us = (static_cast<uint64_t>(s.raw()) * 15625u + 512u) >> 10;
    return us > UINT32_MAX ? UINT32_MAX : static_cast<uint32_t>(us);
}
constexpr uint32_t seconds_to_us(double s) {
    if (!(s > 0.0)) return 0;
    const double us = s * 1e6 + 0.5;
    return us >= 4294967295.0 ? UINT32_MAX : static_cast<uint32_t>(us);
}
constexpr uint32_t seconds_to_us(float s) { return seconds_to_us(static_cast<double>(s)); }

// Microseconds to seconds in T, for dt values. Q16: raw = us * 2^16 / 1e6 = us * 2^10 / 15625;
// computed as a 32-bit division (the M4 has one) of a value below 2^42 split into parts.
constexpr Q16 us_to_seconds_q16(uint32_t us) {
    // us * 1024 / 15625 rounded, without 64-bit division: split us = a * 15625 + b.
    const uint32_t a = us / 15625u;
    const uint32_t b = us % 15625u;
    const uint64_t raw = static_cast<uint64_t>(a) * 1024u + (b * 1024u + 7812u) / 15625u;
    return raw > static_cast<uint64_t>(Q16::kMaxRaw) ? Q16::max()
                                                      : Q16::from_raw(static_cast<int32_t>(raw));
}

template <class T>
struct UsToSeconds {
    static constexpr T convert(uint32_t us) { return static_cast<T>(us) * static_cast<T>(1e-6); }
};
template <>
struct UsToSeconds<Q16> {
    static constexpr Q16 convert(uint32_t us) { return us_to_seconds_q16(us); }
};

template <class T>
constexpr T us_to_seconds(uint32_t us) {
    return UsToSeconds<T>::convert(us);
}

}  // namespace mht
