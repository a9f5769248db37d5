// The calibration state as diagnostic_msgs/DiagnosticStatus entries (published on /diagnostics):
// one per parameter block ("<node>: extrinsic_rotation", "...: extrinsic_translation",
// "...: time_offset") with level OK when trusted and WARN otherwise, the verdict and reason as the
// message and key/values for value, std per axis, tolerance, trusted, verdict, reason, advice;
// plus one summary entry ("<node>: calibration") with the calibrator's status, the counts, and
// whether the static transform is published or withheld and why.
#pragma once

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

}  // namespace obscal::ros_node
