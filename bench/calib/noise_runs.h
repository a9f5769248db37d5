// Simulated data for the benchmarks, on top of the calibrator tests' cases (calibration_data.h).
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "calibration_data.h"
#include "obscal/calib/calibration_result.h"

namespace obscal::bench {

using Vector7d = Eigen::Matrix<double, 7, 1>;
using Matrix7d = Eigen::Matrix<double, 7, 7>;

// The odometry noise of a run.
//   kWhitePose   every odometry pose perturbed independently with the case's sigmas (drift-free
//                odometry: PoseStreamOptions::noise).
//   kRandomWalk  the calibrator's model: every 100 Hz increment perturbed independently with
//                optionsFor(c)'s *_per_sqrt_s times sqrt(dt), so that the odometry drifts as the
//                calibrator assumes (PoseStreamOptions::drift).
enum class OdometryNoise { kWhitePose, kRandomWalk };
const char* odometryNoiseName(OdometryNoise kind);

// The case's motion (from c.seed) with the stream noise drawn from noise_seed. Monte Carlo runs over
// the noise of one fixed trajectory share one truth, hence one Cramer-Rao bound; simulateCase would
// redraw the motion with every seed.
simulation::SimulatedData simulateNoiseRun(const test::CalibrationCase& c, std::uint32_t noise_seed,
                                           OdometryNoise odometry = OdometryNoise::kWhitePose);

// How the simulator's pose noise (dphi, dr), C = Exp(dphi) C and r = r + dr independently
// (sensor_streams.h), appears in the split left perturbation (SE3::minus) in which the calibrator's
// body states and odometry increments are expressed: (dphi, dr + r^x dphi), r the noise-free position.
// (A global pose's error, globalPoseError, is (dphi, dr) itself: its model matches exactly.)
Matrix6d poseNoiseMap(const Eigen::Vector3d& r);

// Feeds the data in time order and returns the final estimate.
CalibrationEstimate runCalibrator(const test::CalibrationCase& c, const CalibratorOptions& options,
                                  const simulation::SimulatedData& data);

// Estimate minus truth in the covariance's tangent (dphi_bc, dr_cb_b, dtau), C_est = Exp(dphi) C_true.
Vector7d calibrationError(const CalibrationEstimate& e, const test::CalibrationCase& c);

}  // namespace obscal::bench
