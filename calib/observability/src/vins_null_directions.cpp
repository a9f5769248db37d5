#include "obscal/observability/vins_null_directions.h"

#include "obscal/core/skew.h"

namespace obscal {
namespace {

// sin(0.5 deg): the rotation axis counts as vertical within the default rotation tolerance.
constexpr double kParallelToGravity = 0.0087;

struct VinsVector {
  explicit VinsVector(std::size_t landmarks) : n(Eigen::VectorXd::Zero(VinsColumns::count(landmarks))), L(landmarks) {}
  Eigen::VectorXd n;
  std::size_t L;
  auto phi() { return n.segment<3>(0); }
  auto v() { return n.segment<3>(3); }
  auto r() { return n.segment<3>(6); }
  auto ba() { return n.segment<3>(12); }
  auto phi_c() { return n.segment<3>(VinsColumns::extrinsicRotation(L)); }
  auto l(std::size_t j) { return n.segment<3>(VinsColumns::kLandmarks + 3 * static_cast<int>(j)); }
  auto r_c() { return n.segment<3>(VinsColumns::extrinsicTranslation(L)); }
};

}  // namespace

std::vector<NullDirection> vinsNullDirections(const VinsScene& scene, const std::vector<std::size_t>& used,
                                              const SE3& T_bc, const MotionClassification& classification) {
  const std::size_t L = used.size();
  const ImuState& x0 = scene.imu.states.front();
  const Eigen::Matrix3d C0 = x0.C_ab().matrix();
  const Eigen::Vector3d g = scene.imu.g_a;
  std::vector<NullDirection> out;
  using Kind = NullDirectionKind;
  auto add = [&out](MotionClass cause, Kind kind, const VinsVector& v,
                    const Eigen::Vector3d& axis = Eigen::Vector3d::Zero()) {
    NullDirection d;
    d.cause = cause;
    d.kind = kind;
    d.axis = axis;
    d.vector = v.n;
    out.push_back(d);
  };

  for (int i = 0; i < 3; ++i) {
    VinsVector v(L);
    v.r() = Eigen::Vector3d::Unit(i);
    for (std::size_t j = 0; j < L; ++j) v.l(j) = Eigen::Vector3d::Unit(i);
    add(MotionClass::kGeneral, Kind::kScenePosition, v);
  }
  {
    VinsVector v(L);
    v.phi() = g.normalized();
    for (std::size_t j = 0; j < L; ++j) v.l(j) = g.normalized().cross(scene.landmarks_a[used[j]]);
    add(MotionClass::kGeneral, Kind::kSceneYaw, v);
  }
  if (classification.has(MotionClass::kConstantBodyAcceleration)) {
    VinsVector v(L);
    const Eigen::Vector3d a_b = scene.imu.samples.front().accel - x0.b_accel + C0.transpose() * g;
    v.v() = x0.v_ba_a();
    v.r() = x0.r_ba_a();
    v.ba() = -a_b;
    for (std::size_t j = 0; j < L; ++j) v.l(j) = scene.landmarks_a[used[j]];
    v.r_c() = T_bc.translation();
    add(MotionClass::kConstantBodyAcceleration, Kind::kScale, v);
  }
  if (classification.has(MotionClass::kConstantRotation)) {
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d u = Eigen::Vector3d::Unit(i);
      VinsVector attitude(L);
      attitude.phi() = u;
      attitude.ba() = C0.transpose() * skew(g) * u;
      for (std::size_t j = 0; j < L; ++j) attitude.l(j) = u.cross(scene.landmarks_a[used[j]]);
      add(MotionClass::kConstantRotation, Kind::kSceneAttitude, attitude, u);
      VinsVector lever(L);
      lever.r() = -C0 * u;
      lever.r_c() = u;
      add(MotionClass::kConstantRotation, Kind::kImuPositionAlongBodyAxis, lever, u);
    }
  } else if (classification.has(MotionClass::kOneAxisRotation)) {
    const MotionConstraints& c = classification.constraints;
    // About gravity, C^T g is constant, so a constant body acceleration is a constant specific force
    // f; turning the body by -k_a against the camera then changes the specific force by the constant
    // k_b x f, which the accelerometer bias absorbs.
    if (classification.has(MotionClass::kConstantBodyAcceleration) &&
        c.rotation_axis_a.cross(g.normalized()).norm() < kParallelToGravity) {
      VinsVector turn(L);
      const Eigen::Vector3d f = scene.imu.samples.front().accel - x0.b_accel;
      turn.phi() = -c.rotation_axis_a;
      turn.v() = c.rotation_axis_a.cross(x0.v_ba_a());
      turn.r() = c.rotation_axis_a.cross(x0.r_ba_a());
      turn.ba() = -c.rotation_axis_b.cross(f);
      turn.phi_c() = c.rotation_axis_b;
      add(MotionClass::kConstantBodyAcceleration, Kind::kVerticalTurn, turn);
    }
    VinsVector lever(L);
    lever.r() = -c.rotation_axis_a;
    lever.r_c() = c.rotation_axis_b;
    add(MotionClass::kOneAxisRotation, Kind::kImuPositionAlongRotationAxis, lever);
  }
  return out;
}

}  // namespace obscal
