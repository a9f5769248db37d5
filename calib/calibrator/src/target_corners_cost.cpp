#include "obscal/calib/target_corners_cost.h"

#include <cmath>

#include "obscal/calib/cost_functions.h"
#include "obscal/core/body_twist.h"
#include "obscal/core/ceres_manifolds.h"
#include "obscal/core/errors.h"
#include "obscal/core/se3.h"
#include "obscal/core/skew.h"
#include "obscal/models/camera_projection.h"
#include "pose_block_jacobian.h"

namespace obscal {
namespace {

using RowMajor27 = Eigen::Matrix<double, 2, 7, Eigen::RowMajor>;
using RowMajor23 = Eigen::Matrix<double, 2, 3, Eigen::RowMajor>;

// The state of one image, shared by its corners: the keyframe pose and extrinsic, the twist of the
// shift with the body-frame velocity C_ab^T v_ba_a (D109), and the shift dt itself.
struct ImageState {
  SE3 T_ab;
  SE3 T_bc;
  BodyTwist twist;
  Eigen::Vector3d v_ba_a;
  double dt_s;
};

ImageState imageState(const double* const* parameters, const Eigen::Vector3d& omega_ba_b, double stamp_gap_s) {
  ImageState s{se3FromParameters(parameters[0]), se3FromParameters(parameters[2]), BodyTwist{},
               Eigen::Map<const Eigen::Vector3d>(parameters[1]), stamp_gap_s + parameters[3][0]};
  s.twist = BodyTwist{omega_ba_b, s.T_ab.rotation().inverse().act(s.v_ba_a)};
  return s;
}

bool allFinite(const double* block, int size) { return Eigen::Map<const Eigen::VectorXd>(block, size).allFinite(); }

}  // namespace

TargetCornersAtVelocityCost::TargetCornersAtVelocityCost(const PinholeCamera& camera, const CalibrationTarget& target,
                                                         const std::vector<CornerObservation>& corners,
                                                         const Eigen::Matrix2d& pixel_covariance,
                                                         const Eigen::Vector3d& omega_ba_b, Timestamp t_c_ns,
                                                         Timestamp t_k_ns)
    : camera_(camera),
      pixel_covariance_(pixel_covariance),
      sqrt_information_(sqrtInformation(pixel_covariance, "pixel covariance of a target image")),
      omega_(omega_ba_b),
      stamp_gap_s_(toSeconds(t_c_ns - t_k_ns)) {
  if (corners.empty()) throw InvalidArgument("TargetCornersAtVelocityCost: the image has no corners");
  validateCornerObservations(corners, "TargetCornersAtVelocityCost");
  for (const CornerObservation& c : corners) {
    landmarks_a_.push_back(target.corner(c.id));  // OutOfRange for an id the target does not have
    measured_.push_back(c.pixel);
  }
  set_num_residuals(2 * cornerCount());
  *mutable_parameter_block_sizes() = {7, 3, 7, 1};
}

bool TargetCornersAtVelocityCost::Evaluate(const double* const* parameters, double* residuals,
                                           double** jacobians) const {
  // A non-finite trial point (a diverged step) is refused, so that Ceres shortens the step instead.
  if (!allFinite(parameters[0], 7) || !allFinite(parameters[1], 3) || !allFinite(parameters[2], 7) ||
      !std::isfinite(parameters[3][0])) {
    return false;
  }
  const ImageState s = imageState(parameters, omega_, stamp_gap_s_);
  const bool want_jacobians = jacobians != nullptr;
  detail::PoseMinusJacobian minus_T_ab, minus_T_bc;
  if (want_jacobians && jacobians[0]) minus_T_ab = detail::poseMinusJacobian(parameters[0]);
  if (want_jacobians && jacobians[2]) minus_T_bc = detail::poseMinusJacobian(parameters[2]);
  // (D110) the shift r_ba_a + v_ba_a dt does not turn with the attitude perturbation.
  const Eigen::Matrix3d shift_x = skew(s.v_ba_a * s.dt_s);
  const CameraAtShiftedPose pose(s.T_ab, s.twist, s.dt_s, s.T_bc);
  const Eigen::Matrix2d minus_W = -sqrt_information_;

  for (int i = 0; i < cornerCount(); ++i) {
    CameraJacobians J;
    const std::optional<Eigen::Vector2d> y = predictPixel(camera_, pose, landmarks_a_[i], want_jacobians ? &J : nullptr);
    Eigen::Map<Eigen::Vector2d> r(residuals + 2 * i);
    if (!y) {
      // Not projected at this state: no residual, no information (header).
      r.setZero();
      if (!want_jacobians) continue;
      if (jacobians[0]) Eigen::Map<RowMajor27>(jacobians[0] + 14 * i).setZero();
      if (jacobians[1]) Eigen::Map<RowMajor23>(jacobians[1] + 6 * i).setZero();
      if (jacobians[2]) Eigen::Map<RowMajor27>(jacobians[2] + 14 * i).setZero();
      if (jacobians[3]) Eigen::Map<Eigen::Vector2d>(jacobians[3] + 2 * i).setZero();
      continue;
    }
    r = sqrt_information_ * (measured_[i] - *y);
    if (!want_jacobians) continue;
    // e = y_meas - y_pred: de/dx = -W dy/dx.
    const Eigen::Matrix<double, 2, 3> J_y_r_ab = J.J_y_T_ab.rightCols<3>();
    if (jacobians[0]) {
      Eigen::Matrix<double, 2, 6> J_y_T_ab = J.J_y_T_ab;
      J_y_T_ab.leftCols<3>() += J_y_r_ab * shift_x;  // (D110)
      Eigen::Map<RowMajor27>(jacobians[0] + 14 * i) = minus_W * J_y_T_ab * minus_T_ab;
    }
    if (jacobians[1]) Eigen::Map<RowMajor23>(jacobians[1] + 6 * i) = minus_W * J_y_r_ab * s.dt_s;  // (D110)
    if (jacobians[2]) Eigen::Map<RowMajor27>(jacobians[2] + 14 * i) = minus_W * J.J_y_T_bc * minus_T_bc;
    if (jacobians[3]) Eigen::Map<Eigen::Vector2d>(jacobians[3] + 2 * i) = minus_W * J.J_y_dt;
  }
  return true;
}

std::vector<std::optional<Eigen::Vector2d>> TargetCornersAtVelocityCost::pixelErrors(
    const double* const* parameters) const {
  const ImageState s = imageState(parameters, omega_, stamp_gap_s_);
  const CameraAtShiftedPose pose(s.T_ab, s.twist, s.dt_s, s.T_bc);
  std::vector<std::optional<Eigen::Vector2d>> errors;
  errors.reserve(landmarks_a_.size());
  for (int i = 0; i < cornerCount(); ++i) {
    const std::optional<Eigen::Vector2d> y = predictPixel(camera_, pose, landmarks_a_[i]);
    errors.push_back(y ? std::optional<Eigen::Vector2d>(measured_[i] - *y) : std::nullopt);
  }
  return errors;
}

}  // namespace obscal
