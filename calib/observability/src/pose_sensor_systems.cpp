#include "obscal/observability/pose_sensor_systems.h"

#include <cmath>
#include <string>

#include "obscal/core/errors.h"
#include "obscal/models/global_pose.h"
#include "obscal/models/global_position.h"

namespace obscal {
namespace {

void checkSigma(double sigma, const char* what) {
  if (!std::isfinite(sigma) || sigma <= 0.0) {
    throw InvalidArgument(std::string(what) + " must be finite and > 0, got " + std::to_string(sigma));
  }
}

// The body pose relative to a world frame translated to the window's first position (see header).
SE3 relativeToWindowOrigin(const MotionSample& sample, const Eigen::Vector3d& origin_a) {
  return SE3(sample.T_ab.rotation(), sample.T_ab.translation() - origin_a);
}

std::vector<ParameterBlock> bodyPoseBlocks() {
  return {{"body_rotation", 0, 3, ParameterKind::kRotation, std::nullopt},
          {"body_position", 3, 3, ParameterKind::kPosition, std::nullopt}};
}

}  // namespace

ObservabilitySystem buildGlobalPoseSystem(const std::vector<MotionSample>& window, const SE3& T_bc, double tau_bc_s,
                                          const GlobalPoseNoise& noise) {
  validateWindow(window);
  checkSigma(noise.rotation_rad, "GlobalPoseNoise::rotation_rad");
  checkSigma(noise.position_m, "GlobalPoseNoise::position_m");
  if (!std::isfinite(tau_bc_s)) throw InvalidArgument("buildGlobalPoseSystem: tau_bc is not finite");

  ObservabilitySystem system;
  const Eigen::Index n = static_cast<Eigen::Index>(window.size());
  system.matrix.resize(6 * n, 13);
  system.row_sigma.resize(6 * n);
  const Eigen::Vector3d origin_a = window.front().T_ab.translation();
  for (Eigen::Index k = 0; k < n; ++k) {
    GlobalPoseJacobians J;
    predictGlobalPose(relativeToWindowOrigin(window[k], origin_a), window[k].twist, tau_bc_s, T_bc, &J);
    // M_k = C_k Phi(t_k, t_0) with Phi = I (docs/derivations.md (D47), configuration A).
    system.matrix.block<6, 6>(6 * k, 0) = J.J_y_T_ab;
    system.matrix.block<6, 6>(6 * k, 6) = J.J_y_T_bc;
    system.matrix.block<6, 1>(6 * k, 12) = J.J_y_dt;
    system.row_sigma.segment<3>(6 * k).setConstant(noise.rotation_rad);
    system.row_sigma.segment<3>(6 * k + 3).setConstant(noise.position_m);
  }
  system.blocks = bodyPoseBlocks();
  system.blocks.push_back({"extrinsic_rotation", 6, 3, ParameterKind::kRotation, CalibrationBlock::kExtrinsicRotation});
  system.blocks.push_back(
      {"extrinsic_translation", 9, 3, ParameterKind::kPosition, CalibrationBlock::kExtrinsicTranslation});
  system.blocks.push_back({"time_offset", 12, 1, ParameterKind::kTime, CalibrationBlock::kTimeOffset});
  system.validate();
  return system;
}

ObservabilitySystem buildGlobalPositionSystem(const std::vector<MotionSample>& window, const Eigen::Vector3d& r_cb_b,
                                              double tau_bc_s, double position_sigma_m) {
  validateWindow(window);
  checkSigma(position_sigma_m, "global position sigma");
  if (!std::isfinite(tau_bc_s) || !r_cb_b.allFinite()) {
    throw InvalidArgument("buildGlobalPositionSystem: lever arm or tau_bc is not finite");
  }

  ObservabilitySystem system;
  const Eigen::Index n = static_cast<Eigen::Index>(window.size());
  system.matrix.resize(3 * n, 10);
  system.row_sigma = Eigen::VectorXd::Constant(3 * n, position_sigma_m);
  const Eigen::Vector3d origin_a = window.front().T_ab.translation();
  for (Eigen::Index k = 0; k < n; ++k) {
    GlobalPositionJacobians J;
    predictGlobalPosition(relativeToWindowOrigin(window[k], origin_a), window[k].twist, tau_bc_s, r_cb_b, &J);
    // M_k = C_k (docs/derivations.md (D47), configuration B): the position rows, lever arm instead of
    // the full extrinsic.
    system.matrix.block<3, 6>(3 * k, 0) = J.J_y_T_ab;
    system.matrix.block<3, 3>(3 * k, 6) = J.J_y_r_cb_b;
    system.matrix.block<3, 1>(3 * k, 9) = J.J_y_dt;
  }
  system.blocks = bodyPoseBlocks();
  system.blocks.push_back(
      {"extrinsic_translation", 6, 3, ParameterKind::kPosition, CalibrationBlock::kExtrinsicTranslation});
  system.blocks.push_back({"time_offset", 9, 1, ParameterKind::kTime, CalibrationBlock::kTimeOffset});
  system.validate();
  return system;
}

}  // namespace obscal
