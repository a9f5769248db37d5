// The global position sensor (GPS/GNSS antenna, total-station prism): the lever arm r_cb_b and the
// time offset; the extrinsic rotation is not a parameter (a point has none). Initialised by speed
// correlation and the alignment of the two paths.
#include <algorithm>
#include <cmath>

#include "global_sensor_model.h"
#include "obscal/calib/cost_functions.h"
#include "obscal/initialization/alignment.h"
#include "obscal/observability/imu_null_directions.h"

namespace obscal::detail {
namespace {

std::vector<StampedPosition> positionsOf(const GlobalMeasurements& globals) {
  std::vector<StampedPosition> positions;
  for (const GlobalMeasurement& m : globals) positions.push_back({m.t_c_ns, m.r_ca_a});
  return positions;
}

class PositionSensorModel final : public GlobalSensorModel {
 public:
  explicit PositionSensorModel(const CalibratorOptions& options)
      : GlobalSensorModel(options), lever_(options.prior_T_bc.translation()) {}

  GlobalSensorKind kind() const override { return GlobalSensorKind::kPosition; }
  std::vector<Block> calibrationBlocks() override { return {{lever_.data(), 3, 3, nullptr}, {tau_, 1, 1, nullptr}}; }
  std::vector<std::vector<double>> priorValues() const override {
    const Eigen::Vector3d r = options_.prior_T_bc.translation();
    return {{r.x(), r.y(), r.z()}, {options_.prior_tau_bc_s}};
  }
  SE3 extrinsic() const override { return SE3(SO3(), lever_); }
  void setExtrinsic(const SE3& T_bc) override { lever_ = T_bc.translation(); }
  void normalise() override {}

  std::shared_ptr<ceres::CostFunction> measurementCost(const GlobalMeasurement& m, const Eigen::MatrixXd& covariance,
                                                       const BodyTwist& twist_k, Timestamp t_k) const override {
    return std::make_shared<GlobalPositionCost>(m.r_ca_a, covariance, twist_k, m.t_c_ns, t_k);
  }
  std::shared_ptr<ceres::CostFunction> imuMeasurementCost(const GlobalMeasurement& m, const Eigen::MatrixXd& covariance,
                                                          const Eigen::Vector3d& omega_ba_b,
                                                          Timestamp t_k) const override {
    return std::make_shared<GlobalPositionAtVelocityCost>(m.r_ca_a, covariance, omega_ba_b, m.t_c_ns, t_k);
  }
  Eigen::MatrixXd defaultCovariance(const NoiseLevels& noise) const override {
    return Eigen::Matrix3d::Identity() * std::pow(noise.global_translation_m, 2);
  }
  std::vector<NullDirection> nullDirections(const std::vector<MotionSample>& motion,
                                            const MotionClassification& classes) const override {
    return globalPositionNullDirections(motion, classes, lever_);
  }

  std::vector<NullDirection> imuNullDirections(const ImuSensorWindow& window, const MotionClassification& classes,
                                               const MotionTolerances& tolerances) const override {
    return imuPositionNullDirections(window, classes, lever_, tolerances);
  }
  int imuCalibrationColumn() const override { return ImuSensorColumns::kPositionLeverArm; }

  // Nothing but the odometry measures the body attitude, so the estimated attitudes wander with
  // its random walk, q sqrt(span) per axis over the span: a rotation constraint holds within
  // kDriftSigmas of that (beyond the trust tolerance). Positions are measured, so the translation
  // tolerance stays. (A planar robot with odometry drifting 1e-3 rad/sqrt(s) otherwise shows a
  // tilt of ~1 deg over two minutes and its lever-arm height comes out "weakly observable".)
  static constexpr double kDriftSigmas = 4.0;
  MotionTolerances motionTolerances(const ParameterTolerances& tolerances, const NoiseLevels& noise,
                                    double span_s) const override {
    const double drift = kDriftSigmas * noise.local_rotation_rad_per_sqrt_s * std::sqrt(std::max(span_s, 0.0));
    return {std::max(tolerances.rotation_rad, drift), tolerances.translation_m};
  }

  TimeOffsetEstimate searchTimeOffset(const Trajectory& local, const GlobalMeasurements& globals) const override {
    return estimateTimeOffsetFromSpeeds(local, positionsOf(globals), searchRange());
  }
  const char* signalName() const override { return "speed"; }

  WorldAlignment initialise(const Trajectory& local, const GlobalMeasurements& globals, double tau_bc_s,
                            std::ostream&) override {
    const AlignmentEstimate alignment = estimateAlignmentAndLeverArm(local, positionsOf(globals), tau_bc_s);
    if (alignment.ok) {
      lever_ = options_.initialise_from_data ? alignment.T_bc.translation() : options_.prior_T_bc.translation();
    }
    return {alignment.ok, alignment.reason, alignment.T_ao, false};
  }

  NoiseLevels estimateNoise(const std::vector<NoiseSample>& samples, const SE3& T_ao, const NoiseLevels& given,
                            const NoiseFitOptions& fit) const override {
    return estimatePositionNoiseLevels(samples, T_ao, lever_, given, fit);
  }

 private:
  Eigen::Vector3d lever_;
};

}  // namespace

std::unique_ptr<GlobalSensorModel> makePositionSensorModel(const CalibratorOptions& options) {
  return std::make_unique<PositionSensorModel>(options);
}

}  // namespace obscal::detail
