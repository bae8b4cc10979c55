// Intrinsics JSON, the pinhole projection and the bearing sign (positive = left).
#include <fstream>

#include <gtest/gtest.h>

#include "host_sim/vision/input_error.hpp"
#include "host_sim/vision/intrinsics.hpp"
#include "host_sim/vision/leader_geometry.hpp"
#include "tests/host_sim/vision/vision_test_support.hpp"

namespace mht::vision::test {
namespace {

std::string write(const TempDir& dir, const std::string& name, const std::string& text) {
    std::ofstream(dir.file(name)) << text;
    return dir.file(name);
}

TEST(Intrinsics, LoadsTheFourFieldsAndTheOptionalSize) {
    TempDir dir("intrinsics");
    const Intrinsics k = load_intrinsics(write(dir, "k.json", R"({"fx": 500.5, "fy": 501, "cx": 320, "cy": 240.25, "width": 640})"));
    EXPECT_DOUBLE_EQ(k.fx, 500.5);
    EXPECT_DOUBLE_EQ(k.fy, 501);
    EXPECT_DOUBLE_EQ(k.cx, 320);
    EXPECT_DOUBLE_EQ(k.cy, 240.25);
    EXPECT_EQ(k.width, 640);
    EXPECT_EQ(k.height, 0);
}

TEST(Intrinsics, BadFilesAreInputErrorsThatNameTheProblem) {
    TempDir dir("intrinsics_bad");
    auto message_of = [](const std::string& path) {
        try {
            load_intrinsics(path);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message_of(dir.file("missing.json")).find("cannot read intrinsics"), std::string::npos);
    EXPECT_NE(message_of(write(dir, "a.json", R"({"fx": 500, "fy": 500, "cx": 320})")).find("'cy'"), std::string::npos);
    EXPECT_NE(message_of(write(dir, "b.json", R"({"fx": -1, "fy": 500, "cx": 320, "cy": 240})")).find("'fx'"), std::string::npos);
    EXPECT_NE(message_of(write(dir, "c.json", R"({"fx": "500"})")).find("'fx'"), std::string::npos);
    EXPECT_NE(message_of(write(dir, "d.json", "{fx: 500")).find("not valid JSON"), std::string::npos);
}

TEST(Intrinsics, BearingIsPositiveToTheLeftAndMatchesTheProjection) {
    const Intrinsics k = default_intrinsics_640x480();
    EXPECT_GT(k.pixel_bearing(100), 0);  // left half of the image
    EXPECT_LT(k.pixel_bearing(500), 0);
    EXPECT_NEAR(k.pixel_bearing(k.cx), 0, 1e-12);
    // A point 30 deg to the left images where atan((cx - u) / fx) says it is.
    const double bearing = 30.0 * M_PI / 180.0;
    const cv::Point2d px = k.project({std::cos(bearing), std::sin(bearing), 0.0});
    EXPECT_LT(px.x, k.cx);
    EXPECT_NEAR(k.pixel_bearing(px.x), bearing, 1e-12);
    // ray() and project() are inverses.
    const cv::Vec3d r = k.ray(123.4, 456.7);
    const cv::Point2d back = k.project(r);
    EXPECT_NEAR(back.x, 123.4, 1e-9);
    EXPECT_NEAR(back.y, 456.7, 1e-9);
}

TEST(LeaderGeometry, BearingAddsThePanAndRangeIsHorizontal) {
    const Intrinsics k = default_intrinsics_640x480();
    BallFit fit;
    fit.ok = true;
    const double camera_bearing = 0.1, elevation = 0.2;
    fit.direction = {std::cos(elevation) * std::cos(camera_bearing), std::cos(elevation) * std::sin(camera_bearing),
                     std::sin(elevation)};
    fit.radius_px = 20;
    const double ball = 0.1;
    const LeaderFix fix = locate_leader(fit, ball, nullptr, k, {0.5, 0.0});
    EXPECT_NEAR(fix.bearing_rad, 0.6, 1e-12);
    EXPECT_NEAR(fix.camera_bearing_rad, 0.1, 1e-12);
    EXPECT_NEAR(fix.elevation_rad, 0.2, 1e-12);
    EXPECT_NEAR(fix.distance_m, pinhole_distance(ball, k.fx, 20), 1e-12);
    EXPECT_NEAR(fix.range_m, fix.distance_m * std::cos(0.2), 1e-12);
    // Tilting the camera up by the elevation puts the same ball on the horizon of the level frame.
    BallFit level = fit;
    level.direction = {std::cos(camera_bearing), std::sin(camera_bearing), 0};
    const LeaderFix tilted = locate_leader(level, ball, nullptr, k, {0.0, 0.2});
    EXPECT_NEAR(tilted.elevation_rad, std::asin(std::sin(0.2) * std::cos(camera_bearing)), 1e-12);
    EXPECT_NEAR(tilted.camera_bearing_rad, std::atan2(std::sin(camera_bearing), std::cos(0.2) * std::cos(camera_bearing)), 1e-12);
    EXPECT_NEAR(wrap_angle(3.5 * M_PI), -0.5 * M_PI, 1e-12);
    EXPECT_NEAR(wrap_angle(-M_PI), M_PI, 1e-12);
}

TEST(LeaderGeometry, MountOffsetMovesTheOrigin) {
    // Leader 1 m straight ahead of a camera mounted 0.25 m ahead of and 0.1 m left of the centre.
    const RangeBearing c = from_mount_to_chassis({1.0, 0.0}, 0.25, 0.1);
    EXPECT_NEAR(c.range_m, std::hypot(1.25, 0.1), 1e-12);
    EXPECT_NEAR(c.bearing_rad, std::atan2(0.1, 1.25), 1e-12);
}

}  // namespace
}  // namespace mht::vision::test
