// The report of a live tool (obscal_lcm_live, obscal_ros_node) at shutdown, from what such a tool
// has: the final estimate and the result document's "input" section.
//
// Contract
//   liveReport(tool, title, estimate, input) fills the parameters (estimate_report.h) and the
//   input summary: every object member of `input` becomes a stream (its role the key, its facts the
//   object's leaves flattened as "a.b" -> value, in document order), every other member a count.
//   The live tools stream measurements into the calibrator and keep no history, and they do not run
//   the split-half check, so the trajectory, residual, time-offset, observability and consistency
//   sections are "not available" with that reason; nothing is made up.
#pragma once

#include <string>

#include "obscal/calib/calibration_result.h"
#include "obscal/output/result_document.h"
#include "obscal/report/report_data.h"

namespace obscal::report {

ReportData liveReport(const std::string& tool, const std::string& title, const CalibrationEstimate& estimate,
                      const output::Document& input);

}  // namespace obscal::report
