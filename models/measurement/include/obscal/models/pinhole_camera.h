// Pinhole camera intrinsics and lens distortion: a point in the camera frame -> a pixel.
//
// Contract
//   A PinholeCamera always holds valid intrinsics: finite, positive focal lengths, finite principal
//   point, finite distortion coefficients of the count its model requires. The constructor throws
//   InvalidArgument naming the offending field ("intrinsics", "distortion_coeffs",
//   "distortion_model") otherwise. Names and orders follow Kalibr's camchain yaml:
//     intrinsics        = [fu fv pu pv]   (focal lengths and principal point, pixels)
//     distortion_model  = "none" | "radtan" | "equidistant"
//     distortion_coeffs = none: []; radtan: [k1 k2 p1 p2] or [k1 k2 p1 p2 k3] (OpenCV's default
//                         model and order); equidistant: [k1 k2 k3 k4] (OpenCV's fisheye model).
//
// Projection of p_c = (x, y, z), the point resolved in the camera frame c:
//   normalised  s(p) = (x/z, y/z)                                   (docs/derivations.md (D28))
//   none        pixel = (fu s1 + pu, fv s2 + pv)
//   radtan      pixel = cv::projectPoints(p_c, rvec = 0, tvec = 0, K, D)
//   equidistant pixel = cv::fisheye::projectPoints(p_c, rvec = 0, tvec = 0, K, D, alpha = 0)
//   Both are evaluated in closed form (OpenCV's polynomials, written out in pinhole_camera.cpp),
//   with the analytic Jacobian; the tests compare them with OpenCV's own functions and with
//   central differences.
//
// Points that cannot be projected: project() and projectNormalized() return std::nullopt, and leave
// their Jacobian output untouched, exactly when !(z > kMinDepth) -- a point behind the camera, in
// the camera's plane, within kMinDepth of it, or with a NaN depth. They never divide by zero.
// (Validity of a distortion polynomial far outside the calibrated field of view is the caller's
// concern: a radtan polynomial can fold back at large radii; it is still evaluated as OpenCV does.)
//
// Memory layout: model enum, Eigen::Vector4d intrinsics, Eigen::VectorXd coefficients.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace obscal {

enum class DistortionModel { kNone, kRadTan, kEquidistant };

// Kalibr's names: "none", "radtan", "equidistant". Throws InvalidArgument for any other name.
DistortionModel parseDistortionModel(const std::string& kalibr_name);
const char* kalibrName(DistortionModel model);

// Normalised projection s(p) = (p1/p3, p2/p3), J_s_p = [[1/p3, 0, -p1/p3^2],
// [0, 1/p3, -p2/p3^2]] (docs/derivations.md (D28)). std::nullopt when !(p3 > PinholeCamera::kMinDepth).
std::optional<Eigen::Vector2d> projectNormalized(const Eigen::Vector3d& p_c,
                                                 Eigen::Matrix<double, 2, 3>* J_s_p = nullptr);

class PinholeCamera {
 public:
  // Smallest depth (metres, along the optical axis) of a point that is projected.
  static constexpr double kMinDepth = 1e-9;

  // intrinsics = [fu fv pu pv]; distortion_coeffs as listed above. Throws InvalidArgument.
  PinholeCamera(DistortionModel model, const std::vector<double>& intrinsics,
                const std::vector<double>& distortion_coeffs);
  // The same from a Kalibr camchain entry's distortion_model string.
  static PinholeCamera fromKalibr(const std::string& distortion_model, const std::vector<double>& intrinsics,
                                  const std::vector<double>& distortion_coeffs);

  DistortionModel model() const { return model_; }
  // [fu fv pu pv].
  const Eigen::Vector4d& intrinsics() const { return intrinsics_; }
  const Eigen::VectorXd& distortionCoeffs() const { return distortion_coeffs_; }

  // The pixel of p_c, and J_pixel_p_c = d(pixel)/d(p_c) (2x3, additive in p_c). std::nullopt as above.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p_c,
                                         Eigen::Matrix<double, 2, 3>* J_pixel_p_c = nullptr) const;

 private:
  DistortionModel model_;
  Eigen::Vector4d intrinsics_;
  Eigen::VectorXd distortion_coeffs_;
};

}  // namespace obscal
