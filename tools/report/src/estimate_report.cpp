#include "obscal/report/estimate_report.h"

#include <cmath>
#include <limits>

#include "obscal/output/verdict_text.h"

namespace obscal::report {
namespace {

// The block's value: the rotation vector Log(C_bc), the translation r_cb_b, tau_bc.
Eigen::VectorXd blockValue(const CalibrationEstimate& e, CalibrationBlock block) {
  switch (block) {
    case CalibrationBlock::kExtrinsicRotation:
      return e.T_bc.rotation().Log();
    case CalibrationBlock::kExtrinsicTranslation:
      return e.T_bc.translation();
    case CalibrationBlock::kTimeOffset:
      break;
  }
  return Eigen::VectorXd::Constant(1, e.tau_bc_s);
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
    const double scale = displayScale(p.block);
    ParameterRow row;
    row.name = calibrationBlockName(p.block);
    row.verdict = verdictName(p.verdict);
    row.trusted = p.trusted;
    row.unit = displayUnit(p.block);
    if (estimate.valid) row.value = toDisplay(blockValue(estimate, p.block), scale);
    row.stddev = toDisplay(p.stddev, scale);
    row.tolerance = p.tolerance * scale;
    for (const Eigen::VectorXd& d : p.unobservable_directions) {
      if (d.size() == 3) row.unobservable_directions.push_back(d);
    }
    row.reason = output::parameterReason(p);
    row.advice = output::parameterAdvice(p);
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

BlockEstimate blockEstimate(const std::string& label, const CalibrationEstimate& estimate, CalibrationBlock block) {
  const double scale = displayScale(block);
  const int size = block == CalibrationBlock::kTimeOffset ? 1 : 3;
  BlockEstimate out;
  out.label = label;
  out.value = blockValue(estimate, block) * scale;
  const ParameterReport* p = estimate.find(block);
  if (p && estimate.covariance.rows() >= p->offset + size) {
    out.covariance = estimate.covariance.block(p->offset, p->offset, size, size) * scale * scale;
  } else {
    out.covariance = Eigen::MatrixXd::Constant(size, size, std::numeric_limits<double>::infinity());
  }
  return out;
}

}  // namespace obscal::report
