// First-order filtered derivative s / (tau s + 1), used by the leader-follower law (on the
// error) and the joint PID (on the measured rate). Discretised backward Euler and written as
//   q_k = clamp((x_k - x_{k-1}) / dt, +-kDerivativeLimit)
//   d_k = d_{k-1} + alpha (q_k - d_{k-1}),   alpha = dt / (tau + dt)
// which is the recursion d_k (tau + dt) = tau d_{k-1} + x_k - x_{k-1} (for an unclamped q).
// tau = 0 is the plain difference quotient; dt <= 0 disables the derivative rather than
// dividing by zero. The first sample after reset() or reprime() only records x: no kick.
//
// Why this form and the Q16 specialisation: the steady-state gain is exactly 1 / dt whatever
// alpha's rounding, and in Q16 both the state and alpha are kept with 32 fraction bits. With
// alpha and the state rounded to Q16, a decaying derivative (after a leader jump, say) drifts
// by 0.5 LSB / alpha of alpha per tick: 1e-3 relative after 20 ticks at tau = 0.05 s, which
// a derivative gain hands straight to the output.
#pragma once

#include <cstdint>

#include "firmware/math/q16.hpp"
#include "firmware/math/scalar.hpp"

namespace mht {

// Units of x per second. Bounds the state so the Q16 arithmetic below cannot overflow, far
// above anything physical (8 km/s of leader motion).
inline constexpr double kDerivativeLimit = 8192.0;

template <class T>
struct DerivativeCoefficients {
    T alpha{};
    T inverse_dt{};
};

template <class T>
constexpr DerivativeCoefficients<T> derivative_coefficients(T tau, T dt) {
    if (!(dt > zero<T>())) return DerivativeCoefficients<T>{};
    const T tau_pos = max_of(tau, zero<T>());
    return DerivativeCoefficients<T>{dt / (tau_pos + dt), num<T>(1.0) / dt};
}

template <class T>
class FilteredDerivative {
public:
    constexpr void reset() { *this = FilteredDerivative{}; }
    // Forget the last sample but keep the filtered state: the next sample contributes no
    // difference (a jump that is not motion: a setpoint step, a dropout) and the state decays.
    constexpr void reprime() { primed_ = false; }
    constexpr T update(T x, const DerivativeCoefficients<T>& c) {
        const T limit = num<T>(kDerivativeLimit);
        const T quotient = primed_ ? clamp_abs((x - last_) * c.inverse_dt, limit) : zero<T>();
        last_ = x;
        primed_ = true;
        state_ = state_ + c.alpha * (quotient - state_);
        return state_;
    }
    constexpr T value() const { return state_; }

private:
    bool primed_ = false;
    T state_{};
    T last_{};
};

// alpha in Q0.32 (2^32 = 1), rounded to nearest; 1/dt in Q16.
template <>
struct DerivativeCoefficients<Q16> {
    int64_t alpha_q32 = 0;
    Q16 inverse_dt{};
};

// round(n / d * 2^32) for 0 <= n <= d, 0 < d < 2^31, by restoring long division with 32-bit
// remainders only (no 64-bit division on the Cortex-M4 path).
constexpr int64_t ratio_q32(uint32_t n, uint32_t d) {
    if (n >= d) return int64_t{1} << 32;
    uint32_t rem = n;      // < d < 2^31, so rem << 1 fits
    uint64_t bits = 0;     // floor(n / d * 2^33): 32 fraction bits and one rounding bit
    for (int i = 0; i < 33; ++i) {
        rem <<= 1;
        const bool take = rem >= d;
        if (take) rem -= d;
        bits = (bits << 1) | (take ? 1u : 0u);
    }
    return static_cast<int64_t>((bits + 1u) >> 1);
}

template <>
constexpr DerivativeCoefficients<Q16> derivative_coefficients(Q16 tau, Q16 dt) {
    if (!(dt > Q16::zero())) return DerivativeCoefficients<Q16>{};
    const Q16 denominator = max_of(tau, Q16::zero()) + dt;
    return DerivativeCoefficients<Q16>{
        ratio_q32(static_cast<uint32_t>(dt.raw()), static_cast<uint32_t>(denominator.raw())),
        Q16::one() / dt};
}

// State in Q32.32. Ranges: |quotient|, |state| <= 2^13 * 2^32, so their difference taken to
// Q16 is below 2^31 and its product with alpha (<= 2^32) below 2^63. The quotient is exact
// before its clamp: two int32 raws multiply below 2^62.
template <>
class FilteredDerivative<Q16> {
public:
    constexpr void reset() { *this = FilteredDerivative{}; }
    constexpr void reprime() { primed_ = false; }
    constexpr Q16 update(Q16 x, const DerivativeCoefficients<Q16>& c) {
        constexpr int64_t kLimit = int64_t{8192} << 32;
        static_assert(kDerivativeLimit == 8192.0, "kLimit mirrors kDerivativeLimit");
        constexpr int64_t kHalf = int64_t{1} << 15;
        int64_t quotient = 0;
        if (primed_) {
            quotient = int64_t{q16_raw::opaque((x - last_).raw())} * q16_raw::opaque(c.inverse_dt.raw());
            // Inside the limit iff the high word is in [-2^13, 2^13): one compare on the
            // common path; the exact clamp otherwise.
            const auto hi = static_cast<int32_t>(static_cast<uint32_t>(static_cast<uint64_t>(quotient) >> 32));
            // cppcheck-suppress knownConditionTrueFalse ; cppcheck 2.10 keeps quotient's initial 0 here
            if (static_cast<uint32_t>(hi) + 8192u >= 16384u) {
                quotient = quotient > kLimit ? kLimit : (quotient < -kLimit ? -kLimit : quotient);
            }
        }
        last_ = x;
        primed_ = true;
        // |quotient| <= 2^45 and |state| <= 2^45 + 2^16 (each step moves the state at most
        // alpha <= 1 of the way to the quotient, plus half an LSB of Q16), so the gap in Q16
        // is below 2^31 and the product with alpha a 32 x 33-bit one.
        const auto gap_q16 = static_cast<int32_t>((quotient - state_q32_ + kHalf) >> 16);
        state_q32_ += (q16_raw::mul_by_fraction(gap_q16, c.alpha_q32) + kHalf) >> 16;
        return value();
    }
    constexpr Q16 value() const { return Q16::from_raw(q16_raw::round_q32(state_q32_)); }

private:
    bool primed_ = false;
    int64_t state_q32_ = 0;
    Q16 last_{};
};

}  // namespace mht
