// Fixed-point elementary functions on Q16.16 for the Cortex-M4.
//
// Design constraints (see fixed_math.hpp): no 64-bit division (the M4 has a 32-bit UDIV only;
// a 64-bit one would pull in __aeabi_uldivmod), no table over 2 KiB, 32x32->64 multiplies
// (SMULL/UMULL, one cycle) are fine. Internally everything runs in Q30 so the rounding to
// Q16 at the very end dominates the error budget (0.5 LSB) and the approximations add
// at most ~0.1 LSB on top.
//
//   sin/cos  angle -> binary angle (exact integer reduction), fold into a quarter turn,
//            odd minimax polynomial of degree 7 (approximation error 0.04 LSB).
//   atan2    octant fold, ratio min/max from a 32-bit UDIV seed plus one Newton step
//            (no long division), odd minimax polynomial of degree 11 (0.11 LSB).
//   sqrt     floor square root from a 96-entry reciprocal-square-root seed, one Newton and
//            one Heron step, then exact integer correction: round-to-nearest, 0 LSB error.
//   acos     atan2(sqrt(1 - x^2), x) with 1 - x^2 formed exactly and both legs in Q24, so
//            the steep ends (|x| -> 1) lose nothing to the Q16 grid.
//   1/x      one 32-bit UDIV of 2^32 by |raw| with exact round-to-nearest, 0 LSB error.
#include "firmware/math/fixed_math.hpp"

#include <cstdint>

namespace mht {
namespace {

constexpr uint32_t magnitude(int32_t v) {
    return v < 0 ? 0u - static_cast<uint32_t>(v) : static_cast<uint32_t>(v);
}

// Q16 raw from a magnitude and a sign, saturated (magnitudes up to 2^32 - 1).
constexpr Q16 signed_q16(uint32_t mag, bool negative) {
    return Q16::from_wide(negative ? -int64_t{mag} : int64_t{mag});
}

// Leading zeros of a non-zero word; compiles to CLZ on the M4.
inline int leading_zeros(uint32_t v) { return __builtin_clz(v); }

inline int leading_zeros64(uint64_t v) {
    const auto hi = static_cast<uint32_t>(v >> 32);
    return hi != 0u ? leading_zeros(hi) : 32 + leading_zeros(static_cast<uint32_t>(v));
}

// (a * b) / 2^30, truncated, for operands whose product fits the result in 32 bits.
inline int32_t mul_q30(int32_t a, int32_t b) {
    return static_cast<int32_t>((int64_t{a} * b) >> 30);
}

// Hides a value's known range from the optimiser. When GCC knows a polynomial argument is
// non-negative (it comes from an unsigned fold) it widens every product of the Horner chain
// to a 64x64 multiply (UMULL + 2 MLA + sign fix-ups, ~9 instructions per step on the M4)
// instead of a single SMULL (4 per step). Emits no instruction.
inline int32_t opaque(int32_t v) {
    __asm__("" : "+r"(v));
    return v;
}

// Coefficients in Q30 from a Remez fit in long double (odd polynomials on [0, 1]).
constexpr int32_t q30(double v) { return static_cast<int32_t>(v * 1073741824.0 + 0.5); }
constexpr int32_t q30_signed(double v) { return v < 0.0 ? -q30(-v) : q30(v); }

constexpr uint32_t kPiQ30 = 3373259426u;      // pi * 2^30, rounded
constexpr uint32_t kHalfPiQ30 = 1686629713u;  // pi/2 * 2^30, rounded
constexpr uint32_t kQuarterTurn = 1u << 30;   // binary-angle counts in pi/2
constexpr int32_t kPiQ16 = static_cast<int32_t>((kPiQ30 + (1u << 13)) >> 14);  // 205887

// ---------------------------------------------------------------------------------------
// sin / cos
// ---------------------------------------------------------------------------------------

// sin(pi/2 * z) ~ z (c1 + c3 z^2 + c5 z^4 + c7 z^6) on [-1, 1]; max error 5.9e-7 (0.04 LSB).
constexpr int32_t kSinC1 = q30_signed(1.57079101107561811674);
constexpr int32_t kSinC3 = q30_signed(-0.645892849548441341345);
constexpr int32_t kSinC5 = q30_signed(0.0794343446168626926725);
constexpr int32_t kSinC7 = q30_signed(-0.00433309529248629813022);

// sin(pi/2 * z) for z = q / 2^30 with q in [0, 2^30]; result Q30 in [0, 2^30].
inline int32_t sin_quarter_q30(int32_t q) {
    q = opaque(q);
    const int32_t w = mul_q30(q, q);
    int32_t acc = kSinC7;
    acc = kSinC5 + mul_q30(acc, w);
    acc = kSinC3 + mul_q30(acc, w);
    acc = kSinC1 + mul_q30(acc, w);
    return mul_q30(acc, q);
}

// sin of a binary angle. The fold sin(pi - t) = sin(t) maps the turn onto [-pi/2, pi/2],
// where the counts are the polynomial's Q30 argument directly (2^30 counts = pi/2). The
// polynomial runs on the magnitude so the result is exactly odd: sin(-a) == -sin(a).
Q16 sin_of_counts(uint32_t counts) {
    uint32_t folded = 0u;  // |angle| after the fold, in counts, <= 2^30
    bool negative = false;
    if (counts <= kQuarterTurn) {  // [0, pi/2]
        folded = counts;
        negative = false;
    } else if (counts < 3u * kQuarterTurn) {  // (pi/2, 3pi/2): sin(t) = sin(pi - t)
        negative = counts > 2u * kQuarterTurn;
        folded = negative ? counts - 2u * kQuarterTurn : 2u * kQuarterTurn - counts;
    } else {  // [3pi/2, 2pi) = [-pi/2, 0)
        folded = 0u - counts;
        negative = true;
    }
    const auto s30 = static_cast<uint32_t>(sin_quarter_q30(static_cast<int32_t>(folded)));
    // Q30 -> Q16 rounded to nearest; the polynomial stays <= 2^30 + 1, so this is <= 1.0.
    return signed_q16((s30 + (1u << 13)) >> 14, negative);
}

// ---------------------------------------------------------------------------------------
// atan2
// ---------------------------------------------------------------------------------------

// atan(r) ~ r (c1 + c3 r^2 + ... + c11 r^10) on [0, 1]; max error 1.66e-6 (0.11 LSB).
// Every Horner partial sum stays within (-1, 1], so Q30 never overflows.
constexpr int32_t kAtanC1 = q30_signed(0.999977219079924687923);
constexpr int32_t kAtanC3 = q30_signed(-0.332622827840940004675);
constexpr int32_t kAtanC5 = q30_signed(0.193540375774120692619);
constexpr int32_t kAtanC7 = q30_signed(-0.116426481187523403876);
constexpr int32_t kAtanC9 = q30_signed(0.0526473506189375741517);
constexpr int32_t kAtanC11 = q30_signed(-0.0117191354071330445244);

// atan(r) for r = t / 2^30 with t in [0, 2^30]; result Q30 in [0, pi/4].
inline uint32_t atan_unit_q30(int32_t t) {
    t = opaque(t);
    const int32_t w = mul_q30(t, t);
    int32_t acc = kAtanC11;
    acc = kAtanC9 + mul_q30(acc, w);
    acc = kAtanC7 + mul_q30(acc, w);
    acc = kAtanC5 + mul_q30(acc, w);
    acc = kAtanC3 + mul_q30(acc, w);
    acc = kAtanC1 + mul_q30(acc, w);
    const int32_t a = mul_q30(acc, t);
    return a > 0 ? static_cast<uint32_t>(a) : 0u;
}

// num / den in Q30 for num <= den, den normalised (bit 31 set). Without a 64-bit division:
// a 32-bit UDIV gives 1/den to 15 bits, one Newton step y' = y (2 - den y) squares the
// relative error to ~2^-29. Newton approaches 1/den from below, so the ratio stays <= 1.
inline int32_t ratio_q30(uint32_t num, uint32_t den) {
    // den / 2^32 = beta in [0.5, 1); y estimates 1/beta in Q30.
    const uint32_t den_hi = (den >> 16) + 1u;   // in (2^15, 2^16], rounds den up
    uint32_t y = (0xFFFFFFFFu / den_hi) << 14;  // <= 2^31, underestimates 1/beta
    const auto by = static_cast<uint32_t>((uint64_t{den} * y) >> 32);  // beta*y, Q30, < 2^30
    y = static_cast<uint32_t>((uint64_t{y} * ((1u << 31) - by)) >> 30);
    return static_cast<int32_t>((uint64_t{num} * y) >> 32);
}

// The angle of the vector (x, y) given |y|, |x| on any common scale and the x sign, as an
// unsigned Q30 magnitude in [0, pi] (the sign of y goes on last, so results are exactly odd).
// Octant fold: t = min/max in [0, 1], atan(t), then unfold with pi/2 - a and pi - a.
// The unsigned Q30 angle reaches pi (3.37e9 < 2^32).
uint32_t angle_magnitude_q30(uint32_t ay, uint32_t ax, bool x_negative) {
    if (ay == 0u && ax == 0u) return 0u;
    const bool steep = ay > ax;
    uint32_t num = steep ? ax : ay;
    uint32_t den = steep ? ay : ax;
    const int shift = leading_zeros(den);
    num <<= shift;
    den <<= shift;
    uint32_t a = atan_unit_q30(ratio_q30(num, den));
    if (steep) a = kHalfPiQ30 - a;
    if (x_negative) a = kPiQ30 - a;
    return a;
}

Q16 angle_of(uint32_t ay, uint32_t ax, bool y_negative, bool x_negative) {
    const uint32_t a = angle_magnitude_q30(ay, ax, x_negative);
    return signed_q16((a + (1u << 13)) >> 14, y_negative);
}

// ---------------------------------------------------------------------------------------
// sqrt
// ---------------------------------------------------------------------------------------

// Seeds for 1/sqrt(mu), mu in [1/4, 1) split into 96 intervals of 1/128, Q15. Each seed is
// 2/(sqrt(lo) + sqrt(hi)): the relative error is symmetric and at most 0.8% (192 bytes).
struct RsqrtSeeds {
    uint16_t q15[96];
};

constexpr double sqrt_at_compile_time(double v) {
    double s = 1.0;
    for (int i = 0; i < 64; ++i) s = 0.5 * (s + v / s);
    return s;
}

constexpr RsqrtSeeds make_rsqrt_seeds() {
    RsqrtSeeds seeds{};
    for (int i = 0; i < 96; ++i) {
        const double lo = (i + 32) / 128.0;
        const double hi = (i + 33) / 128.0;
        const double y = 2.0 / (sqrt_at_compile_time(lo) + sqrt_at_compile_time(hi));
        seeds.q15[i] = static_cast<uint16_t>(y * 32768.0 + 0.5);
    }
    return seeds;
}

constexpr RsqrtSeeds kRsqrtSeeds = make_rsqrt_seeds();

// floor(sqrt(n)) for n <= 2^48 (result <= 2^24), exact.
uint32_t sqrt_floor(uint64_t n) {
    if (n == 0u) return 0u;
    // Even shift so the leading pair of bits is non-zero: mu = m / 2^32 in [1/4, 1).
    const int shift = leading_zeros64(n) & ~1;
    const auto m = static_cast<uint32_t>((n << shift) >> 32);
    uint32_t y = uint32_t{kRsqrtSeeds.q15[(m >> 25) - 32u]} << 15;  // 1/sqrt(mu), Q30
    // Newton for 1/sqrt: y' = y (3 - mu y^2) / 2; error 0.8% -> 1e-4.
    const auto my = static_cast<uint32_t>((uint64_t{m} * y) >> 32);    // mu y, Q30
    const auto myy = static_cast<uint32_t>((uint64_t{my} * y) >> 30);  // mu y^2, Q30
    y = static_cast<uint32_t>((uint64_t{y} * (3u * (1u << 30) - myy)) >> 31);
    // Heron step on s = mu y: s' = s + y (mu - s^2) / 2; error 1e-4 -> ~1e-8.
    const auto s = static_cast<uint32_t>((uint64_t{m} * y) >> 32);  // sqrt(mu), Q30
    const int64_t residual = static_cast<int64_t>(uint64_t{m} << 28) -
                             static_cast<int64_t>(uint64_t{s} * s);  // mu - s^2, Q60
    const int64_t step = ((residual >> 30) * int64_t{y}) >> 31;      // Q30
    const auto refined = static_cast<uint32_t>(int64_t{s} + step);
    // sqrt(n) = sqrt(mu) * 2^(32 - shift/2); n <= 2^48 means shift >= 14, a right shift.
    uint64_t root = refined >> ((shift >> 1) - 2);
    // Exact integer correction of the last unit (the estimate is within +-1).
    while ((root + 1u) * (root + 1u) <= n) ++root;
    while (root * root > n) --root;
    return static_cast<uint32_t>(root);
}

}  // namespace

Q16 sin(BinAngle a) { return sin_of_counts(a.counts()); }
Q16 cos(BinAngle a) { return sin_of_counts(a.counts() + kQuarterTurn); }
Q16 sin(Q16 radians) { return sin(BinAngle::from_radians(radians)); }
Q16 cos(Q16 radians) { return cos(BinAngle::from_radians(radians)); }
SinCos<Q16> sincos(BinAngle a) {
    return SinCos<Q16>{sin_of_counts(a.counts()), sin_of_counts(a.counts() + kQuarterTurn)};
}
SinCos<Q16> sincos(Q16 radians) { return sincos(BinAngle::from_radians(radians)); }

Q16 atan2(Q16 y, Q16 x) {
    return angle_of(magnitude(y.raw()), magnitude(x.raw()), y.raw() < 0, x.raw() < 0);
}

BinAngle atan2_angle(Q16 y, Q16 x) {
    const uint32_t a = angle_magnitude_q30(magnitude(y.raw()), magnitude(x.raw()), x.raw() < 0);
    // Q30 radians -> counts: times 2^32 / (2 pi) / 2^30 = 2 / pi, the constant in Q32.
    constexpr uint64_t kCountsPerQ30RadQ32 = 2734261102u;  // round(2 / pi * 2^32)
    const auto counts = static_cast<uint32_t>((uint64_t{a} * kCountsPerQ30RadQ32 + (uint64_t{1} << 31)) >> 32);
    return BinAngle::from_counts(y.raw() < 0 ? 0u - counts : counts);
}

// round(sqrt(raw * 2^16)): the Q16 square root, exactly rounded.
Q16 sqrt(Q16 x) {
    if (x.raw() <= 0) return Q16::zero();
    const uint64_t n = uint64_t{static_cast<uint32_t>(x.raw())} << 16;
    uint32_t root = sqrt_floor(n);
    // Round up when n > (root + 1/2)^2, i.e. n - root^2 > root (integers).
    if (n - uint64_t{root} * root > root) ++root;
    return Q16::from_raw(static_cast<int32_t>(root));
}

Q16 acos(Q16 x) {
    const int32_t raw = x.raw();
    if (raw >= Q16::kOneRaw) return Q16::zero();
    if (raw <= -Q16::kOneRaw) return Q16::from_raw(kPiQ16);
    const uint32_t ax = magnitude(raw);  // < 2^16
    // 1 - x^2 = (1 - |x|)(1 + |x|) exactly, in Q32 (<= 2^32).
    const uint64_t one_minus_sq = uint64_t{Q16::kOneRaw - ax} * (Q16::kOneRaw + ax);
    const uint32_t leg_y = sqrt_floor(one_minus_sq << 16);  // sqrt(1 - x^2), Q24
    const uint32_t leg_x = ax << 8;                         // |x|, Q24
    return angle_of(leg_y, leg_x, false, raw < 0);
}

// 1/x = 2^32 / raw in raw units, rounded to nearest (ties away from zero), saturated.
// One 32-bit division of 2^32 - 1, then the remainder is corrected for the missing 1.
Q16 reciprocal(Q16 x) {
    const int32_t raw = x.raw();
    const uint32_t d = magnitude(raw);
    if (d == 0u) return Q16::max();
    if (d == 1u) return raw < 0 ? Q16::min() : Q16::max();  // 2^32 does not fit a word
    uint32_t quotient = 0xFFFFFFFFu / d;
    uint32_t remainder = 0xFFFFFFFFu - quotient * d + 1u;  // of 2^32, in [1, d]
    if (remainder == d) {
        ++quotient;
        remainder = 0u;
    }
    if (remainder >= d - remainder) ++quotient;  // 2 * remainder >= d, without overflow
    return signed_q16(quotient, raw < 0);
}

}  // namespace mht
