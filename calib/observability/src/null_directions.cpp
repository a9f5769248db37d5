#include "obscal/observability/null_directions.h"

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

}  // namespace

const std::vector<NullDirectionKind>& allNullDirectionKinds() {
  using Kind = NullDirectionKind;
  static const std::vector<NullDirectionKind> kinds{
      Kind::kPositionAlongRotationAxis,     Kind::kTimeOffsetAlongBodyTwist,     Kind::kRotationAboutScrewAxis,
      Kind::kTimeOffsetAlongVelocityAndRotation, Kind::kPositionAlongBodyAxis, Kind::kOrientationAboutLineOfTravel,
      Kind::kTimeOffsetAlongVelocity,       Kind::kOrientationAboutRotationAxis, Kind::kTimeOffsetAboutRotationAxis,
      Kind::kTimeOffsetWithoutMotion,       Kind::kOrientationAboutBodyAxis,     Kind::kScenePosition,
      Kind::kSceneYaw,                      Kind::kScale,                        Kind::kSceneAttitude,
      Kind::kImuPositionAlongBodyAxis,      Kind::kImuPositionAlongRotationAxis, Kind::kVerticalTurn,
      Kind::kGravityTiltAgainstAccelBias,   Kind::kAttitudeAgainstExtrinsicRotation, Kind::kTimeOffsetAtConstantInput,
      Kind::kGravityTiltAboutRotationAxis,  Kind::kLeverArmAtConstantRate,       Kind::kTurnAboutRotationAxis,
      Kind::kHeadingDriftAboutSpecificForce, Kind::kOdometryWorldYaw,            Kind::kOdometryWorldPosition};
  return kinds;
}

std::vector<NullDirection> globalPoseNullDirections(const std::vector<MotionSample>& window,
                                                    const MotionClassification& classification) {
  const MotionConstraints& c = classification.constraints;
  const Eigen::Matrix3d C0 = window.front().T_ab.rotation().matrix();
  const Eigen::Vector3d z = Eigen::Vector3d::Zero();
  const Eigen::Vector3d& k_b = c.rotation_axis_b;
  const Eigen::Vector3d& k_a = c.rotation_axis_a;
  const Eigen::Vector3d& omega = c.mean_omega_ba_b;
  std::vector<NullDirection> out;
  using Kind = NullDirectionKind;
  auto add = [&out](MotionClass cause, Kind kind, const Eigen::Vector3d& axis, const Eigen::Vector3d& other,
                    const Vector13d& n) {
    NullDirection d;
    d.cause = cause;
    d.kind = kind;
    d.axis = axis;
    d.other = other;
    d.vector = n;
    out.push_back(d);
  };

  for (MotionClass cls : classification.classes) {
    switch (cls) {
      case MotionClass::kOneAxisRotation:
        add(cls, Kind::kPositionAlongRotationAxis, k_b, z, stack(z, -k_a, z, k_b, 0.0));
        break;
      case MotionClass::kConstantAngularAndLinearVelocity:
        if (c.constant_body_velocity) {
          // T_ab(t + tau) = T_ab(t) Exp(xi tau): a time shift equals moving the sensor along the twist.
          add(cls, Kind::kTimeOffsetAlongBodyTwist, omega, c.mean_v_ba_b, stack(z, z, -omega, -c.mean_v_ba_b, 1.0));
          const Eigen::Vector3d p_b = omega.cross(c.mean_v_ba_b) / omega.squaredNorm();
          const Eigen::Vector3d p_a = C0 * p_b;
          add(cls, Kind::kRotationAboutScrewAxis, k_b, p_b, stack(k_a, p_a.cross(k_a), -k_b, -p_b.cross(k_b), 0.0));
        }
        if (c.constant_world_velocity) {
          add(cls, Kind::kTimeOffsetAlongVelocityAndRotation, c.mean_v_ba_a, omega,
              stack(z, -c.mean_v_ba_a, -omega, z, 1.0));
        }
        break;
      case MotionClass::kConstantRotation:
        for (int i = 0; i < 3; ++i) {
          const Eigen::Vector3d e = Eigen::Vector3d::Unit(i);
          add(cls, Kind::kPositionAlongBodyAxis, e, z, stack(z, C0 * e, z, -e, 0.0));
        }
        break;
      case MotionClass::kOneAxisTranslationWithoutRotation: {
        const Eigen::Vector3d& k = c.translation_axis_a;
        add(cls, Kind::kOrientationAboutLineOfTravel, k, z, stack(k, z, -(C0.transpose() * k), z, 0.0));
        break;
      }
      case MotionClass::kConstantVelocityWithoutRotation:
        add(cls, Kind::kTimeOffsetAlongVelocity, c.mean_v_ba_a, z, stack(z, -c.mean_v_ba_a, z, z, 1.0));
        break;
      case MotionClass::kOneAxisRotationWithoutTranslation:
        add(cls, Kind::kOrientationAboutRotationAxis, k_b, z, stack(-k_a, z, k_b, z, 0.0));
        break;
      case MotionClass::kConstantAngularVelocityWithoutTranslation:
        add(cls, Kind::kTimeOffsetAboutRotationAxis, k_b, z, stack(-(C0 * omega), z, z, z, 1.0));
        break;
      case MotionClass::kNoMotion:
        add(cls, Kind::kTimeOffsetWithoutMotion, z, z, stack(z, z, z, z, 1.0));
        for (int i = 0; i < 3; ++i) {
          const Eigen::Vector3d e = Eigen::Vector3d::Unit(i);
          add(cls, Kind::kOrientationAboutBodyAxis, e, z, stack(C0 * e, z, -e, z, 0.0));
        }
        break;
      case MotionClass::kGeneral:
      case MotionClass::kConstantBodyAcceleration:  // no null direction with a pose sensor
      case MotionClass::kConstantImuInput:          // only the IMU configurations' classification has it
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
