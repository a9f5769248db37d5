// Reading obscal_calibrate's result files (docs/calibrate.md, "Result") and comparing them with a
// truth.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "obscal/core/se3.h"
#include "tool_run.h"

namespace obscal::test {

inline nlohmann::json readJson(const std::string& path) { return nlohmann::json::parse(readText(path)); }

// T_body_sensor from its quaternion (x y z w) and translation.
inline SE3 extrinsicOf(const nlohmann::json& result) {
  const auto& q = result.at("T_body_sensor_quaternion_xyzw");
  const auto& r = result.at("T_body_sensor_translation");
  const Eigen::Quaterniond quaternion(q[3].get<double>(), q[0].get<double>(), q[1].get<double>(), q[2].get<double>());
  return SE3(SO3::fromQuaternion(quaternion.normalized()),
             Eigen::Vector3d(r[0].get<double>(), r[1].get<double>(), r[2].get<double>()));
}

inline Eigen::Vector3d vector3Of(const nlohmann::json& array) {
  return Eigen::Vector3d(array[0].get<double>(), array[1].get<double>(), array[2].get<double>());
}

// The rotation error Log(C_estimate C_truth^T) in rad: the left perturbation the covariance is in.
inline Eigen::Vector3d rotationError(const SE3& estimate, const SE3& truth) {
  return (estimate.rotation() * truth.rotation().inverse()).Log();
}

}  // namespace obscal::test
