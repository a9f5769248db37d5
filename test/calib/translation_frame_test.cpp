// Does the odometry's translation agree with its attitude (calib/calibrator/src/translation_frame.h,
// docs/derivations.md (D45))? A frame rotation is recovered with a standard deviation that its
// significance test can rely on; the increments' noise alone is rarely taken for a frame.
#include "translation_frame.h"

#include <random>

#include <gtest/gtest.h>

#include "obscal/core/so3.h"

namespace obscal::detail {
namespace {

// Body-frame increments of a wandering path (0.2-0.5 m per step), the odometry's turned by `R`,
// both with white noise of `sigma_m` per axis.
TranslationIncrements increments(int n, double sigma_m, const SO3& R, std::uint32_t seed = 3) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  TranslationIncrements out;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d d_global(0.4 * std::cos(0.3 * k), 0.3 * std::sin(0.2 * k) + 0.1, 0.2 * std::sin(0.5 * k));
    const Eigen::Vector3d n_global(noise(rng), noise(rng), noise(rng));
    const Eigen::Vector3d n_odometry(noise(rng), noise(rng), noise(rng));
    out.emplace_back(R.act(d_global) + sigma_m * n_odometry, d_global + sigma_m * n_global);
  }
  return out;
}

constexpr double kDegree = M_PI / 180.0;

TEST(TranslationFrameTest, AFrameErrorIsRecoveredWithItsStandardDeviation) {
  const SO3 R = SO3::Exp(Eigen::Vector3d(1.5 * kDegree, 0.0, 0.0));
  const auto d = translationFrameDisagreement(increments(40, 0.005, R));
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->angle_rad, 1.5 * kDegree, 3.0 * d->angle_sd_rad);
  EXPECT_GT(d->angle_sd_rad, 0.1 * kDegree);  // 5 mm on increments of 0.2-0.5 m
  EXPECT_LT(d->angle_sd_rad, 0.5 * kDegree);
  EXPECT_TRUE(d->significant());
  const auto exact = translationFrameDisagreement(increments(40, 0.0, R));
  ASSERT_TRUE(exact);
  EXPECT_NEAR(exact->angle_rad, 1.5 * kDegree, 1e-9);
  EXPECT_TRUE(exact->significant());
}

// The scatter of the increments' own noise is no frame: over seeds, a consistent stream is called
// significant about as often as a 3-sigma test on a 3-vector allows (P(chi_3 > 3) = 2.9 %: 6 of
// 200 expected).
TEST(TranslationFrameTest, NoiseAloneIsRarelySignificant) {
  int significant = 0;
  for (std::uint32_t seed = 1; seed <= 200; ++seed) {
    const auto d = translationFrameDisagreement(increments(20, 0.005, SO3(), seed));
    ASSERT_TRUE(d);
    if (d->significant()) ++significant;
  }
  EXPECT_LE(significant, 12) << "of 200";
}

TEST(TranslationFrameTest, TooFewOrCollinearIncrementsGiveNoAnswer) {
  EXPECT_FALSE(translationFrameRotation(increments(2, 0.005, SO3())));
  TranslationIncrements collinear;
  for (int k = 0; k < 10; ++k) collinear.emplace_back(Eigen::Vector3d(0.1 * k + 0.1, 0, 0), Eigen::Vector3d(0.1 * k + 0.1, 0, 0));
  EXPECT_FALSE(translationFrameRotation(collinear));
  EXPECT_FALSE(translationFrameDisagreement(collinear));
}

}  // namespace
}  // namespace obscal::detail
