// The initialisation of an IMU body (initialiser.h): the time offset by correlating the gyro's
// rotation rates with the pose sensor's, the extrinsic rotation by hand-eye on the attitude the gyro
// dead-reckons, the gravity direction from the mean specific force, and for a position sensor the
// attitude from the velocity changes (docs/derivations.md (D105)-(D106)).
#include <sstream>

#include <Eigen/SVD>

#include "initialiser.h"
#include "obscal/initialization/extrinsic_rotation.h"

namespace obscal::detail {
namespace {

// The rotation R minimising sum |R u_k - w_k|^2 (Wahba's problem, by SVD), or nothing when the
// pairs do not fix it (fewer than two independent directions).
std::optional<SO3> wahba(const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& pairs) {
  Eigen::Matrix3d B = Eigen::Matrix3d::Zero();
  for (const auto& [u, w] : pairs) B += w * u.transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(B, Eigen::ComputeFullU | Eigen::ComputeFullV);
  if (svd.singularValues()(1) < 1e-3 * svd.singularValues()(0)) return std::nullopt;
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return SO3::fromMatrix(svd.matrixU() * D * svd.matrixV().transpose());
}

// The rotation nearest to the mean of the given rotations (chordal mean).
SO3 chordalMean(const std::vector<Eigen::Matrix3d>& rotations) {
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  for (const Eigen::Matrix3d& R : rotations) sum += R;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(sum, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return SO3::fromMatrix(svd.matrixU() * D * svd.matrixV().transpose());
}

// Velocity changes are taken over this horizon: long enough that the positions' noise, differenced
// twice, is small against the change, short enough that the dead-reckoned attitude barely drifts.
constexpr double kVelocityHorizon_s = 1.0;

// IMU keyframes are at least this far apart by default (CalibratorOptions::min_keyframe_spacing_s
// = 0): the increment between them is exact whatever its length, so denser keyframes only add
// global samples, and those of a 200 Hz motion-capture or filtered ground truth are correlated over
// several samples (treating them as independent makes the covariance optimistic). At 200 Hz they
// also made EuRoC MH_01's window too stiff to converge in the iteration limit.
constexpr double kImuKeyframeSpacing_s = 0.05;

}  // namespace

std::optional<ImuInitialState> Initialiser::tryInitialiseImu(const ImuStream& imu, const GlobalMeasurements& globals,
                                                             const NoiseLevels& configured, bool force) {
  if (imu.size() < 2 || globals.size() < 2) {
    status_ = "waiting for data: need IMU and global measurements";
    return std::nullopt;
  }
  if (!readyToTry(imu.frontTime(), imu.backTime(), globals, force)) return std::nullopt;
  const Trajectory attitude = imu.attitudeTrajectory(Eigen::Vector3d::Zero());
  const bool pose_sensor = model_.kind() == GlobalSensorKind::kPose;
  std::ostringstream notes;
  const std::optional<double> tau = initialTimeOffset(attitude, globals, force, pose_sensor, notes);
  if (!tau) return std::nullopt;
  if (!pose_sensor) notes << "time offset: prior (a position sensor has no rotation rates to correlate with the gyro)";

  ImuInitialState state;
  state.tau_bc_s = *tau;
  *model_.timeOffset() = state.tau_bc_s;
  state.keyframe_spacing = keyframeSpacing(imu.stamps(), globals, fromSeconds(kImuKeyframeSpacing_s));
  state.noise = configured;
  const Timestamp shift = fromSeconds(state.tau_bc_s);

  if (pose_sensor) {
    SO3 C_bc = options_.prior_T_bc.rotation();
    if (options_.initialise_from_data) {
      const RotationEstimate r = estimateExtrinsicRotation(attitude, globalTrajectory(globals), state.tau_bc_s);
      if (r.ok) {
        C_bc = r.C_bc;
        notes << "; rotation: hand-eye on the gyro's attitude";
      } else {
        notes << "; rotation: prior (" << r.reason << ")";
      }
    }
    model_.setExtrinsic(SE3(C_bc, options_.prior_T_bc.translation()));
    // Gravity: with C_ab = C_ac C_bc^T, the mean of C_ab f over the data is -g plus the mean
    // acceleration, which is small against g over the initialisation's seconds (D105).
    Eigen::Vector3d mean_force = Eigen::Vector3d::Zero();
    std::vector<Eigen::Matrix3d> alignments;
    for (const GlobalMeasurement& m : globals) {
      const Timestamp t_b = m.t_c_ns + shift;
      if (!imu.covers(t_b)) continue;
      const SO3 C_ab = m.T_ac.rotation() * C_bc.inverse();
      mean_force += C_ab.act(imu.at(t_b).accel);
      alignments.push_back((C_ab * attitude.poseAt(t_b).rotation().inverse()).matrix());
    }
    if (alignments.empty() || mean_force.norm() < 1e-6) {
      refuse("the IMU and the global poses do not overlap at the initial time offset (" + notes.str() + ")",
             globals.size());
      return std::nullopt;
    }
    state.g_ref_a_unit = -mean_force.normalized();
    state.C_ao = chordalMean(alignments);
  } else {
    // Attitude of the dead-reckoned frame o in a (gravity along -z, D106): over each horizon,
    // the velocity change the positions show, less gravity's, equals C_ao C_ob,i times the
    // preintegrated velocity change in b_i.
    model_.setExtrinsic(options_.prior_T_bc);
    const Eigen::Vector3d g_a = -standardGravity().norm() * Eigen::Vector3d::UnitZ();
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> pairs;
    const Timestamp horizon = fromSeconds(kVelocityHorizon_s);
    auto velocityAt = [&](std::size_t k) -> std::optional<Eigen::Vector3d> {
      // Central difference over +- half the horizon around global sample k.
      std::size_t lo = k, hi = k;
      while (lo > 0 && globals[k].t_c_ns - globals[lo].t_c_ns < horizon / 2) --lo;
      while (hi + 1 < globals.size() && globals[hi].t_c_ns - globals[k].t_c_ns < horizon / 2) ++hi;
      if (lo == hi) return std::nullopt;
      return (globals[hi].r_ca_a - globals[lo].r_ca_a) / toSeconds(globals[hi].t_c_ns - globals[lo].t_c_ns);
    };
    std::size_t i = 0;
    for (std::size_t j = 1; j < globals.size(); ++j) {
      if (globals[j].t_c_ns - globals[i].t_c_ns < horizon) continue;
      const Timestamp t_i = globals[i].t_c_ns + shift, t_j = globals[j].t_c_ns + shift;
      const auto v_i = velocityAt(i), v_j = velocityAt(j);
      if (imu.covers(t_i) && imu.covers(t_j) && v_i && v_j && !imu.gapBetween(t_i, t_j)) {
        const auto increment = imu.preintegrate(t_i, t_j, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), options_.imu_noise);
        pairs.emplace_back(attitude.poseAt(t_i).rotation().act(increment->deltaVelocity()),
                           *v_j - *v_i - g_a * toSeconds(t_j - t_i));
      }
      i = j;
    }
    const std::optional<SO3> C_ao = wahba(pairs);
    if (!C_ao) {
      refuse("the velocity changes do not fix the IMU's attitude (" + std::to_string(pairs.size()) + " horizons of " +
                 std::to_string(kVelocityHorizon_s) + " s; " + notes.str() + ")",
             globals.size());
      return std::nullopt;
    }
    state.C_ao = *C_ao;
    state.g_ref_a_unit = -Eigen::Vector3d::UnitZ();
    notes << "; attitude: from the velocity changes (" << pairs.size() << " horizons)";
  }
  state.note = notes.str();
  status_ = "initialised (" + state.note + ")";
  return state;
}

}  // namespace obscal::detail
