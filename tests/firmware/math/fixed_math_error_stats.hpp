// Error bookkeeping for the fixed-point accuracy tests.
//
// Two figures per function, both in LSB (2^-16):
//   rounded  |got - round(exact * 2^16)|: distance to the exactly-rounded result, the figure
//            the accuracy contract (sin/cos/atan2 <= 2, sqrt <= 1, acos <= 4) is stated in;
//   real     |got - exact * 2^16|: includes the unavoidable 0.5 of rounding to the grid.
// The worst input is kept so a failure (or the report) says where it happened.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

namespace mht_test {

struct ErrorStats {
    struct Where {
        int64_t a = 0;  // input(s), raw units
        int64_t b = 0;
        int64_t got = 0;
        double exact = 0.0;  // raw units
    };
    double max_real = 0.0;
    int64_t max_rounded = 0;
    Where worst_real;     // where max_real occurred (first occurrence)
    Where worst_rounded;  // where max_rounded occurred (first occurrence)
    uint64_t points = 0;

    // exact_raw: the double reference already scaled to raw units (exact value * 2^16).
    void add(int64_t got, double exact_raw, int64_t a, int64_t b = 0) {
        ++points;
        const double real = std::fabs(static_cast<double>(got) - exact_raw);
        if (real > max_real) {
            max_real = real;
            worst_real = Where{a, b, got, exact_raw};
        }
        // Below half an LSB the result is the nearest grid point: rounded error 0.
        if (real < 0.5) return;
        const auto nearest = static_cast<int64_t>(std::round(exact_raw));
        const int64_t rounded = got > nearest ? got - nearest : nearest - got;
        if (rounded > max_rounded) {
            max_rounded = rounded;
            worst_rounded = Where{a, b, got, exact_raw};
        }
    }

    // Prints one line and records the figures as gtest properties (in the XML output).
    void report(const char* what) const {
        char line[400];
        std::snprintf(line, sizeof line,
                      "%s: %llu points; max %lld LSB vs exactly rounded (first at %lld,%lld: "
                      "got %lld, exact %.3f); max %.4f LSB vs exact (at %lld,%lld: got %lld, "
                      "exact %.4f)",
                      what, static_cast<unsigned long long>(points),
                      static_cast<long long>(max_rounded), static_cast<long long>(worst_rounded.a),
                      static_cast<long long>(worst_rounded.b),
                      static_cast<long long>(worst_rounded.got), worst_rounded.exact, max_real,
                      static_cast<long long>(worst_real.a), static_cast<long long>(worst_real.b),
                      static_cast<long long>(worst_real.got), worst_real.exact);
        std::printf("%s\n", line);
        std::fflush(stdout);
        ::testing::Test::RecordProperty("max_error_lsb", std::to_string(max_rounded));
        ::testing::Test::RecordProperty("max_error_real_lsb", std::to_string(max_real));
        ::testing::Test::RecordProperty("summary", line);
    }
};

// Sanitizer builds check for undefined behaviour, not accuracy; they run a strided subset of
// each exhaustive sweep so the host-asan test run stays short. The stride is odd and
// prime so every residue class (quadrant, octant, low bits) is still visited.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_UNDEFINED__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(undefined_behavior_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

constexpr uint32_t kExhaustiveStride = kSanitized ? 97u : 1u;

}  // namespace mht_test
