#include "report_alignment.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <optional>

#include "obscal/core/errors.h"
#include "obscal/initialization/alignment.h"
#include "obscal/models/global_pose.h"
#include "obscal/models/global_position.h"

namespace obscal::tools {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
constexpr double kDetrendHalfWindowS = 2.5;

// 99.9 % chi-square quantiles for 3 and 6 degrees of freedom.
double chiSquare999(int dof) { return dof == 6 ? 22.46 : 16.27; }

struct Sample {
  Timestamp t_c_ns = 0;
  Eigen::VectorXd error;  // the model's measurement error (rotation rad then position m, or position m)
  Eigen::VectorXd sigma;  // per component, from the measurement covariance
  Eigen::Vector3d measured_position, predicted_position;
};

// Moving median of each component over +-kDetrendHalfWindowS, subtracted, then whitened.
std::vector<bool> outliers(const std::vector<Sample>& samples) {
  std::vector<bool> out(samples.size(), false);
  if (samples.empty()) return out;
  const int dim = static_cast<int>(samples.front().error.size());
  const Timestamp half = fromSeconds(kDetrendHalfWindowS);
  std::size_t lo = 0, hi = 0;
  std::vector<double> window;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    while (samples[lo].t_c_ns < samples[k].t_c_ns - half) ++lo;
    while (hi < samples.size() && samples[hi].t_c_ns <= samples[k].t_c_ns + half) ++hi;
    double chi2 = 0.0;
    for (int i = 0; i < dim; ++i) {
      window.clear();
      for (std::size_t j = lo; j < hi; ++j) window.push_back(samples[j].error[i]);
      std::nth_element(window.begin(), window.begin() + static_cast<long>(window.size() / 2), window.end());
      const double w = (samples[k].error[i] - window[window.size() / 2]) / samples[k].sigma[i];
      chi2 += w * w;
    }
    out[k] = chi2 > chiSquare999(dim);
  }
  return out;
}

// At most kMaxPlotPoints line points (per bucket the largest value) and kMaxOutlierMarkers outliers
// (all of them, or the largest of each run of consecutive outliers when there are more).
report::ResidualSeries thinned(const std::string& label, const std::string& unit, const std::vector<double>& t,
                               const std::vector<double>& v, const std::vector<bool>& outlier) {
  std::vector<std::size_t> outliers;
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (outlier[k]) outliers.push_back(k);
  }
  std::vector<std::size_t> keep;
  const std::size_t run = std::max<std::size_t>(1, (outliers.size() + kMaxOutlierMarkers - 1) / kMaxOutlierMarkers);
  for (std::size_t start = 0; start < outliers.size(); start += run) {
    std::size_t best = outliers[start];
    for (std::size_t j = start; j < std::min(outliers.size(), start + run); ++j) {
      if (v[outliers[j]] > v[best]) best = outliers[j];
    }
    keep.push_back(best);
  }
  const std::size_t bucket = std::max<std::size_t>(1, (v.size() + kMaxPlotPoints - 1) / kMaxPlotPoints);
  for (std::size_t start = 0; start < v.size(); start += bucket) {
    std::optional<std::size_t> largest;  // the bucket's largest non-outlier value
    for (std::size_t k = start; k < std::min(v.size(), start + bucket); ++k) {
      if (!outlier[k] && (!largest || v[k] > v[*largest])) largest = k;
    }
    if (largest) keep.push_back(*largest);
  }
  std::sort(keep.begin(), keep.end());
  report::ResidualSeries s;
  s.label = label;
  s.unit = unit;
  for (std::size_t k : keep) s.t_s.push_back(t[k]), s.value.push_back(v[k]), s.outlier.push_back(outlier[k]);
  return s;
}

report::Track thinnedTrack(const std::string& label, const std::vector<double>& t,
                           const std::vector<Eigen::Vector3d>& p) {
  report::Track track;
  track.label = label;
  const std::size_t stride = std::max<std::size_t>(1, (p.size() + kMaxPlotPoints - 1) / kMaxPlotPoints);
  for (std::size_t k = 0; k < p.size(); k += stride) track.t_s.push_back(t[k]), track.position_m.push_back(p[k]);
  return track;
}

}  // namespace

std::optional<AlignedView> alignedView(const LoadedInput& input, const CalibratorOptions& options,
                                       const CalibrationEstimate& estimate, Timestamp t0_ns, std::string& why_not) {
  if (!estimate.valid) {
    why_not = "no estimate was formed (" + estimate.status + ")";
    return std::nullopt;
  }
  if (input.local.poses.size() < 2) {
    why_not = "fewer than two local poses";
    return std::nullopt;
  }
  const Trajectory local(input.local.poses);
  const double tau = estimate.tau_bc_s;
  const Timestamp shift = fromSeconds(tau);
  AlignedView view;
  std::vector<Sample> samples;
  try {
    AlignmentEstimate alignment;
    if (input.sensor == GlobalSensorKind::kPosition) {
      alignment = estimateAlignmentAndLeverArm(local, input.global.positions, tau);
    } else {
      alignment = estimateAlignmentAndTranslation(local, Trajectory(input.global.poses), tau, estimate.T_bc.rotation());
    }
    if (!alignment.ok) {
      why_not = "the world alignment at the estimate was refused: " + alignment.reason;
      return std::nullopt;
    }
    view.T_ao = alignment.T_ao;
  } catch (const Error& e) {
    why_not = std::string("the world alignment at the estimate failed: ") + e.what();
    return std::nullopt;
  }

  const Matrix6d default_pose_cov =
      globalPoseCovariance(options.global_rotation_noise_rad, options.global_translation_noise_m);
  const std::size_t n = input.sensor == GlobalSensorKind::kPosition ? input.global.positions.size() : input.global.poses.size();
  const Timestamp max_gap = fromSeconds(options.max_local_gap_s);
  std::size_t in_gap = 0, outside = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Timestamp t_c = input.sensor == GlobalSensorKind::kPosition ? input.global.positions[k].t_ns : input.global.poses[k].t_ns;
    if (!local.contains(t_c + shift)) {
      ++outside;
      continue;
    }
    // As the calibrator: a sample in a gap of the local stream is rejected, not interpolated across.
    const auto after = std::lower_bound(input.local.poses.begin(), input.local.poses.end(), t_c + shift,
                                        [](const StampedPose& p, Timestamp t) { return p.t_ns < t; });
    if (after != input.local.poses.begin() && after != input.local.poses.end() && after->t_ns - std::prev(after)->t_ns > max_gap) {
      ++in_gap;
      continue;
    }
    const SE3 T_ab = view.T_ao.compose(local.poseAt(t_c + shift));
    Sample s;
    s.t_c_ns = t_c;
    if (input.sensor == GlobalSensorKind::kPosition) {
      const Eigen::Vector3d predicted = predictGlobalPosition(T_ab, BodyTwist{}, 0.0, estimate.T_bc.translation());
      s.measured_position = input.global.positions[k].r;
      s.predicted_position = predicted;
      s.error = globalPositionError(s.measured_position, predicted);
      const auto& cov = input.global.position_covariances[k];
      s.sigma = cov ? Eigen::VectorXd(cov->diagonal().cwiseSqrt())
                    : Eigen::VectorXd::Constant(3, options.global_translation_noise_m);
    } else {
      const SE3 predicted = predictGlobalPose(T_ab, BodyTwist{}, 0.0, estimate.T_bc);
      s.measured_position = input.global.poses[k].T_ab.translation();
      s.predicted_position = predicted.translation();
      s.error = globalPoseError(input.global.poses[k].T_ab, predicted);
      const auto& cov = input.global.pose_covariances[k];
      s.sigma = (cov ? *cov : default_pose_cov).diagonal().cwiseSqrt();
    }
    samples.push_back(std::move(s));
  }
  if (samples.empty()) {
    why_not = "no global sample falls inside the local stream at the estimated time offset";
    return std::nullopt;
  }

  // Move the world origin by the mean position residual (the alignment fitted its own lever arm).
  const int p0 = input.sensor == GlobalSensorKind::kPosition ? 0 : 3;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Sample& s : samples) mean += s.error.segment<3>(p0);
  mean /= static_cast<double>(samples.size());
  view.T_ao = SE3(view.T_ao.rotation(), view.T_ao.translation() + mean);
  for (Sample& s : samples) s.error.segment<3>(p0) -= mean, s.predicted_position += mean;

  const std::vector<bool> flags = outliers(samples);
  std::vector<double> t, rotation_deg, position_cm;
  std::vector<Eigen::Vector3d> measured, predicted;
  std::size_t outlier_count = 0;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const Sample& s = samples[k];
    t.push_back(toSeconds(s.t_c_ns - t0_ns));
    if (input.sensor != GlobalSensorKind::kPosition) rotation_deg.push_back(s.error.head<3>().norm() * kRadToDeg);
    position_cm.push_back(s.error.segment<3>(p0).norm() * 100.0);
    measured.push_back(s.measured_position);
    predicted.push_back(s.predicted_position);
    outlier_count += flags[k] ? 1 : 0;
  }
  if (input.sensor != GlobalSensorKind::kPosition) view.residuals.series.push_back(thinned("rotation", "deg", t, rotation_deg, flags));
  view.residuals.series.push_back(thinned("position", "cm", t, position_cm, flags));
  view.residuals.note =
      "Model error of each of the " + std::to_string(samples.size()) +
      " global samples against the local trajectory at the estimate (T_bc, tau_bc), aligned to the world once for "
      "the whole recording (" + std::string(input.sensor == GlobalSensorKind::kPosition ? "models/global_position.h" : "models/global_pose.h") +
      "). Slow trends are odometry drift relative to the global sensor; the calibrator absorbs it in its keyframe "
      "states. Not shown: " + std::to_string(outside) + " samples outside the local stream's span and " +
      std::to_string(in_gap) + " in a gap of it at the final time offset (the calibrator, which placed them at its "
      "initial offset, rejected " + std::to_string(estimate.counts.rejected_outside_local_span) + " and " +
      std::to_string(estimate.counts.rejected_in_local_gap) + "). No camera in this "
      "calibration: no reprojection residual.";
  view.residuals.outlier_rule = std::to_string(outlier_count) +
                                " outliers: whitened residual, detrended by a moving median over +-2.5 s, beyond the "
                                "99.9 % chi-square quantile (the calibrator's Huber loss gives them little weight).";

  view.trajectories.note = "Positions of the global sensor as measured, and as predicted from the local odometry "
                           "through the estimate, both in the global sensor's world frame (the odometry frame aligned "
                           "to it by least squares at the estimate); time from the first global sample.";
  view.trajectories.tracks.push_back(thinnedTrack("global sensor (measured)", t, measured));
  view.trajectories.tracks.push_back(thinnedTrack("local odometry through the estimate", t, predicted));
  return view;
}

}  // namespace obscal::tools
