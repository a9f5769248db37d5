#include "obscal/calib/consistency_check.h"

#include <cmath>
#include <sstream>

#include <Eigen/Cholesky>

#include "obscal/calib/calibrator.h"
#include "obscal/core/errors.h"

namespace obscal {
namespace {

const ParameterReport* findBlock(const CalibrationEstimate& e, const std::string& name) {
  for (const ParameterReport& p : e.parameters) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

// Offset and size of a block in the covariance (calibration_gate.h's tangent order).
std::pair<int, int> blockRange(const std::string& name, bool position_sensor) {
  if (name == "extrinsic_rotation") return {0, 3};
  if (name == "extrinsic_translation") return {position_sensor ? 0 : 3, 3};
  return {position_sensor ? 3 : 6, 1};
}

Eigen::VectorXd blockValue(const CalibrationEstimate& e, const std::string& name, const CalibrationEstimate& reference) {
  if (name == "extrinsic_rotation") return e.T_bc.rotation().minus(reference.T_bc.rotation());
  if (name == "extrinsic_translation") return e.T_bc.translation();
  return Eigen::VectorXd::Constant(1, e.tau_bc_s);
}

double chiSquare999(int dof) { return dof == 3 ? 16.27 : 10.83; }

CalibrationEstimate calibrateHalf(const MeasurementLog& part, const CalibratorOptions& options) {
  Calibrator calibrator(options);
  replay(part, calibrator);
  return calibrator.estimate();
}

}  // namespace

void checkSplitHalfConsistency(const MeasurementLog& log, const CalibratorOptions& options,
                               CalibrationEstimate& estimate) {
  ConsistencyResult& result = estimate.consistency;
  result = ConsistencyResult{};
  if (!estimate.valid || log.global.size() < 2) {
    result.note = "not checked: no estimate";
    return;
  }
  CalibratorOptions half_options = options;
  half_options.consistency_check = false;
  half_options.estimate_noise_from_data = false;
  half_options.local_rotation_noise_rad_per_sqrt_s = estimate.noise.local_rotation_rad_per_sqrt_s;
  half_options.local_translation_noise_m_per_sqrt_s = estimate.noise.local_translation_m_per_sqrt_s;
  half_options.global_rotation_noise_rad = estimate.noise.global_rotation_rad;
  half_options.global_translation_noise_m = estimate.noise.global_translation_m;

  const Timestamp begin = log.global.front().t_c_ns;
  const Timestamp end = log.global.back().t_c_ns + 1;
  const Timestamp middle = begin + (end - begin) / 2;
  const Timestamp margin = fromSeconds(std::max(std::abs(options.time_offset_search_min_s),
                                                std::abs(options.time_offset_search_max_s)) + 1.0);
  CalibrationEstimate halves[2];
  try {
    halves[0] = calibrateHalf(slice(log, begin, middle, margin), half_options);
    halves[1] = calibrateHalf(slice(log, middle, end, margin), half_options);
  } catch (const Error& e) {  // a half too degenerate or too short for the calibrator
    result.note = std::string("not checked: a half could not be calibrated (") + e.what() + ")";
    return;
  }
  if (!halves[0].valid || !halves[1].valid) {
    result.note = "not checked: a half is too short to calibrate on its own";
    return;
  }
  result.checked = true;
  result.halves = {halves[0], halves[1]};
  result.begin_ns = begin, result.middle_ns = middle, result.end_ns = end;
  std::ostringstream summary;
  for (ParameterReport& p : estimate.parameters) {
    const ParameterReport* a = findBlock(halves[0], p.name);
    const ParameterReport* b = findBlock(halves[1], p.name);
    if (!p.trusted || !a || !b || !a->stddev.allFinite() || !b->stddev.allFinite()) continue;
    const auto [offset, size] = blockRange(p.name, log.position_sensor);
    const Eigen::VectorXd d = blockValue(halves[0], p.name, estimate) - blockValue(halves[1], p.name, estimate);
    const Eigen::MatrixXd S = halves[0].covariance.block(offset, offset, size, size) +
                              halves[1].covariance.block(offset, offset, size, size);
    const double distance = d.dot(S.ldlt().solve(d));
    summary << p.name << " " << std::sqrt(distance) << " sigma; ";
    result.distances_sigma.emplace_back(p.name, std::sqrt(distance));
    result.distances_sigma.emplace_back(p.name, std::sqrt(distance));
    if (!(distance <= chiSquare999(size))) {
      std::ostringstream reason;
      reason << "the two halves of the recording disagree by " << std::sqrt(distance)
             << " standard deviations (difference " << d.transpose() << "), far beyond their reported "
             << "uncertainty: the noise model does not describe the data";
      p.trusted = false;
      p.reason = reason.str();
      p.advice = "check the data for drift, jumps or a changing time offset; record longer or repeat the recording";
      ++result.blocks_rejected;
    }
  }
  result.note = "split-half distances: " + summary.str();
}

}  // namespace obscal
