// A pan-tilt unit like the paper's FLIR PTU-D46-17.5 and the controller that keeps the ball
// centred.
//
// The unit is driven in rate mode (as the PTU-D46's velocity control): each axis accelerates
// toward the commanded rate within an acceleration limit, runs at most at the maximum rate,
// and stops at its travel limits. Its position feedback is quantised to the unit's resolution.
// Default limits (PTU-D46-17 class, from the vendor's published figures; assumptions until a
// real unit is characterised): pan +-159 deg, tilt -47..+31 deg, 300 deg/s, 0.0514 deg steps;
// the acceleration (1000 deg/s^2) is a conservative setting of the unit's programmable one.
#pragma once

namespace mht::vision {

struct PanTiltLimits {
    double pan_min_deg = -159, pan_max_deg = 159;
    double tilt_min_deg = -47, tilt_max_deg = 31;
    double max_rate_dps = 300;
    double max_accel_dps2 = 1000;
    double resolution_deg = 0.0514;
};

class PanTiltUnit {
public:
    explicit PanTiltUnit(const PanTiltLimits& limits = {}) : limits_(limits) {}

    void command_rates(double pan_rate_dps, double tilt_rate_dps);
    void step(double dt_s);  // advance the axes by dt
    void set_position(double pan_deg, double tilt_deg);  // e.g. homing

    // Feedback, quantised to the resolution (what the unit reports).
    double pan_deg() const;
    double tilt_deg() const;
    double pan_rate_dps() const { return pan_rate_; }
    double tilt_rate_dps() const { return tilt_rate_; }
    const PanTiltLimits& limits() const { return limits_; }

private:
    PanTiltLimits limits_;
    double pan_ = 0, tilt_ = 0;            // deg
    double pan_rate_ = 0, tilt_rate_ = 0;  // deg/s
    double pan_rate_cmd_ = 0, tilt_rate_cmd_ = 0;
};

// Proportional centring: rate = gain * (the ball's angle off the optical axis), with a small
// dead band so the unit does not hunt on pixel noise. With no lock it holds still; finding
// the ball then is PanTiltSearch's (pan_tilt_search.hpp), which looks still, one view at a time.
struct PanTiltControllerConfig {
    double gain_per_s = 4.0;    // 1/s: a 0.25 s time constant, well inside 30 fps
    double dead_band_deg = 0.3;
    bool control_tilt = true;
};

class PanTiltController {
public:
    explicit PanTiltController(const PanTiltControllerConfig& config = {}) : config_(config) {}

    // Offsets of the ball from the optical axis (positive = left / up), degrees.
    void update(bool locked, double bearing_offset_deg, double elevation_offset_deg,
                PanTiltUnit& unit) const;

private:
    PanTiltControllerConfig config_;
};

}  // namespace mht::vision
