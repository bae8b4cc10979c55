// The sine and cosine of one angle, as sincos() returns them for every number type
// (fixed_math.hpp, float_math.hpp): callers that need both share one range reduction.
#pragma once

namespace mht {

template <class T>
struct SinCos {
    T sin{};
    T cos{};
};

}  // namespace mht
