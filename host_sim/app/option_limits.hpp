// What mht_sim and mht_plant accept, and why (a value outside is refused with exit 2 before
// any work is done):
//   --range     0.2 .. 20 m     the FormationSetpoint frame's span (and the sensor's)
//   --bearing   -159 .. 159 deg the pan-tilt unit's reach: outside it the camera never sees the leader
//   --duration  > 0 .. 3600 s   one hour: the time series is kept in memory for the metrics
//   --seed      0 .. 2^64-1     no negative numbers (they would wrap)
//   fault times within the run: -set-up .. duration (manoeuvre time)
#pragma once

#include "host_sim/cli/option_checks.hpp"

namespace mht::sim {

inline constexpr double kMinRangeM = 0.2, kMaxRangeM = 20.0;
inline constexpr double kMaxBearingDeg = 159.0;
inline constexpr double kMaxDurationS = 3600.0;

using cli::finite_above;
using cli::finite_in;
using cli::number_text;
using cli::unsigned_integer;

}  // namespace mht::sim
