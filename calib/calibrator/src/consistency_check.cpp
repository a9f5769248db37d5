#include "obscal/calib/consistency_check.h"

#include <cmath>
#include <future>
#include <sstream>
#include <string>

#include <Eigen/Cholesky>

#include "fixed_noise_options.h"
#include "obscal/calib/calibrator.h"
#include "obscal/core/errors.h"

namespace obscal {
namespace {

// The block's value in the covariance's tangent (calibration_result.h): the rotation relative to
// `reference`, so that two halves' values differ by their tangent difference.
Eigen::VectorXd blockValue(const CalibrationEstimate& e, CalibrationBlock block, const CalibrationEstimate& reference) {
  switch (block) {
    case CalibrationBlock::kExtrinsicRotation:
      return e.T_bc.rotation().minus(reference.T_bc.rotation());
    case CalibrationBlock::kExtrinsicTranslation:
      return e.T_bc.translation();
    case CalibrationBlock::kTimeOffset:
      break;
  }
  return Eigen::VectorXd::Constant(1, e.tau_bc_s);
}

CalibrationEstimate calibrateHalf(const MeasurementLog& part, const CalibratorOptions& options) {
  Calibrator calibrator(options);
  replay(part, calibrator);
  return calibrator.estimate();
}

}  // namespace

double splitHalfQuantile(int dimension) { return dimension == 3 ? 16.27 : 10.83; }

SplitHalves calibrateSplitHalves(const MeasurementLog& log, const CalibratorOptions& options, const NoiseLevels& noise,
                                 HalvesSchedule schedule) {
  SplitHalves split;
  if (log.global.size() < 2) {
    split.note = "not checked: no estimate";
    return split;
  }
  const CalibratorOptions half_options = detail::withFixedNoise(options, noise);
  split.begin_ns = log.global.front().t_c_ns;
  split.end_ns = log.global.back().t_c_ns + 1;
  split.middle_ns = split.begin_ns + (split.end_ns - split.begin_ns) / 2;
  const Timestamp margin = fromSeconds(std::max(std::abs(options.time_offset_search_min_s),
                                                std::abs(options.time_offset_search_max_s)) + 1.0);
  try {
    // The halves share nothing: concurrently, the first is calibrated on a second thread (the
    // result does not depend on it; a check costs about the wall time of one half, not of two).
    const auto policy = schedule == HalvesSchedule::kConcurrent ? std::launch::async : std::launch::deferred;
    std::future<CalibrationEstimate> first = std::async(policy, [&] {
      return calibrateHalf(slice(log, split.begin_ns, split.middle_ns, margin), half_options);
    });
    split.halves[1] = calibrateHalf(slice(log, split.middle_ns, split.end_ns, margin), half_options);
    split.halves[0] = first.get();
  } catch (const Error& e) {  // a half too degenerate or too short for the calibrator
    split.note = std::string("not checked: a half could not be calibrated (") + e.what() + ")";
    return split;
  }
  if (!split.halves[0].valid || !split.halves[1].valid) {
    split.note = "not checked: a half is too short to calibrate on its own";
    return split;
  }
  split.calibrated = true;
  return split;
}

void judgeSplitHalves(const SplitHalves& split, CalibrationEstimate& estimate) {
  ConsistencyResult& result = estimate.consistency;
  result = ConsistencyResult{};
  if (!estimate.valid) {
    result.note = "not checked: no estimate";
    return;
  }
  if (!split.calibrated) {
    result.note = split.note;
    return;
  }
  const CalibrationEstimate* halves = split.halves;
  result.checked = true;
  result.halves = {halves[0], halves[1]};
  result.begin_ns = split.begin_ns, result.middle_ns = split.middle_ns, result.end_ns = split.end_ns;
  std::ostringstream summary;
  for (ParameterReport& p : estimate.parameters) {
    const ParameterReport* a = halves[0].find(p.block);
    const ParameterReport* b = halves[1].find(p.block);
    if (!p.trusted || !a || !b || !a->stddev.allFinite() || !b->stddev.allFinite()) continue;
    const int size = static_cast<int>(p.stddev.size());
    const Eigen::VectorXd d = blockValue(halves[0], p.block, estimate) - blockValue(halves[1], p.block, estimate);
    const Eigen::MatrixXd S = halves[0].covariance.block(a->offset, a->offset, size, size) +
                              halves[1].covariance.block(b->offset, b->offset, size, size);
    const double distance = d.dot(S.ldlt().solve(d));
    summary << calibrationBlockName(p.block) << " " << std::sqrt(distance) << " sigma; ";
    result.distances_sigma.emplace_back(p.block, std::sqrt(distance));
    if (!(distance <= splitHalfQuantile(size))) {
      p.trusted = false;
      p.halves_disagreement = HalvesDisagreement{std::sqrt(distance), d};
      ++result.blocks_rejected;
    }
  }
  result.note = "split-half distances: " + summary.str();
}

void checkSplitHalfConsistency(const MeasurementLog& log, const CalibratorOptions& options,
                               CalibrationEstimate& estimate) {
  judgeSplitHalves(estimate.valid ? calibrateSplitHalves(log, options, estimate.noise) : SplitHalves{}, estimate);
}

void carryOverConsistency(const CalibrationEstimate& checked, CalibrationEstimate& estimate) {
  estimate.consistency = checked.consistency;
  for (ParameterReport& p : estimate.parameters) {
    const ParameterReport* q = checked.find(p.block);
    if (q && p.trusted && !q->trusted && q->halves_disagreement) {
      p.trusted = false;
      p.halves_disagreement = q->halves_disagreement;
    }
  }
}

}  // namespace obscal
