// Detection of rendered AprilGrids and checkerboards against the rendered truth: corner ids right,
// corners well within a pixel, and each rejection with its reason.
#include "obscal/vision/target_detector.h"

#include <ostream>
#include <set>
#include <tuple>
#include <string>

#include <gtest/gtest.h>

#include "obscal/core/errors.h"
#include "rendered_views.h"

namespace obscal {
namespace {

using simulation::ImageDegradation;
using simulation::RenderedTarget;
using simulation::TargetRenderer;
using test::cornerErrors;
using test::viewOf;
using vision::RejectionReason;
using vision::TargetDetection;
using vision::TargetDetector;

const CalibrationTarget& aprilGrid() {  // Kalibr's 6 x 6 grid of 88 mm tags (EuRoC's)
  static const CalibrationTarget grid = CalibrationTarget::aprilGrid({6, 6, 0.088, 0.3});
  return grid;
}
const CalibrationTarget& smallAprilGrid() {
  static const CalibrationTarget grid = CalibrationTarget::aprilGrid({3, 2, 0.088, 0.3});
  return grid;
}
const CalibrationTarget& checkerboard() {  // Kalibr's example board: 7 x 6 inner corners
  static const CalibrationTarget board = CalibrationTarget::checkerboard({7, 6, 0.04, 0.04});
  return board;
}

struct View {
  std::string name;
  const CalibrationTarget* target;
  bool radtan;
  double distance_m;
  double tilt_deg;
  double roll_deg;
  double min_found = 1.0;  // fraction of the corners in view that must be found
  // Tolerance factor on the maximum error: far away, tags of 15 px leave the refinement a window of
  // 5 x 5 px.
  double max_tolerance_factor = 1.0;
  // Image scale: 2 renders EuRoC's full 752 x 480. A 6 x 6 grid seen 45 degrees oblique in 376 x 240
  // has tags of 10 px on its far side, too small for a tenth of a pixel (there: 0.35 px RMS).
  double scale = 1.0;
};

// Test names and failure messages show the view's name (not its bytes).
void PrintTo(const View& view, std::ostream* out) { *out << view.name; }

// Renders the view, detects, and checks every corner in view is found, with its id, well within a pixel.
void expectAccurateDetection(const View& view, const ImageDegradation& degradation, double max_rms_px,
                             double max_error_px) {
  const CalibrationTarget& target = *view.target;
  const PinholeCamera camera = view.radtan ? test::radtanCamera(view.scale) : test::pinholeCamera(view.scale);
  const TargetRenderer renderer(target, camera, static_cast<int>(view.scale * test::kWidth),
                                static_cast<int>(view.scale * test::kHeight));
  const RenderedTarget rendered =
      renderer.render(viewOf(test::cornerCentre(target), view.distance_m, view.tilt_deg, view.roll_deg), degradation);
  ASSERT_EQ(static_cast<int>(rendered.corner_ids.size()), target.cornerCount()) << view.name << ": not all in view";
  TargetDetector detector(target);
  const TargetDetection detection = detector.detect(rendered.image);
  ASSERT_TRUE(detection.accepted()) << view.name << ": " << vision::rejectionText(detection.rejection);
  if (view.min_found == 1.0) {
    EXPECT_EQ(detection.corner_ids, rendered.corner_ids) << view.name;
  }
  EXPECT_GE(detection.cornerCount(), view.min_found * target.cornerCount()) << view.name;
  const test::CornerErrors errors = cornerErrors(detection, rendered);
  test::report(view.name, errors);
  EXPECT_EQ(errors.not_in_view, 0) << view.name;
  EXPECT_LT(errors.rms_px, max_rms_px) << view.name;
  EXPECT_LT(errors.max_px, view.max_tolerance_factor * max_error_px) << view.name;
}

class DetectionAccuracyTest : public ::testing::TestWithParam<View> {};

TEST_P(DetectionAccuracyTest, CornersWithinATenthOfAPixelWithoutNoise) {
  expectAccurateDetection(GetParam(), ImageDegradation{}, 0.1, 0.3);
}

TEST_P(DetectionAccuracyTest, CornersWithinAThirdOfAPixelWithNoiseAndBlur) {
  ImageDegradation degradation;
  degradation.noise_sigma_grey = 2.0;
  degradation.noise_seed = 7;
  degradation.exposure_s = 0.005;                        // 5 ms
  degradation.omega_tc_c = Eigen::Vector3d(0.3, -0.4, 0.2);  // rad/s: about 0.6 px of smear at the edges
  degradation.v_tc_c = Eigen::Vector3d(0.05, 0.03, 0.0);     // m/s
  degradation.blur_samples = 5;
  expectAccurateDetection(GetParam(), degradation, 0.3, 1.0);
}

std::string viewName(const ::testing::TestParamInfo<View>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(
    AprilGrid, DetectionAccuracyTest,
    ::testing::Values(View{"Frontal", &aprilGrid(), false, 0.75, 0.0, 0.0},
                      View{"FrontalRadTan", &aprilGrid(), true, 0.75, 0.0, 0.0},
                      View{"Oblique45RadTan", &aprilGrid(), true, 0.9, 45.0, 10.0, 0.9, 1.0, 2.0},
                      View{"CloseRadTan", &smallAprilGrid(), true, 0.4, 15.0, 0.0},
                      View{"FarRadTan", &aprilGrid(), true, 1.3, 20.0, -30.0, 0.9, 1.2}),
    viewName);

INSTANTIATE_TEST_SUITE_P(
    Checkerboard, DetectionAccuracyTest,
    ::testing::Values(View{"Frontal", &checkerboard(), false, 0.5, 0.0, 0.0},
                      View{"FrontalRadTan", &checkerboard(), true, 0.5, 0.0, 0.0},
                      View{"Oblique45RadTan", &checkerboard(), true, 0.55, 45.0, 10.0},
                      View{"CloseRadTan", &checkerboard(), true, 0.3, 10.0, 0.0},
                      View{"FarRadTan", &checkerboard(), true, 1.0, 20.0, -30.0},
                      // OpenCV returns the corners of a board turned in the image in a turned order.
                      View{"Turned90", &checkerboard(), true, 0.5, 10.0, 90.0},
                      View{"Turned180", &checkerboard(), true, 0.5, 10.0, 180.0},
                      View{"Turned270", &checkerboard(), true, 0.5, 10.0, 270.0}),
    viewName);

TEST(TargetDetectorTest, ImageWithoutTargetIsRejectedAsNoTarget) {
  const TargetRenderer renderer(aprilGrid(), test::radtanCamera(), test::kWidth, test::kHeight);
  ImageDegradation noise;
  noise.noise_sigma_grey = 2.0;
  // Looking away from the target: background only.
  const RenderedTarget empty = renderer.render(viewOf(Eigen::Vector3d(5.0, 0.0, 0.0), 1.0), noise);
  ASSERT_TRUE(empty.corner_ids.empty());
  TargetDetector grid_detector(aprilGrid());
  TargetDetector board_detector(checkerboard());
  EXPECT_EQ(grid_detector.detect(empty.image).rejection, RejectionReason::kNoTarget);
  const TargetDetection board = board_detector.detect(empty.image);
  EXPECT_EQ(board.rejection, RejectionReason::kNoTarget);
  EXPECT_TRUE(board.corner_ids.empty());
  // A checkerboard detector does not take an AprilGrid for a board.
  const RenderedTarget grid = renderer.render(viewOf(test::cornerCentre(aprilGrid()), 0.75));
  EXPECT_EQ(board_detector.detect(grid.image).rejection, RejectionReason::kNoTarget);
}

TEST(TargetDetectorTest, PartlyVisibleGridGivesTheVisibleCornersOnly) {
  const TargetRenderer renderer(aprilGrid(), test::radtanCamera(), test::kWidth, test::kHeight);
  // Close to one corner of the grid: about a third of it is in view.
  const RenderedTarget rendered = renderer.render(viewOf(aprilGrid().corner(0), 0.45, 10.0));
  ASSERT_GT(rendered.corner_ids.size(), 16u);
  ASSERT_LT(rendered.corner_ids.size(), 100u);
  TargetDetector detector(aprilGrid());
  const TargetDetection detection = detector.detect(rendered.image);
  ASSERT_TRUE(detection.accepted()) << vision::rejectionText(detection.rejection);
  const test::CornerErrors errors = cornerErrors(detection, rendered);
  test::report("AprilGrid partly visible", errors);
  EXPECT_EQ(errors.not_in_view, 0);
  EXPECT_LT(errors.rms_px, 0.1);
  // Every tag whose four corners are in view, at least 10 px inside the image, is found whole.
  std::set<int> detected(detection.corner_ids.begin(), detection.corner_ids.end());
  int whole_tags = 0;
  for (int k = 0; k < aprilGrid().tagCount(); ++k) {
    bool inside = true;
    for (int id : aprilGrid().aprilTagCorners(k)) {
      const auto it = std::find(rendered.corner_ids.begin(), rendered.corner_ids.end(), id);
      inside = inside && it != rendered.corner_ids.end();
      if (!inside) break;
      const Eigen::Vector2d& p = rendered.corner_pixels[it - rendered.corner_ids.begin()];
      inside = p.x() > 10 && p.y() > 10 && p.x() < test::kWidth - 11 && p.y() < test::kHeight - 11;
    }
    if (!inside) continue;
    ++whole_tags;
    for (int id : aprilGrid().aprilTagCorners(k)) EXPECT_TRUE(detected.count(id)) << "tag " << k << " corner " << id;
  }
  EXPECT_GE(whole_tags, 4);
}

TEST(TargetDetectorTest, TagsOfAnotherGridAreIgnoredAndCounted) {
  const TargetRenderer renderer(aprilGrid(), test::pinholeCamera(), test::kWidth, test::kHeight);
  const RenderedTarget whole = renderer.render(viewOf(test::cornerCentre(aprilGrid()), 0.75));
  // The target file says 3 x 2 tags: tags 0..5 are the grid's, the other 30 are not.
  TargetDetector small(smallAprilGrid());
  const TargetDetection detection = small.detect(whole.image);
  EXPECT_TRUE(detection.accepted());
  EXPECT_EQ(detection.cornerCount(), 24);
  EXPECT_EQ(detection.tags_outside_grid, 30);
  // Only the far corner of the 6 x 6 grid in view: every tag there is foreign to the 3 x 2 grid.
  const RenderedTarget far_corner = renderer.render(viewOf(aprilGrid().corner(aprilGrid().cornerCount() - 1), 0.4));
  const TargetDetection foreign = small.detect(far_corner.image);
  EXPECT_EQ(foreign.rejection, RejectionReason::kForeignTagsOnly);
  EXPECT_GT(foreign.tags_outside_grid, 0);
  EXPECT_TRUE(foreign.corner_ids.empty());
}

TEST(TargetDetectorTest, TooFewCornersIsRejectedWithItsReason) {
  const TargetRenderer renderer(smallAprilGrid(), test::pinholeCamera(), test::kWidth, test::kHeight);
  const RenderedTarget rendered = renderer.render(viewOf(test::cornerCentre(smallAprilGrid()), 0.6));
  vision::TargetDetectorOptions options;
  options.min_corners = smallAprilGrid().cornerCount() + 1;
  TargetDetector demanding(smallAprilGrid(), options);
  const TargetDetection detection = demanding.detect(rendered.image);
  EXPECT_EQ(detection.rejection, RejectionReason::kTooFewCorners);
  EXPECT_TRUE(detection.corner_ids.empty());
  options.min_corners = smallAprilGrid().cornerCount();
  TargetDetector content(smallAprilGrid(), options);
  EXPECT_TRUE(content.detect(rendered.image).accepted());
}

TEST(TargetDetectorTest, EquidistantLensGivesAccurateCorners) {
  // Image scale 2 for the AprilGrid (752 x 480): its tags stay above 30 px.
  for (const auto& [target, distance, scale] :
       {std::tuple{&aprilGrid(), 1.0, 2.0}, std::tuple{&checkerboard(), 0.45, 1.0}}) {
    const PinholeCamera fisheye(DistortionModel::kEquidistant,
                                {190.0 * scale, 190.0 * scale, 188.0 * scale, 120.0 * scale},
                                {-0.01, 0.005, -0.002, 0.0003});
    const TargetRenderer renderer(*target, fisheye, static_cast<int>(scale * test::kWidth),
                                  static_cast<int>(scale * test::kHeight));
    const RenderedTarget rendered = renderer.render(viewOf(test::cornerCentre(*target), distance, 25.0, 20.0));
    ASSERT_EQ(static_cast<int>(rendered.corner_ids.size()), target->cornerCount());
    TargetDetector detector(*target);
    const TargetDetection detection = detector.detect(rendered.image);
    ASSERT_TRUE(detection.accepted()) << vision::rejectionText(detection.rejection);
    EXPECT_EQ(detection.corner_ids, rendered.corner_ids);
    const test::CornerErrors errors = cornerErrors(detection, rendered);
    test::report(std::string(kalibrName(target->kind())) + " equidistant", errors);
    EXPECT_LT(errors.rms_px, 0.1);
    EXPECT_LT(errors.max_px, 0.3);
  }
}

TEST(TargetDetectorTest, RefusesCheckerboardsThatLookTheSameTurned) {
  for (const auto& [cols, rows] : {std::pair{7, 5}, std::pair{6, 6}}) {
    try {
      TargetDetector detector(CalibrationTarget::checkerboard({cols, rows, 0.04, 0.04}));
      ADD_FAILURE() << cols << " x " << rows << " accepted";
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find("targetCols"), std::string::npos) << e.what();
    }
  }
}

TEST(TargetDetectorTest, RefusesOptionsOutOfRangeNamingThem) {
  auto messageOf = [](vision::TargetDetectorOptions options) {
    try {
      TargetDetector detector(aprilGrid(), options);
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  vision::TargetDetectorOptions options;
  options.min_corners = 0;
  EXPECT_NE(messageOf(options).find("min_corners"), std::string::npos);
  options = {};
  options.quad_decimate = 0.5;
  EXPECT_NE(messageOf(options).find("quad_decimate"), std::string::npos);
  options = {};
  options.max_subpixel_displacement_px = 0.0;
  EXPECT_NE(messageOf(options).find("max_subpixel_displacement_px"), std::string::npos);
}

TEST(TargetDetectorTest, RefusesImagesThatAreNotEightBitGrey) {
  TargetDetector detector(aprilGrid());
  EXPECT_THROW(detector.detect(cv::Mat()), InvalidArgument);
  EXPECT_THROW(detector.detect(cv::Mat(10, 10, CV_8UC3, cv::Scalar::all(0))), InvalidArgument);
}

}  // namespace
}  // namespace obscal
