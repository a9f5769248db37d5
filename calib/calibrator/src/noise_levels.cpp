#include "obscal/calib/noise_levels.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "local_level.h"
#include "obscal/core/errors.h"
#include "walk_centre.h"

namespace obscal {
namespace {

using detail::smoothLocalLevel;
using detail::solveLocalLevel;
using detail::walkCentre;
using detail::WalkFit;

void checkSamples(const std::vector<NoiseSample>& samples) {
  if (samples.size() < kMinimumNoiseSamples) {
    throw InvalidArgument("noise level estimation needs at least " + std::to_string(kMinimumNoiseSamples) +
                          " samples, got " + std::to_string(samples.size()));
  }
  for (std::size_t k = 1; k < samples.size(); ++k) {
    if (samples[k].t_ns <= samples[k - 1].t_ns) {
      throw InvalidArgument("noise level estimation: sample stamps must increase (sample " + std::to_string(k) + ")");
    }
  }
}

// Seconds since the first sample, of samples[from] onwards.
std::vector<double> secondsSinceFirst(const std::vector<NoiseSample>& samples, std::size_t from) {
  std::vector<double> t_s;
  for (std::size_t k = from; k < samples.size(); ++k) t_s.push_back(toSeconds(samples[k].t_ns - samples[0].t_ns));
  return t_s;
}

// The mean spacing of the samples (keyframes), s.
double meanSpacing(const std::vector<NoiseSample>& samples) {
  return toSeconds(samples.back().t_ns - samples.front().t_ns) / static_cast<double>(samples.size() - 1);
}

// sigma of the white part from its per-axis variance, at least kMinWhiteShare of the
// random walk over one keyframe spacing: a global sensor modelled as nearly exact would turn the
// window into a stiff, badly conditioned problem, and no real sensor is exact.
constexpr double kMinWhiteShare = 0.3;
double whiteLevel(double white_variance, double walk_per_sqrt_s, double spacing_s, double floor) {
  return std::max({floor, std::sqrt(white_variance), kMinWhiteShare * walk_per_sqrt_s * std::sqrt(spacing_s)});
}

}  // namespace

std::string noiseLevelsText(const NoiseLevels& levels) {
  std::ostringstream text;
  text << "local " << levels.local_rotation_rad_per_sqrt_s << " rad/sqrt(s), " << levels.local_translation_m_per_sqrt_s
       << " m/sqrt(s); global " << levels.global_rotation_rad << " rad, " << levels.global_translation_m << " m";
  if (levels.world_drift_centre_a) {
    text << "; the walk turns about a fixed point of the global world, ("
         << levels.world_drift_centre_a->position.transpose()
         << ") m from its first position (its alignment drifts)";
  }
  return text.str();
}

NoiseLevels estimatePoseNoiseLevels(const std::vector<NoiseSample>& samples, const SE3& T_bc, const SE3& T_ao,
                                    const NoiseFitOptions& options) {
  checkSamples(samples);
  const SE3 T_cb = T_bc.inverse();
  // The rotation: the discrepancy of the increments from the first keyframe, Log(A_0k B_0k^T) in
  // the body frame at keyframe 0 (A the odometry's, B the global sensor's body rotations): the walk
  // since then, the white errors at k and a constant (those at 0), the local-level model (D116).
  // Keyframe 0 itself (identically 0) is not a sample.
  std::vector<SE3> T_ab;
  T_ab.reserve(samples.size());
  for (const NoiseSample& s : samples) T_ab.push_back(s.T_ac * T_cb);
  const SO3 C_ob_0 = samples.front().T_ob.rotation();
  std::vector<Eigen::Vector3d> rotation_series;
  for (std::size_t k = 1; k < samples.size(); ++k) {
    const SO3 A = C_ob_0.inverse() * samples[k].T_ob.rotation();
    const SO3 B = T_ab.front().rotation().inverse() * T_ab[k].rotation();
    rotation_series.push_back((A * B.inverse()).Log());
  }
  const LocalLevelFit rotation = fitLocalLevel(secondsSinceFirst(samples, 1), rotation_series);
  // The translation (D117): the alignment each keyframe implies, D_k = T_ab_k T_ob_k^-1, against
  // T_ao gives the world-frame rotation walk phi_k = Log(R_Dk R_ao^T); the sensor's measured
  // position against its prediction x_k = T_ao T_ob_k r_bc, less phi_k x x_k (phi smoothed), is
  // what the translation walk and the walk's turn about the body or about a fixed point leave.
  // The white rotation errors enter only through the smoothed walk: as in the calibrator's global
  // residual, they are separate from the position errors.
  const std::vector<double> t_s = secondsSinceFirst(samples, 0);
  std::vector<Eigen::Vector3d> phi_measured, x, s;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    phi_measured.push_back((T_ab[k].rotation() * samples[k].T_ob.rotation().inverse() * T_ao.rotation().inverse()).Log());
    x.push_back(T_ao.act(samples[k].T_ob.act(T_bc.translation())));
  }
  const std::vector<Eigen::Vector3d> phi = smoothLocalLevel(t_s, phi_measured, solveLocalLevel(t_s, phi_measured));
  for (std::size_t k = 0; k < samples.size(); ++k) s.push_back(samples[k].T_ac.translation() - x[k] - phi[k].cross(x[k]));
  const WalkFit walk = walkCentre(t_s, s, phi, x, options.fixed_point);
  const double spacing_s = meanSpacing(samples);
  NoiseLevels levels;
  levels.local_rotation_rad_per_sqrt_s = std::max(options.min_rotation_rad, std::sqrt(rotation.walk_variance_per_s));
  levels.local_translation_m_per_sqrt_s =
      std::max(options.min_translation_m, std::sqrt(walk.translation.walk_variance_per_s));
  levels.global_rotation_rad =
      whiteLevel(rotation.white_variance, levels.local_rotation_rad_per_sqrt_s, spacing_s, options.min_rotation_rad);
  levels.global_translation_m = whiteLevel(walk.translation.white_variance, levels.local_translation_m_per_sqrt_s,
                                           spacing_s, options.min_translation_m);
  levels.world_drift_centre_a = walk.centre_a;
  return levels;
}

NoiseLevels estimatePositionNoiseLevels(const std::vector<NoiseSample>& samples, const SE3& T_ao,
                                        const Eigen::Vector3d& r_cb_b, const NoiseLevels& given,
                                        const NoiseFitOptions& options) {
  checkSamples(samples);
  // The sensor's measured position in the world against the odometry's prediction of it: the walk
  // of the two worlds and every white position error, the local-level model (D116).
  std::vector<Eigen::Vector3d> d;
  d.reserve(samples.size());
  for (const NoiseSample& s : samples) d.push_back(s.r_ca_a - T_ao.act(s.T_ob.act(r_cb_b)));
  const LocalLevelFit translation = fitLocalLevel(secondsSinceFirst(samples, 0), d);
  NoiseLevels levels = given;
  levels.local_translation_m_per_sqrt_s = std::max(options.min_translation_m, std::sqrt(translation.walk_variance_per_s));
  levels.global_translation_m = whiteLevel(translation.white_variance, levels.local_translation_m_per_sqrt_s,
                                           meanSpacing(samples), options.min_translation_m);
  return levels;
}

}  // namespace obscal
