#include "obscal/calib/noise_levels.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "local_level.h"
#include "obscal/core/errors.h"
#include "walk_centre.h"

namespace obscal {
namespace {

using detail::medianOf;
using detail::smoothLocalLevel;
using detail::solveLocalLevel;
using detail::walkCentre;
using detail::WalkFit;

// Median of chi-square with 3 degrees of freedom: median(|x|^2) / this is the per-axis variance of
// a 3-vector x of independent zero-mean Gaussian axes, unaffected by a minority of outliers.
constexpr double kChiSquare3Median = 2.365974;

// The per-axis variance s of 3-vectors x_k whose axes have variance s + extra_k, extra_k >= 0 known
// (docs/derivations.md (D101)): the s at which median_k |x_k|^2 / (s + extra_k) is the chi-square
// median, by bisection (the median falls as s grows). With every extra_k = 0 it is
// median |x|^2 / 2.365974 exactly; an extra that explains the spread by itself gives s = 0.
double robustPerAxisVariance(const std::vector<double>& squared_norms, const std::vector<double>& extra) {
  const double unexplained = medianOf(squared_norms) / kChiSquare3Median;
  if (std::all_of(extra.begin(), extra.end(), [](double e) { return e == 0.0; })) return unexplained;
  auto median_ratio = [&](double s) {
    std::vector<double> ratios(squared_norms.size());
    for (std::size_t k = 0; k < ratios.size(); ++k) ratios[k] = squared_norms[k] / std::max(s + extra[k], 1e-300);
    return medianOf(std::move(ratios));
  };
  if (median_ratio(0.0) <= kChiSquare3Median) return 0.0;
  double lo = 0.0, hi = unexplained;  // at hi the ratios are at most those of extra = 0: median <= chi-square's
  for (int i = 0; i < 60 && hi - lo > 1e-9 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (median_ratio(mid) > kChiSquare3Median ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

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

// The variogram of the discrepancy: for lags n = 1, 2, 4, ... samples, the mean horizon and the
// robust per-axis variance of the increments. increment(i, j) gives the 3-vector and the per-axis
// variance it carries besides the line a + b h (0 if none).
struct Variogram {
  std::vector<double> horizons_s;
  std::vector<double> variances;
};

struct Increment {
  Eigen::Vector3d value;
  double extra_variance = 0.0;
};

Variogram variogram(const std::vector<NoiseSample>& samples, double max_horizon_s,
                    const std::function<Increment(std::size_t, std::size_t)>& increment) {
  Variogram v;
  const std::size_t n_max = std::max<std::size_t>(1, samples.size() / 4);
  for (std::size_t lag = 1; lag <= n_max; lag *= 2) {
    std::vector<double> squared, extra;
    double horizon_sum = 0.0;
    for (std::size_t i = 0; i + lag < samples.size(); ++i) {
      const Increment d = increment(i, i + lag);
      squared.push_back(d.value.squaredNorm());
      extra.push_back(d.extra_variance);
      horizon_sum += toSeconds(samples[i + lag].t_ns - samples[i].t_ns);
    }
    const double horizon = horizon_sum / static_cast<double>(squared.size());
    if (horizon > max_horizon_s && !v.horizons_s.empty()) break;
    v.horizons_s.push_back(horizon);
    v.variances.push_back(robustPerAxisVariance(squared, extra));
  }
  return v;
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

Eigen::Vector2d fitStructureLine(const std::vector<double>& horizons_s, const std::vector<double>& variances) {
  if (horizons_s.size() != variances.size() || horizons_s.empty()) {
    throw InvalidArgument("fitStructureLine: need as many variances as horizons, at least one");
  }
  // Weighted least squares on rows (1, h) / S = 1: every horizon counts in relative error, the
  // precision of a variance estimate being proportional to the variance itself.
  auto fit = [&](bool intercept, bool slope) {
    Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
    Eigen::Vector2d y = Eigen::Vector2d::Zero();
    for (std::size_t k = 0; k < horizons_s.size(); ++k) {
      const double w = variances[k] > 0.0 ? 1.0 / (variances[k] * variances[k]) : 0.0;
      const Eigen::Vector2d row(intercept ? 1.0 : 0.0, slope ? horizons_s[k] : 0.0);
      A += w * row * row.transpose();
      y += w * row * variances[k];
    }
    if (!intercept) A(0, 0) = 1.0;
    if (!slope) A(1, 1) = 1.0;
    return Eigen::Vector2d(A.ldlt().solve(y));
  };
  Eigen::Vector2d ab = horizons_s.size() >= 2 ? fit(true, true) : Eigen::Vector2d(-1.0, -1.0);
  if (ab.x() < 0.0 || ab.y() < 0.0) {
    const Eigen::Vector2d white = fit(true, false);
    const Eigen::Vector2d walk = fit(false, true);
    auto misfit = [&](const Eigen::Vector2d& c) {
      double sum = 0.0;
      for (std::size_t k = 0; k < horizons_s.size(); ++k) {
        if (variances[k] > 0.0) sum += std::pow((c.x() + c.y() * horizons_s[k]) / variances[k] - 1.0, 2);
      }
      return sum;
    };
    ab = misfit(white) <= misfit(walk) ? white : walk;
  }
  return ab.cwiseMax(0.0);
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
  // The translation part r_o - Exp(phi) r_g of the split difference of the increments (body frame,
  // no world alignment) is turned by the white rotation error at j (both streams', per-axis
  // variance sigma_r^2 together) about the increment's displacement r: a per-axis variance
  // 2 sigma_r^2 |r|^2 / 3 beside the variogram's line (D101). The calibrator's global residual has no
  // such term (its rotation and position errors are separate): no part of either level. The
  // variogram stays here: a world-frame series would read the rotation walk about the world's
  // origin as translation walk, which the window's body-frame walk does not have (D116).
  const Variogram translation_variogram =
      variogram(samples, options.max_horizon_s, [&](std::size_t i, std::size_t j) -> Increment {
        const SE3 odometry = samples[i].T_ob.inverse() * samples[j].T_ob;
        return {odometry.minus(T_ab[i].inverse() * T_ab[j]).tail<3>(),
                2.0 * rotation.white_variance * odometry.translation().squaredNorm() / 3.0};
      });
  const Eigen::Vector2d t = fitStructureLine(translation_variogram.horizons_s, translation_variogram.variances);
  const double spacing_s = meanSpacing(samples);
  NoiseLevels levels;
  levels.local_rotation_rad_per_sqrt_s = std::max(options.min_rotation_rad, std::sqrt(rotation.walk_variance_per_s));
  levels.local_translation_m_per_sqrt_s = std::max(options.min_translation_m, std::sqrt(t.y()));
  levels.global_rotation_rad =
      whiteLevel(rotation.white_variance, levels.local_rotation_rad_per_sqrt_s, spacing_s, options.min_rotation_rad);
  levels.global_translation_m =
      whiteLevel(t.x() / 2.0, levels.local_translation_m_per_sqrt_s, spacing_s, options.min_translation_m);

  // Where the walk turns (D117), in the global world: the alignment each keyframe implies,
  // D_k = T_ab_k T_ob_k^-1, against T_ao gives the rotation walk phi_k = Log(R_Dk R_ao^T); the
  // sensor's measured position against its prediction x_k = T_ao T_ob_k r_bc, less phi_k x x_k
  // (phi smoothed), is what the translation walk and the centre leave.
  if (!options.fixed_point) return levels;
  const std::vector<double> t_s = secondsSinceFirst(samples, 0);
  std::vector<Eigen::Vector3d> phi_measured, x, s;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    phi_measured.push_back((T_ab[k].rotation() * samples[k].T_ob.rotation().inverse() * T_ao.rotation().inverse()).Log());
    x.push_back(T_ao.act(samples[k].T_ob.act(T_bc.translation())));
  }
  const std::vector<Eigen::Vector3d> phi = smoothLocalLevel(t_s, phi_measured, solveLocalLevel(t_s, phi_measured));
  for (std::size_t k = 0; k < samples.size(); ++k) s.push_back(samples[k].T_ac.translation() - x[k] - phi[k].cross(x[k]));
  const WalkFit centre = walkCentre(t_s, s, phi, x);
  if (centre.centre_a) {
    levels.world_drift_centre_a = centre.centre_a;
    levels.local_translation_m_per_sqrt_s =
        std::max(options.min_translation_m, std::sqrt(centre.translation.walk_variance_per_s));
    levels.global_translation_m = whiteLevel(centre.translation.white_variance, levels.local_translation_m_per_sqrt_s,
                                             spacing_s, options.min_translation_m);
  }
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
