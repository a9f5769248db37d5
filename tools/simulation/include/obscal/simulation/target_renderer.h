// Renders 8-bit grey images of a calibration target (target_texture.h) seen by a pinhole camera with
// lens distortion, and the true pixel of every corner in view: test images with a known truth.
//
// Contract
//   TargetRenderer(target, camera, width, height, options) fixes the camera and the image size; it
//   throws InvalidArgument for a size < 1, supersampling < 1, or grey levels outside [0, 255].
//   render(T_ct, degradation) returns a CV_8UC1 image of height x width and the corners in view.
//   T_ct is the pose of the target t in the camera frame c (p_c = C_ct p_t + r_tc_c), at the middle
//   of the exposure. The printed face is the side the target's z axis points out of (target_texture.h):
//   a camera that sees the target from behind (its centre at z <= 0 in t) sees a blank board
//   (the paper's white), and no corners.
//
// Image formation, per pixel (u, v) (OpenCV's convention: integer coordinates at pixel centres):
//   N = n^2 sample points (n = supersampling) on a rotated grid, a rank-1 lattice:
//   (u - 1/2 + (k + 1/2) / N, v - 1/2 + ((k (n + 1)) mod N + 1/2) / N), k = 0 .. N - 1, so that an edge
//   along the pixel grid is resolved to 1/N px (a square n x n grid would resolve it to 1/n). A
//   sample's ray is bilinear between the exact rays of its pixel's four corners (cv::undistortPoints /
//   cv::fisheye::undistortPoints iterated to 1e-10 px, computed once in the constructor; the bilinear
//   error is below 2e-3 px for EuRoC's radtan lens at 376 x 240, 8e-4 px at 752 x 480). The ray is
//   intersected with the target plane z_t = 0, and the sample given the
//   texture's grey (black_grey, white_grey, background_grey off the paper or when the ray misses the
//   plane); the pixel is the mean of its samples (a box filter: anti-aliasing).
//   Motion blur (exposure_s > 0): the camera moves relative to the target with a constant body twist
//   (omega_tc_c, v_tc_c) during the exposure: T_tc(s) = T_tc Exp(s (omega, v)) (core/se3.h,
//   rotation first), i.e. T_ct(s) = Exp(-s (omega, v)) T_ct, for s at blur_samples instants evenly
//   spread over [-exposure_s / 2, exposure_s / 2]; the image is the mean of the renders there.
//   Noise (noise_sigma_grey > 0): independent Gaussian grey noise per pixel, std::mt19937_64 seeded
//   with noise_seed, added before rounding to the nearest integer and clamping to [0, 255].
//
// Corners in view: every corner id whose camera.project(C_ct p_t + r_tc_c) at the mid-exposure pose
//   exists, lies in the image ([-0.5, width - 0.5) x [-0.5, height - 0.5)), is on the printed side,
//   and is the point the pixel actually sees (its pixel's undistorted ray passes within 2 px of the
//   corner: a distortion polynomial that folds back outside the field of view cannot place a corner
//   from behind the lens into the image). Ascending id order, pixel beside id.
//
// Memory layout: the texture, the camera, and the ray map: 2 floats per sample, pixel-major
// (width x height x n^2 x 8 bytes: 46 MB for 752 x 480 at n = 4).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "obscal/core/se3.h"
#include "obscal/models/calibration_target.h"
#include "obscal/models/pinhole_camera.h"
#include "obscal/simulation/target_texture.h"

namespace obscal {
namespace simulation {

struct TargetRenderOptions {
  int supersampling = 4;  // n x n samples per pixel
  double black_grey = 30.0;
  double white_grey = 220.0;
  double background_grey = 128.0;
  std::optional<double> paper_margin_m;  // white paper around the pattern; default in target_texture.h
};

// What a real exposure adds: pixel noise and motion blur. The default adds nothing.
struct ImageDegradation {
  double noise_sigma_grey = 0.0;
  std::uint64_t noise_seed = 1;
  double exposure_s = 0.0;
  Eigen::Vector3d omega_tc_c = Eigen::Vector3d::Zero();  // rad/s, camera relative to target, in c
  Eigen::Vector3d v_tc_c = Eigen::Vector3d::Zero();      // m/s, camera relative to target, in c
  int blur_samples = 9;
};

struct RenderedTarget {
  cv::Mat image;  // CV_8UC1
  std::vector<int> corner_ids;
  std::vector<Eigen::Vector2d> corner_pixels;
};

// The pose T_ct of the target in the frame of a camera at r_ct_t (target frame) looking at the
// target point p_t: camera z along p_t - r_ct_t, camera x as close to target x as that allows (so an
// upright view of the printed face: image right = target x, image down = target -y, when the camera
// faces the target head-on from z > 0). Throws InvalidArgument when the camera looks along target x
// or sits at p_t.
SE3 cameraLookingAt(const Eigen::Vector3d& r_ct_t, const Eigen::Vector3d& p_t);

class TargetRenderer {
 public:
  TargetRenderer(const CalibrationTarget& target, const PinholeCamera& camera, int width, int height,
                 const TargetRenderOptions& options = {});

  RenderedTarget render(const SE3& T_ct, const ImageDegradation& degradation = {}) const;

  // The corners in view at T_ct (as above), without rendering.
  void cornersInView(const SE3& T_ct, std::vector<int>* ids, std::vector<Eigen::Vector2d>* pixels) const;

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  // Adds the grey of every pixel at pose T_ct, times `weight`, to `accumulator` (CV_32FC1).
  void accumulate(const SE3& T_ct, float weight, cv::Mat* accumulator) const;

  CalibrationTarget target_;
  TargetTexture texture_;
  PinholeCamera camera_;
  int width_;
  int height_;
  TargetRenderOptions options_;
  std::vector<float> rays_;  // (x, y) of the normalised ray of each sample, pixel-major, row by row
};

}  // namespace simulation
}  // namespace obscal
