#include "obscal/observability/null_directions.h"

#include <cmath>
#include <cstdio>

#include <Eigen/SVD>

#include "obscal/core/skew.h"

namespace obscal {
namespace {

using Vector13d = Eigen::Matrix<double, 13, 1>;

Vector13d stack(const Eigen::Vector3d& phi_b, const Eigen::Vector3d& r_b, const Eigen::Vector3d& phi_c,
                const Eigen::Vector3d& r_c, double tau) {
  Vector13d n;
  n << phi_b, r_b, phi_c, r_c, tau;
  return n;
}

std::string vec(const Eigen::Vector3d& v) {
  // Components that round to zero print as 0.000, not -0.000.
  const auto clean = [](double x) { return std::abs(x) < 5e-4 ? 0.0 : x; };
  char buf[96];
  std::snprintf(buf, sizeof(buf), "(%.3f, %.3f, %.3f)", clean(v.x()), clean(v.y()), clean(v.z()));
  return buf;
}

}  // namespace

std::vector<NullDirection> globalPoseNullDirections(const std::vector<MotionSample>& window,
                                                    const MotionClassification& classification) {
  const MotionConstraints& c = classification.constraints;
  const Eigen::Matrix3d C0 = window.front().T_ab.rotation().matrix();
  const Eigen::Vector3d z = Eigen::Vector3d::Zero();
  const Eigen::Vector3d& k_b = c.rotation_axis_b;
  const Eigen::Vector3d& k_a = c.rotation_axis_a;
  const Eigen::Vector3d& omega = c.mean_omega_ba_b;
  std::vector<NullDirection> out;
  auto add = [&out](MotionClass cause, const std::string& meaning, const std::string& advice, const Vector13d& n) {
    NullDirection d;
    d.cause = cause;
    d.meaning = meaning;
    d.advice = advice;
    d.vector = n;
    out.push_back(d);
  };

  for (MotionClass cls : classification.classes) {
    switch (cls) {
      case MotionClass::kOneAxisRotation:
        add(cls, "robot position and extrinsic translation shift together along the rotation axis " + vec(k_b) + " (body)",
            "rotate about a second axis", stack(z, -k_a, z, k_b, 0.0));
        break;
      case MotionClass::kConstantAngularAndLinearVelocity:
        if (c.constant_body_velocity) {
          // T_ab(t + tau) = T_ab(t) Exp(xi tau): a time shift equals moving the sensor along the twist.
          add(cls, "time offset trades against moving the extrinsic along the constant body twist (rotation about " +
                       vec(omega) + ", translation along " + vec(c.mean_v_ba_b) + ")",
              "change speed and turn rate", stack(z, z, -omega, -c.mean_v_ba_b, 1.0));
          const Eigen::Vector3d p_b = omega.cross(c.mean_v_ba_b) / omega.squaredNorm();
          const Eigen::Vector3d p_a = C0 * p_b;
          add(cls, "robot pose and extrinsic rotate against each other about the screw axis through " + vec(p_b) +
                       " along " + vec(k_b) + " (body)",
              "vary the turn rate relative to the speed, or rotate about a second axis",
              stack(k_a, p_a.cross(k_a), -k_b, -p_b.cross(k_b), 0.0));
        }
        if (c.constant_world_velocity) {
          add(cls, "time offset trades against robot position along the velocity " + vec(c.mean_v_ba_a) +
                       " and extrinsic rotation about " + vec(omega),
              "change speed", stack(z, -c.mean_v_ba_a, -omega, z, 1.0));
        }
        break;
      case MotionClass::kConstantRotation:
        for (int i = 0; i < 3; ++i) {
          const Eigen::Vector3d e = Eigen::Vector3d::Unit(i);
          add(cls, "robot position and extrinsic translation shift together along body axis " + vec(e) +
                       ": without rotation the lever arm is not seen",
              "rotate, about at least two axes", stack(z, C0 * e, z, -e, 0.0));
        }
        break;
      case MotionClass::kOneAxisTranslationWithoutRotation: {
        const Eigen::Vector3d& k = c.translation_axis_a;
        add(cls, "robot orientation and extrinsic rotation turn opposite ways about the line of travel " + vec(k) + " (world)",
            "rotate, or leave the line", stack(k, z, -(C0.transpose() * k), z, 0.0));
        break;
      }
      case MotionClass::kConstantVelocityWithoutRotation:
        add(cls, "time offset trades against robot position along the velocity " + vec(c.mean_v_ba_a),
            "change speed", stack(z, -c.mean_v_ba_a, z, z, 1.0));
        break;
      case MotionClass::kOneAxisRotationWithoutTranslation:
        add(cls, "robot orientation and extrinsic rotation turn opposite ways about the rotation axis " + vec(k_b) + " (body)",
            "translate", stack(-k_a, z, k_b, z, 0.0));
        break;
      case MotionClass::kConstantAngularVelocityWithoutTranslation:
        add(cls, "time offset trades against robot orientation about the rotation axis " + vec(k_b) + " (body)",
            "change the rotation rate", stack(-(C0 * omega), z, z, z, 1.0));
        break;
      case MotionClass::kNoMotion:
        add(cls, "time offset: nothing moves, so no delay is seen", "move", stack(z, z, z, z, 1.0));
        for (int i = 0; i < 3; ++i) {
          const Eigen::Vector3d e = Eigen::Vector3d::Unit(i);
          add(cls, "robot orientation and extrinsic rotation turn opposite ways about body axis " + vec(e),
              "move: translate and rotate", stack(C0 * e, z, -e, z, 0.0));
        }
        break;
      case MotionClass::kGeneral:
      case MotionClass::kConstantBodyAcceleration:  // no null direction with a pose sensor
        break;
    }
  }
  return out;
}

std::vector<NullDirection> globalPositionNullDirections(const std::vector<MotionSample>& window,
                                                        const MotionClassification& classification,
                                                        const Eigen::Vector3d& r_cb_b) {
  std::vector<NullDirection> out = globalPoseNullDirections(window, classification);
  for (NullDirection& d : out) {
    Eigen::VectorXd b(10);
    // The SE(3) split perturbation rotates r_cb_b with C_bc: dr_cb_b = dr_c + dphi_c x r_cb_b.
    b << d.vector.segment<6>(0), d.vector.segment<3>(9) - skew(r_cb_b) * d.vector.segment<3>(6), d.vector(12);
    d.vector = b;
  }
  return out;
}

int matchNullDirections(const ObservabilityAnalysis& analysis, std::vector<NullDirection>* directions) {
  std::vector<Eigen::VectorXd> matched;
  for (NullDirection& d : *directions) {
    const Eigen::VectorXd n = d.vector.cwiseQuotient(analysis.column_scale).normalized();
    const Eigen::VectorXd residual = n - analysis.nullspace * (analysis.nullspace.transpose() * n);
    d.in_nullspace = analysis.nullity > 0 && residual.norm() < 1e-6;
    if (d.in_nullspace) matched.push_back(n);
  }
  if (matched.empty()) return analysis.nullity;
  Eigen::MatrixXd M(analysis.column_scale.size(), static_cast<Eigen::Index>(matched.size()));
  for (std::size_t j = 0; j < matched.size(); ++j) M.col(static_cast<Eigen::Index>(j)) = matched[j];
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(M);
  int explained = 0;
  for (Eigen::Index i = 0; i < svd.singularValues().size(); ++i) explained += svd.singularValues()(i) > 1e-6 ? 1 : 0;
  return analysis.nullity - explained;
}

bool touchesColumns(const NullDirection& direction, int offset, int size, const Eigen::VectorXd& column_scale) {
  const Eigen::VectorXd n = direction.vector.cwiseQuotient(column_scale).normalized();
  return n.segment(offset, size).norm() > 1e-6;
}

}  // namespace obscal
