// The saturating raw arithmetic under Q16: one definition of each operation's result, two
// implementations of it. On the Cortex-M4 (ARMv7E-M, DSP extension) each compiles to the
// single saturating instructions: QADD, QSUB, and SMULL + rounding add + one range compare
// for the product. Everywhere else (host, host-asan, constant evaluation) portable C++ computes the
// same value; tests/firmware/math/q16_raw_ops_test.cpp pins it, and the PIL math digests
// compare the two builds bit for bit.
//
//   add(a, b) = sat(a + b)            sub(a, b) = sat(a - b)
//   mul(a, b) = sat(floor((a * b + 2^15) / 2^16))   (round to nearest, ties toward +inf)
//   round_q32(v) = sat(floor((v + 2^15) / 2^16))    (a Q32.32 value to Q16, as mul rounds)
//   mul_by_fraction(a, b) = a * b, exact, for 0 <= b <= 2^32 (a Q0.32 fraction)
// where sat() clamps to [INT32_MIN, INT32_MAX], evaluated on exact integers. Operands the
// optimiser knows take the portable form, so constants fold instead of running the asm.
//
// Why inline asm for the product: GCC widens a multiply to 64x64 (UMULL + 2 MLA + fix-ups)
// when it can prove an operand's sign, and it builds the saturation from 64-bit compares;
// the asm hands it SMULL's two result words and a one-compare range test instead.
#pragma once

#include <cstdint>

#if defined(__ARM_ARCH_7EM__) && defined(__ARM_FEATURE_DSP)
#define MHT_Q16_ARM_DSP 1
#else
#define MHT_Q16_ARM_DSP 0
#endif

namespace mht::q16_raw {

constexpr int32_t saturate(int64_t wide) {
    return wide > INT32_MAX ? INT32_MAX : (wide < INT32_MIN ? INT32_MIN : static_cast<int32_t>(wide));
}

constexpr int32_t add_portable(int32_t a, int32_t b) { return saturate(int64_t{a} + b); }
constexpr int32_t sub_portable(int32_t a, int32_t b) { return saturate(int64_t{a} - b); }
constexpr int32_t mul_portable(int32_t a, int32_t b) {
    return saturate((int64_t{a} * b + (int64_t{1} << 15)) >> 16);
}

#if MHT_Q16_ARM_DSP
inline int32_t add_dsp(int32_t a, int32_t b) {
    int32_t r = 0;  // written by the asm
    __asm__("qadd %0, %1, %2" : "=r"(r) : "r"(a), "r"(b));
    return r;
}
inline int32_t sub_dsp(int32_t a, int32_t b) {
    int32_t r = 0;  // written by the asm
    __asm__("qsub %0, %1, %2" : "=r"(r) : "r"(a), "r"(b));
    return r;
}
// p = a * b + 2^15 (64-bit, cannot overflow: |a * b| <= 2^62) as hi:lo, r = bits 16..47 of p.
// r is the result iff it did not lose high bits, i.e. hi equals r's top half sign-extended
// (hi == r >> 16, one compare with a shifted operand); otherwise the rail of p's sign,
// INT32_MAX ^ (hi >> 31). Seven instructions on the path that fits.
inline int32_t mul_dsp(int32_t a, int32_t b) {
    uint32_t lo = 0;  // the three are written by the asm
    int32_t hi = 0;
    int32_t r = 0;
    __asm__("smull %0, %1, %3, %4\n\t"
            "adds %0, %0, #0x8000\n\t"
            "adc %1, %1, #0\n\t"
            "lsr %0, %0, #16\n\t"
            "orr %2, %0, %1, lsl #16"
            : "=&r"(lo), "=&r"(hi), "=&r"(r)
            : "r"(a), "r"(b)
            : "cc");
    if (__builtin_expect(static_cast<long>(hi != (r >> 16)), 0L) != 0L) return INT32_MAX ^ (hi >> 31);
    return r;
}
#endif

// The value unchanged, its range hidden from GCC's value analysis on the M4 (no code): a
// product of two int32 it cannot prove signs for stays one SMULL / SMLAL.
#if MHT_Q16_ARM_DSP
inline int32_t opaque_dsp(int32_t v) {
    __asm__("" : "+r"(v));
    return v;
}
#endif

constexpr int32_t opaque(int32_t v) {
#if MHT_Q16_ARM_DSP
    if (!__builtin_is_constant_evaluated()) return opaque_dsp(v);
#endif
    return v;
}

// sat(floor((v + 2^15) / 2^16)): a Q32.32 value (an exact sum or state) rounded to Q16, ties
// toward +infinity as mul() rounds. The fit test reads the words the M4 holds (v >> 16 fits
// iff bits 47..63 of v + 2^15 all equal bit 47, the result's sign), so the path that fits is
// an add with carry, a funnel shift and one compare instead of two 64-bit range compares.
constexpr int32_t round_q32(int64_t v) {
    const uint64_t u = static_cast<uint64_t>(v) + (uint64_t{1} << 15);
    const auto r = static_cast<int32_t>(static_cast<uint32_t>(u >> 16));
    const auto hi = static_cast<int32_t>(static_cast<uint32_t>(u >> 32));
    if ((hi >> 15) == (r < 0 ? -1 : 0)) return r;  // GCC: one ASR #31, as r >> 31 was
    return v < 0 ? INT32_MIN : INT32_MAX;  // v's sign: u wraps for v within 2^15 of INT64_MAX
}

// a * b for b in [0, 2^32] (a Q0.32 fraction up to 1), exact: one SMULL of b's low word read
// as signed, plus a * 2^32 when that word stood for b - 2^32. GCC emits a 64x64 multiply
// (three multiplies) for an int64 operand it cannot bound.
constexpr int64_t mul_by_fraction(int32_t a, int64_t b) {
    const auto lo = static_cast<int32_t>(static_cast<uint32_t>(static_cast<uint64_t>(b)));
    const int64_t p = int64_t{opaque(a)} * opaque(lo);
    return b > INT32_MAX ? p + int64_t{a} * (int64_t{1} << 32) : p;
}

#if MHT_Q16_ARM_DSP
// Both operands known to the optimiser (a negated constant limit, say): the portable form,
// which it folds to a constant; the asm would be executed every time.
__attribute__((always_inline)) inline bool folds(int32_t a, int32_t b) { return __builtin_constant_p(a) != 0 && __builtin_constant_p(b) != 0; }
#endif

constexpr int32_t add(int32_t a, int32_t b) {
#if MHT_Q16_ARM_DSP
    if (!__builtin_is_constant_evaluated() && !folds(a, b)) return add_dsp(a, b);
#endif
    return add_portable(a, b);
}

constexpr int32_t sub(int32_t a, int32_t b) {
#if MHT_Q16_ARM_DSP
    if (!__builtin_is_constant_evaluated() && !folds(a, b)) return sub_dsp(a, b);
#endif
    return sub_portable(a, b);
}

constexpr int32_t mul(int32_t a, int32_t b) {
#if MHT_Q16_ARM_DSP
    if (!__builtin_is_constant_evaluated() && !folds(a, b)) return mul_dsp(a, b);
#endif
    return mul_portable(a, b);
}

}  // namespace mht::q16_raw
