// The calibrator on simulated data with a known truth (obscal::simulation).
#include "obscal/calib/calibrator.h"

#include <cctype>
#include <random>

#include <gtest/gtest.h>

#include "calibration_data.h"
#include "obscal/core/errors.h"
#include "obscal/output/verdict_text.h"

namespace obscal {
namespace {

using simulation::MotionType;
using test::CalibrationCase;
constexpr CalibrationBlock kRot = CalibrationBlock::kExtrinsicRotation;
constexpr CalibrationBlock kTrans = CalibrationBlock::kExtrinsicTranslation;
constexpr CalibrationBlock kTime = CalibrationBlock::kTimeOffset;

CalibrationEstimate run(const CalibrationCase& c, const CalibratorOptions& options) {
  Calibrator calibrator(options);
  test::feed(calibrator, c, test::simulateCase(c));
  return calibrator.estimate();
}

Eigen::Vector3d rotationError(const CalibrationEstimate& e, const CalibrationCase& c) {
  return (e.T_bc.rotation() * c.T_bc.rotation().inverse()).Log();
}
Eigen::Vector3d translationError(const CalibrationEstimate& e, const CalibrationCase& c) {
  return e.T_bc.translation() - c.T_bc.translation();
}

// Every observable block within `sigmas` of its reported standard deviation, and trusted.
void expectRecoveredWithinReportedUncertainty(const CalibrationEstimate& e, const CalibrationCase& c, double sigmas) {
  ASSERT_TRUE(e.valid) << e.status;
  for (const ParameterReport& p : e.parameters) {
    Eigen::VectorXd error;
    if (p.block == kRot) error = rotationError(e, c);
    if (p.block == kTrans) error = translationError(e, c);
    if (p.block == kTime) error = Eigen::VectorXd::Constant(1, e.tau_bc_s - c.tau_bc_s);
    EXPECT_TRUE(p.trusted) << calibrationBlockName(p.block) << ": " << output::parameterReason(p);
    for (int a = 0; a < error.size(); ++a) {
      EXPECT_LT(std::abs(error(a)), sigmas * p.stddev(a)) << calibrationBlockName(p.block) << " axis " << a;
      EXPECT_LT(p.stddev(a), p.tolerance) << calibrationBlockName(p.block) << " axis " << a;
    }
  }
}

TEST(CalibratorTest, RecoversGeneralMotionWithinItsReportedUncertainty) {
  // Noise: global 2 mrad / 5 mm at 20 Hz, odometry 0.2 mrad / 0.5 mm at 100 Hz, 40 s: the reported
  // standard deviations come out near 0.4 mrad, 1.5-3.5 mm and 0.4 ms; errors must be within 4 of them.
  const CalibrationCase c;
  const CalibrationEstimate e = run(c, test::optionsFor(c));
  expectRecoveredWithinReportedUncertainty(e, c, 4.0);
  EXPECT_GT(e.counts.marginalized, 0u) << "the window must have slid";
  EXPECT_EQ(e.counts.keyframes, e.counts.global_accepted);
}

TEST(CalibratorTest, CovarianceIsHonestOverMonteCarloRuns) {
  // With odometry that drifts as the calibrator models it, the normalised estimation error squared
  // (NEES, 7 dof) averaged over 25 runs must lie in its two-sided 95 % band: chi-square with 175 dof
  // divided by 25, i.e. [5.53, 8.47] (Wilson-Hilferty). A covariance that is too small or too large
  // by 20 % in standard deviation already fails.
  constexpr int kRuns = 25;
  double nees_sum = 0.0;
  for (int k = 0; k < kRuns; ++k) {
    CalibrationCase c;
    c.odometry_drifts = true;
    c.seed = static_cast<std::uint32_t>(100 + k);
    const CalibrationEstimate e = run(c, test::optionsFor(c));
    ASSERT_TRUE(e.valid) << e.status;
    Eigen::VectorXd error(7);
    error << rotationError(e, c), translationError(e, c), e.tau_bc_s - c.tau_bc_s;
    nees_sum += error.dot(e.covariance.ldlt().solve(error));
  }
  const double mean_nees = nees_sum / kRuns;
  RecordProperty("mean_nees", std::to_string(mean_nees));
  EXPECT_GT(mean_nees, 5.53);
  EXPECT_LT(mean_nees, 8.47);
}

// The levels estimated from the data (the defaults a user gets) on white pose noise of both streams:
// the initialisation's 10 s read a walk into them that is not there, and the covariance came out
// too large (mean NEES 2.7 over 20 runs of the drift bench). The final estimate then uses the levels
// of the whole recording, under which the halves agree, and the covariance is honest: mean NEES of
// 7 dof over 8 runs in its two-sided 95 % band, chi-square(56) / 8 = [4.65, 9.83].
TEST(CalibratorTest, NoiseLevelsOfTheWholeRecordingMakeTheCovarianceHonest) {
  constexpr int kRuns = 8;
  double nees_sum = 0.0;
  int adopted = 0;
  for (int k = 0; k < kRuns; ++k) {
    CalibrationCase c;
    c.seed = static_cast<std::uint32_t>(1 + k);
    const CalibrationEstimate e = run(c, CalibratorOptions{});
    ASSERT_TRUE(e.valid) << e.status;
    if (e.status.find("noise levels of all") != std::string::npos &&
        e.status.find("not used") == std::string::npos) {
      ++adopted;
    }
    Eigen::VectorXd error(7);
    error << rotationError(e, c), translationError(e, c), e.tau_bc_s - c.tau_bc_s;
    nees_sum += error.dot(e.covariance.ldlt().solve(error));
  }
  const double mean_nees = nees_sum / kRuns;
  RecordProperty("mean_nees", std::to_string(mean_nees));
  EXPECT_GE(adopted, kRuns / 2);
  EXPECT_GT(mean_nees, 4.65);
  EXPECT_LT(mean_nees, 9.83);
}

// One verdict whichever front end feeds the engine: asked for estimates every second as the data
// arrive (as obscal_lcm_live and obscal_ros_node do) and then for the final one, the calibrator
// gives the offline tool's single estimate: the same trust per block (here the split-half check
// refuses the lever arm when the noise of the GPS (2 cm) and of the odometry are fixed 20x too
// small) and the same values.
TEST(CalibratorTest, LiveAndOfflineReachOneVerdict) {
  CalibrationCase c;
  c.position_sensor = true;
  c.global_position_sigma_m = 0.02;
  CalibratorOptions options = test::optionsFor(c);
  options.global_translation_noise_m = 0.001;
  options.local_rotation_noise_rad_per_sqrt_s /= 20.0;
  options.local_translation_noise_m_per_sqrt_s /= 20.0;
  const simulation::SimulatedData data = test::simulateCase(c);

  Calibrator offline(options);
  test::feed(offline, c, data);
  const CalibrationEstimate once = offline.estimate();

  Calibrator live(options);
  std::size_t live_estimates = 0;
  test::feed(live, c, data, [&](std::size_t j) {
    if (j % static_cast<std::size_t>(c.global_rate_hz) == 0 && live.initialised()) {
      live.estimate(ConsistencyRefresh::kIfStale);
      ++live_estimates;
    }
  });
  const CalibrationEstimate last = live.estimate();
  ASSERT_GT(live_estimates, 10u);
  ASSERT_TRUE(once.valid && last.valid) << once.status << " / " << last.status;
  ASSERT_TRUE(once.consistency.checked) << once.consistency.note;
  EXPECT_GT(once.consistency.blocks_rejected, 0) << once.consistency.note << " " << once.status;
  ASSERT_EQ(once.parameters.size(), last.parameters.size());
  for (std::size_t k = 0; k < once.parameters.size(); ++k) {
    const std::string name = calibrationBlockName(once.parameters[k].block);
    EXPECT_EQ(once.parameters[k].trusted, last.parameters[k].trusted) << name;
    EXPECT_EQ(once.parameters[k].verdict, last.parameters[k].verdict) << name;
  }
  EXPECT_LT((once.T_bc.translation() - last.T_bc.translation()).norm(), 0.2 * once.parameters[0].stddev.maxCoeff());
  EXPECT_LT(std::abs(once.tau_bc_s - last.tau_bc_s), 0.2 * once.parameters[1].stddev.maxCoeff());
  EXPECT_EQ(once.counts.keyframes, last.counts.keyframes);
}

TEST(CalibratorTest, MarginalisationKeepsTheBatchSolution) {
  // A 20-keyframe window (marginalising 10 at a time) against one window holding all 800
  // keyframes: the Schur-complement prior must carry the old data's information.
  const CalibrationCase c;
  const simulation::SimulatedData data = test::simulateCase(c);
  CalibratorOptions batch_options = test::optionsFor(c);
  batch_options.window_keyframes = 10000;
  CalibratorOptions sliding_options = test::optionsFor(c);
  sliding_options.window_keyframes = 20;
  Calibrator batch(batch_options), sliding(sliding_options);
  test::feed(batch, c, data);
  test::feed(sliding, c, data);
  const CalibrationEstimate b = batch.estimate();
  const CalibrationEstimate s = sliding.estimate();
  ASSERT_EQ(b.counts.marginalized, 0u);
  ASSERT_GT(s.counts.marginalized, 700u);
  for (int k = 0; k < 7; ++k) {
    const double sigma_batch = std::sqrt(b.covariance(k, k));
    EXPECT_NEAR(std::sqrt(s.covariance(k, k)) / sigma_batch, 1.0, 0.1) << "axis " << k;
  }
  // The estimates agree to a fraction of their standard deviation.
  Eigen::VectorXd difference(7);
  difference << s.T_bc.rotation().minus(b.T_bc.rotation()), s.T_bc.translation() - b.T_bc.translation(),
      s.tau_bc_s - b.tau_bc_s;
  for (int k = 0; k < 7; ++k) {
    EXPECT_LT(std::abs(difference(k)), 0.3 * std::sqrt(b.covariance(k, k))) << "axis " << k;
  }
}

TEST(CalibratorTest, TreatsALocalGapAsSeparateSegments) {
  const CalibrationCase c;
  simulation::SimulatedData data = test::simulateCase(c);
  const Timestamp t0 = data.local_poses.front().t_ns;
  const auto in_gap = [&](const StampedPose& p) { return p.t_ns > t0 + fromSeconds(15.0) && p.t_ns < t0 + fromSeconds(17.0); };
  data.local_poses.erase(std::remove_if(data.local_poses.begin(), data.local_poses.end(), in_gap), data.local_poses.end());
  Calibrator calibrator(test::optionsFor(c));
  test::feed(calibrator, c, data);
  const CalibrationEstimate e = calibrator.estimate();
  EXPECT_GE(e.counts.rejected_in_local_gap, 35u);  // ~2 s of 20 Hz global poses
  expectRecoveredWithinReportedUncertainty(e, c, 4.0);
}

TEST(CalibratorTest, SurvivesFivePercentGrossOutliers) {
  const CalibrationCase c;
  simulation::SimulatedData data = test::simulateCase(c);
  std::mt19937 rng(7);
  std::bernoulli_distribution outlier(0.05);
  std::size_t corrupted = 0;
  for (simulation::GlobalPoseSample& s : data.global_poses) {
    if (!outlier(rng)) continue;
    SE3::Tangent kick;
    kick << 0.3, -0.2, 0.25, 1.0, -0.8, 0.6;  // 24 deg and 1.4 m: far beyond any noise
    s.T_ac = s.T_ac.plus(kick);
    ++corrupted;
  }
  ASSERT_GT(corrupted, data.global_poses.size() / 40);
  Calibrator calibrator(test::optionsFor(c));
  test::feed(calibrator, c, data);
  const CalibrationEstimate e = calibrator.estimate();
  ASSERT_TRUE(e.valid) << e.status;
  // The Huber loss bounds the outliers' pull: within tolerance of the truth.
  EXPECT_LT(rotationError(e, c).norm(), 0.5 * M_PI / 180.0);
  EXPECT_LT(translationError(e, c).norm(), 0.02);
  EXPECT_LT(std::abs(e.tau_bc_s - c.tau_bc_s), 0.002);
}

TEST(CalibratorTest, FindsHalfSecondOffsetWithoutUserInput) {
  CalibrationCase c;
  c.tau_bc_s = 0.5;
  const CalibrationEstimate e = run(c, test::optionsFor(c));
  expectRecoveredWithinReportedUncertainty(e, c, 4.0);
  EXPECT_NE(e.status.find("rotation-rate correlation"), std::string::npos) << e.status;
}

TEST(CalibratorTest, FindsClocksTwoMinutesApartWithAWideSearch) {
  CalibrationCase c;
  c.tau_bc_s = -120.0;
  c.duration_s = 60.0;
  c.seed = 2;
  CalibratorOptions options = test::optionsFor(c);
  options.time_offset_search_min_s = -300.0;
  options.time_offset_search_max_s = 300.0;
  const CalibrationEstimate e = run(c, options);
  expectRecoveredWithinReportedUncertainty(e, c, 4.0);
}

TEST(CalibratorTest, RefusesToInitialiseAWideSearchOnPeriodicMotionAndSaysWhy) {
  // Seed 1's general motion repeats every ~12.8 s: over 40 s a +-300 s search has two peaks.
  CalibrationCase c;
  c.tau_bc_s = -120.0;
  CalibratorOptions options = test::optionsFor(c);
  options.time_offset_search_min_s = -300.0;
  options.time_offset_search_max_s = 300.0;
  const CalibrationEstimate e = run(c, options);
  EXPECT_FALSE(e.valid);
  EXPECT_NE(e.status.find("peak ambiguous"), std::string::npos) << e.status;
}

// A wheel odometry whose radius is 3 % off: every translation increment 3 % long. Estimated as a
// nuisance (the default, docs/derivations.md (D33)), the scale does not bias the lever arm and comes
// out at 1 / 1.03 (the factor that makes the increments metric); taken as metric, the lever arm
// absorbs it (the control: the test can fail).
TEST(CalibratorTest, AWrongOdometryScaleDoesNotBiasTheLeverArm) {
  const CalibrationCase c;
  MeasurementLog log = test::measurementLog(c, test::simulateCase(c));
  const Eigen::Vector3d start = log.local.front().T_ab.translation();
  for (StampedPose& p : log.local) p.T_ab = SE3(p.T_ab.rotation(), start + 1.03 * (p.T_ab.translation() - start));

  Calibrator estimated(test::optionsFor(c));
  replay(log, estimated);
  const CalibrationEstimate e = estimated.estimate();
  expectRecoveredWithinReportedUncertainty(e, c, 4.0);
  ASSERT_TRUE(e.odometry_scale.has_value());
  // Within 4 of its standard deviations, which are small (the scale is well determined here).
  EXPECT_NEAR(e.odometry_scale->at(e.odometry_scale->origin_ns), 1.0 / 1.03, 4.0 * e.odometry_scale->error_stddev);
  EXPECT_NEAR(e.odometry_scale->drift_per_min, 0.0, 4.0 * e.odometry_scale->drift_per_min_stddev);
  EXPECT_LT(e.odometry_scale->error_stddev, 1e-3);
  EXPECT_LT(e.odometry_scale->drift_per_min_stddev, 5e-3);

  CalibratorOptions metric = test::optionsFor(c);
  metric.odometry_scale = CalibratorOptions::OdometryScale::kKnown;
  Calibrator known(metric);
  replay(log, known);
  const CalibrationEstimate k = known.estimate();
  ASSERT_TRUE(k.valid) << k.status;
  EXPECT_FALSE(k.odometry_scale.has_value());
  const ParameterReport* lever = k.find(kTrans);
  ASSERT_NE(lever, nullptr);
  const Eigen::Vector3d error = translationError(k, c);
  EXPECT_GT((error.array().abs() / lever->stddev.array()).maxCoeff(), 4.0) << error.transpose();
}

TEST(CalibratorTest, RecoversLeverArmAndOffsetFromGlobalPositions) {
  CalibrationCase c;
  c.position_sensor = true;
  const CalibrationEstimate e = run(c, test::optionsFor(c));
  expectRecoveredWithinReportedUncertainty(e, c, 4.0);
  ASSERT_EQ(e.parameters.size(), 2u);  // a position sensor has no extrinsic rotation
}

// Degenerate motions: exactly the blocks that the motion cannot determine are untrusted and held at
// the prior along their unobservable directions; the rest is recovered.
struct DegenerateCase {
  MotionType motion;
  bool position_sensor;
  std::vector<CalibrationBlock> unobservable;
  // The null directions couple blocks (the helix's screw motion turns the extrinsic while shifting
  // it): the gate holds their combination at the prior, not each block's projection.
  bool coupled = false;
};

class CalibratorDegenerateTest : public ::testing::TestWithParam<DegenerateCase> {};

TEST_P(CalibratorDegenerateTest, HoldsExactlyTheUnobservableBlocksAtThePrior) {
  const DegenerateCase& d = GetParam();
  CalibrationCase c;
  c.motion = d.motion;
  c.position_sensor = d.position_sensor;
  const CalibratorOptions options = test::optionsFor(c);  // prior: identity extrinsic, zero offset
  const CalibrationEstimate e = run(c, options);
  ASSERT_TRUE(e.valid) << e.status;
  for (const ParameterReport& p : e.parameters) {
    const bool expected_unobservable = std::count(d.unobservable.begin(), d.unobservable.end(), p.block) > 0;
    SCOPED_TRACE(calibrationBlockName(p.block) + ": " + verdictName(p.verdict) + ", " +
                 output::parameterReason(p));
    if (!expected_unobservable) {
      EXPECT_EQ(p.verdict, Verdict::kObservable);
      Eigen::VectorXd error = p.block == kRot     ? Eigen::VectorXd(rotationError(e, c))
                              : p.block == kTrans ? Eigen::VectorXd(translationError(e, c))
                                                  : Eigen::VectorXd::Constant(1, e.tau_bc_s - c.tau_bc_s);
      EXPECT_LT(error.cwiseAbs().maxCoeff(), p.tolerance);
      continue;
    }
    EXPECT_EQ(p.verdict, Verdict::kUnobservable);
    EXPECT_FALSE(p.trusted);
    EXPECT_FALSE(output::parameterReason(p).empty());
    EXPECT_FALSE(output::parameterAdvice(p).empty());
    ASSERT_FALSE(p.unobservable_directions.empty());
    // Held at the prior: the estimate's component along each unobservable direction is the prior's.
    if (d.coupled) continue;
    for (const Eigen::VectorXd& n : p.unobservable_directions) {
      double held = 0.0;
      if (p.block == kRot) held = n.dot(e.T_bc.rotation().minus(options.prior_T_bc.rotation()));
      if (p.block == kTrans) held = n.dot(e.T_bc.translation() - options.prior_T_bc.translation());
      if (p.block == kTime) held = e.tau_bc_s - options.prior_tau_bc_s;
      // The pin is stiff (1/kPinWeight of the tolerance), not rigid: depending on where the solve
      // starts, rotation-only motion leaves up to ~3 % of the tolerance (0.015 deg) along the axis.
      EXPECT_LT(std::abs(held), 0.05 * p.tolerance);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    TableOne, CalibratorDegenerateTest,
    ::testing::Values(DegenerateCase{MotionType::kPlanar, false, {kTrans}},
                      DegenerateCase{MotionType::kOneAxisRotation, false, {kTrans}},
                      DegenerateCase{MotionType::kConstantRotation, false, {kTrans}},
                      DegenerateCase{MotionType::kOneAxisRotationWithoutTranslation, false,
                                     {kRot, kTrans}},
                      DegenerateCase{MotionType::kOneAxisTranslationWithoutRotation, false,
                                     {kRot, kTrans}},
                      DegenerateCase{MotionType::kConstantVelocityWithoutRotation, false,
                                     {kRot, kTrans, kTime}},
                      DegenerateCase{MotionType::kConstantAngularVelocityWithoutTranslation, false,
                                     {kRot, kTrans, kTime}},
                      DegenerateCase{MotionType::kConstantAngularAndLinearVelocity, false,
                                     {kRot, kTrans, kTime}, true},
                      DegenerateCase{MotionType::kNoMotion, false,
                                     {kRot, kTrans, kTime}},
                      DegenerateCase{MotionType::kPlanar, true, {kTrans}}),
    [](const ::testing::TestParamInfo<DegenerateCase>& param_info) {
      // GoogleTest names: letters and digits only ("planar" -> "Planar", "one-axis-rotation" -> "OneAxisRotation").
      std::string name;
      bool upper = true;
      for (const char ch : simulation::motionTypeName(param_info.param.motion)) {
        if (ch == '-') {
          upper = true;
          continue;
        }
        name += upper ? static_cast<char>(std::toupper(ch)) : ch;
        upper = false;
      }
      return name + (param_info.param.position_sensor ? "WithGlobalPosition" : "WithGlobalPose");
    });

TEST(CalibratorInputTest, RejectsAndCountsBadMeasurementsWithoutCorruptingTheEstimate) {
  const CalibrationCase c;
  const simulation::SimulatedData data = test::simulateCase(c);
  Calibrator clean(test::optionsFor(c));
  test::feed(clean, c, data);
  const CalibrationEstimate reference = clean.estimate();

  Calibrator calibrator(test::optionsFor(c));
  test::feed(calibrator, c, data);
  const Timestamp late = data.local_poses.back().t_ns;
  EXPECT_FALSE(calibrator.addLocalPose(late - 1'000'000, SE3()).accepted);  // out of order
  const Timestamp t_next = data.global_poses.back().t_c_ns + 1'000'000'000;
  const Matrix6d zero = Matrix6d::Zero();
  EXPECT_FALSE(calibrator.addGlobalPose(t_next, SE3(), &zero).accepted);
  Matrix6d indefinite = Matrix6d::Identity();
  indefinite(0, 0) = -1.0;
  EXPECT_FALSE(calibrator.addGlobalPose(t_next, SE3(), &indefinite).accepted);
  EXPECT_FALSE(calibrator.addGlobalPose(data.global_poses.front().t_c_ns, SE3()).accepted);  // out of order
  const MeasurementCounts& counts = calibrator.counts();
  EXPECT_EQ(counts.rejected_out_of_order, 2u);
  EXPECT_EQ(counts.rejected_bad_covariance, 2u);

  const CalibrationEstimate e = calibrator.estimate();
  EXPECT_TRUE(e.T_bc.isApprox(reference.T_bc, 1e-9));
  EXPECT_NEAR(e.tau_bc_s, reference.tau_bc_s, 1e-12);

  // NaN and non-unit rotations cannot even be formed into a measurement: the group types throw.
  EXPECT_THROW(SE3(SO3(), Eigen::Vector3d(std::nan(""), 0, 0)), InvalidArgument);
  EXPECT_THROW(SO3::fromQuaternion(Eigen::Quaterniond(0.9, 0.1, 0.0, 0.0)), InvalidGroupElement);
}

TEST(CalibratorInputTest, RejectsInvalidOptions) {
  CalibratorOptions o;
  o.window_keyframes = 2;
  EXPECT_THROW(Calibrator{o}, InvalidArgument);
  o = CalibratorOptions();
  o.time_offset_search_min_s = 1.0;
  o.time_offset_search_max_s = -1.0;
  EXPECT_THROW(Calibrator{o}, InvalidArgument);
  o = CalibratorOptions();
  o.global_translation_noise_m = 0.0;
  EXPECT_THROW(Calibrator{o}, InvalidArgument);
}

TEST(CalibratorInputTest, SaysWhatItWaitsFor) {
  Calibrator calibrator{CalibratorOptions()};
  const CalibrationEstimate e = calibrator.estimate();
  EXPECT_FALSE(e.valid);
  EXPECT_NE(e.status.find("waiting for data"), std::string::npos) << e.status;
}

}  // namespace
}  // namespace obscal
