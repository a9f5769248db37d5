#include "obscal/calib/calibrator.h"

#include <algorithm>
#include <array>
#include <deque>
#include <optional>
#include <set>
#include <sstream>

#include <ceres/ceres.h>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Eigen/SVD>

#include "calibration_pin.h"
#include "factor.h"
#include "marginalization.h"
#include "obscal/calib/calibration_gate.h"
#include "obscal/calib/cost_functions.h"
#include "obscal/core/ceres_manifolds.h"
#include "obscal/core/errors.h"
#include "obscal/core/trajectory.h"
#include "obscal/initialization/alignment.h"
#include "obscal/initialization/extrinsic_rotation.h"
#include "obscal/initialization/time_offset.h"
#include "obscal/observability/motion_classes.h"
#include "obscal/observability/null_directions.h"

namespace obscal {
namespace {

const Se3Manifold kSe3Manifold;

struct GlobalSample {
  Timestamp t_c_ns = 0;
  SE3 T_ac;                 // pose sensor
  Eigen::Vector3d r_ca_a;   // position sensor
  Eigen::MatrixXd covariance;
};

struct Keyframe {
  Timestamp t_k_ns = 0;
  std::array<double, 7> pose{};  // T_ab_k, layout of Se3Manifold
  SE3 T_ob;                      // odometry pose at t_k
  BodyTwist twist;               // odometry twist at t_k
  detail::Factor global;
  detail::Factor odometry;       // to the previous keyframe; empty for the first or after marginalisation
};

void validateOptions(const CalibratorOptions& o) {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) throw InvalidArgument(std::string("CalibratorOptions.") + name + " must be positive");
  };
  positive(o.local_rotation_noise_rad_per_sqrt_s, "local_rotation_noise_rad_per_sqrt_s");
  positive(o.local_translation_noise_m_per_sqrt_s, "local_translation_noise_m_per_sqrt_s");
  positive(o.global_rotation_noise_rad, "global_rotation_noise_rad");
  positive(o.global_translation_noise_m, "global_translation_noise_m");
  positive(o.robust_loss_scale, "robust_loss_scale");
  positive(o.tolerances.rotation_rad, "tolerances.rotation_rad");
  positive(o.tolerances.translation_m, "tolerances.translation_m");
  positive(o.tolerances.time_s, "tolerances.time_s");
  positive(o.initialisation_duration_s, "initialisation_duration_s");
  positive(o.max_local_gap_s, "max_local_gap_s");
  if (!(o.time_offset_search_min_s < o.time_offset_search_max_s)) {
    throw InvalidArgument("CalibratorOptions: time_offset_search_min_s must be below time_offset_search_max_s");
  }
  if (o.window_keyframes < 4) throw InvalidArgument("CalibratorOptions.window_keyframes must be at least 4");
  if (o.max_iterations < 1) throw InvalidArgument("CalibratorOptions.max_iterations must be at least 1");
}

}  // namespace

struct Calibrator::Impl {
  explicit Impl(const CalibratorOptions& o) : options(o) {
    toParameters(o.prior_T_bc, T_bc.data());
    toParameters(o.prior_T_bc, prior_T_bc.data());
    lever = o.prior_T_bc.translation();
    tau[0] = o.prior_tau_bc_s;
  }

  bool positionSensor() const { return options.global_kind == GlobalSensorKind::kPosition; }

  // --- calibration blocks ---
  std::vector<detail::Block> calibrationBlocks() {
    std::vector<detail::Block> blocks;
    if (positionSensor()) {
      blocks.push_back({lever.data(), 3, 3, nullptr});
    } else {
      blocks.push_back({T_bc.data(), 7, 6, &kSe3Manifold});
    }
    blocks.push_back({tau, 1, 1, nullptr});
    return blocks;
  }
  detail::Block poseBlock(Keyframe& kf) { return {kf.pose.data(), 7, 6, &kSe3Manifold}; }

  // --- local odometry lookup: pose and body twist at any covered time ---
  // The twist is a central difference over +-kTwistHalfWindow (shortened near the ends of the
  // buffer): wide enough that pose noise of the odometry does not dominate it (differencing
  // neighbouring samples would amplify it by the sample rate), short enough for the first-order
  // time shift it feeds.
  static constexpr double kTwistHalfWindow = 0.1;

  SE3 localPoseAt(Timestamp t) const {
    const auto it = std::lower_bound(local.begin(), local.end(), t,
                                     [](const StampedPose& p, Timestamp v) { return p.t_ns < v; });
    const std::size_t i = static_cast<std::size_t>(it - local.begin());
    const std::size_t first = i >= 3 ? i - 3 : 0;
    const std::size_t last = std::min(local.size(), i + 3);
    const Trajectory neighbourhood(std::vector<StampedPose>(local.begin() + static_cast<std::ptrdiff_t>(first),
                                                            local.begin() + static_cast<std::ptrdiff_t>(last)));
    return neighbourhood.poseAt(t);
  }

  // True when t falls between two local samples further apart than max_local_gap_s.
  bool inLocalGap(Timestamp t) const {
    const auto after = std::lower_bound(local.begin(), local.end(), t,
                                        [](const StampedPose& p, Timestamp v) { return p.t_ns < v; });
    if (after == local.begin() || after == local.end()) return false;
    return toSeconds(after->t_ns - std::prev(after)->t_ns) > options.max_local_gap_s;
  }

  std::optional<std::pair<SE3, BodyTwist>> localAt(Timestamp t) const {
    if (local.size() < 2 || t < local.front().t_ns || t > local.back().t_ns) return std::nullopt;
    const Timestamp h = fromSeconds(kTwistHalfWindow);
    const Timestamp before = std::max(local.front().t_ns, t - h);
    const Timestamp after = std::min(local.back().t_ns, t + h);
    const SE3 T = localPoseAt(t);
    const SE3 T_before = localPoseAt(before);
    const SE3 T_after = localPoseAt(after);
    const double span = toSeconds(after - before);
    BodyTwist twist;
    if (span > 0.0) {
      twist.omega_ba_b = (T_before.rotation().inverse() * T_after.rotation()).Log() / span;
      twist.v_ba_b = T.rotation().matrix().transpose() * (T_after.translation() - T_before.translation()) / span;
    }
    return std::make_pair(T, twist);
  }

  // --- initialisation ---
  bool tryInitialise(bool force) {
    if (local.size() < 2 || pending.size() < 2) {
      status = "waiting for data: need local and global measurements";
      return false;
    }
    const Timestamp overlap_begin = std::max(local.front().t_ns, pending.front().t_c_ns);
    const Timestamp overlap_end = std::min(local.back().t_ns, pending.back().t_c_ns);
    const double overlap_s = toSeconds(overlap_end - overlap_begin);
    if (!force && overlap_s < options.initialisation_duration_s) {
      status = "waiting for data: " + std::to_string(overlap_s) + " s of overlapping data so far";
      return false;
    }
    const Trajectory local_traj(std::vector<StampedPose>(local.begin(), local.end()));
    double tau_init = options.prior_tau_bc_s;
    SO3 C_bc = options.prior_T_bc.rotation();
    std::ostringstream notes;
    AlignmentEstimate alignment;
    if (positionSensor()) {
      std::vector<StampedPosition> positions;
      for (const GlobalSample& s : pending) positions.push_back({s.t_c_ns, s.r_ca_a});
      if (options.initialise_from_data) {
        const TimeOffsetEstimate t = estimateTimeOffsetFromSpeeds(
            local_traj, positions, {options.time_offset_search_min_s, options.time_offset_search_max_s});
        if (t.ok) tau_init = t.tau_bc_s;
        notes << "time offset: " << (t.ok ? "from speed correlation" : "prior (" + t.reason + ")");
      }
      alignment = estimateAlignmentAndLeverArm(local_traj, positions, tau_init);
    } else {
      std::vector<StampedPose> globals;
      for (const GlobalSample& s : pending) globals.push_back({s.t_c_ns, s.T_ac});
      const Trajectory global_traj(std::move(globals));
      if (options.initialise_from_data) {
        const TimeOffsetEstimate t = estimateTimeOffsetFromRotationRates(
            local_traj, global_traj, {options.time_offset_search_min_s, options.time_offset_search_max_s});
        if (t.ok) tau_init = t.tau_bc_s;
        notes << "time offset: " << (t.ok ? "from rotation-rate correlation" : "prior (" + t.reason + ")");
        const RotationEstimate r = estimateExtrinsicRotation(local_traj, global_traj, tau_init);
        if (r.ok) {
          C_bc = r.C_bc;
          notes << "; rotation: hand-eye";
        } else if (const auto from_paths = rotationFromPathAlignment(local_traj, tau_init)) {
          C_bc = *from_paths;
          notes << "; rotation: from the aligned paths (hand-eye: " << r.reason << ")";
        } else {
          notes << "; rotation: prior (" << r.reason << ")";
        }
      }
      alignment = estimateAlignmentAndTranslation(local_traj, global_traj, tau_init, C_bc);
    }
    if (!alignment.ok) {
      status = "initialisation refused: " + alignment.reason + " (" + notes.str() + ")";
      return false;
    }
    T_ao = alignment.T_ao;
    tau_ref = tau_init;
    tau[0] = tau_init;
    if (positionSensor()) {
      lever = options.initialise_from_data ? alignment.T_bc.translation() : options.prior_T_bc.translation();
    } else {
      const SE3 T_bc_init(C_bc, options.initialise_from_data ? alignment.T_bc.translation()
                                                             : options.prior_T_bc.translation());
      toParameters(T_bc_init, T_bc.data());
    }
    initialised = true;
    status = "initialised (" + notes.str() + ")";
    return true;
  }

  // When hand-eye fails (too little rotation), the odometry frame is aligned to the world by the
  // sensors' paths (positions, as for a GPS; the lever arm barely matters at that stage), and then
  // C_bc = mean of C_ob^T C_ao^T C_ac: this fixes every rotation direction the paths determine.
  std::optional<SO3> rotationFromPathAlignment(const Trajectory& local_traj, double tau_bc_s) const {
    std::vector<StampedPosition> positions;
    for (const GlobalSample& s : pending) positions.push_back({s.t_c_ns, s.T_ac.translation()});
    const AlignmentEstimate paths = estimateAlignmentAndLeverArm(local_traj, positions, tau_bc_s);
    if (!paths.ok) return std::nullopt;
    Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
    for (const GlobalSample& s : pending) {
      const Timestamp t_b = s.t_c_ns + fromSeconds(tau_bc_s);
      if (!local_traj.contains(t_b)) continue;
      sum += (local_traj.poseAt(t_b).rotation().inverse() * paths.T_ao.rotation().inverse() * s.T_ac.rotation()).matrix();
    }
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(sum, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d R = svd.matrixU() * svd.matrixV().transpose();
    if (R.determinant() < 0) return std::nullopt;
    return SO3::fromMatrix(R);
  }

  // --- keyframes ---
  void processPending(bool flush) {
    // A keyframe waits until the local stream covers its twist window on both sides: a window cut
    // short at the newest local sample would centre the difference quotient off the keyframe and
    // turn the body velocity by omega * (the shift).
    const Timestamp margin = flush ? 0 : fromSeconds(kTwistHalfWindow + 0.01);
    while (!pending.empty()) {
      const GlobalSample& s = pending.front();
      const Timestamp t_k = s.t_c_ns + fromSeconds(tau_ref);
      if (t_k < local.front().t_ns || (!window.empty() && t_k <= window.back()->t_k_ns)) {
        ++counts.rejected_outside_local_span;
        pending.pop_front();
        continue;
      }
      if (local.back().t_ns < t_k + margin) {
        if (flush) {
          ++counts.rejected_outside_local_span;
          pending.pop_front();
          continue;
        }
        break;
      }
      addKeyframe(s, t_k);
      pending.pop_front();
    }
    trimLocal();
  }

  void addKeyframe(const GlobalSample& s, Timestamp t_k) {
    if (inLocalGap(t_k)) {
      ++counts.rejected_in_local_gap;
      return;
    }
    const auto here = localAt(t_k);
    if (!here) {
      ++counts.rejected_outside_local_span;
      return;
    }
    auto kf = std::make_unique<Keyframe>();
    kf->t_k_ns = t_k;
    kf->T_ob = here->first;
    if (window.empty()) {
      toParameters(T_ao * kf->T_ob, kf->pose.data());
    } else {
      const Keyframe& prev = *window.back();
      const SE3 increment = prev.T_ob.inverse() * kf->T_ob;
      toParameters(se3FromParameters(prev.pose.data()) * increment, kf->pose.data());
      const double dt = toSeconds(t_k - prev.t_k_ns);
      Vector6d variances;
      variances << Eigen::Vector3d::Constant(std::pow(options.local_rotation_noise_rad_per_sqrt_s, 2) * dt + 1e-12),
          Eigen::Vector3d::Constant(std::pow(options.local_translation_noise_m_per_sqrt_s, 2) * dt + 1e-12);
      kf->odometry.cost = std::make_shared<RelativePoseCost>(increment, variances.asDiagonal().toDenseMatrix());
      kf->odometry.blocks = {{window.back()->pose.data(), 7, 6, &kSe3Manifold}, poseBlock(*kf)};
    }
    const std::vector<detail::Block> calib = calibrationBlocks();
    if (positionSensor()) {
      kf->global.cost = std::make_shared<GlobalPositionCost>(s.r_ca_a, s.covariance, here->second, s.t_c_ns, t_k);
    } else {
      kf->global.cost = std::make_shared<GlobalPoseCost>(s.T_ac, s.covariance, here->second, s.t_c_ns, t_k);
    }
    kf->global.blocks = {poseBlock(*kf), calib[0], calib[1]};
    kf->global.robust = true;
    kf->twist = here->second;
    window.push_back(std::move(kf));
    ++counts.keyframes;

    const std::size_t batch = std::max<std::size_t>(1, options.window_keyframes / 2);
    if (window.size() > options.window_keyframes + batch) {
      solveGated();
      marginalizeOldest(batch);
    }
  }

  void trimLocal() {
    // Keep the local samples that future keyframes may still need (around the next body time).
    if (!initialised || local.size() < 8) return;
    Timestamp keep_from = window.empty() ? local.front().t_ns : window.back()->t_k_ns;
    if (!pending.empty()) keep_from = std::min(keep_from, pending.front().t_c_ns + fromSeconds(tau_ref));
    keep_from -= fromSeconds(1.0);
    while (local.size() > 8 && local[4].t_ns < keep_from) local.pop_front();
  }

  void marginalizeOldest(std::size_t count) {
    std::vector<detail::Factor> factors;
    std::set<const double*> removed;
    for (std::size_t k = 0; k < count; ++k) {
      Keyframe& kf = *window[k];
      removed.insert(kf.pose.data());
      factors.push_back(kf.global);
      if (kf.odometry.cost) factors.push_back(kf.odometry);
    }
    for (std::size_t k = 0; k < count; ++k) {
      marginalized_motion.push_back({window[k]->t_k_ns, se3FromParameters(window[k]->pose.data()), window[k]->twist});
    }
    Keyframe& first_kept = *window[count];
    if (first_kept.odometry.cost) factors.push_back(first_kept.odometry);
    if (prior) factors.push_back(*prior);
    prior = detail::marginalize(factors, removed, options.robust_loss_scale);
    first_kept.odometry = {};
    window.erase(window.begin(), window.begin() + static_cast<std::ptrdiff_t>(count));
    counts.marginalized += count;
  }

  // --- solving ---
  std::vector<detail::Factor> windowFactors() const {
    std::vector<detail::Factor> factors;
    for (const auto& kf : window) {
      factors.push_back(kf->global);
      if (kf->odometry.cost) factors.push_back(kf->odometry);
    }
    if (prior) factors.push_back(*prior);
    return factors;
  }

  // Adds the factors (and, optionally, the pins) to a fresh problem; returns its residual blocks
  // without the pins, for evaluating the information.
  std::vector<ceres::ResidualBlockId> buildProblem(ceres::Problem& problem, bool with_pins) {
    std::vector<ceres::ResidualBlockId> ids;
    for (const detail::Factor& f : windowFactors()) {
      std::vector<double*> blocks;
      for (const detail::Block& b : f.blocks) blocks.push_back(b.data);
      ceres::LossFunction* loss = f.robust ? new ceres::HuberLoss(options.robust_loss_scale) : nullptr;
      ids.push_back(problem.AddResidualBlock(f.cost.get(), loss, blocks));
    }
    for (const auto& kf : window) problem.SetManifold(kf->pose.data(), const_cast<Se3Manifold*>(&kSe3Manifold));
    if (!positionSensor()) problem.SetManifold(T_bc.data(), const_cast<Se3Manifold*>(&kSe3Manifold));
    if (with_pins && !held.empty()) {
      std::vector<detail::Block> calib = calibrationBlocks();
      std::vector<std::vector<double>> prior_values;
      if (positionSensor()) {
        const Eigen::Vector3d r = options.prior_T_bc.translation();
        prior_values.push_back({r.x(), r.y(), r.z()});
      } else {
        prior_values.emplace_back(prior_T_bc.begin(), prior_T_bc.end());
      }
      prior_values.push_back({options.prior_tau_bc_s});
      pin = std::make_shared<detail::CalibrationPinCost>(calib, prior_values, held, held_scale);
      problem.AddResidualBlock(pin.get(), nullptr, {calib[0].data, calib[1].data});
    }
    return ids;
  }

  void solve(int iterations) {
    ceres::Problem::Options problem_options;
    problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    problem_options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(problem_options);
    buildProblem(problem, true);
    ceres::Solver::Options solver_options;
    solver_options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    solver_options.max_num_iterations = iterations;
    solver_options.num_threads = 1;
    solver_options.logging_type = ceres::SILENT;
    solver_options.function_tolerance = 1e-10;
    ceres::Solver::Summary summary;
    ceres::Solve(solver_options, &problem, &summary);
    normaliseQuaternions();
  }

  void normaliseQuaternions() {
    auto normalise = [](double* q) { Eigen::Map<Eigen::Vector4d>(q).normalize(); };
    for (auto& kf : window) normalise(kf->pose.data());
    normalise(T_bc.data());
  }

  // Marginal information of the calibration (Schur complement of the body poses), tangent order
  // of calibration_gate.h, from the window and the prior, without the pins.
  Eigen::MatrixXd calibrationInformation() {
    ceres::Problem::Options problem_options;
    problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    problem_options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(problem_options);
    ceres::Problem::EvaluateOptions evaluate;
    evaluate.residual_blocks = buildProblem(problem, false);
    for (const auto& kf : window) evaluate.parameter_blocks.push_back(kf->pose.data());
    for (const detail::Block& b : calibrationBlocks()) evaluate.parameter_blocks.push_back(b.data);
    ceres::CRSMatrix crs;
    problem.Evaluate(evaluate, nullptr, nullptr, nullptr, &crs);

    std::vector<Eigen::Triplet<double>> triplets;
    for (int row = 0; row < crs.num_rows; ++row) {
      for (int k = crs.rows[row]; k < crs.rows[row + 1]; ++k) triplets.emplace_back(row, crs.cols[k], crs.values[k]);
    }
    Eigen::SparseMatrix<double> J(crs.num_rows, crs.num_cols);
    J.setFromTriplets(triplets.begin(), triplets.end());
    const Eigen::SparseMatrix<double> H = J.transpose() * J;
    const int n_calib = positionSensor() ? 4 : 7;
    const int n_body = crs.num_cols - n_calib;
    Eigen::SparseMatrix<double> H_nn = H.topLeftCorner(n_body, n_body);
    const Eigen::MatrixXd H_nc = Eigen::MatrixXd(H.topRightCorner(n_body, n_calib));
    const Eigen::MatrixXd H_cc = Eigen::MatrixXd(H.bottomRightCorner(n_calib, n_calib));
    // Ridge of 1e-12 of the largest diagonal keeps the elimination defined if a body direction is
    // unconstrained (it then couples to nothing in the calibration).
    double max_diag = 1.0;
    for (int k = 0; k < n_body; ++k) max_diag = std::max(max_diag, H_nn.coeff(k, k));
    Eigen::SparseMatrix<double> ridge(n_body, n_body);
    ridge.setIdentity();
    H_nn += 1e-12 * max_diag * ridge;
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(H_nn);
    return H_cc - H_nc.transpose() * ldlt.solve(H_nc);
  }

  // The analytic null directions of the motion classes of all data so far (within the trust
  // tolerances), from obscal::observability.
  // More data can only break a motion constraint, never restore one: once the motion is general,
  // it stays general and the classification (linear in the data) is not repeated.
  // The motion is classified on the estimated body poses (fused with the global sensor), not on the
  // raw odometry, whose drift alone could break a constraint such as a fixed rotation axis.
  std::vector<NullDirection> analyticNullDirections() {
    if (motion_is_general) return {};
    std::vector<MotionSample> motion_samples = marginalized_motion;
    for (const auto& kf : window) motion_samples.push_back({kf->t_k_ns, se3FromParameters(kf->pose.data()), kf->twist});
    const MotionClassification classes =
        classifyMotion(motion_samples, MotionTolerances{options.tolerances.rotation_rad, options.tolerances.translation_m});
    motion_is_general = classes.classes.size() == 1 && classes.classes.front() == MotionClass::kGeneral;
    return positionSensor() ? globalPositionNullDirections(motion_samples, classes, lever)
                            : globalPoseNullDirections(motion_samples, classes);
  }

  GateResult gate() {
    return applyObservabilityGate(calibrationInformation(), analyticNullDirections(), options.global_kind,
                                  options.tolerances);
  }

  // Solves, gates, and when the unobservable subspace changed, holds the new one at the prior and
  // solves again: unobservable directions never drift with the solver.
  GateResult solveGated() {
    solve(options.max_iterations);
    GateResult result = gate();
    if (!sameSubspace(result.held_directions, held)) {
      held = result.held_directions;
      held_scale = result.scale;
      solve(options.max_iterations);
      result = gate();
    }
    return result;
  }

  static bool sameSubspace(const std::vector<Eigen::VectorXd>& a, const std::vector<Eigen::VectorXd>& b) {
    if (a.size() != b.size()) return false;
    for (const Eigen::VectorXd& v : a) {
      double inside = 0.0;
      for (const Eigen::VectorXd& w : b) inside += std::pow(v.dot(w), 2);
      if (inside < 0.99) return false;
    }
    return true;
  }

  CalibrationEstimate estimate() {
    CalibrationEstimate out;
    if (!initialised && !tryInitialise(true)) {
      out.status = status;
      out.counts = counts;
      return out;
    }
    processPending(true);
    if (window.size() < 2) {
      out.status = "waiting for data: fewer than 2 keyframes";
      out.counts = counts;
      return out;
    }
    const GateResult result = solveGated();
    out.valid = true;
    out.status = status;
    out.T_bc = positionSensor() ? SE3(SO3(), lever) : se3FromParameters(T_bc.data());
    out.tau_bc_s = tau[0];
    out.covariance = result.covariance;
    out.parameters = result.parameters;
    out.counts = counts;
    return out;
  }

  // Common checks of a global measurement: fills `use` with the covariance to use, or returns the
  // reason to reject it.
  std::optional<std::string> checkGlobal(Timestamp t_c_ns, const Eigen::MatrixXd* covariance,
                                         const Eigen::MatrixXd& fallback, Eigen::MatrixXd& use) {
    if (t_c_ns <= last_global_ns) {
      ++counts.rejected_out_of_order;
      return "global stamp " + std::to_string(t_c_ns) + " ns is not after the previous one";
    }
    use = covariance ? *covariance : fallback;
    try {
      validateCovariance(use, "global measurement covariance");
    } catch (const InvalidArgument& e) {
      ++counts.rejected_bad_covariance;
      return std::string(e.what());
    }
    return std::nullopt;
  }

  CalibratorOptions options;
  MeasurementCounts counts;
  std::deque<StampedPose> local;
  std::deque<GlobalSample> pending;
  bool initialised = false;
  std::string status = "waiting for data";
  SE3 T_ao;
  double tau_ref = 0.0;
  std::array<double, 7> T_bc{};
  std::array<double, 7> prior_T_bc{};
  Eigen::Vector3d lever = Eigen::Vector3d::Zero();
  double tau[1] = {0.0};
  std::deque<std::unique_ptr<Keyframe>> window;
  std::vector<MotionSample> marginalized_motion;  // estimated pose and twist of every marginalised keyframe
  bool motion_is_general = false;
  std::optional<detail::Factor> prior;
  std::vector<Eigen::VectorXd> held;
  Eigen::VectorXd held_scale;
  std::shared_ptr<detail::CalibrationPinCost> pin;
  Timestamp last_global_ns = std::numeric_limits<Timestamp>::min();
};

Calibrator::Calibrator(const CalibratorOptions& options) : impl_(nullptr) {
  validateOptions(options);
  impl_ = std::make_unique<Impl>(options);
}

Calibrator::~Calibrator() = default;

MeasurementStatus Calibrator::addLocalPose(Timestamp t_ns, const SE3& T_ob) {
  Impl& s = *impl_;
  if (!T_ob.translation().allFinite() || !T_ob.rotation().matrix().allFinite()) {
    ++s.counts.rejected_non_finite;
    return {false, "local pose is not finite"};
  }
  if (!s.local.empty() && t_ns <= s.local.back().t_ns) {
    ++s.counts.rejected_out_of_order;
    return {false, "local pose stamp " + std::to_string(t_ns) + " ns is not after the previous one"};
  }
  s.local.push_back({t_ns, T_ob});
  ++s.counts.local_accepted;
  if (s.initialised) s.processPending(false);
  return {true, {}};
}

MeasurementStatus Calibrator::addGlobalPose(Timestamp t_c_ns, const SE3& T_ac, const Matrix6d* covariance) {
  Impl& s = *impl_;
  if (s.positionSensor()) throw InvalidArgument("Calibrator: configured for a global position sensor, got a pose");
  if (!T_ac.translation().allFinite() || !T_ac.rotation().matrix().allFinite()) {
    ++s.counts.rejected_non_finite;
    return {false, "global pose is not finite"};
  }
  const Eigen::MatrixXd given = covariance ? Eigen::MatrixXd(*covariance) : Eigen::MatrixXd();
  Eigen::MatrixXd use;
  if (auto why = s.checkGlobal(t_c_ns, covariance ? &given : nullptr,
                             globalPoseCovariance(s.options.global_rotation_noise_rad, s.options.global_translation_noise_m), use)) {
    return {false, *why};
  }
  s.last_global_ns = t_c_ns;
  s.pending.push_back({t_c_ns, T_ac, Eigen::Vector3d::Zero(), use});
  ++s.counts.global_accepted;
  if (!s.initialised) s.tryInitialise(false);
  if (s.initialised) s.processPending(false);
  return {true, {}};
}

MeasurementStatus Calibrator::addGlobalPosition(Timestamp t_c_ns, const Eigen::Vector3d& r_ca_a,
                                                const Eigen::Matrix3d* covariance) {
  Impl& s = *impl_;
  if (!s.positionSensor()) throw InvalidArgument("Calibrator: configured for a global pose sensor, got a position");
  if (!r_ca_a.allFinite()) {
    ++s.counts.rejected_non_finite;
    return {false, "global position is not finite"};
  }
  const Eigen::MatrixXd given = covariance ? Eigen::MatrixXd(*covariance) : Eigen::MatrixXd();
  const double sigma = s.options.global_translation_noise_m;
  Eigen::MatrixXd use;
  if (auto why = s.checkGlobal(t_c_ns, covariance ? &given : nullptr,
                             Eigen::Matrix3d::Identity() * sigma * sigma, use)) {
    return {false, *why};
  }
  s.last_global_ns = t_c_ns;
  s.pending.push_back({t_c_ns, SE3(), r_ca_a, use});
  ++s.counts.global_accepted;
  if (!s.initialised) s.tryInitialise(false);
  if (s.initialised) s.processPending(false);
  return {true, {}};
}

CalibrationEstimate Calibrator::estimate() { return impl_->estimate(); }
const MeasurementCounts& Calibrator::counts() const { return impl_->counts; }
bool Calibrator::initialised() const { return impl_->initialised; }
const CalibratorOptions& Calibrator::options() const { return impl_->options; }

}  // namespace obscal
