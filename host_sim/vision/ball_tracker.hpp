// The leader ball tracker: CamShift on the hue back-projection between frames, colour
// thresholding and contours for the blob, the sub-pixel edge/cone fit for centre and radius,
// a quality figure, and lost-ball detection with whole-image re-acquisition.
//
// States: SEARCHING (no lock: every frame searches the whole image for ball-coloured blobs,
// largest first, and locks on the first whose edge fit is good enough) and TRACKING (CamShift
// moves the window over a region of interest around the last one; a frame whose fit fails
// drops back to SEARCHING and searches the whole image in that same frame, so a ball that
// reappears anywhere is found on the first frame it is clean).
//
// Quality, 0..255 (the leader measurement's quality byte in firmware/core/step_io.hpp):
//   255 * (edge inliers / rays cast) * 1 / (1 + rms_px^2) * size score
// where the size score ramps from 0 at min_radius_px to 1 at 3 * min_radius_px. 0 means no
// usable measurement (range and bearing are meaningless); a partially hidden ball scores about
// its visible fraction of the rim. A lock needs at least accept_quality, edges over at least
// min_arc_deg of the rim, and a fitted ball that contains the blob.
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "host_sim/vision/ball_colour.hpp"
#include "host_sim/vision/ball_edge_fit.hpp"
#include "host_sim/vision/intrinsics.hpp"

namespace mht::vision {

struct BallTrackerConfig {
    BallColourModel colour;
    bool learn_histogram = false;  // rebuild the hue histogram from the first lock's pixels
    double min_radius_px = 3.0;    // smaller blobs are noise, not a ball
    double max_radius_fraction = 0.45;  // of the image height
    int accept_quality = 60;
    double min_arc_deg = 150;  // the fit's inlier edges must span this much of the rim
};

enum class TrackerState : uint8_t { Searching, Tracking };

struct TrackResult {
    bool locked = false;       // a good measurement this frame
    uint8_t quality = 0;       // 0..255, 0 when not locked
    BallFit fit;               // valid when locked
    bool searched_whole_image = false;
    cv::RotatedRect camshift_box;  // CamShift's window this frame (empty if it did not run)
};

class BallTracker {
public:
    BallTracker(const BallTrackerConfig& config, const Intrinsics& intrinsics);

    TrackResult process(const cv::Mat& bgr);  // one BGR CV_8UC3 frame
    TrackerState state() const { return state_; }
    const BallColourModel& colour() const { return colour_; }
    void reset();

private:
    bool track_in_window(const cv::Mat& bgr, TrackResult& result);
    bool search_whole_image(const cv::Mat& bgr, TrackResult& result);
    bool fit_contour(const cv::Mat& bgr, const cv::Mat& mask, cv::Point origin,
                     const std::vector<cv::Point>& contour, TrackResult& result) const;
    uint8_t quality_of(const BallFit& fit) const;
    void on_lock(const cv::Mat& bgr, const TrackResult& result, const cv::Rect& blob);

    BallTrackerConfig config_;
    Intrinsics intrinsics_;
    BallColourModel colour_;
    HueHistogram histogram_;
    bool histogram_learned_ = false;
    TrackerState state_ = TrackerState::Searching;
    cv::Rect window_;
    cv::Mat smoothed_, hsv_, mask_, probability_;  // scratch, reused between frames
};

}  // namespace mht::vision
