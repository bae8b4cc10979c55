// mht_tracker's and mht_synth_camera's command lines, run in-process: the CSV contract,
// calibration from pairs and from a sequence, video input, and exit status 2 with a clear
// message for malformed input.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <gtest/gtest.h>

#include "host_sim/vision/csv_table.hpp"
#include "host_sim/vision/tracker_cli.hpp"
#include "tests/host_sim/vision/vision_test_support.hpp"

namespace mht::vision::test {
namespace {

struct CliRun {
    int status;
    std::string out, err;
};

CliRun tracker(std::vector<std::string> args) {
    args.insert(args.begin(), "mht_tracker");
    std::vector<const char*> argv;
    for (const auto& a : args) argv.push_back(a.c_str());
    std::ostringstream out, err;
    const int status = run_tracker_cli(static_cast<int>(argv.size()), argv.data(), out, err);
    return {status, out.str(), err.str()};
}

CliRun synth(std::vector<std::string> args) {
    args.insert(args.begin(), "mht_synth_camera");
    std::vector<const char*> argv;
    for (const auto& a : args) argv.push_back(a.c_str());
    std::ostringstream out, err;
    const int status = run_synth_camera_cli(static_cast<int>(argv.size()), argv.data(), out, err);
    return {status, out.str(), err.str()};
}

// One small sequence shared by the tests: 1.2 s, 1 -> 3 m, 20 fps.
const TempDir& sequence() {
    static TempDir dir("cli_sequence");
    static const bool made = [] {
        const CliRun r = synth({"--out", dir.path(), "--path", "approach", "--duration", "1.2", "--fps", "20",
                             "--range-from", "1", "--range-to", "3", "--distractors", "2"});
        EXPECT_EQ(r.status, 0) << r.err;
        return true;
    }();
    (void)made;
    return dir;
}

std::vector<std::string> track_args(const std::string& images, const std::string& intrinsics, const std::string& csv) {
    return {"track", "--images", images, "--intrinsics", intrinsics, "--ball-radius", "0.1", "--ball-hue", "15",
            "--csv", csv};
}

TEST(TrackerCli, TrackWritesTheCsvContract) {
    const TempDir& seq = sequence();
    TempDir out("cli_track");
    const CliRun r = tracker(track_args(seq.path(), seq.file("intrinsics.json"), out.file("m.csv")));
    ASSERT_EQ(r.status, 0) << r.err;
    std::ifstream in(out.file("m.csv"));
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(header, "frame,t,range_m,bearing_deg,pan_deg,quality");
    const CsvTable m = CsvTable::read(out.file("m.csv"));
    const CsvTable truth = CsvTable::read(seq.file("ground_truth.csv"));
    ASSERT_EQ(m.row_count(), 24u);
    for (std::size_t i = 0; i < m.row_count(); ++i) {
        EXPECT_EQ(m.number(i, "frame"), static_cast<double>(i));
        EXPECT_NEAR(m.number(i, "t"), i / 30.0, 1e-4);  // no --fps: 30 for an image folder
        EXPECT_EQ(m.number(i, "pan_deg"), 0.0);         // a fixed camera
        const double quality = m.number(i, "quality");
        EXPECT_GE(quality, 0);
        EXPECT_LE(quality, 255);
        if (quality > 0) {
            EXPECT_NEAR(m.number(i, "range_m"), truth.number(i, "range_m"), 0.05 * truth.number(i, "range_m"));
            EXPECT_NEAR(m.number(i, "bearing_deg"), truth.number(i, "bearing_deg"), 0.5);
        }
    }
}

TEST(TrackerCli, CanLogHasOneLeaderFramePerCameraFrame) {
    const TempDir& seq = sequence();
    TempDir dir("cli_can");
    auto args = track_args(seq.path(), seq.file("intrinsics.json"), dir.file("m.csv"));
    args.insert(args.end(), {"--can-log", dir.file("leader.log")});
    const CliRun r = tracker(args);
    ASSERT_EQ(r.status, 0) << r.err;
    std::ifstream in(dir.file("leader.log"));
    std::string line;
    int lines = 0;
    while (std::getline(in, line)) {
        EXPECT_NE(line.find(" vcan0 210#"), std::string::npos) << line;
        ++lines;
    }
    EXPECT_EQ(lines, 24);
}

TEST(TrackerCli, CalibrateFromPairsWritesJsonAndReportsResiduals) {
    TempDir dir("cli_pairs");
    std::ofstream(dir.file("pairs.csv")) << "range_m,radius_px\n1.0,53.2\n1.5,35.6\n2.0,26.7\n2.5,21.4\n3.0,17.8\n4.0,13.4\n";
    const CliRun r = tracker({"calibrate", "--pairs", dir.file("pairs.csv"), "--degree", "1", "--out", dir.file("c.json")});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("residual_m"), std::string::npos);
    EXPECT_NE(r.out.find("# 6 pairs"), std::string::npos);
    std::ifstream in(dir.file("c.json"));
    const auto j = nlohmann::json::parse(in);
    ASSERT_EQ(j["coefficients"].size(), 2u);
    EXPECT_NEAR(j["coefficients"][1].get<double>(), 53.3, 0.5);  // ~ fx * R
    EXPECT_LT(j["max_abs_residual_percent"].get<double>(), 1.0);
}

TEST(TrackerCli, CalibrateFromASequenceThenTrackWithIt) {
    const TempDir& seq = sequence();
    TempDir dir("cli_calibrate_seq");
    const CliRun c = tracker({"calibrate", "--images", seq.path(), "--ranges", seq.file("ground_truth.csv"), "--range-column",
                           "distance_m", "--intrinsics", seq.file("intrinsics.json"), "--ball-hue", "15", "--out",
                           dir.file("c.json")});
    ASSERT_EQ(c.status, 0) << c.err;
    EXPECT_NE(c.err.find("frames used"), std::string::npos);
    auto args = track_args(seq.path(), seq.file("intrinsics.json"), dir.file("m.csv"));
    args.insert(args.end(), {"--calibration", dir.file("c.json"), "--fps", "20"});
    const CliRun t = tracker(args);
    ASSERT_EQ(t.status, 0) << t.err;
    const CsvTable m = CsvTable::read(dir.file("m.csv"));
    const CsvTable truth = CsvTable::read(seq.file("ground_truth.csv"));
    for (std::size_t i = 0; i < m.row_count(); ++i) {
        if (m.number(i, "quality") > 0) {
            EXPECT_NEAR(m.number(i, "range_m"), truth.number(i, "range_m"), 0.03 * truth.number(i, "range_m"));
        }
    }
}

TEST(TrackerCli, VideoFileInput) {
    const TempDir& seq = sequence();
    TempDir dir("cli_video");
    {
        cv::VideoWriter writer(dir.file("seq.avi"), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 20, cv::Size(640, 480));
        ASSERT_TRUE(writer.isOpened());
        for (int i = 0; i < 10; ++i) {
            char name[32];
            std::snprintf(name, sizeof name, "frame_%06d.png", i);
            writer.write(cv::imread(seq.file(name)));
        }
    }
    const CliRun r = tracker({"track", "--video", dir.file("seq.avi"), "--intrinsics", seq.file("intrinsics.json"),
                           "--ball-radius", "0.1", "--ball-hue", "15", "--csv", dir.file("m.csv")});
    ASSERT_EQ(r.status, 0) << r.err;
    const CsvTable m = CsvTable::read(dir.file("m.csv"));
    ASSERT_EQ(m.row_count(), 10u);
    EXPECT_NEAR(m.number(9, "t"), 9 / 20.0, 1e-3);  // the file's own rate
    EXPECT_GT(m.number(5, "quality"), 0);
}

void expect_bad_input(const CliRun& r, const std::string& message_part) {
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(message_part), std::string::npos) << "stderr: " << r.err;
}

TEST(TrackerCli, MalformedInputExitsTwoWithAClearMessage) {
    const TempDir& seq = sequence();
    TempDir dir("cli_bad");
    std::filesystem::create_directories(dir.file("empty"));
    expect_bad_input(tracker(track_args(dir.file("empty"), seq.file("intrinsics.json"), dir.file("m.csv"))),
                     "holds no PNG or JPEG images");
    expect_bad_input(tracker(track_args(dir.file("nowhere"), seq.file("intrinsics.json"), dir.file("m.csv"))),
                     "does not exist");
    expect_bad_input(tracker(track_args(seq.path(), dir.file("missing.json"), dir.file("m.csv"))),
                     "cannot read intrinsics file");
    std::ofstream(dir.file("partial.json")) << R"({"fx": 500, "fy": 500, "cy": 240})";
    expect_bad_input(tracker(track_args(seq.path(), dir.file("partial.json"), dir.file("m.csv"))), "missing field 'cx'");

    std::filesystem::create_directories(dir.file("broken"));
    std::filesystem::copy_file(seq.file("frame_000000.png"), dir.file("broken/a.png"));
    std::ofstream(dir.file("broken/b.png")) << "this is not a PNG";
    const CliRun broken = tracker(track_args(dir.file("broken"), seq.file("intrinsics.json"), dir.file("m.csv")));
    expect_bad_input(broken, "cannot read image");
    EXPECT_NE(broken.err.find("b.png"), std::string::npos);

    // Intrinsics for another image size.
    std::ofstream(dir.file("small.json")) << R"({"fx": 500, "fy": 500, "cx": 160, "cy": 120, "width": 320, "height": 240})";
    expect_bad_input(tracker(track_args(seq.path(), dir.file("small.json"), dir.file("m.csv"))), "intrinsics are for 320x240");

    // Missing or contradictory options.
    expect_bad_input(tracker({"track", "--images", seq.path(), "--ball-radius", "0.1", "--ball-hue", "15"}), "intrinsics");
    expect_bad_input(tracker({"track", "--intrinsics", seq.file("intrinsics.json"), "--ball-radius", "0.1", "--ball-hue", "15"}),
                     "exactly one of");
    auto no_radius = track_args(seq.path(), seq.file("intrinsics.json"), dir.file("m.csv"));
    no_radius[6] = "-1";
    expect_bad_input(tracker(no_radius), "--ball-radius");
    expect_bad_input(tracker({"track", "--video", dir.file("none.avi"), "--intrinsics", seq.file("intrinsics.json"),
                              "--ball-radius", "0.1", "--ball-hue", "15"}),
                     "does not exist");
    expect_bad_input(tracker({"track", "--camera", "/dev/video_none", "--intrinsics", seq.file("intrinsics.json"),
                              "--ball-radius", "0.1", "--ball-hue", "15"}),
                     "cannot open camera");
    auto no_can = track_args(seq.path(), seq.file("intrinsics.json"), dir.file("m.csv"));
    no_can.insert(no_can.end(), {"--can", "mhtnoif0"});
    expect_bad_input(tracker(no_can), "cannot open CAN interface 'mhtnoif0'");
    // --key signs from the bus's FreshnessSync: it needs --can (a log has no bus), and a key
    // file that reads (the message names it, before any interface is opened).
    std::ofstream(dir.file("good.key")) << "000102030405060708090a0b0c0d0e0f\n";
    auto key_no_can = track_args(seq.path(), seq.file("intrinsics.json"), dir.file("m.csv"));
    key_no_can.insert(key_no_can.end(), {"--key", dir.file("good.key"), "--can-log", dir.file("k.log")});
    expect_bad_input(tracker(key_no_can), "--key needs --can IFACE");
    std::ofstream(dir.file("short.key")) << "0001020304\n";
    auto bad_key = track_args(seq.path(), seq.file("intrinsics.json"), dir.file("m.csv"));
    bad_key.insert(bad_key.end(), {"--can", "mhtnoif0", "--key", dir.file("short.key")});
    expect_bad_input(tracker(bad_key), dir.file("short.key"));
    auto missing_key = track_args(seq.path(), seq.file("intrinsics.json"), dir.file("m.csv"));
    missing_key.insert(missing_key.end(), {"--can", "mhtnoif0", "--key", dir.file("none.key")});
    expect_bad_input(tracker(missing_key), dir.file("none.key"));
    std::ofstream(dir.file("bad_pairs.csv")) << "range_m,radius_px\n1.0,53\n2.0,abc\n";
    const CliRun pairs = tracker({"calibrate", "--pairs", dir.file("bad_pairs.csv"), "--out", dir.file("c.json")});
    expect_bad_input(pairs, ":3: field 'radius_px' is not a number");
    expect_bad_input(tracker({"nonsense"}), "");
    expect_bad_input(synth({"--out", dir.file("s"), "--path", dir.file("no_path.csv")}), "cannot read CSV file");
}

TEST(TrackerCli, HelpExitsZero) {
    EXPECT_EQ(tracker({"--help"}).status, 0);
    EXPECT_EQ(tracker({"track", "--help"}).status, 0);
    EXPECT_EQ(synth({"--help"}).status, 0);
}

}  // namespace
}  // namespace mht::vision::test
