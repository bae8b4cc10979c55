#include "tests/host_sim/vision/vision_test_support.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <limits>

#include <unistd.h>

#include "host_sim/vision/pan_tilt.hpp"

namespace mht::vision::test {

// One OpenCV thread in every vision test: ctest runs tests side by side on two cores.
const bool kSingleThreaded = [] {
    cv::setNumThreads(1);
    return true;
}();

double FrameRecord::range_error_fraction() const {
    return std::abs(measurement.range_m - true_range_m) / true_range_m;
}

double FrameRecord::bearing_error_deg() const {
    return std::abs(wrap_angle(measurement.bearing_rad - true_bearing_deg * M_PI / 180.0)) * 180.0 / M_PI;
}

std::vector<FrameRecord> run_sequence(const SequenceOptions& o) {
    const LeaderScript script(o.script);
    const Intrinsics k = default_intrinsics_640x480();
    const SyntheticCamera camera(k, k.width, k.height);
    LeaderPipelineConfig config;
    config.tracker = o.tracker;
    config.tracker.colour.hue_deg = o.script.ball_hue_deg;
    config.intrinsics = k;
    config.ball_radius_m = o.script.ball_radius_m;
    config.calibration = o.calibration;
    LeaderPipeline pipeline(config);
    PanTiltUnit unit;
    const PanTiltController controller;

    std::vector<FrameRecord> records;
    const int frames = static_cast<int>(std::lround(o.script.duration_s * o.fps));
    for (int i = 0; i < frames; ++i) {
        FrameRecord r;
        r.frame = i;
        r.t = i / o.fps;
        SyntheticScene scene = script.scene(r.t);
        scene.ball_present = o.ball_present;
        scene.spheres.insert(scene.spheres.end(), o.extra_spheres.begin(), o.extra_spheres.end());
        scene.panels.insert(scene.panels.end(), o.extra_panels.begin(), o.extra_panels.end());
        CameraPose pose;
        pose.position = {0, 0, o.script.camera_height_m};
        pose.yaw_rad = unit.pan_deg() * M_PI / 180.0;
        pose.tilt_rad = unit.tilt_deg() * M_PI / 180.0;
        r.pan_deg = unit.pan_deg();
        const cv::Mat image = camera.render(scene, pose, o.effects, static_cast<uint64_t>(i), &r.truth);
        const cv::Vec3d ball = script.ball_position(r.t);
        r.true_range_m = std::hypot(ball[0], ball[1]);
        r.true_bearing_deg = std::atan2(ball[1], ball[0]) * 180.0 / M_PI;
        r.occluded_by_script = script.occluded_by_script(r.t);

        const PipelineOutput out = pipeline.process(image, i, r.t, {pose.yaw_rad, pose.tilt_rad});
        r.measurement = out.measurement;
        r.measured_radius_px = out.track.fit.radius_px;
        r.measured_centre_px = out.track.fit.centre_px;
        if (o.pan_follow) {
            controller.update(out.track.locked, out.bearing_offset_deg, out.elevation_offset_deg, unit);
            unit.step(1.0 / o.fps);
        }
        records.push_back(r);
    }
    return records;
}

double quantile(std::vector<double> values, double p) {
    if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
    std::sort(values.begin(), values.end());
    const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(values.size())));
    return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
}

TempDir::TempDir(const std::string& tag) {
    static std::atomic<int> counter{0};
    path_ = (std::filesystem::temp_directory_path() /
             ("mht_vision_" + tag + "_" + std::to_string(getpid()) + "_" + std::to_string(counter++)))
                .string();
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
}

}  // namespace mht::vision::test
