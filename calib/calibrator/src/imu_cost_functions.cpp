#include "obscal/calib/imu_cost_functions.h"

#include <cmath>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Eigenvalues>

#include "obscal/calib/cost_functions.h"
#include "obscal/core/ceres_manifolds.h"
#include "obscal/core/errors.h"
#include "obscal/core/se3.h"
#include "pose_block_jacobian.h"

namespace obscal {
namespace {

using Matrix96 = Eigen::Matrix<double, 9, 6>;
using Vector9 = Eigen::Matrix<double, 9, 1>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

// Below this reciprocal condition number the covariance is singular in all but round-off: one sample
// excites only 6 of the 9 directions (D80), and whitening by it would amplify round-off without bound.
constexpr double kMinReciprocalCondition = 1e-14;

void requireUnitDirection(const Eigen::Vector3d& g_ref_a_unit, const char* what) {
  if (!g_ref_a_unit.allFinite() || std::abs(g_ref_a_unit.norm() - 1.0) > 1e-6) {
    std::ostringstream msg;
    msg << what << ": the gravity reference direction must have unit norm (1e-6), got (" << g_ref_a_unit.transpose()
        << ") of norm " << g_ref_a_unit.norm();
    throw InvalidArgument(msg.str());
  }
}

double positiveOrThrow(double value, const char* name) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw InvalidArgument(std::string("ImuPreintegrationCost: ") + name + " must be finite and > 0, got " +
                          std::to_string(value));
  }
  return value;
}

Matrix9d preintegrationSqrtInformation(const Matrix9d& covariance) {
  const Eigen::SelfAdjointEigenSolver<Matrix9d> eigen(covariance, Eigen::EigenvaluesOnly);
  const double largest = eigen.eigenvalues().maxCoeff();
  if (!(largest > 0.0) || eigen.eigenvalues().minCoeff() < kMinReciprocalCondition * largest) {
    std::ostringstream msg;
    msg << "ImuPreintegrationCost: the preintegration covariance is singular (eigenvalues "
        << eigen.eigenvalues().transpose() << "); it needs positive white-noise densities and at least two samples";
    throw InvalidArgument(msg.str());
  }
  return sqrtInformation(covariance, "IMU preintegration");
}

}  // namespace

Eigen::Matrix<double, 3, 2> gravityTiltBasis(const Eigen::Vector3d& g_ref_a_unit) {
  requireUnitDirection(g_ref_a_unit, "gravityTiltBasis");
  // The world axis least aligned with g_ref keeps the cross product well away from zero.
  Eigen::Index k = 0;
  g_ref_a_unit.cwiseAbs().minCoeff(&k);
  const Eigen::Vector3d e1 = g_ref_a_unit.cross(Eigen::Vector3d::Unit(k)).normalized();
  Eigen::Matrix<double, 3, 2> B;
  B.col(0) = e1;
  B.col(1) = g_ref_a_unit.cross(e1);
  return B;
}

Eigen::Vector3d gravityFromTilt(const Eigen::Vector3d& g_ref_a_unit, const double* delta, double magnitude,
                                Eigen::Matrix<double, 3, 2>* J_g_delta) {
  const Eigen::Matrix<double, 3, 2> B = gravityTiltBasis(g_ref_a_unit);
  const Eigen::Map<const Eigen::Vector2d> d(delta);
  if (!d.allFinite()) throw InvalidArgument("gravityFromTilt: the tilt is not finite");
  const Eigen::Vector3d phi = B * d;
  const Eigen::Vector3d g = magnitude * (SO3::Exp(phi).matrix() * g_ref_a_unit);
  // Exp(phi + B dd) ~ Exp(J_l(phi) B dd) Exp(phi) (D4), and (J_l B dd)^x g = -g^x J_l B dd.
  if (J_g_delta) *J_g_delta = -SO3::hat(g) * SO3::leftJacobian(phi) * B;
  return g;
}

ImuPreintegrationCost::ImuPreintegrationCost(std::shared_ptr<const ImuPreintegration> preintegration,
                                             const Eigen::Vector3d& g_ref_a_unit, double gravity_magnitude)
    : preintegration_(std::move(preintegration)), g_ref_a_(g_ref_a_unit), gravity_magnitude_(gravity_magnitude) {
  if (!preintegration_) throw InvalidArgument("ImuPreintegrationCost: the preintegration is null");
  requireUnitDirection(g_ref_a_unit, "ImuPreintegrationCost");
  positiveOrThrow(gravity_magnitude, "gravity_magnitude");
  const ImuPreintegration& pre = *preintegration_;
  const double T = positiveOrThrow(pre.duration_s(), "the preintegration duration_s()");
  sqrt_information_ = preintegrationSqrtInformation(pre.covariance());
  // Bias random walk over the interval (D83): b_j - b_i ~ N(0, rw^2 T I).
  const double sigma_bg = positiveOrThrow(pre.noise().gyroscope_random_walk, "gyroscope_random_walk") * std::sqrt(T);
  const double sigma_ba =
      positiveOrThrow(pre.noise().accelerometer_random_walk, "accelerometer_random_walk") * std::sqrt(T);
  bias_whitening_ << Eigen::Vector3d::Constant(1.0 / sigma_bg), Eigen::Vector3d::Constant(1.0 / sigma_ba);
}

bool ImuPreintegrationCost::Evaluate(const double* const* parameters, double* residuals, double** jacobians) const {
  // A non-finite trial point (a diverged step) is refused, so that Ceres shortens the step instead.
  const std::vector<int32_t>& sizes = parameter_block_sizes();
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    if (!Eigen::Map<const Eigen::VectorXd>(parameters[k], sizes[k]).allFinite()) return false;
  }
  const ImuPreintegration& pre = *preintegration_;
  const SE3 T_i = se3FromParameters(parameters[0]);
  const Eigen::Map<const Eigen::Vector3d> v_i(parameters[1]);
  const Eigen::Map<const Vector6> bias_i(parameters[2]);
  const SE3 T_j = se3FromParameters(parameters[3]);
  const Eigen::Map<const Eigen::Vector3d> v_j(parameters[4]);
  const Eigen::Map<const Vector6> bias_j(parameters[5]);
  const bool want_jacobians = jacobians != nullptr;
  Eigen::Matrix<double, 3, 2> J_g_delta;
  const Eigen::Vector3d g =
      gravityFromTilt(g_ref_a_, parameters[6], gravity_magnitude_, want_jacobians ? &J_g_delta : nullptr);

  const double T = pre.duration_s();
  const Eigen::Matrix3d& C_i = T_i.rotation().matrix();
  const Eigen::Matrix3d& C_j = T_j.rotation().matrix();
  const Eigen::Vector3d& r_i = T_i.translation();
  const Eigen::Vector3d& r_j = T_j.translation();

  // D82: e = DX_m [-] DX_p, DX_m bias-corrected (D81), DX_p from the states (D78).
  const Eigen::Vector3d nu = v_j - v_i - g * T;
  const Eigen::Vector3d rho = r_j - r_i - v_i * T - 0.5 * T * T * g;
  const SE23 predicted(T_i.rotation().inverse() * T_j.rotation(), C_i.transpose() * nu, C_i.transpose() * rho);
  const Vector6 db = bias_i - (Vector6() << pre.gyroBiasLin(), pre.accelBiasLin()).finished();
  const Vector9 xi = pre.biasJacobian() * db;
  const SE23 measured = pre.delta().plus(xi);
  const Vector9 e = measured.minus(predicted);

  Eigen::Map<Eigen::Matrix<double, 15, 1>> res(residuals);
  res.head<9>() = sqrt_information_ * e;
  res.tail<6>() = bias_whitening_.cwiseProduct(bias_j - bias_i);
  if (!want_jacobians) return true;

  // D85, with R = DC_m C_j^T: e_phi = Log(DC_m C_j^T C_i), e_v = Dv_m - R nu, e_p = Dp_m - R rho.
  const Eigen::Matrix3d R = measured.rotation().matrix() * C_j.transpose();
  const Eigen::Vector3d e_phi = e.head<3>();
  const Eigen::Matrix3d Jr_inv_Ci_T = SO3::rightJacobianInverse(e_phi) * C_i.transpose();
  using I = ImuPreintegration;
  const auto bias_rows = [&](double** jac, int block, double sign) {
    Eigen::Map<Eigen::Matrix<double, 15, 6, Eigen::RowMajor>> J(jac[block]);
    J.setZero();
    J.bottomRows<6>().diagonal() = sign * bias_whitening_;
    return J;
  };

  if (jacobians[0]) {
    Eigen::Matrix<double, 15, 6> J = Eigen::Matrix<double, 15, 6>::Zero();
    Matrix96 d_e_d_Ti = Matrix96::Zero();
    d_e_d_Ti.block<3, 3>(I::kPhi, 0) = Jr_inv_Ci_T;
    d_e_d_Ti.block<3, 3>(I::kPosition, 0) = -R * SO3::hat(r_i);
    d_e_d_Ti.block<3, 3>(I::kPosition, 3) = R;
    J.topRows<9>() = sqrt_information_ * d_e_d_Ti;
    detail::writePoseJacobian<15>(J, parameters[0], jacobians[0]);
  }
  if (jacobians[1]) {
    Eigen::Matrix<double, 9, 3> d_e_d_vi = Eigen::Matrix<double, 9, 3>::Zero();
    d_e_d_vi.middleRows<3>(I::kVelocity) = R;
    d_e_d_vi.middleRows<3>(I::kPosition) = T * R;
    Eigen::Map<Eigen::Matrix<double, 15, 3, Eigen::RowMajor>> J(jacobians[1]);
    J.topRows<9>() = sqrt_information_ * d_e_d_vi;
    J.bottomRows<6>().setZero();
  }
  if (jacobians[2]) {
    // d e / d xi through DX_m = DXbar [+] xi (D85): Exp(xi_phi + d) ~ Exp(J_l(xi_phi) d) Exp(xi_phi).
    const Eigen::Matrix3d Jl_xi = SO3::leftJacobian(xi.head<3>());
    Matrix9d d_e_d_xi = Matrix9d::Identity();
    d_e_d_xi.block<3, 3>(I::kPhi, I::kPhi) = SO3::leftJacobianInverse(e_phi) * Jl_xi;
    const Eigen::Vector3d v_part = e.segment<3>(I::kVelocity) - xi.segment<3>(I::kVelocity);  // e_v - xi_v
    const Eigen::Vector3d p_part = e.segment<3>(I::kPosition) - xi.segment<3>(I::kPosition);  // e_p - xi_p
    d_e_d_xi.block<3, 3>(I::kVelocity, I::kPhi) = -SO3::hat(v_part) * Jl_xi;
    d_e_d_xi.block<3, 3>(I::kPosition, I::kPhi) = -SO3::hat(p_part) * Jl_xi;
    auto J = bias_rows(jacobians, 2, -1.0);
    J.topRows<9>() = sqrt_information_ * d_e_d_xi * pre.biasJacobian();
  }
  if (jacobians[3]) {
    Eigen::Matrix<double, 15, 6> J = Eigen::Matrix<double, 15, 6>::Zero();
    Matrix96 d_e_d_Tj = Matrix96::Zero();
    d_e_d_Tj.block<3, 3>(I::kPhi, 0) = -Jr_inv_Ci_T;
    d_e_d_Tj.block<3, 3>(I::kVelocity, 0) = -R * SO3::hat(nu);
    d_e_d_Tj.block<3, 3>(I::kPosition, 0) = R * (SO3::hat(r_j) - SO3::hat(rho));
    d_e_d_Tj.block<3, 3>(I::kPosition, 3) = -R;
    J.topRows<9>() = sqrt_information_ * d_e_d_Tj;
    detail::writePoseJacobian<15>(J, parameters[3], jacobians[3]);
  }
  if (jacobians[4]) {
    Eigen::Matrix<double, 9, 3> d_e_d_vj = Eigen::Matrix<double, 9, 3>::Zero();
    d_e_d_vj.middleRows<3>(I::kVelocity) = -R;
    Eigen::Map<Eigen::Matrix<double, 15, 3, Eigen::RowMajor>> J(jacobians[4]);
    J.topRows<9>() = sqrt_information_ * d_e_d_vj;
    J.bottomRows<6>().setZero();
  }
  if (jacobians[5]) bias_rows(jacobians, 5, 1.0);
  if (jacobians[6]) {
    // nu and rho carry -g T and -g T^2/2.
    Eigen::Matrix<double, 9, 2> d_e_d_delta = Eigen::Matrix<double, 9, 2>::Zero();
    d_e_d_delta.middleRows<3>(I::kVelocity) = T * R * J_g_delta;
    d_e_d_delta.middleRows<3>(I::kPosition) = 0.5 * T * T * R * J_g_delta;
    Eigen::Map<Eigen::Matrix<double, 15, 2, Eigen::RowMajor>> J(jacobians[6]);
    J.topRows<9>() = sqrt_information_ * d_e_d_delta;
    J.bottomRows<6>().setZero();
  }
  return true;
}

}  // namespace obscal
