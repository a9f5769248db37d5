// The calibration state as diagnostic_msgs/DiagnosticStatus entries (published on /diagnostics):
// one per parameter block ("<node>: extrinsic_rotation", "...: extrinsic_translation",
// "...: time_offset") with level OK when trusted and WARN otherwise, the verdict and reason as the
// message and key/values for value, std per axis, tolerance, trusted, verdict, reason, advice;
// plus one summary entry ("<node>: calibration") with the calibrator's status, the counts, and
// whether the static transform is published or withheld and why; for a camera (~image_topic) also the
// image counts (addImageCounts).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <diagnostic_msgs/DiagnosticStatus.h>

#include "obscal/calib/calibration_result.h"

namespace obscal::ros_node {

// Why the extrinsic may not be published as a static transform, or empty when it may: every
// extrinsic block (rotation, translation; translation only for a position sensor) must be trusted.
std::string staticTransformWithheldReason(const CalibrationEstimate& estimate);

std::vector<diagnostic_msgs::DiagnosticStatus> diagnosticsOf(const CalibrationEstimate& estimate,
                                                             const std::string& node_name,
                                                             const std::string& hardware_id,
                                                             bool transform_published);

// A camera's images (~image_topic): received, detected with the target, without it (rejected by the
// detector), dropped before detection (the detection queue was full: detection behind the camera).
struct ImageCounts {
  std::size_t received = 0;
  std::size_t with_target = 0;
  std::size_t without_target = 0;
  std::size_t dropped = 0;
};

// Appends images_received, images_with_target, images_without_target, images_dropped to `summary`.
void addImageCounts(diagnostic_msgs::DiagnosticStatus& summary, const ImageCounts& counts);

}  // namespace obscal::ros_node
