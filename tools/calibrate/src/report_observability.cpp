#include "report_observability.h"

#include <algorithm>
#include <cmath>

#include "obscal/core/errors.h"
#include "obscal/observability/degeneracy_check.h"
#include "obscal/report/estimate_report.h"

namespace obscal::tools {

double windowLength(double duration_s) { return std::clamp(duration_s / 4.0, 2.0, 10.0); }

std::optional<report::ObservabilitySection> observabilityOverTime(const LoadedInput& input,
                                                                   const CalibratorOptions& options,
                                                                   const CalibrationEstimate& estimate,
                                                                   const SE3& T_ao, Timestamp t0_ns,
                                                                   std::string& why_not) {
  if (!estimate.valid) {
    why_not = "no estimate was formed";
    return std::nullopt;
  }
  const Trajectory local(input.local.poses);
  const Timestamp shift = fromSeconds(estimate.tau_bc_s);
  std::vector<MotionSample> samples;
  const std::size_t n = input.sensor == GlobalSensorKind::kPosition ? input.global.positions.size() : input.global.poses.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Timestamp t_b =
        (input.sensor == GlobalSensorKind::kPosition ? input.global.positions[k].t_ns : input.global.poses[k].t_ns) + shift;
    if (!local.contains(t_b) || (!samples.empty() && t_b <= samples.back().t_ns)) continue;
    MotionSample s;
    s.t_ns = t_b;
    s.T_ab = T_ao.compose(local.poseAt(t_b));
    s.twist.omega_ba_b = local.angularVelocityBody(t_b);
    s.twist.v_ba_b = local.linearVelocityBody(t_b);
    samples.push_back(s);
  }
  if (samples.size() < 2) {
    why_not = "fewer than two global samples inside the local stream";
    return std::nullopt;
  }
  const double duration_s = toSeconds(samples.back().t_ns - samples.front().t_ns);
  const double window_s = windowLength(duration_s);

  DegeneracyOptions base;
  base.configuration = input.sensor == GlobalSensorKind::kPosition ? SensorConfiguration::kGlobalPosition : SensorConfiguration::kGlobalPose;
  base.T_bc = estimate.T_bc;
  base.tau_bc_s = estimate.tau_bc_s;
  base.tolerances = options.tolerances;
  base.motion.rotation_rad = options.tolerances.rotation_rad;
  base.motion.translation_m = options.tolerances.translation_m;
  // The noise levels the calibrator used (estimated from the data, or as configured), for the
  // odometry too: the analysis then weighs the data as the estimate did.
  base.odometry_noise = {estimate.noise.local_rotation_rad_per_sqrt_s, estimate.noise.local_translation_m_per_sqrt_s,
                         estimate.odometry_scale.has_value()};

  report::ObservabilitySection section;
  for (const ParameterReport& p : estimate.parameters) {
    section.block_names.push_back(calibrationBlockName(p.block));
    section.block_units.push_back(report::displayUnit(p.block));
    section.tolerances.push_back(p.tolerance * report::displayScale(p.block));
  }
  for (const std::vector<MotionSample>& all : splitIntoWindows(samples, window_s)) {
    const std::size_t stride = (all.size() + kMaxWindowSamples - 1) / kMaxWindowSamples;
    std::vector<MotionSample> window;
    for (std::size_t k = 0; k < all.size(); k += std::max<std::size_t>(1, stride)) window.push_back(all[k]);
    if (window.size() < 2) continue;
    DegeneracyOptions o = base;
    const double thin = std::sqrt(static_cast<double>(std::max<std::size_t>(1, stride)));
    // Thinning keeps every stride-th global sample, each standing for `stride` of them (the odometry
    // increments span the thinned spacing, so their variance already covers it).
    o.pose_noise.rotation_rad = estimate.noise.global_rotation_rad / thin;
    o.pose_noise.position_m = estimate.noise.global_translation_m / thin;
    o.position_sigma_m = estimate.noise.global_translation_m / thin;
    WindowReport analysed;
    try {
      analysed = checkWindow(window, o);
    } catch (const Error& e) {
      why_not = std::string("the observability analysis failed: ") + e.what();
      return std::nullopt;
    }
    report::ObservabilityWindow w;
    w.start_s = toSeconds(all.front().t_ns - shift - t0_ns);
    w.end_s = toSeconds(all.back().t_ns - shift - t0_ns);
    for (MotionClass c : analysed.motion.classes) w.motion_classes.push_back(motionClassName(c));
    for (const ParameterReport& p : estimate.parameters) {
      double largest = NAN;
      if (const CalibrationBlockReport* r = analysed.analysis.findBlock(p.block)) {
        largest = r->standard_deviation.maxCoeff() * report::displayScale(p.block);
      }
      w.stddev.push_back(largest);
    }
    section.windows.push_back(std::move(w));
  }
  if (section.windows.empty()) {
    why_not = "no window holds two samples";
    return std::nullopt;
  }
  char length[32];
  std::snprintf(length, sizeof(length), "%.3g", window_s);
  section.note = "Windows of " + std::string(length) +
                 " s. Per window, the posterior standard deviation (largest axis) of each block from the "
                 "observability analysis at the estimate (as obscal_degeneracy computes it: the global sensor's "
                 "configured noise, odometry exact within the window), against the trust tolerance; infinite: "
                 "structurally unobservable in that window. The calibrator accumulates information across "
                 "windows. Bands: the window's motion class.";
  return section;
}

}  // namespace obscal::tools
