#include "obscal/initialization/alignment.h"

#include <cmath>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "lever_arm.h"
#include "nearest_rotation.h"
#include "obscal/core/errors.h"
#include "overlap.h"

namespace obscal {
namespace {

void validate(double tau_bc_s, const AlignmentOptions& o, const char* where) {
  detail::requireFiniteOffset(tau_bc_s, where);
  if (o.min_samples < 3 || !std::isfinite(o.min_lever_arm_excitation) || o.min_lever_arm_excitation < 0.0 ||
      !std::isfinite(o.min_secondary_spread_m) || o.min_secondary_spread_m < 0.0 || o.max_iterations < 1) {
    throw InvalidArgument(std::string(where) +
                          ": AlignmentOptions need min_samples >= 3, min_lever_arm_excitation >= 0, "
                          "min_secondary_spread_m >= 0, max_iterations >= 1");
  }
}

// Local poses at the body times of the overlapping global samples.
struct Paired {
  std::vector<SO3> C_ob;
  std::vector<Eigen::Vector3d> r_bo_o;
  std::vector<std::size_t> global_index;
};

Paired pair(const Trajectory& local, const std::vector<Timestamp>& stamps, double tau_bc_s) {
  Paired p;
  p.global_index = detail::overlappingIndices(local, stamps, tau_bc_s);
  for (std::size_t k : p.global_index) {
    const SE3 T_ob = local.poseAt(detail::bodyTime(stamps[k], tau_bc_s));
    p.C_ob.push_back(T_ob.rotation());
    p.r_bo_o.push_back(T_ob.translation());
  }
  return p;
}

std::string tooFew(std::size_t have, std::size_t need) {
  return "too few samples: " + std::to_string(have) + " global samples overlap the local trajectory at tau_bc, need " +
         std::to_string(need);
}

// Fills the translation results and the summary shared by both alignments.
void finish(const SO3& C_ao, const SO3& C_bc, const detail::LeverArmSolution& s, AlignmentEstimate* out) {
  out->T_ao = SE3(C_ao, s.r_oa_a);
  out->T_bc = SE3(C_bc, s.r_cb_b);
  out->rms_residual_m = s.rms_residual_m;
  out->unobservable_directions_b = s.unobservable_directions_b;
  out->ok = true;
  std::ostringstream o;
  o << out->samples << " samples, rms residual " << s.rms_residual_m << " m";
  if (!s.unobservable_directions_b.empty()) {
    o << "; r_cb_b not determined (set to 0) along";
    for (const Eigen::Vector3d& e : s.unobservable_directions_b) o << " (" << e.transpose() << ")";
    o << ": the orientation varies too little about it";
  }
  out->reason = o.str();
}

}  // namespace

AlignmentEstimate estimateAlignmentAndTranslation(const Trajectory& local_T_ob, const Trajectory& global_T_ac,
                                                  double tau_bc_s, const SO3& C_bc, const AlignmentOptions& options) {
  validate(tau_bc_s, options, "estimateAlignmentAndTranslation");
  AlignmentEstimate out;
  std::vector<Timestamp> stamps;
  for (const StampedPose& p : global_T_ac.poses()) stamps.push_back(p.t_ns);
  const Paired p = pair(local_T_ob, stamps, tau_bc_s);
  out.samples = p.global_index.size();
  if (out.samples < options.min_samples) {
    out.reason = tooFew(out.samples, options.min_samples);
    return out;
  }
  // C_ac = C_ao C_ob C_bc at every sample, so each C_ac C_bc^T C_ob^T is a measurement of C_ao.
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < out.samples; ++k) {
    sum += (global_T_ac.poses()[p.global_index[k]].T_ab.rotation() * C_bc.inverse() * p.C_ob[k].inverse()).matrix();
  }
  const SO3 C_ao = detail::nearestRotation(sum);
  std::vector<Eigen::Matrix3d> R;
  std::vector<Eigen::Vector3d> y;
  for (std::size_t k = 0; k < out.samples; ++k) {
    R.push_back((C_ao * p.C_ob[k]).matrix());
    y.push_back(global_T_ac.poses()[p.global_index[k]].T_ab.translation() - C_ao.act(p.r_bo_o[k]));
  }
  finish(C_ao, C_bc, detail::solveLeverArm(R, y, options.min_lever_arm_excitation), &out);
  return out;
}

AlignmentEstimate estimateAlignmentAndLeverArm(const Trajectory& local_T_ob,
                                               const std::vector<StampedPosition>& global_r_ca_a, double tau_bc_s,
                                               const AlignmentOptions& options) {
  validate(tau_bc_s, options, "estimateAlignmentAndLeverArm");
  if (global_r_ca_a.empty()) throw InvalidArgument("estimateAlignmentAndLeverArm: no positions");
  AlignmentEstimate out;
  std::vector<Timestamp> stamps;
  for (const StampedPosition& q : global_r_ca_a) stamps.push_back(q.t_ns);
  const Paired p = pair(local_T_ob, stamps, tau_bc_s);
  out.samples = p.global_index.size();
  if (out.samples < options.min_samples) {
    out.reason = tooFew(out.samples, options.min_samples);
    return out;
  }
  const double n = static_cast<double>(out.samples);
  std::vector<Eigen::Vector3d> q;
  for (std::size_t k : p.global_index) q.push_back(global_r_ca_a[k].r);

  // Straight-line motion leaves C_ao free about the line: check the spread across the main direction.
  Eigen::Vector3d p_mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& r : p.r_bo_o) p_mean += r / n;
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& r : p.r_bo_o) spread += (r - p_mean) * (r - p_mean).transpose() / n;
  const double secondary = std::sqrt(std::max(0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(spread).eigenvalues()(1)));
  if (secondary < options.min_secondary_spread_m) {
    std::ostringstream o;
    o << "positions span less than 2 dimensions: rms spread across the main direction " << secondary
      << " m < min_secondary_spread_m " << options.min_secondary_spread_m
      << " (straight-line motion leaves C_ao free about the line)";
    out.reason = o.str();
    return out;
  }

  // Alternate: Kabsch for (C_ao, r_oa_a) given r_cb_b, then linear least squares for (r_oa_a,
  // r_cb_b) given C_ao. Both steps minimise the same cost, so it never increases.
  detail::LeverArmSolution s;
  SO3 C_ao;
  std::size_t iterations = 0;
  bool converged = false;
  while (!converged && iterations < options.max_iterations) {
    ++iterations;
    std::vector<Eigen::Vector3d> pts;
    Eigen::Vector3d pts_mean = Eigen::Vector3d::Zero(), q_mean = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < out.samples; ++k) {
      pts.push_back(p.r_bo_o[k] + p.C_ob[k].act(s.r_cb_b));
      pts_mean += pts.back() / n;
      q_mean += q[k] / n;
    }
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    for (std::size_t k = 0; k < out.samples; ++k) H += (q[k] - q_mean) * (pts[k] - pts_mean).transpose();
    C_ao = detail::nearestRotation(H);

    std::vector<Eigen::Matrix3d> R;
    std::vector<Eigen::Vector3d> y;
    for (std::size_t k = 0; k < out.samples; ++k) {
      R.push_back((C_ao * p.C_ob[k]).matrix());
      y.push_back(q[k] - C_ao.act(p.r_bo_o[k]));
    }
    const Eigen::Vector3d previous = s.r_cb_b;
    s = detail::solveLeverArm(R, y, options.min_lever_arm_excitation);
    converged = (s.r_cb_b - previous).norm() < 1e-9;
  }
  finish(C_ao, SO3::Identity(), s, &out);
  out.reason += "; " + std::to_string(iterations) + " alternations" + (converged ? "" : " (iteration limit reached)");
  return out;
}

}  // namespace obscal
