// The synthetic camera draws what the pinhole model says: the ball's image where the
// projection puts it, with the sphere's projected size, moved by pan, hidden by occluders,
// changed by the light, the same for the same seed.
#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include "host_sim/vision/ball_colour.hpp"
#include "tests/host_sim/vision/vision_test_support.hpp"

namespace mht::vision::test {
namespace {

SyntheticScene ball_at(double range, double bearing_deg, double height = 0.6) {
    SyntheticScene s;
    const double b = bearing_deg * M_PI / 180.0;
    s.ball.centre = {range * std::cos(b), range * std::sin(b), height};
    s.ball.radius = 0.1;
    s.ball.albedo = bgr_from_hsv(15, 0.85, 0.9);
    return s;
}

ImageEffects clean() {
    ImageEffects e;
    e.blur_sigma_px = 0;
    e.noise_sigma = 0;
    return e;
}

// Area-weighted ball coverage from the colour: pixels blend ball and background linearly.
double ball_area_px(const cv::Mat& image) {
    cv::Mat hsv, mask;
    cv::cvtColor(image, hsv, cv::COLOR_BGR2HSV);
    BallColourModel colour;
    colour.hue_deg = 15;
    ball_colour_mask(hsv, colour, mask);
    return cv::countNonZero(mask);
}

TEST(SyntheticCamera, BallImagesAtItsProjectionWithTheSphereRadius) {
    const Intrinsics k = default_intrinsics_640x480();
    const SyntheticCamera camera(k, 640, 480);
    for (double range : {1.0, 2.0, 4.0}) {
        RenderTruth truth;
        const cv::Mat image = camera.render(ball_at(range, 0), CameraPose{}, clean(), 0, &truth);
        const double expected_radius = k.fx * std::tan(std::asin(0.1 / range));
        EXPECT_NEAR(truth.radius_px, expected_radius, 1e-9);
        EXPECT_NEAR(truth.centre_px.x, k.cx, 1e-9);
        EXPECT_NEAR(truth.centre_px.y, k.cy, 1e-9);
        EXPECT_TRUE(truth.ball_inside_frame);
        EXPECT_DOUBLE_EQ(truth.visible_fraction, 1.0);
        // The drawn disc has the projected area (within the 0.5 px of its thresholded rim).
        const double area = ball_area_px(image);
        const double r = std::sqrt(area / M_PI);
        EXPECT_NEAR(r, expected_radius, 0.6) << "range " << range;
        // The centre pixel is ball, a pixel 1.3 radii out is not.
        EXPECT_GT(image.at<cv::Vec3b>(240, 320)[2], 150);
        const cv::Vec3b outside = image.at<cv::Vec3b>(240, 320 + static_cast<int>(1.3 * expected_radius) + 2);
        EXPECT_LT(std::abs(outside[2] - outside[0]), 40);
    }
}

TEST(SyntheticCamera, PanningLeftMovesTheBallRight) {
    const Intrinsics k = default_intrinsics_640x480();
    const SyntheticCamera camera(k, 640, 480);
    CameraPose pose;
    pose.yaw_rad = 10.0 * M_PI / 180.0;  // camera turned 10 deg left
    RenderTruth truth;
    camera.render(ball_at(2.0, 0), pose, clean(), 0, &truth);
    EXPECT_NEAR(truth.centre_px.x, k.cx + k.fx * std::tan(pose.yaw_rad), 1e-6);
    // Tilting up moves it down.
    pose.yaw_rad = 0;
    pose.tilt_rad = 5.0 * M_PI / 180.0;
    camera.render(ball_at(2.0, 0), pose, clean(), 0, &truth);
    EXPECT_NEAR(truth.centre_px.y, k.cy + k.fy * std::tan(pose.tilt_rad), 1e-6);
}

TEST(SyntheticCamera, OccluderHidesTheBallAndTruthSaysHowMuch) {
    const SyntheticCamera camera(default_intrinsics_640x480(), 640, 480);
    SyntheticScene scene = ball_at(2.0, 0);
    PanelObject panel;
    panel.centre = {1.0, 0.0, 0.6};
    panel.width = 0.3;
    panel.height = 0.3;
    panel.facing_rad = M_PI;
    scene.panels.push_back(panel);
    RenderTruth truth;
    cv::Mat image = camera.render(scene, CameraPose{}, clean(), 0, &truth);
    EXPECT_EQ(truth.visible_fraction, 0.0);
    EXPECT_EQ(ball_area_px(image), 0);
    // Half covered: the panel's edge through the ball's centre line.
    scene.panels[0].centre = {1.0, -0.15, 0.6};
    image = camera.render(scene, CameraPose{}, clean(), 0, &truth);
    EXPECT_NEAR(truth.visible_fraction, 0.5, 0.02);
}

TEST(SyntheticCamera, LightingChangesBrightnessNotHue) {
    const SyntheticCamera camera(default_intrinsics_640x480(), 640, 480);
    SyntheticScene bright = ball_at(1.5, 0), dim = bright;
    dim.lighting.gain = 0.6;
    const cv::Mat a = camera.render(bright, CameraPose{}, clean(), 0);
    const cv::Mat b = camera.render(dim, CameraPose{}, clean(), 0);
    const cv::Vec3b pa = a.at<cv::Vec3b>(240, 320), pb = b.at<cv::Vec3b>(240, 320);
    EXPECT_LT(pb[2], 0.7 * pa[2]);
    cv::Mat hsv_a, hsv_b;
    cv::cvtColor(a(cv::Rect(318, 238, 4, 4)), hsv_a, cv::COLOR_BGR2HSV);
    cv::cvtColor(b(cv::Rect(318, 238, 4, 4)), hsv_b, cv::COLOR_BGR2HSV);
    EXPECT_NEAR(hsv_a.at<cv::Vec3b>(0, 0)[0], hsv_b.at<cv::Vec3b>(0, 0)[0], 2);
}

TEST(SyntheticCamera, NoiseIsSeededAndHasTheRequestedSpread) {
    const SyntheticCamera camera(default_intrinsics_640x480(), 640, 480);
    ImageEffects noisy = clean();
    noisy.noise_sigma = 5;
    SyntheticScene scene = ball_at(2.0, 0);
    const cv::Mat a = camera.render(scene, CameraPose{}, noisy, 7);
    const cv::Mat b = camera.render(scene, CameraPose{}, noisy, 7);
    const cv::Mat c = camera.render(scene, CameraPose{}, noisy, 8);
    const cv::Mat reference = camera.render(scene, CameraPose{}, clean(), 0);
    EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0);
    EXPECT_GT(cv::norm(a, c, cv::NORM_INF), 0);
    // Spread on the wall (no clipping there): sigma 5 +- 10%.
    cv::Mat diff;
    cv::Mat(a(cv::Rect(0, 0, 640, 100))).convertTo(diff, CV_32F);
    cv::Mat ref;
    cv::Mat(reference(cv::Rect(0, 0, 640, 100))).convertTo(ref, CV_32F);
    cv::Scalar mean, stddev;
    const cv::Mat difference = diff - ref;
    cv::meanStdDev(difference.reshape(1), mean, stddev);
    EXPECT_NEAR(stddev[0], 5.0, 0.5);
    EXPECT_NEAR(mean[0], 0.0, 0.2);
}

}  // namespace
}  // namespace mht::vision::test
