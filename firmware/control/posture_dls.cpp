// The fixed-point instantiations of the contact rows and the stacked solve.
#include "firmware/control/posture_dls.hpp"
#include "firmware/control/posture_law_contact.hpp"

namespace mht {

template ContactGeometry<Q16> contact_geometry(const ChassisGeometry<Q16>&);
template ContactCentre<Q16> contact_centre(const ContactGeometry<Q16>&, int, const LegTrig<Q16>&);
template ContactAngle<Q16> contact_angle(Q16);
template ContactRows<Q16> contact_rows(const ContactGeometry<Q16>&, const LegAngles<Q16>&, const LegTrig<Q16>&,
                                       const ContactCentre<Q16>&, const ContactAngle<Q16>&);
template Q16 contact_tangent_speed(const ContactRows<Q16>&, const ContactAngle<Q16>&, const ContactCentre<Q16>&, Q16,
                                   Q16, Q16, Q16, const LegRates<Q16>&);
template Q16 contact_damping2(const LegDampingParams<Q16>&, Q16);
template ContactSolveResult<Q16> solve_contacts(const ContactSolveInput<Q16>&);
template PostureCommand<Q16> posture_law_contact(const ChassisGeometry<Q16>&, const ContactGeometry<Q16>&,
                                                 const PostureLawParams<Q16>&, const PostureSetpoint<Q16>&,
                                                 const PostureEstimate<Q16>&, const LegState<Q16> (&)[kLegCount],
                                                 const ContactTerrain<Q16>&, Q16);

}  // namespace mht
