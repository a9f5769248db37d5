#include "hand_eye_bench.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "noise_runs.h"
#include "obscal/core/trajectory.h"

namespace obscal::bench {
namespace {

struct Method {
  const char* name;
  cv::HandEyeCalibrationMethod id;
};
const std::array<Method, 5> kMethods = {{{"TSAI", cv::CALIB_HAND_EYE_TSAI},
                                         {"PARK", cv::CALIB_HAND_EYE_PARK},
                                         {"HORAUD", cv::CALIB_HAND_EYE_HORAUD},
                                         {"ANDREFF", cv::CALIB_HAND_EYE_ANDREFF},
                                         {"DANIILIDIS", cv::CALIB_HAND_EYE_DANIILIDIS}}};

cv::Mat toCv(const Eigen::Matrix3d& m) {
  cv::Mat out(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) out.at<double>(r, k) = m(r, k);
  return out;
}
cv::Mat toCv(const Eigen::Vector3d& v) {
  cv::Mat out(3, 1, CV_64F);
  for (int r = 0; r < 3; ++r) out.at<double>(r, 0) = v(r);
  return out;
}

// Rotation error [rad] and translation error [m] of an extrinsic against the truth.
struct ExtrinsicError {
  double rotation = 0.0;
  double translation = 0.0;
};
ExtrinsicError extrinsicError(const SE3& estimate, const SE3& truth) {
  return {(estimate.rotation() * truth.rotation().inverse()).Log().norm(),
          (estimate.translation() - truth.translation()).norm()};
}

// The hand-eye inputs: T_ob (gripper -> base) at each chosen global stamp, and T_ac^-1 (world ->
// sensor, i.e. target -> cam); the result cam -> gripper is T_bc.
struct HandEyePairs {
  std::vector<cv::Mat> R_gripper2base, t_gripper2base, R_target2cam, t_target2cam;
};

HandEyePairs makePairs(const test::CalibrationCase& c, const simulation::SimulatedData& data, int pairs) {
  std::vector<StampedPose> odometry;
  for (const StampedPose& p : data.local_poses) odometry.push_back({p.t_ns, c.T_oa * p.T_ab});
  const Trajectory local(std::move(odometry));
  std::vector<const simulation::GlobalPoseSample*> usable;
  for (const simulation::GlobalPoseSample& g : data.global_poses) {
    if (local.contains(g.t_c_ns)) usable.push_back(&g);
  }
  HandEyePairs out;
  const std::size_t n = std::min<std::size_t>(usable.size(), static_cast<std::size_t>(pairs));
  for (std::size_t k = 0; k < n; ++k) {
    const simulation::GlobalPoseSample& g = *usable[k * usable.size() / n];
    const SE3 T_ob = local.poseAt(g.t_c_ns);  // naive: the global stamp taken as body time
    const SE3 T_ca = g.T_ac.inverse();
    out.R_gripper2base.push_back(toCv(T_ob.rotation().matrix()));
    out.t_gripper2base.push_back(toCv(T_ob.translation()));
    out.R_target2cam.push_back(toCv(T_ca.rotation().matrix()));
    out.t_target2cam.push_back(toCv(T_ca.translation()));
  }
  return out;
}

SE3 handEye(const HandEyePairs& p, cv::HandEyeCalibrationMethod method) {
  cv::Mat R, t;
  cv::calibrateHandEye(p.R_gripper2base, p.t_gripper2base, p.R_target2cam, p.t_target2cam, R, t, method);
  Eigen::Matrix3d C;
  Eigen::Vector3d r;
  for (int i = 0; i < 3; ++i) {
    r(i) = t.at<double>(i, 0);
    for (int k = 0; k < 3; ++k) C(i, k) = R.at<double>(i, k);
  }
  // OpenCV's rotation is orthonormal only to its own precision: renormalise through a quaternion.
  return SE3(SO3::fromQuaternion(Eigen::Quaterniond(C).normalized()), r);
}

void checkMapping(int pairs) {
  test::CalibrationCase c;
  c.tau_bc_s = 0.0;
  c.local_rotation_sigma_rad = c.local_position_sigma_m = 0.0;
  c.global_rotation_sigma_rad = c.global_position_sigma_m = 0.0;
  const HandEyePairs p = makePairs(c, test::simulateCase(c), pairs);
  std::printf("\nMapping check: noise-free, tau = 0, %zu pairs (every method should recover T_bc to ~1e-6)\n",
              p.R_gripper2base.size());
  std::printf("%-12s %16s %16s\n", "method", "rotation [rad]", "translation [m]");
  for (const Method& m : kMethods) {
    const ExtrinsicError e = extrinsicError(handEye(p, m.id), c.T_bc);
    std::printf("%-12s %16.2e %16.2e\n", m.name, e.rotation, e.translation);
  }
}

struct Rms {
  double rotation_sq = 0.0, translation_sq = 0.0;
  int n = 0;
  void add(const ExtrinsicError& e) {
    rotation_sq += e.rotation * e.rotation;
    translation_sq += e.translation * e.translation;
    ++n;
  }
  double rotation() const { return std::sqrt(rotation_sq / std::max(1, n)); }
  double translation() const { return std::sqrt(translation_sq / std::max(1, n)); }
};

}  // namespace

void runHandEyeBench(int runs, int pairs) {
  std::printf("\n=== Hand-eye comparison: OpenCV calibrateHandEye (%d pose pairs, stamps paired naively) vs obscal\n",
              pairs);
  checkMapping(pairs);
  const std::array<double, 3> offsets = {0.0, 0.020, 0.050};  // the aims concern the first two
  bool never_worse_at_0 = true, three_times_at_20 = true;
  for (std::size_t o = 0; o < offsets.size(); ++o) {
    const double tau = offsets[o];
    Rms ours;
    std::array<Rms, kMethods.size()> theirs;
    for (int r = 0; r < runs; ++r) {
      test::CalibrationCase c;  // general motion, 40 s, the tests' noise; motion and noise from the seed
      c.tau_bc_s = tau;
      c.seed = static_cast<std::uint32_t>(1 + r);
      const simulation::SimulatedData data = test::simulateCase(c);
      const CalibrationEstimate e = runCalibrator(c, test::optionsFor(c), data);
      ours.add(e.valid ? extrinsicError(e.T_bc, c.T_bc) : ExtrinsicError{M_PI, 1e9});
      const HandEyePairs p = makePairs(c, data, pairs);
      for (std::size_t m = 0; m < kMethods.size(); ++m) theirs[m].add(extrinsicError(handEye(p, kMethods[m].id), c.T_bc));
    }
    std::printf("\ntau = %.0f ms, RMS over %d runs (ratio = method error / obscal error)\n", 1e3 * tau, runs);
    std::printf("%-12s %14s %14s %12s %12s\n", "method", "rot [mrad]", "trans [mm]", "ratio rot", "ratio trans");
    std::printf("%-12s %14.4f %14.4f %12s %12s\n", "obscal", 1e3 * ours.rotation(), 1e3 * ours.translation(), "1",
                "1");
    for (std::size_t m = 0; m < kMethods.size(); ++m) {
      const double ratio_rot = theirs[m].rotation() / ours.rotation();
      const double ratio_trans = theirs[m].translation() / ours.translation();
      std::printf("%-12s %14.4f %14.4f %12.2f %12.2f\n", kMethods[m].name, 1e3 * theirs[m].rotation(),
                  1e3 * theirs[m].translation(), ratio_rot, ratio_trans);
      if (o == 0) never_worse_at_0 = never_worse_at_0 && ratio_rot >= 1.0 && ratio_trans >= 1.0;
      if (o == 1) three_times_at_20 = three_times_at_20 && ratio_rot >= 3.0 && ratio_trans >= 3.0;
    }
  }
  std::printf("\n  aim never worse than any method at 0 ms: %s\n", never_worse_at_0 ? "met" : "MISSED");
  std::printf("  aim at least 3x better than every method at 20 ms: %s\n", three_times_at_20 ? "met" : "MISSED");
}

}  // namespace obscal::bench
