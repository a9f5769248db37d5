#include "noise_runs.h"

#include <cmath>
#include <utility>

#include "obscal/core/skew.h"

namespace obscal::bench {

const char* odometryNoiseName(OdometryNoise kind) {
  return kind == OdometryNoise::kWhitePose ? "white pose noise (the simulator's)"
                                           : "random-walk increments (the calibrator's model)";
}

simulation::SimulatedData simulateNoiseRun(const test::CalibrationCase& c, std::uint32_t noise_seed,
                                           OdometryNoise odometry) {
  simulation::MotionOptions motion_options;
  motion_options.duration_s = c.duration_s;
  motion_options.seed = c.seed;
  const simulation::Motion motion = simulation::makeMotion(c.motion, motion_options);

  simulation::PoseStreamOptions local{c.local_rate_hz, {}, noise_seed, {}};
  if (odometry == OdometryNoise::kRandomWalk) {
    const CalibratorOptions model = test::optionsFor(c);
    local.drift.rotation_rad.setConstant(model.local_rotation_noise_rad_per_sqrt_s);
    local.drift.position_m.setConstant(model.local_translation_noise_m_per_sqrt_s);
  } else {
    local.noise.rotation_rad.setConstant(c.local_rotation_sigma_rad);
    local.noise.position_m.setConstant(c.local_position_sigma_m);
  }
  simulation::PoseStreamOptions global{c.global_rate_hz, {}, noise_seed, {}};
  global.noise.rotation_rad.setConstant(c.global_rotation_sigma_rad);
  global.noise.position_m.setConstant(c.global_position_sigma_m);
  const simulation::SensorExtrinsic extrinsic{c.T_bc, c.tau_bc_s};

  return {motion, simulation::simulateLocalPoses(motion, local), simulation::simulateGlobalPoses(motion, extrinsic, global),
          {}, {}};
}

Matrix6d poseNoiseMap(const Eigen::Vector3d& r) {
  Matrix6d M = Matrix6d::Identity();
  M.block<3, 3>(3, 0) = skew(r);
  return M;
}

CalibrationEstimate runCalibrator(const test::CalibrationCase& c, const CalibratorOptions& options,
                                  const simulation::SimulatedData& data) {
  Calibrator calibrator(options);
  test::feed(calibrator, c, data);
  return calibrator.estimate();
}

Vector7d calibrationError(const CalibrationEstimate& e, const test::CalibrationCase& c) {
  Vector7d error;
  error << (e.T_bc.rotation() * c.T_bc.rotation().inverse()).Log(), e.T_bc.translation() - c.T_bc.translation(),
      e.tau_bc_s - c.tau_bc_s;
  return error;
}

}  // namespace obscal::bench
