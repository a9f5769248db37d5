// Finds a calibration target (models/calibration_target.h) in an 8-bit grey image: the target's
// corner ids and their sub-pixel positions, or why the image is rejected.
//
// Contract
//   TargetDetector(target, options) throws InvalidArgument for options out of range (named), and for
//   a checkerboard whose orientation cannot be told from its squares (below). detect(image) throws
//   InvalidArgument unless image is a non-empty CV_8UC1 cv::Mat. Otherwise it never throws: an image
//   without a usable target is a TargetDetection with a rejection reason and no corners. Pixels are in
//   OpenCV's convention (integer coordinates at pixel centres). An accepted detection holds at least
//   options.min_corners corners, each id once, in ascending id order. detect() is not reentrant: one
//   detector per thread.
//
// AprilGrid (Kalibr's, tag36h11 with a black border two bits wide, target_texture.h): libapriltag 3
//   with tag36h11's codes laid out in that border (the library's own family has a one-bit border and
//   cannot decode Kalibr's print), run on the image brightened towards its 3 x 3 maximum at two
//   strengths (0.5 and 0.25, merged by id): Kalibr's corner squares touch the tags, and libapriltag's
//   segmentation would otherwise merge them with the tags into one black region. A decoded tag whose
//   id is not in the grid is ignored and counted (tags_outside_grid: another target in view, or a
//   target file for another grid). The four corners of tag k are corners aprilTagCorners(k), in
//   libapriltag's corner order (bottom-left, bottom-right, top-right, top-left of the upright tag).
//   Each corner is refined by cv::cornerSubPix on the X junction that Kalibr's corner squares make,
//   on the image smoothed locally (src/corner_refinement.h), with a window of half size
//   0.8 min(0.2, tagSpacing) x (the tag's shortest side in pixels), clamped to
//   [1, max_subpixel_half_window_px]. A tag is dropped (tags_dropped) when its id is decoded twice,
//   when a refinement window would leave the image, or when refinement moves a corner more than
//   max_subpixel_displacement_px (the junction was not where the tag said: blur, occlusion).
//   Partly visible grids give the corners of the tags that are fully in view. Below about 12 px per
//   tag side the window shrinks to 3 x 3 px and corners are good to a few tenths of a pixel only
//   (docs/target_detection.md).
// Checkerboard: cv::findChessboardCornersSB on the whole board, each corner then refined as an X
//   junction like the AprilGrid's (window 0.4 x the shortest square side in the image; a corner too
//   near the image border for the window keeps OpenCV's position). A board only partly in view is
//   not found (kNoTarget): its corners could not be named. OpenCV orders the corners up to a mirror
//   and a 180-degree turn; both are resolved here. The mirror by the handedness of the grid in the
//   image: the printed face is seen from its front, target x to the right and y up, so
//   u_x v_y - v_x u_y < 0 for the image directions of target x and y. The turn by the colour of the
//   squares: with Kalibr's print the square between corners (r, c) and (r + 1, c + 1) is black iff
//   r + c is even, and a 180-degree turn inverts every square's colour only if targetCols +
//   targetRows is odd. A board with targetCols + targetRows even (a 7 x 5 board, any square board)
//   looks the same turned by 180 degrees; its corners cannot be named from one image, and the
//   constructor refuses it. When the squares do not tell white from black by
//   kMinOrientationContrastGrey, the image is rejected (kAmbiguousOrientation).
//
// Memory layout: the target, the options and, for an AprilGrid, the libapriltag detector and family.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "obscal/models/calibration_target.h"

namespace obscal {
namespace vision {

enum class RejectionReason {
  kNone,                  // accepted
  kNoTarget,              // no tag of any grid / no checkerboard of the target's size
  kForeignTagsOnly,       // AprilGrid: tags were decoded, none of them belongs to the grid
  kTooFewCorners,         // fewer than min_corners corners survived
  kAmbiguousOrientation,  // checkerboard: the squares' colours did not tell the board's orientation
};
constexpr int kRejectionReasonCount = 5;
// "accepted", "no target", "only tags of another grid", "too few corners", "ambiguous orientation".
const char* rejectionText(RejectionReason reason);

// Least mean grey difference between the white and the black squares for a checkerboard's orientation.
constexpr double kMinOrientationContrastGrey = 5.0;

struct TargetDetectorOptions {
  int min_corners = 16;  // Kalibr's minTagsForValidObs: 4 tags of 4 corners
  // AprilGrid:
  double quad_decimate = 1.0;  // libapriltag's quad_decimate: > 1 finds tags faster, and misses small ones
  int max_corrected_bits = 2;  // bit errors libapriltag may correct in a code
  int max_subpixel_half_window_px = 8;
  double max_subpixel_displacement_px = 2.0;
};

struct TargetDetection {
  RejectionReason rejection = RejectionReason::kNoTarget;
  std::vector<int> corner_ids;                 // ascending
  std::vector<Eigen::Vector2d> corner_pixels;  // beside corner_ids
  int tags_outside_grid = 0;                   // AprilGrid: decoded tags not in the grid, ignored
  int tags_dropped = 0;                        // AprilGrid: grid tags dropped (see the header)

  bool accepted() const { return rejection == RejectionReason::kNone; }
  int cornerCount() const { return static_cast<int>(corner_ids.size()); }
};

class TargetDetector {
 public:
  explicit TargetDetector(const CalibrationTarget& target, const TargetDetectorOptions& options = {});
  ~TargetDetector();
  TargetDetector(const TargetDetector&) = delete;
  TargetDetector& operator=(const TargetDetector&) = delete;

  TargetDetection detect(const cv::Mat& image);

  const CalibrationTarget& target() const;
  // One line naming everything a detection depends on: the detector's version, the libraries', the
  // target's parameters and the options. Detections made under another fingerprint may differ.
  std::string fingerprint() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace vision
}  // namespace obscal
