#include "sliding_window.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <ceres/ceres.h>

#include "marginalization.h"
#include "odometry_walk.h"
#include "window_priors.h"
#include "obscal/calib/cost_functions.h"
#include "obscal/calib/target_corners_cost.h"
#include "obscal/calib/imu_cost_functions.h"
#include "obscal/core/ceres_manifolds.h"
#include "obscal/core/errors.h"
#include "obscal/core/schur_complement.h"

namespace obscal::detail {
namespace {

const Se3Manifold kSe3Manifold;

Block poseBlock(std::array<double, 7>& pose) { return {pose.data(), 7, 6, &kSe3Manifold}; }
Block vectorBlock(double* data, int size) { return {data, size, size, nullptr}; }

// The gauge anchor of a window of increments (rad and m): any value fixes the gauge alike; one of
// the order of the states' scales keeps the normal equations well conditioned.
constexpr double kGaugeSigma = 1e-5;

// The scale's time tau (D33) is in minutes.
constexpr double kSecondsPerMinute = 60.0;

// At the iteration limit, a solve whose last step changed the cost by less than this fraction is
// creeping along a flat valley, not still descending: its estimate is usable (EuRoC V1_02's final
// solve changes its rotation by 0.001 deg over 80 more iterations).
constexpr double kStalledCostChange = 1e-6;

bool stalled(const ceres::Solver::Summary& summary) {
  for (auto it = summary.iterations.rbegin(); it != summary.iterations.rend(); ++it) {
    if (it->step_is_successful) return std::abs(it->cost_change) <= kStalledCostChange * std::max(it->cost, 1e-300);
  }
  return false;
}

ceres::Problem::Options unownedProblem() {
  ceres::Problem::Options options;
  options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  return options;
}

}  // namespace

void SlidingWindow::add(const GlobalMeasurement& m, Timestamp t_k, const SE3& T_ob, const BodyTwist& twist,
                        const SE3& T_ao, const NoiseLevels& noise) {
  auto kf = std::make_unique<Keyframe>();
  kf->t_k_ns = t_k;
  kf->T_ob = T_ob;
  if (keyframes_.empty()) {
    toParameters(T_ao * kf->T_ob, kf->pose.data());
  } else {
    Keyframe& prev = *keyframes_.back();
    const SE3 increment = prev.T_ob.inverse() * kf->T_ob;
    toParameters(se3FromParameters(prev.pose.data()) * increment, kf->pose.data());
    const double dt = toSeconds(t_k - prev.t_k_ns);
    const Matrix6d covariance = odometryWalkCovariance(noise, se3FromParameters(prev.pose.data()), dt);
    kf->odometry.blocks = {poseBlock(prev.pose), poseBlock(kf->pose)};
    if (translation_frame_free_ || scaleFree()) {
      RelativePoseNuisanceCost::Nuisances nuisances;
      nuisances.frame = translation_frame_free_;
      nuisances.scale = scaleFree();
      nuisances.scale_tau_min = toSeconds((prev.t_k_ns + t_k) / 2 - scale_origin_ns_) / kSecondsPerMinute;
      kf->odometry.cost = std::make_shared<RelativePoseNuisanceCost>(increment, covariance, nuisances);
      if (nuisances.frame) kf->odometry.blocks.push_back(vectorBlock(translation_frame_, 3));
      if (nuisances.scale) kf->odometry.blocks.push_back(vectorBlock(odometry_scale_, 2));
    } else {
      kf->odometry.cost = std::make_shared<RelativePoseCost>(increment, covariance);
    }
  }
  if (scaleFree() && !scale_prior_.cost) {
    scale_origin_ns_ = t_k;
    scale_prior_.cost = odometryScalePrior();
    scale_prior_.blocks = {vectorBlock(odometry_scale_, 2)};
  }
  const Eigen::MatrixXd covariance = m.covariance.size() > 0 ? m.covariance : model_.defaultCovariance(noise);
  kf->global.cost = model_.measurementCost(m, covariance, twist, t_k);
  kf->global.blocks = {poseBlock(kf->pose)};
  for (const Block& b : model_.calibrationBlocks()) kf->global.blocks.push_back(b);
  kf->global.robust = true;
  kf->twist = twist;
  keyframes_.push_back(std::move(kf));
}

void SlidingWindow::setGravityReference(const Eigen::Vector3d& g_ref_a_unit) {
  imu_ = true;
  g_ref_a_ = g_ref_a_unit.normalized();
  gravity_tilt_[0] = gravity_tilt_[1] = 0.0;
}

void SlidingWindow::addImuKeyframe(const GlobalMeasurement& m, Timestamp t_k, const Eigen::Vector3d& gyro,
                                   const ImuState& initial, std::shared_ptr<const ImuPreintegration> from_previous,
                                   const NoiseLevels& noise) {
  auto kf = std::make_unique<Keyframe>();
  kf->imu = true;
  kf->t_k_ns = t_k;
  kf->gyro = gyro;
  toParameters(SE3(initial.C_ab(), initial.r_ba_a()), kf->pose.data());
  Eigen::Map<Eigen::Vector3d>(kf->velocity.data()) = initial.v_ba_a();
  Eigen::Map<Eigen::Vector3d>(kf->bias.data()) = initial.b_gyro;
  Eigen::Map<Eigen::Vector3d>(kf->bias.data() + 3) = initial.b_accel;
  if (!from_previous) {
    kf->odometry.cost = biasPrior();
    kf->odometry.blocks = {vectorBlock(kf->bias.data(), 6)};
  } else {
    Keyframe& prev = *keyframes_.back();
    kf->odometry.cost = std::make_shared<ImuPreintegrationCost>(std::move(from_previous), g_ref_a_);
    kf->odometry.blocks = {poseBlock(prev.pose),     vectorBlock(prev.velocity.data(), 3),
                           vectorBlock(prev.bias.data(), 6), poseBlock(kf->pose),
                           vectorBlock(kf->velocity.data(), 3), vectorBlock(kf->bias.data(), 6),
                           vectorBlock(gravity_tilt_, 2)};
  }
  kf->measurement = m;
  kf->covariance = m.covariance.size() > 0 ? m.covariance : model_.defaultCovariance(noise);
  kf->twist = imuTwist(*kf);
  Keyframe* previous = keyframes_.empty() ? nullptr : keyframes_.back().get();
  if (!increments()) {
    kf->global = imuGlobalFactor(*kf);
  } else if (previous) {
    kf->global = incrementFactor(*previous, *kf);
  } else {
    // The first keyframe of a window of increments anchors its gauge (PoseAnchorCost).
    kf->global.cost = std::make_shared<PoseAnchorCost>(se3FromParameters(kf->pose.data()), kGaugeSigma, kGaugeSigma);
    kf->global.blocks = {poseBlock(kf->pose)};
  }
  keyframes_.push_back(std::move(kf));
}

Factor SlidingWindow::imuGlobalFactor(Keyframe& kf) const {
  Factor f;
  f.cost = model_.imuMeasurementCost(kf.measurement, kf.covariance, kf.twist.omega_ba_b, kf.t_k_ns);
  f.blocks = {poseBlock(kf.pose), vectorBlock(kf.velocity.data(), 3)};
  for (const Block& b : model_.calibrationBlocks()) f.blocks.push_back(b);
  f.robust = true;
  return f;
}

// The increment's covariance is the odometry's random walk over the stamps' interval (D113).
Factor SlidingWindow::incrementFactor(Keyframe& from, Keyframe& to) const {
  const double dt = toSeconds(to.measurement.t_c_ns - from.measurement.t_c_ns);
  const Matrix6d covariance = randomWalkCovariance(options_.local_rotation_noise_rad_per_sqrt_s,
                                                     options_.local_translation_noise_m_per_sqrt_s, dt);
  Factor f;
  f.cost = std::make_shared<OdometryIncrementAtVelocityCost>(
      from.measurement.T_ac.inverse() * to.measurement.T_ac, covariance,
      OdometryIncrementAtVelocityCost::End{from.twist.omega_ba_b, from.measurement.t_c_ns, from.t_k_ns},
      OdometryIncrementAtVelocityCost::End{to.twist.omega_ba_b, to.measurement.t_c_ns, to.t_k_ns});
  f.blocks = {poseBlock(from.pose), vectorBlock(from.velocity.data(), 3), poseBlock(to.pose),
              vectorBlock(to.velocity.data(), 3)};
  for (const Block& b : model_.calibrationBlocks()) f.blocks.push_back(b);
  f.robust = true;
  return f;
}

BodyTwist SlidingWindow::imuTwist(const Keyframe& kf) const {
  const SO3 C_ab = se3FromParameters(kf.pose.data()).rotation();
  return {kf.gyro - Eigen::Map<const Eigen::Vector3d>(kf.bias.data()),
          C_ab.inverse().act(Eigen::Map<const Eigen::Vector3d>(kf.velocity.data()))};
}

void SlidingWindow::refreshImuTwists() {
  for (auto& kf : keyframes_) {
    if (kf->imu) kf->twist = imuTwist(*kf);
  }
  for (std::size_t k = 0; k < keyframes_.size(); ++k) {
    Keyframe& kf = *keyframes_[k];
    if (!kf.imu) continue;
    if (!increments()) {
      kf.global = imuGlobalFactor(kf);
    } else if (k > 0 && kf.global.cost) {  // the anchor and increments marginalised away stay as they are
      kf.global = incrementFactor(*keyframes_[k - 1], kf);
    }
  }
}

ImuState SlidingWindow::newestImuState() const {
  const Keyframe& kf = *keyframes_.back();
  const SE3 T_ab = se3FromParameters(kf.pose.data());
  ImuState x;
  x.X_ab = SE23(T_ab.rotation(), Eigen::Map<const Eigen::Vector3d>(kf.velocity.data()), T_ab.translation());
  x.b_gyro = Eigen::Map<const Eigen::Vector3d>(kf.bias.data());
  x.b_accel = Eigen::Map<const Eigen::Vector3d>(kf.bias.data() + 3);
  return x;
}

Eigen::Vector3d SlidingWindow::gravity() const { return gravityFromTilt(g_ref_a_, gravity_tilt_, standardGravity().norm()); }

std::vector<double*> SlidingWindow::stateBlocks(Keyframe& kf) const {
  if (!kf.imu) return {kf.pose.data()};
  return {kf.pose.data(), kf.velocity.data(), kf.bias.data()};
}

void SlidingWindow::marginalizeOldest() {
  const std::size_t count = batch();
  std::vector<Factor> to_eliminate;
  std::set<const double*> removed;
  for (std::size_t k = 0; k < count; ++k) {
    Keyframe& kf = *keyframes_[k];
    for (double* block : stateBlocks(kf)) removed.insert(block);
    if (kf.global.cost) to_eliminate.push_back(kf.global);
    if (kf.odometry.cost) to_eliminate.push_back(kf.odometry);
    marginalized_motion_.push_back({kf.t_k_ns, se3FromParameters(kf.pose.data()), kf.twist});
    addReprojection(kf.global, &marginalized_reprojection_);
  }
  Keyframe& first_kept = *keyframes_[count];
  if (first_kept.odometry.cost) to_eliminate.push_back(first_kept.odometry);
  if (increments() && first_kept.global.cost) {  // its increment reaches into the eliminated keyframes
    to_eliminate.push_back(first_kept.global);
    first_kept.global = {};
  }
  if (prior_) to_eliminate.push_back(*prior_);
  prior_ = marginalize(to_eliminate, removed, options_.robust_loss_scale);
  first_kept.odometry = {};
  keyframes_.erase(keyframes_.begin(), keyframes_.begin() + static_cast<std::ptrdiff_t>(count));
  marginalized_ += count;
}

void SlidingWindow::addReprojection(const Factor& global, ReprojectionAccumulator* accumulator) {
  const auto* image = dynamic_cast<const TargetCornersAtVelocityCost*>(global.cost.get());
  if (!image) return;
  std::vector<const double*> parameters;
  for (const Block& b : global.blocks) parameters.push_back(b.data);
  accumulator->add({image->pixelErrors(parameters.data()), image->pixelCovariance()});
}

std::optional<ReprojectionStatistics> SlidingWindow::reprojection() const {
  if (options_.pose_residuals != PoseResiduals::kTargetCorners) return std::nullopt;
  ReprojectionAccumulator all = marginalized_reprojection_;
  for (const auto& kf : keyframes_) addReprojection(kf->global, &all);
  return all.statistics();
}

std::vector<Factor> SlidingWindow::factors() const {
  std::vector<Factor> out;
  for (const auto& kf : keyframes_) {
    if (kf->global.cost) out.push_back(kf->global);
    if (kf->odometry.cost) out.push_back(kf->odometry);
  }
  if (prior_) out.push_back(*prior_);
  if (scale_prior_.cost) out.push_back(scale_prior_);
  return out;
}

// Adds the factors (and the pin, if any) to a fresh problem; returns the residual blocks without
// the pin, for evaluating the information.
std::vector<ceres::ResidualBlockId> SlidingWindow::buildProblem(ceres::Problem& problem, ceres::CostFunction* pin,
                                                                bool robust) {
  std::vector<ceres::ResidualBlockId> ids;
  for (const Factor& f : factors()) {
    std::vector<double*> blocks;
    for (const Block& b : f.blocks) blocks.push_back(b.data);
    ceres::LossFunction* loss = f.robust && robust ? new ceres::HuberLoss(huberThreshold(f, options_.robust_loss_scale)) : nullptr;
    ids.push_back(problem.AddResidualBlock(f.cost.get(), loss, blocks));
  }
  for (const auto& kf : keyframes_) problem.SetManifold(kf->pose.data(), const_cast<Se3Manifold*>(&kSe3Manifold));
  std::vector<double*> calibration;
  for (const Block& b : model_.calibrationBlocks()) {
    calibration.push_back(b.data);
    if (b.manifold) problem.SetManifold(b.data, const_cast<ceres::Manifold*>(b.manifold));
  }
  // The time offset never leaves the search range the user gave.
  problem.SetParameterLowerBound(model_.timeOffset(), 0, options_.time_offset_search_min_s);
  problem.SetParameterUpperBound(model_.timeOffset(), 0, options_.time_offset_search_max_s);
  if (pin) problem.AddResidualBlock(pin, nullptr, calibration);
  return ids;
}

std::vector<std::pair<double*, int>> SlidingWindow::valueBlocks() const {
  std::vector<std::pair<double*, int>> blocks;
  for (const auto& kf : keyframes_) {
    blocks.emplace_back(kf->pose.data(), 7);
    blocks.emplace_back(kf->velocity.data(), 3);
    blocks.emplace_back(kf->bias.data(), 6);
  }
  blocks.emplace_back(const_cast<double*>(gravity_tilt_), 2);
  blocks.emplace_back(const_cast<double*>(translation_frame_), 3);
  blocks.emplace_back(const_cast<double*>(odometry_scale_), 2);
  for (const Block& b : model_.calibrationBlocks()) blocks.emplace_back(b.data, b.ambient_size);
  return blocks;
}

std::vector<double> SlidingWindow::values() const {
  std::vector<double> out;
  for (const auto& [data, size] : valueBlocks()) out.insert(out.end(), data, data + size);
  return out;
}

void SlidingWindow::restore(const std::vector<double>& values) {
  std::size_t at = 0;
  for (const auto& [data, size] : valueBlocks()) {
    std::copy_n(values.begin() + static_cast<std::ptrdiff_t>(at), size, data);
    at += static_cast<std::size_t>(size);
  }
}

SolveOutcome SlidingWindow::solve(int iterations, ceres::CostFunction* pin, SolveStart start, bool robust) {
  solved_ = true;
  refreshImuTwists();
  ceres::Problem problem(unownedProblem());
  buildProblem(problem, pin, robust);
  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  solver_options.max_num_iterations = iterations;
  solver_options.num_threads = 1;
  solver_options.logging_type = ceres::SILENT;
  // Ceres' default tolerance: the last iteration it saves (2 per solve instead of 3) moved the
  // 600 s simulation's extrinsic by 1e-8 rad, 0.1 % of its sigma.
  solver_options.function_tolerance = 1e-6;
  // The time offset's bounds make the problem bounds-constrained, and Ceres then follows every
  // successful step by a projected line search, one more Jacobian evaluation (12 % of a
  // calibration's time). Plus() projects onto the bounds without it; the solution was the same.
  solver_options.max_num_line_search_step_size_iterations = 0;
  if (start == SolveStart::kNear) solver_options.initial_trust_region_radius = kNearStartTrustRegionRadius;
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &problem, &summary);
  for (auto& kf : keyframes_) Eigen::Map<Eigen::Vector4d>(kf->pose.data()).normalize();
  model_.normalise();
  SolveOutcome outcome;
  if (!summary.IsSolutionUsable() || !std::isfinite(summary.final_cost)) {
    outcome.failed = true;
    outcome.reason = "the solver failed: " + summary.message;
  } else if (summary.termination_type == ceres::NO_CONVERGENCE && !stalled(summary)) {
    outcome.converged = false;
    outcome.reason = "the solver did not converge in " + std::to_string(iterations) + " iterations";
  }
  return outcome;
}

Eigen::MatrixXd SlidingWindow::marginalInformation() {
  // Columns: the body states, the translation frame and gravity (nuisances, eliminated), the scale
  // (kept, before the calibration), the calibration.
  std::vector<const double*> order;
  for (const auto& kf : keyframes_) {
    for (double* block : stateBlocks(*kf)) order.push_back(block);
  }
  if (translation_frame_free_) order.push_back(translation_frame_);
  if (imu_ && keyframes_.size() > 1) order.push_back(gravity_tilt_);
  const bool scale = scale_prior_.cost != nullptr;
  if (scale) order.push_back(odometry_scale_);
  for (const Block& b : model_.calibrationBlocks()) order.push_back(b.data);

  const std::vector<Factor> all = factors();
  std::map<const double*, int> tangent_size;
  for (const Factor& f : all) {
    for (const Block& b : f.blocks) tangent_size[b.data] = b.tangent_size;
  }
  std::map<const double*, int> offset;
  int n = 0;
  for (const double* block : order) {
    offset[block] = n;
    n += tangent_size.at(block);
  }
  const LinearSystem system = linearSystem(all, offset, n, options_.robust_loss_scale);
  // Eliminates the leading columns (body states, translation frame, gravity): core/schur_complement.h.
  const int kept = model_.calibrationTangentSize() + (scale ? 2 : 0);
  return schurComplement(system.H, n - kept);
}

std::vector<MotionSample> SlidingWindow::motionSamples() const {
  std::vector<MotionSample> samples = marginalized_motion_;
  for (const auto& kf : keyframes_) samples.push_back({kf->t_k_ns, se3FromParameters(kf->pose.data()), kf->twist});
  return samples;
}

}  // namespace obscal::detail
