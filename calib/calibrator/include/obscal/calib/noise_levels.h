// Noise levels of the calibrator's model, estimated from the data (docs/derivations.md (D42)-(D43),
// (D100), (D116)-(D117)).
//
// Model (the one the calibrator's factors assume, docs/calibrator.md "Noise model"):
//   the odometry increment between two keyframes carries random-walk noise of variance q^2 dt per
//   axis (rotation q_r, translation q_t), which also absorbs any slow relative drift of the two
//   sensors' worlds; each global measurement carries white noise of variance sigma^2 per axis
//   (sigma_r, sigma_t). Every white error of either stream lands in sigma: the odometry's white
//   pose error is an error of each keyframe, independent between keyframes, so it belongs beside
//   the global sensor's in the global residual, not in the increments (D100).
// Estimator: with the current extrinsic and time offset, each keyframe k gives a discrepancy
//   between the streams.
//   - Rotation of a pose sensor: e_k = Log(A_0k B_0k^T), the odometry's rotation increment from the
//     first keyframe against the global sensor's (body frame at keyframe 0, no world alignment):
//     the walk accumulated so far plus keyframe k's white errors, the local-level model, fitted by
//     maximum likelihood (fitLocalLevel, docs/derivations.md (D116)).
//   - Translation of a position sensor: e_k = r_ca_k - T_ao (T_ob_k r_cb_b), in the world frame,
//     likewise by fitLocalLevel; only the translation levels are estimated (rotation levels are
//     returned as given).
//   - Translation of a pose sensor: where the walk turns decides (D117). The sensor's measured
//     position against the odometry's prediction of it under the alignment T_ao, with the rotation
//     walk's turn of it at the predicted position taken out (the walk smoothed from the world-frame
//     rotation series), is the local-level model about a fixed point c of the global world, or,
//     with the smoothed walk's steps turning the path at each keyframe instead, about the body. The
//     fixed point (generalised least squares under that model, beside a prior at the path's
//     centroid) is taken when its likelihood is larger by more than the 3 parameters it costs
//     (AIC) and options.fixed_point allows it: the global world's alignment drifts. Otherwise the
//     odometry drifts. The translation levels are the fit of the chosen series either way.
//   Before session 12 the rotation came from a variogram, before session 14 a pose sensor's
//   translation about the body too; its slope could not say "no walk" (D100).
// Errors: throws InvalidArgument when fewer than kMinimumSamples samples are given or the
//   stamps do not increase.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "obscal/core/se3.h"
#include "obscal/core/time.h"

namespace obscal {

// A fixed point of the global world about which the odometry's walk turns (D117): its position
// (m) and the covariance of that estimate (m^2), which the window adds to each increment.
struct DriftCentre {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
};

struct NoiseLevels {
  // The odometry's random walk, per axis. Unset world_drift_centre_a: about the body (the odometry
  // drifts; each increment's noise is isotropic in its own frame). Set: about that fixed point of
  // the global world (frame a, m): the global world's alignment drifts, and a rotation walk dphi
  // also moves a body at r by dphi x (r - c) (D117).
  double local_rotation_rad_per_sqrt_s = 0.0;
  double local_translation_m_per_sqrt_s = 0.0;
  double global_rotation_rad = 0.0;
  double global_translation_m = 0.0;
  // A camera against a target (PoseResiduals::kTargetCorners): the corner noise per image axis, px.
  double pixel_sigma_px = 0.0;
  std::optional<DriftCentre> world_drift_centre_a;  // see local_rotation_rad_per_sqrt_s
};

// "local Q_r rad/sqrt(s), Q_t m/sqrt(s); global S_r rad, S_t m", and where the walk turns when
// about a fixed point: the calibrator's status notes.
std::string noiseLevelsText(const NoiseLevels& levels);

// One keyframe: the odometry pose at the body time of a global sample, and that sample.
struct NoiseSample {
  Timestamp t_ns = 0;
  SE3 T_ob;
  SE3 T_ac;                                            // pose sensor
  Eigen::Vector3d r_ca_a = Eigen::Vector3d::Zero();    // position sensor
};

struct NoiseFitOptions {
  // A pose sensor: whether the walk may turn about a fixed point of the global world (D117); off,
  // always about the body.
  bool fixed_point = true;
  // Lower bounds of the returned levels: the calibrator's factors need positive variances.
  double min_rotation_rad = 1e-6;
  double min_translation_m = 1e-6;
};

constexpr std::size_t kMinimumNoiseSamples = 16;

// A random walk seen through white noise (the local-level model, docs/derivations.md (D116)):
//   e_k = mu_k + n_k,   mu_k = mu_{k-1} + w_k,   w_k ~ N(0, q^2 dt_k I_3),   n_k ~ N(0, sigma^2 I_3),
// the initial level unknown (started at the median of the first samples, D116). The ratio
// lambda = q^2 / sigma^2 is the posterior mean under a flat prior of the profile likelihood
// (sigma^2 at its maximum for each lambda), integrated on a log grid; sigma^2 is the profile's at
// that lambda. Never 0: without a walk small, shrinking about as 1 / n (LocalLevelTest), where the
// likelihood's maximum piles up at 0 and reads partly resolved walks low (D116). Samples whose
// innovation is a chi-square(3) 99.9 % outlier under the fitted levels are left out of the filter
// and the fit repeated (at most 5 times).
// Errors: InvalidArgument for mismatched sizes, fewer than two samples, a non-finite value or
// stamps that do not increase.
struct LocalLevelFit {
  double walk_variance_per_s = 0.0;  // q^2, per axis
  double white_variance = 0.0;       // sigma^2, per axis
  std::size_t outliers = 0;
};
LocalLevelFit fitLocalLevel(const std::vector<double>& t_s, const std::vector<Eigen::Vector3d>& series);

// T_ao: the odometry's alignment with the global world, to which the fixed point refers.
NoiseLevels estimatePoseNoiseLevels(const std::vector<NoiseSample>& samples, const SE3& T_bc, const SE3& T_ao,
                                    const NoiseFitOptions& options = {});

// Translation levels only; the rotation levels of `given` are passed through.
NoiseLevels estimatePositionNoiseLevels(const std::vector<NoiseSample>& samples, const SE3& T_ao,
                                        const Eigen::Vector3d& r_cb_b, const NoiseLevels& given,
                                        const NoiseFitOptions& options = {});

}  // namespace obscal
