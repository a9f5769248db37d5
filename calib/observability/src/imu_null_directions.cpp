#include "obscal/observability/imu_null_directions.h"

#include <algorithm>
#include <cmath>

#include "obscal/core/skew.h"

namespace obscal {
namespace {

// sin(0.5 deg): an axis counts as vertical (horizontal) within the default rotation tolerance.
constexpr double kParallelToGravity = 0.0087;

using Kind = NullDirectionKind;

// A symmetry of D89: body frame change (eps, dp), time shift delta, gravity change dg (normal to g).
struct Symmetry {
  MotionClass cause = MotionClass::kGeneral;
  Kind kind = Kind::kTimeOffsetAtConstantInput;
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  Eigen::Vector3d eps = Eigen::Vector3d::Zero();
  Eigen::Vector3d dp = Eigen::Vector3d::Zero();
  double delta = 0.0;
  Eigen::Vector3d dg = Eigen::Vector3d::Zero();
};

// The nominal quantities at the window start that the vectors are made of (r_0 = 0: atWindowOrigin).
struct WindowStart {
  Eigen::Matrix3d C0;
  Eigen::Vector3d v0, omega0, f0, a0, g;
  explicit WindowStart(const ImuSensorWindow& w) {
    const ImuState& x = w.imu.states.front();
    const ImuSample& u = w.imu.samples.front();
    C0 = x.C_ab().matrix();
    v0 = x.v_ba_a();
    omega0 = u.gyro - x.b_gyro;
    f0 = u.accel - x.b_accel;
    g = w.imu.g_a;
    a0 = C0 * f0 + g;
  }
};

// docs/derivations.md (D89): the IMU error (15) of a symmetry, then D's calibration columns.
Eigen::Matrix<double, 15, 1> imuPart(const Symmetry& s, const WindowStart& w) {
  Eigen::Matrix<double, 15, 1> n;
  const Eigen::Vector3d dphi = w.C0 * (s.eps + s.delta * w.omega0);
  n.segment<3>(ImuIndex::kPhi) = dphi;
  n.segment<3>(ImuIndex::kVelocity) = s.delta * w.a0 + w.C0 * w.omega0.cross(s.dp) - dphi.cross(w.v0);
  n.segment<3>(ImuIndex::kPosition) = s.delta * w.v0 + w.C0 * s.dp;
  n.segment<3>(ImuIndex::kBiasGyro) = -w.omega0.cross(s.eps);
  n.segment<3>(ImuIndex::kBiasAccel) =
      s.eps.cross(w.f0) + w.C0.transpose() * s.dg - w.omega0.cross(w.omega0.cross(s.dp));
  return n;
}

NullDirection direction(const Symmetry& s, const Eigen::VectorXd& vector) {
  NullDirection d;
  d.cause = s.cause;
  d.kind = s.kind;
  d.axis = s.axis;
  d.vector = vector;
  return d;
}

// The symmetries of D that the window's motion has (D90-D94).
std::vector<Symmetry> poseSymmetries(const ImuSensorWindow& window, const MotionClassification& classification,
                                     const ImuInputConstancy& input, const Eigen::Matrix<double, 3, 2>& tilt) {
  const MotionConstraints& c = classification.constraints;
  const Eigen::Vector3d g_dir = window.imu.g_a.normalized();
  std::vector<Symmetry> out;
  auto add = [&out](MotionClass cause, Kind kind, const Eigen::Vector3d& axis) {
    Symmetry s;
    s.cause = cause;
    s.kind = kind;
    s.axis = axis;
    out.push_back(s);
    return &out.back();
  };
  const bool rotating = !c.constant_rotation;
  if (!rotating) {
    for (int i = 0; i < 3; ++i) {
      add(MotionClass::kConstantRotation, Kind::kImuPositionAlongBodyAxis, Eigen::Vector3d::Unit(i))->dp =
          Eigen::Vector3d::Unit(i);
    }
    for (int j = 0; j < 2; ++j) {
      add(MotionClass::kConstantRotation, Kind::kGravityTiltAgainstAccelBias, tilt.col(j))->dg = tilt.col(j);
    }
  } else if (c.fixed_rotation_axis) {
    const Eigen::Vector3d& k_b = c.rotation_axis_b;
    const Eigen::Vector3d& k_a = c.rotation_axis_a;
    if (input.constant_rate) {
      for (int i = 0; i < 3; ++i) {
        add(MotionClass::kOneAxisRotation, Kind::kLeverArmAtConstantRate, Eigen::Vector3d::Unit(i))->dp =
            Eigen::Vector3d::Unit(i);
      }
    } else {
      add(MotionClass::kOneAxisRotation, Kind::kImuPositionAlongRotationAxis, k_b)->dp = k_b;
    }
    if (std::abs(k_a.dot(g_dir)) < kParallelToGravity) {
      add(MotionClass::kOneAxisRotation, Kind::kGravityTiltAboutRotationAxis, k_a)->dg = k_a;
    }
    if (!input.constant() && (c.no_translation || c.constant_body_acceleration)) {
      Symmetry* s = add(c.no_translation ? MotionClass::kOneAxisRotationWithoutTranslation
                                         : MotionClass::kConstantBodyAcceleration,
                        Kind::kTurnAboutRotationAxis, k_b);
      s->eps = k_b;
      s->dg = k_a.cross(window.imu.g_a);
    }
  }
  if (input.constant()) {
    for (int i = 0; i < 3; ++i) {
      add(MotionClass::kConstantImuInput, Kind::kAttitudeAgainstExtrinsicRotation, Eigen::Vector3d::Unit(i))->eps =
          Eigen::Vector3d::Unit(i);
    }
    add(MotionClass::kConstantImuInput, Kind::kTimeOffsetAtConstantInput, Eigen::Vector3d::Zero())->delta = 1.0;
  }
  return out;
}

double maxDeviation(const std::vector<Eigen::Vector3d>& x) {
  double worst = 0.0;
  for (const Eigen::Vector3d& v : x) worst = std::max(worst, (v - x.front()).norm());
  return worst;
}

}  // namespace

ImuInputConstancy classifyImuInput(const ImuSensorWindow& window, const MotionTolerances& tolerances) {
  tolerances.validate();
  window.imu.validate();  // at least one input
  const ImuNominalTrajectory& imu = window.imu;
  // The inputs that drive the window: from the first state to the last measurement (at least one).
  const std::size_t end = window.measurements.empty() ? imu.samples.size() : window.measurements.back();
  const std::size_t last = std::clamp<std::size_t>(end, 1, imu.samples.size());
  std::vector<Eigen::Vector3d> omega, f;
  for (std::size_t k = 0; k < last; ++k) {
    omega.push_back(imu.samples[k].gyro - imu.states[k].b_gyro);
    f.push_back(imu.samples[k].accel - imu.states[k].b_accel);
  }
  const double T = toSeconds(imu.t_ns[last] - imu.t_ns.front());
  ImuInputConstancy out;
  out.constant_rate = maxDeviation(omega) * T <= tolerances.rotation_rad;
  out.constant_specific_force = maxDeviation(f) * T * T / 2.0 <= tolerances.translation_m;
  return out;
}

MotionClassification classifyImuWindow(const ImuSensorWindow& window, const MotionTolerances& tolerances) {
  MotionClassification c = classifyMotion(measurementsAsMotion(window), tolerances);
  if (classifyImuInput(window, tolerances).constant()) {
    c.classes.erase(std::remove(c.classes.begin(), c.classes.end(), MotionClass::kGeneral), c.classes.end());
    c.classes.push_back(MotionClass::kConstantImuInput);
  }
  return c;
}

std::vector<NullDirection> imuPoseNullDirections(const ImuSensorWindow& input, const MotionClassification& classification,
                                                 const MotionTolerances& tolerances) {
  const ImuSensorWindow window = atWindowOrigin(input);
  const WindowStart w(window);
  const Eigen::Matrix<double, 3, 2> tilt = gravityTiltAxes(w.g);
  std::vector<NullDirection> out;
  for (const Symmetry& s : poseSymmetries(window, classification, classifyImuInput(window, tolerances), tilt)) {
    Eigen::VectorXd n = Eigen::VectorXd::Zero(ImuSensorColumns::kPoseCount);
    n.head<15>() = imuPart(s, w);
    n.segment<2>(ImuSensorColumns::kPoseGravityTilt) = tilt.transpose() * w.g.cross(s.dg) / w.g.squaredNorm();
    n.segment<3>(ImuSensorColumns::kPoseExtrinsicRotation) = -s.eps;
    n.segment<3>(ImuSensorColumns::kPoseExtrinsicTranslation) = -s.dp;
    n(ImuSensorColumns::kPoseTimeOffset) = -s.delta;
    out.push_back(direction(s, n));
  }
  return out;
}

std::vector<NullDirection> imuPositionNullDirections(const ImuSensorWindow& input,
                                                     const MotionClassification& classification,
                                                     const Eigen::Vector3d& r_cb_b, const MotionTolerances& tolerances) {
  const ImuSensorWindow window = atWindowOrigin(input);
  const WindowStart w(window);
  const ImuInputConstancy constancy = classifyImuInput(window, tolerances);
  std::vector<NullDirection> out;
  // docs/derivations.md (D95): gravity is known, so only the symmetries with dg = 0 remain; the lever
  // arm changes by dr_c + dphi_c x r_cb_b (D61).
  for (const Symmetry& s : poseSymmetries(window, classification, constancy, gravityTiltAxes(w.g))) {
    if (s.dg.norm() > 0.0) continue;
    Eigen::VectorXd n = Eigen::VectorXd::Zero(ImuSensorColumns::kPositionCount);
    n.head<15>() = imuPart(s, w);
    n.segment<3>(ImuSensorColumns::kPositionLeverArm) = -s.dp - s.eps.cross(r_cb_b);
    n(ImuSensorColumns::kPositionTimeOffset) = -s.delta;
    out.push_back(direction(s, n));
  }
  // Without rotation at a constant specific force, a gyro bias along f turns the IMU about the
  // antenna: the antenna stays, the IMU moves on a circle about it, the specific force is unchanged.
  if (classification.constraints.constant_rotation && constancy.constant_specific_force && w.f0.norm() > 0.0) {
    const Eigen::Vector3d axis = w.f0.normalized();
    Eigen::VectorXd n = Eigen::VectorXd::Zero(ImuSensorColumns::kPositionCount);
    n.segment<3>(ImuIndex::kBiasGyro) = axis;
    n.segment<3>(ImuIndex::kVelocity) = w.C0 * axis.cross(r_cb_b);
    NullDirection d;
    d.cause = MotionClass::kConstantBodyAcceleration;
    d.kind = Kind::kHeadingDriftAboutSpecificForce;
    d.axis = axis;
    d.vector = n;
    out.push_back(d);
  }
  return out;
}

std::vector<NullDirection> imuOdometryNullDirections(const ImuSensorWindow& input,
                                                     const MotionClassification& classification,
                                                     const MotionTolerances& tolerances) {
  const ImuSensorWindow window = atWindowOrigin(input);
  const WindowStart w(window);
  std::vector<NullDirection> out;
  auto columns = [](const Eigen::Matrix<double, 15, 1>& imu, const Eigen::Vector3d& dphi_c,
                    const Eigen::Vector3d& dr_c, double dtau) {
    Eigen::VectorXd n = Eigen::VectorXd::Zero(ImuSensorColumns::kOdometryCount);
    n.head<15>() = imu;
    n.segment<3>(ImuSensorColumns::kOdometryExtrinsicRotation) = dphi_c;
    n.segment<3>(ImuSensorColumns::kOdometryExtrinsicTranslation) = dr_c;
    n(ImuSensorColumns::kOdometryTimeOffset) = dtau;
    return n;
  };
  // docs/derivations.md (D96): the gravity change of D is made by turning the world by w.
  for (const Symmetry& s : poseSymmetries(window, classification, classifyImuInput(window, tolerances),
                                          gravityTiltAxes(w.g))) {
    Eigen::Matrix<double, 15, 1> imu = imuPart(s, w);
    imu.segment<3>(ImuIndex::kPhi) += s.dg.cross(w.g) / w.g.squaredNorm();
    out.push_back(direction(s, columns(imu, -s.eps, -s.dp, -s.delta)));
  }
  Symmetry yaw;
  yaw.kind = Kind::kOdometryWorldYaw;
  yaw.axis = w.g.normalized();
  Eigen::Matrix<double, 15, 1> imu = Eigen::Matrix<double, 15, 1>::Zero();
  imu.segment<3>(ImuIndex::kPhi) = yaw.axis;
  out.push_back(direction(yaw, columns(imu, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.0)));
  for (int i = 0; i < 3; ++i) {
    Symmetry position;
    position.kind = Kind::kOdometryWorldPosition;
    position.axis = Eigen::Vector3d::Unit(i);
    imu.setZero();
    imu.segment<3>(ImuIndex::kPosition) = position.axis;
    out.push_back(direction(position, columns(imu, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.0)));
  }
  return out;
}

}  // namespace obscal
