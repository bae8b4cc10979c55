// mht_sim --sensor vision (issue 10): the loop closed through the synthetic camera on the
// robot's pan-tilt unit, the ball tracker and the firmware, on the paper's quarter circle,
// compared with the same run on the range/bearing noise model (--sensor model). A ball the
// camera has lost gives quality-0 frames, and the firmware's own LEADER_LOST logic takes over.
//
// The camera is 320x240 and the runs stop 7 s after the leader (the paper controller settles
// in about 2 s on the physical calibration) to keep the OpenCV work short under ASan.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "tests/host_sim/app/scenario_support.hpp"

namespace {

using namespace mht::scenario_test;
using nlohmann::json;

const std::string kVision = " --sensor vision --vision-size 320x240";

struct Series {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    size_t col(const std::string& name) const {
        const auto it = std::find(header.begin(), header.end(), name);
        return it == header.end() ? header.size() : static_cast<size_t>(it - header.begin());
    }
};

Series read_series(const std::string& dir) {
    Series s;
    std::istringstream in(read_text(dir + "/timeseries.csv"));
    std::string line;
    auto split = [](const std::string& l) {
        std::vector<std::string> cells;
        std::string cell;
        std::istringstream ls(l);
        while (std::getline(ls, cell, ',')) cells.push_back(cell);
        if (!l.empty() && l.back() == ',') cells.emplace_back();
        return cells;
    };
    if (std::getline(in, line)) s.header = split(line);
    while (std::getline(in, line)) s.rows.push_back(split(line));
    return s;
}

// The sensor's error, tick by tick: the measurement the firmware holds minus the true
// geometry of that tick (so it includes the frame's 50-80 ms age).
struct MeasurementError {
    double max_range_m = 0, max_bearing_deg = 0;
    int ticks_with = 0, ticks_without = 0;  // in FOLLOW
};

MeasurementError measurement_error(const Series& s) {
    MeasurementError e;
    const size_t r = s.col("range_m"), rm = s.col("range_meas_m"), b = s.col("bearing_deg"),
                 bm = s.col("bearing_meas_deg"), mode = s.col("mode");
    for (const auto& row : s.rows) {
        if (row.size() <= std::max({r, rm, b, bm, mode}) || row[mode] != "FOLLOW") continue;
        if (row[rm].empty()) {
            ++e.ticks_without;
            continue;
        }
        ++e.ticks_with;
        e.max_range_m = std::max(e.max_range_m, std::abs(std::stod(row[rm]) - std::stod(row[r])));
        e.max_bearing_deg = std::max(e.max_bearing_deg, std::abs(std::stod(row[bm]) - std::stod(row[b])));
    }
    return e;
}

json run(const std::string& args, const std::string& name, SimRun* out = nullptr) {
    const SimRun r = run_sim(args, name);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    if (out) *out = r;
    return read_metrics(r);
}

void expect_settles(const json& m) {
    ASSERT_TRUE(m.is_object());
    ASSERT_FALSE(m["settle_time_s"].is_null()) << m.dump();
    EXPECT_LE(std::abs(m["final_range_error_m"].get<double>()), 0.05);
    EXPECT_LE(std::abs(m["final_bearing_error_deg"].get<double>()), 2.0);
    EXPECT_GE(m["min_range_m"].get<double>(), 0.5);
    EXPECT_TRUE(m["faults"].empty()) << m["faults"].dump();
}

void compare(const std::string& controller) {
    // 17 s after the leader's stop: the paper law is back at the setpoint ~12 s after it on the
    // twin (the robot's 10 s +-30%).
    const std::string base = "--scenario quarter_circle --calibration physical --duration 35 --controller " + controller;
    SimRun rm, rv;
    const json model = run(base, "vision_closed_loop_model_" + controller, &rm);
    const json vision = run(base + kVision, "vision_closed_loop_vision_" + controller, &rv);
    expect_settles(model);
    expect_settles(vision);
    EXPECT_EQ(vision["sensor"], "vision");
    EXPECT_EQ(vision["vision_size"], "320x240");
    EXPECT_EQ(model["sensor"], "model");
    if (!model.is_object() || !vision.is_object()) return;

    const MeasurementError em = measurement_error(read_series(rm.out_dir));
    const MeasurementError ev = measurement_error(read_series(rv.out_dir));
    std::printf("[figures] quarter_circle/physical/%s, vision (320x240) vs model sensor: max range error %.3f vs "
                "%.3f m, max bearing error %.2f vs %.2f deg, settle %s vs %s s, final %.3f vs %.3f m, %.2f vs %.2f "
                "deg; measurement - truth per tick: range max %.3f vs %.3f m, bearing max %.2f vs %.2f deg; "
                "FOLLOW ticks without a measurement %d vs %d\n",
                controller.c_str(), vision["max_range_error_m"].get<double>(), model["max_range_error_m"].get<double>(),
                vision["max_bearing_error_deg"].get<double>(), model["max_bearing_error_deg"].get<double>(),
                vision["settle_time_s"].dump().c_str(), model["settle_time_s"].dump().c_str(),
                vision["final_range_error_m"].get<double>(), model["final_range_error_m"].get<double>(),
                vision["final_bearing_error_deg"].get<double>(), model["final_bearing_error_deg"].get<double>(),
                ev.max_range_m, em.max_range_m, ev.max_bearing_deg, em.max_bearing_deg, ev.ticks_without,
                em.ticks_without);
    // The tracker keeps the ball all the way round (every FOLLOW tick holds a measurement) and
    // measures it no worse than the noise model (1% + 1 cm, 0.5 deg): the follower's errors
    // stay those of the model run.
    EXPECT_GT(ev.ticks_with, 1000);
    EXPECT_EQ(ev.ticks_without, 0);
    EXPECT_LE(ev.max_range_m, 0.08);
    EXPECT_LE(ev.max_bearing_deg, 2.0);
    // No worse than the model run (a better tracker may do better: on the twin the paper law's
    // 22 deg lag is as much the noise realisation's as the sensor's).
    EXPECT_LE(vision["max_range_error_m"].get<double>(), model["max_range_error_m"].get<double>() + 0.05);
    EXPECT_LE(vision["max_bearing_error_deg"].get<double>(), model["max_bearing_error_deg"].get<double>() + 2.0);
}

TEST(VisionClosedLoop, QuarterCirclePaperSettlesLikeTheModelSensor) { compare("paper"); }

TEST(VisionClosedLoop, QuarterCircleEnhancedSettlesLikeTheModelSensor) { compare("enhanced"); }

// The leader leaps 100 deg to the left of the robot 2 s into the manoeuvre: out of the
// camera's 62 deg field of view faster than the pan-tilt unit follows, so the tracker loses
// the ball and the frames have quality 0 until the search finds it again (1 s later, then one
// look at a time: vision_acquisition_test). The firmware goes LEADER_LOST (timeout.leader
// 0.3 s) and the robot stops; the noise-model sensor, with the same pan-tilt unit and field
// of view (host_sim/sensors/leader_camera.hpp), loses it as well.
TEST(VisionClosedLoop, LostBallGivesLeaderLost) {
    const std::string csv = out_dir_for("vision_closed_loop_lost") + "_leader.csv";
    write_text(csv, "t,x,y\n0,1.5,0\n2.0,1.5,0\n2.05,-0.35,2.0\n5,-0.35,2.0\n");
    const std::string args = "--scenario quarter_circle --duration 4 --leader-csv " + csv;
    SimRun rv, rm;
    run(args + kVision, "vision_closed_loop_lost", &rv);
    run(args, "vision_closed_loop_lost_model", &rm);
    const Series v = read_series(rv.out_dir), m = read_series(rm.out_dir);
    const size_t t = v.col("t"), mode = v.col("mode"), rmeas = v.col("range_meas_m"), speed = v.col("v_mps");
    ASSERT_LT(speed, v.header.size());
    double lost_at = -1, last_meas = -1, final_speed = 1;
    for (const auto& row : v.rows) {
        if (row.size() <= speed) continue;
        const double tt = std::stod(row[t]);
        if (!row[rmeas].empty()) last_meas = tt;
        if (lost_at < 0 && row[mode] == "LEADER_LOST") lost_at = tt;
        final_speed = std::abs(std::stod(row[speed]));
    }
    bool model_lost = false;
    for (const auto& row : m.rows)
        if (row.size() > mode && row[mode] == "LEADER_LOST") model_lost = true;
    std::printf("[figures] leader leaps out of view at 2.0 s: last vision measurement %.2f s, LEADER_LOST at %.2f s, "
                "final speed %.3f m/s; model sensor LEADER_LOST: %s\n",
                last_meas, lost_at, final_speed, model_lost ? "yes" : "no");
    EXPECT_LT(last_meas, 2.2);             // no measurement once the ball is out of view
    EXPECT_GT(lost_at, 2.0);
    EXPECT_LT(lost_at, 2.0 + 0.3 + 0.2);   // the frame age at the leap + timeout.leader + a tick or two
    EXPECT_LT(final_speed, 0.02);          // stopped
    // The noise-model sensor has the same pan-tilt unit and field of view: it loses the leap too.
    EXPECT_TRUE(model_lost);
}

// A malformed --vision-size is bad input.
TEST(VisionClosedLoop, BadVisionSizeExits2) {
    const SimRun r = run_sim("--scenario quarter_circle --duration 1 --sensor vision --vision-size 320by240");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("--vision-size"), std::string::npos) << r.output;
}

}  // namespace
