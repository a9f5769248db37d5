#include "gated_solver.h"

#include <algorithm>
#include <cmath>

#include <Eigen/QR>

#include "obscal/core/schur_complement.h"
#include "obscal/observability/imu_null_directions.h"
#include "obscal/observability/motion_classes.h"

namespace obscal::detail {
namespace {

// Two held subspaces are the same when every direction of one lies in the other (99 % of it).
bool sameSubspace(const std::vector<Eigen::VectorXd>& a, const std::vector<Eigen::VectorXd>& b) {
  if (a.size() != b.size()) return false;
  for (const Eigen::VectorXd& v : a) {
    double inside = 0.0;
    for (const Eigen::VectorXd& w : b) inside += std::pow(v.dot(w), 2);
    if (inside < 0.99) return false;
  }
  return true;
}

}  // namespace

// Only a converged solve's motion is evidence that a constraint is broken: a window still on its
// way from the initial values has rotation axes and velocities that the data do not show.
bool GatedSolver::latchGeneral(const MotionClassification& classes) const {
  return last_solve_.converged && !last_solve_.failed && classes.classes.size() == 1 &&
         classes.classes.front() == MotionClass::kGeneral;
}

std::vector<NullDirection> GatedSolver::analyticNullDirections(const NoiseLevels& noise) {
  if (motion_is_general_) return {};
  std::vector<MotionSample> motion = window_.motionSamples();
  const double span_s = motion.empty() ? 0.0 : toSeconds(motion.back().t_ns - motion.front().t_ns);
  const MotionTolerances tolerances = model_.motionTolerances(options_.tolerances, noise, span_s);
  if (options_.body_kind == BodySensorKind::kImu) return imuNullDirections(std::move(motion), tolerances);
  const MotionClassification classes = classifyMotion(motion, tolerances);
  motion_is_general_ = latchGeneral(classes);
  return model_.nullDirections(motion, classes);
}

// The IMU configurations' rules read the specific force against gravity, so the estimated
// keyframes are first turned into a world whose gravity is the standard one, (0, 0, -|g|)
// (imuSensorWindowFromPoses assumes it). A rotation of the world changes none of the calibration
// columns (extrinsic and lever arm are in the body, the time offset is a scalar).
std::vector<NullDirection> GatedSolver::imuNullDirections(std::vector<MotionSample> motion,
                                                          const MotionTolerances& tolerances) {
  if (motion.size() < 2) return {};
  const SO3 C_level = SO3::fromQuaternion(
      Eigen::Quaterniond::FromTwoVectors(window_.gravity().normalized(), -Eigen::Vector3d::UnitZ()));
  for (MotionSample& m : motion) m.T_ab = SE3(C_level * m.T_ab.rotation(), C_level.act(m.T_ab.translation()));
  const ImuSensorWindow imu_window = imuSensorWindowFromPoses(motion);
  MotionClassification classes = classifyImuWindow(imu_window, tolerances);
  // The inputs derived from estimated poses carry their noise, differentiated twice: constancy is
  // read from the motion's constraints instead. Without rotation, a constant world velocity, no
  // translation or a constant acceleration keep the rate (zero) and the specific force constant.
  const MotionConstraints& c = classes.constraints;
  if (c.constant_rotation && (c.constant_world_velocity || c.no_translation || c.constant_body_acceleration) &&
      !classes.has(MotionClass::kConstantImuInput)) {
    classes.classes.erase(std::remove(classes.classes.begin(), classes.classes.end(), MotionClass::kGeneral),
                          classes.classes.end());
    classes.classes.push_back(MotionClass::kConstantImuInput);
  }
  motion_is_general_ = latchGeneral(classes);
  return model_.imuNullDirections(imu_window, classes, tolerances);
}

GateResult GatedSolver::gate(const NoiseLevels& noise) {
  const int column = options_.body_kind == BodySensorKind::kImu ? model_.imuCalibrationColumn()
                                                                : kOdometrySystemCalibrationColumn;
  information_ = window_.marginalInformation();
  return applyObservabilityGate(calibrationInformation(), analyticNullDirections(noise), model_.kind(),
                                options_.tolerances, column);
}

int GatedSolver::scaleColumns() const {
  return static_cast<int>(information_.rows()) - model_.calibrationTangentSize();
}

Eigen::MatrixXd GatedSolver::calibrationInformation() const {
  if (scaleColumns() == 0) return information_;
  return schurComplement(information_, Eigen::VectorXd::Zero(information_.rows()), scaleColumns()).information;
}

std::optional<OdometryScaleEstimate> GatedSolver::odometryScale() const {
  std::optional<OdometryScaleEstimate> scale = window_.odometryScale();
  if (!scale || scaleColumns() != 2) return scale;
  // The calibration restricted to the directions the gate does not hold (those are fixed at the
  // prior), then eliminated: the 2x2 block of the inverse.
  const int n = model_.calibrationTangentSize();
  Eigen::MatrixXd free = Eigen::MatrixXd::Identity(n, n);
  if (!held_.empty()) {
    Eigen::MatrixXd held(n, static_cast<Eigen::Index>(held_.size()));
    for (std::size_t i = 0; i < held_.size(); ++i) held.col(static_cast<Eigen::Index>(i)) = held_[i];
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(held);
    free = (qr.householderQ() * Eigen::MatrixXd::Identity(n, n)).rightCols(n - held.cols());
  }
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(2 + n, 2 + free.cols());
  T.topLeftCorner<2, 2>().setIdentity();
  T.bottomRightCorner(n, free.cols()) = free;
  const Eigen::MatrixXd M = T.transpose() * information_ * T;
  const Eigen::MatrixXd covariance = M.ldlt().solve(Eigen::MatrixXd::Identity(M.rows(), M.cols()));
  scale->error_stddev = std::sqrt(covariance(0, 0));
  scale->drift_per_min_stddev = std::sqrt(covariance(1, 1));
  return scale;
}

GateResult GatedSolver::solve(const NoiseLevels& noise) {
  // The first solve starts from the initialisation's values (an IMU's lever arm at its prior is
  // off by its full length): a least-squares solve without the robust loss brings it near the
  // optimum first. Later ones start from the last estimate with only the new keyframes to place.
  const bool first = !solved_once_;
  solved_once_ = true;
  const std::vector<double> start = window_.values();
  auto solveWindow = [&] {
    if (!first) return window_.solve(options_.max_iterations, pin_.get(), SlidingWindow::SolveStart::kNear);
    const int iterations = kFirstSolveIterationFactor * options_.max_iterations;
    window_.solve(iterations, pin_.get(), SlidingWindow::SolveStart::kFar, false);
    return window_.solve(iterations, pin_.get(), SlidingWindow::SolveStart::kFar);
  };
  last_solve_ = solveWindow();
  GateResult result = gate(noise);
  if (!sameSubspace(result.held_directions, held_)) {
    held_ = result.held_directions;
    pin_ = held_.empty() ? nullptr
                         : std::make_shared<CalibrationPinCost>(model_.calibrationBlocks(), model_.priorValues(), held_,
                                                                result.scale);
    // From where the unpinned solve started: a direction it could not determine has carried the
    // window's states with it (the lever arm along a fixed rotation axis moves every position),
    // and pulling it back through the pin alone would take the solver many iterations.
    window_.restore(start);
    last_solve_ = solveWindow();
    result = gate(noise);
  }
  return result;
}

}  // namespace obscal::detail
