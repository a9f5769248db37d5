#include "obscal/report/estimate_report.h"

#include <cmath>
#include <limits>

namespace obscal::report {
namespace {

Eigen::VectorXd blockValue(const CalibrationEstimate& e, const std::string& block) {
  if (block == "extrinsic_rotation") return e.T_bc.rotation().Log();
  if (block == "extrinsic_translation") return e.T_bc.translation();
  return Eigen::VectorXd::Constant(1, e.tau_bc_s);
}

// Offset and size of a block in the covariance (calibration_result.h).
std::pair<int, int> blockRange(const std::string& block, bool position_sensor) {
  if (block == "extrinsic_rotation") return {0, 3};
  if (block == "extrinsic_translation") return {position_sensor ? 0 : 3, 3};
  return {position_sensor ? 3 : 6, 1};
}

std::vector<double> toDisplay(const Eigen::VectorXd& v, double scale) {
  std::vector<double> out;
  for (Eigen::Index k = 0; k < v.size(); ++k) out.push_back(v[k] * scale);
  return out;
}

}  // namespace

void setEstimate(ReportData& report, const CalibrationEstimate& estimate) {
  report.status = estimate.status;
  report.valid = estimate.valid;
  report.all_trusted = estimate.valid && estimate.allTrusted();
  report.parameters.clear();
  for (const ParameterReport& p : estimate.parameters) {
    const double scale = displayScale(p.name);
    ParameterRow row;
    row.name = p.name;
    row.verdict = verdictName(p.verdict);
    row.trusted = p.trusted;
    row.unit = displayUnit(p.name);
    if (estimate.valid) row.value = toDisplay(blockValue(estimate, p.name), scale);
    row.stddev = toDisplay(p.stddev, scale);
    row.tolerance = p.tolerance * scale;
    for (const Eigen::VectorXd& d : p.unobservable_directions) {
      if (d.size() == 3) row.unobservable_directions.push_back(d);
    }
    row.reason = p.reason;
    row.advice = p.advice;
    report.parameters.push_back(std::move(row));
  }
}

std::vector<std::pair<std::string, std::string>> countRows(const MeasurementCounts& c) {
  const auto s = [](std::size_t v) { return std::to_string(v); };
  return {{"local_accepted", s(c.local_accepted)},
          {"global_accepted", s(c.global_accepted)},
          {"keyframes", s(c.keyframes)},
          {"marginalized", s(c.marginalized)},
          {"rejected_non_finite", s(c.rejected_non_finite)},
          {"rejected_out_of_order", s(c.rejected_out_of_order)},
          {"rejected_bad_covariance", s(c.rejected_bad_covariance)},
          {"rejected_outside_local_span", s(c.rejected_outside_local_span)},
          {"rejected_in_local_gap", s(c.rejected_in_local_gap)}};
}

BlockEstimate blockEstimate(const std::string& label, const CalibrationEstimate& estimate, const std::string& block,
                            bool position_sensor) {
  const double scale = displayScale(block);
  const auto [offset, size] = blockRange(block, position_sensor);
  BlockEstimate out;
  out.label = label;
  out.value = blockValue(estimate, block) * scale;
  if (estimate.covariance.rows() >= offset + size) {
    out.covariance = estimate.covariance.block(offset, offset, size, size) * scale * scale;
  } else {
    out.covariance = Eigen::MatrixXd::Constant(size, size, std::numeric_limits<double>::infinity());
  }
  return out;
}

}  // namespace obscal::report
