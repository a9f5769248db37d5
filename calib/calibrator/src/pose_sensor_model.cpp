// The global pose sensor (motion capture, VIO/SLAM, a camera seeing a target): extrinsic T_bc on
// SE(3) and the time offset; initialised by rotation-rate correlation, hand-eye (or the aligned
// paths when hand-eye lacks rotation) and a linear fit of the translations. A camera against a
// target (pose_residuals kTargetCorners) is this sensor in the target's frame, its images' poses
// only initialising: its factor reprojects the corners, with the pixel noise as its covariance.
#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/SVD>

#include "global_sensor_model.h"
#include "translation_frame.h"
#include "obscal/calib/cost_functions.h"
#include "obscal/calib/target_corners_cost.h"
#include "obscal/models/camera_projection.h"
#include "obscal/core/ceres_manifolds.h"
#include "obscal/initialization/alignment.h"
#include "obscal/initialization/extrinsic_rotation.h"
#include "obscal/observability/imu_null_directions.h"

namespace obscal::detail {
namespace {

const Se3Manifold kSe3Manifold;

class PoseSensorModel final : public GlobalSensorModel {
 public:
  explicit PoseSensorModel(const CalibratorOptions& options) : GlobalSensorModel(options) {
    toParameters(options.prior_T_bc, T_bc_.data());
    toParameters(options.prior_T_bc, prior_T_bc_.data());
  }

  GlobalSensorKind kind() const override { return GlobalSensorKind::kPose; }
  std::vector<Block> calibrationBlocks() override { return {{T_bc_.data(), 7, 6, &kSe3Manifold}, {tau_, 1, 1, nullptr}}; }
  std::vector<std::vector<double>> priorValues() const override {
    return {std::vector<double>(prior_T_bc_.begin(), prior_T_bc_.end()), {options_.prior_tau_bc_s}};
  }
  SE3 extrinsic() const override { return se3FromParameters(T_bc_.data()); }
  void setExtrinsic(const SE3& T_bc) override { toParameters(T_bc, T_bc_.data()); }
  void normalise() override { Eigen::Map<Eigen::Vector4d>(T_bc_.data()).normalize(); }

  std::shared_ptr<ceres::CostFunction> measurementCost(const GlobalMeasurement& m, const Eigen::MatrixXd& covariance,
                                                       const BodyTwist& twist_k, Timestamp t_k) const override {
    return std::make_shared<GlobalPoseCost>(m.T_ac, covariance, twist_k, m.t_c_ns, t_k);
  }
  std::shared_ptr<ceres::CostFunction> imuMeasurementCost(const GlobalMeasurement& m, const Eigen::MatrixXd& covariance,
                                                          const Eigen::Vector3d& omega_ba_b,
                                                          Timestamp t_k) const override {
    if (targetCorners()) {
      const TargetCamera& setup = *options_.target_camera;
      return std::make_shared<TargetCornersAtVelocityCost>(setup.camera, setup.target, m.corners,
                                                           Eigen::Matrix2d(covariance), omega_ba_b, m.t_c_ns, t_k);
    }
    return std::make_shared<GlobalPoseAtVelocityCost>(m.T_ac, covariance, omega_ba_b, m.t_c_ns, t_k);
  }
  // A target image: the pixel covariance of each corner (isotropic).
  Eigen::MatrixXd defaultCovariance(const NoiseLevels& noise) const override {
    if (targetCorners()) return imageNoiseCovariance(noise.pixel_sigma_px);
    return globalPoseCovariance(noise.global_rotation_rad, noise.global_translation_m);
  }
  std::vector<NullDirection> nullDirections(const std::vector<MotionSample>& motion,
                                            const MotionClassification& classes) const override {
    return globalPoseNullDirections(motion, classes);
  }

  // The global sensor measures the body attitude and position at every keyframe to its white
  // noise: the estimated motion is as certain as the trust tolerances ask. An odometry sensor
  // (increments only) is configuration F.
  std::vector<NullDirection> imuNullDirections(const ImuSensorWindow& window, const MotionClassification& classes,
                                               const MotionTolerances& tolerances) const override {
    if (increments()) return imuOdometryNullDirections(window, classes, tolerances);
    return imuPoseNullDirections(window, classes, tolerances);
  }
  int imuCalibrationColumn() const override {
    return increments() ? ImuSensorColumns::kOdometryExtrinsicRotation : ImuSensorColumns::kPoseExtrinsicRotation;
  }
  MotionTolerances motionTolerances(const ParameterTolerances& tolerances, const NoiseLevels&, double) const override {
    return {tolerances.rotation_rad, tolerances.translation_m};
  }

  TimeOffsetEstimate searchTimeOffset(const Trajectory& local, const GlobalMeasurements& globals) const override {
    return estimateTimeOffsetFromRotationRates(local, globalTrajectory(globals), searchRange());
  }
  const char* signalName() const override { return "rotation-rate"; }

  WorldAlignment initialise(const Trajectory& local, const GlobalMeasurements& globals, double tau_bc_s,
                            std::ostream& notes) override {
    const Trajectory global = globalTrajectory(globals);
    SO3 C_bc = options_.prior_T_bc.rotation();
    // The translation frame can only be told from the extrinsic rotation when the rotations alone
    // determine the latter (hand-eye: rotation about two axes).
    bool rotation_from_hand_eye = false;
    if (options_.initialise_from_data) {
      const RotationEstimate r = estimateExtrinsicRotation(local, global, tau_bc_s);
      if (r.ok) {
        C_bc = r.C_bc;
        rotation_from_hand_eye = true;
        notes << "; rotation: hand-eye";
      } else if (const auto from_paths = rotationFromPathAlignment(local, globals, tau_bc_s)) {
        C_bc = *from_paths;
        notes << "; rotation: from the aligned paths (hand-eye: " << r.reason << ")";
      } else {
        notes << "; rotation: prior (" << r.reason << ")";
      }
    }
    const AlignmentEstimate alignment = estimateAlignmentAndTranslation(local, global, tau_bc_s, C_bc);
    WorldAlignment out{alignment.ok, alignment.reason, alignment.T_ao, false};
    if (options_.odometry_translation_frame == CalibratorOptions::TranslationFrame::kEstimated) {
      out.translation_frame_free = true;
    } else if (alignment.ok && rotation_from_hand_eye &&
               options_.odometry_translation_frame == CalibratorOptions::TranslationFrame::kAuto) {
      const SE3 T_bc_init(C_bc, alignment.T_bc.translation());
      const auto d = translationFrameDisagreement(translationIncrements(local, globals, T_bc_init, tau_bc_s));
      if (d && d->angle_rad > 0.5 * options_.tolerances.rotation_rad) {
        constexpr double kDegPerRad = 180.0 / M_PI;
        notes << "; the odometry's translation directions disagree with its rotations by " << d->angle_rad * kDegPerRad
              << " deg";
        if (d->significant()) {
          out.translation_frame_free = true;
          notes << ": its translation frame is estimated, the extrinsic rotation rests on the rotations";
        } else {
          notes << ", within the noise (sd " << d->angle_sd_rad * kDegPerRad
                << " deg): the translation frame is the attitude's";
        }
      }
    }
    if (out.ok) {
      const SE3 T_bc_init(C_bc, options_.initialise_from_data ? alignment.T_bc.translation()
                                                              : options_.prior_T_bc.translation());
      toParameters(T_bc_init, T_bc_.data());
    }
    return out;
  }

  NoiseLevels estimateNoise(const std::vector<NoiseSample>& samples, const SE3& T_ao, const NoiseLevels&,
                            const NoiseFitOptions& fit) const override {
    return estimatePoseNoiseLevels(samples, extrinsic(), T_ao, fit);
  }

  // The pixel noise of target images from their own camera poses (the least-squares fit of 6
  // parameters to 2 N pixels, estimateTargetPose): sigma^2 = sum |e|^2 / sum (2 N - 6), unbiased
  // to first order for Gaussian corner noise of sigma per axis (docs/derivations.md (D114)).
  NoiseLevels estimateOwnNoise(const GlobalMeasurements& globals, const NoiseLevels& given,
                               std::string* note) const override {
    if (!targetCorners()) return given;
    const TargetCamera& setup = *options_.target_camera;
    double squares = 0.0, dof = 0.0;
    for (const GlobalMeasurement& m : globals) {
      const SE3 T_ca = m.T_ac.inverse();
      for (const CornerObservation& c : m.corners) {
        if (const auto y = setup.camera.project(T_ca.act(setup.target.corner(c.id)))) squares += (c.pixel - *y).squaredNorm();
      }
      dof += 2.0 * m.corners.size() - 6.0;
    }
    if (!(dof > 0.0)) return given;
    NoiseLevels out = given;
    out.pixel_sigma_px = std::max(kMinPixelSigma_px, std::sqrt(squares / dof));
    std::ostringstream text;
    text << "pixel noise " << out.pixel_sigma_px << " px from " << globals.size() << " target images";
    *note = text.str();
    return out;
  }

 private:
  // When hand-eye fails (too little rotation), the odometry frame is aligned to the world by the
  // sensors' paths (positions, as for a GPS; the lever arm barely matters at that stage), and then
  // C_bc = mean of C_ob^T C_ao^T C_ac: this fixes every rotation direction the paths determine.
  static std::optional<SO3> rotationFromPathAlignment(const Trajectory& local, const GlobalMeasurements& globals,
                                                      double tau_bc_s) {
    std::vector<StampedPosition> positions;
    for (const GlobalMeasurement& m : globals) positions.push_back({m.t_c_ns, m.T_ac.translation()});
    const AlignmentEstimate paths = estimateAlignmentAndLeverArm(local, positions, tau_bc_s);
    if (!paths.ok) return std::nullopt;
    Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
    for (const GlobalMeasurement& m : globals) {
      const Timestamp t_b = m.t_c_ns + fromSeconds(tau_bc_s);
      if (!local.contains(t_b)) continue;
      sum += (local.poseAt(t_b).rotation().inverse() * paths.T_ao.rotation().inverse() * m.T_ac.rotation()).matrix();
    }
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(sum, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d R = svd.matrixU() * svd.matrixV().transpose();
    if (R.determinant() < 0) return std::nullopt;
    return SO3::fromMatrix(R);
  }

  bool increments() const { return options_.pose_residuals == PoseResiduals::kIncrements; }
  bool targetCorners() const { return options_.pose_residuals == PoseResiduals::kTargetCorners; }
  // A floor for noise-free (simulated) corners: the factors need a positive variance.
  static constexpr double kMinPixelSigma_px = 1e-3;

  std::array<double, 7> T_bc_{};
  std::array<double, 7> prior_T_bc_{};
};

}  // namespace

std::unique_ptr<GlobalSensorModel> makePoseSensorModel(const CalibratorOptions& options) {
  return std::make_unique<PoseSensorModel>(options);
}

}  // namespace obscal::detail
