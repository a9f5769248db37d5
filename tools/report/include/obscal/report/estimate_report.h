// From the calibrator's result (calib/calibration_result.h) to the report's plain data: shared by
// obscal_calibrate, obscal_lcm_live and obscal_ros_node so that every tool shows a parameter the same
// way. Display units: rotation in deg, translation in cm, time offset in ms.
//
// Contract
//   setEstimate(report, estimate) fills status, valid, all_trusted and one ParameterRow per block
//     of the estimate (value: the rotation vector Log(C_bc), the translation r_cb_b, tau_bc),
//     with standard deviations (+inf along unobservable directions), tolerance, unobservable
//     directions, reason and advice (output/verdict_text.h), converted to display units.
//   countRows(counts) lists the calibrator's counts in the result file's order and names.
//   blockEstimate(label, estimate, block) is the block's value and marginal covariance (display
//     units) from the estimate's covariance at the block's offset; +inf when the estimate has no
//     such block.
//   Units: display_units.h.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "obscal/calib/calibration_result.h"
#include "obscal/report/display_units.h"
#include "obscal/report/report_data.h"

namespace obscal::report {

void setEstimate(ReportData& report, const CalibrationEstimate& estimate);
std::vector<std::pair<std::string, std::string>> countRows(const MeasurementCounts& counts);
BlockEstimate blockEstimate(const std::string& label, const CalibrationEstimate& estimate, CalibrationBlock block);

}  // namespace obscal::report
