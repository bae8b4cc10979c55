// The libm side of the number-type interface: float and double overloads under the same
// names as the fixed-point functions, so generic laws call sin(x) for any T.
// Only the float/double comparison builds use these; the product build never does.
#pragma once

#include <cmath>

#include "firmware/math/sin_cos.hpp"

namespace mht {

inline float sin(float x) { return std::sin(x); }
inline float cos(float x) { return std::cos(x); }
inline SinCos<float> sincos(float x) { return SinCos<float>{std::sin(x), std::cos(x)}; }
inline float atan2(float y, float x) { return std::atan2(y, x); }
inline float sqrt(float x) { return x > 0.0f ? std::sqrt(x) : 0.0f; }
inline float acos(float x) { return std::acos(x < -1.0f ? -1.0f : (x > 1.0f ? 1.0f : x)); }
inline float reciprocal(float x) { return 1.0f / x; }

inline double sin(double x) { return std::sin(x); }
inline double cos(double x) { return std::cos(x); }
inline SinCos<double> sincos(double x) { return SinCos<double>{std::sin(x), std::cos(x)}; }
inline double atan2(double y, double x) { return std::atan2(y, x); }
inline double sqrt(double x) { return x > 0.0 ? std::sqrt(x) : 0.0; }
inline double acos(double x) { return std::acos(x < -1.0 ? -1.0 : (x > 1.0 ? 1.0 : x)); }
inline double reciprocal(double x) { return 1.0 / x; }

// fixed_math.hpp's binary-angle pair: for float and double the angle is the number itself.
inline float atan2_angle(float y, float x) { return std::atan2(y, x); }
inline double atan2_angle(double y, double x) { return std::atan2(y, x); }
inline float exact_angle(float radians) { return radians; }
inline double exact_angle(double radians) { return radians; }

}  // namespace mht
