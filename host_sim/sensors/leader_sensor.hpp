// The leader sensor seam of SimSession (mht_sim/mht_plant --sensor): whatever measures the
// leader — the range/bearing noise model (LeaderCamera, "--sensor model") or the synthetic
// camera + tracker + pan-tilt unit (host_sim/vision, "--sensor vision") — is asked for a frame
// at its own capture times with the true poses of that instant, and delivers frames late,
// the newest one read by the control step. A frame with quality 0 is "no leader seen": the
// firmware ignores it and, after timeout.leader, goes LEADER_LOST.
//
// Leader faults (host_sim/faults/) act on what the sensor delivers, so they apply to either.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>

#include "host_sim/sensors/leader_camera.hpp"

namespace mht::sim {

// The truth at a capture instant (session time), world frame, horizontal plane.
struct LeaderTruth {
    double robot_x_m = 0, robot_y_m = 0, robot_heading_rad = 0;
    double robot_pitch_rad = 0;  // chassis pitch, nose down positive; tips a camera on the robot
    double leader_x_m = 0, leader_y_m = 0;
    double range_m = 0, bearing_rad = 0;  // leader about the chassis centre
    // False when another robot stands in the line of sight (a formation): no ball in the image.
    bool line_of_sight = true;
};

class LeaderSensor {
public:
    virtual ~LeaderSensor() = default;
    virtual double next_capture_time() const = 0;
    // Takes the frame due at next_capture_time() from the truth at that instant.
    virtual void capture(const LeaderTruth& truth) = 0;
    // The newest frame whose delivery time has passed, if any was ever delivered.
    virtual std::optional<CameraFrame> newest_delivered(double now_s) = 0;
};

// "--sensor model": LeaderCamera's noisy range and bearing.
class ModelLeaderSensor final : public LeaderSensor {
public:
    explicit ModelLeaderSensor(uint64_t seed) : camera_(seed, 0.0) {}
    double next_capture_time() const override { return camera_.next_capture_time(); }
    void capture(const LeaderTruth& t) override { camera_.capture(t.range_m, t.bearing_rad, t.line_of_sight); }
    std::optional<CameraFrame> newest_delivered(double now_s) override { return camera_.newest_delivered(now_s); }

private:
    LeaderCamera camera_;
};

// Builds a run's leader sensor from its seed; empty = ModelLeaderSensor.
using LeaderSensorFactory = std::function<std::unique_ptr<LeaderSensor>(uint64_t seed)>;

}  // namespace mht::sim
