// The renderer's image formation: grey levels of the print, the back of the board, seeded noise of
// the requested strength, and motion blur that smears symmetrically about the mid-exposure pose.
#include "obscal/simulation/target_renderer.h"

#include <gtest/gtest.h>

#include "obscal/core/errors.h"
#include "rendered_views.h"

namespace obscal {
namespace {

using simulation::ImageDegradation;
using simulation::TargetRenderer;

const CalibrationTarget& board() {
  static const CalibrationTarget b = CalibrationTarget::checkerboard({7, 6, 0.04, 0.04});
  return b;
}

TEST(TargetRendererTest, PrintedGreysBackgroundAndTheBlankBack) {
  const TargetRenderer renderer(board(), test::pinholeCamera(), test::kWidth, test::kHeight);
  const SE3 front = test::viewOf(test::cornerCentre(board()), 0.5);
  const simulation::RenderedTarget image = renderer.render(front);
  EXPECT_EQ(image.image.type(), CV_8UC1);
  EXPECT_EQ(image.corner_ids.size(), 42u);
  double lo = 0.0, hi = 0.0;
  cv::minMaxLoc(image.image, &lo, &hi);
  EXPECT_EQ(lo, 30.0);   // black ink
  EXPECT_EQ(hi, 220.0);  // white paper
  EXPECT_EQ(image.image.at<unsigned char>(0, 0), 128);  // background
  // From behind (the camera mirrored through the target plane) the board is blank and has no corners.
  const SE3 T_tc = front.inverse();
  const Eigen::Vector3d r = T_tc.translation();
  const SE3 behind = simulation::cameraLookingAt(Eigen::Vector3d(r.x(), r.y(), -r.z()), test::cornerCentre(board()));
  const simulation::RenderedTarget back = renderer.render(behind);
  EXPECT_TRUE(back.corner_ids.empty());
  cv::minMaxLoc(back.image, &lo, &hi);
  EXPECT_EQ(lo, 128.0);
  EXPECT_EQ(hi, 220.0);
}

TEST(TargetRendererTest, NoiseHasTheRequestedSigmaAndItsSeed) {
  const TargetRenderer renderer(board(), test::pinholeCamera(), 64, 48);
  const SE3 away = test::viewOf(Eigen::Vector3d(5.0, 0.0, 0.0), 1.0);  // background only
  ImageDegradation noise;
  noise.noise_sigma_grey = 4.0;
  noise.noise_seed = 11;
  const cv::Mat a = renderer.render(away, noise).image;
  cv::Scalar mean, sigma;
  cv::meanStdDev(a, mean, sigma);
  EXPECT_NEAR(mean[0], 128.0, 0.3);
  EXPECT_NEAR(sigma[0], 4.0, 0.2);  // 3072 pixels: the sample sigma is within 3 % (1 sigma)
  EXPECT_EQ(cv::norm(a, renderer.render(away, noise).image, cv::NORM_INF), 0.0);
  noise.noise_seed = 12;
  EXPECT_GT(cv::norm(a, renderer.render(away, noise).image, cv::NORM_INF), 0.0);
}

TEST(TargetRendererTest, MotionBlurSmearsSymmetricallyAboutTheMidExposurePose) {
  const TargetRenderer renderer(board(), test::pinholeCamera(), test::kWidth, test::kHeight);
  const SE3 T_ct = test::viewOf(test::cornerCentre(board()), 0.5);
  ImageDegradation blur;
  blur.exposure_s = 0.01;
  blur.v_tc_c = Eigen::Vector3d(0.5, 0.0, 0.0);  // 5 mm along camera x: about 2.3 px of smear
  const cv::Mat sharp = renderer.render(T_ct).image;
  const cv::Mat smeared = renderer.render(T_ct, blur).image;
  EXPECT_GT(cv::norm(sharp, smeared, cv::NORM_INF), 50.0);  // edges moved by more than a pixel
  // The smear is an average over symmetric instants: reversing the twist gives the same image.
  blur.v_tc_c = -blur.v_tc_c;
  EXPECT_LE(cv::norm(smeared, renderer.render(T_ct, blur).image, cv::NORM_INF), 1.0);
}

TEST(TargetRendererTest, RefusesInvalidSettings) {
  EXPECT_THROW(TargetRenderer(board(), test::pinholeCamera(), 0, 10), InvalidArgument);
  simulation::TargetRenderOptions options;
  options.supersampling = 0;
  EXPECT_THROW(TargetRenderer(board(), test::pinholeCamera(), 10, 10, options), InvalidArgument);
  EXPECT_THROW(simulation::TargetTexture(CalibrationTarget::aprilGrid({30, 20, 0.05, 0.3})), InvalidArgument);
}

}  // namespace
}  // namespace obscal
