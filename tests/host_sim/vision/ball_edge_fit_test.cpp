// The sub-pixel edge fit: centre and radius to a fraction of a pixel at sub-pixel positions,
// the true angular radius of an off-axis ball (whose image is an ellipse), and a robust fit
// when an occluder cuts part of the rim.
#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include "host_sim/vision/ball_edge_fit.hpp"
#include "host_sim/vision/leader_geometry.hpp"
#include "tests/host_sim/vision/vision_test_support.hpp"

namespace mht::vision::test {
namespace {

struct Shot {
    cv::Mat image, mask;
    RenderTruth truth;
    BallFit fit;
};

Shot shoot(const SyntheticScene& scene, double noise = 3.0) {
    const Intrinsics k = default_intrinsics_640x480();
    const SyntheticCamera camera(k, 640, 480);
    ImageEffects effects;
    effects.noise_sigma = noise;
    effects.blur_sigma_px = 0.8;
    Shot s;
    s.image = camera.render(scene, CameraPose{}, effects, 3, &s.truth);
    BallColourModel colour;
    colour.hue_deg = 15;
    cv::Mat hsv;
    cv::cvtColor(s.image, hsv, cv::COLOR_BGR2HSV);
    ball_colour_mask(hsv, colour, s.mask);
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(s.mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    const auto largest = std::max_element(contours.begin(), contours.end(), [](const auto& a, const auto& b) {
        return cv::contourArea(a) < cv::contourArea(b);
    });
    cv::Point2f centre;
    float radius = 0;
    cv::minEnclosingCircle(*largest, centre, radius);
    s.fit = fit_ball_edges(s.image, s.mask, {0, 0}, centre, radius, k, colour);
    return s;
}

SyntheticScene ball(double x, double y, double z) {
    SyntheticScene s;
    s.ball.centre = {x, y, z};
    s.ball.radius = 0.1;
    s.ball.albedo = bgr_from_hsv(15, 0.85, 0.9);
    return s;
}

TEST(BallEdgeFit, SubPixelCentreAndRadius) {
    // Sub-pixel steps of the ball's image across a pixel, near and far.
    double worst_radius = 0, worst_centre = 0;
    for (double range : {1.0, 2.5, 4.0}) {
        for (int step = 0; step < 5; ++step) {
            const double y = (step * 0.23 / 532.6) * range;  // 0.23 px steps sideways
            const Shot s = shoot(ball(range, y, 0.6 + 0.37 * y));
            ASSERT_TRUE(s.fit.ok) << "range " << range << " step " << step;
            worst_radius = std::max(worst_radius, std::abs(s.fit.radius_px - s.truth.radius_px));
            worst_centre = std::max(worst_centre, cv::norm(s.fit.centre_px - s.truth.centre_px));
            EXPECT_GE(s.fit.inliers, 0.9 * s.fit.rays);
        }
    }
    std::printf("[figures] edge fit: worst radius error %.3f px, worst centre error %.3f px\n", worst_radius,
                worst_centre);
    EXPECT_LT(worst_radius, 0.2);
    EXPECT_LT(worst_centre, 0.15);
}

TEST(BallEdgeFit, OffAxisBallKeepsItsAngularRadius) {
    // 25 deg left and 15 deg up: the image is an ellipse ~10% longer than the on-axis disc.
    const double range = 1.5, b = 25.0 * M_PI / 180.0, e = 15.0 * M_PI / 180.0;
    const Shot s = shoot(ball(range * std::cos(e) * std::cos(b), range * std::cos(e) * std::sin(b),
                              0.6 + range * std::sin(e)));
    ASSERT_TRUE(s.fit.ok);
    EXPECT_NEAR(s.fit.angular_radius, std::asin(0.1 / range), 0.004 * std::asin(0.1 / range));
    const LeaderFix fix = locate_leader(s.fit, 0.1, nullptr, default_intrinsics_640x480(), {});
    EXPECT_NEAR(fix.distance_m, range, 0.005 * range);
    EXPECT_NEAR(fix.camera_bearing_rad, b, 0.001);
    EXPECT_NEAR(fix.elevation_rad, e, 0.001);
    // A circle fitted in pixels would have been ~1/cos^2 too large along the long axis.
    cv::Point2f centre;
    float radius = 0;
    std::vector<cv::Point> points;
    cv::findNonZero(s.mask, points);
    cv::minEnclosingCircle(points, centre, radius);
    EXPECT_GT(radius, 1.08 * s.truth.radius_px);
}

TEST(BallEdgeFit, PartlyHiddenBallStillFitsFromTheVisibleRim) {
    SyntheticScene scene = ball(2.0, 0.0, 0.6);
    PanelObject panel;  // covers the ball's right 40%
    panel.centre = {1.0, -0.1 - 0.5 * 0.02, 0.6};
    panel.width = 0.2;
    panel.height = 0.4;
    panel.facing_rad = M_PI;
    scene.panels.push_back(panel);
    const Shot s = shoot(scene);
    ASSERT_TRUE(s.fit.ok);
    EXPECT_GT(s.truth.visible_fraction, 0.5);
    EXPECT_LT(s.truth.visible_fraction, 0.8);
    EXPECT_NEAR(s.fit.radius_px, s.truth.radius_px, 0.03 * s.truth.radius_px);
    EXPECT_LT(cv::norm(s.fit.centre_px - s.truth.centre_px), 0.1 * s.truth.radius_px);
    EXPECT_LT(s.fit.inliers, 0.85 * s.fit.rays);  // the cut shows in the inlier count
}

}  // namespace
}  // namespace mht::vision::test
