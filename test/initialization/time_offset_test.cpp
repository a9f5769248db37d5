// Time-offset initialisation on synthetic streams with a known tau_bc.
//
// Tolerance: the finest grid is the shorter median sample period h (1/120 s here); the parabolic
// peak interpolation is then accurate to a small fraction of h unless noise or the extrinsic
// distorts the correlation's shape, so rates must land within h/4 (2.1 ms). Speeds compare the body
// origin with an antenna 0.49 m away, whose speed differs by |omega x r_cb| (up to ~0.5 m/s here),
// which skews the correlation peak by ~13 ms even without noise, and 5 mm noise differentiated at
// 20 Hz adds ~0.07 m/s of speed noise; they must land within one GPS sample period (50 ms), a start
// the calibrator refines.
#include <chrono>
#include <iostream>

#include <gtest/gtest.h>

#include "obscal/core/errors.h"
#include "obscal/initialization/time_offset.h"
#include "synthetic_streams.h"

namespace obscal {
namespace {

using test::MotionKind;
using test::StreamSpec;
using test::Truth;

const StreamSpec kLocal{0.0, 100.0, 100.0, 1e-4, 1e-3};

// A 120 Hz global pose stream (1 mrad, 5 mm noise) covering body times [from, from + duration].
StreamSpec globalSpec(const Truth& truth, double from = 10.0, double duration = 80.0) {
  return {from - truth.tau_bc_s, duration, 120.0, 1e-3, 5e-3};
}

TimeOffsetEstimate rates(const Truth& truth, const TimeOffsetSearch& search, const StreamSpec& global, unsigned seed) {
  test::StreamMaker maker(seed);
  const Trajectory local = maker.local(truth, kLocal);
  const Trajectory sensor = maker.globalPoses(truth, global);
  return estimateTimeOffsetFromRotationRates(local, sensor, search);
}

void expectRecovered(const TimeOffsetEstimate& e, double tau, double tolerance) {
  ASSERT_TRUE(e.ok) << e.reason;
  EXPECT_NEAR(e.tau_bc_s, tau, tolerance) << e.reason;
  EXPECT_GT(e.correlation, 0.7);
  std::cout << "[ measured ] tau error " << (e.tau_bc_s - tau) * 1e3 << " ms (tolerance " << tolerance * 1e3
            << " ms), " << e.reason << "\n";
}

constexpr double kRateTolerance = 0.25 / 120.0;

TEST(TimeOffsetInitTest, RecoversZeroOffset) {
  Truth truth;
  const TimeOffsetEstimate e = rates(truth, {}, globalSpec(truth), 1);
  expectRecovered(e, 0.0, kRateTolerance);
  EXPECT_DOUBLE_EQ(e.resolution_s, toSeconds(fromSeconds(1.0 / 120.0)));
}

TEST(TimeOffsetInitTest, RecoversHalfSecond) {
  Truth truth;
  truth.tau_bc_s = 0.5;
  expectRecovered(rates(truth, {}, globalSpec(truth), 2), 0.5, kRateTolerance);
}

TEST(TimeOffsetInitTest, RecoversMinusTwoMinutesWithWideSearch) {
  Truth truth;
  truth.tau_bc_s = -120.0;
  TimeOffsetSearch search;
  search.min_s = -300.0;
  search.max_s = 300.0;
  test::StreamMaker maker(3);
  const Trajectory local = maker.local(truth, kLocal);
  const Trajectory sensor = maker.globalPoses(truth, globalSpec(truth));
  const auto start = std::chrono::steady_clock::now();
  const TimeOffsetEstimate e = estimateTimeOffsetFromRotationRates(local, sensor, search);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::cout << "[ measured ] wide search [-300, 300] s took " << ms << " ms\n";
  expectRecovered(e, -120.0, kRateTolerance);
}

TEST(TimeOffsetInitTest, UsesPartialOverlap) {
  Truth truth;
  truth.tau_bc_s = 0.5;
  // Global covers body times [50, 130] s, the body [0, 100] s: 50 s in common.
  expectRecovered(rates(truth, {}, globalSpec(truth, 50.0, 80.0), 4), 0.5, kRateTolerance);
}

TEST(TimeOffsetInitTest, RefusesConstantRate) {
  Truth truth;
  truth.kind = MotionKind::kConstantRate;
  const TimeOffsetEstimate e = rates(truth, {}, globalSpec(truth), 5);
  EXPECT_FALSE(e.ok);
  EXPECT_NE(e.reason.find("signal too flat"), std::string::npos) << e.reason;
}

TEST(TimeOffsetInitTest, RefusesNoRotation) {
  Truth truth;
  truth.kind = MotionKind::kNoRotation;
  const TimeOffsetEstimate e = rates(truth, {}, globalSpec(truth), 6);
  EXPECT_FALSE(e.ok);
  EXPECT_NE(e.reason.find("signal too flat"), std::string::npos) << e.reason;
}

TEST(TimeOffsetInitTest, RefusesShortOverlap) {
  Truth truth;
  const TimeOffsetEstimate e = rates(truth, {}, globalSpec(truth, 10.0, 4.0), 7);
  EXPECT_FALSE(e.ok);
  EXPECT_NE(e.reason.find("overlap too short"), std::string::npos) << e.reason;
}

TEST(TimeOffsetInitTest, RefusesPeriodicMotionAsAmbiguous) {
  Truth truth;
  truth.kind = MotionKind::kPeriodic;  // period 2 pi s: tau is fixed only modulo 2 pi s
  TimeOffsetSearch search;
  search.min_s = -20.0;
  search.max_s = 20.0;
  const TimeOffsetEstimate e = rates(truth, search, globalSpec(truth), 8);
  EXPECT_FALSE(e.ok);
  EXPECT_NE(e.reason.find("peak ambiguous"), std::string::npos) << e.reason;
}

TEST(TimeOffsetInitTest, RefusesOffsetOutsideRange) {
  Truth truth;
  truth.tau_bc_s = 0.5;
  TimeOffsetSearch search;
  search.min_s = 1.0;
  search.max_s = 5.0;
  const TimeOffsetEstimate e = rates(truth, search, globalSpec(truth), 9);
  EXPECT_FALSE(e.ok);
  EXPECT_NE(e.reason.find("edge of the search range"), std::string::npos) << e.reason;
}

TEST(TimeOffsetInitTest, SpeedsRecoverOffsetFromGps) {
  for (const double tau : {0.5, -120.0}) {
    Truth truth;
    truth.tau_bc_s = tau;
    test::StreamMaker maker(10);
    const Trajectory local = maker.local(truth, kLocal);
    const auto gps = maker.globalPositions(truth, {10.0 - tau, 80.0, 20.0, 0.0, 5e-3});
    TimeOffsetSearch search;
    search.min_s = -300.0;
    search.max_s = 300.0;
    expectRecovered(estimateTimeOffsetFromSpeeds(local, gps, search), tau, 1.0 / 20.0);
  }
}

TEST(TimeOffsetInitTest, InvalidArgumentsThrow) {
  Truth truth;
  test::StreamMaker maker(11);
  const Trajectory local = maker.local(truth, kLocal);
  const Trajectory sensor = maker.globalPoses(truth, globalSpec(truth));
  TimeOffsetSearch inverted;
  inverted.min_s = 2.0;
  inverted.max_s = 2.0;
  EXPECT_THROW(estimateTimeOffsetFromRotationRates(local, sensor, inverted), InvalidArgument);
  TimeOffsetSearch nan_bound;
  nan_bound.max_s = std::nan("");
  EXPECT_THROW(estimateTimeOffsetFromRotationRates(local, sensor, nan_bound), InvalidArgument);
  TimeOffsetSearch negative_resolution;
  negative_resolution.resolution_s = -0.01;
  EXPECT_THROW(estimateTimeOffsetFromRotationRates(local, sensor, negative_resolution), InvalidArgument);
  EXPECT_THROW(estimateTimeOffsetFromSpeeds(local, {}, {}), InvalidArgument);
  EXPECT_THROW(estimateTimeOffsetFromSpeeds(local, {{5, Eigen::Vector3d::Zero()}, {5, Eigen::Vector3d::Ones()}}, {}),
               InvalidArgument);
}

}  // namespace
}  // namespace obscal
