// Sub-pixel refinement of X junctions (checkerboard corners, AprilGrid tag corners with Kalibr's
// corner squares), shared by both finders.
#pragma once

#include <opencv2/core.hpp>

namespace obscal {
namespace vision {
namespace detail {

// cv::cornerSubPix with a window of half size `half_window` (px) on the image smoothed by a
// Gaussian of sigma = min(1.5, half_window / 3) px around the point. cornerSubPix places an edge at
// the gradient-weighted mean of the pixels across it; on a sharp edge (one or two pixels wide)
// that mean is pulled towards pixel centres by up to 0.1 px, and a symmetric smoothing spreads the
// edge without moving the junction; a smoothing wider than the window would mix in what lies beyond
// the junction. Returns false (and leaves `point` alone) when the window and smoothing would leave
// the image.
bool refineJunction(const cv::Mat& image, int half_window, cv::Point2f* point);

}  // namespace detail
}  // namespace vision
}  // namespace obscal
