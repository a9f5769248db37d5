#include "obscal/calib/reprojection_statistics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Cholesky>

#include "obscal/core/errors.h"
#include "obscal/models/global_pose.h"

namespace obscal {

void ReprojectionAccumulator::add(const ImageReprojection& image) {
  validateCovariance(image.pixel_covariance, "reprojection statistics: pixel covariance");
  const Eigen::LLT<Eigen::Matrix2d> llt(image.pixel_covariance);
  ++images_;
  for (const std::optional<Eigen::Vector2d>& e : image.errors_px) {
    if (!e) {
      ++unprojected_;
      continue;
    }
    if (!e->allFinite()) throw InvalidArgument("reprojection statistics: a pixel error is not finite");
    ++corners_;
    sum_uu_ += e->x() * e->x();
    sum_vv_ += e->y() * e->y();
    max_px_ = std::max(max_px_, e->norm());
    // e^T R^-1 e = |L^-1 e|^2 with R = L L^T.
    const double mahalanobis2 = llt.matrixL().solve(*e).squaredNorm();
    sum_whitened_ += mahalanobis2;
    if (mahalanobis2 > 9.0) ++above_;
  }
}

ReprojectionStatistics ReprojectionAccumulator::statistics() const {
  ReprojectionStatistics s;
  s.images = images_;
  s.corners = corners_;
  s.unprojected = unprojected_;
  if (corners_ == 0) return s;
  const double n = corners_;
  s.max_px = max_px_;
  s.rms_u_px = std::sqrt(sum_uu_ / n);
  s.rms_v_px = std::sqrt(sum_vv_ / n);
  s.rms_px = std::sqrt((sum_uu_ + sum_vv_) / n);
  s.whitened_rms = std::sqrt(sum_whitened_ / (2.0 * n));
  s.fraction_above_3_sigma = above_ / n;
  return s;
}

ReprojectionStatistics reprojectionStatistics(const std::vector<ImageReprojection>& images) {
  ReprojectionAccumulator accumulator;
  for (const ImageReprojection& image : images) accumulator.add(image);
  return accumulator.statistics();
}

std::string describe(const ReprojectionStatistics& s) {
  char line[256];
  std::snprintf(line, sizeof line,
                "%d corners in %d images (%d not projected): RMS %.2f px (u %.2f, v %.2f), max %.2f px, "
                "whitened RMS %.2f, %.1f %% above 3 sigma",
                s.corners, s.images, s.unprojected, s.rms_px, s.rms_u_px, s.rms_v_px, s.max_px, s.whitened_rms,
                100.0 * s.fraction_above_3_sigma);
  return line;
}

}  // namespace obscal
