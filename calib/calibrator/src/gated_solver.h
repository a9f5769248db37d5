// The gated solve of the calibrator's window (docs/derivations.md (D40)-(D41)): solve, read the
// gate on the marginal information and the motion classes, and when the unobservable subspace has
// changed, pin the new one at the prior and solve again, so that unobservable directions never
// drift with the solver.
//
// Contract
//   solve() may run Ceres twice and evaluates the information once or twice (the last is kept for
//   odometryScale()); it throws NumericalFailure when the information cannot be evaluated. The motion is classified on the
//   estimated body poses (fused with the global sensor) within the sensor model's motion
//   tolerances, for an IMU body with the IMU configurations' classes and null directions (D, E:
//   imu_null_directions.h); once general on a converged solve it stays general (more data can only
//   break a motion constraint, and the classification is linear in the data, so it is not
//   repeated). The first solve may take kFirstSolveIterationFactor times options.max_iterations.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "calibration_pin.h"
#include "global_sensor_model.h"
#include "sliding_window.h"
#include "obscal/calib/calibration_gate.h"
#include "obscal/calib/calibrator_options.h"

namespace obscal::detail {

class GatedSolver {
 public:
  GatedSolver(const CalibratorOptions& options, GlobalSensorModel& model, SlidingWindow& window)
      : options_(options), model_(model), window_(window) {}

  // `noise`: the levels in use (they widen the motion tolerances of some sensors).
  GateResult solve(const NoiseLevels& noise);
  // The outcome of the last Ceres solve.
  const SolveOutcome& lastSolve() const { return last_solve_; }
  // The odometry's scale at the last solve with its standard deviations (the body states and
  // nuisances eliminated, the calibration too along the directions the gate does not hold, the held
  // ones fixed at the prior), from the information the gate read; std::nullopt when it is not
  // estimated.
  std::optional<OdometryScaleEstimate> odometryScale() const;

 private:
  std::vector<NullDirection> analyticNullDirections(const NoiseLevels& noise);
  std::vector<NullDirection> imuNullDirections(std::vector<MotionSample> motion, const MotionTolerances& tolerances);
  GateResult gate(const NoiseLevels& noise);
  // The columns of information_ before the calibration's: 2 when the scale is estimated, else 0.
  int scaleColumns() const;
  // information_ with the scale eliminated.
  Eigen::MatrixXd calibrationInformation() const;
  bool latchGeneral(const MotionClassification& classes) const;

  static constexpr int kFirstSolveIterationFactor = 5;

  const CalibratorOptions& options_;
  GlobalSensorModel& model_;
  SlidingWindow& window_;
  bool motion_is_general_ = false;
  bool solved_once_ = false;
  std::vector<Eigen::VectorXd> held_;  // the directions the pin holds at the prior
  Eigen::MatrixXd information_;        // of the last gate: SlidingWindow::marginalInformation
  std::shared_ptr<CalibrationPinCost> pin_;
  SolveOutcome last_solve_;
};

}  // namespace obscal::detail
