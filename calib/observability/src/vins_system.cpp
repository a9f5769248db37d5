#include "obscal/observability/vins_system.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/LU>

#include "obscal/core/errors.h"
#include "obscal/models/camera_projection.h"
#include "obscal/stm/imu_state_transition.h"

namespace obscal {

void VinsCamera::validate() const {
  if (!std::isfinite(focal_px) || focal_px <= 0.0 || !std::isfinite(pixel_sigma) || pixel_sigma <= 0.0) {
    throw InvalidArgument("VinsCamera: focal_px and pixel_sigma must be finite and > 0");
  }
}

ObservabilitySystem buildVinsSystem(const VinsScene& scene, const SE3& T_bc, const VinsCamera& camera,
                                    std::vector<std::size_t>* used_landmarks) {
  scene.imu.validate();
  camera.validate();
  if (scene.landmarks_a.empty()) throw InvalidArgument("buildVinsSystem: no landmarks");
  for (std::size_t f : scene.frames) {
    if (f >= scene.imu.states.size()) {
      throw InvalidArgument("buildVinsSystem: frame index " + std::to_string(f) + " beyond the " +
                            std::to_string(scene.imu.states.size()) + " nominal states");
    }
  }
  const std::vector<ImuErrorMatrix> Phi = imuStateTransitions(scene.imu);

  struct Observation {
    std::size_t landmark;
    CameraJacobians J;
    Eigen::Matrix<double, 6, 15> J_T_ab_x0;
  };
  std::vector<Observation> observations;
  std::vector<int> views(scene.landmarks_a.size(), 0);
  for (std::size_t f : scene.frames) {
    const MotionSample pose = imuStateAsMotion(scene.imu, f);
    // Body pose error at frame f from the initial IMU error: the (phi, r) rows of Phi(t_f, t_0).
    Eigen::Matrix<double, 6, 15> J_T_ab_x0;
    J_T_ab_x0 << Phi[f].middleRows<3>(0), Phi[f].middleRows<3>(6);
    for (std::size_t j = 0; j < scene.landmarks_a.size(); ++j) {
      Observation o{j, CameraJacobians(), J_T_ab_x0};
      if (!predictNormalizedProjection(pose.T_ab, pose.twist, 0.0, T_bc, scene.landmarks_a[j], &o.J)) continue;
      observations.push_back(o);
      ++views[j];
    }
  }
  // A landmark seen from fewer than two frames has no depth: keeping it would only add null
  // directions of its own.
  std::vector<int> column_of(scene.landmarks_a.size(), -1);
  std::vector<std::size_t> used;
  for (std::size_t j = 0; j < scene.landmarks_a.size(); ++j) {
    if (views[j] < 2) continue;
    column_of[j] = VinsColumns::kLandmarks + 3 * static_cast<int>(used.size());
    used.push_back(j);
  }
  if (used.empty()) throw InvalidArgument("buildVinsSystem: no landmark is seen from two frames");
  const std::size_t L = used.size();
  const int cols = VinsColumns::count(L);

  std::vector<Eigen::Matrix<double, 2, Eigen::Dynamic>> rows;
  Eigen::Matrix<double, 2, Eigen::Dynamic> row(2, cols);
  for (const Observation& o : observations) {
    if (column_of[o.landmark] < 0) continue;
    row.setZero();
    row.middleCols<15>(VinsColumns::kImu) = o.J.J_y_T_ab * o.J_T_ab_x0;  // docs/derivations.md (D47), configuration C
    row.middleCols<3>(column_of[o.landmark]) = o.J.J_y_l_a;
    row.middleCols<6>(VinsColumns::extrinsicRotation(L)) = o.J.J_y_T_bc;
    row.col(VinsColumns::timeOffset(L)) = o.J.J_y_dt;
    rows.push_back(row);
  }
  if (used_landmarks) *used_landmarks = used;

  ObservabilitySystem system;
  system.matrix.resize(2 * static_cast<Eigen::Index>(rows.size()), cols);
  for (std::size_t i = 0; i < rows.size(); ++i) system.matrix.middleRows<2>(2 * static_cast<Eigen::Index>(i)) = rows[i];
  system.row_sigma = Eigen::VectorXd::Constant(system.matrix.rows(), camera.pixel_sigma / camera.focal_px);
  system.blocks = {{"body_rotation", 0, 3, ParameterKind::kRotation, std::nullopt},
                   {"body_velocity", 3, 3, ParameterKind::kVelocity, std::nullopt},
                   {"body_position", 6, 3, ParameterKind::kPosition, std::nullopt},
                   {"gyro_bias", 9, 3, ParameterKind::kAngularRate, std::nullopt},
                   {"accel_bias", 12, 3, ParameterKind::kAcceleration, std::nullopt},
                   {"landmarks", VinsColumns::kLandmarks, 3 * static_cast<int>(L), ParameterKind::kPosition, std::nullopt},
                   {"extrinsic_rotation", VinsColumns::extrinsicRotation(L), 3, ParameterKind::kRotation,
                    CalibrationBlock::kExtrinsicRotation},
                   {"extrinsic_translation", VinsColumns::extrinsicTranslation(L), 3, ParameterKind::kPosition,
                    CalibrationBlock::kExtrinsicTranslation},
                   {"time_offset", VinsColumns::timeOffset(L), 1, ParameterKind::kTime, CalibrationBlock::kTimeOffset}};
  system.validate();
  return system;
}

VinsScene vinsSceneFromPoses(const std::vector<MotionSample>& window, const VinsSceneOptions& options) {
  validateWindow(window);
  if (options.landmark_count < 1 || options.frame_stride < 1 || !std::isfinite(options.margin_m) ||
      options.margin_m <= 0.0) {
    throw InvalidArgument("VinsSceneOptions: landmark_count and frame_stride must be >= 1, margin_m > 0");
  }
  VinsScene scene;
  scene.imu = imuTrajectoryFromPoses(window);
  const ImuNominalTrajectory& imu = scene.imu;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const ImuState& x : imu.states) centre += x.r_ba_a() / static_cast<double>(imu.states.size());
  double radius = 0.0;
  for (const ImuState& x : imu.states) radius = std::max(radius, (x.r_ba_a() - centre).norm());
  radius += options.margin_m;
  const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < options.landmark_count; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / options.landmark_count;
    const double rho = std::sqrt(1.0 - z * z);
    scene.landmarks_a.push_back(centre + radius * Eigen::Vector3d(rho * std::cos(golden * i), rho * std::sin(golden * i), z));
  }
  for (std::size_t k = 0; k < window.size(); k += static_cast<std::size_t>(options.frame_stride)) scene.frames.push_back(k);
  return scene;
}

ImuNominalTrajectory imuTrajectoryFromPoses(const std::vector<MotionSample>& window) {
  validateWindow(window);
  ImuNominalTrajectory imu;
  const Eigen::Vector3d r0 = window.front().T_ab.translation();
  for (const MotionSample& s : window) {
    ImuState x;
    x.X_ab = SE23(s.T_ab.rotation(), s.v_ba_a(), s.T_ab.translation() - r0);
    imu.t_ns.push_back(s.t_ns);
    imu.states.push_back(x);
  }
  for (std::size_t k = 0; k + 1 < window.size(); ++k) {
    const double h = imu.intervalDuration(k);
    const SO3& C = imu.states[k].C_ab();
    ImuSample u;
    u.gyro = (C.inverse() * imu.states[k + 1].C_ab()).Log() / h;
    // ZOH velocity update v+ = v + g h + C h J_l(omega h) a (imu_kinematics.h), solved for a.
    const Eigen::Vector3d dv = imu.states[k + 1].v_ba_a() - imu.states[k].v_ba_a() - imu.g_a * h;
    u.accel = (C.matrix() * h * SO3::leftJacobian(u.gyro * h)).lu().solve(dv);
    imu.samples.push_back(u);
  }
  return imu;
}

MotionSample imuStateAsMotion(const ImuNominalTrajectory& imu, std::size_t k) {
  const ImuState& x = imu.states[k];
  // The input over [t_k, t_k+1) drives state k; the last state takes the last input.
  const ImuSample& u = imu.samples[std::min(k, imu.samples.size() - 1)];
  MotionSample s;
  s.t_ns = imu.t_ns[k];
  s.T_ab = SE3(x.C_ab(), x.r_ba_a());
  s.twist.omega_ba_b = u.gyro - x.b_gyro;
  s.twist.v_ba_b = x.C_ab().matrix().transpose() * x.v_ba_a();
  return s;
}

std::vector<MotionSample> framesAsMotion(const VinsScene& scene) {
  std::vector<MotionSample> out;
  for (std::size_t f : scene.frames) out.push_back(imuStateAsMotion(scene.imu, f));
  return out;
}

}  // namespace obscal
