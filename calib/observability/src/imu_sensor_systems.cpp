#include "obscal/observability/imu_sensor_systems.h"

#include <cmath>
#include <string>

#include "obscal/core/errors.h"
#include "obscal/core/skew.h"
#include "obscal/models/global_pose.h"
#include "obscal/models/global_position.h"
#include "obscal/models/relative_pose.h"
#include "obscal/observability/vins_system.h"
#include "obscal/stm/imu_state_transition.h"

namespace obscal {
namespace {

using Matrix6x15 = Eigen::Matrix<double, 6, 15>;

void checkSigma(double sigma, const char* what) {
  if (!std::isfinite(sigma) || sigma <= 0.0) {
    throw InvalidArgument(std::string(what) + " must be finite and > 0, got " + std::to_string(sigma));
  }
}

void validateImuWindow(const ImuSensorWindow& window, std::size_t minimum) {
  window.imu.validate();
  if (window.measurements.size() < minimum) {
    throw InvalidArgument("ImuSensorWindow: needs at least " + std::to_string(minimum) + " measurements, got " +
                          std::to_string(window.measurements.size()));
  }
  for (std::size_t i = 0; i < window.measurements.size(); ++i) {
    if (window.measurements[i] >= window.imu.states.size() ||
        (i > 0 && window.measurements[i] <= window.measurements[i - 1])) {
      throw InvalidArgument("ImuSensorWindow: measurement " + std::to_string(i) + " (state " +
                            std::to_string(window.measurements[i]) + ") is out of range or not increasing (" +
                            std::to_string(window.imu.states.size()) + " states)");
    }
  }
  for (const ImuState& x : window.imu.states) {
    if (!x.X_ab.matrix().allFinite() || !x.b_gyro.allFinite() || !x.b_accel.allFinite()) {
      throw InvalidArgument("ImuSensorWindow: a nominal state is not finite");
    }
  }
}

// The body pose error (phi; r) at state m from the IMU error at t_0: the (phi, r) rows of Phi(t_m, t_0).
Matrix6x15 poseRows(const ImuErrorMatrix& Phi) {
  Matrix6x15 J;
  J << Phi.middleRows<3>(ImuIndex::kPhi), Phi.middleRows<3>(ImuIndex::kPosition);
  return J;
}

// d(split perturbation)/d(position-additive perturbation) at position r: [[I, 0], [r^x, I]].
Matrix6d additiveToSplit(const Eigen::Vector3d& r) {
  Matrix6d S = Matrix6d::Identity();
  S.bottomLeftCorner<3, 3>() = skew(r);
  return S;
}

// The whitened rows of one pose of c (T_ac at state m, additive position error), on (IMU error, T_bc, tau).
struct PoseOfSensorRows {
  SE3 T_ac;
  Eigen::Matrix<double, 6, 22> J;  // columns as configuration F: (IMU 15 | dphi_c, dr_c | tau)
};

PoseOfSensorRows poseOfSensor(const ImuNominalTrajectory& imu, const std::vector<ImuErrorMatrix>& Phi, std::size_t m,
                              const SE3& T_bc) {
  const MotionSample s = imuStateAsMotion(imu, m);
  GlobalPoseJacobians J;
  PoseOfSensorRows out;
  out.T_ac = predictGlobalPose(s.T_ab, s.twist, 0.0, T_bc, &J);
  out.J << J.J_y_T_ab * poseRows(Phi[m]), J.J_y_T_bc, J.J_y_dt;
  return out;
}

std::vector<ParameterBlock> imuBlocks() {
  return {{"body_rotation", 0, 3, ParameterKind::kRotation, std::nullopt},
          {"body_velocity", 3, 3, ParameterKind::kVelocity, std::nullopt},
          {"body_position", 6, 3, ParameterKind::kPosition, std::nullopt},
          {"gyro_bias", 9, 3, ParameterKind::kAngularRate, std::nullopt},
          {"accel_bias", 12, 3, ParameterKind::kAcceleration, std::nullopt}};
}

}  // namespace

Eigen::Matrix<double, 3, 2> gravityTiltAxes(const Eigen::Vector3d& g_a) {
  if (!g_a.allFinite() || g_a.norm() == 0.0) throw InvalidArgument("gravityTiltAxes: gravity is zero or not finite");
  const Eigen::Vector3d n = g_a.normalized();
  Eigen::Index k = 0;
  n.cwiseAbs().minCoeff(&k);  // the world axis least aligned with gravity
  Eigen::Matrix<double, 3, 2> E;
  E.col(0) = n.cross(Eigen::Vector3d::Unit(k)).normalized();
  E.col(1) = n.cross(E.col(0));
  return E;
}

ImuSensorWindow atWindowOrigin(const ImuSensorWindow& window) {
  ImuSensorWindow out = window;
  const Eigen::Vector3d r0 = window.imu.states.front().r_ba_a();
  for (ImuState& x : out.imu.states) x.X_ab = SE23(x.C_ab(), x.v_ba_a(), x.r_ba_a() - r0);
  return out;
}

ObservabilitySystem buildImuPoseSystem(const ImuSensorWindow& input, const SE3& T_bc, const GlobalPoseNoise& noise) {
  validateImuWindow(input, 1);
  checkSigma(noise.rotation_rad, "GlobalPoseNoise::rotation_rad");
  checkSigma(noise.position_m, "GlobalPoseNoise::position_m");
  const ImuSensorWindow window = atWindowOrigin(input);
  const std::vector<ImuErrorMatrix> Phi = imuStateTransitions(window.imu);
  const Eigen::Vector3d& g = window.imu.g_a;
  // dg = (E dtheta) x g = -g^x E dtheta.
  const Eigen::Matrix<double, 3, 2> dg_dtheta = -skew(g) * gravityTiltAxes(g);
  using Col = ImuSensorColumns;

  ObservabilitySystem system;
  const Eigen::Index n = static_cast<Eigen::Index>(window.measurements.size());
  system.matrix = Eigen::MatrixXd::Zero(6 * n, Col::kPoseCount);
  system.row_sigma.resize(6 * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::size_t m = window.measurements[static_cast<std::size_t>(i)];
    const MotionSample s = imuStateAsMotion(window.imu, m);
    GlobalPoseJacobians J;
    predictGlobalPose(s.T_ab, s.twist, 0.0, T_bc, &J);
    const double T = toSeconds(window.imu.t_ns[m] - window.imu.t_ns.front());
    Eigen::Matrix<double, 6, 2> pose_dtheta = Eigen::Matrix<double, 6, 2>::Zero();
    pose_dtheta.bottomRows<3>() = 0.5 * T * T * dg_dtheta;  // r(t) gains T^2/2 dg, phi nothing (D86)
    // docs/derivations.md (D86): M_m = [J_y_T_ab J6(Phi_m), J_y_T_ab dpose_dtheta, J_y_T_bc, J_y_dt].
    system.matrix.block<6, 15>(6 * i, Col::kImu) = J.J_y_T_ab * poseRows(Phi[m]);
    system.matrix.block<6, 2>(6 * i, Col::kPoseGravityTilt) = J.J_y_T_ab * pose_dtheta;
    system.matrix.block<6, 6>(6 * i, Col::kPoseExtrinsicRotation) = J.J_y_T_bc;
    system.matrix.block<6, 1>(6 * i, Col::kPoseTimeOffset) = J.J_y_dt;
    system.row_sigma.segment<3>(6 * i).setConstant(noise.rotation_rad);
    system.row_sigma.segment<3>(6 * i + 3).setConstant(noise.position_m);
  }
  system.blocks = imuBlocks();
  system.blocks.push_back({"gravity_tilt", Col::kPoseGravityTilt, 2, ParameterKind::kRotation, std::nullopt});
  system.blocks.push_back({"extrinsic_rotation", Col::kPoseExtrinsicRotation, 3, ParameterKind::kRotation,
                           CalibrationBlock::kExtrinsicRotation});
  system.blocks.push_back({"extrinsic_translation", Col::kPoseExtrinsicTranslation, 3, ParameterKind::kPosition,
                           CalibrationBlock::kExtrinsicTranslation});
  system.blocks.push_back({"time_offset", Col::kPoseTimeOffset, 1, ParameterKind::kTime, CalibrationBlock::kTimeOffset});
  system.validate();
  return system;
}

ObservabilitySystem buildImuPositionSystem(const ImuSensorWindow& input, const Eigen::Vector3d& r_cb_b,
                                           double position_sigma_m) {
  validateImuWindow(input, 1);
  checkSigma(position_sigma_m, "global position sigma");
  if (!r_cb_b.allFinite()) throw InvalidArgument("buildImuPositionSystem: the lever arm is not finite");
  const ImuSensorWindow window = atWindowOrigin(input);
  const std::vector<ImuErrorMatrix> Phi = imuStateTransitions(window.imu);
  using Col = ImuSensorColumns;

  ObservabilitySystem system;
  const Eigen::Index n = static_cast<Eigen::Index>(window.measurements.size());
  system.matrix = Eigen::MatrixXd::Zero(3 * n, Col::kPositionCount);
  system.row_sigma = Eigen::VectorXd::Constant(3 * n, position_sigma_m);
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::size_t m = window.measurements[static_cast<std::size_t>(i)];
    const MotionSample s = imuStateAsMotion(window.imu, m);
    GlobalPositionJacobians J;
    predictGlobalPosition(s.T_ab, s.twist, 0.0, r_cb_b, &J);
    // docs/derivations.md (D87): M_m = [J_y_T_ab J6(Phi_m), J_y_r_cb_b, J_y_dt].
    system.matrix.block<3, 15>(3 * i, Col::kImu) = J.J_y_T_ab * poseRows(Phi[m]);
    system.matrix.block<3, 3>(3 * i, Col::kPositionLeverArm) = J.J_y_r_cb_b;
    system.matrix.block<3, 1>(3 * i, Col::kPositionTimeOffset) = J.J_y_dt;
  }
  system.blocks = imuBlocks();
  system.blocks.push_back({"extrinsic_translation", Col::kPositionLeverArm, 3, ParameterKind::kPosition,
                           CalibrationBlock::kExtrinsicTranslation});
  system.blocks.push_back(
      {"time_offset", Col::kPositionTimeOffset, 1, ParameterKind::kTime, CalibrationBlock::kTimeOffset});
  system.validate();
  return system;
}

ObservabilitySystem buildImuOdometrySystem(const ImuSensorWindow& input, const SE3& T_bc,
                                           const PoseIncrementNoise& noise) {
  validateImuWindow(input, 2);
  checkSigma(noise.rotation_rad, "PoseIncrementNoise::rotation_rad");
  checkSigma(noise.translation_m, "PoseIncrementNoise::translation_m");
  const ImuSensorWindow window = atWindowOrigin(input);
  const std::vector<ImuErrorMatrix> Phi = imuStateTransitions(window.imu);
  using Col = ImuSensorColumns;

  ObservabilitySystem system;
  const Eigen::Index n = static_cast<Eigen::Index>(window.measurements.size()) - 1;
  system.matrix.resize(6 * n, Col::kOdometryCount);
  system.row_sigma.resize(6 * n);
  PoseOfSensorRows here = poseOfSensor(window.imu, Phi, window.measurements.front(), T_bc);
  for (Eigen::Index i = 0; i < n; ++i) {
    const PoseOfSensorRows next =
        poseOfSensor(window.imu, Phi, window.measurements[static_cast<std::size_t>(i) + 1], T_bc);
    RelativePoseJacobians R;
    predictRelativePose(here.T_ac, next.T_ac, &R);
    // docs/derivations.md (D88): y = T_ac,i^-1 T_ac,j, the split perturbation of each end is
    // S(r_ac) times its position-additive one (predictGlobalPose's error).
    system.matrix.middleRows<6>(6 * i) = R.J_y_T_i * additiveToSplit(here.T_ac.translation()) * here.J +
                                         R.J_y_T_j * additiveToSplit(next.T_ac.translation()) * next.J;
    system.row_sigma.segment<3>(6 * i).setConstant(noise.rotation_rad);
    system.row_sigma.segment<3>(6 * i + 3).setConstant(noise.translation_m);
    here = next;
  }
  system.blocks = imuBlocks();
  system.blocks.push_back({"extrinsic_rotation", Col::kOdometryExtrinsicRotation, 3, ParameterKind::kRotation,
                           CalibrationBlock::kExtrinsicRotation});
  system.blocks.push_back({"extrinsic_translation", Col::kOdometryExtrinsicTranslation, 3, ParameterKind::kPosition,
                           CalibrationBlock::kExtrinsicTranslation});
  system.blocks.push_back(
      {"time_offset", Col::kOdometryTimeOffset, 1, ParameterKind::kTime, CalibrationBlock::kTimeOffset});
  system.validate();
  return system;
}

ImuSensorWindow imuSensorWindowFromPoses(const std::vector<MotionSample>& window) {
  ImuSensorWindow out;
  out.imu = imuTrajectoryFromPoses(window);
  for (std::size_t k = 0; k < out.imu.states.size(); ++k) out.measurements.push_back(k);
  return out;
}

std::vector<MotionSample> measurementsAsMotion(const ImuSensorWindow& window) {
  std::vector<MotionSample> out;
  for (std::size_t m : window.measurements) out.push_back(imuStateAsMotion(window.imu, m));
  return out;
}

}  // namespace obscal
