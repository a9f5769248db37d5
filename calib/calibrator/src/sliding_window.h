// The calibrator's sliding window: keyframes (one per used global measurement), their factors,
// the marginalisation of the oldest into a linear prior, the solve, and the marginal information
// of the calibration that the gate reads.
//
// Contract
//   Keyframe k has the body pose T_ab at its body time t_k (7 parameters, Se3Manifold layout), the
//   factor of its global measurement (robust, on (pose_k, calibration blocks of the sensor model))
//   and, from the second on, the odometry factor to the previous keyframe (RelativePoseCost, or
//   RelativePoseNuisanceCost on a free translation frame or scale): the increment T_ob(k-1)^-1 T_ob(k) with
//   the random-walk variance q^2 dt per axis (docs/derivations.md (D32)). When the window exceeds
//   window_keyframes by half of it, the caller solves and marginalises that oldest half
//   (marginalization.h).
//   IMU body (addImuKeyframe, docs/calibrator.md "The IMU as the body"): keyframe k also has the
//   velocity v_ba_a (3) and the biases (b_gyro, b_accel) (6) at t_k; consecutive keyframes are tied
//   by the preintegrated IMU increment and the bias random walk (ImuPreintegrationCost) on one
//   window-wide gravity tilt block (2, about the reference direction of setGravityReference). Its
//   global factor is on (pose, velocity, calibration blocks) (GlobalPoseAtVelocityCost), with the
//   rate omega = gyro - b_gyro of the current estimates, refreshed before every solve; marginalised
//   keyframes keep the rate of their last solve. With pose_residuals kIncrements (an odometry as the
//   sensor, IMU configuration F) keyframe k's global factor is instead the sensor's increment from
//   keyframe k-1 (OdometryIncrementAtVelocityCost), and the first keyframe's an anchor of the gauge
//   (PoseAnchorCost): the window's world is then the sensor's odometry frame at the start. Velocities, biases and gravity are nuisances of the calibration's marginal
//   information, as the body poses are.
//   Memory: a few kB per keyframe. Parameter storage lives in the keyframes
//   and the sensor model; pointers to it stay valid for the window's life.
#pragma once

#include <array>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <ceres/problem.h>

#include <Eigen/Core>

#include "factor.h"
#include "obscal/stm/imu_preintegration.h"
#include "obscal/stm/imu_state.h"
#include "global_sensor_model.h"
#include "obscal/calib/calibration_result.h"
#include "obscal/calib/calibrator_options.h"
#include "obscal/calib/noise_levels.h"
#include "obscal/calib/reprojection_statistics.h"
#include "obscal/observability/motion_sample.h"

namespace obscal::detail {

struct SolveOutcome {
  bool failed = false;    // no usable solution: the estimate is invalid
  bool converged = true;  // usable, but stopped at the iteration limit: nothing is trusted
  std::string reason;
};

class SlidingWindow {
 public:
  SlidingWindow(const CalibratorOptions& options, GlobalSensorModel& model) : options_(options), model_(model) {}

  // Estimates the odometry's translation frame as a constant rotation (a nuisance block).
  void freeTranslationFrame() { translation_frame_free_ = true; }
  // The odometry's estimated translation frame eps (D33, rad); std::nullopt unless it is free.
  std::optional<Eigen::Vector3d> translationFrame() const {
    if (!translation_frame_free_) return std::nullopt;
    return Eigen::Vector3d(translation_frame_[0], translation_frame_[1], translation_frame_[2]);
  }
  // The odometry's estimated scale (D33); std::nullopt unless it is estimated and a keyframe set its origin.
  std::optional<OdometryScaleEstimate> odometryScale() const {
    if (!scale_prior_.cost) return std::nullopt;
    return OdometryScaleEstimate{odometry_scale_[0], odometry_scale_[1], scale_origin_ns_};
  }

  // Adds the keyframe of measurement `m` at body time t_k, where the odometry has pose T_ob and
  // twist `twist`; the first keyframe's pose starts at T_ao T_ob, later ones follow the odometry.
  void add(const GlobalMeasurement& m, Timestamp t_k, const SE3& T_ob, const BodyTwist& twist, const SE3& T_ao,
           const NoiseLevels& noise);

  // IMU body: the gravity reference direction (unit, in a) of the tilt block; set before the first
  // IMU keyframe.
  void setGravityReference(const Eigen::Vector3d& g_ref_a_unit);
  // Adds the IMU keyframe of measurement `m` at body time t_k with the raw gyro reading there, its
  // state starting at `initial`, tied to the previous keyframe by `from_previous` (the increment
  // over [t_(k-1), t_k]; ignored for the first keyframe).
  void addImuKeyframe(const GlobalMeasurement& m, Timestamp t_k, const Eigen::Vector3d& gyro, const ImuState& initial,
                      std::shared_ptr<const ImuPreintegration> from_previous, const NoiseLevels& noise);
  // The current estimate of the newest keyframe's IMU state (IMU body only).
  ImuState newestImuState() const;
  // The global measurement of the newest keyframe (IMU body only).
  const GlobalMeasurement& newestMeasurement() const { return keyframes_.back()->measurement; }
  // The current gravity estimate in a (IMU body only).
  Eigen::Vector3d gravity() const;
  bool empty() const { return keyframes_.empty(); }
  // True once solve() has run.
  bool solved() const { return solved_; }
  std::size_t size() const { return keyframes_.size(); }
  Timestamp newestTime() const { return keyframes_.back()->t_k_ns; }
  // True when the oldest batch should be solved and marginalised.
  bool overfull() const { return keyframes_.size() > options_.window_keyframes + batch(); }
  void marginalizeOldest();
  std::size_t marginalized() const { return marginalized_; }

  // Every value the solve changes (keyframe states, nuisances, the calibration), to return to.
  std::vector<double> values() const;
  void restore(const std::vector<double>& values);

  // Where a solve starts. kFar: the initialisation's values; the trust region starts at Ceres'
  // default and grows from cautious steps. kNear: the last solution, only the new keyframes placed
  // by the odometry (or the IMU), where Gauss-Newton steps are good from the first: the trust region starts at
  // kNearStartTrustRegionRadius. From Ceres' default, the window's weakly anchored low-frequency
  // modes took damped steps that grew threefold per iteration (11-12 iterations per solve); on
  // 600 s of simulated motion the solves take 1128 iterations instead of 2804, for the same
  // solution within 1e-9 of its values.
  enum class SolveStart { kFar, kNear };
  static constexpr double kNearStartTrustRegionRadius = 1e8;

  // Solves the window (and prior) with the optional `pin` on the calibration blocks; with
  // `robust` false the global factors go without their Huber loss (a start far from the optimum,
  // where the loss would down-weight nearly every residual and the solver crawl).
  SolveOutcome solve(int iterations, ceres::CostFunction* pin, SolveStart start, bool robust = true);
  // Marginal information (docs/derivations.md (D39): the Schur complement of the body states, the
  // translation frame and gravity) of the odometry's scale (a, b) when it is estimated, then of the
  // calibration in the tangent order of the sensor model's blocks; without pins.
  Eigen::MatrixXd marginalInformation();
  // The estimated pose and twist of every keyframe so far, marginalised ones included.
  std::vector<MotionSample> motionSamples() const;
  // A camera against a target: the pixel errors of every image so far at its current estimate
  // (a marginalised one at its estimate when it left the window); std::nullopt for other sensors.
  std::optional<ReprojectionStatistics> reprojection() const;

 private:
  struct Keyframe {
    Timestamp t_k_ns = 0;
    std::array<double, 7> pose{};  // T_ab_k
    SE3 T_ob;                      // odometry pose at t_k
    BodyTwist twist;               // odometry twist at t_k
    Factor global;
    Factor odometry;  // to the previous keyframe (odometry or IMU); empty for the first or after marginalisation
    // IMU body only: the state beyond the pose, the raw gyro at t_k, and what the global factor is
    // rebuilt from when the twist is refreshed.
    bool imu = false;
    std::array<double, 3> velocity{};  // v_ba_a
    std::array<double, 6> bias{};      // b_gyro, b_accel
    Eigen::Vector3d gyro = Eigen::Vector3d::Zero();
    GlobalMeasurement measurement;
    Eigen::MatrixXd covariance;
  };
  bool increments() const { return options_.pose_residuals == PoseResiduals::kIncrements; }
  bool scaleFree() const { return options_.odometry_scale == CalibratorOptions::OdometryScale::kEstimated; }
  BodyTwist imuTwist(const Keyframe& kf) const;
  // The IMU keyframe's factor of its own global measurement, and (pose_residuals kIncrements) the
  // factor of the sensor's increment from keyframe `from` to `to`, both at the keyframes' twists.
  Factor imuGlobalFactor(Keyframe& kf) const;
  Factor incrementFactor(Keyframe& from, Keyframe& to) const;
  void refreshImuTwists();
  // The blocks of keyframe k that are not the calibration's: pose, and for the IMU velocity and biases.
  std::vector<double*> stateBlocks(Keyframe& kf) const;
  std::size_t batch() const { return std::max<std::size_t>(1, options_.window_keyframes / 2); }
  std::vector<Factor> factors() const;
  // The blocks values() and restore() cover, with their sizes.
  std::vector<std::pair<double*, int>> valueBlocks() const;
  std::vector<ceres::ResidualBlockId> buildProblem(ceres::Problem& problem, ceres::CostFunction* pin, bool robust = true);

  const CalibratorOptions& options_;
  GlobalSensorModel& model_;
  std::deque<std::unique_ptr<Keyframe>> keyframes_;
  static void addReprojection(const Factor& global, ReprojectionAccumulator* accumulator);

  std::vector<MotionSample> marginalized_motion_;
  ReprojectionAccumulator marginalized_reprojection_;
  std::optional<Factor> prior_;
  std::size_t marginalized_ = 0;
  bool solved_ = false;
  bool translation_frame_free_ = false;
  double translation_frame_[3] = {0.0, 0.0, 0.0};
  // The scale nuisance, its origin of time (the first keyframe) and its weak prior (D33).
  double odometry_scale_[2] = {0.0, 0.0};
  Timestamp scale_origin_ns_ = 0;
  Factor scale_prior_;
  bool imu_ = false;
  Eigen::Vector3d g_ref_a_ = -Eigen::Vector3d::UnitZ();
  double gravity_tilt_[2] = {0.0, 0.0};
};

}  // namespace obscal::detail
