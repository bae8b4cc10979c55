// mht_tracker's command line: parsing only; the subcommands run in track_command.cpp and
// calibrate_command.cpp.
#include "host_sim/vision/tracker_cli.hpp"

#include "host_sim/cli/front_door.hpp"
#include "host_sim/cli/option_checks.hpp"

#include "host_sim/vision/cli_commands.hpp"
#include "host_sim/vision/input_error.hpp"

namespace mht::vision {
namespace {

void add_colour_options(CLI::App& command, ColourOptions& c) {
    command.add_option("--ball-hue", c.ball_hue_deg, "ball hue, degrees [0, 360) (red 0, green 120, blue 240)")
        ->required();
    command.add_option("--hue-tolerance", c.hue_tolerance_deg, "accepted hue half-width, degrees")
        ;
    command.add_option("--min-saturation", c.min_saturation, "saturation floor 0..255");
    command.add_option("--min-value", c.min_value, "value (brightness) floor 0..255");
    command.add_flag("--learn-histogram", c.learn_histogram,
                     "learn the hue histogram from the first detection (--ball-hue finds it)");
}

}  // namespace

int run_tracker_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
    cli::FrontDoor door("mht_tracker",
                        "mht_tracker: the vision leader tracker (CamShift ball tracking, range from the\n"
                        "apparent radius, bearing from the pixel offset plus the pan angle)",
                        out, err);
    CLI::App& app = door.app();
    app.require_subcommand(1);

    TrackOptions track;
    CLI::App* track_cmd = app.add_subcommand("track", "track the ball; CSV frame,t,range_m,bearing_deg,pan_deg,quality");
    track_cmd->add_option("--images", track.images, "folder of PNG/JPEG frames, sorted by name");
    track_cmd->add_option("--video", track.video, "video file");
    track_cmd->add_option("--camera", track.camera, "V4L2 camera: index (0) or device (/dev/video0)");
    track_cmd->add_option("--intrinsics", track.intrinsics, "JSON with fx, fy, cx, cy (pixels)")->required();
    track_cmd->add_option("--ball-radius", track.ball_radius_m, "ball radius, m")
        ->required()
        ->check(cli::finite_above(0, 5, "m"));
    track_cmd->add_option("--calibration", track.calibration, "range calibration JSON (mht_tracker calibrate)");
    track_cmd->add_option("--pan-log", track.pan_log, "CSV frame,pan_deg[,tilt_deg]: pan-tilt feedback per frame");
    track_cmd->add_option("--fps", track.fps, "frame rate for the t column, Hz (default: images 30, video the file's)")
        ->check(cli::finite_above(0, 1000, "Hz"));
    track_cmd->add_option("--frames", track.max_frames, "stop after N frames (0 = all)")->check(cli::finite_in(0, 1e9, "frames"));
    track_cmd->add_option("--threads", track.threads, "OpenCV threads (0 = default)")->check(cli::finite_in(0, 1024, "threads"));
    track_cmd->add_option("--csv", track.csv, "output CSV ('-' = standard output)");
    track_cmd->add_option("--can", track.can_interface, "send LeaderMeasurement frames on this SocketCAN interface");
    track_cmd->add_option("--can-log", track.can_log, "write the LeaderMeasurement frames as a candump -L log");
    track_cmd->add_option("--key", track.key_file,
                          "robot key file, 32 hex digits (mht_ctl --key): sign the --can frames (without it: unsigned)");
    add_colour_options(*track_cmd, track.colour);

    CalibrateOptions calibrate;
    CLI::App* calibrate_cmd = app.add_subcommand(
        "calibrate", "fit range = sum c_k / radius^k from (range, radius) pairs or a sequence with known ranges");
    calibrate_cmd->add_option("--pairs", calibrate.pairs, "CSV with columns range_m,radius_px");
    calibrate_cmd->add_option("--images", calibrate.images, "calibration frames (folder)");
    calibrate_cmd->add_option("--video", calibrate.video, "calibration video");
    calibrate_cmd->add_option("--ranges", calibrate.ranges, "CSV frame,range_m: known ranges of the sequence");
    calibrate_cmd->add_option("--range-column", calibrate.range_column, "column of --ranges to use")
        ;
    calibrate_cmd->add_option("--intrinsics", calibrate.intrinsics, "JSON with fx, fy, cx, cy");
    calibrate_cmd->add_option("--degree", calibrate.degree, "polynomial degree in 1/radius (1..3)")
        ;
    calibrate_cmd->add_option("--min-quality", calibrate.min_quality, "frames below this quality are left out")
        ;
    calibrate_cmd->add_option("--fps", calibrate.fps, "frame rate of an image folder, Hz (default 30)")
        ->check(cli::finite_above(0, 1000, "Hz"));
    calibrate_cmd->add_option("--out", calibrate.out, "calibration JSON to write")->required();
    calibrate_cmd->add_option("--ball-hue", calibrate.colour.ball_hue_deg, "ball hue, degrees (sequence)");
    calibrate_cmd->add_option("--hue-tolerance", calibrate.colour.hue_tolerance_deg, "hue half-width, degrees");
    calibrate_cmd->add_option("--min-saturation", calibrate.colour.min_saturation, "saturation floor 0..255");
    calibrate_cmd->add_option("--min-value", calibrate.colour.min_value, "value floor 0..255");

    door.add_verbosity_flags();
    return door.run(argc, argv, [&] {
        track.quiet = door.verbosity() == cli::Verbosity::Quiet;
        if (*track_cmd) return run_track(track, out, err);
        return run_calibrate(calibrate, out, err);
    });
}

}  // namespace mht::vision
