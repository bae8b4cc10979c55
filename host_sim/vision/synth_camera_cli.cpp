// mht_synth_camera: renders a scripted leader sequence to an image folder with its ground
// truth, so tests and users can make sequences for mht_tracker.
//   DIR/frame_000000.png ...   the frames
//   DIR/intrinsics.json        the camera (fx, fy, cx, cy, width, height)
//   DIR/ground_truth.csv       frame,t,file,range_m,bearing_deg,pan_deg,tilt_deg,distance_m,
//                              u_px,v_px,radius_px,visible_fraction,in_frame
// range and bearing are horizontal, from the pan axis (the camera at the origin, robot heading
// +X). With --pan-follow the camera sits on the pan-tilt unit and the tracker steers it; the
// pan_deg/tilt_deg columns then feed `mht_tracker track --pan-log`.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "host_sim/cli/front_door.hpp"
#include "host_sim/cli/option_checks.hpp"
#include "host_sim/vision/input_error.hpp"
#include "host_sim/vision/leader_pipeline.hpp"
#include "host_sim/vision/leader_script.hpp"
#include "host_sim/vision/pan_tilt.hpp"
#include "host_sim/vision/pan_tilt_search.hpp"
#include "host_sim/vision/synthetic_camera.hpp"
#include "host_sim/vision/tracker_cli.hpp"

namespace mht::vision {
namespace {

struct SynthOptions {
    std::string out;
    LeaderScriptConfig script;
    ImageEffects effects;
    double fps = 30;
    int width = 640, height = 480;
    double hfov_deg = 62;
    std::vector<std::string> occlusions;  // START:DURATION
    bool pan_follow = false;
    std::string format = "png";
    bool quiet = false;  // --quiet: no summary line
};

Occlusion parse_occlusion(const std::string& text) {
    Occlusion o;
    if (std::sscanf(text.c_str(), "%lf:%lf", &o.start_s, &o.duration_s) != 2 || o.duration_s <= 0) {
        throw InputError("--occlude wants START:DURATION in seconds, got '" + text + "'");
    }
    return o;
}

int synthesise(SynthOptions o, std::ostream& out) {
    namespace fs = std::filesystem;
    if (o.format != "png" && o.format != "jpg") throw InputError("--format must be png or jpg");
    if (!(o.fps > 0) || o.width < 16 || o.height < 16 || !(o.hfov_deg > 1 && o.hfov_deg < 170)) {
        throw InputError("need fps > 0, width and height >= 16, 1 < hfov < 170 degrees");
    }
    for (const auto& text : o.occlusions) o.script.occlusions.push_back(parse_occlusion(text));
    const LeaderScript script(o.script);

    Intrinsics k;
    k.width = o.width;
    k.height = o.height;
    k.fx = k.fy = 0.5 * o.width / std::tan(0.5 * o.hfov_deg * M_PI / 180.0);
    k.cx = 0.5 * o.width - 0.5;
    k.cy = 0.5 * o.height - 0.5;
    std::error_code error;
    fs::create_directories(o.out, error);
    if (error) throw InputError("cannot create folder '" + o.out + "': " + error.message());
    save_intrinsics(k, (fs::path(o.out) / "intrinsics.json").string());

    const SyntheticCamera camera(k, o.width, o.height);
    LeaderPipelineConfig pipeline_config;
    pipeline_config.intrinsics = k;
    pipeline_config.ball_radius_m = o.script.ball_radius_m;
    pipeline_config.tracker.colour.hue_deg = o.script.ball_hue_deg;
    LeaderPipeline pipeline(pipeline_config);
    PanTiltUnit unit;
    const PanTiltController controller;
    PanTiltSearch search;

    std::ofstream truth_csv(fs::path(o.out) / "ground_truth.csv");
    if (!truth_csv) throw InputError("cannot write '" + o.out + "/ground_truth.csv'");
    truth_csv << "frame,t,file,range_m,bearing_deg,pan_deg,tilt_deg,distance_m,u_px,v_px,radius_px,"
                 "visible_fraction,in_frame\n";
    const int frames = static_cast<int>(std::lround(o.script.duration_s * o.fps));
    for (int i = 0; i < frames; ++i) {
        const double t = i / o.fps;
        CameraPose pose;
        pose.position = {0, 0, o.script.camera_height_m};
        pose.yaw_rad = unit.pan_deg() * M_PI / 180.0;
        pose.tilt_rad = unit.tilt_deg() * M_PI / 180.0;
        RenderTruth truth;
        const cv::Mat image = camera.render(script.scene(t), pose, o.effects, static_cast<uint64_t>(i), &truth);
        char name[32];
        std::snprintf(name, sizeof name, "frame_%06d.%s", i, o.format.c_str());
        if (!cv::imwrite((fs::path(o.out) / name).string(), image)) throw InputError("cannot write image " + std::string(name));

        const cv::Vec3d ball = script.ball_position(t);
        char line[256];
        std::snprintf(line, sizeof line, "%d,%.4f,%s,%.5f,%.4f,%.4f,%.4f,%.5f,%.3f,%.3f,%.4f,%.4f,%d\n", i, t, name,
                      std::hypot(ball[0], ball[1]), std::atan2(ball[1], ball[0]) * 180.0 / M_PI, unit.pan_deg(),
                      unit.tilt_deg(), truth.distance_m, truth.centre_px.x, truth.centre_px.y, truth.radius_px,
                      truth.visible_fraction, truth.ball_inside_frame ? 1 : 0);
        truth_csv << line;

        if (o.pan_follow) {
            const CameraPointing pointing{pose.yaw_rad, pose.tilt_rad};
            const PipelineOutput result = pipeline.process(image, i, t, pointing);
            if (!search.update(result.track.locked, 1.0 / o.fps, unit))
                controller.update(result.track.locked, result.bearing_offset_deg, result.elevation_offset_deg, unit);
            unit.step(1.0 / o.fps);
        }
    }
    if (!o.quiet) out << "mht_synth_camera: wrote " << frames << " frames to " << o.out << "\n";
    return 0;
}

}  // namespace

int run_synth_camera_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
    cli::FrontDoor door("mht_synth_camera",
                        "mht_synth_camera: render a scripted leader-ball sequence (images + ground truth)", out, err);
    CLI::App& app = door.app();
    SynthOptions o;
    LeaderScriptConfig& s = o.script;
    app.add_option("--out", o.out, "output folder")->required();
    app.add_option("--path", s.path, "approach | lateral | tour | FILE.csv (t,x,y world)");
    app.add_option("--duration", s.duration_s, "seconds")->check(cli::finite_above(0, 3600, "s"));
    app.add_option("--fps", o.fps, "frames per second")->check(cli::finite_above(0, 1000, "Hz"));
    app.add_option("--width", o.width, "pixels");
    app.add_option("--height", o.height, "pixels");
    app.add_option("--hfov", o.hfov_deg, "horizontal field of view, degrees")->check(cli::finite_above(1, 170, "deg"));
    app.add_option("--range-from", s.range_from_m, "m")->check(cli::finite_above(0, 100, "m"));
    app.add_option("--range-to", s.range_to_m, "m")->check(cli::finite_above(0, 100, "m"));
    app.add_option("--bearing-amplitude", s.bearing_amplitude_deg, "degrees")->check(cli::finite_in(0, 159, "deg"));
    app.add_option("--ball-radius", s.ball_radius_m, "m")->check(cli::finite_above(0, 5, "m"));
    app.add_option("--ball-hue", s.ball_hue_deg, "degrees")->check(cli::finite_in(0, 360, "deg"));
    app.add_option("--camera-height", s.camera_height_m, "m")->check(cli::finite_in(-10, 10, "m"));
    app.add_option("--ball-height", s.ball_height_m, "height of the ball's centre, m")->check(cli::finite_in(-10, 10, "m"));
    app.add_option("--distractors", s.distractors, "balls and panels of other colours")->check(CLI::Range(0, 100));
    app.add_option("--lighting", s.lighting_change, "lighting change amplitude")->check(cli::finite_in(0, 0.5, ""));
    app.add_option("--occlude", o.occlusions, "START:DURATION (s): an occluder hides the ball (repeatable)");
    app.add_option("--blur", o.effects.blur_sigma_px, "Gaussian blur sigma, px")->check(cli::finite_in(0, 50, "px"));
    app.add_option("--noise", o.effects.noise_sigma, "noise sigma, 8-bit levels")->check(cli::finite_in(0, 128, "levels"));
    app.add_option("--seed", s.seed, "distractor layout seed");
    app.add_option("--format", o.format, "png | jpg");
    app.add_flag("--pan-follow", o.pan_follow, "camera on the pan-tilt unit, steered by the tracker");
    door.add_verbosity_flags();
    return door.run(argc, argv, [&] {
        o.quiet = door.verbosity() == cli::Verbosity::Quiet;
        return synthesise(o, out);
    });
}

}  // namespace mht::vision
