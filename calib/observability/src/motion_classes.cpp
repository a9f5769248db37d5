#include "obscal/observability/motion_classes.h"

#include <algorithm>
#include <cmath>

#include <Eigen/SVD>

#include "obscal/core/errors.h"

namespace obscal {
namespace {

// Principal direction of a set of vectors (first left singular vector); `fallback` if all vanish.
Eigen::Vector3d principalDirection(const std::vector<Eigen::Vector3d>& vectors, const Eigen::Vector3d& fallback) {
  Eigen::Matrix3Xd M(3, static_cast<Eigen::Index>(vectors.size()));
  for (std::size_t k = 0; k < vectors.size(); ++k) M.col(static_cast<Eigen::Index>(k)) = vectors[k];
  if (M.norm() == 0.0) return fallback;
  Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(M, Eigen::ComputeFullU);
  return svd.matrixU().col(0);
}

double maxPerpendicular(const std::vector<Eigen::Vector3d>& vectors, const Eigen::Vector3d& axis) {
  double worst = 0.0;
  for (const Eigen::Vector3d& v : vectors) worst = std::max(worst, (v - axis.dot(v) * axis).norm());
  return worst;
}

// How far the motion departs from x being constant (the time-weighted mean of x, returned).
template <typename Get>
double integratedDeviation(const std::vector<MotionSample>& w, Get get, Eigen::Vector3d* mean_out) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  double total = 0.0;
  for (std::size_t k = 0; k + 1 < w.size(); ++k) {
    const double h = toSeconds(w[k + 1].t_ns - w[k].t_ns);
    mean += 0.5 * h * (get(k) + get(k + 1));
    total += h;
  }
  mean /= total;
  // The largest excursion of the running integral of (x - mean): the position (or angle) by which
  // the motion departs from the constant-rate one. Integrating the vector, not its norm, lets the
  // sample-to-sample noise of differentiated poses cancel, so noise alone does not break the class.
  Eigen::Vector3d running = Eigen::Vector3d::Zero();
  double deviation = 0.0;
  for (std::size_t k = 0; k + 1 < w.size(); ++k) {
    const double h = toSeconds(w[k + 1].t_ns - w[k].t_ns);
    running += 0.5 * h * ((get(k) - mean) + (get(k + 1) - mean));
    deviation = std::max(deviation, running.norm());
  }
  *mean_out = mean;
  return deviation;
}

}  // namespace

void MotionTolerances::validate() const {
  if (!std::isfinite(rotation_rad) || rotation_rad <= 0.0 || !std::isfinite(translation_m) || translation_m <= 0.0) {
    throw InvalidArgument("MotionTolerances: rotation_rad and translation_m must be finite and > 0");
  }
}

std::string motionClassName(MotionClass c) {
  switch (c) {
    case MotionClass::kGeneral: return "general";
    case MotionClass::kOneAxisRotation: return "one_axis_rotation";
    case MotionClass::kConstantAngularAndLinearVelocity: return "constant_angular_and_linear_velocity";
    case MotionClass::kConstantRotation: return "constant_rotation";
    case MotionClass::kOneAxisTranslationWithoutRotation: return "one_axis_translation_without_rotation";
    case MotionClass::kConstantVelocityWithoutRotation: return "constant_velocity_without_rotation";
    case MotionClass::kOneAxisRotationWithoutTranslation: return "one_axis_rotation_without_translation";
    case MotionClass::kConstantAngularVelocityWithoutTranslation: return "constant_angular_velocity_without_translation";
    case MotionClass::kNoMotion: return "no_motion";
    case MotionClass::kConstantBodyAcceleration: return "constant_body_acceleration";
    case MotionClass::kConstantImuInput: return "constant_imu_input";
  }
  throw InvalidArgument("motionClassName: unknown class");
}

std::string motionClassDescription(MotionClass c) {
  switch (c) {
    case MotionClass::kGeneral: return "general motion";
    case MotionClass::kOneAxisRotation: return "1-axis rotation with 3-axis translation";
    case MotionClass::kConstantAngularAndLinearVelocity: return "constant angular and linear velocity";
    case MotionClass::kConstantRotation: return "constant rotation";
    case MotionClass::kOneAxisTranslationWithoutRotation: return "1-axis translation without rotation";
    case MotionClass::kConstantVelocityWithoutRotation: return "constant velocity without rotation";
    case MotionClass::kOneAxisRotationWithoutTranslation: return "1-axis rotation without translation";
    case MotionClass::kConstantAngularVelocityWithoutTranslation: return "constant angular velocity without translation";
    case MotionClass::kNoMotion: return "no motion";
    case MotionClass::kConstantBodyAcceleration: return "constant body-frame acceleration";
    case MotionClass::kConstantImuInput: return "constant IMU input (body rate and specific force)";
  }
  throw InvalidArgument("motionClassDescription: unknown class");
}

bool MotionClassification::has(MotionClass c) const { return std::find(classes.begin(), classes.end(), c) != classes.end(); }

MotionClassification classifyMotion(const std::vector<MotionSample>& w, const MotionTolerances& tol) {
  validateWindow(w);
  tol.validate();
  MotionClassification out;
  MotionConstraints& c = out.constraints;
  const std::size_t n = w.size();
  const double duration = toSeconds(w.back().t_ns - w.front().t_ns);
  const SO3& C0 = w.front().T_ab.rotation();
  const Eigen::Vector3d r0 = w.front().T_ab.translation();

  std::vector<Eigen::Vector3d> rotation_vectors, displacements;
  double max_angle = 0.0, max_distance = 0.0;
  for (const MotionSample& s : w) {
    rotation_vectors.push_back((C0.inverse() * s.T_ab.rotation()).Log());
    displacements.push_back(s.T_ab.translation() - r0);
    max_angle = std::max(max_angle, rotation_vectors.back().norm());
    max_distance = std::max(max_distance, displacements.back().norm());
  }
  c.constant_rotation = max_angle <= tol.rotation_rad;
  c.rotation_axis_b = principalDirection(rotation_vectors, Eigen::Vector3d::UnitZ());
  c.rotation_axis_a = C0.matrix() * c.rotation_axis_b;
  c.fixed_rotation_axis = c.constant_rotation || maxPerpendicular(rotation_vectors, c.rotation_axis_b) <= tol.rotation_rad;
  c.no_translation = max_distance <= tol.translation_m;
  c.translation_axis_a = principalDirection(displacements, Eigen::Vector3d::UnitX());
  c.one_axis_translation = maxPerpendicular(displacements, c.translation_axis_a) <= tol.translation_m;

  c.constant_angular_velocity =
      integratedDeviation(w, [&](std::size_t k) { return w[k].twist.omega_ba_b; }, &c.mean_omega_ba_b) <= tol.rotation_rad;
  c.constant_body_velocity =
      integratedDeviation(w, [&](std::size_t k) { return w[k].twist.v_ba_b; }, &c.mean_v_ba_b) <= tol.translation_m;
  c.constant_world_velocity =
      integratedDeviation(w, [&](std::size_t k) { return w[k].v_ba_a(); }, &c.mean_v_ba_a) <= tol.translation_m;

  // Body acceleration from central differences of the world velocity at the interior samples (a
  // one-sided difference at the ends would be first-order and report a rotating acceleration as
  // varying).
  std::vector<Eigen::Vector3d> a_b;
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const Eigen::Vector3d a_a = (w[k + 1].v_ba_a() - w[k - 1].v_ba_a()) / toSeconds(w[k + 1].t_ns - w[k - 1].t_ns);
    a_b.push_back(w[k].T_ab.rotation().matrix().transpose() * a_a);
  }
  Eigen::Vector3d mean_a = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& a : a_b) mean_a += a / static_cast<double>(a_b.size());
  double max_a = 0.0;
  for (const Eigen::Vector3d& a : a_b) max_a = std::max(max_a, (a - mean_a).norm());
  c.mean_a_ba_b = mean_a;
  c.constant_body_acceleration = max_a * duration * duration / 2.0 <= tol.translation_m;

  auto add = [&out](bool holds, MotionClass cls) {
    if (holds) out.classes.push_back(cls);
  };
  const bool rotating = !c.constant_rotation;
  add(c.fixed_rotation_axis && rotating, MotionClass::kOneAxisRotation);
  add(rotating && c.constant_angular_velocity && (c.constant_body_velocity || c.constant_world_velocity),
      MotionClass::kConstantAngularAndLinearVelocity);
  add(c.constant_rotation, MotionClass::kConstantRotation);
  add(c.constant_rotation && c.one_axis_translation && !c.no_translation,
      MotionClass::kOneAxisTranslationWithoutRotation);
  add(c.constant_rotation && c.constant_world_velocity && !c.no_translation,
      MotionClass::kConstantVelocityWithoutRotation);
  add(rotating && c.fixed_rotation_axis && c.no_translation, MotionClass::kOneAxisRotationWithoutTranslation);
  add(rotating && c.constant_angular_velocity && c.no_translation,
      MotionClass::kConstantAngularVelocityWithoutTranslation);
  add(c.constant_rotation && c.no_translation, MotionClass::kNoMotion);
  add(c.constant_body_acceleration, MotionClass::kConstantBodyAcceleration);
  if (out.classes.empty()) out.classes.push_back(MotionClass::kGeneral);
  return out;
}

std::vector<std::string> vinsCases(const MotionClassification& classification) {
  std::vector<std::string> cases;
  if (classification.has(MotionClass::kConstantBodyAcceleration)) cases.push_back("constant_acceleration");
  if (classification.has(MotionClass::kConstantRotation)) cases.push_back("constant_rotation");
  if (cases.empty()) cases.push_back("general");
  return cases;
}

}  // namespace obscal
