// The camera pose in the target frame from one image of a calibration target, with its covariance
// (docs/derivations.md (D111)): the camera's initial pose for the calibrator, and a global pose
// measurement T_ac = T_tc of the camera (world a = target frame t).
//
// Method
//   1. The pixels are undistorted to normalised coordinates with the camera's model (OpenCV's
//      undistortPoints, fisheye::undistortPoints, or the pinhole inverse).
//   2. cv::solvePnPGeneric with SOLVEPNP_IPPE (the target is planar, z = 0 in its frame) gives up to
//      two poses, the two sides of the planar ambiguity.
//   3. Each is refined by Levenberg-Marquardt on the pixel reprojection error
//        e_i = y_meas,i - project(C_tc^T (l_i - r_tc_t))
//      through PinholeCamera::project (the model the calibrator uses), in the perturbation of
//      globalPoseError (global_pose.h): C_tc = Exp(dphi) Cbar, r = rbar + dr.
//   4. The pose with the smaller reprojection error is kept, with
//        covariance = sigma^2 (J^T J)^-1,   J = d y / d (dphi, dr) stacked over the corners
//      (6x6, rows and columns (e_phi, e_r) as globalPoseError orders them: it can be handed to
//      GlobalPoseCost as the covariance of T_ac), and
//        rms_px = sqrt(mean_i |e_i|^2)   (the RMS distance; with isotropic noise rms_px / sqrt(2) per axis).
//
// Refusals (ok = false, `refusal` and `reason` say which, the first that applies in this order;
// the pose fields hold what was found, if anything):
//   kTooFewCorners   fewer than kMinCorners corners;
//   kDegenerate      the corners' target positions (nearly) on a line, no pose from IPPE, or the
//                    information J^T J singular (reciprocal condition below 1e-12);
//   kReprojection    rms_px above options.max_rms_px (wrong corner ids, wrong intrinsics, a
//                    corner on the wrong tag);
//   kAmbiguous       the other IPPE pose, refined to a distinct minimum (more than 1 sigma from the
//                    best under its covariance), explains the pixels almost as well: its chi-square
//                    exceeds the best's by less than options.ambiguity_chi2. The two sides of the
//                    planar ambiguity differ by a chi-square gap of mean D and standard deviation
//                    2 sqrt(D) (D111), so the wrong side wins by more than t with probability at
//                    most Phi(-sqrt(t)) over all D: 0.13 % for the default t = 9. Between the two
//                    minima the cost is no quadratic bowl, and the covariance would not describe the
//                    error;
//   kNonlinear       the cost is no quadratic bowl toward the other side of the planar ambiguity:
//                    5 sigma (of the covariance) from the best toward the mirrored IPPE pose, or at
//                    that pose if it is closer, the chi-square rises by less than 0.6 of what the
//                    covariance predicts. This is the weak-perspective fold of a small or distant
//                    target seen nearly frontally, where the covariance understates the tilt error.
//
// Limits of the covariance (first order): it is honest (mean NEES 5.7-6.1 over 300-3000 draws) when
// the target spans a good part of the image or is seen obliquely. In weak views the checks above
// refuse most poses whose error lies outside their covariance, not all: of 100 noisy images
// (0.5 px) of a 3 x 3 AprilGrid (0.32 m) at 4 m turned 0.3 rad, 49 are accepted and 11 of those
// have NEES above the 99.9 % point (22.5); a 6 x 6 grid within 2 m accepts every pose, none above it.
//
// Errors: InvalidArgument for a corner id listed twice, a non-finite pixel or invalid options;
// OutOfRange for a corner id the target does not have.
#pragma once

#include <string>
#include <vector>

#include "obscal/core/se3.h"
#include "obscal/models/calibration_target.h"
#include "obscal/models/corner_observation.h"
#include "obscal/models/global_pose.h"
#include "obscal/models/pinhole_camera.h"

namespace obscal {

struct TargetPoseOptions {
  double pixel_sigma_px = 1.0;  // standard deviation of a corner per image axis (Kalibr's default: 1 px)
  double max_rms_px = 2.0;      // refuse above this reprojection RMS
  double ambiguity_chi2 = 9.0;  // see kAmbiguous
};

enum class TargetPoseRefusal { kNone, kTooFewCorners, kDegenerate, kAmbiguous, kNonlinear, kReprojection };

struct TargetPose {
  static constexpr int kMinCorners = 4;

  bool ok = false;
  TargetPoseRefusal refusal = TargetPoseRefusal::kNone;
  std::string reason;  // empty when ok
  SE3 T_tc;            // the camera in the target frame
  Matrix6d covariance = Matrix6d::Zero();
  double rms_px = 0.0;
  int corners = 0;
};

TargetPose estimateTargetPose(const std::vector<CornerObservation>& corners, const CalibrationTarget& target,
                              const PinholeCamera& camera, const TargetPoseOptions& options = {});

}  // namespace obscal
