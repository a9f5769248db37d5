#include "relative_motion_fit.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "obscal/core/errors.h"

namespace obscal::test {
namespace {

struct Increment {
  SE3 A;  // odometry, T_ob,i^-1 T_ob,j
  SE3 B;  // global sensor, T_ac,i^-1 T_ac,j
};

SO3 kabsch(const std::vector<Increment>& increments) {
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();  // sum alpha beta^T, alpha = C beta
  for (const Increment& k : increments) H += k.A.rotation().Log() * k.B.rotation().Log().transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  return SO3::fromMatrix(svd.matrixU() * D * svd.matrixV().transpose());
}

Eigen::Vector3d rotationResidual(const Increment& k, const SO3& C) {
  return (k.A.rotation().inverse() * C * k.B.rotation() * C.inverse()).Log();
}

}  // namespace

SE3 relativeMotionFit(const Trajectory& local_T_ob, const Trajectory& global_T_ac, double tau_bc_s,
                      const std::vector<double>& horizons_s) {
  // Stamps of the sparser stream, in the global clock, where both streams have data.
  const Timestamp tau_ns = fromSeconds(tau_bc_s);
  const bool local_sparser = local_T_ob.size() < global_T_ac.size();
  std::vector<Timestamp> stamps;
  for (const StampedPose& p : (local_sparser ? local_T_ob : global_T_ac).poses()) {
    const Timestamp t_c = local_sparser ? p.t_ns - tau_ns : p.t_ns;
    if (global_T_ac.contains(t_c) && local_T_ob.contains(t_c + tau_ns)) stamps.push_back(t_c);
  }
  std::vector<Increment> increments;
  for (double h : horizons_s) {
    std::size_t j = 0;
    for (std::size_t i = 0; i < stamps.size(); ++i) {
      const Timestamp target = stamps[i] + fromSeconds(h);
      j = std::max(j, i + 1);
      while (j < stamps.size() && stamps[j] < target) ++j;
      if (j >= stamps.size()) break;
      increments.push_back({local_T_ob.poseAt(stamps[i] + tau_ns).inverse() * local_T_ob.poseAt(stamps[j] + tau_ns),
                            global_T_ac.poseAt(stamps[i]).inverse() * global_T_ac.poseAt(stamps[j])});
    }
  }
  if (increments.size() < 3) throw InvalidArgument("relativeMotionFit: fewer than 3 increments overlap");

  // Rotation: Gauss-Newton on C = Exp(delta) C, numerical 3x3 Jacobians, Huber weights.
  SO3 C = kabsch(increments);
  constexpr double kHuber = 0.01, kStep = 1e-7;
  for (int iteration = 0; iteration < 10; ++iteration) {
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    for (const Increment& k : increments) {
      const Eigen::Vector3d r = rotationResidual(k, C);
      Eigen::Matrix3d J;
      for (int a = 0; a < 3; ++a) {
        const Eigen::Vector3d step = kStep * Eigen::Vector3d::Unit(a);
        J.col(a) = (rotationResidual(k, SO3::Exp(step) * C) - rotationResidual(k, SO3::Exp(-step) * C)) / (2 * kStep);
      }
      const double w = r.norm() <= kHuber ? 1.0 : kHuber / r.norm();
      H += w * J.transpose() * J;
      g += w * J.transpose() * r;
    }
    const Eigen::Vector3d delta = -H.ldlt().solve(g);
    C = SO3::Exp(delta) * C;
    if (delta.norm() < 1e-10) break;
  }

  // Translation: (C_A - I) r = C t_B - t_A.
  Eigen::Matrix3d N = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const Increment& k : increments) {
    const Eigen::Matrix3d M = k.A.rotation().matrix() - Eigen::Matrix3d::Identity();
    const Eigen::Vector3d y = C.matrix() * k.B.translation() - k.A.translation();
    N += M.transpose() * M;
    b += M.transpose() * y;
  }
  return SE3(C, N.ldlt().solve(b));
}

}  // namespace obscal::test
