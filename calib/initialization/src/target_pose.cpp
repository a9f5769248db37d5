#include "obscal/initialization/target_pose.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <utility>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "obscal/core/errors.h"
#include "obscal/core/skew.h"

namespace obscal {
namespace {

using Matrix26 = Eigen::Matrix<double, 2, 6>;

// Below this ratio of the spreads of the corners' target positions across and along their main
// direction the corners lie on a line, and the rotation about it is free.
constexpr double kMinSpreadRatio = 1e-3;
// Below this reciprocal condition of J^T J the pose is not determined (D111).
constexpr double kMinReciprocalCondition = 1e-12;
// A second minimum closer than this (squared Mahalanobis distance under the best's covariance) is
// the same minimum reached twice.
constexpr double kDistinctMahalanobis2 = 1.0;
constexpr int kMaxIterations = 50;
// The fold check (D111): how far toward the mirrored pose, in sigmas of the covariance, and the
// smallest accepted ratio of the chi-square rise there to the rise the covariance predicts.
constexpr double kFoldSigmas = 5.0;
constexpr double kMinFoldRatio = 0.6;

struct Fit {
  SE3 T_tc;
  double sum_squared_px = std::numeric_limits<double>::infinity();  // sum_i |e_i|^2
  Matrix6d information = Matrix6d::Zero();                          // J^T J, px^-2 not applied
  SE3 start;                                                        // the IPPE pose it started from
};

void validate(const std::vector<CornerObservation>& corners, const TargetPoseOptions& options) {
  const auto positive = [](double value) { return std::isfinite(value) && value > 0.0; };
  if (!positive(options.pixel_sigma_px) || !positive(options.max_rms_px) || !positive(options.ambiguity_chi2)) {
    std::ostringstream msg;
    msg << "estimateTargetPose: pixel_sigma_px, max_rms_px and ambiguity_chi2 must be finite and > 0 (got "
        << options.pixel_sigma_px << ", " << options.max_rms_px << ", " << options.ambiguity_chi2 << ")";
    throw InvalidArgument(msg.str());
  }
  validateCornerObservations(corners, "estimateTargetPose");
}

// Ratio of the smallest to the largest standard deviation of the corners' in-plane positions.
double spreadRatio(const std::vector<Eigen::Vector3d>& points_t) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector3d& p : points_t) mean += p.head<2>();
  mean /= static_cast<double>(points_t.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector3d& p : points_t) scatter += (p.head<2>() - mean) * (p.head<2>() - mean).transpose();
  const Eigen::Vector2d eigenvalues = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(scatter).eigenvalues();
  return eigenvalues(1) > 0.0 ? std::sqrt(std::max(0.0, eigenvalues(0)) / eigenvalues(1)) : 0.0;
}

// The pixels in normalised coordinates (the inverse of the camera's distortion, step 1).
std::vector<cv::Point2d> normalisedPoints(const std::vector<CornerObservation>& corners, const PinholeCamera& camera) {
  const Eigen::Vector4d& f = camera.intrinsics();
  std::vector<cv::Point2d> pixels, normalised;
  for (const CornerObservation& c : corners) pixels.emplace_back(c.pixel.x(), c.pixel.y());
  const cv::Matx33d K(f(0), 0.0, f(2), 0.0, f(1), f(3), 0.0, 0.0, 1.0);
  std::vector<double> coeffs(camera.distortionCoeffs().data(),
                             camera.distortionCoeffs().data() + camera.distortionCoeffs().size());
  const cv::TermCriteria criteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 50, 1e-12);
  switch (camera.model()) {
    case DistortionModel::kNone:
      for (const cv::Point2d& p : pixels) normalised.emplace_back((p.x - f(2)) / f(0), (p.y - f(3)) / f(1));
      break;
    case DistortionModel::kRadTan:
      cv::undistortPoints(pixels, normalised, K, coeffs, cv::noArray(), cv::noArray(), criteria);
      break;
    case DistortionModel::kEquidistant:
      cv::fisheye::undistortPoints(pixels, normalised, K, coeffs, cv::noArray(), cv::noArray(), criteria);
      break;
  }
  return normalised;
}

// The IPPE poses T_tc of the normalised points (step 2); none when OpenCV finds none.
std::vector<SE3> ippePoses(const std::vector<Eigen::Vector3d>& points_t, const std::vector<cv::Point2d>& normalised) {
  std::vector<cv::Point3d> object;
  for (const Eigen::Vector3d& p : points_t) object.emplace_back(p.x(), p.y(), p.z());
  std::vector<cv::Mat> rvecs, tvecs;
  try {
    cv::solvePnPGeneric(object, normalised, cv::Matx33d::eye(), cv::noArray(), rvecs, tvecs, false, cv::SOLVEPNP_IPPE);
  } catch (const cv::Exception&) {
    return {};  // IPPE refuses degenerate configurations by throwing
  }
  std::vector<SE3> poses;
  for (std::size_t k = 0; k < rvecs.size(); ++k) {
    const Eigen::Vector3d rotation_vector(rvecs[k].at<double>(0), rvecs[k].at<double>(1), rvecs[k].at<double>(2));
    const Eigen::Vector3d r_tc_c(tvecs[k].at<double>(0), tvecs[k].at<double>(1), tvecs[k].at<double>(2));
    if (!rotation_vector.allFinite() || !r_tc_c.allFinite()) continue;
    // OpenCV's pose maps target points into the camera: p_c = C_ct p_t + r_tc_c.
    poses.push_back(SE3(SO3::Exp(rotation_vector), r_tc_c).inverse());
  }
  return poses;
}

// Sum of squared pixel errors at T_tc and, when wanted, J^T J and J^T e for the perturbation of
// globalPoseError (D111); nullopt when a corner does not project.
struct Linearisation {
  double sum_squared_px = 0.0;
  Matrix6d JtJ = Matrix6d::Zero();
  Vector6d Jte = Vector6d::Zero();
};

std::optional<Linearisation> linearise(const SE3& T_tc, const std::vector<Eigen::Vector3d>& points_t,
                                       const std::vector<CornerObservation>& corners, const PinholeCamera& camera) {
  const Eigen::Matrix3d C_T = T_tc.rotation().matrix().transpose();
  Linearisation out;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Eigen::Vector3d l_minus_r = points_t[i] - T_tc.translation();
    Eigen::Matrix<double, 2, 3> J_y_p;
    const std::optional<Eigen::Vector2d> y = camera.project(C_T * l_minus_r, &J_y_p);
    if (!y) return std::nullopt;
    const Eigen::Vector2d e = corners[i].pixel - *y;
    // D111: p = C^T (l - r), dp/d(dphi, dr) = C^T [(l - r)^x, -I].
    Matrix26 J;
    J.leftCols<3>() = J_y_p * C_T * skew(l_minus_r);
    J.rightCols<3>() = -J_y_p * C_T;
    out.sum_squared_px += e.squaredNorm();
    out.JtJ += J.transpose() * J;
    out.Jte += J.transpose() * e;
  }
  return out;
}

SE3 perturbed(const SE3& T_tc, const Vector6d& d) {
  return SE3(SO3::Exp(d.head<3>()) * T_tc.rotation(), T_tc.translation() + d.tail<3>());
}

// Levenberg-Marquardt from T_tc (step 3): e ~ e - J d, so d = (J^T J + lambda diag)^-1 J^T e.
Fit refine(SE3 T_tc, const std::vector<Eigen::Vector3d>& points_t, const std::vector<CornerObservation>& corners,
           const PinholeCamera& camera) {
  std::optional<Linearisation> current = linearise(T_tc, points_t, corners, camera);
  if (!current) return {};
  double lambda = 1e-3;
  for (int iteration = 0; iteration < kMaxIterations && lambda < 1e10; ++iteration) {
    Matrix6d damped = current->JtJ;
    damped.diagonal() *= 1.0 + lambda;
    const Vector6d d = damped.ldlt().solve(current->Jte);
    if (!d.allFinite()) break;
    // Converged when the linear model promises no decrease above a relative 1e-12 (or 1e-18 px^2 on
    // exact pixels): Gauss-Newton converges quadratically from IPPE's start, in a few iterations, and
    // a step rejected there is round-off, not a reason to damp further.
    const double promised = d.dot(2.0 * current->Jte - current->JtJ * d);
    if (promised <= 1e-12 * current->sum_squared_px + 1e-18) break;
    const SE3 candidate = perturbed(T_tc, d);
    const std::optional<Linearisation> next = linearise(candidate, points_t, corners, camera);
    if (!next || next->sum_squared_px > current->sum_squared_px) {
      lambda *= 10.0;
      continue;
    }
    T_tc = candidate;
    current = next;
    lambda = std::max(1e-9, lambda / 10.0);
  }
  return {T_tc, current->sum_squared_px, current->JtJ, SE3()};
}

TargetPose refuse(TargetPose pose, TargetPoseRefusal refusal, std::string reason) {
  pose.ok = false;
  pose.refusal = refusal;
  pose.reason = std::move(reason);
  return pose;
}

}  // namespace

TargetPose estimateTargetPose(const std::vector<CornerObservation>& corners, const CalibrationTarget& target,
                              const PinholeCamera& camera, const TargetPoseOptions& options) {
  validate(corners, options);
  TargetPose pose;
  pose.corners = static_cast<int>(corners.size());
  std::vector<Eigen::Vector3d> points_t;
  for (const CornerObservation& c : corners) points_t.push_back(target.corner(c.id));  // OutOfRange
  if (pose.corners < TargetPose::kMinCorners) {
    return refuse(pose, TargetPoseRefusal::kTooFewCorners,
                  std::to_string(pose.corners) + " corners, a pose needs at least " +
                      std::to_string(TargetPose::kMinCorners));
  }
  if (spreadRatio(points_t) < kMinSpreadRatio) {
    return refuse(pose, TargetPoseRefusal::kDegenerate, "the corners lie on a line of the target");
  }
  std::vector<Fit> fits;
  for (const SE3& start : ippePoses(points_t, normalisedPoints(corners, camera))) {
    fits.push_back(refine(start, points_t, corners, camera));
    fits.back().start = start;
  }
  std::sort(fits.begin(), fits.end(), [](const Fit& a, const Fit& b) { return a.sum_squared_px < b.sum_squared_px; });
  if (fits.empty() || !std::isfinite(fits.front().sum_squared_px)) {
    return refuse(pose, TargetPoseRefusal::kDegenerate, "no pose: IPPE found none with the target in front");
  }
  const Fit& best = fits.front();
  const double variance = options.pixel_sigma_px * options.pixel_sigma_px;
  pose.T_tc = best.T_tc;
  pose.rms_px = std::sqrt(best.sum_squared_px / pose.corners);
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(best.information);
  const Eigen::Matrix<double, 6, 1> lambdas = eigen.eigenvalues();
  if (!(lambdas(5) > 0.0) || lambdas(0) < kMinReciprocalCondition * lambdas(5)) {
    return refuse(pose, TargetPoseRefusal::kDegenerate, "the pose is not determined by the corners (J^T J singular)");
  }
  // sigma^2 (J^T J)^-1 from the eigen-decomposition, symmetric by construction (D111).
  pose.covariance = variance * eigen.eigenvectors() * lambdas.cwiseInverse().asDiagonal() *
                    eigen.eigenvectors().transpose();
  // Pixels the pose cannot explain (wrong ids or intrinsics) first: the checks below assume the model.
  if (pose.rms_px > options.max_rms_px) {
    std::ostringstream msg;
    msg << "reprojection RMS " << pose.rms_px << " px above the limit " << options.max_rms_px << " px";
    return refuse(pose, TargetPoseRefusal::kReprojection, msg.str());
  }
  if (fits.size() > 1 && std::isfinite(fits[1].sum_squared_px)) {
    const double chi2_gap = (fits[1].sum_squared_px - best.sum_squared_px) / variance;
    const Vector6d d = globalPoseError(fits[1].T_tc, best.T_tc);
    const double mahalanobis2 = d.dot(best.information * d) / variance;
    if (chi2_gap < options.ambiguity_chi2 && mahalanobis2 > kDistinctMahalanobis2) {
      std::ostringstream msg;
      msg << "ambiguous: the other planar pose fits within chi-square " << chi2_gap << " of the best, "
          << std::sqrt(mahalanobis2) << " sigma away";
      return refuse(pose, TargetPoseRefusal::kAmbiguous, msg.str());
    }
  }
  if (fits.size() > 1) {
    // Toward the other side of the planar ambiguity the cost of a weak-perspective view flattens (a
    // fold): the covariance then understates the error. The direction is that of the mirrored IPPE
    // start (of the two starts, the one farther from the best); the rise is taken kFoldSigmas out,
    // or at the mirror if it is closer (D111).
    const auto mahalanobis2Of = [&](const SE3& T) {
      const Vector6d d = globalPoseError(T, best.T_tc);
      return d.dot(best.information * d) / variance;
    };
    const SE3& mirror = mahalanobis2Of(fits[0].start) > mahalanobis2Of(fits[1].start) ? fits[0].start : fits[1].start;
    const double distance2 = mahalanobis2Of(mirror);
    const double s = distance2 > kFoldSigmas * kFoldSigmas ? kFoldSigmas / std::sqrt(distance2) : 1.0;
    const Vector6d step = s * globalPoseError(mirror, best.T_tc);
    const std::optional<Linearisation> there = linearise(perturbed(best.T_tc, step), points_t, corners, camera);
    const double rise = there ? (there->sum_squared_px - best.sum_squared_px) / variance
                              : std::numeric_limits<double>::infinity();
    const double expected = s * s * distance2;
    if (rise < kMinFoldRatio * expected) {
      std::ostringstream msg;
      msg << "not determined to first order: toward the mirrored pose the reprojection chi-square rises by "
          << rise << " where the covariance predicts " << expected;
      return refuse(pose, TargetPoseRefusal::kNonlinear, msg.str());
    }
  }
  pose.ok = true;
  return pose;
}

}  // namespace obscal
