#include "opencv_hand_eye.h"

#include <algorithm>
#include <utility>

#include "obscal/core/trajectory.h"

namespace obscal::bench {
namespace {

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

}  // namespace

const std::array<HandEyeMethod, 5> kHandEyeMethods = {{{"TSAI", cv::CALIB_HAND_EYE_TSAI},
                                                                                   {"PARK", cv::CALIB_HAND_EYE_PARK},
                                                              {"HORAUD", cv::CALIB_HAND_EYE_HORAUD},
                                                              {"ANDREFF", cv::CALIB_HAND_EYE_ANDREFF},
                                                              {"DANIILIDIS", cv::CALIB_HAND_EYE_DANIILIDIS}}};

ExtrinsicError extrinsicError(const SE3& estimate, const SE3& truth) {
  return {(estimate.rotation() * truth.rotation().inverse()).Log().norm(),
          (estimate.translation() - truth.translation()).norm()};
}

HandEyePairs makePairs(const test::CalibrationCase& c, const simulation::SimulatedData& data, int pairs,
                       double pairing_tau_s) {
  const Timestamp pairing_tau_ns = fromSeconds(pairing_tau_s);
  std::vector<StampedPose> odometry;
  for (const StampedPose& p : data.local_poses) odometry.push_back({p.t_ns, c.T_oa * p.T_ab});
  const Trajectory local(std::move(odometry));
  std::vector<const simulation::GlobalPoseSample*> usable;
  for (const simulation::GlobalPoseSample& g : data.global_poses) {
    if (local.contains(g.t_c_ns + pairing_tau_ns)) usable.push_back(&g);
  }
  HandEyePairs out;
  const std::size_t n = std::min<std::size_t>(usable.size(), static_cast<std::size_t>(pairs));
  for (std::size_t k = 0; k < n; ++k) {
    const simulation::GlobalPoseSample& g = *usable[k * usable.size() / n];
    const SE3 T_ob = local.poseAt(g.t_c_ns + pairing_tau_ns);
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

}  // namespace obscal::bench
