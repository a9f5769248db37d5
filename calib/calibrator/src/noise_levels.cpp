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

double medianOf(std::vector<double> values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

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
  auto odometry_increment = [&](std::size_t i, std::size_t j) { return samples[i].T_ob.inverse() * samples[j].T_ob; };
  auto discrepancy = [&](std::size_t i, std::size_t j) {
    return odometry_increment(i, j).minus(T_ab[i].inverse() * T_ab[j]);
  };
  const Variogram rotation =
      variogram(samples, options.max_horizon_s, [&](std::size_t i, std::size_t j) -> Increment {
        return {discrepancy(i, j).head<3>(), 0.0};
      });
  const Eigen::Vector2d r = fitStructureLine(rotation.horizons_s, rotation.variances);
  // The translation part r_o - Exp(phi) r_g of the split difference is turned by the white rotation
  // error at j (both streams', per-axis variance r.x() / 2 together) about the displacement r of the
  // increment: a per-axis variance r.x() |r|^2 / 3 beside the line (D101). The calibrator's global
  // residual has no such term (its rotation and position errors are separate): no part of either level.
  const Variogram translation =
      variogram(samples, options.max_horizon_s, [&](std::size_t i, std::size_t j) -> Increment {
        const SE3 odometry = odometry_increment(i, j);
        return {odometry.minus(T_ab[i].inverse() * T_ab[j]).tail<3>(),
                r.x() * odometry.translation().squaredNorm() / 3.0};
      });
  const double spacing_s = rotation.horizons_s.front();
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
      samples, options.max_horizon_s, [&](std::size_t i, std::size_t j) -> Increment { return {d[j] - d[i], 0.0}; });
  const Eigen::Vector2d t = fitStructureLine(translation.horizons_s, translation.variances);
  NoiseLevels levels = given;
  levels.local_translation_m_per_sqrt_s = std::max(options.min_translation_m, std::sqrt(t.y()));
  levels.global_translation_m = whiteLevel(t.x(), levels.local_translation_m_per_sqrt_s, translation.horizons_s.front(),
                                           options.min_translation_m);
  return levels;
}

}  // namespace obscal
