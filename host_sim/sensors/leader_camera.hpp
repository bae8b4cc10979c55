// The vision system: range and bearing of the leader, one frame every 1/30 s, delivered 50 ms
// after it was captured (the frame's age counts from capture), with noise
//   sigma_range = 1% of range + 1 cm,  sigma_bearing = 0.5 deg.
// The pan-tilt unit (the robot's FLIR PTU-D46-17.5, paper Fig. 5) points the camera at the
// leader: after each frame that saw the ball it slews towards the ball's bearing at most at
// its rate limit, and only within +-159 deg of the chassis axis. The ball is seen only inside
// the camera's field of view (62 deg, +-31 deg about the pan angle); a frame without it has
// quality 0 (the firmware ignores it). The bearing is the pan angle plus the ball's angle in
// the image, so it is the true bearing plus the noise whenever the ball is in view. Without the
// ball for search_dwell_s the unit searches: it looks at the last sighting +-40, +-80 ...
// deg in turn (within its range), dwelling search_dwell_s at each, until it sees the ball.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <optional>
#include <random>

#include "host_sim/sensors/noise_stream.hpp"

namespace mht::sim {

struct CameraParams {
    double frame_rate_hz = 30.0;
    double latency_s = 0.05;
    double range_sigma_fraction = 0.01;
    double range_sigma_m = 0.01;
    double bearing_sigma_rad = 0.5 * M_PI / 180.0;
    double pan_limit_rad = 159.0 * M_PI / 180.0;
    double half_field_of_view_rad = 31.0 * M_PI / 180.0;
    // The tracking loop's slew limit: below the unit's 300 deg/s (FLIR datasheet), as a
    // pan command loop at the frame rate would; assumed.
    double pan_rate_limit_radps = 60.0 * M_PI / 180.0;
    double search_step_rad = 40.0 * M_PI / 180.0;  // under the 62 deg field of view: no gap
    double search_dwell_s = 0.3;
};

struct CameraFrame {
    double capture_time_s;
    double range_m;
    double bearing_rad;
    uint32_t sequence;
    // The tracker's confidence (LeaderMeasurement::quality); 0 = no ball in this frame, the
    // firmware ignores it. This model always sees the leader when it delivers a frame.
    uint8_t quality = 200;
};

class LeaderCamera {
public:
    LeaderCamera(uint64_t seed, double first_capture_s, const CameraParams& params = {})
        : params_(params), rng_(make_stream(seed, SensorStream::Camera)), next_capture_(first_capture_s) {}

    double next_capture_time() const { return next_capture_; }
    const CameraParams& params() const { return params_; }

    // Takes the frame due at next_capture_time() from the true geometry at that instant.
    void capture(double true_range_m, double true_bearing_rad) {
        const double t = next_capture_;
        ++frame_index_;
        next_capture_ = first_ + static_cast<double>(frame_index_) / params_.frame_rate_hz;
        // The pan unit slewed towards the last seen bearing since the previous frame.
        const double slew = params_.pan_rate_limit_radps / params_.frame_rate_hz;
        pan_ = std::clamp(pan_ + std::clamp(pan_target_ - pan_, -slew, slew), -params_.pan_limit_rad,
                          params_.pan_limit_rad);
        if (std::abs(std::remainder(true_bearing_rad - pan_, 2.0 * M_PI)) > params_.half_field_of_view_rad) {
            pending_.push_back({t, 0.0, 0.0, ++sequence_, 0});  // the ball is out of the image
            search_next(t);
            return;
        }
        last_seen_s_ = t;
        search_index_ = 0;
        std::normal_distribution<double> unit(0.0, 1.0);
        const double sigma_r = params_.range_sigma_fraction * true_range_m + params_.range_sigma_m;
        const double range = std::max(0.0, true_range_m + sigma_r * unit(rng_));
        const double bearing = std::remainder(true_bearing_rad + params_.bearing_sigma_rad * unit(rng_), 2.0 * M_PI);
        pending_.push_back({t, range, bearing, ++sequence_});
        pan_target_ = bearing;
        sighting_ = bearing;
        target_since_s_ = t;
    }
    double pan_rad() const { return pan_; }

private:
    // The search pattern: sighting, +1, -1, +2, -2 ... steps, each for the dwell time once the
    // pan has arrived; outside the pan's range a step is skipped, after the widest it restarts.
    void search_next(double now_s) {
        if (now_s - last_seen_s_ < params_.search_dwell_s) return;
        const bool arrived = std::abs(pan_target_ - pan_) < 1e-9;
        if (!arrived || now_s - target_since_s_ < params_.search_dwell_s) return;
        for (int tries = 0; tries < 64; ++tries) {
            ++search_index_;
            const int k = (search_index_ + 1) / 2;
            const double offset = (search_index_ % 2 == 1 ? 1.0 : -1.0) * k * params_.search_step_rad;
            if (k * params_.search_step_rad > 2.0 * params_.pan_limit_rad) {
                search_index_ = 0;
                pan_target_ = std::clamp(sighting_, -params_.pan_limit_rad, params_.pan_limit_rad);
                break;
            }
            const double target = sighting_ + offset;
            if (std::abs(target) <= params_.pan_limit_rad) {
                pan_target_ = target;
                break;
            }
        }
        target_since_s_ = now_s;
    }

public:

    // The newest frame whose delivery time has passed, if any was ever delivered.
    std::optional<CameraFrame> newest_delivered(double now_s) {
        while (!pending_.empty() && pending_.front().capture_time_s + params_.latency_s <= now_s + 1e-9) {
            delivered_ = pending_.front();
            pending_.pop_front();
        }
        return delivered_;
    }

private:
    CameraParams params_;
    std::mt19937_64 rng_;
    double next_capture_;
    double first_ = next_capture_;
    uint64_t frame_index_ = 0;
    uint32_t sequence_ = 0;
    double pan_ = 0.0, pan_target_ = 0.0;  // rad, about the chassis axis
    double sighting_ = 0.0;                 // rad, the last bearing the ball was seen at
    double last_seen_s_ = 0.0, target_since_s_ = 0.0;
    int search_index_ = 0;
    std::deque<CameraFrame> pending_;
    std::optional<CameraFrame> delivered_;
};

}  // namespace mht::sim
