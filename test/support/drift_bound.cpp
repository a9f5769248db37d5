#include "drift_bound.h"

#include <algorithm>
#include <functional>
#include <utility>

#include <Eigen/SparseCore>

#include "obscal/core/schur_complement.h"

namespace obscal::test {
namespace {

// A measurement's error (its noise) given the perturbations of the unknowns it involves.
using ErrorFunction = std::function<Eigen::VectorXd(const std::vector<Eigen::VectorXd>&)>;

struct Unknown {
  int column;
  int size;
};

// Sum of J^T Sigma^-1 J over the measurements, J by central differences at zero perturbation.
class InformationMatrix {
 public:
  explicit InformationMatrix(int cols) : cols_(cols) {}

  void add(const std::vector<Unknown>& unknowns, const ErrorFunction& error, const Eigen::VectorXd& sigma) {
    constexpr double kStep = 1e-6;
    std::vector<Eigen::VectorXd> zero;
    int width = 0;
    for (const Unknown& u : unknowns) {
      zero.push_back(Eigen::VectorXd::Zero(u.size));
      width += u.size;
    }
    Eigen::MatrixXd J(sigma.size(), width);
    int col = 0;
    for (std::size_t b = 0; b < unknowns.size(); ++b) {
      for (int i = 0; i < unknowns[b].size; ++i, ++col) {
        std::vector<Eigen::VectorXd> plus = zero, minus = zero;
        plus[b](i) = kStep;
        minus[b](i) = -kStep;
        J.col(col) = (error(plus) - error(minus)) / (2.0 * kStep);
      }
    }
    const Eigen::MatrixXd WJ = sigma.cwiseInverse().asDiagonal() * J;
    const Eigen::MatrixXd H = WJ.transpose() * WJ;
    int row_offset = 0;
    for (const Unknown& r : unknowns) {
      int col_offset = 0;
      for (const Unknown& c : unknowns) {
        for (int i = 0; i < r.size; ++i) {
          for (int k = 0; k < c.size; ++k) {
            const double v = H(row_offset + i, col_offset + k);
            if (v != 0.0) triplets_.emplace_back(r.column + i, c.column + k, v);
          }
        }
        col_offset += c.size;
      }
      row_offset += r.size;
    }
  }

  // Inverse of the information of the last 7 columns with every other column eliminated.
  Matrix7d marginalCovarianceOfLast7() const {
    Eigen::SparseMatrix<double> H(cols_, cols_);
    H.setFromTriplets(triplets_.begin(), triplets_.end());  // sums duplicates
    const Matrix7d information = schurComplement(H, cols_ - 7);
    return information.inverse();
  }

 private:
  int cols_;
  std::vector<Eigen::Triplet<double>> triplets_;
};

// The simulator's pose noise coordinates: (Log(C_meas C_pred^T), r_meas - r_pred).
Eigen::VectorXd poseError(const SE3& measured, const SE3& predicted) {
  Eigen::VectorXd e(6);
  e << (measured.rotation() * predicted.rotation().inverse()).Log(), measured.translation() - predicted.translation();
  return e;
}

// x -> (Exp(dphi) C, r + dr): the calibration's error coordinates (and the drift's).
SE3 perturbed(const SE3& T, const Eigen::VectorXd& d) {
  return SE3(SO3::Exp(d.head<3>()) * T.rotation(), T.translation() + d.tail<3>());
}

Eigen::VectorXd sigmas(double rotation, double position) {
  Eigen::VectorXd s(6);
  s << Eigen::Vector3d::Constant(rotation), Eigen::Vector3d::Constant(position);
  return s;
}

struct Keyframe {
  SE3 T_ab;
  SE3::Tangent twist;  // (omega_ba_b, v_ba_b)
  Eigen::Vector3d g, h;  // scale-drift coefficients (drift_bound.h), in a
  double dt_s = 0.0;     // since the previous keyframe
};

}  // namespace

Matrix7d driftCramerRaoBound(const DriftCase& d, const simulation::Motion& motion,
                             const std::vector<simulation::GlobalPoseSample>& global_stamps) {
  const CalibrationCase& c = d.base;
  const Timestamp tau_ns = fromSeconds(c.tau_bc_s);
  // Scale-drift coefficients at the odometry samples, as applyOdometryScaleDrift accumulates them.
  const std::vector<Timestamp> times = simulation::bodySampleTimes(motion, c.local_rate_hz);
  std::vector<Eigen::Vector3d> g(times.size()), h(times.size());
  const Eigen::Vector3d r0 = motion.stateAt(times.front()).T_ab.translation();
  Eigen::Vector3d previous = r0, h_sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < times.size(); ++i) {
    const Eigen::Vector3d r = motion.stateAt(times[i]).T_ab.translation();
    if (i > 0) h_sum += toSeconds(times[i - 1] - times.front()) * (r - previous);
    g[i] = r - r0;
    h[i] = h_sum;
    previous = r;
  }

  std::vector<Keyframe> keyframes;
  for (const simulation::GlobalPoseSample& s : global_stamps) {
    const simulation::KinematicState state = motion.stateAt(s.t_c_ns, c.tau_bc_s);
    Keyframe k;
    k.T_ab = state.T_ab;
    k.twist << state.omega_ba_b, state.v_ba_b();
    const std::size_t i = static_cast<std::size_t>(
        std::lower_bound(times.begin(), times.end(), s.t_c_ns + tau_ns) - times.begin());
    const std::size_t nearest = std::min(i, times.size() - 1);
    k.g = g[nearest];
    k.h = h[nearest];
    k.dt_s = keyframes.empty() ? 0.0 : toSeconds(s.t_c_ns - global_stamps[keyframes.size() - 1].t_c_ns);
    keyframes.push_back(k);
  }

  const int n = static_cast<int>(keyframes.size());
  const bool world = d.world.rotation_rad_per_sqrt_s > 0.0 || d.world.position_m_per_sqrt_s > 0.0;
  const bool scale = d.odometry_scale_rate_per_s != 0.0;
  const int drift_column = 6 * n;                         // W_1 .. W_n-1
  const int oa_column = drift_column + (world ? 6 * (n - 1) : 0);
  const int scale_column = oa_column + 6;                 // s_0, kappa
  const int calibration_column = scale_column + (scale ? 2 : 0);
  InformationMatrix information(calibration_column + 7);
  const Unknown calibration{calibration_column, 7}, oa{oa_column, 6}, scale_unknowns{scale_column, 2};
  const Eigen::VectorXd sigma_local = sigmas(c.local_rotation_sigma_rad, c.local_position_sigma_m);
  const Eigen::VectorXd sigma_global = sigmas(c.global_rotation_sigma_rad, c.global_position_sigma_m);

  for (int k = 0; k < n; ++k) {
    const Keyframe& kf = keyframes[static_cast<std::size_t>(k)];
    const Unknown body{6 * k, 6};

    // Local pose: T_oa T_ab,k, position scaled.
    const SE3 local_truth = c.T_oa * kf.T_ab;
    std::vector<Unknown> local_unknowns = {body, oa};
    if (scale) local_unknowns.push_back(scale_unknowns);
    information.add(
        local_unknowns,
        [&, scale](const std::vector<Eigen::VectorXd>& x) {
          const SE3 T_oa = c.T_oa.plus(x[1]);
          SE3 predicted = T_oa * kf.T_ab.plus(x[0]);
          if (scale) {
            const Eigen::Vector3d shift = T_oa.rotation().matrix() * (x[2](0) * kf.g + x[2](1) * kf.h);
            predicted = SE3(predicted.rotation(), predicted.translation() + shift);
          }
          return poseError(local_truth, predicted);
        },
        sigma_local);

    // Global pose: W_k T_ab(t_k + dtau) T_bc.
    const SE3 global_truth = kf.T_ab * c.T_bc;
    const bool drifting = world && k > 0;
    std::vector<Unknown> global_unknowns = {body, calibration};
    if (drifting) global_unknowns.push_back({drift_column + 6 * (k - 1), 6});
    information.add(
        global_unknowns,
        [&, drifting](const std::vector<Eigen::VectorXd>& x) {
          const Eigen::VectorXd& dc = x[1];
          const SE3 T_bc = perturbed(c.T_bc, dc.head<6>());
          SE3 predicted = kf.T_ab.plus(x[0]) * SE3::Exp(kf.twist * dc(6)) * T_bc;
          if (drifting) predicted = perturbed(SE3(), x[2]) * predicted;
          return poseError(global_truth, predicted);
        },
        sigma_global);

    // Random walk of the alignment: W_k against W_k-1 (W_0 = identity).
    if (drifting) {
      const double sqrt_dt = std::sqrt(kf.dt_s);
      const Eigen::VectorXd sigma_walk =
          sigmas(d.world.rotation_rad_per_sqrt_s * sqrt_dt, d.world.position_m_per_sqrt_s * sqrt_dt);
      std::vector<Unknown> walk_unknowns = {{drift_column + 6 * (k - 1), 6}};
      if (k > 1) walk_unknowns.push_back({drift_column + 6 * (k - 2), 6});
      information.add(
          walk_unknowns,
          [](const std::vector<Eigen::VectorXd>& x) {
            const SE3 W_k = perturbed(SE3(), x[0]);
            const SE3 W_prev = x.size() > 1 ? perturbed(SE3(), x[1]) : SE3();
            Eigen::VectorXd e(6);
            e << (W_k.rotation() * W_prev.rotation().inverse()).Log(), W_k.translation() - W_prev.translation();
            return e;
          },
          sigma_walk);
    }
  }
  return information.marginalCovarianceOfLast7();
}

}  // namespace obscal::test
