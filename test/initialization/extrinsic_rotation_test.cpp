// Hand-eye rotation on synthetic streams with a known C_bc.
//
// Tolerance: each pair's Log(B) carries ~sqrt(2) mrad of the global 1 mrad noise on a rotation of
// >= 0.2 rad; averaged over thousands of pairs (neighbouring pairs share samples, so fewer are
// independent) the error is well below a milliradian, so C_bc must be within 1 mrad.
#include <iostream>

#include <gtest/gtest.h>

#include "obscal/core/errors.h"
#include "obscal/initialization/extrinsic_rotation.h"
#include "synthetic_streams.h"

namespace obscal {
namespace {

using test::MotionKind;
using test::Truth;

const test::StreamSpec kLocal{0.0, 100.0, 100.0, 1e-4, 1e-3};

RotationEstimate handEye(const Truth& truth, unsigned seed, double tau_used) {
  test::StreamMaker maker(seed);
  const Trajectory local = maker.local(truth, kLocal);
  const Trajectory sensor = maker.globalPoses(truth, {10.0 - truth.tau_bc_s, 80.0, 120.0, 1e-3, 5e-3});
  return estimateExtrinsicRotation(local, sensor, tau_used);
}

TEST(ExtrinsicRotationInitTest, RecoversRotationFromGeneralMotion) {
  Truth truth;
  truth.tau_bc_s = 0.5;
  const RotationEstimate e = handEye(truth, 21, truth.tau_bc_s);
  ASSERT_TRUE(e.ok) << e.reason;
  const double error = test::angleBetween(e.C_bc, truth.T_bc.rotation());
  std::cout << "[ measured ] C_bc error " << error * 1e3 << " mrad (tolerance 1 mrad), " << e.reason << "\n";
  EXPECT_LT(error, 1e-3);
  EXPECT_GT(e.pairs, 1000u);
  EXPECT_LT(e.rms_residual_rad, 5e-3);
  EXPECT_TRUE(e.unobservable_axis_b.isZero());
}

TEST(ExtrinsicRotationInitTest, WrongTimeOffsetShowsInResidual) {
  Truth truth;
  truth.tau_bc_s = 0.5;
  const RotationEstimate right = handEye(truth, 22, truth.tau_bc_s);
  const RotationEstimate wrong = handEye(truth, 22, truth.tau_bc_s + 0.05);
  ASSERT_TRUE(right.ok && wrong.ok);
  EXPECT_GT(wrong.rms_residual_rad, 3.0 * right.rms_residual_rad);
}

// Yaw only: C_bc n_c = n_b holds, the angle about n_b (the body z axis) is free.
TEST(ExtrinsicRotationInitTest, PlanarMotionFixesOnlyTheAxis) {
  Truth truth;
  truth.kind = MotionKind::kPlanar;
  const RotationEstimate e = handEye(truth, 23, truth.tau_bc_s);
  EXPECT_FALSE(e.ok);
  EXPECT_NE(e.reason.find("rotation about one axis only"), std::string::npos) << e.reason;
  const Eigen::Vector3d z_b = Eigen::Vector3d::UnitZ();
  EXPECT_LT(e.unobservable_axis_b.cross(z_b).norm(), 1e-3) << e.unobservable_axis_b.transpose();
  // The error rotation C_est C_true^T leaves n_b fixed: it is a rotation about n_b only.
  const SO3 error = e.C_bc * truth.T_bc.rotation().inverse();
  EXPECT_LT((error.act(z_b) - z_b).norm(), 1e-3);
  EXPECT_LT(e.axis_spread, 1e-2);
}

TEST(ExtrinsicRotationInitTest, RefusesTooLittleRotation) {
  Truth truth;
  truth.kind = MotionKind::kNoRotation;
  const RotationEstimate e = handEye(truth, 24, truth.tau_bc_s);
  EXPECT_FALSE(e.ok);
  EXPECT_NE(e.reason.find("too little rotation"), std::string::npos) << e.reason;
}

TEST(ExtrinsicRotationInitTest, InvalidArgumentsThrow) {
  Truth truth;
  test::StreamMaker maker(25);
  const Trajectory local = maker.local(truth, kLocal);
  const Trajectory sensor = maker.globalPoses(truth, {10.0, 20.0, 120.0, 1e-3, 5e-3});
  EXPECT_THROW(estimateExtrinsicRotation(local, sensor, std::nan("")), InvalidArgument);
  ExtrinsicRotationOptions bad;
  bad.min_pair_angle_rad = 0.0;
  EXPECT_THROW(estimateExtrinsicRotation(local, sensor, 0.0, bad), InvalidArgument);
}

}  // namespace
}  // namespace obscal
