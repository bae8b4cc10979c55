// The MHT's geometry, postures and performance envelope: the numbers every part of the project uses.
//
// The paper gives none of the geometry; these defaults are assumptions, documented here and
// overridable for the real robot through the parameter set. The firmware converts them to its
// number type; the plants and the MJCF generator read the same constants, so the model the
// controller assumes and the model it is tested against are one source.
#pragma once

namespace mht {

struct RobotGeometry {
    double wheel_radius_m;   // r_w
    double half_track_m;     // c: half the left-right wheel distance
    double hip_x_m;          // hips at (+-hip_x, +-hip_y) from the chassis centre
    double hip_y_m;
    double thigh_m;          // L1
    double shank_m;          // L2
    double mass_kg;
};

inline constexpr RobotGeometry kDefaultGeometry{0.10, 0.28, 0.30, 0.28, 0.28, 0.28, 40.0};

// A posture: chassis pitch and roll, chassis height (hip axes above the ground) and the
// front-to-rear distance between wheel contacts, split evenly about the chassis centre.
struct PostureSpec {
    double pitch_rad;
    double roll_rad;
    double height_m;
    double wheel_separation_m;
};

inline constexpr PostureSpec kNeutralPosture{0.0, 0.0, 0.38, 0.60};
inline constexpr PostureSpec kSteeringPosture{0.0, 0.0, 0.409, 0.450};
inline constexpr PostureSpec kRampPosture{0.0, 0.0, 0.409, 0.930};

// Open-loop full-command figures in the steering posture.
struct PerformanceEnvelope {
    double max_speed_mps;
    double max_turn_rate_radps;
};

inline constexpr double kDegToRad = 0.017453292519943295;
inline constexpr PerformanceEnvelope kPhysicalEnvelope{0.44, 18.0 * kDegToRad};
inline constexpr PerformanceEnvelope kLmsEnvelope{1.4, 22.0 * kDegToRad};

// The firmware's fixed control rate.
inline constexpr double kControlRateHz = 100.0;
inline constexpr double kControlPeriodS = 1.0 / kControlRateHz;

}  // namespace mht
