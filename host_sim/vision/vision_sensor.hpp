// The vision sensor for the closed loop (mht_sim --sensor vision): the synthetic camera on a
// pan-tilt unit on the robot, the leader tracker, and the centring controller.
//
// Call update() at the simulator's rate with the true robot and ball poses. The pan-tilt unit
// moves continuously; at each camera frame (fps) the camera renders from the robot's pose plus
// its mount and pan/tilt, the tracker measures, the controller commands the unit, and the
// reading carries a new measurement, re-expressed about the chassis centre (the firmware's r
// and gamma). mht_sim --sensor vision uses it through vision_leader_camera.hpp and
// vision_leader_sensor.hpp.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "host_sim/vision/leader_pipeline.hpp"
#include "host_sim/vision/pan_tilt.hpp"
#include "host_sim/vision/pan_tilt_search.hpp"
#include "host_sim/vision/synthetic_camera.hpp"

namespace mht::vision {

struct RobotPose {
    double x = 0, y = 0;   // m, world
    double heading = 0;    // rad, CCW from +X
    double pitch = 0;      // rad, positive nose down (conventions.hpp); tilts the camera
};

struct VisionSensorConfig {
    Intrinsics intrinsics = default_intrinsics_640x480();  // width/height must be set
    cv::Vec3d mount{0.25, 0.0, 0.6};  // pan axis / optical centre in the chassis frame, m
    double fps = 30;
    double ball_radius_m = 0.1;
    double ball_hue_deg = 15, ball_saturation = 0.85, ball_value = 0.9;
    BallTrackerConfig tracker;        // colour.hue_deg is set from ball_hue_deg
    std::optional<RangeCalibration> calibration;
    PanTiltLimits pan_tilt;
    PanTiltControllerConfig controller;
    PanTiltSearchConfig search;
    ImageEffects effects;
    uint64_t noise_seed = 0;           // image noise of frame i is seeded with (noise_seed << 32) + i
    std::vector<SphereObject> spheres;  // static distractors, world
    std::vector<PanelObject> panels;
};

struct VisionReading {
    bool new_frame = false;          // a frame was taken in this update
    TrackerMeasurement leader;       // about the chassis centre; quality 0 = not seen
    RenderTruth truth;               // what the frame showed (for tests and plots)
    double pan_deg = 0, tilt_deg = 0;
};

class VisionSensor {
public:
    explicit VisionSensor(const VisionSensorConfig& config);

    // Advances the pan-tilt unit to t and takes a frame if one is due (every 1/fps).
    VisionReading update(double t, const RobotPose& robot, const cv::Vec3d& ball_world);
    // Advances the unit to t and takes a frame now, whatever the schedule (for a caller that
    // keeps its own frame clock, like VisionLeaderCamera).
    VisionReading capture(double t, const RobotPose& robot, const cv::Vec3d& ball_world);
    const PanTiltUnit& pan_tilt() const { return unit_; }
    const cv::Mat& last_frame() const { return frame_; }

private:
    void advance_unit(double t);

    VisionSensorConfig config_;
    SyntheticCamera camera_;
    LeaderPipeline pipeline_;
    PanTiltUnit unit_;
    PanTiltController controller_;
    PanTiltSearch search_;
    double last_t_ = 0, next_frame_t_ = 0;
    bool started_ = false;
    int frame_index_ = 0;
    cv::Mat frame_;
};

}  // namespace mht::vision
