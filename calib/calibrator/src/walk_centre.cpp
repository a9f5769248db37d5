#include "walk_centre.h"

#include <algorithm>
#include <array>

#include <Eigen/Cholesky>

#include "local_level.h"
#include "obscal/core/so3.h"

namespace obscal::detail {
namespace {

// Akaike's rule: the fixed point's three coordinates must raise the log-likelihood by more than 3.
constexpr double kCentreLogLikelihoodGain = 3.0;

}  // namespace

WalkFit walkCentre(const std::vector<double>& t_s, const std::vector<Eigen::Vector3d>& s,
                   const std::vector<Eigen::Vector3d>& phi, const std::vector<Eigen::Vector3d>& x, bool allow_point) {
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
  if (!allow_point) return out;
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
  const double gain = localLevelLogLikelihood(t_s, about_centre, flagged, fixed.lambda) -
                      localLevelLogLikelihood(t_s, about_body, flagged, body.lambda);
  if (gain > kCentreLogLikelihoodGain) {
    out.centre_a = DriftCentre{c, c_covariance};
    out.translation = fixed.fit;
  }
  return out;
}

}  // namespace obscal::detail
