#include "gated_solver.h"

#include <cmath>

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

std::vector<NullDirection> GatedSolver::analyticNullDirections(const NoiseLevels& noise) {
  if (motion_is_general_) return {};
  const std::vector<MotionSample> motion = window_.motionSamples();
  const double span_s = motion.empty() ? 0.0 : toSeconds(motion.back().t_ns - motion.front().t_ns);
  const MotionClassification classes = classifyMotion(motion, model_.motionTolerances(options_.tolerances, noise, span_s));
  motion_is_general_ = classes.classes.size() == 1 && classes.classes.front() == MotionClass::kGeneral;
  return model_.nullDirections(motion, classes);
}

GateResult GatedSolver::gate(const NoiseLevels& noise) {
  return applyObservabilityGate(window_.calibrationInformation(), analyticNullDirections(noise), model_.kind(),
                                options_.tolerances);
}

GateResult GatedSolver::solve(const NoiseLevels& noise) {
  last_solve_ = window_.solve(options_.max_iterations, pin_.get());
  GateResult result = gate(noise);
  if (!sameSubspace(result.held_directions, held_)) {
    held_ = result.held_directions;
    pin_ = held_.empty() ? nullptr
                         : std::make_shared<CalibrationPinCost>(model_.calibrationBlocks(), model_.priorValues(), held_,
                                                                result.scale);
    last_solve_ = window_.solve(options_.max_iterations, pin_.get());
    result = gate(noise);
  }
  return result;
}

}  // namespace obscal::detail
