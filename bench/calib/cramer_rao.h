// Cramer-Rao bounds of the calibration (dphi_bc, dr_cb_b, dtau) at the truth, for the factors the
// calibrator builds: one keyframe per global pose at its true body time, odometry increments between
// consecutive keyframes, and the global pose factors (obscal/models: relative_pose.h, global_pose.h,
// analytic Jacobians, true twist, dt = 0). Body poses (and nuisances) are eliminated by the Schur
// complement; the inverse of the calibration's marginal information is the bound.
//
// Three 7x7 covariances:
//   model      the calibrator's own noise model: increments as a random walk (options'
//              *_per_sqrt_s times sqrt(dt)), isotropic global noise in globalPoseError's
//              coordinates. Its reported covariance estimates this.
//   simulated  the noise the data really carry: on the odometry, for kWhitePose (the simulator,
//              sensor_streams.h) independent white noise on every pose (absolute poses in an unknown
//              odometry frame, the 6-dof T_oa a nuisance; equivalent to increments with correlated
//              noise; noise_runs.h: poseNoiseMap), for kRandomWalk the calibrator's own model; on the
//              global poses the simulator's noise, which is the model's. The physical limit of this data.
//   predicted  the error covariance of the calibrator's weighted least squares (weights of `model`)
//              under the simulated noise (sandwich H^-1 J^T W M Sigma M^T W J H^-1, linearised, no
//              robust loss): what its RMSE should be if nothing but the noise model is off.
// Only the local poses at the keyframe times count, as in the calibrator (the 100 Hz samples between
// keyframes only enter its twist, which is an input here).
#pragma once

#include "calibration_data.h"
#include "noise_runs.h"

namespace obscal::bench {

struct CramerRaoBounds {
  Matrix7d model;
  Matrix7d simulated;
  Matrix7d predicted;
};

CramerRaoBounds cramerRaoBounds(const test::CalibrationCase& c, const simulation::Motion& motion,
                                const std::vector<simulation::GlobalPoseSample>& global_stamps,
                                const CalibratorOptions& options, OdometryNoise odometry);

}  // namespace obscal::bench
