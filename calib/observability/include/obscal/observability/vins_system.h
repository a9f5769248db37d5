// Observability system of an IMU with a monocular camera and point landmarks (configuration C,
// docs/derivations.md (D47)), extended with the camera extrinsic T_bc and the time offset tau_bc.
//
// State (columns): IMU error at the window start (dphi, dv, dr, db_gyro, db_accel; 15, imu_state.h)
//   | landmarks l_a (3 each, additive) | extrinsic T_bc (dphi_c, dr_c) | tau_bc.
// Block row of frame k and landmark j (D47, the camera model D27-D28 chained with the extrinsic):
//   M_kj = [J_y_T_ab [Phi_k(phi rows); Phi_k(r rows)], J_y_l_a (landmark j), J_y_T_bc, J_y_dt]
//   with Phi_k = Phi(t_k, t_0) from imuStateTransitions (stm library) and the Jacobians of
//   predictNormalizedProjection (camera_projection.h) at the nominal state k, its body rate
//   omega = u_gyro - b_gyro and velocity, dt = 0: the frame is taken at the nominal state time, so
//   the nominal tau_bc is already absorbed in the frame times.
// Rows are normalised image coordinates, whitened by pixel_sigma / focal_px. An observation with
// the landmark not in front of the camera (camera_projection.h: depth <= kMinDepth) is dropped.
//
// VinsScene: the nominal IMU trajectory, the landmarks, and the indices of the nominal states at
// which the camera takes a frame. vinsSceneFromPoses builds one from a pose window, ASSUMING
//   - the IMU trajectory is the given poses with their velocities: states[k] = (C_k, v_k, r_k - r_0),
//     zero biases, and zero-order-hold inputs per interval that reproduce C_{k+1} and v_{k+1} exactly
//     (gyro = Log(C_k^T C_{k+1})/h, accel solved from the exact ZOH velocity update);
//   - synthetic landmarks: `landmark_count` points spread evenly (Fibonacci sphere) on a sphere about
//     the trajectory's centre, of radius (largest distance of a pose from the centre) + margin_m;
//   - a frame at every pose (frame_stride 1) or every frame_stride-th pose.
// Errors: InvalidArgument for malformed input (the trajectory's own validation, no landmark seen twice,
//   frame indices out of range, non-positive camera parameters).
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "obscal/core/se3.h"
#include "obscal/observability/motion_sample.h"
#include "obscal/observability/observability_system.h"
#include "obscal/stm/imu_kinematics.h"

namespace obscal {

struct VinsCamera {
  double focal_px = 500.0;
  double pixel_sigma = 1.0;
  void validate() const;
};

struct VinsScene {
  ImuNominalTrajectory imu;
  std::vector<Eigen::Vector3d> landmarks_a;
  std::vector<std::size_t> frames;  // indices into imu.states
};

struct VinsSceneOptions {
  int landmark_count = 24;
  double margin_m = 5.0;
  int frame_stride = 1;
};

// Column offsets of configuration C, for `landmarks` kept landmarks.
struct VinsColumns {
  static constexpr int kImu = 0;
  static constexpr int kLandmarks = 15;
  static int extrinsicRotation(std::size_t landmarks) { return kLandmarks + 3 * static_cast<int>(landmarks); }
  static int extrinsicTranslation(std::size_t landmarks) { return extrinsicRotation(landmarks) + 3; }
  static int timeOffset(std::size_t landmarks) { return extrinsicRotation(landmarks) + 6; }
  static int count(std::size_t landmarks) { return extrinsicRotation(landmarks) + 7; }
};

// Landmarks seen from fewer than two frames are left out (they carry no depth and would add null
// directions of their own); `used_landmarks`, when given, receives the indices of the kept ones, in
// column order.
ObservabilitySystem buildVinsSystem(const VinsScene& scene, const SE3& T_bc, const VinsCamera& camera,
                                    std::vector<std::size_t>* used_landmarks = nullptr);

VinsScene vinsSceneFromPoses(const std::vector<MotionSample>& window, const VinsSceneOptions& options = VinsSceneOptions());

// The nominal IMU states at the frames as MotionSamples (body rate u_gyro - b_gyro, C^T v), for
// classifyMotion.
std::vector<MotionSample> framesAsMotion(const VinsScene& scene);

// The IMU trajectory of vinsSceneFromPoses alone (states (C_k, v_k, r_k - r_0), zero biases, the
// zero-order-hold inputs reproducing C_{k+1} and v_{k+1}); also used by the IMU configurations D-F.
ImuNominalTrajectory imuTrajectoryFromPoses(const std::vector<MotionSample>& window);

// Nominal state k as a MotionSample: its pose, body rate u_gyro,k - b_gyro (the last state takes the
// last input) and body velocity C^T v.
MotionSample imuStateAsMotion(const ImuNominalTrajectory& imu, std::size_t k);

}  // namespace obscal
