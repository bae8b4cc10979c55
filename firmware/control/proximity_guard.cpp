// The library's instances of the proximity guard: Q16 (product), float and double (comparison builds).
#include "firmware/control/proximity_guard.hpp"

namespace mht {

template bool proximity_guard(const ProximityGuardParams<Q16>&, Q16, Q16, Q16&);
template bool proximity_guard(const ProximityGuardParams<float>&, float, float, float&);
template bool proximity_guard(const ProximityGuardParams<double>&, double, double, double&);

}  // namespace mht
