// Whether the odometry's translation frame is estimated (docs/derivations.md (D45)) is decided on
// the initialisation's first seconds against the hand-eye rotation, and revised on the whole
// recording against the estimate (whole_recording_model.h). A frame freed on the noise of those
// seconds is tied again; a real frame error stays estimated, and the whole recording's noise
// levels are measured with it applied.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "drift_cases.h"

namespace obscal::test {
namespace {

constexpr double kChiSquare3Quantile999 = 16.266;  // 99.9 % point of chi-square with 3 dof

// The Mahalanobis distance (squared) of the extrinsic rotation's error under the reported covariance.
double rotationNees(const CalibrationEstimate& e, const SE3& T_bc_true) {
  const Eigen::Vector3d error = (e.T_bc.rotation() * T_bc_true.rotation().inverse()).Log();
  return error.dot(e.covariance.topLeftCorner<3, 3>().ldlt().solve(error));
}

CalibrationEstimate calibrate(const DriftCase& d, const simulation::SimulatedData& data) {
  Calibrator calibrator(driftRunOptions());
  feed(calibrator, d.base, data);
  return calibrator.estimate();
}

// Seeds 18 and 24 of the simulated world drift (0.5 deg per sqrt(min)): on the first 10 s the
// odometry's translation directions disagree with the hand-eye rotation by 8.5 and 7.9 mrad, at 3.8
// and 3.7 of the test's standard deviations, as the world drift put the hand-eye rotation itself
// 9.1 and 6.3 mrad off. Without the revision the frame stayed free: in 40 runs the rotation's RMSE
// was 1.48x its bound (1.81x about z); with it 1.01x.
TEST(TranslationFrameDecisionTest, AFrameFreedOnTheFirstSecondsIsTiedWhenTheWholeRecordingDisagrees) {
  const DriftCase world = driftCases(60.0)[0];
  for (const std::uint32_t seed : {18u, 24u}) {
    const CalibrationEstimate e = calibrate(world, simulateDriftRun(world, seed));
    ASSERT_TRUE(e.valid) << "seed " << seed << ": " << e.status;
    EXPECT_NE(e.status.find("its translation frame is estimated"), std::string::npos)
        << "seed " << seed << " no longer frees the frame at initialisation: " << e.status;
    EXPECT_FALSE(e.odometry_translation_frame) << "seed " << seed << ": " << e.status;
    EXPECT_NE(e.status.find("the odometry's translation frame is its attitude's"), std::string::npos) << e.status;
    EXPECT_LT(rotationNees(e, world.base.T_bc), kChiSquare3Quantile999) << "seed " << seed;
  }
}

// The odometry's translation increments turned by `R` in its body frame: an odometry whose
// positions and attitude disagree by a constant rotation (V1_02's VIO: 1.5-5 deg about its x).
std::vector<StampedPose> withTranslationFrame(const std::vector<StampedPose>& poses, const SO3& R) {
  std::vector<StampedPose> out = poses;
  for (std::size_t k = 1; k < poses.size(); ++k) {
    const SO3& C = poses[k - 1].T_ab.rotation();
    const Eigen::Vector3d step = poses[k].T_ab.translation() - poses[k - 1].T_ab.translation();
    out[k].T_ab = SE3(poses[k].T_ab.rotation(), out[k - 1].T_ab.translation() + C.act(R.act(C.inverse().act(step))));
  }
  return out;
}

// A real frame error of 2 deg is confirmed by the whole recording and stays estimated, with its
// value. (Tied, the same data put the lever arm 5.8 mm off, within its sigma of 19 mm: the levels
// read the frame error as translation walk; the rotation rests on the rotations either way.)
TEST(TranslationFrameDecisionTest, ARealFrameErrorStaysEstimated) {
  const DriftCase white = driftCases(60.0)[2];
  simulation::SimulatedData data = simulateDriftRun(white, 1);
  const SO3 frame = SO3::Exp(Eigen::Vector3d(2.0, 0.0, 0.0) * kDegree);
  data.local_poses = withTranslationFrame(data.local_poses, frame);
  const CalibrationEstimate e = calibrate(white, data);
  ASSERT_TRUE(e.valid) << e.status;
  ASSERT_TRUE(e.odometry_translation_frame) << e.status;
  // The frame that turns the odometry's increments back: Exp(eps) = R^-1.
  EXPECT_LT((SO3::Exp(*e.odometry_translation_frame) * frame).Log().norm(), 0.2 * kDegree)
      << e.odometry_translation_frame->transpose() / kDegree << " deg";
  EXPECT_LT(rotationNees(e, white.base.T_bc), kChiSquare3Quantile999) << e.status;
  const double error_rad = (e.T_bc.rotation() * white.base.T_bc.rotation().inverse()).Log().norm();
  EXPECT_LT(error_rad, 0.1 * kDegree);
  // The whole recording's levels are measured on the odometry with the frame applied: its
  // translation walk is then not the frame error (19 mm/sqrt(s) when it was, the lever arm's sigma
  // 19 mm; now 0.45 mm/sqrt(s) and 0.85 mm), and the lever arm is trusted.
  const ParameterReport* lever_arm = e.find(CalibrationBlock::kExtrinsicTranslation);
  ASSERT_NE(lever_arm, nullptr);
  EXPECT_TRUE(lever_arm->trusted) << e.status;
  EXPECT_LT(e.noise.local_translation_m_per_sqrt_s, 0.002) << e.status;
  const Eigen::Vector3d lever_error = e.T_bc.translation() - white.base.T_bc.translation();
  EXPECT_LT(lever_error.dot(e.covariance.block<3, 3>(3, 3).ldlt().solve(lever_error)), kChiSquare3Quantile999);
}

}  // namespace
}  // namespace obscal::test
