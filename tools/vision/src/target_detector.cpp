#include "obscal/vision/target_detector.h"

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "aprilgrid_finder.h"
#include "checkerboard_finder.h"
#include "obscal/core/errors.h"

namespace obscal {
namespace vision {
namespace {

// Raise when a change to this library can change what it detects: cached detections of another
// version are not used (detection_cache.h).
constexpr int kDetectorVersion = 1;

void validate(const TargetDetectorOptions& o) {
  auto fail = [](const std::string& what) { throw InvalidArgument("TargetDetector: " + what); };
  if (o.min_corners < 1) fail("min_corners = " + std::to_string(o.min_corners) + " must be at least 1");
  if (!(o.quad_decimate >= 1.0 && std::isfinite(o.quad_decimate))) {
    fail("quad_decimate = " + std::to_string(o.quad_decimate) + " must be finite and at least 1");
  }
  if (o.max_corrected_bits < 0 || o.max_corrected_bits > 3) {
    fail("max_corrected_bits = " + std::to_string(o.max_corrected_bits) + " must lie in [0, 3]");
  }
  if (o.max_subpixel_half_window_px < 1) {
    fail("max_subpixel_half_window_px = " + std::to_string(o.max_subpixel_half_window_px) + " must be at least 1");
  }
  if (!(o.max_subpixel_displacement_px > 0.0)) {
    fail("max_subpixel_displacement_px = " + std::to_string(o.max_subpixel_displacement_px) + " must be positive");
  }
}

std::string exact(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.17g", value);
  return text;
}

}  // namespace

const char* rejectionText(RejectionReason reason) {
  switch (reason) {
    case RejectionReason::kNone:
      return "accepted";
    case RejectionReason::kNoTarget:
      return "no target";
    case RejectionReason::kForeignTagsOnly:
      return "only tags of another grid";
    case RejectionReason::kTooFewCorners:
      return "too few corners";
    case RejectionReason::kAmbiguousOrientation:
      return "ambiguous orientation";
  }
  return "unknown";
}

struct TargetDetector::Impl {
  Impl(const CalibrationTarget& t, const TargetDetectorOptions& o) : target(t), options(o) {
    validate(o);
    if (t.kind() == TargetKind::kAprilGrid) {
      aprilgrid.emplace(t, o);
    } else {
      detail::requireOrientableCheckerboard(t);
    }
  }
  CalibrationTarget target;
  TargetDetectorOptions options;
  std::optional<detail::AprilGridFinder> aprilgrid;
};

TargetDetector::TargetDetector(const CalibrationTarget& target, const TargetDetectorOptions& options)
    : impl_(std::make_unique<Impl>(target, options)) {}

TargetDetector::~TargetDetector() = default;

const CalibrationTarget& TargetDetector::target() const { return impl_->target; }

TargetDetection TargetDetector::detect(const cv::Mat& image) {
  if (image.empty() || image.type() != CV_8UC1) {
    throw InvalidArgument("TargetDetector: the image must be a non-empty 8-bit grey cv::Mat (CV_8UC1), got type " +
                          std::to_string(image.type()) + " of " + std::to_string(image.cols) + " x " +
                          std::to_string(image.rows));
  }
  TargetDetection detection =
      impl_->aprilgrid ? impl_->aprilgrid->find(image) : detail::findCheckerboard(impl_->target, image);
  if (detection.accepted() && detection.cornerCount() < impl_->options.min_corners) {
    detection.rejection = RejectionReason::kTooFewCorners;
  }
  if (!detection.accepted()) {
    detection.corner_ids.clear();
    detection.corner_pixels.clear();
  }
  return detection;
}

std::string TargetDetector::fingerprint() const {
  const CalibrationTarget& t = impl_->target;
  const TargetDetectorOptions& o = impl_->options;
  std::string text = "obscal target detector " + std::to_string(kDetectorVersion) + ", OpenCV " CV_VERSION
                     ", libapriltag " OBSCAL_APRILTAG_VERSION "; " + kalibrName(t.kind());
  if (t.kind() == TargetKind::kAprilGrid) {
    const AprilGridParameters& p = t.aprilGridParameters();
    text += " tagCols " + std::to_string(p.tag_cols) + " tagRows " + std::to_string(p.tag_rows) + " tagSize " +
            exact(p.tag_size_m) + " tagSpacing " + exact(p.tag_spacing);
  } else {
    const CheckerboardParameters& p = t.checkerboardParameters();
    text += " targetCols " + std::to_string(p.corner_cols) + " targetRows " + std::to_string(p.corner_rows) +
            " rowSpacingMeters " + exact(p.row_spacing_m) + " colSpacingMeters " + exact(p.col_spacing_m);
  }
  text += "; min_corners " + std::to_string(o.min_corners) + " quad_decimate " + exact(o.quad_decimate) +
          " max_corrected_bits " + std::to_string(o.max_corrected_bits) + " max_subpixel_half_window_px " +
          std::to_string(o.max_subpixel_half_window_px) + " max_subpixel_displacement_px " +
          exact(o.max_subpixel_displacement_px);
  return text;
}

}  // namespace vision
}  // namespace obscal
