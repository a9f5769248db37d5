#include "sliding_window.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <ceres/ceres.h>
#include <Eigen/SparseCore>

#include "marginalization.h"
#include "obscal/calib/cost_functions.h"
#include "obscal/core/ceres_manifolds.h"
#include "obscal/core/errors.h"
#include "obscal/core/schur_complement.h"

namespace obscal::detail {
namespace {

const Se3Manifold kSe3Manifold;

Block poseBlock(std::array<double, 7>& pose) { return {pose.data(), 7, 6, &kSe3Manifold}; }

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
    Vector6d variances;
    variances << Eigen::Vector3d::Constant(std::pow(noise.local_rotation_rad_per_sqrt_s, 2) * dt + 1e-12),
        Eigen::Vector3d::Constant(std::pow(noise.local_translation_m_per_sqrt_s, 2) * dt + 1e-12);
    kf->odometry.blocks = {poseBlock(prev.pose), poseBlock(kf->pose)};
    if (translation_frame_free_) {
      kf->odometry.cost = std::make_shared<RelativePoseInFrameCost>(increment, variances.asDiagonal().toDenseMatrix());
      kf->odometry.blocks.push_back({translation_frame_, 3, 3, nullptr});
    } else {
      kf->odometry.cost = std::make_shared<RelativePoseCost>(increment, variances.asDiagonal().toDenseMatrix());
    }
  }
  const Eigen::MatrixXd covariance = m.covariance.size() > 0 ? m.covariance : model_.defaultCovariance(noise);
  kf->global.cost = model_.measurementCost(m, covariance, twist, t_k);
  kf->global.blocks = {poseBlock(kf->pose)};
  for (const Block& b : model_.calibrationBlocks()) kf->global.blocks.push_back(b);
  kf->global.robust = true;
  kf->twist = twist;
  keyframes_.push_back(std::move(kf));
}

void SlidingWindow::marginalizeOldest() {
  const std::size_t count = batch();
  std::vector<Factor> to_eliminate;
  std::set<const double*> removed;
  for (std::size_t k = 0; k < count; ++k) {
    Keyframe& kf = *keyframes_[k];
    removed.insert(kf.pose.data());
    to_eliminate.push_back(kf.global);
    if (kf.odometry.cost) to_eliminate.push_back(kf.odometry);
    marginalized_motion_.push_back({kf.t_k_ns, se3FromParameters(kf.pose.data()), kf.twist});
  }
  Keyframe& first_kept = *keyframes_[count];
  if (first_kept.odometry.cost) to_eliminate.push_back(first_kept.odometry);
  if (prior_) to_eliminate.push_back(*prior_);
  prior_ = marginalize(to_eliminate, removed, options_.robust_loss_scale);
  first_kept.odometry = {};
  keyframes_.erase(keyframes_.begin(), keyframes_.begin() + static_cast<std::ptrdiff_t>(count));
  marginalized_ += count;
}

std::vector<Factor> SlidingWindow::factors() const {
  std::vector<Factor> out;
  for (const auto& kf : keyframes_) {
    out.push_back(kf->global);
    if (kf->odometry.cost) out.push_back(kf->odometry);
  }
  if (prior_) out.push_back(*prior_);
  return out;
}

// Adds the factors (and the pin, if any) to a fresh problem; returns the residual blocks without
// the pin, for evaluating the information.
std::vector<ceres::ResidualBlockId> SlidingWindow::buildProblem(ceres::Problem& problem, ceres::CostFunction* pin) {
  std::vector<ceres::ResidualBlockId> ids;
  for (const Factor& f : factors()) {
    std::vector<double*> blocks;
    for (const Block& b : f.blocks) blocks.push_back(b.data);
    ceres::LossFunction* loss = f.robust ? new ceres::HuberLoss(options_.robust_loss_scale) : nullptr;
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

SolveOutcome SlidingWindow::solve(int iterations, ceres::CostFunction* pin) {
  ceres::Problem problem(unownedProblem());
  buildProblem(problem, pin);
  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  solver_options.max_num_iterations = iterations;
  solver_options.num_threads = 1;
  solver_options.logging_type = ceres::SILENT;
  solver_options.function_tolerance = 1e-10;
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

Eigen::MatrixXd SlidingWindow::calibrationInformation() {
  ceres::Problem problem(unownedProblem());
  ceres::Problem::EvaluateOptions evaluate;
  evaluate.residual_blocks = buildProblem(problem, nullptr);
  for (const auto& kf : keyframes_) evaluate.parameter_blocks.push_back(kf->pose.data());
  if (translation_frame_free_) evaluate.parameter_blocks.push_back(translation_frame_);  // a nuisance, eliminated
  for (const Block& b : model_.calibrationBlocks()) evaluate.parameter_blocks.push_back(b.data);
  ceres::CRSMatrix crs;
  double cost = 0.0;
  if (!problem.Evaluate(evaluate, &cost, nullptr, nullptr, &crs) || !std::isfinite(cost)) {
    throw NumericalFailure("the calibration's information could not be evaluated (non-finite residuals)");
  }

  std::vector<Eigen::Triplet<double>> triplets;
  for (int row = 0; row < crs.num_rows; ++row) {
    for (int k = crs.rows[row]; k < crs.rows[row + 1]; ++k) triplets.emplace_back(row, crs.cols[k], crs.values[k]);
  }
  Eigen::SparseMatrix<double> J(crs.num_rows, crs.num_cols);
  J.setFromTriplets(triplets.begin(), triplets.end());
  const Eigen::SparseMatrix<double> H = J.transpose() * J;
  // Eliminates the leading columns (body poses, translation frame): core/schur_complement.h.
  return schurComplement(H, crs.num_cols - model_.calibrationTangentSize());
}

std::vector<MotionSample> SlidingWindow::motionSamples() const {
  std::vector<MotionSample> samples = marginalized_motion_;
  for (const auto& kf : keyframes_) samples.push_back({kf->t_k_ns, se3FromParameters(kf->pose.data()), kf->twist});
  return samples;
}

}  // namespace obscal::detail
