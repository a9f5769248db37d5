#include "obscal/simulation/target_renderer.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include <opencv2/calib3d.hpp>

#include "obscal/core/errors.h"

namespace obscal {
namespace simulation {
namespace {

// A corner is the point its pixel sees when that pixel's ray passes this close to it.
constexpr double kCornerRayAgreementPx = 2.0;

void requireGrey(double value, const char* field) {
  if (!(value >= 0.0 && value <= 255.0)) {
    throw InvalidArgument(std::string("TargetRenderer: ") + field + " = " + std::to_string(value) +
                          " must lie in [0, 255]");
  }
}

// The normalised rays (x/z, y/z) of `pixels`, undistorted by OpenCV iterated until the reprojection
// error is below 1e-10 px.
std::vector<cv::Point2d> undistort(const PinholeCamera& camera, std::vector<cv::Point2d> pixels) {
  const Eigen::Vector4d& k = camera.intrinsics();
  if (camera.model() == DistortionModel::kNone) {
    for (cv::Point2d& p : pixels) p = cv::Point2d((p.x - k(2)) / k(0), (p.y - k(3)) / k(1));
    return pixels;
  }
  const cv::Matx33d K(k(0), 0.0, k(2), 0.0, k(1), k(3), 0.0, 0.0, 1.0);
  std::vector<double> coeffs(camera.distortionCoeffs().data(),
                             camera.distortionCoeffs().data() + camera.distortionCoeffs().size());
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 200, 1e-10);
  std::vector<cv::Point2d> rays;
  if (camera.model() == DistortionModel::kRadTan) {
    cv::undistortPoints(pixels, rays, K, coeffs, cv::noArray(), cv::noArray(), criteria);
  } else {
    cv::fisheye::undistortPoints(pixels, rays, K, coeffs, cv::noArray(), cv::noArray(), criteria);
  }
  return rays;
}

}  // namespace

SE3 cameraLookingAt(const Eigen::Vector3d& r_ct_t, const Eigen::Vector3d& p_t) {
  const Eigen::Vector3d z = p_t - r_ct_t;
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitX().dot(z.normalized()) * z.normalized();
  if (!(z.norm() > 0.0) || !(x.norm() > 1e-9)) {
    throw InvalidArgument("cameraLookingAt: the camera sits at the point it looks at, or looks along target x");
  }
  Eigen::Matrix3d C_tc;
  C_tc.col(0) = x.normalized();
  C_tc.col(2) = z.normalized();
  C_tc.col(1) = C_tc.col(2).cross(C_tc.col(0));
  return SE3(SO3::fromMatrix(C_tc), r_ct_t).inverse();
}

TargetRenderer::TargetRenderer(const CalibrationTarget& target, const PinholeCamera& camera, int width, int height,
                               const TargetRenderOptions& options)
    : target_(target),
      texture_(target, options.paper_margin_m),
      camera_(camera),
      width_(width),
      height_(height),
      options_(options) {
  if (width < 1 || height < 1) {
    throw InvalidArgument("TargetRenderer: image size " + std::to_string(width) + " x " + std::to_string(height) +
                          " must be at least 1 x 1");
  }
  if (options.supersampling < 1) {
    throw InvalidArgument("TargetRenderer: supersampling = " + std::to_string(options.supersampling) +
                          " must be at least 1");
  }
  requireGrey(options.black_grey, "black_grey");
  requireGrey(options.white_grey, "white_grey");
  requireGrey(options.background_grey, "background_grey");
  // Exact rays at the pixel corners (u +- 1/2, v +- 1/2), bilinear within each pixel: the distortion
  // is smooth over a pixel, and this undistorts 1/n^2 as many points.
  std::vector<cv::Point2d> pixel_corners;
  pixel_corners.reserve(static_cast<std::size_t>(width + 1) * (height + 1));
  for (int v = 0; v <= height; ++v) {
    for (int u = 0; u <= width; ++u) pixel_corners.emplace_back(u - 0.5, v - 0.5);
  }
  const std::vector<cv::Point2d> corner_rays = undistort(camera, std::move(pixel_corners));
  const int n = options.supersampling;
  const int samples = n * n;
  rays_.reserve(static_cast<std::size_t>(width) * height * samples * 2);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const cv::Point2d& r00 = corner_rays[static_cast<std::size_t>(v * (width + 1) + u)];
      const cv::Point2d& r01 = corner_rays[static_cast<std::size_t>(v * (width + 1) + u + 1)];
      const cv::Point2d& r10 = corner_rays[static_cast<std::size_t>((v + 1) * (width + 1) + u)];
      const cv::Point2d& r11 = corner_rays[static_cast<std::size_t>((v + 1) * (width + 1) + u + 1)];
      for (int k = 0; k < samples; ++k) {
        const double a = (k + 0.5) / samples;                          // along u
        const double b = ((k * (n + 1)) % samples + 0.5) / samples;    // along v
        const cv::Point2d ray = (1 - b) * ((1 - a) * r00 + a * r01) + b * ((1 - a) * r10 + a * r11);
        rays_.push_back(static_cast<float>(ray.x));
        rays_.push_back(static_cast<float>(ray.y));
      }
    }
  }
}

void TargetRenderer::accumulate(const SE3& T_ct, float weight, cv::Mat* accumulator) const {
  // A ray d_c from the camera centre meets the plane z_t = 0 where o_z + lambda d_z = 0, with the
  // camera centre o = r_ct_t = -C_ct^T r_tc_c and d = C_ct^T d_c resolved in t.
  const Eigen::Matrix3d C_tc = T_ct.rotation().matrix().transpose();
  const Eigen::Vector3d o = -C_tc * T_ct.translation();
  const bool printed_side = o.z() > 0.0;
  const int n = options_.supersampling;
  const double per_sample = 1.0 / (n * n);
  const double black = options_.black_grey, white = options_.white_grey, background = options_.background_grey;
  const float* ray = rays_.data();
  for (int v = 0; v < height_; ++v) {
    float* row = accumulator->ptr<float>(v);
    for (int u = 0; u < width_; ++u) {
      double sum = 0.0;
      for (int s = 0; s < n * n; ++s, ray += 2) {
        const Eigen::Vector3d d = C_tc * Eigen::Vector3d(ray[0], ray[1], 1.0);
        const double lambda = -o.z() / d.z();
        double grey = background;
        if (lambda > 0.0) {
          const float reflectance = texture_.reflectance(o.x() + lambda * d.x(), o.y() + lambda * d.y());
          if (reflectance != TargetTexture::kOffTarget) {
            grey = printed_side ? black + reflectance * (white - black) : white;
          }
        }
        sum += grey;
      }
      row[u] += weight * static_cast<float>(sum * per_sample);
    }
  }
}

RenderedTarget TargetRenderer::render(const SE3& T_ct, const ImageDegradation& degradation) const {
  if (!(degradation.noise_sigma_grey >= 0.0) || !(degradation.exposure_s >= 0.0) || degradation.blur_samples < 1 ||
      !degradation.omega_tc_c.allFinite() || !degradation.v_tc_c.allFinite()) {
    throw InvalidArgument(
        "TargetRenderer: degradation needs noise_sigma_grey >= 0, exposure_s >= 0, blur_samples >= 1 and a finite "
        "twist");
  }
  cv::Mat accumulator(height_, width_, CV_32FC1, cv::Scalar(0.0f));
  const int samples = degradation.exposure_s > 0.0 ? degradation.blur_samples : 1;
  SE3::Tangent twist;
  twist << degradation.omega_tc_c, degradation.v_tc_c;
  for (int k = 0; k < samples; ++k) {
    const double s = degradation.exposure_s * ((k + 0.5) / samples - 0.5);
    accumulate(SE3::Exp(-s * twist) * T_ct, 1.0f / static_cast<float>(samples), &accumulator);
  }
  RenderedTarget rendered;
  rendered.image.create(height_, width_, CV_8UC1);
  std::mt19937_64 generator(degradation.noise_seed);
  std::normal_distribution<double> noise(0.0, degradation.noise_sigma_grey > 0.0 ? degradation.noise_sigma_grey : 1.0);
  for (int v = 0; v < height_; ++v) {
    const float* in = accumulator.ptr<float>(v);
    unsigned char* out = rendered.image.ptr<unsigned char>(v);
    for (int u = 0; u < width_; ++u) {
      const double grey = in[u] + (degradation.noise_sigma_grey > 0.0 ? noise(generator) : 0.0);
      out[u] = static_cast<unsigned char>(std::clamp(std::lround(grey), 0L, 255L));
    }
  }
  cornersInView(T_ct, &rendered.corner_ids, &rendered.corner_pixels);
  return rendered;
}

void TargetRenderer::cornersInView(const SE3& T_ct, std::vector<int>* ids, std::vector<Eigen::Vector2d>* pixels) const {
  ids->clear();
  pixels->clear();
  const Eigen::Vector3d o = -(T_ct.rotation().matrix().transpose() * T_ct.translation());
  if (!(o.z() > 0.0)) return;  // seen from behind: a blank board
  const int n = options_.supersampling;
  const double focal = camera_.intrinsics().head<2>().maxCoeff();
  for (int id = 0; id < target_.cornerCount(); ++id) {
    const Eigen::Vector3d p_c = T_ct.act(target_.corner(id));
    const std::optional<Eigen::Vector2d> pixel = camera_.project(p_c);
    const bool in_image = pixel && pixel->x() >= -0.5 && pixel->x() < width_ - 0.5 && pixel->y() >= -0.5 &&
                          pixel->y() < height_ - 0.5;
    if (!in_image) continue;
    // A sample of the corner's pixel (all lie within 1/2 px of its centre).
    const long u = std::lround(pixel->x()), v = std::lround(pixel->y());
    const std::size_t sample = (static_cast<std::size_t>(v) * width_ + static_cast<std::size_t>(u)) * n * n * 2;
    const Eigen::Vector2d ray(rays_[sample], rays_[sample + 1]);
    if ((ray - p_c.head<2>() / p_c.z()).norm() * focal > kCornerRayAgreementPx) continue;
    ids->push_back(id);
    pixels->push_back(*pixel);
  }
}

}  // namespace simulation
}  // namespace obscal
