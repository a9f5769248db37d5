#include "camera_imu_cramer_rao.h"

#include <algorithm>
#include <array>
#include <memory>

#include <Eigen/SparseCore>

#include "obscal/calib/imu_cost_functions.h"
#include "obscal/calib/target_corners_cost.h"
#include "obscal/core/ceres_manifolds.h"
#include "obscal/core/schur_complement.h"
#include "obscal/core/errors.h"
#include "obscal/core/skew.h"
#include "obscal/models/camera_projection.h"
#include "obscal/stm/imu_preintegration.h"

namespace obscal::bench {
namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

constexpr int kKeyframeSize = 15;  // pose 6, velocity 3, biases 6
constexpr int kPose = 0, kVelocity = 6, kBias = 9;
// The calibrator's weak prior on the first keyframe's biases (sliding_window.cpp, not public).
constexpr double kGyroBiasPriorSigma = 0.1;   // rad/s
constexpr double kAccelBiasPriorSigma = 1.0;  // m/s^2

struct TrueKeyframe {
  Timestamp t_k_ns = 0;
  std::array<double, 7> pose{};
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 6, 1> bias = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Vector3d omega_ba_b = Eigen::Vector3d::Zero();
};

// The simulator's last sample at or before body time t (its true biases are the keyframe's).
const simulation::ImuSample& sampleBefore(const std::vector<simulation::ImuSample>& imu, Timestamp t) {
  const auto after = std::upper_bound(imu.begin(), imu.end(), t,
                                      [](Timestamp value, const simulation::ImuSample& s) { return value < s.t_ns; });
  return after == imu.begin() ? imu.front() : *(after - 1);
}

// The sample at body time t, linearly interpolated between the simulator's (the calibrator's ImuStream::at).
ImuSample interpolated(const std::vector<simulation::ImuSample>& imu, Timestamp t) {
  const auto after = std::upper_bound(imu.begin(), imu.end(), t,
                                      [](Timestamp value, const simulation::ImuSample& s) { return value < s.t_ns; });
  if (after == imu.begin()) return {imu.front().gyro_b, imu.front().accel_b};
  if (after == imu.end()) return {imu.back().gyro_b, imu.back().accel_b};
  const simulation::ImuSample& a = *(after - 1);
  const double s = toSeconds(t - a.t_ns) / toSeconds(after->t_ns - a.t_ns);
  return {(1.0 - s) * a.gyro_b + s * after->gyro_b, (1.0 - s) * a.accel_b + s * after->accel_b};
}

std::shared_ptr<const ImuPreintegration> preintegrate(const std::vector<simulation::ImuSample>& imu, Timestamp t_i,
                                                      Timestamp t_j, const TrueKeyframe& from,
                                                      const ImuNoiseDensities& noise) {
  auto out = std::make_shared<ImuPreintegration>(from.bias.head<3>(), from.bias.tail<3>(), noise);
  Timestamp t = t_i;
  while (t < t_j) {
    const auto next = std::upper_bound(imu.begin(), imu.end(), t,
                                       [](Timestamp value, const simulation::ImuSample& s) { return value < s.t_ns; });
    const Timestamp end = next == imu.end() ? t_j : std::min(next->t_ns, t_j);
    out->integrate(interpolated(imu, t + (end - t) / 2), toSeconds(end - t));
    t = end;
  }
  return out;
}

// Accumulates J^T J of one factor into the triplets; blocks: (first index in the state, tangent size).
class InformationBuilder {
 public:
  void add(const RowMatrix& J, const std::vector<std::pair<int, int>>& blocks) {
    int column = 0;
    std::vector<std::pair<int, int>> columns;  // (state index, column of J)
    for (const auto& [first, size] : blocks) {
      for (int k = 0; k < size; ++k) columns.emplace_back(first + k, column + k);
      column += size;
    }
    const Eigen::MatrixXd H = J.transpose() * J;
    for (const auto& [row, a] : columns) {
      for (const auto& [col, b] : columns) triplets_.emplace_back(row, col, H(a, b));
    }
  }
  Eigen::SparseMatrix<double> matrix(int size) const {
    Eigen::SparseMatrix<double> H(size, size);
    H.setFromTriplets(triplets_.begin(), triplets_.end());
    return H;
  }

 private:
  std::vector<Eigen::Triplet<double>> triplets_;
};

// Evaluates the cost at `parameters` and returns its Jacobian in tangent coordinates: the ambient
// Jacobian of each pose block (7 columns) times Se3Manifold::PlusJacobian (7 x 6), the others as they are.
RowMatrix tangentJacobian(const ceres::CostFunction& cost, const std::vector<const double*>& parameters,
                          const std::vector<bool>& is_pose) {
  const int rows = cost.num_residuals();
  const std::vector<int32_t>& sizes = cost.parameter_block_sizes();
  std::vector<RowMatrix> ambient;
  std::vector<double*> jacobians;
  for (int32_t size : sizes) {
    ambient.emplace_back(rows, size);
    jacobians.push_back(ambient.back().data());
  }
  Eigen::VectorXd residuals(rows);
  if (!cost.Evaluate(parameters.data(), residuals.data(), jacobians.data())) {
    throw InvalidArgument("cameraImuCramerRao: a cost did not evaluate at the true state");
  }
  int columns = 0;
  for (std::size_t b = 0; b < sizes.size(); ++b) columns += is_pose[b] ? 6 : sizes[b];
  RowMatrix J(rows, columns);
  int column = 0;
  const Se3Manifold manifold;
  for (std::size_t b = 0; b < sizes.size(); ++b) {
    if (is_pose[b]) {
      Eigen::Matrix<double, 7, 6, Eigen::RowMajor> plus;
      manifold.PlusJacobian(parameters[b], plus.data());
      J.middleCols(column, 6) = ambient[b] * plus;
      column += 6;
    } else {
      J.middleCols(column, sizes[b]) = ambient[b];
      column += sizes[b];
    }
  }
  return J;
}

}  // namespace

Eigen::Matrix<double, 7, 7> cameraImuCramerRao(const simulation::CameraImuRecording& recording,
                                               const std::vector<ProjectedImage>& images,
                                               const CalibratorOptions& options) {
  const simulation::CameraImuOptions& sim = recording.options();
  const SE3& T_bc = sim.extrinsic.T_bc;
  const double tau = sim.extrinsic.tau_bc_s;
  const TargetCamera& setup = *options.target_camera;
  const Eigen::Matrix2d R = imageNoiseCovariance(setup.pixel_sigma_px);

  std::vector<TrueKeyframe> keyframes;
  for (const ProjectedImage& image : images) {
    TrueKeyframe kf;
    kf.t_k_ns = image.t_c_ns + fromSeconds(tau);
    const simulation::KinematicState x = recording.motion().stateAt(image.t_c_ns, tau);
    toParameters(x.T_ab, kf.pose.data());
    kf.velocity = x.v_ba_a;
    kf.omega_ba_b = x.omega_ba_b;
    const simulation::ImuSample& u = sampleBefore(recording.imu(), kf.t_k_ns);
    kf.bias << u.gyro_bias_b, u.accel_bias_b;
    keyframes.push_back(kf);
  }
  const int n = static_cast<int>(keyframes.size());
  const int gravity = kKeyframeSize * n;
  const int calibration = gravity + 2;
  std::array<double, 7> T_bc_parameters{};
  toParameters(T_bc, T_bc_parameters.data());
  const std::array<double, 2> tilt{0.0, 0.0};
  const Eigen::Vector3d g_ref(0.0, 0.0, -1.0);  // the simulator's gravity in the target (world) frame

  // The calibration's rotation and translation in the covariance's split tangent: the manifold's
  // (dphi, dr) with r = dr + Exp(dphi) rbar is A (dphi, ds) for r = rbar + ds, A = [I 0; rbar^x I].
  Eigen::Matrix<double, 7, 7> split_to_manifold = Eigen::Matrix<double, 7, 7>::Identity();
  split_to_manifold.block<3, 3>(3, 0) = skew(T_bc.translation());

  InformationBuilder information;
  for (int k = 0; k < n; ++k) {
    const TrueKeyframe& kf = keyframes[k];
    const TargetCornersAtVelocityCost corners(setup.camera, setup.target, images[k].corners, R, kf.omega_ba_b,
                                              images[k].t_c_ns, kf.t_k_ns);
    RowMatrix J = tangentJacobian(corners, {kf.pose.data(), kf.velocity.data(), T_bc_parameters.data(), &tau},
                                  {true, false, true, false});
    J.rightCols(7) = J.rightCols(7) * split_to_manifold;
    const int base = kKeyframeSize * k;
    information.add(J, {{base + kPose, 6}, {base + kVelocity, 3}, {calibration, 7}});
    if (k == 0) {
      RowMatrix prior = RowMatrix::Zero(6, 6);
      prior.diagonal() << Eigen::Vector3d::Constant(1.0 / kGyroBiasPriorSigma),
          Eigen::Vector3d::Constant(1.0 / kAccelBiasPriorSigma);
      information.add(prior, {{base + kBias, 6}});
      continue;
    }
    const TrueKeyframe& prev = keyframes[k - 1];
    const ImuPreintegrationCost imu(preintegrate(recording.imu(), prev.t_k_ns, kf.t_k_ns, prev, options.imu_noise),
                                    g_ref);
    const RowMatrix J_imu =
        tangentJacobian(imu,
                        {prev.pose.data(), prev.velocity.data(), prev.bias.data(), kf.pose.data(),
                         kf.velocity.data(), kf.bias.data(), tilt.data()},
                        {true, false, false, true, false, false, false});
    const int before = kKeyframeSize * (k - 1);
    information.add(J_imu, {{before + kPose, 6}, {before + kVelocity, 3}, {before + kBias, 6}, {base + kPose, 6},
                            {base + kVelocity, 3}, {base + kBias, 6}, {gravity, 2}});
  }
  const Eigen::MatrixXd marginal = schurComplement(information.matrix(calibration + 7), calibration);
  return marginal.inverse();
}

}  // namespace obscal::bench
