// The options of mht_tracker's subcommands and their implementations (tracker_cli.cpp parses,
// these run). Both throw InputError for bad input.
#pragma once

#include <memory>
#include <ostream>
#include <string>

#include "host_sim/vision/ball_tracker.hpp"
#include "host_sim/vision/frame_source.hpp"

namespace mht::vision {

struct ColourOptions {
    double ball_hue_deg = -1;  // required
    double hue_tolerance_deg = 14;
    int min_saturation = 70;
    int min_value = 35;
    bool learn_histogram = false;
};

struct TrackOptions {
    std::string images, video, camera;  // exactly one
    std::string intrinsics;
    std::string calibration;
    std::string pan_log;   // CSV with frame,pan_deg[,tilt_deg]: recorded pan-tilt feedback
    std::string csv = "-";
    std::string can_interface;  // SocketCAN interface for LeaderMeasurement frames
    std::string can_log;        // candump -L log of the same frames
    std::string key_file;       // robot key (mht_ctl's --key format): sign the --can frames
    double ball_radius_m = 0;
    double fps = 0;        // 0: 30 for images, the file's rate for a video
    int max_frames = 0;    // 0: all (a camera runs until its stream ends)
    int threads = 0;       // OpenCV threads, 0 = OpenCV's default
    bool quiet = false;    // --quiet: no summary line on stderr
    ColourOptions colour;
};

struct CalibrateOptions {
    std::string pairs;                  // CSV range_m,radius_px
    std::string images, video;          // or a calibration sequence...
    std::string ranges;                 // ...with its known ranges: CSV frame,<range column>
    std::string range_column = "range_m";
    std::string intrinsics;
    std::string out;                    // calibration JSON
    int degree = 2;
    int min_quality = 120;              // frames below it are left out of the fit
    double fps = 0;
    ColourOptions colour;
};

// Shared by both subcommands.
BallTrackerConfig tracker_config_from(const ColourOptions& colour);
std::unique_ptr<FrameSource> open_frame_source(const std::string& images, const std::string& video,
                                               const std::string& camera, double fps, int max_frames);

int run_track(const TrackOptions& options, std::ostream& out, std::ostream& err);
int run_calibrate(const CalibrateOptions& options, std::ostream& out, std::ostream& err);

}  // namespace mht::vision
