#include "noise_refinement.h"

#include <algorithm>
#include <future>
#include <sstream>

#include "fixed_noise_options.h"
#include "obscal/calib/calibrator.h"
#include "obscal/calib/consistency_check.h"

namespace obscal::detail {
namespace {

bool materiallyDifferent(double a, double b) { return std::max(a, b) > kMaterialNoiseChange * std::min(a, b); }

bool materiallyDifferent(const NoiseLevels& a, const NoiseLevels& b, GlobalSensorKind kind) {
  const bool translation = materiallyDifferent(a.local_translation_m_per_sqrt_s, b.local_translation_m_per_sqrt_s) ||
                           materiallyDifferent(a.global_translation_m, b.global_translation_m);
  if (kind == GlobalSensorKind::kPosition) return translation;  // its rotation levels are not estimated
  return translation || materiallyDifferent(a.local_rotation_rad_per_sqrt_s, b.local_rotation_rad_per_sqrt_s) ||
         materiallyDifferent(a.global_rotation_rad, b.global_rotation_rad);
}

// The odometry with the estimate's scale applied to its translation increments (D33): the
// variogram would read a scale error as a translation walk (it grows with the distance travelled).
std::vector<StampedPose> withScale(const std::vector<StampedPose>& poses,
                                   const std::optional<OdometryScaleEstimate>& scale) {
  if (!scale || poses.empty()) return poses;
  std::vector<StampedPose> out = poses;
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const double s = scale->at((poses[i - 1].t_ns + poses[i].t_ns) / 2);
    const Eigen::Vector3d step = poses[i].T_ab.translation() - poses[i - 1].T_ab.translation();
    out[i].T_ab = SE3(poses[i].T_ab.rotation(), out[i - 1].T_ab.translation() + s * step);
  }
  return out;
}

// The estimate of the log under the levels of its whole recording, when they differ materially from
// `estimate`'s, split-half checked under them; `note` names them. The halves need only the levels,
// so they are calibrated while the whole log is (the result does not depend on it).
std::optional<CalibrationEstimate> recalibrateWithNoiseOfAllData(const MeasurementLog& log,
                                                                 const CalibratorOptions& options,
                                                                 const CalibrationEstimate& estimate, const SE3& T_ao,
                                                                 Timestamp keyframe_spacing, std::string& note) {
  if (log.body != BodySensorKind::kOdometry || log.local.size() < 2) return std::nullopt;
  LocalStream local(options.max_local_gap_s);
  for (const StampedPose& p : withScale(log.local, estimate.odometry_scale)) local.push(p);
  const std::vector<NoiseSample> samples = keyframeNoiseSamples(local, log.global, estimate.tau_bc_s, keyframe_spacing);
  if (samples.size() < kMinimumNoiseSamples) return std::nullopt;
  const std::unique_ptr<GlobalSensorModel> model = GlobalSensorModel::make(options);
  model->setExtrinsic(estimate.T_bc);
  const NoiseLevels all = model->estimateNoise(samples, T_ao, estimate.noise);
  if (!materiallyDifferent(all, estimate.noise, log.sensor)) return std::nullopt;

  std::future<CalibrationEstimate> whole = std::async(std::launch::async, [&] {
    Calibrator again(withFixedNoise(options, all));
    replay(log, again);
    return again.estimate(ConsistencyRefresh::kFresh);
  });
  const SplitHalves split = calibrateSplitHalves(log, options, all);
  CalibrationEstimate out = whole.get();
  if (!out.valid) return std::nullopt;
  judgeSplitHalves(split, out);
  out.noise_estimated = true;
  std::ostringstream text;
  text << "noise levels of all " << samples.size() << " keyframes: local " << all.local_rotation_rad_per_sqrt_s
       << " rad/sqrt(s), " << all.local_translation_m_per_sqrt_s << " m/sqrt(s); global " << all.global_rotation_rad
       << " rad, " << all.global_translation_m << " m";
  note = text.str();
  return out;
}

}  // namespace

bool adoptNoiseOfAllData(const MeasurementLog& log, const CalibratorOptions& options, const SE3& T_ao,
                         Timestamp keyframe_spacing, CalibrationEstimate& estimate) {
  std::string levels;
  std::optional<CalibrationEstimate> again =
      recalibrateWithNoiseOfAllData(log, options, estimate, T_ao, keyframe_spacing, levels);
  if (!again) return false;
  for (const ParameterReport& p : again->parameters) {
    if (p.halves_disagreement) {
      estimate.status += "; not used, as the halves disagree under them: " + levels;
      return false;
    }
  }
  again->status = estimate.status + "; " + levels;
  estimate = std::move(*again);
  return true;
}

}  // namespace obscal::detail
