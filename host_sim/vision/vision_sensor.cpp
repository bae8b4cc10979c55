#include "host_sim/vision/vision_sensor.hpp"

#include <cmath>

#include "host_sim/vision/input_error.hpp"

namespace mht::vision {
namespace {

LeaderPipelineConfig pipeline_config(const VisionSensorConfig& c) {
    LeaderPipelineConfig p;
    p.tracker = c.tracker;
    p.tracker.colour.hue_deg = c.ball_hue_deg;
    p.intrinsics = c.intrinsics;
    p.ball_radius_m = c.ball_radius_m;
    p.calibration = c.calibration;
    return p;
}

}  // namespace

VisionSensor::VisionSensor(const VisionSensorConfig& config)
    : config_(config),
      camera_(config.intrinsics, config.intrinsics.width, config.intrinsics.height),
      pipeline_(pipeline_config(config)),
      unit_(config.pan_tilt),
      controller_(config.controller),
      search_(config.search) {
    if (config.intrinsics.width <= 0 || config.intrinsics.height <= 0 || !(config.fps > 0)) {
        throw InputError("vision sensor: intrinsics need width and height, and fps must be positive");
    }
}

void VisionSensor::advance_unit(double t) {
    if (!started_) {
        started_ = true;
        last_t_ = next_frame_t_ = t;
    }
    if (t > last_t_) unit_.step(t - last_t_);
    last_t_ = std::max(last_t_, t);
}

VisionReading VisionSensor::update(double t, const RobotPose& robot, const cv::Vec3d& ball_world) {
    advance_unit(t);
    if (t + 1e-9 < next_frame_t_) {
        VisionReading reading;
        reading.pan_deg = unit_.pan_deg();
        reading.tilt_deg = unit_.tilt_deg();
        return reading;
    }
    next_frame_t_ += 1.0 / config_.fps;
    return capture(t, robot, ball_world);
}

VisionReading VisionSensor::capture(double t, const RobotPose& robot, const cv::Vec3d& ball_world) {
    advance_unit(t);
    VisionReading reading;
    reading.pan_deg = unit_.pan_deg();
    reading.tilt_deg = unit_.tilt_deg();

    // The camera's pose: the robot's, plus the mount, plus pan and tilt (and the chassis pitch,
    // nose down positive, which tips the camera down).
    const double ch = std::cos(robot.heading), sh = std::sin(robot.heading);
    CameraPose pose;
    pose.position = {robot.x + ch * config_.mount[0] - sh * config_.mount[1],
                     robot.y + sh * config_.mount[0] + ch * config_.mount[1], config_.mount[2]};
    pose.yaw_rad = robot.heading + reading.pan_deg * M_PI / 180.0;
    pose.tilt_rad = reading.tilt_deg * M_PI / 180.0 - robot.pitch;

    SyntheticScene scene;
    scene.ball.centre = ball_world;
    scene.ball.radius = config_.ball_radius_m;
    scene.ball.albedo = bgr_from_hsv(config_.ball_hue_deg, config_.ball_saturation, config_.ball_value);
    scene.spheres = config_.spheres;
    scene.panels = config_.panels;
    frame_ = camera_.render(scene, pose, config_.effects, (config_.noise_seed << 32) + static_cast<uint64_t>(frame_index_),
                           &reading.truth);

    const CameraPointing pointing{reading.pan_deg * M_PI / 180.0, reading.tilt_deg * M_PI / 180.0};
    const PipelineOutput out = pipeline_.process(frame_, frame_index_, t, pointing);
    // Without a lock the search turns the camera; with one, the centring controller.
    if (!search_.update(out.track.locked, 1.0 / config_.fps, unit_))
        controller_.update(out.track.locked, out.bearing_offset_deg, out.elevation_offset_deg, unit_);

    reading.new_frame = true;
    reading.leader = out.measurement;
    if (out.measurement.valid()) {
        const RangeBearing about_chassis = from_mount_to_chassis(
            {out.measurement.range_m, out.measurement.bearing_rad}, config_.mount[0], config_.mount[1]);
        reading.leader.range_m = about_chassis.range_m;
        reading.leader.bearing_rad = about_chassis.bearing_rad;
    }
    ++frame_index_;
    return reading;
}

}  // namespace mht::vision
