#include "obscal/initialization/extrinsic_rotation.h"

#include <cmath>
#include <sstream>
#include <vector>

#include <Eigen/Eigenvalues>

#include "nearest_rotation.h"
#include "obscal/core/errors.h"
#include "overlap.h"

namespace obscal {
namespace {

void validate(double tau_bc_s, const ExtrinsicRotationOptions& o) {
  detail::requireFiniteOffset(tau_bc_s, "estimateExtrinsicRotation");
  if (!std::isfinite(o.min_pair_angle_rad) || o.min_pair_angle_rad <= 0.0 || o.min_pair_angle_rad >= M_PI ||
      !std::isfinite(o.max_pair_interval_s) || o.max_pair_interval_s <= 0.0 || o.min_pairs < 2 ||
      !std::isfinite(o.min_axis_spread) || o.min_axis_spread < 0.0) {
    throw InvalidArgument(
        "ExtrinsicRotationOptions: need min_pair_angle_rad in (0, pi), max_pair_interval_s > 0, min_pairs >= 2, "
        "min_axis_spread >= 0");
  }
}

// Minimum-angle rotation taking unit vector from to unit vector to.
SO3 rotationBetween(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  const Eigen::Vector3d axis = from.cross(to);
  const double angle = std::atan2(axis.norm(), from.dot(to));
  if (axis.norm() < 1e-12) {
    if (angle < 1.0) return SO3::Identity();
    // Opposite vectors: any perpendicular axis gives a half turn.
    Eigen::Vector3d perp = from.unitOrthogonal();
    return SO3::Exp(M_PI * perp);
  }
  return SO3::Exp(angle * axis.normalized());
}

}  // namespace

RotationEstimate estimateExtrinsicRotation(const Trajectory& local_T_ob, const Trajectory& global_T_ac,
                                           double tau_bc_s, const ExtrinsicRotationOptions& options) {
  validate(tau_bc_s, options);
  RotationEstimate out;
  std::vector<Timestamp> stamps;
  for (const StampedPose& p : global_T_ac.poses()) stamps.push_back(p.t_ns);
  const std::vector<std::size_t> idx = detail::overlappingIndices(local_T_ob, stamps, tau_bc_s);

  // Pairs (i, j): the first later sample whose relative rotation reaches the minimum angle.
  std::vector<Eigen::Vector3d> a_body, b_sensor;
  const Timestamp max_interval_ns = fromSeconds(options.max_pair_interval_s);
  for (std::size_t p = 0; p < idx.size(); ++p) {
    const StampedPose& gi = global_T_ac.poses()[idx[p]];
    for (std::size_t q = p + 1; q < idx.size(); ++q) {
      const StampedPose& gj = global_T_ac.poses()[idx[q]];
      if (gj.t_ns - gi.t_ns > max_interval_ns) break;
      const Eigen::Vector3d b = (gi.T_ab.rotation().inverse() * gj.T_ab.rotation()).Log();
      if (b.norm() < options.min_pair_angle_rad) continue;
      const SO3 C_i = local_T_ob.poseAt(detail::bodyTime(gi.t_ns, tau_bc_s)).rotation();
      const SO3 C_j = local_T_ob.poseAt(detail::bodyTime(gj.t_ns, tau_bc_s)).rotation();
      a_body.push_back((C_i.inverse() * C_j).Log());
      b_sensor.push_back(b);
      break;
    }
  }
  out.pairs = a_body.size();
  if (out.pairs < options.min_pairs) {
    std::ostringstream o;
    o << "too little rotation: " << out.pairs << " pairs of overlapping samples (of " << idx.size()
      << ") rotate by >= " << options.min_pair_angle_rad << " rad within " << options.max_pair_interval_s
      << " s, need " << options.min_pairs;
    out.reason = o.str();
    return out;
  }

  Eigen::Matrix3d M = Eigen::Matrix3d::Zero(), scatter = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < out.pairs; ++k) {
    M += a_body[k] * b_sensor[k].transpose();
    scatter += b_sensor[k] * b_sensor[k].transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);  // ascending eigenvalues
  out.axis_spread = eig.eigenvalues()(1) / eig.eigenvalues()(2);

  std::ostringstream o;
  if (out.axis_spread < options.min_axis_spread) {
    // One axis: M ~ sum theta^2 n_b n_c^T, so its leading singular vectors are n_b and n_c with
    // consistent signs.
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Vector3d n_b = svd.matrixU().col(0), n_c = svd.matrixV().col(0);
    out.C_bc = rotationBetween(n_c, n_b);
    out.unobservable_axis_b = n_b;
    o << "rotation about one axis only (axis spread " << out.axis_spread << " < min_axis_spread "
      << options.min_axis_spread << ", e.g. planar motion): C_bc is determined only up to a rotation about n_b = ("
      << n_b.transpose() << "); returned the minimum-angle rotation with C_bc n_c = n_b";
  } else {
    out.C_bc = detail::nearestRotation(M);
    out.ok = true;
  }
  double sq = 0.0;
  for (std::size_t k = 0; k < out.pairs; ++k) sq += (a_body[k] - out.C_bc.act(b_sensor[k])).squaredNorm();
  out.rms_residual_rad = std::sqrt(sq / static_cast<double>(out.pairs));
  if (out.ok) {
    o << out.pairs << " pairs, axis spread " << out.axis_spread << ", rms residual " << out.rms_residual_rad << " rad";
  }
  out.reason = o.str();
  return out;
}

}  // namespace obscal
