// World alignment and lever arm on synthetic streams with a known T_ao and T_bc.
//
// Tolerances: with 5 mm position noise over ~10^3-10^4 samples and well-excited rotation, r_cb_b
// and r_oa_a are determined to about 5 mm / sqrt(N lambda) < 1 mm; we allow 3 mm (pose sensor) and
// 5 mm (GPS at 20 Hz, fewer samples and C_ao estimated from positions). C_ao must be within 1 mrad
// (pose: it averages C_ac measurements with 1 mrad noise each; GPS: positions spread over metres).
#include <iostream>

#include <gtest/gtest.h>

#include "obscal/core/errors.h"
#include "obscal/initialization/alignment.h"
#include "obscal/initialization/extrinsic_rotation.h"
#include "obscal/initialization/time_offset.h"
#include "synthetic_streams.h"

namespace obscal {
namespace {

using test::MotionKind;
using test::Truth;

const test::StreamSpec kLocal{0.0, 100.0, 100.0, 1e-4, 1e-3};

test::StreamSpec poseSpec(const Truth& truth) { return {10.0 - truth.tau_bc_s, 80.0, 120.0, 1e-3, 5e-3}; }
test::StreamSpec gpsSpec(const Truth& truth) { return {10.0 - truth.tau_bc_s, 80.0, 20.0, 0.0, 5e-3}; }

void report(const char* what, const AlignmentEstimate& e, const Truth& truth) {
  std::cout << "[ measured ] " << what << ": C_ao error " << test::angleBetween(e.T_ao.rotation(), truth.T_ao.rotation()) * 1e3
            << " mrad, r_oa_a error " << (e.T_ao.translation() - truth.T_ao.translation()).norm() * 1e3
            << " mm, r_cb_b error " << (e.T_bc.translation() - truth.T_bc.translation()).norm() * 1e3 << " mm; "
            << e.reason << "\n";
}

TEST(AlignmentInitTest, PoseSensorRecoversAlignmentAndTranslation) {
  Truth truth;
  truth.tau_bc_s = 0.5;
  test::StreamMaker maker(31);
  const Trajectory local = maker.local(truth, kLocal);
  const Trajectory sensor = maker.globalPoses(truth, poseSpec(truth));
  const AlignmentEstimate e =
      estimateAlignmentAndTranslation(local, sensor, truth.tau_bc_s, truth.T_bc.rotation());
  ASSERT_TRUE(e.ok) << e.reason;
  report("pose sensor", e, truth);
  EXPECT_LT(test::angleBetween(e.T_ao.rotation(), truth.T_ao.rotation()), 1e-3);
  EXPECT_LT((e.T_ao.translation() - truth.T_ao.translation()).norm(), 3e-3);
  EXPECT_LT((e.T_bc.translation() - truth.T_bc.translation()).norm(), 3e-3);
  EXPECT_TRUE(e.T_bc.rotation().isApprox(truth.T_bc.rotation(), 1e-12));
  EXPECT_TRUE(e.unobservable_directions_b.empty());
  EXPECT_LT(e.rms_residual_m, 2.0 * std::sqrt(3.0) * 5e-3);
}

// Yaw only: r_cb_b along the body z axis trades off against r_oa_a, so it is reported and left at 0.
TEST(AlignmentInitTest, PlanarMotionLeavesLeverArmAlongAxisUnset) {
  Truth truth;
  truth.kind = MotionKind::kPlanar;
  test::StreamMaker maker(32);
  const Trajectory local = maker.local(truth, kLocal);
  const Trajectory sensor = maker.globalPoses(truth, poseSpec(truth));
  const AlignmentEstimate e = estimateAlignmentAndTranslation(local, sensor, 0.0, truth.T_bc.rotation());
  ASSERT_TRUE(e.ok) << e.reason;
  report("planar pose sensor", e, truth);
  ASSERT_EQ(e.unobservable_directions_b.size(), 1u);
  EXPECT_LT(e.unobservable_directions_b[0].cross(Eigen::Vector3d::UnitZ()).norm(), 1e-3);
  EXPECT_NE(e.reason.find("not determined"), std::string::npos) << e.reason;
  EXPECT_NEAR(e.T_bc.translation().z(), 0.0, 1e-3);
  EXPECT_LT((e.T_bc.translation().head<2>() - truth.T_bc.translation().head<2>()).norm(), 3e-3);
}

TEST(AlignmentInitTest, GpsRecoversAlignmentAndLeverArm) {
  Truth truth;
  truth.tau_bc_s = 0.5;
  test::StreamMaker maker(33);
  const Trajectory local = maker.local(truth, kLocal);
  const auto gps = maker.globalPositions(truth, gpsSpec(truth));
  const AlignmentEstimate e = estimateAlignmentAndLeverArm(local, gps, truth.tau_bc_s);
  ASSERT_TRUE(e.ok) << e.reason;
  report("GPS", e, truth);
  EXPECT_LT(test::angleBetween(e.T_ao.rotation(), truth.T_ao.rotation()), 1e-3);
  EXPECT_LT((e.T_ao.translation() - truth.T_ao.translation()).norm(), 5e-3);
  EXPECT_LT((e.T_bc.translation() - truth.T_bc.translation()).norm(), 5e-3);
  EXPECT_TRUE(e.T_bc.rotation().isApprox(SO3::Identity(), 1e-12));
}

// A ground vehicle with GPS: yaw only, so the antenna height in b is not determined.
TEST(AlignmentInitTest, GpsPlanarMotionLeavesAntennaHeightUnset) {
  Truth truth;
  truth.kind = MotionKind::kPlanar;
  test::StreamMaker maker(38);
  const Trajectory local = maker.local(truth, kLocal);
  const AlignmentEstimate e = estimateAlignmentAndLeverArm(local, maker.globalPositions(truth, gpsSpec(truth)), 0.0);
  ASSERT_TRUE(e.ok) << e.reason;
  report("planar GPS", e, truth);
  ASSERT_EQ(e.unobservable_directions_b.size(), 1u);
  EXPECT_LT(e.unobservable_directions_b[0].cross(Eigen::Vector3d::UnitZ()).norm(), 1e-3);
  EXPECT_NEAR(e.T_bc.translation().z(), 0.0, 1e-3);
  EXPECT_LT((e.T_bc.translation().head<2>() - truth.T_bc.translation().head<2>()).norm(), 5e-3);
  EXPECT_LT(test::angleBetween(e.T_ao.rotation(), truth.T_ao.rotation()), 1e-3);
}

TEST(AlignmentInitTest, GpsRefusesStraightLine) {
  Truth truth;
  truth.kind = MotionKind::kStraightLine;
  test::StreamMaker maker(34);
  const Trajectory local = maker.local(truth, kLocal);
  const AlignmentEstimate e = estimateAlignmentAndLeverArm(local, maker.globalPositions(truth, gpsSpec(truth)), 0.0);
  EXPECT_FALSE(e.ok);
  EXPECT_NE(e.reason.find("positions span less than 2 dimensions"), std::string::npos) << e.reason;
}

TEST(AlignmentInitTest, RefusesTooFewOverlappingSamples) {
  Truth truth;
  test::StreamMaker maker(35);
  const Trajectory local = maker.local(truth, kLocal);
  const Trajectory sensor = maker.globalPoses(truth, poseSpec(truth));
  // At tau = 200 s every global sample maps past the end of the local trajectory.
  const AlignmentEstimate e = estimateAlignmentAndTranslation(local, sensor, 200.0, truth.T_bc.rotation());
  EXPECT_FALSE(e.ok);
  EXPECT_NE(e.reason.find("too few samples"), std::string::npos) << e.reason;
}

// The calibrator's path: tau from rates, then C_bc, then translation, with no truth as input.
TEST(AlignmentInitTest, ChainRecoversTruthWithoutUserInput) {
  Truth truth;
  truth.tau_bc_s = -120.0;
  test::StreamMaker maker(36);
  const Trajectory local = maker.local(truth, kLocal);
  const Trajectory sensor = maker.globalPoses(truth, poseSpec(truth));
  TimeOffsetSearch search;
  search.min_s = -300.0;
  search.max_s = 300.0;
  const TimeOffsetEstimate tau = estimateTimeOffsetFromRotationRates(local, sensor, search);
  ASSERT_TRUE(tau.ok) << tau.reason;
  const RotationEstimate rotation = estimateExtrinsicRotation(local, sensor, tau.tau_bc_s);
  ASSERT_TRUE(rotation.ok) << rotation.reason;
  const AlignmentEstimate e = estimateAlignmentAndTranslation(local, sensor, tau.tau_bc_s, rotation.C_bc);
  ASSERT_TRUE(e.ok) << e.reason;
  report("chain", e, truth);
  EXPECT_LT(test::angleBetween(e.T_bc.rotation(), truth.T_bc.rotation()), 2e-3);
  EXPECT_LT((e.T_bc.translation() - truth.T_bc.translation()).norm(), 5e-3);
  EXPECT_LT(test::angleBetween(e.T_ao.rotation(), truth.T_ao.rotation()), 2e-3);
}

TEST(AlignmentInitTest, InvalidArgumentsThrow) {
  Truth truth;
  test::StreamMaker maker(37);
  const Trajectory local = maker.local(truth, kLocal);
  const Trajectory sensor = maker.globalPoses(truth, poseSpec(truth));
  EXPECT_THROW(estimateAlignmentAndTranslation(local, sensor, std::nan(""), SO3()), InvalidArgument);
  EXPECT_THROW(estimateAlignmentAndLeverArm(local, {}, 0.0), InvalidArgument);
  AlignmentOptions bad;
  bad.min_samples = 0;
  EXPECT_THROW(estimateAlignmentAndTranslation(local, sensor, 0.0, SO3(), bad), InvalidArgument);
}

}  // namespace
}  // namespace obscal
