#include "obscal/observability/pose_sensor_systems.h"

#include <cmath>
#include <functional>
#include <string>
#include <utility>

#include <Eigen/QR>

#include "obscal/core/errors.h"
#include "obscal/core/schur_complement.h"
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

// The whitened global rows of one sample: on its position-additive body pose error eps_k (6 columns)
// and on the calibration.
struct SampleRows {
  Eigen::MatrixXd body;
  Eigen::MatrixXd calibration;
};

// S = d(split perturbation)/d(eps) = [[I, 0], [r^x, I]] at a pose with position r: (Exp(dphi) C, r + dr_eps)
// is the split (Exp(dphi) C, dr_split + Exp(dphi) r) with dr_split = dr_eps - dphi x r = dr_eps + r^x dphi.
Matrix6d positionAdditiveToSplit(const Eigen::Vector3d& r) {
  Matrix6d S = Matrix6d::Identity();
  S.bottomLeftCorner<3, 3>() = SO3::hat(r);
  return S;
}

// Householder QR: an upper-trapezoidal matrix with the same Gram matrix (at most cols rows).
Eigen::MatrixXd compress(const Eigen::MatrixXd& M) {
  if (M.rows() <= M.cols()) return M;
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(M);
  return qr.matrixQR().topRows(M.cols()).triangularView<Eigen::Upper>();
}

constexpr double kSecondsPerMinute = 60.0;

// The marginal square-root information of (eps_0, calibration) of the chain of samples (header,
// D76): global rows per sample, odometry increment rows between neighbours, the errors eps_1..eps_n-1
// eliminated one by one. R's columns while running: (eps_0 | eps_k | calibration | scale), the
// scale's two columns (a, b) only when odometry.scale_estimated: the increment's translation rows
// on them are r_m and tau r_m (D33), r_m = C_k^T (r_k+1 - r_k), tau its mid time in minutes since
// the first sample; they are eliminated at the end, with the calibrator's prior on them.
// rowsAt(k) gives sample k's rows, built as the elimination reaches them: memory O(1) in the window.
Eigen::MatrixXd eliminateBodyChain(const std::vector<MotionSample>& window,
                                   const std::function<SampleRows(std::size_t)>& rowsAt, const OdometryNoise& odometry,
                                   const Eigen::Vector3d& origin_a) {
  SampleRows next = rowsAt(0);
  const Eigen::Index nc = next.calibration.cols();
  const Eigen::Index ns = odometry.scale_estimated ? 2 : 0;
  const Eigen::Index cols = 12 + nc + ns;
  Eigen::MatrixXd R(0, cols);
  for (std::size_t k = 0; k + 1 < window.size(); ++k) {
    const SampleRows here = std::move(next);
    next = rowsAt(k + 1);
    const double dt = toSeconds(window[k + 1].t_ns - window[k].t_ns);
    Vector6d w;
    w << Eigen::Vector3d::Constant(1.0 / (odometry.rotation_rad_per_sqrt_s * std::sqrt(dt))),
        Eigen::Vector3d::Constant(1.0 / (odometry.translation_m_per_sqrt_s * std::sqrt(dt)));
    const SE3 T_k = relativeToWindowOrigin(window[k], origin_a);
    const SE3 T_k1 = relativeToWindowOrigin(window[k + 1], origin_a);
    const IncrementJacobians J = odometryIncrementJacobians(T_k, T_k1);
    // Columns of this step: (eps_k | eps_0, eps_k+1, calibration, scale); at k = 0, eps_k is eps_0 itself.
    const Eigen::Index mg = here.body.rows();
    const Eigen::Index prior_rows = k == 0 ? mg : R.rows();
    Eigen::MatrixXd stack = Eigen::MatrixXd::Zero(prior_rows + 6 + next.body.rows(), 6 + cols);
    if (k == 0) {
      stack.block(0, 0, mg, 6) = here.body;
      stack.block(0, 18, mg, nc) = here.calibration;
    } else {
      stack.block(0, 0, prior_rows, 6) = R.middleCols(6, 6);
      stack.block(0, 6, prior_rows, 6) = R.leftCols(6);
      stack.block(0, 18, prior_rows, nc + ns) = R.rightCols(nc + ns);
    }
    stack.block<6, 6>(prior_rows, 0) = w.asDiagonal() * J.J_e_eps_k;
    stack.block<6, 6>(prior_rows, 12) = w.asDiagonal() * J.J_e_eps_k1;
    if (ns > 0) {
      const Eigen::Vector3d r_m = T_k.rotation().matrix().transpose() * (T_k1.translation() - T_k.translation());
      const double tau_min =
          toSeconds((window[k].t_ns + window[k + 1].t_ns) / 2 - window.front().t_ns) / kSecondsPerMinute;
      stack.block<3, 1>(prior_rows + 3, 18 + nc) = w.tail<3>().asDiagonal() * r_m;
      stack.block<3, 1>(prior_rows + 3, 19 + nc) = tau_min * (w.tail<3>().asDiagonal() * r_m);
    }
    stack.block(prior_rows + 6, 12, next.body.rows(), 6) = next.body;
    stack.block(prior_rows + 6, 18, next.body.rows(), nc) = next.calibration;
    if (k == 0) {
      // eps_k is eps_0: fold its columns into eps_0's, nothing to eliminate yet.
      Eigen::MatrixXd folded = stack.rightCols(cols);
      folded.leftCols(6) += stack.leftCols(6);
      R = compress(folded);
    } else {
      // eps_k's block always has full rank (the increment rows), so no level is needed.
      R = compress(schurComplementSqrt(stack.leftCols(6), stack.rightCols(cols), 0.0));
    }
  }
  // Eliminate the last sample's error: the columns (eps_n-1 | eps_0, calibration, scale).
  Eigen::MatrixXd kept(R.rows(), 6 + nc + ns);
  kept << R.leftCols(6), R.rightCols(nc + ns);
  Eigen::MatrixXd reduced = compress(schurComplementSqrt(R.middleCols(6, 6), kept, 0.0));
  if (ns == 0) return reduced;
  // Then the scale, under its prior (which keeps its block regular without translation).
  Eigen::MatrixXd with_prior = Eigen::MatrixXd::Zero(reduced.rows() + 2, reduced.cols());
  with_prior.topRows(reduced.rows()) = reduced;
  with_prior(reduced.rows(), 6 + nc) = 1.0 / OdometryScalePrior::kErrorSigma;
  with_prior(reduced.rows() + 1, 7 + nc) = 1.0 / OdometryScalePrior::kDriftSigmaPerMin;
  return compress(schurComplementSqrt(with_prior.rightCols(2), with_prior.leftCols(6 + nc), 0.0));
}

std::vector<ParameterBlock> bodyPoseBlocks() {
  return {{"body_rotation", 0, 3, ParameterKind::kRotation, std::nullopt},
          {"body_position", 3, 3, ParameterKind::kPosition, std::nullopt}};
}

}  // namespace

void OdometryNoise::validate() const {
  const bool zero = rotation_rad_per_sqrt_s == 0.0 && translation_m_per_sqrt_s == 0.0;
  const bool positive = std::isfinite(rotation_rad_per_sqrt_s) && std::isfinite(translation_m_per_sqrt_s) &&
                        rotation_rad_per_sqrt_s > 0.0 && translation_m_per_sqrt_s > 0.0;
  if (!zero && !positive) {
    throw InvalidArgument("OdometryNoise: the rotation and translation random walks must both be 0 (exact odometry) "
                          "or both finite and > 0, got " + std::to_string(rotation_rad_per_sqrt_s) + " rad/sqrt(s), " +
                          std::to_string(translation_m_per_sqrt_s) + " m/sqrt(s)");
  }
}

IncrementJacobians odometryIncrementJacobians(const SE3& T_ab_k, const SE3& T_ab_k1) {
  // e = -(Ad(T_k^-1)) (delta_k+1 - delta_k) to first order (relative_pose.h: J_e_pred = -I at e = 0,
  // J_y_T_j = -J_y_T_i = Ad(T_k^-1)), delta = S eps; Ad(T_k^-1) S(r_k) = blockdiag(C_k^T, C_k^T).
  const Eigen::Matrix3d Ct = T_ab_k.rotation().matrix().transpose();
  IncrementJacobians J;
  J.J_e_eps_k.setZero();
  J.J_e_eps_k.topLeftCorner<3, 3>() = Ct;
  J.J_e_eps_k.bottomRightCorner<3, 3>() = Ct;
  J.J_e_eps_k1 = -J.J_e_eps_k * positionAdditiveToSplit(T_ab_k1.translation() - T_ab_k.translation());
  return J;
}

ObservabilitySystem buildGlobalPoseSystem(const std::vector<MotionSample>& window, const SE3& T_bc, double tau_bc_s,
                                          const GlobalPoseNoise& noise, const OdometryNoise& odometry) {
  validateWindow(window);
  checkSigma(noise.rotation_rad, "GlobalPoseNoise::rotation_rad");
  checkSigma(noise.position_m, "GlobalPoseNoise::position_m");
  odometry.validate();
  if (!std::isfinite(tau_bc_s)) throw InvalidArgument("buildGlobalPoseSystem: tau_bc is not finite");

  ObservabilitySystem system;
  const Eigen::Index n = static_cast<Eigen::Index>(window.size());
  const Eigen::Vector3d origin_a = window.front().T_ab.translation();
  if (odometry.modelled()) {
    Vector6d whitening;
    whitening << Eigen::Vector3d::Constant(1.0 / noise.rotation_rad), Eigen::Vector3d::Constant(1.0 / noise.position_m);
    const auto rowsAt = [&](std::size_t k) {
      GlobalPoseJacobians J;
      const SE3 T_ab = relativeToWindowOrigin(window[k], origin_a);
      predictGlobalPose(T_ab, window[k].twist, tau_bc_s, T_bc, &J);
      SampleRows r{whitening.asDiagonal() * J.J_y_T_ab * positionAdditiveToSplit(T_ab.translation()),
                   Eigen::MatrixXd(6, 7)};
      r.calibration << whitening.asDiagonal() * J.J_y_T_bc, whitening.asDiagonal() * J.J_y_dt;
      return r;
    };
    system.matrix = eliminateBodyChain(window, rowsAt, odometry, origin_a);
    system.row_sigma = Eigen::VectorXd::Ones(system.matrix.rows());
  } else {
    system.matrix.resize(6 * n, 13);
    system.row_sigma.resize(6 * n);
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
                                              double tau_bc_s, double position_sigma_m,
                                              const OdometryNoise& odometry) {
  validateWindow(window);
  checkSigma(position_sigma_m, "global position sigma");
  odometry.validate();
  if (!std::isfinite(tau_bc_s) || !r_cb_b.allFinite()) {
    throw InvalidArgument("buildGlobalPositionSystem: lever arm or tau_bc is not finite");
  }

  ObservabilitySystem system;
  const Eigen::Index n = static_cast<Eigen::Index>(window.size());
  const Eigen::Vector3d origin_a = window.front().T_ab.translation();
  if (odometry.modelled()) {
    const auto rowsAt = [&](std::size_t k) {
      GlobalPositionJacobians J;
      const SE3 T_ab = relativeToWindowOrigin(window[k], origin_a);
      predictGlobalPosition(T_ab, window[k].twist, tau_bc_s, r_cb_b, &J);
      SampleRows r{J.J_y_T_ab * positionAdditiveToSplit(T_ab.translation()) / position_sigma_m, Eigen::MatrixXd(3, 4)};
      r.calibration << J.J_y_r_cb_b / position_sigma_m, J.J_y_dt / position_sigma_m;
      return r;
    };
    system.matrix = eliminateBodyChain(window, rowsAt, odometry, origin_a);
    system.row_sigma = Eigen::VectorXd::Ones(system.matrix.rows());
  } else {
    system.matrix.resize(3 * n, 10);
    system.row_sigma = Eigen::VectorXd::Constant(3 * n, position_sigma_m);
    for (Eigen::Index k = 0; k < n; ++k) {
      GlobalPositionJacobians J;
      predictGlobalPosition(relativeToWindowOrigin(window[k], origin_a), window[k].twist, tau_bc_s, r_cb_b, &J);
      // M_k = C_k (docs/derivations.md (D47), configuration B): the position rows, lever arm instead of
      // the full extrinsic.
      system.matrix.block<3, 6>(3 * k, 0) = J.J_y_T_ab;
      system.matrix.block<3, 3>(3 * k, 6) = J.J_y_r_cb_b;
      system.matrix.block<3, 1>(3 * k, 9) = J.J_y_dt;
    }
  }
  system.blocks = bodyPoseBlocks();
  system.blocks.push_back(
      {"extrinsic_translation", 6, 3, ParameterKind::kPosition, CalibrationBlock::kExtrinsicTranslation});
  system.blocks.push_back({"time_offset", 9, 1, ParameterKind::kTime, CalibrationBlock::kTimeOffset});
  system.validate();
  return system;
}

}  // namespace obscal
