#include "corner_refinement.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace obscal {
namespace vision {
namespace detail {
namespace {

constexpr double kMaxSmoothingPx = 1.5;

}  // namespace

bool refineJunction(const cv::Mat& image, int half_window, cv::Point2f* point) {
  const double sigma = std::min(kMaxSmoothingPx, half_window / 3.0);
  const int reach = half_window + static_cast<int>(std::ceil(3.0 * sigma)) + 2;
  const int cx = static_cast<int>(std::lround(point->x)), cy = static_cast<int>(std::lround(point->y));
  const cv::Rect patch(cx - reach, cy - reach, 2 * reach + 1, 2 * reach + 1);
  if ((patch & cv::Rect(0, 0, image.cols, image.rows)) != patch) return false;
  cv::Mat smoothed;
  cv::GaussianBlur(image(patch), smoothed, cv::Size(0, 0), sigma, sigma, cv::BORDER_REPLICATE);
  std::vector<cv::Point2f> corner{*point - cv::Point2f(static_cast<float>(patch.x), static_cast<float>(patch.y))};
  cv::cornerSubPix(smoothed, corner, cv::Size(half_window, half_window), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 40, 1e-3));
  *point = corner[0] + cv::Point2f(static_cast<float>(patch.x), static_cast<float>(patch.y));
  return true;
}

}  // namespace detail
}  // namespace vision
}  // namespace obscal
