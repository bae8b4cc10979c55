#include "firmware/control/posture_law.hpp"

namespace mht {

template LegInverseResult<Q16> leg_damped_inverse(Q16, const LegTrig<Q16>&,
                                                  const LegDampingParams<Q16>&, Q16, Q16);
template PostureCommand<Q16> posture_law(const ChassisGeometry<Q16>&,
                                         const PostureLawParams<Q16>&,
                                         const PostureSetpoint<Q16>&, const PostureEstimate<Q16>&,
                                         const LegState<Q16> (&)[kLegCount], Q16);

}  // namespace mht
