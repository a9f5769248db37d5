// The IMU configurations D (IMU + global pose), E (IMU + global position) and F (IMU + local
// odometry), docs/derivations.md (D86)-(D97) and Table 2 of docs/observability.md: for every motion
// class, on an IMU trajectory propagated from the simulator's motion (tools/simulation, exact
// zero-order-hold readings sampled from it, nonzero biases), the numerical nullspace has the
// nullity of Table 2 (written here, not taken from the library) and is spanned by the library's
// analytic directions; each analytic direction is checked by NONLINEAR simulation: re-propagating
// the IMU from the perturbed start state, biases and gravity and re-predicting the sensor with the
// perturbed extrinsic and time offset changes the measurements only to second order (halving the
// step divides the change by 4), while the weakest observable direction changes them to first
// order (by 2).
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "nullspace_expectations.h"
#include "obscal/models/global_pose.h"
#include "obscal/models/global_position.h"
#include "obscal/models/relative_pose.h"
#include "obscal/observability/imu_null_directions.h"
#include "obscal/observability/imu_sensor_systems.h"
#include "obscal/observability/observability_analysis.h"
#include "obscal/observability/vins_system.h"
#include "obscal/simulation/motion.h"

namespace obscal::test {
namespace {

using simulation::MotionType;

enum class Config { kPose, kPosition, kOdometry };

const SE3 kTbc(SO3::Exp(Eigen::Vector3d(0.1, 0.2, -0.3)), Eigen::Vector3d(0.3, -0.2, 0.15));
const GlobalPoseNoise kPoseNoise{0.01, 0.01};
constexpr double kPositionSigma = 0.01;
const PoseIncrementNoise kIncrementNoise{0.01, 0.01};

struct GateCase {
  std::string name;
  MotionType type;
  Eigen::Vector3d rotation_axis;
  int nullity_pose, nullity_position, nullity_odometry;  // Table 2
};

// Table 2 (docs/observability.md); vertical = along gravity, tilted = neither vertical nor horizontal.
std::vector<GateCase> gateCases() {
  const Eigen::Vector3d vertical = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d tilted(0.3, -0.2, 1.0);
  const Eigen::Vector3d horizontal(1.0, 0.5, 0.0);
  return {{"General", MotionType::kGeneral, vertical, 0, 0, 4},
          {"Static", MotionType::kNoMotion, vertical, 9, 8, 13},
          {"ConstantVelocity", MotionType::kConstantVelocityWithoutRotation, vertical, 9, 8, 13},
          {"ConstantAcceleration", MotionType::kConstantBodyAcceleration, vertical, 9, 8, 13},
          {"NoRotation", MotionType::kConstantRotation, tilted, 5, 3, 9},
          {"OneAxisRotationTilted", MotionType::kOneAxisRotation, tilted, 1, 1, 5},
          {"OneAxisRotationHorizontal", MotionType::kOneAxisRotation, horizontal, 2, 1, 6},
          {"Planar", MotionType::kPlanar, vertical, 1, 1, 5},
          {"RotationOnlyVertical", MotionType::kOneAxisRotationWithoutTranslation, vertical, 2, 2, 6},
          {"ConstantAngularVelocityVertical", MotionType::kConstantAngularVelocityWithoutTranslation, vertical, 7, 7,
           11}};
}

constexpr double kDuration = 6.0;
constexpr int kImuRate = 100;
constexpr int kMeasurementStride = 5;

struct Simulated {
  std::vector<StampedImuSample> readings;
  ImuState x0;
  ImuSensorWindow window;
};

// Exact readings of the motion (rate and specific force plus the biases) held over each interval,
// propagated from the motion's start state (translated to the origin).
Simulated simulate(const GateCase& c) {
  simulation::MotionOptions options;
  options.duration_s = kDuration;
  options.rotation_axis_a = c.rotation_axis;
  options.translation_axis_a = Eigen::Vector3d(0.6, 0.3, 0.2);
  options.seed = 7;
  const simulation::Motion motion = simulation::makeMotion(c.type, options);
  const Eigen::Vector3d b_gyro(0.01, -0.02, 0.005), b_accel(0.05, 0.02, -0.03);
  const Eigen::Vector3d g = standardGravity();
  Simulated s;
  for (int k = 0; k <= kImuRate * static_cast<int>(kDuration); ++k) {
    const Timestamp t = motion.startTime() + fromSeconds(static_cast<double>(k) / kImuRate);
    const simulation::KinematicState x = motion.stateAt(t);
    StampedImuSample u;
    u.t_ns = t;
    u.sample.gyro = x.omega_ba_b + b_gyro;
    u.sample.accel = x.T_ab.rotation().matrix().transpose() * (x.a_ba_a - g) + b_accel;
    s.readings.push_back(u);
    if (k == 0) {
      s.x0.X_ab = SE23(x.T_ab.rotation(), x.v_ba_a, Eigen::Vector3d::Zero());
      s.x0.b_gyro = b_gyro;
      s.x0.b_accel = b_accel;
    }
  }
  s.window.imu = propagateImu(s.x0, s.readings, g);
  for (std::size_t k = 0; k < s.window.imu.states.size(); k += kMeasurementStride) s.window.measurements.push_back(k);
  return s;
}

ObservabilitySystem build(Config config, const ImuSensorWindow& w) {
  switch (config) {
    case Config::kPose: return buildImuPoseSystem(w, kTbc, kPoseNoise);
    case Config::kPosition: return buildImuPositionSystem(w, kTbc.translation(), kPositionSigma);
    case Config::kOdometry: return buildImuOdometrySystem(w, kTbc, kIncrementNoise);
  }
  return {};
}

std::vector<NullDirection> analytic(Config config, const ImuSensorWindow& w, const MotionClassification& c) {
  switch (config) {
    case Config::kPose: return imuPoseNullDirections(w, c, MotionTolerances());
    case Config::kPosition: return imuPositionNullDirections(w, c, kTbc.translation(), MotionTolerances());
    case Config::kOdometry: return imuOdometryNullDirections(w, c, MotionTolerances());
  }
  return {};
}

// The whitened measurements of the configuration after perturbing start state, gravity (D),
// extrinsic and time offset by n, with the IMU propagated again from the same readings.
Eigen::VectorXd measure(Config config, const Simulated& s, const Eigen::VectorXd& n) {
  ImuState x0 = s.x0.plus(n.head<15>());
  Eigen::Vector3d g = standardGravity();
  Eigen::Matrix<double, 6, 1> d_bc = Eigen::Matrix<double, 6, 1>::Zero();
  double tau = 0.0;
  Eigen::Vector3d d_lever = Eigen::Vector3d::Zero();
  switch (config) {
    case Config::kPose:
      g = SO3::Exp(gravityTiltAxes(g) * n.segment<2>(ImuSensorColumns::kPoseGravityTilt)).matrix() * g;
      d_bc = n.segment<6>(ImuSensorColumns::kPoseExtrinsicRotation);
      tau = n(ImuSensorColumns::kPoseTimeOffset);
      break;
    case Config::kPosition:
      d_lever = n.segment<3>(ImuSensorColumns::kPositionLeverArm);
      tau = n(ImuSensorColumns::kPositionTimeOffset);
      break;
    case Config::kOdometry:
      d_bc = n.segment<6>(ImuSensorColumns::kOdometryExtrinsicRotation);
      tau = n(ImuSensorColumns::kOdometryTimeOffset);
      break;
  }
  const ImuNominalTrajectory imu = propagateImu(x0, s.readings, g);
  const SE3 T_bc = kTbc.plus(d_bc);
  std::vector<SE3> sensor_poses;
  Eigen::VectorXd y;
  std::vector<double> values;
  for (std::size_t m : s.window.measurements) {
    const MotionSample body = imuStateAsMotion(imu, m);
    if (config == Config::kPosition) {
      const Eigen::Vector3d p = predictGlobalPosition(body.T_ab, body.twist, tau, kTbc.translation() + d_lever);
      for (int i = 0; i < 3; ++i) values.push_back(p(i) / kPositionSigma);
    } else {
      sensor_poses.push_back(predictGlobalPose(body.T_ab, body.twist, tau, T_bc));
    }
  }
  const SE3 reference;  // errors against a fixed pose: differences of them are what perturbations change
  for (std::size_t i = 0; i < sensor_poses.size(); ++i) {
    if (config == Config::kPose) {
      const Vector6d e = globalPoseError(sensor_poses[i], reference);
      for (int j = 0; j < 6; ++j) values.push_back(e(j) / (j < 3 ? kPoseNoise.rotation_rad : kPoseNoise.position_m));
    } else if (i + 1 < sensor_poses.size()) {
      const SE3 increment = predictRelativePose(sensor_poses[i], sensor_poses[i + 1]);
      const Vector6d e = relativePoseError(increment, SE3());
      for (int j = 0; j < 6; ++j) {
        values.push_back(e(j) / (j < 3 ? kIncrementNoise.rotation_rad : kIncrementNoise.translation_m));
      }
    }
  }
  return Eigen::Map<Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

// How the measurements change along n (unit in tolerance units) at step h and h/2.
struct Change {
  double at_h = 0.0;
  double ratio = 0.0;  // change(h) / change(h/2): 4 for a null direction, 2 for an observable one
};
Change nonlinearChange(Config config, const Simulated& s, const Eigen::VectorXd& scale, const Eigen::VectorXd& n) {
  const Eigen::VectorXd unit = n.cwiseQuotient(scale).normalized();
  const double h = 1e-2;
  const Eigen::VectorXd y0 = measure(config, s, Eigen::VectorXd::Zero(n.size()));
  const double full = (measure(config, s, h * unit.cwiseProduct(scale)) - y0).norm();
  const double half = (measure(config, s, 0.5 * h * unit.cwiseProduct(scale)) - y0).norm();
  return {full, full / half};
}

// The tilt axes are the calibrator's (e1 = unit(n x e_k), e_k the axis least aligned with n = g/|g|,
// e2 = n x e1): orthonormal, normal to gravity, (e1, e2, n) right-handed; for standard gravity
// e1 = -y, e2 = -x.
TEST(GravityTiltAxesTest, OrthonormalNormalToGravityAndRightHanded) {
  for (const Eigen::Vector3d& g : {standardGravity(), Eigen::Vector3d(1.0, -2.0, -9.5), Eigen::Vector3d(9.8, 0.1, 0.2)}) {
    const Eigen::Matrix<double, 3, 2> E = gravityTiltAxes(g);
    EXPECT_LT((E.transpose() * E - Eigen::Matrix2d::Identity()).norm(), 1e-15);
    EXPECT_LT((g.transpose() * E).norm(), 1e-14);
    EXPECT_LT((E.col(0).cross(E.col(1)) - g.normalized()).norm(), 1e-15);
  }
  const Eigen::Matrix<double, 3, 2> E = gravityTiltAxes(standardGravity());
  EXPECT_LT((E.col(0) + Eigen::Vector3d::UnitY()).norm(), 1e-15);
  EXPECT_LT((E.col(1) + Eigen::Vector3d::UnitX()).norm(), 1e-15);
}

class ImuGateTest : public ::testing::TestWithParam<std::tuple<std::size_t, Config>> {};

TEST_P(ImuGateTest, NullspaceIsTheAnalyticDirectionsAndNonlinearlyNull) {
  const GateCase c = gateCases().at(std::get<0>(GetParam()));
  const Config config = std::get<1>(GetParam());
  const Simulated s = simulate(c);
  const ObservabilitySystem system = build(config, s.window);
  const ObservabilityAnalysis analysis = analyseObservability(system, ParameterTolerances());
  const int expected = config == Config::kPose ? c.nullity_pose
                       : config == Config::kPosition ? c.nullity_position : c.nullity_odometry;
  EXPECT_EQ(analysis.nullity, expected) << "normalised singular values: "
                                        << analysis.normalized_singular_values.transpose();

  const MotionClassification classification = classifyImuWindow(s.window, MotionTolerances());
  std::vector<NullDirection> directions = analytic(config, s.window, classification);
  EXPECT_EQ(matchNullDirections(analysis, &directions), 0) << "unexplained nullity";
  std::vector<Eigen::VectorXd> vectors;
  for (const NullDirection& d : directions) {
    SCOPED_TRACE("kind " + std::to_string(static_cast<int>(d.kind)));
    EXPECT_TRUE(d.in_nullspace);
    EXPECT_LT(relativeResidual(system, d.vector), 1e-10);
    const Change change = nonlinearChange(config, s, analysis.column_scale, d.vector);
    EXPECT_TRUE(change.at_h < 1e-9 || change.ratio > 3.5) << "change " << change.at_h << ", ratio " << change.ratio;
    vectors.push_back(d.vector);
  }
  EXPECT_EQ(spanDimension(vectors, analysis.column_scale), expected);

  // The weakest observable direction (the right singular vector just above the nullspace) changes
  // the measurements to first order.
  const Eigen::MatrixXd A = system.row_sigma.cwiseInverse().asDiagonal() * system.matrix *
                            analysis.column_scale.asDiagonal();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
  const Eigen::Index weakest = A.cols() - 1 - analysis.nullity;
  const Eigen::VectorXd observable = analysis.column_scale.cwiseProduct(svd.matrixV().col(weakest));
  const Change change = nonlinearChange(config, s, analysis.column_scale, observable);
  EXPECT_NEAR(change.ratio, 2.0, 0.2) << "change " << change.at_h;
}

std::string caseName(const ::testing::TestParamInfo<std::tuple<std::size_t, Config>>& info) {
  const char* config[] = {"Pose", "Position", "Odometry"};
  return gateCases().at(std::get<0>(info.param)).name + config[static_cast<int>(std::get<1>(info.param))];
}

INSTANTIATE_TEST_SUITE_P(Table2, ImuGateTest,
                         ::testing::Combine(::testing::Range<std::size_t>(0, gateCases().size()),
                                            ::testing::Values(Config::kPose, Config::kPosition, Config::kOdometry)),
                         caseName);

}  // namespace
}  // namespace obscal::test
