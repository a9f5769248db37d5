#include "obscal/simulation/camera_imu_scenario.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "obscal/core/errors.h"
#include "random.h"

namespace obscal {
namespace simulation {
namespace {

constexpr std::uint32_t kImageNoiseTag = 0x696d6167;  // "imag"

void requireNonNegative(double value, const char* field) {
  if (!std::isfinite(value) || value < 0.0) {
    throw InvalidArgument(std::string("CameraImuOptions.") + field + " must be finite and >= 0, got " +
                          std::to_string(value));
  }
}

// A 64-bit noise seed per frame, independent of every other frame's.
std::uint64_t frameNoiseSeed(std::uint32_t seed, std::size_t i) {
  std::seed_seq sequence{seed, kImageNoiseTag, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(i >> 32)};
  std::mt19937 rng(sequence);
  return (static_cast<std::uint64_t>(rng()) << 32) | rng();
}

// Spacing of the blur instants: each corner moves at most this far between two of them, so the mean
// of the renders is a box blur to a fraction of a pixel.
constexpr double kBlurStepPx = 0.25;

// The largest distance a corner in view moves in the image over the exposure, T_ct(s) =
// Exp(-s (omega, v)) T_ct for s in [-exposure/2, exposure/2] (target_renderer.h).
double blurExtentPx(const TargetRenderer& renderer, const SE3& T_ct, const ImageDegradation& d) {
  SE3::Tangent xi;
  xi << d.omega_tc_c, d.v_tc_c;
  std::vector<int> ids_begin, ids_end;
  std::vector<Eigen::Vector2d> begin, end;
  renderer.cornersInView(SE3::Exp(0.5 * d.exposure_s * xi) * T_ct, &ids_begin, &begin);
  renderer.cornersInView(SE3::Exp(-0.5 * d.exposure_s * xi) * T_ct, &ids_end, &end);
  double extent = 0.0;
  for (std::size_t a = 0, b = 0; a < ids_begin.size() && b < ids_end.size();) {
    if (ids_begin[a] < ids_end[b]) {
      ++a;
    } else if (ids_end[b] < ids_begin[a]) {
      ++b;
    } else {
      extent = std::max(extent, (begin[a++] - end[b++]).norm());
    }
  }
  return extent;
}

}  // namespace

SimulatedCamera eurocCam0() {
  return {PinholeCamera(DistortionModel::kRadTan, {458.654, 457.296, 367.215, 248.375},
                        {-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05}),
          752, 480};
}

SE3 eurocCam0ImuFromCamera() {
  Eigen::Matrix3d C;
  C << 0.0148655429818, -0.999880929698, 0.00414029679422,  //
      0.999557249008, 0.0149672133247, 0.025715529948,      //
      -0.0257744366974, 0.00375618835797, 0.999660727178;
  // EuRoC's matrix carries 12 digits: its normalised quaternion is the rotation, orthonormal to rounding.
  return SE3(SO3::fromQuaternion(Eigen::Quaterniond(C).normalized()), Eigen::Vector3d(-0.0216401454975, -0.064676986768, 0.00981073058949));
}

SimulatedCamera scaledCamera(const SimulatedCamera& camera, double scale) {
  const double width = scale * camera.width, height = scale * camera.height;
  if (!std::isfinite(scale) || scale <= 0.0 || width != std::round(width) || height != std::round(height) ||
      width < 1.0 || height < 1.0) {
    throw InvalidArgument("scaledCamera: scale " + std::to_string(scale) + " does not give a whole image size from " +
                          std::to_string(camera.width) + " x " + std::to_string(camera.height));
  }
  const Eigen::Vector4d& k = camera.camera.intrinsics();
  const Eigen::VectorXd& d = camera.camera.distortionCoeffs();
  return {PinholeCamera(camera.camera.model(),
                        {scale * k[0], scale * k[1], scale * (k[2] + 0.5) - 0.5, scale * (k[3] + 0.5) - 0.5},
                        std::vector<double>(d.data(), d.data() + d.size())),
          static_cast<int>(width), static_cast<int>(height)};
}

CalibrationTarget kalibrAprilGrid() { return CalibrationTarget::aprilGrid({6, 6, 0.088, 0.3}); }

CalibrationTarget defaultCheckerboard() { return CalibrationTarget::checkerboard({7, 6, 0.06, 0.06}); }

CameraImuRecording::CameraImuRecording(CameraImuOptions options, Motion motion, std::vector<ImuSample> imu,
                                       std::vector<Timestamp> frame_times)
    : options_(std::move(options)),
      motion_(std::move(motion)),
      imu_(std::move(imu)),
      frame_times_(std::move(frame_times)),
      renderer_(options_.target, options_.camera.camera, options_.camera.width, options_.camera.height,
                options_.render) {}

CameraFramePose CameraImuRecording::framePose(std::size_t i) const {
  if (i >= frame_times_.size()) {
    throw OutOfRange("CameraImuRecording: frame " + std::to_string(i) + " of " + std::to_string(frame_times_.size()));
  }
  const SensorExtrinsic& extrinsic = options_.extrinsic;
  const KinematicState body = motion_.stateAt(frame_times_[i], extrinsic.tau_bc_s);
  CameraFramePose pose;
  pose.t_c_ns = frame_times_[i];
  pose.T_tc = body.T_ab * extrinsic.T_bc;
  const Eigen::Matrix3d C_cb = extrinsic.T_bc.rotation().matrix().transpose();
  pose.omega_tc_c = C_cb * body.omega_ba_b;
  // Velocity of the camera's origin r_ct = r_ba + C_ab r_cb_b, resolved in c.
  const Eigen::Vector3d v_ct_t = body.v_ba_a + body.T_ab.rotation().matrix() *
                                                   body.omega_ba_b.cross(extrinsic.T_bc.translation());
  pose.v_tc_c = pose.T_tc.rotation().matrix().transpose() * v_ct_t;
  return pose;
}

CameraFrame CameraImuRecording::frame(std::size_t i) const {
  CameraFrame frame;
  frame.pose = framePose(i);
  ImageDegradation degradation;
  degradation.noise_sigma_grey = options_.image_noise_sigma_grey;
  degradation.noise_seed = frameNoiseSeed(options_.seed, i);
  degradation.exposure_s = options_.exposure_s;
  degradation.omega_tc_c = frame.pose.omega_tc_c;
  degradation.v_tc_c = frame.pose.v_tc_c;
  const SE3 T_ct = frame.pose.T_tc.inverse();
  if (options_.exposure_s > 0.0) {
    const double steps = std::ceil(blurExtentPx(renderer_, T_ct, degradation) / kBlurStepPx);
    degradation.blur_samples = static_cast<int>(std::clamp(steps, 1.0, static_cast<double>(options_.blur_samples)));
  }
  frame.rendered = renderer_.render(T_ct, degradation);
  frame.blur_samples = degradation.blur_samples;
  return frame;
}

void CameraImuRecording::cornersInView(std::size_t i, std::vector<int>* ids,
                                       std::vector<Eigen::Vector2d>* pixels) const {
  renderer_.cornersInView(framePose(i).T_tc.inverse(), ids, pixels);
}

CameraImuRecording simulateCameraImu(const CameraImuOptions& options) {
  requireNonNegative(options.image_noise_sigma_grey, "image_noise_sigma_grey");
  requireNonNegative(options.exposure_s, "exposure_s");
  if (options.blur_samples < 1) {
    throw InvalidArgument("CameraImuOptions.blur_samples must be >= 1, got " + std::to_string(options.blur_samples));
  }
  CameraImuOptions o = options;
  o.motion.seed = o.imu.seed = o.seed;
  o.motion.target_centre_t = targetCentre(o.target);
  Motion motion = makeTargetMotion(o.motion, o.extrinsic.T_bc);
  std::vector<ImuSample> imu = simulateImu(motion, o.imu);
  std::vector<Timestamp> frame_times = sensorSampleTimes(motion, o.image_rate_hz, o.extrinsic.tau_bc_s);
  return CameraImuRecording(std::move(o), std::move(motion), std::move(imu), std::move(frame_times));
}

}  // namespace simulation
}  // namespace obscal
