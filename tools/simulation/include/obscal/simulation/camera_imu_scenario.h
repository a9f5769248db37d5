// A simulated camera-IMU calibration recording (Kalibr's kalibr_calibrate_imu_camera input): the
// target wave of target_motion.h, an IMU stream consistent with it, and images of the target
// rendered one at a time with known intrinsics, distortion, noise and motion blur.
//
// Contract
//   simulateCameraImu(options) validates the options (throws InvalidArgument naming the field, or
//   from the builders it calls), builds the motion with makeTargetMotion(options.motion, T_bc) and
//   the IMU samples with simulateImu (sensor_streams.h), seeding both from options.seed (the seeds
//   inside options.motion and options.imu are ignored and replaced by it). Images are not rendered
//   there: frame(i) renders image i when asked, so a caller holds one image at a time (60 s of 20 Hz
//   752 x 480 images are 430 MB). frame(i) is a pure function of (options, i): the same frame every
//   call, in any order.
//
// Frames: c-time stamps t_c = sensorSampleTimes(motion, image_rate_hz, tau_bc) (sensor_streams.h:
//   regular in c's clock, body time t_c + tau_bc within the motion). Frame i's true pose T_tc (= T_ac,
//   world = target) is the camera's pose at mid-exposure, stateAt(t_c, tau_bc).T_ab * T_bc; its image
//   is TargetRenderer::render(T_tc^-1, degradation) with the relative twist of the camera at that
//   instant (omega_tc_c = C_bc^T omega_ba_b, v_tc_c = C_tc^T v of the camera's origin in t), exposure
//   exposure_s, image noise image_noise_sigma_grey seeded per frame from (seed, i). The blur takes
//   as many renders as keep the instants 0.25 px apart (the largest image motion of a corner in view
//   over the exposure / 0.25 px, rounded up), at least 1 and at most blur_samples: a slow frame costs
//   one render, a fast one up to blur_samples (CameraFrame::blur_samples says how many).
//
// Defaults: EuRoC cam0 (eurocCam0(): pinhole-radtan, 752 x 480, shared/data/kalibr_configs), its
//   T_bc = T_imu_cam and a time offset of 5 ms; Kalibr's usual 6 x 6 AprilGrid (tagSize 0.088 m,
//   tagSpacing 0.3); EuRoC's ADIS16448 noise densities; 20 Hz images, 200 Hz IMU.
//
// Memory layout: the options, the motion, the IMU samples (60 s at 200 Hz: 12000 x 104 bytes), the
//   frame stamps, and the renderer (its ray map, target_renderer.h: 46 MB at 752 x 480, n = 4).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "obscal/core/se3.h"
#include "obscal/core/time.h"
#include "obscal/models/calibration_target.h"
#include "obscal/models/pinhole_camera.h"
#include "obscal/simulation/motion.h"
#include "obscal/simulation/sensor_streams.h"
#include "obscal/simulation/target_motion.h"
#include "obscal/simulation/target_renderer.h"

namespace obscal {
namespace simulation {

// A camera with its image size.
struct SimulatedCamera {
  PinholeCamera camera;
  int width = 0;
  int height = 0;
};

// EuRoC cam0 at 752 x 480 and its T_imu_cam (EuRoC's calibration, as Kalibr's camchain gives it).
SimulatedCamera eurocCam0();
SE3 eurocCam0ImuFromCamera();  // T_bc = T_imu_cam

// The same lens at `scale` times the resolution (e.g. 0.5: 376 x 240): focal lengths scaled, the
// principal point scaled about the image corner (-0.5, -0.5) (OpenCV's pixel centres), distortion
// unchanged (it acts on normalised coordinates). Throws InvalidArgument unless the scaled size is
// a whole number of pixels >= 1.
SimulatedCamera scaledCamera(const SimulatedCamera& camera, double scale);

// Kalibr's usual AprilGrid: 6 x 6 tag36h11, tagSize 0.088 m, tagSpacing 0.3.
CalibrationTarget kalibrAprilGrid();
// A checkerboard of 7 x 6 inner corners of 6 cm (targetCols + targetRows odd: its orientation can
// be told, target_detector.h), about the AprilGrid's size.
CalibrationTarget defaultCheckerboard();

struct CameraImuOptions {
  TargetMotionOptions motion;   // target_centre_t is replaced by targetCentre(target)
  SensorExtrinsic extrinsic{eurocCam0ImuFromCamera(), 0.005};
  ImuStreamOptions imu{200.0, ImuNoise{1.6968e-04, 1.9393e-05, 2.0e-3, 3.0e-3, Eigen::Vector3d::Zero(),
                                       Eigen::Vector3d::Zero()}, 1};
  SimulatedCamera camera = eurocCam0();
  CalibrationTarget target = kalibrAprilGrid();
  TargetRenderOptions render;
  double image_rate_hz = 20.0;
  double image_noise_sigma_grey = 2.0;  // >= 0
  double exposure_s = 0.004;            // >= 0; 0: no motion blur
  int blur_samples = 9;                 // >= 1: the most renders of one frame's blur
  std::uint32_t seed = 1;
};

// One image's truth, without the image.
struct CameraFramePose {
  Timestamp t_c_ns = 0;
  SE3 T_tc;                                              // camera in the target (world) frame
  Eigen::Vector3d omega_tc_c = Eigen::Vector3d::Zero();  // rad/s, in c
  Eigen::Vector3d v_tc_c = Eigen::Vector3d::Zero();      // m/s, in c
};

struct CameraFrame {
  CameraFramePose pose;
  RenderedTarget rendered;  // image and the true pixels of the corners in view
  int blur_samples = 1;     // renders averaged into the image
};

class CameraImuRecording {
 public:
  const CameraImuOptions& options() const { return options_; }
  const Motion& motion() const { return motion_; }
  const std::vector<ImuSample>& imu() const { return imu_; }
  const std::vector<Timestamp>& frameTimes() const { return frame_times_; }
  std::size_t frameCount() const { return frame_times_.size(); }

  // Frame i's truth (no rendering) and its rendered frame. Throws OutOfRange for i >= frameCount().
  CameraFramePose framePose(std::size_t i) const;
  CameraFrame frame(std::size_t i) const;
  // The corners in view in frame i, without rendering (TargetRenderer::cornersInView).
  void cornersInView(std::size_t i, std::vector<int>* ids, std::vector<Eigen::Vector2d>* pixels) const;

 private:
  friend CameraImuRecording simulateCameraImu(const CameraImuOptions& options);
  CameraImuRecording(CameraImuOptions options, Motion motion, std::vector<ImuSample> imu,
                     std::vector<Timestamp> frame_times);

  CameraImuOptions options_;
  Motion motion_;
  std::vector<ImuSample> imu_;
  std::vector<Timestamp> frame_times_;
  TargetRenderer renderer_;
};

CameraImuRecording simulateCameraImu(const CameraImuOptions& options = CameraImuOptions());

}  // namespace simulation
}  // namespace obscal
