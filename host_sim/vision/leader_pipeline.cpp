#include "host_sim/vision/leader_pipeline.hpp"

#include <cmath>

namespace mht::vision {

LeaderPipeline::LeaderPipeline(const LeaderPipelineConfig& config)
    : config_(config), tracker_(config.tracker, config.intrinsics) {}

PipelineOutput LeaderPipeline::process(const cv::Mat& bgr, int frame, double t,
                                       const CameraPointing& pointing) {
    PipelineOutput out;
    out.track = tracker_.process(bgr);
    out.measurement.frame = frame;
    out.measurement.t = t;
    out.measurement.pan_rad = pointing.pan_rad;
    if (!out.track.locked) return out;

    const RangeCalibration* calibration = config_.calibration ? &*config_.calibration : nullptr;
    out.fix = locate_leader(out.track.fit, config_.ball_radius_m, calibration, config_.intrinsics, pointing);
    out.measurement.range_m = out.fix.range_m;
    out.measurement.bearing_rad = out.fix.bearing_rad;
    out.measurement.quality = out.track.quality;
    // Outside the calibrated span the range is an extrapolation, and a non-finite fix is no
    // fix: sent with quality 0, which the firmware ignores.
    const double r = out.track.fit.radius_px;
    const bool outside_span = calibration && !(r >= calibration->radius_min_px && r <= calibration->radius_max_px);
    if (outside_span || !(std::isfinite(out.fix.range_m) && out.fix.range_m > 0 && std::isfinite(out.fix.bearing_rad)))
        out.measurement.quality = 0;
    const cv::Vec3d& c = out.track.fit.direction;
    out.bearing_offset_deg = std::atan2(c[1], c[0]) * 180.0 / M_PI;
    out.elevation_offset_deg = std::atan2(c[2], std::hypot(c[0], c[1])) * 180.0 / M_PI;
    return out;
}

}  // namespace mht::vision
