#include "obscal/calib/noise_levels.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "obscal/core/errors.h"

namespace obscal {
namespace {

// Median of chi-square with 3 degrees of freedom: median(|x|^2) / this is the per-axis variance of
// a 3-vector x of independent zero-mean Gaussian axes, unaffected by a minority of outliers.
constexpr double kChiSquare3Median = 2.365974;

double robustPerAxisVariance(std::vector<double> squared_norms) {
  const auto middle = squared_norms.begin() + static_cast<std::ptrdiff_t>(squared_norms.size() / 2);
  std::nth_element(squared_norms.begin(), middle, squared_norms.end());
  return *middle / kChiSquare3Median;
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
// robust per-axis variance of the increments, from increment(i, j) -> 3-vector.
struct Variogram {
  std::vector<double> horizons_s;
  std::vector<double> variances;
};

Variogram variogram(const std::vector<NoiseSample>& samples, double max_horizon_s,
                    const std::function<Eigen::Vector3d(std::size_t, std::size_t)>& increment) {
  Variogram v;
  const std::size_t n_max = std::max<std::size_t>(1, samples.size() / 4);
  for (std::size_t lag = 1; lag <= n_max; lag *= 2) {
    std::vector<double> squared;
    double horizon_sum = 0.0;
    for (std::size_t i = 0; i + lag < samples.size(); ++i) {
      squared.push_back(increment(i, i + lag).squaredNorm());
      horizon_sum += toSeconds(samples[i + lag].t_ns - samples[i].t_ns);
    }
    const double horizon = horizon_sum / static_cast<double>(squared.size());
    if (horizon > max_horizon_s && !v.horizons_s.empty()) break;
    v.horizons_s.push_back(horizon);
    v.variances.push_back(robustPerAxisVariance(std::move(squared)));
  }
  return v;
}

// sigma of the white part from the intercept a = 2 sigma^2, at least kMinWhiteShare of the
// random walk over one keyframe spacing: a global sensor modelled as nearly exact would turn the
// window into a stiff, badly conditioned problem, and no real sensor is exact.
constexpr double kMinWhiteShare = 0.3;
double whiteLevel(double intercept, double walk_per_sqrt_s, double spacing_s, double floor) {
  return std::max({floor, std::sqrt(intercept / 2.0), kMinWhiteShare * walk_per_sqrt_s * std::sqrt(spacing_s)});
}

}  // namespace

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

NoiseLevels estimatePoseNoiseLevels(const std::vector<NoiseSample>& samples, const SE3& T_bc,
                                    const NoiseFitOptions& options) {
  checkSamples(samples);
  const SE3 T_cb = T_bc.inverse();
  std::vector<SE3> T_ab;
  T_ab.reserve(samples.size());
  for (const NoiseSample& s : samples) T_ab.push_back(s.T_ac * T_cb);
  auto discrepancy = [&](std::size_t i, std::size_t j) {
    return (samples[i].T_ob.inverse() * samples[j].T_ob).minus(T_ab[i].inverse() * T_ab[j]);
  };
  const Variogram rotation =
      variogram(samples, options.max_horizon_s, [&](std::size_t i, std::size_t j) -> Eigen::Vector3d {
        return discrepancy(i, j).head<3>();
      });
  const Variogram translation =
      variogram(samples, options.max_horizon_s, [&](std::size_t i, std::size_t j) -> Eigen::Vector3d {
        return discrepancy(i, j).tail<3>();
      });
  const double spacing_s = rotation.horizons_s.front();
  const Eigen::Vector2d r = fitStructureLine(rotation.horizons_s, rotation.variances);
  const Eigen::Vector2d t = fitStructureLine(translation.horizons_s, translation.variances);
  NoiseLevels levels;
  levels.local_rotation_rad_per_sqrt_s = std::max(options.min_rotation_rad, std::sqrt(r.y()));
  levels.local_translation_m_per_sqrt_s = std::max(options.min_translation_m, std::sqrt(t.y()));
  levels.global_rotation_rad = whiteLevel(r.x(), levels.local_rotation_rad_per_sqrt_s, spacing_s, options.min_rotation_rad);
  levels.global_translation_m =
      whiteLevel(t.x(), levels.local_translation_m_per_sqrt_s, spacing_s, options.min_translation_m);
  return levels;
}

NoiseLevels estimatePositionNoiseLevels(const std::vector<NoiseSample>& samples, const SE3& T_ao,
                                        const Eigen::Vector3d& r_cb_b, const NoiseLevels& given,
                                        const NoiseFitOptions& options) {
  checkSamples(samples);
  std::vector<Eigen::Vector3d> d;
  d.reserve(samples.size());
  for (const NoiseSample& s : samples) d.push_back(s.r_ca_a - T_ao.act(s.T_ob.act(r_cb_b)));
  const Variogram translation = variogram(
      samples, options.max_horizon_s, [&](std::size_t i, std::size_t j) -> Eigen::Vector3d { return d[j] - d[i]; });
  const Eigen::Vector2d t = fitStructureLine(translation.horizons_s, translation.variances);
  NoiseLevels levels = given;
  levels.local_translation_m_per_sqrt_s = std::max(options.min_translation_m, std::sqrt(t.y()));
  levels.global_translation_m = whiteLevel(t.x(), levels.local_translation_m_per_sqrt_s, translation.horizons_s.front(),
                                           options.min_translation_m);
  return levels;
}

}  // namespace obscal
