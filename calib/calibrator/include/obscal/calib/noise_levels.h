// Noise levels of the calibrator's model, estimated from the data (docs/derivations.md (D42)-(D43),
// (D100)-(D101)).
//
// Model (the one the calibrator's factors assume, docs/calibrator.md "Noise model"):
//   the odometry increment between two keyframes carries random-walk noise of variance q^2 dt per
//   axis (rotation q_r, translation q_t), which also absorbs any slow relative drift of the two
//   sensors' worlds; each global measurement carries white noise of variance sigma^2 per axis
//   (sigma_r, sigma_t). Every white error of either stream lands in sigma: the odometry's white
//   pose error is an error of each keyframe, independent between keyframes, so it belongs beside
//   the global sensor's in the global residual, not in the increments (D100).
// Estimator (a variogram, the structure function of the discrepancy between the streams):
//   with the current extrinsic and time offset, each keyframe k gives a discrepancy d_k between the
//   odometry and the global sensor; its increments over a horizon h have per-axis variance
//       S(h) = E|d_{k+n} - d_k|^2 / dim = 2 sigma^2 + q^2 h,
//   a straight line in h. S is measured at horizons of 1, 2, 4, ... keyframe spacings (up to
//   max_horizon_s and a quarter of the data), each robustly (median of |d|^2 over the chi-square
//   median, so that gross outliers do not inflate it), and the line fitted with non-negative
//   intercept and slope by least squares in relative error. A drift that is bounded at long
//   horizons (S grows less than linearly) is then over-predicted there: the model errs on the
//   cautious side.
//   For a pose sensor d is the split difference of the two increments in the body frame
//   (T_ob,i^-1 T_ob,j) [-] (T_ab,i^-1 T_ab,j), T_ab = T_ac T_bc^-1, which needs no world
//   alignment; its translation part is turned by the white rotation noise about the increment's
//   displacement, a known variance beside the line (D101); for a position sensor
//   d_k = r_ca_k - T_ao (T_ob_k r_cb_b), in the world frame, and only the translation levels are
//   estimated (rotation levels are returned as given).
// Errors: throws InvalidArgument when fewer than kMinimumSamples samples are given or the
//   stamps do not increase.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "obscal/core/se3.h"
#include "obscal/core/time.h"

namespace obscal {

struct NoiseLevels {
  double local_rotation_rad_per_sqrt_s = 0.0;
  double local_translation_m_per_sqrt_s = 0.0;
  double global_rotation_rad = 0.0;
  double global_translation_m = 0.0;
  // A camera against a target (PoseResiduals::kTargetCorners): the corner noise per image axis, px.
  double pixel_sigma_px = 0.0;
};

// One keyframe: the odometry pose at the body time of a global sample, and that sample.
struct NoiseSample {
  Timestamp t_ns = 0;
  SE3 T_ob;
  SE3 T_ac;                                            // pose sensor
  Eigen::Vector3d r_ca_a = Eigen::Vector3d::Zero();    // position sensor
};

struct NoiseFitOptions {
  double max_horizon_s = 10.0;
  // Lower bounds of the returned levels: the calibrator's factors need positive variances.
  double min_rotation_rad = 1e-6;
  double min_translation_m = 1e-6;
};

constexpr std::size_t kMinimumNoiseSamples = 16;

// Intercept a >= 0 and slope b >= 0 of S(h) = a + b h, least squares in relative error.
Eigen::Vector2d fitStructureLine(const std::vector<double>& horizons_s, const std::vector<double>& variances);

NoiseLevels estimatePoseNoiseLevels(const std::vector<NoiseSample>& samples, const SE3& T_bc,
                                    const NoiseFitOptions& options = {});

// Translation levels only; the rotation levels of `given` are passed through.
NoiseLevels estimatePositionNoiseLevels(const std::vector<NoiseSample>& samples, const SE3& T_ao,
                                        const Eigen::Vector3d& r_cb_b, const NoiseLevels& given,
                                        const NoiseFitOptions& options = {});

}  // namespace obscal
