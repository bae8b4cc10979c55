// CLI11 checks the host programs share: a finite number in a range (NaN and inf refused, the
// unit in the message and in --help), and an unsigned integer given without a sign.
#pragma once

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace mht::cli {

// A number as a user writes it (600, not 600.000000).
inline std::string number_text(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return b;
}

// A CLI11 check that a number is finite and in [lo, hi]; help shows "in [lo, hi] UNIT".
inline CLI::Validator finite_in(double lo, double hi, const std::string& unit) {
    char desc[96];
    std::snprintf(desc, sizeof desc, "in [%g, %g]%s%s", lo, hi, unit.empty() ? "" : " ", unit.c_str());
    return CLI::Validator(
        [lo, hi, unit](std::string& text) -> std::string {
            char* end = nullptr;
            const double v = std::strtod(text.c_str(), &end);
            if (end == text.c_str() || *end != '\0' || !std::isfinite(v)) return "'" + text + "' is not a finite number";
            if (v < lo || v > hi) {
                char b[128];
                std::snprintf(b, sizeof b, "%g is out of range [%g, %g]%s%s", v, lo, hi, unit.empty() ? "" : " ", unit.c_str());
                return b;
            }
            return "";
        },
        desc);
}

// Like finite_in, but the lower bound itself is refused (a duration of 0 is no run).
inline CLI::Validator finite_above(double lo, double hi, const std::string& unit) {
    char desc[96];
    std::snprintf(desc, sizeof desc, "in (%g, %g] %s", lo, hi, unit.c_str());
    const CLI::Validator inside = finite_in(lo, hi, unit);
    return CLI::Validator(
        [inside, lo, hi, unit](std::string& text) -> std::string {
            std::string copy = text;
            if (std::string e = inside(copy); !e.empty()) {
                if (e.find("out of range") == std::string::npos) return e;
                char b[128];
                std::snprintf(b, sizeof b, "%s is out of range (%g, %g] %s", text.c_str(), lo, hi, unit.c_str());
                return b;
            }
            if (std::strtod(text.c_str(), nullptr) > lo) return "";
            char b[96];
            std::snprintf(b, sizeof b, "must be more than %g %s", lo, unit.c_str());
            return b;
        },
        desc);
}

// An unsigned integer written without a sign (CLI11 would wrap "-1" to 2^64-1).
inline CLI::Validator unsigned_integer() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
                return "'" + text + "' is not a non-negative whole number";
            return "";
        },
        "0 .. 2^64-1");
}

}  // namespace mht::cli
