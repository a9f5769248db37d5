#include "obscal/models/pinhole_camera.h"

#include <cmath>
#include <sstream>

#include "obscal/core/errors.h"

namespace obscal {
namespace {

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

  // The distortion of the normalised point s and its Jacobian J_d_s, in closed form: OpenCV's
  // cv::projectPoints and cv::fisheye::projectPoints evaluate the same polynomials (the tests
  // compare against both), about 20x slower per point through their Mat interface.
  Eigen::Matrix<double, 2, 3> J_s_p;
  const Eigen::Vector2d s = *projectNormalized(p_c, J_pixel_p_c ? &J_s_p : nullptr);
  const Eigen::VectorXd& k = distortion_coeffs_;
  const double x = s.x(), y = s.y();
  Eigen::Vector2d d;
  Eigen::Matrix2d J_d_s;
  if (model_ == DistortionModel::kRadTan) {
    // r2 = x^2 + y^2, radial = 1 + k1 r2 + k2 r2^2 + k3 r2^3,
    // d = s radial + (2 p1 x y + p2 (r2 + 2 x^2), p1 (r2 + 2 y^2) + 2 p2 x y).
    const double k1 = k(0), k2 = k(1), p1 = k(2), p2 = k(3), k3 = k.size() == 5 ? k(4) : 0.0;
    const double r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double d_radial_d_r2 = k1 + r2 * (2.0 * k2 + 3.0 * r2 * k3);
    d << x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x),  //
        y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
    const double cross = 2.0 * x * y * d_radial_d_r2 + 2.0 * p1 * x + 2.0 * p2 * y;
    J_d_s << radial + 2.0 * x * x * d_radial_d_r2 + 2.0 * p1 * y + 6.0 * p2 * x, cross,  //
        cross, radial + 2.0 * y * y * d_radial_d_r2 + 6.0 * p1 * y + 2.0 * p2 * x;
  } else {
    // r = |s|, theta = atan(r), theta_d = theta (1 + k1 theta^2 + k2 theta^4 + k3 theta^6 + k4 theta^8),
    // d = s theta_d / r (d = s at r = 0, where the scale's derivative vanishes).
    const double r = std::sqrt(x * x + y * y);
    const double theta = std::atan(r);
    const double t2 = theta * theta;
    const double theta_d = theta * (1.0 + t2 * (k(0) + t2 * (k(1) + t2 * (k(2) + t2 * k(3)))));
    constexpr double kOnAxis = 1e-12;
    const double scale = r > kOnAxis ? theta_d / r : 1.0;
    d = scale * s;
    J_d_s = scale * Eigen::Matrix2d::Identity();
    if (r > kOnAxis) {
      const double d_theta_d_d_theta = 1.0 + t2 * (3.0 * k(0) + t2 * (5.0 * k(1) + t2 * (7.0 * k(2) + t2 * 9.0 * k(3))));
      const double d_scale_d_r = (d_theta_d_d_theta / (1.0 + r * r) * r - theta_d) / (r * r);
      J_d_s += (d_scale_d_r / r) * s * s.transpose();
    }
  }
  if (J_pixel_p_c) *J_pixel_p_c = Eigen::Vector2d(fu, fv).asDiagonal() * J_d_s * J_s_p;
  return Eigen::Vector2d(fu * d.x() + pu, fv * d.y() + pv);
}

}  // namespace obscal
