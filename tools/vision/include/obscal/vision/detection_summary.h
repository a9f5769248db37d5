// Per-recording counts of target detection: images with a detection, images rejected by reason,
// corners per accepted image, tags of other grids.
//
// Contract
//   add() counts one image's detection; the accessors never throw. The corner statistics cover the
//   accepted images only (0 when there are none). text() is one line for a tool's output, e.g.
//   "120 images: 100 with the target (corners per image: min 16, mean 98.5, max 144); rejected: 15 no
//   target, 5 too few corners; 12 tags of another grid ignored".
#pragma once

#include <array>
#include <string>

#include "obscal/vision/target_detector.h"

namespace obscal {
namespace vision {

class DetectionSummary {
 public:
  void add(const TargetDetection& detection);

  int images() const { return images_; }
  int accepted() const { return by_reason_[0]; }
  int rejected(RejectionReason reason) const { return by_reason_[static_cast<std::size_t>(reason)]; }
  int minCorners() const { return accepted() ? min_corners_ : 0; }
  int maxCorners() const { return max_corners_; }
  double meanCorners() const { return accepted() ? static_cast<double>(corners_) / accepted() : 0.0; }
  int tagsOutsideGrid() const { return tags_outside_grid_; }
  int tagsDropped() const { return tags_dropped_; }

  std::string text() const;

 private:
  int images_ = 0;
  std::array<int, kRejectionReasonCount> by_reason_{};
  long corners_ = 0;
  int min_corners_ = 0;
  int max_corners_ = 0;
  int tags_outside_grid_ = 0;
  int tags_dropped_ = 0;
};

}  // namespace vision
}  // namespace obscal
