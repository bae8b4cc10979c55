// Fixed-point elementary functions on Q16.16, written for the Cortex-M4: no 64-bit division,
// no table over 2 KiB, clamped domains. Accuracy against double (measured by
// tests/firmware/math/fixed_math_{sincos,atan2,sqrt,acos,reciprocal}_test.cpp): sin/cos/atan2 <= 2 LSB,
// sqrt <= 1 LSB, acos <= 4 LSB.
#pragma once

#include "firmware/math/angle.hpp"
#include "firmware/math/q16.hpp"
#include "firmware/math/sin_cos.hpp"

namespace mht {

// Angle in radians, any value (reduced internally); result in [-1, 1].
Q16 sin(Q16 radians);
Q16 cos(Q16 radians);
// Binary-angle forms: the natural input for wrapping angles (heading, wheel angle).
Q16 sin(BinAngle a);
Q16 cos(BinAngle a);
// Both, from one range reduction; each equal to the separate call's result.
SinCos<Q16> sincos(Q16 radians);
SinCos<Q16> sincos(BinAngle a);
// Radians in [-pi, pi]; atan2(0, 0) = 0.
Q16 atan2(Q16 y, Q16 x);
// The same angle as a binary angle, from the Q30 result before its rounding to Q16 (error
// <= 1.7e-6 rad, 0.11 LSB: the polynomial's alone): for an angle that is added to others and
// then fed to sincos, where the Q16 grid would add half an LSB (posture: contact_jacobian.hpp).
BinAngle atan2_angle(Q16 y, Q16 x);
// A Q16 angle as the type angles add in at full precision (BinAngle; float_math.hpp: the float
// itself), so generic laws can sum angles before one sincos.
inline BinAngle exact_angle(Q16 radians) { return BinAngle::from_radians(radians); }
// sqrt of a negative number is 0.
Q16 sqrt(Q16 x);
// The argument is clamped to [-1, 1]; result in [0, pi].
Q16 acos(Q16 x);
// 1/x, saturated; 1/0 = max.
Q16 reciprocal(Q16 x);

}  // namespace mht
