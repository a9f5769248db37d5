#include "obscal/vision/detection_summary.h"

#include <algorithm>
#include <cstdio>

namespace obscal {
namespace vision {

void DetectionSummary::add(const TargetDetection& detection) {
  ++images_;
  ++by_reason_[static_cast<std::size_t>(detection.rejection)];
  tags_outside_grid_ += detection.tags_outside_grid;
  tags_dropped_ += detection.tags_dropped;
  if (!detection.accepted()) return;
  const int n = detection.cornerCount();
  corners_ += n;
  min_corners_ = accepted() == 1 ? n : std::min(min_corners_, n);
  max_corners_ = std::max(max_corners_, n);
}

std::string DetectionSummary::text() const {
  char line[160];
  std::snprintf(line, sizeof(line), "%d images: %d with the target", images_, accepted());
  std::string text = line;
  if (accepted()) {
    std::snprintf(line, sizeof(line), " (corners per image: min %d, mean %.1f, max %d)", minCorners(), meanCorners(),
                  maxCorners());
    text += line;
  }
  std::string rejected;
  for (int r = 1; r < kRejectionReasonCount; ++r) {
    if (by_reason_[static_cast<std::size_t>(r)] == 0) continue;
    rejected += (rejected.empty() ? "" : ", ") + std::to_string(by_reason_[static_cast<std::size_t>(r)]) + " " +
                rejectionText(static_cast<RejectionReason>(r));
  }
  if (!rejected.empty()) text += "; rejected: " + rejected;
  if (tags_outside_grid_) text += "; " + std::to_string(tags_outside_grid_) + " tags of another grid ignored";
  if (tags_dropped_) text += "; " + std::to_string(tags_dropped_) + " grid tags dropped";
  return text;
}

}  // namespace vision
}  // namespace obscal
