// Q16.16 fixed-point number: the firmware's one representation of a physical quantity.
//
// Raw value is an int32_t; 1 LSB = 2^-16 = 1.53e-5 (SI units: m, rad, s, V, ...).
// Every operation rounds to nearest and saturates at the rails [INT32_MIN, INT32_MAX]; nothing
// wraps and nothing is undefined behaviour, whatever the operands. Intermediates are 64-bit,
// but no operation uses a 64-bit division (the Cortex-M4 has none; it would pull in
// __aeabi_ldivmod).
//
// Conversions are explicit only: `Q16 x = 0.5;` does not compile. Use Q16::from_double(0.5)
// (constexpr: constants are folded at compile time, so the target never does double math),
// Q16::from_int(3) or Q16::from_raw(32768).
#pragma once

#include <cstdint>

#include "firmware/math/q16_raw_ops.hpp"

namespace mht {

class Q16 {
public:
    static constexpr int kFracBits = 16;
    static constexpr int32_t kOneRaw = int32_t{1} << kFracBits;
    static constexpr int32_t kMaxRaw = INT32_MAX;
    static constexpr int32_t kMinRaw = INT32_MIN;

    constexpr Q16() = default;

    static constexpr Q16 from_raw(int32_t raw) { return Q16(raw, RawTag{}); }
    static constexpr Q16 from_int(int32_t v) { return from_wide(int64_t{v} * kOneRaw); }
    // Round to nearest (ties away from zero), saturate; NaN gives zero.
    static constexpr Q16 from_double(double v) {
        if (!(v == v)) return Q16{};
        const double scaled = v * static_cast<double>(kOneRaw);
        if (scaled >= 2147483647.0) return max();
        if (scaled <= -2147483648.0) return min();
        return from_raw(static_cast<int32_t>(scaled < 0.0 ? scaled - 0.5 : scaled + 0.5));
    }
    static constexpr Q16 max() { return from_raw(kMaxRaw); }
    static constexpr Q16 min() { return from_raw(kMinRaw); }
    static constexpr Q16 zero() { return Q16{}; }
    static constexpr Q16 one() { return from_raw(kOneRaw); }

    constexpr int32_t raw() const { return raw_; }
    constexpr double to_double() const { return static_cast<double>(raw_) / kOneRaw; }
    constexpr float to_float() const { return static_cast<float>(raw_) * (1.0f / 65536.0f); }
    // Truncates toward negative infinity (arithmetic shift), as the integer part of the number.
    constexpr int32_t floor_int() const { return raw_ >> kFracBits; }

    // Saturates a 64-bit raw value onto the rails.
    static constexpr Q16 from_wide(int64_t wide) {
        if (wide > kMaxRaw) return max();
        if (wide < kMinRaw) return min();
        return from_raw(static_cast<int32_t>(wide));
    }

    // Saturating; QADD / QSUB on the Cortex-M4 (q16_raw_ops.hpp).
    friend constexpr Q16 operator+(Q16 a, Q16 b) { return from_raw(q16_raw::add(a.raw_, b.raw_)); }
    friend constexpr Q16 operator-(Q16 a, Q16 b) { return from_raw(q16_raw::sub(a.raw_, b.raw_)); }
    friend constexpr Q16 operator-(Q16 a) { return from_raw(q16_raw::sub(0, a.raw_)); }
    // Product rounded to nearest (ties toward +infinity), saturated; SMULL + SSAT on the M4.
    friend constexpr Q16 operator*(Q16 a, Q16 b) { return from_raw(q16_raw::mul(a.raw_, b.raw_)); }
    // Quotient rounded to nearest (ties away from zero), saturated; x/0 gives the rail of x's
    // sign (0/0 gives 0). Two 32-bit divisions and one 64-bit multiply; no 64-bit division.
    friend constexpr Q16 operator/(Q16 a, Q16 b) { return divide(a, b); }

    constexpr Q16& operator+=(Q16 o) { return *this = *this + o; }
    constexpr Q16& operator-=(Q16 o) { return *this = *this - o; }
    constexpr Q16& operator*=(Q16 o) { return *this = *this * o; }
    constexpr Q16& operator/=(Q16 o) { return *this = *this / o; }

    friend constexpr bool operator==(Q16 a, Q16 b) { return a.raw_ == b.raw_; }
    friend constexpr bool operator!=(Q16 a, Q16 b) { return a.raw_ != b.raw_; }
    friend constexpr bool operator<(Q16 a, Q16 b) { return a.raw_ < b.raw_; }
    friend constexpr bool operator>(Q16 a, Q16 b) { return a.raw_ > b.raw_; }
    friend constexpr bool operator<=(Q16 a, Q16 b) { return a.raw_ <= b.raw_; }
    friend constexpr bool operator>=(Q16 a, Q16 b) { return a.raw_ >= b.raw_; }

private:
    struct RawTag {};
    constexpr Q16(int32_t raw, RawTag) : raw_(raw) {}

    static constexpr uint32_t magnitude(int32_t v) {
        return v < 0 ? 0u - static_cast<uint32_t>(v) : static_cast<uint32_t>(v);
    }

    // |a| * 2^16 / |b| rounded to nearest (ties away from zero), then the sign, saturated.
    // Integer part by one 32-bit UDIV. Fraction: 2^16 rem / d estimated by a second UDIV
    // with the divisor normalised and cut to 16 bits (an underestimate by at most 3), then
    // made exact by the remainder, computed with one 32x32->64 multiply. No 64-bit division,
    // no bit-serial loop (the M4 has a 2-12 cycle UDIV).
    static constexpr Q16 divide(Q16 a, Q16 b) {
        const bool negative = (a.raw_ < 0) != (b.raw_ < 0);
        const uint32_t n = magnitude(a.raw_);
        const uint32_t d = magnitude(b.raw_);
        if (d == 0u) return n == 0u ? zero() : (a.raw_ < 0 ? min() : max());
        // Integer part: |a|/|b| must stay below 2^15 for the result to fit.
        const uint32_t whole = n / d;
        if (whole >= (1u << 15)) return negative ? min() : max();
        const uint32_t rem = n - whole * d;  // < d
        // Estimate: d normalised to bit 31, then its top 16 bits rounded up, so the estimate
        // never exceeds the true floor(rem 2^16 / d) and falls short by at most 3.
        const int shift = __builtin_clz(d);
        const uint32_t divisor_hi = ((d << shift) >> 16) + 1u;  // in (2^15, 2^16]
        uint32_t frac = (rem << shift) / divisor_hi;            // rem << shift < 2^32
        uint64_t left = (uint64_t{rem} << kFracBits) - uint64_t{frac} * d;
        while (left >= d) {
            left -= d;
            ++frac;
        }
        if (left >= d - left) ++frac;  // 2 * left >= d: round half away from zero
        const uint32_t mag = (whole << kFracBits) + frac;  // <= 2^31
        const int64_t wide = negative ? -int64_t{mag} : int64_t{mag};
        return from_wide(wide);
    }

    int32_t raw_ = 0;
};

constexpr Q16 abs(Q16 x) { return x < Q16::zero() ? -x : x; }

namespace q16_literals {
// 1.5_q is a Q16 constant folded at compile time.
constexpr Q16 operator""_q(long double v) { return Q16::from_double(static_cast<double>(v)); }
constexpr Q16 operator""_q(unsigned long long v) {
    return Q16::from_double(static_cast<double>(v));
}
}  // namespace q16_literals

}  // namespace mht
