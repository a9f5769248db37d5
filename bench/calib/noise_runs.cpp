#include "noise_runs.h"

#include <cmath>
#include <random>
#include <utility>

#include "obscal/core/skew.h"

namespace obscal::bench {

namespace {

// Odometry whose 100 Hz increments carry independent noise: T_k = T_{k-1} (y_k.plus(e_k)).
std::vector<StampedPose> randomWalkOdometry(const std::vector<StampedPose>& truth, const CalibratorOptions& model,
                                            std::uint32_t noise_seed) {
  std::seed_seq seq{noise_seed, 0x0d0du};  // a stream of its own, apart from the simulator's tags
  std::mt19937 rng(seq);
  std::normal_distribution<double> normal;
  std::vector<StampedPose> out = {truth.front()};
  for (std::size_t k = 1; k < truth.size(); ++k) {
    const double sqrt_dt = std::sqrt(toSeconds(truth[k].t_ns - truth[k - 1].t_ns));
    SE3::Tangent e;
    for (int i = 0; i < 3; ++i) e(i) = model.local_rotation_noise_rad_per_sqrt_s * sqrt_dt * normal(rng);
    for (int i = 3; i < 6; ++i) e(i) = model.local_translation_noise_m_per_sqrt_s * sqrt_dt * normal(rng);
    const SE3 increment = truth[k - 1].T_ab.inverse() * truth[k].T_ab;
    out.push_back({truth[k].t_ns, out.back().T_ab * increment.plus(e)});
  }
  return out;
}

}  // namespace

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

  simulation::PoseStreamOptions local{c.local_rate_hz, {}, noise_seed};
  local.noise.rotation_rad.setConstant(c.local_rotation_sigma_rad);
  local.noise.position_m.setConstant(c.local_position_sigma_m);
  simulation::PoseStreamOptions global{c.global_rate_hz, {}, noise_seed};
  global.noise.rotation_rad.setConstant(c.global_rotation_sigma_rad);
  global.noise.position_m.setConstant(c.global_position_sigma_m);
  const simulation::SensorExtrinsic extrinsic{c.T_bc, c.tau_bc_s};

  if (odometry == OdometryNoise::kRandomWalk) local.noise = {};
  std::vector<StampedPose> local_poses = simulation::simulateLocalPoses(motion, local);
  if (odometry == OdometryNoise::kRandomWalk) local_poses = randomWalkOdometry(local_poses, test::optionsFor(c), noise_seed);
  return {motion, std::move(local_poses), simulation::simulateGlobalPoses(motion, extrinsic, global), {}, {}};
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
