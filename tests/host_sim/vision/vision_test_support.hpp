// Shared by the vision tests: run a scripted synthetic sequence through the tracker (with or
// without the pan-tilt unit in the loop) and collect per-frame truth and measurement.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "host_sim/vision/leader_pipeline.hpp"
#include "host_sim/vision/leader_script.hpp"
#include "host_sim/vision/synthetic_camera.hpp"

namespace mht::vision::test {

struct FrameRecord {
    int frame = 0;
    double t = 0;
    double true_range_m = 0, true_bearing_deg = 0;
    RenderTruth truth;
    bool occluded_by_script = false;
    TrackerMeasurement measurement;
    double measured_radius_px = 0;
    cv::Point2d measured_centre_px;
    double pan_deg = 0;
    double range_error_fraction() const;  // |measured - true| / true
    double bearing_error_deg() const;
};

struct SequenceOptions {
    LeaderScriptConfig script;
    ImageEffects effects;
    double fps = 30;
    bool pan_follow = false;
    std::optional<RangeCalibration> calibration;
    BallTrackerConfig tracker;  // colour.hue_deg is taken from the script
    bool ball_present = true;
    std::vector<SphereObject> extra_spheres;  // static, added to the script's scene
    std::vector<PanelObject> extra_panels;
};

std::vector<FrameRecord> run_sequence(const SequenceOptions& options);

// The p-quantile (0..1) of values (nearest rank); NaN if empty.
double quantile(std::vector<double> values, double p);

// A temporary folder removed at destruction.
class TempDir {
public:
    explicit TempDir(const std::string& tag);
    ~TempDir();
    const std::string& path() const { return path_; }
    std::string file(const std::string& name) const { return path_ + "/" + name; }

private:
    std::string path_;
};

}  // namespace mht::vision::test
