// The math core's PIL workload: every fixed-point function over a deterministic set of
// inputs (random full-range raw values, dense sweeps of the useful domain, and the edges),
// each function's results folded into one digest. The QEMU build and the host build run
// this same code; their digests must be identical.
#pragma once

#include <cstdint>

#include "firmware/math/angle.hpp"
#include "firmware/math/fixed_math.hpp"
#include "firmware/math/q16.hpp"
#include "tests/target/pil/digest.hpp"

namespace mht::pil {

struct NamedDigest {
    const char* name;
    Digest digest;
};

constexpr int kMathDigestCount = 14;
constexpr uint32_t kRandomPerFunction = 40000;
constexpr uint32_t kSweepPerFunction = 40000;

namespace detail {

constexpr int32_t kEdges[] = {
    0, 1, -1, 2, -2, 0x7FFF, 0x8000, 0xFFFF, 0x10000, -0x10000, 0x10001, -0x10001,
    0x7FFFFFFF, -0x7FFFFFFF, INT32_MIN, 0x3243F, -0x3243F, 0x6487F, -0x6487F, 0x1921F,
    -0x1921F, 0x4B65F, -0x4B65F, 0x40000000, -0x40000000, 0x00FFFFFF, -0x00FFFFFF};

template <class F>
void each_unary_input(uint32_t seed, int32_t sweep_lo, int32_t sweep_hi, F f) {
    for (int32_t e : kEdges) f(Q16::from_raw(e));
    InputStream random(seed);
    for (uint32_t i = 0; i < kRandomPerFunction; ++i) f(Q16::from_raw(random.next_raw()));
    const int64_t span = int64_t{sweep_hi} - sweep_lo;
    for (uint32_t i = 0; i < kSweepPerFunction; ++i) {
        f(Q16::from_raw(static_cast<int32_t>(sweep_lo + span * i / kSweepPerFunction)));
    }
}

template <class F>
void each_binary_input(uint32_t seed, int32_t small_limit, F f) {
    for (int32_t a : kEdges) {
        for (int32_t b : kEdges) f(Q16::from_raw(a), Q16::from_raw(b));
    }
    InputStream random(seed);
    for (uint32_t i = 0; i < kRandomPerFunction; ++i) {
        const int32_t a = random.next_raw();
        f(Q16::from_raw(a), Q16::from_raw(random.next_raw()));
    }
    for (uint32_t i = 0; i < kSweepPerFunction; ++i) {
        const int32_t a = random.next_raw_within(small_limit);
        f(Q16::from_raw(a), Q16::from_raw(random.next_raw_within(small_limit)));
    }
}

constexpr int32_t kOne = Q16::kOneRaw;

}  // namespace detail

// Fills out[0 .. kMathDigestCount-1].
inline void compute_math_digests(NamedDigest* out) {
    using detail::each_binary_input;
    using detail::each_unary_input;
    using detail::kOne;
    int k = 0;
    auto unary = [&](const char* name, uint32_t seed, int32_t lo, int32_t hi, auto fn) {
        NamedDigest& d = out[k++];
        d.name = name;
        d.digest = Digest{};
        each_unary_input(seed, lo, hi, [&](Q16 x) { d.digest.add(fn(x).raw()); });
    };
    auto binary = [&](const char* name, uint32_t seed, int32_t small_limit, auto fn) {
        NamedDigest& d = out[k++];
        d.name = name;
        d.digest = Digest{};
        each_binary_input(seed, small_limit, [&](Q16 a, Q16 b) { d.digest.add(fn(a, b).raw()); });
    };

    unary("sin", 11, -26 * kOne, 26 * kOne, [](Q16 x) { return mht::sin(x); });
    unary("cos", 12, -26 * kOne, 26 * kOne, [](Q16 x) { return mht::cos(x); });
    unary("sqrt", 13, 0, 16 * kOne, [](Q16 x) { return mht::sqrt(x); });
    unary("acos", 14, -kOne - kOne / 4, kOne + kOne / 4, [](Q16 x) { return mht::acos(x); });
    unary("reciprocal", 15, -4 * kOne, 4 * kOne, [](Q16 x) { return mht::reciprocal(x); });
    unary("sin_binangle", 16, INT32_MIN, INT32_MAX, [](Q16 x) {
        return mht::sin(BinAngle::from_counts(static_cast<uint32_t>(x.raw())));
    });
    unary("cos_binangle", 17, INT32_MIN, INT32_MAX, [](Q16 x) {
        return mht::cos(BinAngle::from_counts(static_cast<uint32_t>(x.raw())));
    });
    unary("binangle_roundtrip", 18, -7 * kOne, 7 * kOne,
          [](Q16 x) { return BinAngle::from_radians(x).to_radians(); });
    binary("atan2", 21, 4 * kOne, [](Q16 y, Q16 x) { return mht::atan2(y, x); });
    binary("q16_mul", 22, 300 * kOne, [](Q16 a, Q16 b) { return a * b; });
    binary("q16_div", 23, 300 * kOne, [](Q16 a, Q16 b) { return a / b; });
    binary("q16_add", 24, 300 * kOne, [](Q16 a, Q16 b) { return a + b; });
    binary("q16_sub", 25, 300 * kOne, [](Q16 a, Q16 b) { return a - b; });
    unary("q16_neg", 26, INT32_MIN, INT32_MAX, [](Q16 x) { return -x; });
}

}  // namespace mht::pil
