#include "consistency_check.h"

#include <cmath>
#include <sstream>

#include <Eigen/Cholesky>

#include "obscal/calib/calibrator.h"
#include "obscal/core/errors.h"
#include "replay.h"

namespace obscal::tools {
namespace {

// The part of the input whose global samples fall in [begin, end); the local stream keeps a
// margin of the time-offset search range around it so that every global sample can be placed.
LoadedInput slice(const LoadedInput& in, Timestamp begin, Timestamp end, Timestamp margin) {
  LoadedInput out;
  out.position_sensor = in.position_sensor;
  for (const StampedPose& p : in.local) {
    if (p.t_ns >= begin - margin && p.t_ns < end + margin) out.local.push_back(p);
  }
  for (std::size_t k = 0; k < in.global_poses.size(); ++k) {
    if (in.global_poses[k].t_ns >= begin && in.global_poses[k].t_ns < end) {
      out.global_poses.push_back(in.global_poses[k]);
      out.global_pose_covariances.push_back(in.global_pose_covariances[k]);
    }
  }
  for (std::size_t k = 0; k < in.global_positions.size(); ++k) {
    if (in.global_positions[k].t_ns >= begin && in.global_positions[k].t_ns < end) {
      out.global_positions.push_back(in.global_positions[k]);
      out.global_position_covariances.push_back(in.global_position_covariances[k]);
    }
  }
  return out;
}

CalibrationEstimate calibrateSlice(const LoadedInput& part, const CalibratorOptions& options) {
  Calibrator calibrator(options);
  replay(part, calibrator, false);
  return calibrator.estimate();
}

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

}  // namespace

ConsistencyResult checkSplitHalfConsistency(const LoadedInput& input, const CalibratorOptions& options,
                                            CalibrationEstimate& estimate) {
  ConsistencyResult result;
  if (!estimate.valid) {
    result.note = "not checked: no estimate";
    return result;
  }
  const Timestamp begin = input.global_summary.first_ns;
  const Timestamp end = input.global_summary.last_ns + 1;
  const Timestamp middle = begin + (end - begin) / 2;
  const Timestamp margin = fromSeconds(std::max(std::abs(options.time_offset_search_min_s),
                                                std::abs(options.time_offset_search_max_s)) + 1.0);
  CalibrationEstimate halves[2];
  try {
    halves[0] = calibrateSlice(slice(input, begin, middle, margin), options);
    halves[1] = calibrateSlice(slice(input, middle, end, margin), options);
  } catch (const Error& e) {  // a half too degenerate or too short for the calibrator
    result.note = std::string("not checked: a half could not be calibrated (") + e.what() + ")";
    return result;
  }
  if (!halves[0].valid || !halves[1].valid) {
    result.note = "not checked: a half is too short to calibrate on its own";
    return result;
  }
  result.checked = true;
  result.halves = {halves[0], halves[1]};
  result.begin_ns = begin, result.middle_ns = middle, result.end_ns = end;
  std::ostringstream summary;
  for (ParameterReport& p : estimate.parameters) {
    const ParameterReport* a = findBlock(halves[0], p.name);
    const ParameterReport* b = findBlock(halves[1], p.name);
    if (!p.trusted || !a || !b || !a->stddev.allFinite() || !b->stddev.allFinite()) continue;
    const auto [offset, size] = blockRange(p.name, input.position_sensor);
    const Eigen::VectorXd d = blockValue(halves[0], p.name, estimate) - blockValue(halves[1], p.name, estimate);
    const Eigen::MatrixXd S = halves[0].covariance.block(offset, offset, size, size) +
                              halves[1].covariance.block(offset, offset, size, size);
    const double distance = d.dot(S.ldlt().solve(d));
    summary << p.name << " " << std::sqrt(distance) << " sigma; ";
    result.distances_sigma.emplace_back(p.name, std::sqrt(distance));
    if (!(distance <= chiSquare999(size))) {
      std::ostringstream reason;
      reason << "the two halves of the recording disagree by " << std::sqrt(distance)
             << " standard deviations (difference " << d.transpose() << "), far beyond their reported "
             << "uncertainty: the noise model does not describe the data";
      p.trusted = false;
      p.reason = reason.str();
      p.advice = "raise the noise settings (--local-rotation-noise, --local-translation-noise, --global-*-noise) "
                 "to the sensors' real drift and noise, and check the data for drift or jumps";
      ++result.blocks_rejected;
    }
  }
  result.note = "split-half distances: " + summary.str();
  return result;
}

}  // namespace obscal::tools
