// Building blocks shared by the leader-follower law and the joint-rate PID: an integrator that
// does not lose small increments in fixed point and can be unwound (anti-windup), and the
// clamps that keep every sum inside Q16's range. The filtered derivative is in
// filtered_derivative.hpp.
//
// Why a special integrator: in Q16 an increment K_I * e * dt of 1e-5 is below half an LSB and
// would round to zero every tick, so small errors would never integrate (a fixed-point dead
// band), and rounding each tick would let the error grow with the tick count. The Q16
// specialisation keeps the integral in Q32.32 (int64_t) and adds the exact 64-bit product of
// two Q16 raw values, so accumulating is exact; only reading it back rounds (0.5 LSB).
#pragma once

#include <cstdint>

#include "firmware/math/q16.hpp"
#include "firmware/math/scalar.hpp"

namespace mht {

// Each P, I or D term is clamped to +-kPidTermLimit (output units: m/s, rad/s, V) before the
// terms are summed, so the sum of three terms stays far inside Q16's +-32768 and saturating
// products upstream (which are monotone) cannot cancel wrongly. The clamp is far above any
// sensible output limit, so it only ever acts on an output that is saturated anyway.
inline constexpr double kPidTermLimit = 1024.0;

template <class T>
constexpr T clamp_term(T v) {
    return clamp_abs(v, num<T>(kPidTermLimit));
}

// Integral of rate * dt; rate and dt are in the number type T.
template <class T>
class Integrator {
public:
    constexpr void reset() { sum_ = zero<T>(); }
    constexpr void add(T rate, T dt) { sum_ = sum_ + rate * dt; }
    // Keeps the integral inside [-limit, limit]; limit >= 0.
    constexpr void clamp_to(T limit) { sum_ = clamp_abs(sum_, limit); }
    // Anti-windup: moves the integral by `correction` only if that brings it towards zero, and
    // never past zero (see the laws' headers for why).
    constexpr void unwind_by(T correction) {
        if (correction < zero<T>() && sum_ > zero<T>()) {
            sum_ = max_of(sum_ + correction, zero<T>());
        } else if (correction > zero<T>() && sum_ < zero<T>()) {
            sum_ = min_of(sum_ + correction, zero<T>());
        }
    }
    constexpr T value() const { return sum_; }

private:
    T sum_{};
};

template <>
class Integrator<Q16> {
public:
    constexpr void reset() { sum_q32_ = 0; }
    // Exact: the product of two Q16 raw values is the Q32.32 value of the product, and the
    // clamp below keeps sum_q32_ within +-2^47, so neither the product nor the sum overflows.
    // (The operands go through opaque_raw so GCC emits one SMLAL, not a 64x64 multiply, when
    // it can prove a sign: the rate is often a clamped value.)
    constexpr void add(Q16 rate, Q16 dt) {
        sum_q32_ += int64_t{q16_raw::opaque(rate.raw())} * q16_raw::opaque(dt.raw());
    }
    constexpr void clamp_to(Q16 limit) {
        const int64_t hi = int64_t{abs(limit).raw()} * Q16::kOneRaw;
        sum_q32_ = sum_q32_ > hi ? hi : (sum_q32_ < -hi ? -hi : sum_q32_);
    }
    constexpr void unwind_by(Q16 correction) {
        const int64_t c = int64_t{correction.raw()} * Q16::kOneRaw;
        if (c < 0 && sum_q32_ > 0) {
            sum_q32_ = sum_q32_ + c > 0 ? sum_q32_ + c : 0;
        } else if (c > 0 && sum_q32_ < 0) {
            sum_q32_ = sum_q32_ + c < 0 ? sum_q32_ + c : 0;
        }
    }
    // Rounded to nearest (ties toward +infinity, as Q16 multiplication rounds).
    constexpr Q16 value() const { return Q16::from_raw(q16_raw::round_q32(sum_q32_)); }

private:
    int64_t sum_q32_ = 0;
};

// Clamps v to +-limit and reports which side clamped it (+1, -1, 0).
template <class T>
struct ClampedValue {
    T value{};
    int saturation = 0;
};

template <class T>
constexpr ClampedValue<T> clamp_with_side(T v, T limit) {
    if (v > limit) return ClampedValue<T>{limit, 1};
    if (v < -limit) return ClampedValue<T>{-limit, -1};
    return ClampedValue<T>{v, 0};
}

}  // namespace mht
