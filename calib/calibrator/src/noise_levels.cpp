#include "obscal/calib/noise_levels.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <optional>
#include <sstream>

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

// The local-level model's Kalman filter at a walk-to-white ratio lambda = q^2 / sigma^2 (per
// second), in units of sigma^2 = 1 (docs/derivations.md (D116)). The level starts at the per-axis
// median of the first few kept samples with the variance of one sample: a robust stand-in for the
// diffuse start that an outlier in the first sample cannot capture. Flagged samples only move the
// prediction on. Returns the profiled log-likelihood; innovations' |v|^2 / F go to `standardised`.
struct LocalLevelPass {
  double log_likelihood = 0.0;
  double white_variance = 0.0;  // sigma^2 at its maximum for this lambda
};

// The filter's start: the per-axis median of the first five kept samples.
Eigen::Vector3d robustStart(const std::vector<Eigen::Vector3d>& e, const std::vector<bool>& flagged) {
  std::vector<Eigen::Vector3d> first;
  for (std::size_t k = 0; k < e.size() && first.size() < 5; ++k) {
    if (!flagged[k]) first.push_back(e[k]);
  }
  Eigen::Vector3d level;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> values;
    for (const Eigen::Vector3d& x : first) values.push_back(x[axis]);
    level[axis] = medianOf(std::move(values));
  }
  return level;
}

// One step of the filter, for the caller to read: the innovation v (variance F, in units of
// sigma^2) of a sample, whether it is left out, and the level and its variance after it.
struct FilterStep {
  Eigen::Vector3d v;
  double F, P_predicted, P;
  bool flagged;
  const Eigen::Vector3d& level;
};

// The forward filter from `start` (variance 1): visit(k, step) at every sample.
template <class Visit>
void runLocalLevelFilter(const std::vector<double>& t_s, const std::vector<Eigen::Vector3d>& e,
                         const std::vector<bool>& flagged, double lambda, Eigen::Vector3d level, Visit&& visit) {
  double P = 1.0;
  for (std::size_t k = 0; k < e.size(); ++k) {
    const double P_predicted = P + (k > 0 ? lambda * (t_s[k] - t_s[k - 1]) : 0.0);
    const Eigen::Vector3d v = e[k] - level;
    const double F = P_predicted + 1.0;
    if (flagged[k]) {
      P = P_predicted;
    } else {
      level += (P_predicted / F) * v;
      P = P_predicted / F;
    }
    visit(k, FilterStep{v, F, P_predicted, P, flagged[k], level});
  }
}

LocalLevelPass localLevelPass(const std::vector<double>& t_s, const std::vector<Eigen::Vector3d>& e,
                              const std::vector<bool>& flagged, double lambda,
                              std::vector<double>* standardised = nullptr) {
  double sum_q = 0.0, sum_log_F = 0.0;
  std::size_t n = 0;
  if (standardised) standardised->assign(e.size(), 0.0);
  runLocalLevelFilter(t_s, e, flagged, lambda, robustStart(e, flagged), [&](std::size_t k, const FilterStep& step) {
    if (standardised) (*standardised)[k] = step.v.squaredNorm() / step.F;
    if (step.flagged) return;
    sum_q += step.v.squaredNorm() / step.F;
    sum_log_F += 3.0 * std::log(step.F);
    n += 3;
  });
  LocalLevelPass out;
  out.white_variance = sum_q / static_cast<double>(n);
  out.log_likelihood = -0.5 * static_cast<double>(n) * std::log(std::max(out.white_variance, 1e-300)) - 0.5 * sum_log_F;
  return out;
}

// The lambda >= 0 of largest likelihood: lambda = 0 and a log grid of per-step ratios 1e-6 ... 1e3,
// the best interior point refined by golden section in log lambda.
double bestWalkRatio(const std::vector<double>& t_s, const std::vector<Eigen::Vector3d>& e,
                     const std::vector<bool>& flagged) {
  const double step_s = (t_s.back() - t_s.front()) / static_cast<double>(t_s.size() - 1);
  auto log_likelihood = [&](double lambda) { return localLevelPass(t_s, e, flagged, lambda).log_likelihood; };
  std::vector<double> grid;
  for (int i = 0; i <= 36; ++i) grid.push_back(std::pow(10.0, -6.0 + 0.25 * i) / step_s);
  std::size_t best = 0;
  std::vector<double> values;
  for (double lambda : grid) values.push_back(log_likelihood(lambda));
  for (std::size_t i = 1; i < grid.size(); ++i) {
    if (values[i] > values[best]) best = i;
  }
  double lambda = grid[best], value = values[best];
  if (best > 0 && best + 1 < grid.size()) {
    constexpr double kGolden = 0.6180339887498949;
    double lo = std::log(grid[best - 1]), hi = std::log(grid[best + 1]);
    double x1 = hi - kGolden * (hi - lo), x2 = lo + kGolden * (hi - lo);
    double f1 = log_likelihood(std::exp(x1)), f2 = log_likelihood(std::exp(x2));
    for (int i = 0; i < 30; ++i) {
      if (f1 > f2) {
        hi = x2, x2 = x1, f2 = f1;
        x1 = hi - kGolden * (hi - lo), f1 = log_likelihood(std::exp(x1));
      } else {
        lo = x1, x1 = x2, f1 = f2;
        x2 = lo + kGolden * (hi - lo), f2 = log_likelihood(std::exp(x2));
      }
    }
    if (std::max(f1, f2) > value) lambda = std::exp(f1 > f2 ? x1 : x2), value = std::max(f1, f2);
  }
  return log_likelihood(0.0) >= value ? 0.0 : lambda;
}

void checkSeries(const std::vector<double>& t_s, const std::vector<Eigen::Vector3d>& series) {
  if (t_s.size() != series.size() || t_s.size() < 2) {
    throw InvalidArgument("fitLocalLevel: need as many stamps as samples, at least two");
  }
  for (std::size_t k = 0; k < series.size(); ++k) {
    if (!std::isfinite(t_s[k]) || !series[k].allFinite() || (k > 0 && !(t_s[k] > t_s[k - 1]))) {
      throw InvalidArgument("fitLocalLevel: sample " + std::to_string(k) + " is not finite or its stamp does not increase");
    }
  }
}

// The fit with what produced it: the walk-to-white ratio and the samples left out.
struct LocalLevelSolution {
  LocalLevelFit fit;
  double lambda = 0.0;
  std::vector<bool> flagged;
};

LocalLevelSolution solveLocalLevel(const std::vector<double>& t_s, const std::vector<Eigen::Vector3d>& series) {
  checkSeries(t_s, series);
  // chi-square(3) 99.9 % quantile: an innovation beyond it is an outlier under the fitted levels.
  constexpr double kOutlierChiSquare3 = 16.266;
  LocalLevelSolution out;
  out.flagged.assign(series.size(), false);
  for (int pass = 0; pass < 5; ++pass) {
    out.lambda = bestWalkRatio(t_s, series, out.flagged);
    std::vector<double> standardised;
    const LocalLevelPass at_best = localLevelPass(t_s, series, out.flagged, out.lambda, &standardised);
    out.fit.white_variance = at_best.white_variance;
    out.fit.walk_variance_per_s = out.lambda * at_best.white_variance;
    std::vector<bool> outliers(series.size(), false);
    for (std::size_t k = 0; k < series.size(); ++k) {
      outliers[k] = standardised[k] > kOutlierChiSquare3 * at_best.white_variance;
    }
    out.fit.outliers = static_cast<std::size_t>(std::count(out.flagged.begin(), out.flagged.end(), true));
    if (outliers == out.flagged || std::count(outliers.begin(), outliers.end(), false) < 2) break;
    out.flagged = outliers;
  }
  return out;
}

// The local-level filter's innovations v_k and their variances F_k (in units of sigma^2) at the
// ratio lambda, started at the first kept sample with the variance of one sample so that they are
// linear in the series; left-out samples get none (zero) and only move the prediction on.
struct LocalLevelInnovations {
  std::vector<Eigen::Vector3d> v;
  std::vector<double> F;
};

LocalLevelInnovations localLevelInnovations(const std::vector<double>& t_s, const std::vector<Eigen::Vector3d>& e,
                                            const std::vector<bool>& flagged, double lambda) {
  LocalLevelInnovations out;
  out.v.assign(e.size(), Eigen::Vector3d::Zero());
  out.F.assign(e.size(), 1.0);
  const std::size_t first = static_cast<std::size_t>(std::find(flagged.begin(), flagged.end(), false) - flagged.begin());
  runLocalLevelFilter(t_s, e, flagged, lambda, e[std::min(first, e.size() - 1)],
                      [&](std::size_t k, const FilterStep& step) {
                        if (step.flagged) return;
                        out.v[k] = step.v;
                        out.F[k] = step.F;
                      });
  return out;
}

// The level's smoothed estimate at every sample (Rauch-Tung-Striebel), under a solution's ratio
// and left-out samples: the forward filter of localLevelPass, then x_k += P_k / P_{k+1|k} (x_{k+1} -
// x_k) backwards (the level's prediction is the last estimate).
std::vector<Eigen::Vector3d> smoothLocalLevel(const std::vector<double>& t_s, const std::vector<Eigen::Vector3d>& e,
                                              const LocalLevelSolution& solution) {
  const std::size_t n = e.size();
  std::vector<Eigen::Vector3d> level(n);
  std::vector<double> P(n), P_predicted(n);
  runLocalLevelFilter(t_s, e, solution.flagged, solution.lambda, robustStart(e, solution.flagged),
                      [&](std::size_t k, const FilterStep& step) {
                        level[k] = step.level;
                        P[k] = step.P;
                        P_predicted[k] = step.P_predicted;
                      });
  for (std::size_t k = n - 1; k-- > 0;) level[k] += (P[k] / P_predicted[k + 1]) * (level[k + 1] - level[k]);
  return level;
}

// Where the odometry's walk turns, from the position discrepancy (D117). s_k: the sensor's measured
// position against its prediction x_k, the smoothed rotation walk's turn at x_k taken out. About
// the body the walk's steps turn the path from each keyframe on: s_k + sum_{i<=k} dphi_i x x_i is
// the translation walk; about a fixed point c: s_k + phi_k x c.
struct WalkFit {
  std::optional<DriftCentre> centre_a;
  LocalLevelFit translation;  // about the centre; unset centre: about the body
};

// Akaike's rule: the fixed point's three coordinates must raise the log-likelihood by more than 3.
constexpr double kCentreLogLikelihoodGain = 3.0;

WalkFit walkCentre(const std::vector<double>& t_s, const std::vector<Eigen::Vector3d>& s,
                      const std::vector<Eigen::Vector3d>& phi, const std::vector<Eigen::Vector3d>& x) {
  const std::size_t n = s.size();
  std::vector<Eigen::Vector3d> about_body(n);
  Eigen::Vector3d turned = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    if (k > 0) turned += (phi[k] - phi[k - 1]).cross(x[k]);
    about_body[k] = s[k] + turned;
  }
  WalkFit out;
  const LocalLevelSolution body = solveLocalLevel(t_s, about_body);
  out.translation = body.fit;
  // The fixed point by generalised least squares under the local-level model: the filter is
  // linear in its series at a given ratio, so the innovations of s + phi x c are those of s plus
  // sum_j c_j times those of phi x e_j; c minimises their sum of |v|^2 / F, beside a prior at the
  // path's centroid with the path's spread about it as its standard deviation. Where the rotation
  // walk is too small to place the point, it stays near the centroid, which keeps the modelled
  // lever r - c within the path's own extent (D117). Twice: the ratio and the left-out samples of
  // the first point's fit serve the second.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& r : x) centroid += r / static_cast<double>(n);
  double spread_squared = 0.0;
  for (const Eigen::Vector3d& r : x) spread_squared += (r - centroid).squaredNorm() / (3.0 * static_cast<double>(n));
  if (!(spread_squared > 0.0)) return out;
  std::array<std::vector<Eigen::Vector3d>, 3> turned_axes;
  for (int j = 0; j < 3; ++j) {
    for (std::size_t k = 0; k < n; ++k) turned_axes[j].push_back(phi[k].cross(Eigen::Vector3d::Unit(j)));
  }
  Eigen::Vector3d c = centroid;
  Eigen::Matrix3d c_covariance = Eigen::Matrix3d::Zero();
  LocalLevelSolution fixed = body;
  std::vector<Eigen::Vector3d> about_centre(n);
  for (int pass = 0; pass < 2; ++pass) {
    const LocalLevelInnovations of_s = localLevelInnovations(t_s, s, fixed.flagged, fixed.lambda);
    std::array<LocalLevelInnovations, 3> of_axes;
    for (int j = 0; j < 3; ++j) of_axes[j] = localLevelInnovations(t_s, turned_axes[j], fixed.flagged, fixed.lambda);
    const double white = std::max(fixed.fit.white_variance, 1e-300);
    Eigen::Matrix3d normal = Eigen::Matrix3d::Identity() / spread_squared;
    Eigen::Vector3d rhs = centroid / spread_squared;
    for (std::size_t k = 0; k < n; ++k) {
      if (fixed.flagged[k]) continue;
      Eigen::Matrix3d V;
      for (int j = 0; j < 3; ++j) V.col(j) = of_axes[j].v[k];
      normal += V.transpose() * V / (white * of_s.F[k]);
      rhs -= V.transpose() * of_s.v[k] / (white * of_s.F[k]);
    }
    const Eigen::LDLT<Eigen::Matrix3d> solved(normal);
    c = solved.solve(rhs);
    c_covariance = solved.solve(Eigen::Matrix3d::Identity());
    for (std::size_t k = 0; k < n; ++k) about_centre[k] = s[k] + phi[k].cross(c);
    fixed = solveLocalLevel(t_s, about_centre);
  }
  // Both likelihoods over the samples neither left out.
  std::vector<bool> flagged(n);
  for (std::size_t k = 0; k < n; ++k) flagged[k] = body.flagged[k] || fixed.flagged[k];
  if (std::count(flagged.begin(), flagged.end(), false) < 2) return out;
  const double gain = localLevelPass(t_s, about_centre, flagged, fixed.lambda).log_likelihood -
                      localLevelPass(t_s, about_body, flagged, body.lambda).log_likelihood;
  if (gain > kCentreLogLikelihoodGain) {
    out.centre_a = DriftCentre{c, c_covariance};
    out.translation = fixed.fit;
  }
  return out;
}

}  // namespace

LocalLevelFit fitLocalLevel(const std::vector<double>& t_s, const std::vector<Eigen::Vector3d>& series) {
  return solveLocalLevel(t_s, series).fit;
}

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
