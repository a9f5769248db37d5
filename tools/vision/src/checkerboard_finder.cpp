#include "checkerboard_finder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "corner_refinement.h"
#include "obscal/core/errors.h"

namespace obscal {
namespace vision {
namespace detail {
namespace {

constexpr int kMaxHalfWindowPx = 8;

// OpenCV's corner array, read in the target's (row, column) order after a mirror or turn of it.
class Grid {
 public:
  Grid(const std::vector<cv::Point2f>& corners, int rows, int cols) : corners_(corners), rows_(rows), cols_(cols) {}

  cv::Point2f at(int r, int c) const {
    const int row = flip_rows_ ? rows_ - 1 - r : r;
    const int col = flip_cols_ ? cols_ - 1 - c : c;
    return corners_[static_cast<std::size_t>(row * cols_ + col)];
  }
  void flipColumns() { flip_cols_ = !flip_cols_; }
  void turnHalf() {
    flip_rows_ = !flip_rows_;
    flip_cols_ = !flip_cols_;
  }

 private:
  const std::vector<cv::Point2f>& corners_;
  int rows_, cols_;
  bool flip_rows_ = false, flip_cols_ = false;
};

// Mean grey of a 3 x 3 patch centred on `point` (bilinear).
double greyAt(const cv::Mat& image, cv::Point2f point) {
  cv::Mat patch;
  cv::getRectSubPix(image, cv::Size(3, 3), point, patch, CV_32F);
  return cv::mean(patch)[0];
}

// Mean grey of the squares the grid's order expects white minus that of those it expects black:
// the square between corners (r, c) and (r + 1, c + 1) is black iff r + c is even.
double squareContrast(const cv::Mat& image, const Grid& grid, int rows, int cols) {
  double white = 0.0, black = 0.0;
  int whites = 0, blacks = 0;
  for (int r = 0; r + 1 < rows; ++r) {
    for (int c = 0; c + 1 < cols; ++c) {
      const cv::Point2f centre =
          0.25f * (grid.at(r, c) + grid.at(r, c + 1) + grid.at(r + 1, c) + grid.at(r + 1, c + 1));
      const double grey = greyAt(image, centre);
      if ((r + c) % 2 == 0) {
        black += grey;
        ++blacks;
      } else {
        white += grey;
        ++whites;
      }
    }
  }
  return white / whites - black / blacks;
}

}  // namespace

void requireOrientableCheckerboard(const CalibrationTarget& target) {
  const CheckerboardParameters& p = target.checkerboardParameters();
  if ((p.corner_cols + p.corner_rows) % 2 == 0) {
    throw InvalidArgument("TargetDetector: a checkerboard of targetCols = " + std::to_string(p.corner_cols) +
                          " and targetRows = " + std::to_string(p.corner_rows) +
                          " inner corners looks the same turned by 180 degrees (their sum is even), so its corners "
                          "cannot be named from an image; use a board with one odd and one even count (e.g. 7 x 6) "
                          "or an AprilGrid");
  }
}

TargetDetection findCheckerboard(const CalibrationTarget& target, const cv::Mat& image) {
  const int cols = target.checkerboardParameters().corner_cols;
  const int rows = target.checkerboardParameters().corner_rows;
  TargetDetection detection;
  std::vector<cv::Point2f> found;
  const int flags = cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_EXHAUSTIVE;
  if (!cv::findChessboardCornersSB(image, cv::Size(cols, rows), found, flags) ||
      found.size() != static_cast<std::size_t>(rows * cols)) {
    detection.rejection = RejectionReason::kNoTarget;
    return detection;
  }
  Grid grid(found, rows, cols);
  // Seen from the front, target x points right and y up: in the image (v down) the cross product of
  // the x and y directions is negative. A positive one is OpenCV's mirrored order.
  const cv::Point2f x_dir = grid.at(0, cols - 1) - grid.at(0, 0);
  const cv::Point2f y_dir = grid.at(rows - 1, 0) - grid.at(0, 0);
  if (x_dir.x * y_dir.y - x_dir.y * y_dir.x > 0.0f) grid.flipColumns();
  const double contrast = squareContrast(image, grid, rows, cols);
  if (!(std::abs(contrast) >= kMinOrientationContrastGrey)) {
    detection.rejection = RejectionReason::kAmbiguousOrientation;
    return detection;
  }
  if (contrast < 0.0) grid.turnHalf();  // the odd sum makes a half turn invert every square
  // findChessboardCornersSB's corners (without its slower CALIB_CB_ACCURACY, which this refinement
  // makes unnecessary) are good to a few tenths of a pixel; refined as X junctions
  // within 0.4 of the shortest square side in the image (the next corner is a side away).
  double shortest = std::numeric_limits<double>::infinity();
  auto side = [&](int r0, int c0, int r1, int c1) {
    return static_cast<double>(cv::norm(grid.at(r1, c1) - grid.at(r0, c0)));
  };
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      if (c + 1 < cols) shortest = std::min(shortest, side(r, c, r, c + 1));
      if (r + 1 < rows) shortest = std::min(shortest, side(r, c, r + 1, c));
    }
  }
  const int half = std::clamp(static_cast<int>(0.4 * shortest), 1, kMaxHalfWindowPx);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      cv::Point2f p = grid.at(r, c);
      refineJunction(image, half, &p);  // a corner too near the border keeps OpenCV's position
      detection.corner_ids.push_back(r * cols + c);
      detection.corner_pixels.emplace_back(p.x, p.y);
    }
  }
  detection.rejection = RejectionReason::kNone;
  return detection;
}

}  // namespace detail
}  // namespace vision
}  // namespace obscal
