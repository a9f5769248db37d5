#include "obscal/calib/reprojection_statistics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Cholesky>

#include "obscal/core/errors.h"
#include "obscal/models/global_pose.h"

namespace obscal {

ReprojectionStatistics reprojectionStatistics(const std::vector<ImageReprojection>& images) {
  ReprojectionStatistics s;
  s.images = static_cast<int>(images.size());
  double sum_uu = 0.0, sum_vv = 0.0, sum_whitened = 0.0;
  int above = 0;
  for (const ImageReprojection& image : images) {
    validateCovariance(image.pixel_covariance, "reprojection statistics: pixel covariance");
    const Eigen::LLT<Eigen::Matrix2d> llt(image.pixel_covariance);
    for (const std::optional<Eigen::Vector2d>& e : image.errors_px) {
      if (!e) {
        ++s.unprojected;
        continue;
      }
      if (!e->allFinite()) throw InvalidArgument("reprojection statistics: a pixel error is not finite");
      ++s.corners;
      sum_uu += e->x() * e->x();
      sum_vv += e->y() * e->y();
      s.max_px = std::max(s.max_px, e->norm());
      // e^T R^-1 e = |L^-1 e|^2 with R = L L^T.
      const double mahalanobis2 = llt.matrixL().solve(*e).squaredNorm();
      sum_whitened += mahalanobis2;
      if (mahalanobis2 > 9.0) ++above;
    }
  }
  if (s.corners == 0) return s;
  const double n = s.corners;
  s.rms_u_px = std::sqrt(sum_uu / n);
  s.rms_v_px = std::sqrt(sum_vv / n);
  s.rms_px = std::sqrt((sum_uu + sum_vv) / n);
  s.whitened_rms = std::sqrt(sum_whitened / (2.0 * n));
  s.fraction_above_3_sigma = above / n;
  return s;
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
