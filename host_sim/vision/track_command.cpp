// mht_tracker track: frames -> leader measurements (CSV).
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>

#include <opencv2/core.hpp>

#include "host_sim/can/command_key.hpp"
#include "host_sim/vision/can_measurement_sink.hpp"
#include "host_sim/vision/cli_commands.hpp"
#include "host_sim/vision/csv_table.hpp"
#include "host_sim/vision/frame_source.hpp"
#include "host_sim/vision/input_error.hpp"
#include "host_sim/vision/leader_pipeline.hpp"

namespace mht::vision {


BallTrackerConfig tracker_config_from(const ColourOptions& c) {
    if (!(c.ball_hue_deg >= 0 && c.ball_hue_deg < 360)) throw InputError("--ball-hue must be in [0, 360) degrees");
    if (!(c.hue_tolerance_deg > 0 && c.hue_tolerance_deg <= 90)) throw InputError("--hue-tolerance must be in (0, 90]");
    BallTrackerConfig config;
    config.colour.hue_deg = c.ball_hue_deg;
    config.colour.hue_tolerance_deg = c.hue_tolerance_deg;
    config.colour.min_saturation = c.min_saturation;
    config.colour.min_value = c.min_value;
    config.learn_histogram = c.learn_histogram;
    return config;
}

std::unique_ptr<FrameSource> open_frame_source(const std::string& images, const std::string& video,
                                               const std::string& camera, double fps, int max_frames) {
    const int given = !images.empty() + !video.empty() + !camera.empty();
    if (given != 1) throw InputError("give exactly one of --images DIR, --video FILE, --camera DEV");
    if (!images.empty()) return std::make_unique<ImageFolderSource>(images, fps);
    if (!video.empty()) return std::make_unique<VideoFileSource>(video, fps);
    return std::make_unique<CameraSource>(camera, fps, max_frames);
}

namespace {

// Recorded pan-tilt feedback per frame (a fixed camera has none: pan 0).
std::map<int, CameraPointing> read_pan_log(const std::string& path) {
    std::map<int, CameraPointing> log;
    if (path.empty()) return log;
    const CsvTable table = CsvTable::read(path);
    const bool has_tilt = table.has_column("tilt_deg");
    for (std::size_t i = 0; i < table.row_count(); ++i) {
        CameraPointing p;
        const double pan = table.number(i, "pan_deg");
        const double tilt = has_tilt ? table.number(i, "tilt_deg") : 0.0;
        if (!std::isfinite(pan) || !std::isfinite(tilt))
            throw InputError(path + ": data row " + std::to_string(i + 1) + ": pan_deg/tilt_deg must be finite numbers");
        p.pan_rad = pan * M_PI / 180.0;
        p.tilt_rad = tilt * M_PI / 180.0;
        log[static_cast<int>(table.number(i, "frame"))] = p;
    }
    return log;
}

}  // namespace

int run_track(const TrackOptions& o, std::ostream& out, std::ostream& err) {
    if (!(o.ball_radius_m > 0)) throw InputError("--ball-radius must be a positive number of metres");
    if (!o.key_file.empty() && o.can_interface.empty())
        throw InputError("--key needs --can IFACE: the signer follows the firmware's FreshnessSync on the bus "
                         "(a --can-log file has no bus to sync from)");
    security::SipHashKey robot_key{};
    if (!o.key_file.empty()) {
        try {
            robot_key = hostcan::read_key_file(o.key_file);
        } catch (const hostcan::KeyFileError& e) {
            throw InputError(std::string("--key ") + e.what());
        }
    }
    if (o.threads > 0) cv::setNumThreads(o.threads);
    LeaderPipelineConfig config;
    config.tracker = tracker_config_from(o.colour);
    config.intrinsics = load_intrinsics(o.intrinsics);
    config.ball_radius_m = o.ball_radius_m;
    if (!o.calibration.empty()) config.calibration = load_range_calibration(o.calibration);
    const auto pan_log = read_pan_log(o.pan_log);
    auto source = open_frame_source(o.images, o.video, o.camera, o.fps, o.max_frames);

    // Outputs: the CSV always; CAN frames on an interface and/or into a candump log.
    // With --key the interface's sink signs (it reads the same socket); the log stays unsigned.
    std::vector<std::unique_ptr<CanFrameOutput>> can_outputs;
    SocketCanOutput* socket = nullptr;
    if (!o.can_interface.empty()) {
        auto port = std::make_unique<SocketCanOutput>(o.can_interface);
        socket = port.get();
        can_outputs.push_back(std::move(port));
    }
    if (!o.can_log.empty()) {
        can_outputs.push_back(std::make_unique<CandumpLogOutput>(o.can_log, o.can_interface.empty() ? "vcan0" : o.can_interface));
    }
    std::vector<std::unique_ptr<MeasurementSink>> sinks;
    sinks.push_back(o.csv == "-" ? std::make_unique<CsvMeasurementSink>(out) : std::make_unique<CsvMeasurementSink>(o.csv));
    CanMeasurementSink* signed_sink = nullptr;
    for (auto& output : can_outputs) {
        if (output.get() == socket && !o.key_file.empty()) {
            auto sink = std::make_unique<CanMeasurementSink>(*socket, *socket, robot_key, [&err, &o] {
                err << "mht_tracker: synced to the firmware on " << o.can_interface
                    << ": LeaderMeasurement frames are now signed\n";
            });
            signed_sink = sink.get();
            sinks.push_back(std::move(sink));
        } else {
            sinks.push_back(std::make_unique<CanMeasurementSink>(*output));
        }
    }
    LeaderPipeline pipeline(config);
    Frame frame;
    int frames = 0, measured = 0;
    while (source->next(frame)) {
        if (o.max_frames > 0 && frames >= o.max_frames) break;
        const Intrinsics& k = config.intrinsics;
        if ((k.width > 0 && frame.image.cols != k.width) || (k.height > 0 && frame.image.rows != k.height)) {
            throw InputError("frame '" + frame.name + "' is " + std::to_string(frame.image.cols) + "x" +
                             std::to_string(frame.image.rows) + " but the intrinsics are for " +
                             std::to_string(k.width) + "x" + std::to_string(k.height));
        }
        CameraPointing pointing;
        if (!pan_log.empty()) {
            const auto it = pan_log.find(frame.index);
            if (it == pan_log.end()) throw InputError(o.pan_log + ": no row for frame " + std::to_string(frame.index));
            pointing = it->second;
        }
        const auto started = std::chrono::steady_clock::now();
        PipelineOutput result = pipeline.process(frame.image, frame.index, frame.t, pointing);
        result.measurement.latency_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        for (auto& sink : sinks) sink->publish(result.measurement);
        ++frames;
        measured += result.measurement.valid();
    }
    if (!o.quiet) err << "mht_tracker: " << frames << " frames, " << measured << " with a measurement\n";
    if (signed_sink != nullptr && signed_sink->unsent_unsynced() > 0) {
        err << "mht_tracker: " << signed_sink->unsent_unsynced()
            << " measurements not sent on " << o.can_interface
            << (signed_sink->synced() ? " before the first FreshnessSync verified under --key\n"
                                      : ": no FreshnessSync verified under --key (firmware not running, or another key)\n");
    }
    if (signed_sink != nullptr && signed_sink->unsent_same_tick() > 0) {
        err << "mht_tracker: " << signed_sink->unsent_same_tick()
            << " measurements held on " << o.can_interface << ": the firmware takes one per tick\n";
    }
    return 0;
}

}  // namespace mht::vision
