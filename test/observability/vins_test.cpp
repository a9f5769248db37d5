// Configuration C (IMU + monocular camera + landmarks, docs/derivations.md (D47)) with the camera
// extrinsic and the time offset: the nullspace for general motion, constant body acceleration and
// constant rotation, checked against analytic vectors written here from (D62)-(D67) (independently
// of the library's vins_null_directions), and the library's explanations checked to cover the whole
// nullspace.
#include <cmath>

#include <gtest/gtest.h>

#include "analytic_motions.h"
#include "nullspace_expectations.h"
#include "obscal/core/skew.h"
#include "obscal/observability/motion_classes.h"
#include "obscal/observability/observability_analysis.h"
#include "obscal/observability/vins_null_directions.h"
#include "obscal/observability/vins_system.h"
#include "obscal/stm/imu_kinematics.h"

namespace obscal::test {
namespace {

std::string names(const MotionClassification& c) {
  std::string out;
  for (MotionClass m : c.classes) out += motionClassName(m) + " ";
  return out;
}

const SE3 kTbc(SO3::Exp(Eigen::Vector3d(0.1, 0.2, -0.3)), Eigen::Vector3d(0.3, -0.2, 0.15));

struct VinsCase {
  VinsScene scene;
  std::vector<std::size_t> used;
  ObservabilitySystem system;
  ObservabilityAnalysis analysis;
  MotionClassification classification;

  explicit VinsCase(VinsScene s) : scene(std::move(s)) {
    system = buildVinsSystem(scene, kTbc, VinsCamera(), &used);
    analysis = analyseObservability(system, ParameterTolerances());
    classification = classifyMotion(framesAsMotion(scene));
  }
  std::size_t L() const { return used.size(); }
  Eigen::VectorXd zero() const { return Eigen::VectorXd::Zero(VinsColumns::count(L())); }
  const Eigen::Vector3d& landmark(std::size_t j) const { return scene.landmarks_a[used[j]]; }
  Eigen::Ref<Eigen::VectorXd> l(Eigen::VectorXd& n, std::size_t j) const {
    return n.segment(VinsColumns::kLandmarks + 3 * static_cast<int>(j), 3);
  }

  // D62 and D63, in the project's left perturbation (dv = dr = 0 for a rotation of the scene).
  std::vector<Eigen::VectorXd> positionAndYaw() const {
    std::vector<Eigen::VectorXd> out;
    for (int i = 0; i < 3; ++i) {
      Eigen::VectorXd n = zero();
      n.segment<3>(6) = Eigen::Vector3d::Unit(i);
      for (std::size_t j = 0; j < L(); ++j) l(n, j) = Eigen::Vector3d::Unit(i);
      out.push_back(n);
    }
    const Eigen::Vector3d g = scene.imu.g_a.normalized();
    Eigen::VectorXd yaw = zero();
    yaw.segment<3>(0) = g;
    for (std::size_t j = 0; j < L(); ++j) l(yaw, j) = -skew(landmark(j)) * g;  // D63: -l^x g
    out.push_back(yaw);
    return out;
  }

  // D64: the source's (0, v_0, r_0, 0, -a_b, l), extended: the extrinsic translation scales too.
  Eigen::VectorXd scale(const Eigen::Vector3d& a_b) const {
    Eigen::VectorXd n = zero();
    n.segment<3>(3) = scene.imu.states.front().v_ba_a();
    n.segment<3>(6) = scene.imu.states.front().r_ba_a();
    n.segment<3>(12) = -a_b;
    for (std::size_t j = 0; j < L(); ++j) l(n, j) = landmark(j);
    n.segment<3>(VinsColumns::extrinsicTranslation(L())) = kTbc.translation();
    return n;
  }
};

// A yaw-only IMU motion (gyro about the world vertical), from propagateImu: with a constant specific
// force the body-frame kinematic acceleration u + C^T g is exactly constant (C^T g is, for rotation
// about g), so the scale direction is exact; `varying` adds a time-varying specific force.
VinsScene yawOnlyScene(bool varying) {
  std::vector<StampedImuSample> samples;
  for (int k = 0; k <= 1000; ++k) {
    const double t = 0.01 * k;
    StampedImuSample s;
    s.t_ns = fromSeconds(t);
    s.sample.gyro = Eigen::Vector3d(0.0, 0.0, 0.3 + 0.2 * std::sin(0.7 * t));
    s.sample.accel = Eigen::Vector3d(0.3, 0.1, 9.80665 + 0.05);
    if (varying) s.sample.accel += Eigen::Vector3d(0.2 * std::sin(t), 0.1 * std::cos(1.3 * t), 0.05 * std::sin(0.4 * t));
    samples.push_back(s);
  }
  ImuState x0;
  x0.X_ab = SE23(SO3::Identity(), Eigen::Vector3d(1.0, 0.0, 0.2), Eigen::Vector3d::Zero());
  std::vector<MotionSample> poses;
  const ImuNominalTrajectory imu = propagateImu(x0, samples);
  // Landmarks from the library's scene builder on the same poses; the IMU is the propagated one.
  for (std::size_t k = 0; k < imu.states.size(); k += 10) {
    MotionSample p;
    p.t_ns = imu.t_ns[k];
    p.T_ab = SE3(imu.states[k].C_ab(), imu.states[k].r_ba_a());
    p.twist.v_ba_b = imu.states[k].C_ab().matrix().transpose() * imu.states[k].v_ba_a();
    poses.push_back(p);
  }
  VinsScene scene = vinsSceneFromPoses(poses);
  scene.imu = imu;
  scene.frames.clear();
  for (std::size_t k = 0; k < imu.states.size(); k += 5) scene.frames.push_back(k);
  return scene;
}

VinsScene sceneFrom(const AnalyticMotion& motion) {
  VinsSceneOptions options;
  options.frame_stride = 4;
  return vinsSceneFromPoses(motion.sample(10.0, 201), options);
}

void expectExplained(const VinsCase& c) {
  std::vector<NullDirection> directions = vinsNullDirections(c.scene, c.used, kTbc, c.classification);
  EXPECT_EQ(matchNullDirections(c.analysis, &directions), 0);
  for (const NullDirection& d : directions) EXPECT_TRUE(d.in_nullspace) << motionClassName(d.cause) << ", kind " << static_cast<int>(d.kind);
}

TEST(VinsTest, GeneralMotionLeavesPositionAndYaw) {
  const VinsCase c(sceneFrom({generalRotation(), wavyTranslation(Eigen::Vector3d(5.0, -3.0, 2.0))}));
  EXPECT_EQ(names(c.classification), "general ");
  expectNullspaceIsSpan(c.system, c.analysis, c.positionAndYaw());
  EXPECT_TRUE(c.analysis.allObservable());
  expectExplained(c);
}

TEST(VinsTest, ConstantBodyAccelerationAddsScale) {
  const VinsCase varying(yawOnlyScene(true));
  const VinsCase constant(yawOnlyScene(false));
  EXPECT_TRUE(constant.classification.has(MotionClass::kConstantBodyAcceleration));
  EXPECT_FALSE(varying.classification.has(MotionClass::kConstantBodyAcceleration));
  const Eigen::Vector3d a_b = constant.scene.imu.samples.front().accel + constant.scene.imu.g_a;
  EXPECT_LT(relativeResidual(constant.system, constant.scale(a_b)), 1e-12);
  EXPECT_LT(distanceFromNullspace(constant.analysis, constant.scale(a_b)), 1e-7);
  // Two more than with a varying acceleration: the scale, and (for rotation about gravity) the IMU
  // yaw against the extrinsic rotation about the axis, the bias absorbing the turned specific force.
  EXPECT_EQ(constant.analysis.nullity, varying.analysis.nullity + 2);
  EXPECT_EQ(varying.analysis.nullity, 5);  // position, yaw, lever arm along the rotation axis
  // The scale moves the lever arm: the extrinsic translation becomes unobservable along r_cb_b.
  const CalibrationBlockReport* t = constant.analysis.findBlock(CalibrationBlock::kExtrinsicTranslation);
  ASSERT_EQ(t->unobservable_directions.size(), 2u);  // the rotation axis (one-axis rotation) and r_cb_b
  expectExplained(varying);
  expectExplained(constant);
}

// The source derivation leaves this case unfinished (D65). Result: 9 null directions = 3 position +
// 3 attitude (the whole scene turns about any axis; the accelerometer bias absorbs the gravity
// direction, db_a = C^T g^x u: the source's tentative vector, right for the left perturbation) +
// 3 lever arm (IMU position against extrinsic translation). Extrinsic rotation and time offset stay
// observable.
TEST(VinsTest, ConstantRotationAddsAttitudeAndLeverArm) {
  const SO3 C0 = SO3::Exp(Eigen::Vector3d(0.2, -0.3, 0.4));
  const VinsCase c(sceneFrom({fixedRotation(C0), wavyTranslation(Eigen::Vector3d(5.0, -3.0, 2.0))}));
  std::vector<Eigen::VectorXd> expected = c.positionAndYaw();
  const Eigen::Vector3d g = c.scene.imu.g_a;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d u = Eigen::Vector3d::Unit(i);
    Eigen::VectorXd attitude = c.zero();
    attitude.segment<3>(0) = u;
    attitude.segment<3>(12) = C0.matrix().transpose() * skew(g) * u;
    for (std::size_t j = 0; j < c.L(); ++j) c.l(attitude, j) = -skew(c.landmark(j)) * u;
    expected.push_back(attitude);
    Eigen::VectorXd lever = c.zero();
    lever.segment<3>(6) = -(C0.matrix() * u);
    lever.segment<3>(VinsColumns::extrinsicTranslation(c.L())) = u;
    expected.push_back(lever);
  }
  expectNullspaceIsSpan(c.system, c.analysis, expected);
  EXPECT_EQ(c.analysis.nullity, 9);
  EXPECT_EQ(c.analysis.findBlock(CalibrationBlock::kExtrinsicRotation)->verdict, Verdict::kObservable);
  EXPECT_EQ(c.analysis.findBlock(CalibrationBlock::kExtrinsicTranslation)->unobservable_directions.size(), 3u);
  EXPECT_NE(c.analysis.findBlock(CalibrationBlock::kTimeOffset)->verdict, Verdict::kUnobservable);
  expectExplained(c);
}

}  // namespace
}  // namespace obscal::test
