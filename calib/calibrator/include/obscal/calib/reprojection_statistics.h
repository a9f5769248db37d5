// Reprojection residual statistics of many target images, for the result file and the report.
//
// Input: per image, its corners' pixel errors e = y_meas - y_pred (TargetCornersAtVelocityCost::
// pixelErrors; std::nullopt for a corner not projected at the estimate) and its 2x2 pixel covariance R.
// Output, over all projected corners of all images:
//   rms_px       sqrt(mean |e|^2), the RMS distance (rms_px^2 = rms_u_px^2 + rms_v_px^2)
//   rms_u_px, rms_v_px  per image axis
//   max_px       the largest |e|
//   whitened_rms sqrt(mean (e^T R^-1 e) / 2): 1 when the pixel noise is what R says
//   fraction_above_3_sigma  corners with sqrt(e^T R^-1 e) > 3; exp(-9/2) = 1.1 % of them when e is
//                Gaussian with covariance R (e^T R^-1 e is chi-square with 2 dof)
//   unprojected  corners not projected (not in the other fields)
// With no projected corner all the statistics are 0.
//
// Errors: InvalidArgument for a non-finite error or a covariance that is not symmetric positive definite.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace obscal {

struct ImageReprojection {
  std::vector<std::optional<Eigen::Vector2d>> errors_px;
  Eigen::Matrix2d pixel_covariance = Eigen::Matrix2d::Identity();
};

struct ReprojectionStatistics {
  int images = 0;
  int corners = 0;
  int unprojected = 0;
  double rms_px = 0.0;
  double rms_u_px = 0.0;
  double rms_v_px = 0.0;
  double max_px = 0.0;
  double whitened_rms = 0.0;
  double fraction_above_3_sigma = 0.0;
};

// The statistics of images added one at a time (the calibrator adds those it marginalises as it
// goes, at their last estimate, and those still in its window at the end); reprojectionStatistics
// below is this over a list.
class ReprojectionAccumulator {
 public:
  void add(const ImageReprojection& image);
  ReprojectionStatistics statistics() const;

 private:
  int images_ = 0, corners_ = 0, unprojected_ = 0, above_ = 0;
  double sum_uu_ = 0.0, sum_vv_ = 0.0, sum_whitened_ = 0.0, max_px_ = 0.0;
};

ReprojectionStatistics reprojectionStatistics(const std::vector<ImageReprojection>& images);

// One line for a report: "1234 corners in 56 images (3 not projected): RMS 0.52 px (u 0.37, v 0.36),
// max 2.10 px, whitened RMS 1.02, 1.2 % above 3 sigma".
std::string describe(const ReprojectionStatistics& statistics);

}  // namespace obscal
