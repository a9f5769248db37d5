#include "obscal/models/pinhole_camera.h"

#include <cmath>
#include <sstream>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "obscal/core/errors.h"

namespace obscal {
namespace {

// OpenCV's jacobian columns of d(pixel)/d(tvec): projectPoints orders (rvec, tvec, f, c, dist),
// fisheye::projectPoints orders (f, c, k, rvec, tvec, alpha).
constexpr int kRadTanTvecColumn = 3;
constexpr int kFisheyeTvecColumn = 11;
constexpr int kFisheyeJacobianColumns = 15;
constexpr int kMaxRadTanCoeffs = 5;

std::string listed(const std::vector<double>& values) {
  std::ostringstream s;
  s << "[";
  for (std::size_t i = 0; i < values.size(); ++i) s << (i ? " " : "") << values[i];
  s << "]";
  return s.str();
}

void validateCoefficientCount(DistortionModel model, const std::vector<double>& coeffs) {
  const std::size_t n = coeffs.size();
  const bool ok = (model == DistortionModel::kNone && n == 0) ||
                  (model == DistortionModel::kRadTan && (n == 4 || n == 5)) ||
                  (model == DistortionModel::kEquidistant && n == 4);
  if (!ok) {
    const char* expected = model == DistortionModel::kNone     ? "0"
                           : model == DistortionModel::kRadTan ? "4 [k1 k2 p1 p2] or 5 [k1 k2 p1 p2 k3]"
                                                               : "4 [k1 k2 k3 k4]";
    std::ostringstream msg;
    msg << "PinholeCamera: distortion_coeffs " << listed(coeffs) << " has " << n << " entries; the \""
        << kalibrName(model) << "\" model needs " << expected;
    throw InvalidArgument(msg.str());
  }
}

}  // namespace

DistortionModel parseDistortionModel(const std::string& kalibr_name) {
  if (kalibr_name == "none") return DistortionModel::kNone;
  if (kalibr_name == "radtan") return DistortionModel::kRadTan;
  if (kalibr_name == "equidistant") return DistortionModel::kEquidistant;
  throw InvalidArgument("PinholeCamera: distortion_model \"" + kalibr_name +
                        "\" is not one of \"none\", \"radtan\", \"equidistant\"");
}

const char* kalibrName(DistortionModel model) {
  switch (model) {
    case DistortionModel::kNone:
      return "none";
    case DistortionModel::kRadTan:
      return "radtan";
    case DistortionModel::kEquidistant:
      return "equidistant";
  }
  return "unknown";
}

std::optional<Eigen::Vector2d> projectNormalized(const Eigen::Vector3d& p_c, Eigen::Matrix<double, 2, 3>* J_s_p) {
  if (!(p_c.z() > PinholeCamera::kMinDepth)) return std::nullopt;
  const double inv_z = 1.0 / p_c.z();
  const Eigen::Vector2d s = p_c.head<2>() * inv_z;
  if (J_s_p) {
    // docs/derivations.md (D28): ds/dp = [[1/p3, 0, -p1/p3^2], [0, 1/p3, -p2/p3^2]].
    *J_s_p << inv_z, 0.0, -s.x() * inv_z,  //
        0.0, inv_z, -s.y() * inv_z;
  }
  return s;
}

PinholeCamera::PinholeCamera(DistortionModel model, const std::vector<double>& intrinsics,
                             const std::vector<double>& distortion_coeffs)
    : model_(model) {
  if (intrinsics.size() != 4) {
    throw InvalidArgument("PinholeCamera: intrinsics " + listed(intrinsics) + " must have 4 entries [fu fv pu pv]");
  }
  for (double v : intrinsics) {
    if (!std::isfinite(v)) throw InvalidArgument("PinholeCamera: intrinsics " + listed(intrinsics) + " has a non-finite entry");
  }
  if (!(intrinsics[0] > 0.0) || !(intrinsics[1] > 0.0)) {
    throw InvalidArgument("PinholeCamera: intrinsics " + listed(intrinsics) +
                          ": focal lengths fu, fv must be positive");
  }
  validateCoefficientCount(model, distortion_coeffs);
  for (double v : distortion_coeffs) {
    if (!std::isfinite(v)) {
      throw InvalidArgument("PinholeCamera: distortion_coeffs " + listed(distortion_coeffs) + " has a non-finite entry");
    }
  }
  intrinsics_ = Eigen::Map<const Eigen::Vector4d>(intrinsics.data());
  distortion_coeffs_ = Eigen::Map<const Eigen::VectorXd>(distortion_coeffs.data(),
                                                         static_cast<Eigen::Index>(distortion_coeffs.size()));
}

PinholeCamera PinholeCamera::fromKalibr(const std::string& distortion_model, const std::vector<double>& intrinsics,
                                        const std::vector<double>& distortion_coeffs) {
  return PinholeCamera(parseDistortionModel(distortion_model), intrinsics, distortion_coeffs);
}

std::optional<Eigen::Vector2d> PinholeCamera::project(const Eigen::Vector3d& p_c,
                                                      Eigen::Matrix<double, 2, 3>* J_pixel_p_c) const {
  if (!(p_c.z() > kMinDepth)) return std::nullopt;
  const double fu = intrinsics_(0), fv = intrinsics_(1), pu = intrinsics_(2), pv = intrinsics_(3);

  if (model_ == DistortionModel::kNone) {
    Eigen::Matrix<double, 2, 3> J_s_p;
    const Eigen::Vector2d s = *projectNormalized(p_c, J_pixel_p_c ? &J_s_p : nullptr);
    // pixel = diag(fu, fv) s + (pu, pv), so J_pixel_p = diag(fu, fv) J_s_p.
    if (J_pixel_p_c) *J_pixel_p_c = Eigen::Vector2d(fu, fv).asDiagonal() * J_s_p;
    return Eigen::Vector2d(fu * s.x() + pu, fv * s.y() + pv);
  }

  // Wrap stack buffers so that OpenCV writes in place and allocates no outputs. Results are read
  // back through the Mat headers, so they stay right even if OpenCV chose to reallocate.
  const cv::Matx33d K(fu, 0.0, pu, 0.0, fv, pv, 0.0, 0.0, 1.0);
  const cv::Vec3d zero(0.0, 0.0, 0.0);
  double point[3] = {p_c.x(), p_c.y(), p_c.z()};
  double coeffs[kMaxRadTanCoeffs];
  for (Eigen::Index i = 0; i < distortion_coeffs_.size(); ++i) coeffs[i] = distortion_coeffs_(i);
  const cv::Mat object(1, 1, CV_64FC3, point);
  const cv::Mat D(1, static_cast<int>(distortion_coeffs_.size()), CV_64F, coeffs);
  double pixel[2];
  cv::Mat image(1, 1, CV_64FC2, pixel);
  double jacobian_data[2 * kFisheyeJacobianColumns];

  if (model_ == DistortionModel::kRadTan) {
    const int columns = 10 + D.cols;
    cv::Mat jacobian(2, columns, CV_64F, jacobian_data);
    if (J_pixel_p_c) {
      cv::projectPoints(object, zero, zero, K, D, image, jacobian);
      for (int row = 0; row < 2; ++row) {
        for (int col = 0; col < 3; ++col) (*J_pixel_p_c)(row, col) = jacobian.at<double>(row, kRadTanTvecColumn + col);
      }
    } else {
      cv::projectPoints(object, zero, zero, K, D, image);
    }
  } else {
    cv::Mat jacobian(2, kFisheyeJacobianColumns, CV_64F, jacobian_data);
    if (J_pixel_p_c) {
      cv::fisheye::projectPoints(object, image, zero, zero, K, D, 0.0, jacobian);
      for (int row = 0; row < 2; ++row) {
        for (int col = 0; col < 3; ++col) (*J_pixel_p_c)(row, col) = jacobian.at<double>(row, kFisheyeTvecColumn + col);
      }
    } else {
      cv::fisheye::projectPoints(object, image, zero, zero, K, D, 0.0);
    }
  }
  const cv::Vec2d& uv = image.at<cv::Vec2d>(0);
  return Eigen::Vector2d(uv[0], uv[1]);
}

}  // namespace obscal
