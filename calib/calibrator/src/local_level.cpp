#include "local_level.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "obscal/core/errors.h"

namespace obscal {
namespace detail {

double medianOf(std::vector<double> values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

namespace {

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

// The walk-to-white ratio lambda >= 0: its posterior mean under a flat prior, the profile
// likelihood (sigma^2 at its maximum) as its likelihood (docs/derivations.md (D116)). The
// likelihood's maximum piles up at lambda = 0 for walks the data resolve only in part, and a walk
// read low makes the window's covariance optimistic; the mean counts every ratio the data allow.
// The likelihood is evaluated at lambda = 0 and on a log grid of per-step ratios 1e-6 ... 1e3
// (0.25 decades apart), then on a grid five times finer across the span within e^-20 of its
// largest value, and integrated by the trapezoidal rule (in log lambda; from 0 to the grid's first
// ratio the likelihood as the mean of its two ends).
double walkRatio(const std::vector<double>& t_s, const std::vector<Eigen::Vector3d>& e,
                 const std::vector<bool>& flagged) {
  const double step_s = (t_s.back() - t_s.front()) / static_cast<double>(t_s.size() - 1);
  auto log_likelihood = [&](double lambda) { return localLevelPass(t_s, e, flagged, lambda).log_likelihood; };
  constexpr int kCoarsePoints = 37;
  constexpr double kFirstDecade = -6.0, kCoarseDecades = 0.25;
  constexpr int kFinePerCoarse = 5;
  constexpr double kNegligible = 20.0;  // log-likelihood below the largest: weight e^-20
  auto ratio_at = [&](double decade) { return std::pow(10.0, decade) / step_s; };
  const double at_zero = log_likelihood(0.0);
  std::vector<double> coarse(kCoarsePoints);
  for (int i = 0; i < kCoarsePoints; ++i) coarse[i] = log_likelihood(ratio_at(kFirstDecade + kCoarseDecades * i));
  const double coarse_peak = std::max(at_zero, *std::max_element(coarse.begin(), coarse.end()));
  int first = kCoarsePoints, last = 0;
  for (int i = 0; i < kCoarsePoints; ++i) {
    if (coarse[i] > coarse_peak - kNegligible) first = std::min(first, i), last = i;
  }
  if (first > last) first = last = 0;  // only lambda = 0 counts: the span next to it
  const int from = std::max(first - 1, 0), to = std::min(last + 1, kCoarsePoints - 1);
  std::vector<double> lambdas, values;
  for (int j = 0; j <= (to - from) * kFinePerCoarse; ++j) {
    lambdas.push_back(ratio_at(kFirstDecade + kCoarseDecades * (from + static_cast<double>(j) / kFinePerCoarse)));
    // Every fifth point is a coarse one, already evaluated (the same decade to the bit).
    values.push_back(j % kFinePerCoarse == 0 ? coarse[from + j / kFinePerCoarse] : log_likelihood(lambdas.back()));
  }
  const double peak = std::max(at_zero, *std::max_element(values.begin(), values.end()));
  // In log lambda, d lambda = lambda d(ln lambda): the weights carry lambda once (density) and the
  // mean's numerator once more.
  double numerator = 0.0, denominator = 0.0;
  const double d_ln = std::log(10.0) * kCoarseDecades / kFinePerCoarse;
  for (std::size_t j = 0; j < lambdas.size(); ++j) {
    const double w = std::exp(values[j] - peak) * lambdas[j] * ((j == 0 || j + 1 == lambdas.size()) ? 0.5 : 1.0) * d_ln;
    numerator += w * lambdas[j];
    denominator += w;
  }
  if (from == 0) {
    const double likelihood = 0.5 * (std::exp(at_zero - peak) + std::exp(values.front() - peak));
    numerator += likelihood * lambdas.front() * lambdas.front() / 2.0;
    denominator += likelihood * lambdas.front();
  }
  return numerator / denominator;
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

}  // namespace

LocalLevelSolution solveLocalLevel(const std::vector<double>& t_s, const std::vector<Eigen::Vector3d>& series) {
  checkSeries(t_s, series);
  // chi-square(3) 99.9 % quantile: an innovation beyond it is an outlier under the fitted levels.
  constexpr double kOutlierChiSquare3 = 16.266;
  LocalLevelSolution out;
  out.flagged.assign(series.size(), false);
  for (int pass = 0; pass < 5; ++pass) {
    out.lambda = walkRatio(t_s, series, out.flagged);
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

double localLevelLogLikelihood(const std::vector<double>& t_s, const std::vector<Eigen::Vector3d>& e,
                               const std::vector<bool>& flagged, double lambda) {
  return localLevelPass(t_s, e, flagged, lambda).log_likelihood;
}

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

}  // namespace detail

LocalLevelFit fitLocalLevel(const std::vector<double>& t_s, const std::vector<Eigen::Vector3d>& series) {
  return detail::solveLocalLevel(t_s, series).fit;
}

}  // namespace obscal
