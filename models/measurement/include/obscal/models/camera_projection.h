// Camera measurement model: a world landmark observed by a camera on the body (docs/derivations.md (D27)-(D29)).
//
// Model
//   p_c = landmarkInCamera(T_ab, twist, dt, T_bc, l_a)   (landmark_in_camera.h: D27, with the
//         extrinsic T_bc and the first-order time shift dt = t_c + tau_bc - t_k of global_pose.h)
//   normalised: y = s(p_c) = (p1/p3, p2/p3)               (D28)
//   pixel:      y = camera.project(p_c)                    (pinhole_camera.h: intrinsics and OpenCV's
//                                                           radtan / equidistant distortion)
// Measurement error: additive in image coordinates, e = y_meas - y_pred.
// State perturbations: T_ab, T_bc by the split left perturbation (SE3::plus); l_a and dt additively.
//
// Jacobians (D28: chain rule D y/D X = dy/dp Dp/DX), rows (u, v):
//   J_y_T_ab = J_y_p J_p_T_ab (2x6),  J_y_l_a = J_y_p J_p_l_a (2x3),
//   J_y_T_bc = J_y_p J_p_T_bc (2x6),  J_y_dt = J_y_p J_p_dt (2x1),
//   with J_y_p = ds/dp (D28) for the normalised model, d(pixel)/d(p_c) from the camera (OpenCV's
//   own jacobian for the distorted models) for the pixel model.
//
// Points that cannot be projected (!(p_c.z > PinholeCamera::kMinDepth): behind the camera, in its
// plane, or NaN): the predict functions return std::nullopt and leave *J untouched. A caller must
// drop that observation (it carries no information about the state at this linearisation point).
#pragma once

#include <optional>

#include <Eigen/Core>

#include "obscal/core/se3.h"
#include "obscal/core/body_twist.h"
#include "obscal/models/landmark_in_camera.h"
#include "obscal/models/pinhole_camera.h"

namespace obscal {

struct CameraJacobians {
  Eigen::Matrix<double, 2, 6> J_y_T_ab;
  Eigen::Matrix<double, 2, 3> J_y_l_a;
  Eigen::Matrix<double, 2, 6> J_y_T_bc;
  Eigen::Vector2d J_y_dt;
};

// Normalised image coordinates y = s(p_c).
std::optional<Eigen::Vector2d> predictNormalizedProjection(const SE3& T_ab, const BodyTwist& twist, double dt_s,
                                                           const SE3& T_bc, const Eigen::Vector3d& l_a,
                                                           CameraJacobians* J = nullptr);

// Pixel coordinates y = camera.project(p_c) of many landmarks seen in one image (the pose part
// computed once, landmark_in_camera.h); the same as predictPixel below, landmark by landmark.
std::optional<Eigen::Vector2d> predictPixel(const PinholeCamera& camera, const CameraAtShiftedPose& pose,
                                            const Eigen::Vector3d& l_a, CameraJacobians* J = nullptr);

// Pixel coordinates y = camera.project(p_c).
std::optional<Eigen::Vector2d> predictPixel(const PinholeCamera& camera, const SE3& T_ab, const BodyTwist& twist,
                                            double dt_s, const SE3& T_bc, const Eigen::Vector3d& l_a,
                                            CameraJacobians* J = nullptr);

// Isotropic image noise: sigma^2 I (2x2), sigma in the units of y (pixels for predictPixel).
// Throws InvalidArgument unless sigma is positive and finite.
Eigen::Matrix2d imageNoiseCovariance(double sigma);

}  // namespace obscal
