#include "cramer_rao.h"

#include <utility>
#include <vector>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "obscal/calib/cost_functions.h"
#include "obscal/models/relative_pose.h"

namespace obscal::bench {
namespace {

using Block = std::pair<int, Eigen::MatrixXd>;  // (column offset, rows x width)

// Stacked whitened rows W * [blocks]: the whitened Jacobian of a factor graph, or the map from
// unit-variance noise to the whitened residuals.
class WhitenedRows {
 public:
  explicit WhitenedRows(int cols) : cols_(cols) {}

  void add(const Eigen::MatrixXd& W, const std::vector<Block>& blocks) {
    for (const auto& [offset, J] : blocks) {
      const Eigen::MatrixXd WJ = W * J;
      for (int r = 0; r < WJ.rows(); ++r) {
        for (int k = 0; k < WJ.cols(); ++k) {
          if (WJ(r, k) != 0.0) triplets_.emplace_back(rows_ + r, offset + k, WJ(r, k));
        }
      }
    }
    rows_ += static_cast<int>(W.rows());
  }

  Eigen::SparseMatrix<double> matrix() const {
    Eigen::SparseMatrix<double> m(rows_, cols_);
    m.setFromTriplets(triplets_.begin(), triplets_.end());
    return m;
  }

 private:
  int cols_;
  int rows_ = 0;
  std::vector<Eigen::Triplet<double>> triplets_;
};

Matrix6d diagonalSqrtInformation(double sigma_rotation, double sigma_position) {
  Vector6d w;
  w << Eigen::Vector3d::Constant(1.0 / sigma_rotation), Eigen::Vector3d::Constant(1.0 / sigma_position);
  return w.asDiagonal();
}

Matrix6d diagonalSigma(double sigma_rotation, double sigma_position) {
  return diagonalSqrtInformation(sigma_rotation, sigma_position).inverse();
}

// Inverse of the calibration's marginal information: the calibration is the last 7 columns, every
// other column is eliminated (Schur complement).
Matrix7d marginalCovariance(const Eigen::SparseMatrix<double>& J) {
  const Eigen::SparseMatrix<double> H = J.transpose() * J;
  const int n = static_cast<int>(H.cols()) - 7;
  const Eigen::SparseMatrix<double> H_nn = H.topLeftCorner(n, n);
  const Eigen::MatrixXd H_nc = Eigen::MatrixXd(H.topRightCorner(n, 7));
  const Matrix7d H_cc = Eigen::MatrixXd(H.bottomRightCorner(7, 7));
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(H_nn);
  const Matrix7d information = H_cc - H_nc.transpose() * ldlt.solve(H_nc);
  return information.inverse();
}

// Calibration block of the error covariance of the least-squares estimate with whitened Jacobian J
// when the whitened residuals are N w, w standard normal: rows of H^-1 J^T N.
Matrix7d sandwichCovariance(const Eigen::SparseMatrix<double>& J, const Eigen::SparseMatrix<double>& N) {
  const Eigen::SparseMatrix<double> H = J.transpose() * J;
  const int n = static_cast<int>(H.cols());
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(n, 7);
  E.bottomRows(7).setIdentity();
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(H);
  const Eigen::MatrixXd Y = ldlt.solve(E);                  // H^-1 E: the calibration columns
  const Eigen::MatrixXd A = (N.transpose() * (J * Y)).transpose();  // 7 x noise
  return A * A.transpose();
}

struct KeyframeTruth {
  SE3 T_ab;
  BodyTwist twist;
  Timestamp t_b_ns;  // rounded; the Jacobians use the exact state
};

}  // namespace

CramerRaoBounds cramerRaoBounds(const test::CalibrationCase& c, const simulation::Motion& motion,
                                const std::vector<simulation::GlobalPoseSample>& global_stamps,
                                const CalibratorOptions& options, OdometryNoise odometry) {
  std::vector<KeyframeTruth> keyframes;
  for (const simulation::GlobalPoseSample& g : global_stamps) {
    const simulation::KinematicState s = motion.stateAt(g.t_c_ns, c.tau_bc_s);
    BodyTwist twist;
    twist.omega_ba_b = s.omega_ba_b;
    twist.v_ba_b = s.v_ba_b();
    keyframes.push_back({s.T_ab, twist, g.t_c_ns + fromSeconds(c.tau_bc_s)});
  }
  const int n = static_cast<int>(keyframes.size());
  const bool white = odometry == OdometryNoise::kWhitePose;
  const int calib_model = 6 * n;                          // model: poses, calibration
  const int nuisance = 6 * n;                             // simulated, white: poses, T_oa, calibration
  const int calib_simulated = white ? 6 * n + 6 : 6 * n;  // simulated, random walk: as the model

  WhitenedRows J_model(calib_model + 7), N_model(12 * n), J_simulated(calib_simulated + 7);
  const Matrix6d W_global_model =
      diagonalSqrtInformation(options.global_rotation_noise_rad, options.global_translation_noise_m);
  const Matrix6d sigma_local = diagonalSigma(c.local_rotation_sigma_rad, c.local_position_sigma_m);
  const Matrix6d sigma_global = diagonalSigma(c.global_rotation_sigma_rad, c.global_position_sigma_m);
  const Matrix6d W_global_simulated =
      diagonalSqrtInformation(c.global_rotation_sigma_rad, c.global_position_sigma_m);
  const Matrix6d I = Matrix6d::Identity();

  for (int k = 0; k < n; ++k) {
    const KeyframeTruth& kf = keyframes[static_cast<std::size_t>(k)];
    // Global pose factor, e = y_meas - y_pred, so J_e = -J_y at the truth.
    GlobalPoseJacobians Jg;
    predictGlobalPose(kf.T_ab, kf.twist, 0.0, c.T_bc, &Jg);
    J_model.add(W_global_model, {{6 * k, -Jg.J_y_T_ab}, {calib_model, -Jg.J_y_T_bc}, {calib_model + 6, -Jg.J_y_dt}});
    N_model.add(W_global_model, {{6 * n + 6 * k, sigma_global}});
    J_simulated.add(W_global_simulated, {{6 * k, -Jg.J_y_T_ab}, {calib_simulated, -Jg.J_y_T_bc},
                                         {calib_simulated + 6, -Jg.J_y_dt}});

    // Simulated, white: the local pose itself, T_ob = T_oa T_ab_noisy, with split error
    // e = M_k n_k - d_k - d_oa (d_oa: the unknown T_oa, as a perturbation on the a side).
    const Matrix6d M_k = poseNoiseMap(kf.T_ab.translation());
    if (white) {
      J_simulated.add(sqrtInformation(M_k * sigma_local * sigma_local * M_k.transpose(), "local pose"),
                      {{6 * k, -I}, {nuisance, -I}});
    }

    if (k == 0) continue;
    // Model: the odometry increment from keyframe k-1, random walk over dt. Its error under white
    // pose noise is Ad(T_{k-1}^-1) (M_k n_k - M_{k-1} n_{k-1}), Ad(T_{k-1}^-1) = J_y_T_j; under the random walk
    // it is the model's (up to the transport of the 100 Hz sub-steps' noise, second order).
    const KeyframeTruth& prev = keyframes[static_cast<std::size_t>(k - 1)];
    RelativePoseJacobians Jr;
    predictRelativePose(prev.T_ab, kf.T_ab, &Jr);
    const double dt = toSeconds(kf.t_b_ns - prev.t_b_ns);
    Vector6d variance;
    variance << Eigen::Vector3d::Constant(std::pow(options.local_rotation_noise_rad_per_sqrt_s, 2) * dt + 1e-12),
        Eigen::Vector3d::Constant(std::pow(options.local_translation_noise_m_per_sqrt_s, 2) * dt + 1e-12);
    const Matrix6d W_odometry = variance.cwiseSqrt().cwiseInverse().asDiagonal();
    const std::vector<Block> odometry_blocks = {{6 * (k - 1), -Jr.J_y_T_i}, {6 * k, -Jr.J_y_T_j}};
    J_model.add(W_odometry, odometry_blocks);
    if (white) {
      const Matrix6d M_prev = poseNoiseMap(prev.T_ab.translation());
      N_model.add(W_odometry, {{6 * k, Jr.J_y_T_j * M_k * sigma_local}, {6 * (k - 1), -Jr.J_y_T_j * M_prev * sigma_local}});
    } else {
      N_model.add(W_odometry, {{6 * k, Eigen::MatrixXd(variance.cwiseSqrt().asDiagonal())}});
      J_simulated.add(W_odometry, odometry_blocks);
    }
  }

  CramerRaoBounds bounds;
  const Eigen::SparseMatrix<double> J_model_matrix = J_model.matrix();
  bounds.model = marginalCovariance(J_model_matrix);
  bounds.simulated = marginalCovariance(J_simulated.matrix());
  bounds.predicted = sandwichCovariance(J_model_matrix, N_model.matrix());
  return bounds;
}

}  // namespace obscal::bench
