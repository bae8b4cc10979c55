#include "firmware/params/param_validation.hpp"

namespace mht {

template ParamStatus validate_params(const Params<Q16>&);
template ParamStatus set_param(Params<Q16>&, int, Q16);
template ParamStatus set_param(Params<Q16>&, const char*, Q16);
template bool get_param(const Params<Q16>&, const char*, Q16&);

}  // namespace mht
