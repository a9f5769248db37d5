// Synthetic views of a calibration target for the camera tests: the cameras (EuRoC's radtan cam0,
// its undistorted twin, a TUM-VI-like fisheye), an AprilGrid, camera poses looking at the target,
// and the target's corners projected from a pose with Gaussian pixel noise of a given covariance.
//
// Frames as target_corners_cost.h: the target frame t (= the world a), the camera c. The target's
// printed face looks along -z of t (calibration_target.h), so a camera with C_tc = I sits at
// negative z and sees the target straight ahead.
#pragma once

#include <random>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "obscal/core/se3.h"
#include "obscal/core/so3.h"
#include "obscal/models/calibration_target.h"
#include "obscal/models/corner_observation.h"
#include "obscal/models/pinhole_camera.h"

namespace obscal::test {

// cam0 of /work/shared/data/kalibr_configs/euroc_kalibr_imucam_chain.yaml, with and without its
// radtan distortion, and a TUM-VI-like equidistant camera.
inline std::vector<PinholeCamera> targetTestCameras() {
  const std::vector<double> euroc{458.654, 457.296, 367.215, 248.375};
  return {PinholeCamera(DistortionModel::kNone, euroc, {}),
          PinholeCamera(DistortionModel::kRadTan, euroc, {-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05}),
          PinholeCamera(DistortionModel::kEquidistant, {190.978, 190.973, 254.932, 256.897},
                        {0.0034824, 0.00071503, -0.0020532, 0.00020294})};
}

// tag_cols x tag_rows tags of 8.8 cm with 30 % gaps (Kalibr's example AprilGrid has 6 x 6).
inline CalibrationTarget testAprilGrid(int tag_cols, int tag_rows) {
  return CalibrationTarget::aprilGrid({tag_cols, tag_rows, 0.088, 0.3});
}

inline Eigen::Vector3d targetCentre(const CalibrationTarget& target) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : target.corners()) sum += p;
  return sum / target.cornerCount();
}

// The camera pose T_tc whose optical axis passes through the target's centre at `distance_m`, turned
// by `tilt` (rotation vector, rad) away from the frontal view C_tc = I.
inline SE3 cameraLookingAtTarget(const CalibrationTarget& target, double distance_m, const Eigen::Vector3d& tilt) {
  const SO3 C_tc = SO3::Exp(tilt);
  return SE3(C_tc, targetCentre(target) - distance_m * C_tc.matrix().col(2));
}

// Every corner that projects from T_tc, at its exact pixel.
inline std::vector<CornerObservation> observeTarget(const PinholeCamera& camera, const CalibrationTarget& target,
                                                    const SE3& T_tc) {
  const SE3 T_ct = T_tc.inverse();
  std::vector<CornerObservation> out;
  for (int id = 0; id < target.cornerCount(); ++id) {
    const auto pixel = camera.project(T_ct.act(target.corner(id)));
    if (pixel) out.push_back({id, *pixel});
  }
  return out;
}

// The same with pixel noise n = L z (L L^T = pixel_covariance, z ~ N(0, I)).
inline std::vector<CornerObservation> observeTarget(const PinholeCamera& camera, const CalibrationTarget& target,
                                                    const SE3& T_tc, const Eigen::Matrix2d& pixel_covariance,
                                                    std::mt19937& rng) {
  const Eigen::Matrix2d L = pixel_covariance.llt().matrixL();
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<CornerObservation> out = observeTarget(camera, target, T_tc);
  for (CornerObservation& c : out) {
    const Eigen::Vector2d z(n(rng), n(rng));
    c.pixel += L * z;
  }
  return out;
}

}  // namespace obscal::test
