// Noise levels from the data (noise_levels.h): synthetic streams with known white noise on the
// global sensor and a known random walk between the streams must give those levels back.
#include "obscal/calib/noise_levels.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "obscal/core/errors.h"

namespace obscal {
namespace {

struct TrueLevels {
  double walk_rotation, walk_translation, white_rotation, white_translation;
};

Eigen::Vector3d gaussian(std::mt19937& rng, double sigma) {
  if (sigma == 0.0) return Eigen::Vector3d::Zero();  // normal_distribution needs sigma > 0
  std::normal_distribution<double> n(0.0, sigma);
  return {n(rng), n(rng), n(rng)};
}

// A body turning and moving on a smooth curve, seen by odometry whose increments carry the random
// walk and by a global sensor (extrinsic T_bc) with white noise; 10 Hz for 120 s.
std::vector<NoiseSample> simulate(const TrueLevels& truth, const SE3& T_bc, std::uint32_t seed) {
  std::mt19937 rng(seed);
  const double dt = 0.1;
  std::vector<NoiseSample> samples;
  SE3 T_ob;  // odometry: the true body motion, corrupted by the walk
  SE3 previous_true;
  for (int k = 0; k < 1200; ++k) {
    const double t = k * dt;
    const Eigen::Vector3d phi(0.3 * std::sin(0.5 * t), 0.2 * std::cos(0.3 * t), 0.8 * t);
    const SE3 T_ab(SO3::Exp(phi), Eigen::Vector3d(3.0 * std::cos(0.2 * t), 2.0 * std::sin(0.3 * t), 0.5 * std::sin(t)));
    if (k > 0) {
      SE3::Tangent walk;
      walk << gaussian(rng, truth.walk_rotation * std::sqrt(dt)), gaussian(rng, truth.walk_translation * std::sqrt(dt));
      T_ob = T_ob * (previous_true.inverse() * T_ab).plus(walk);
    } else {
      T_ob = T_ab;
    }
    previous_true = T_ab;
    SE3::Tangent white;
    white << gaussian(rng, truth.white_rotation), gaussian(rng, truth.white_translation);
    const SE3 T_ac = T_ab * T_bc;
    const SE3 measured(SO3::Exp(white.head<3>()) * T_ac.rotation(), T_ac.translation() + white.tail<3>());
    samples.push_back({static_cast<Timestamp>(k) * 100'000'000, T_ob, measured, measured.translation()});
  }
  return samples;
}

// A local-level series (docs/derivations.md (D116)): a random walk of q per sqrt(s) per axis seen
// through white noise of sigma, at irregular stamps (10 Hz with a gap and jitter).
struct LocalLevelSeries {
  std::vector<double> t_s;
  std::vector<Eigen::Vector3d> e;
};

LocalLevelSeries localLevelSeries(double q, double sigma, std::size_t n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);
  LocalLevelSeries s;
  Eigen::Vector3d level(0.3, -0.1, 0.2);
  double t = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double dt = (k == n / 2 ? 2.0 : 0.1) + jitter(rng);
    if (k > 0) level += gaussian(rng, q * std::sqrt(dt));
    t += dt;
    s.t_s.push_back(t);
    s.e.push_back(level + gaussian(rng, sigma));
  }
  return s;
}

TEST(LocalLevelTest, RecoversWalkAndWhiteVariances) {
  // 2000 samples, 3 axes: the walk's variance to about 10 %, the white's to about 3 % (1 sd).
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    const LocalLevelSeries s = localLevelSeries(0.01, 0.004, 2000, seed);
    const LocalLevelFit fit = fitLocalLevel(s.t_s, s.e);
    EXPECT_NEAR(std::sqrt(fit.walk_variance_per_s), 0.01, 0.15 * 0.01) << "seed " << seed;
    EXPECT_NEAR(std::sqrt(fit.white_variance), 0.004, 0.05 * 0.004) << "seed " << seed;
    EXPECT_LE(fit.outliers, 8u) << "seed " << seed;  // 0.1 % of 2000 clean samples are beyond chi-square's 99.9 %
  }
}

// White noise alone: the walk's posterior mean is never 0 (the likelihood's maximum is, in about
// half of all series), but small against the white level over a step, and it shrinks as the data
// grow, about as 1 / n: 200 samples at 10 Hz of sigma 2 mrad gave 0.10-0.26 mrad/sqrt(s) over seeds
// 1-20, 2000 samples 0.011-0.026. A variogram's slope scattered by about 0.3 mrad/sqrt(s) on 200
// samples (D100).
TEST(LocalLevelTest, WhiteNoiseAloneGivesAWalkThatShrinksWithTheData) {
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    const LocalLevelSeries few = localLevelSeries(0.0, 0.002, 200, seed);
    const LocalLevelSeries many = localLevelSeries(0.0, 0.002, 2000, seed);
    const LocalLevelFit fit_few = fitLocalLevel(few.t_s, few.e);
    const LocalLevelFit fit_many = fitLocalLevel(many.t_s, many.e);
    EXPECT_LT(std::sqrt(fit_few.walk_variance_per_s * 0.1), 0.05 * 0.002) << "seed " << seed;
    EXPECT_LT(std::sqrt(fit_many.walk_variance_per_s), 0.25 * std::sqrt(fit_few.walk_variance_per_s)) << "seed " << seed;
    EXPECT_NEAR(std::sqrt(fit_few.white_variance), 0.002, 0.15 * 0.002) << "seed " << seed;
  }
}

// The filter's likelihood against the Gaussian density written out (docs/derivations.md (D116)):
// per axis e ~ N(m 1, sigma^2 C), C_ij = 1 + lambda (t_min(i,j) - t_0) + delta_ij, m the filter's
// start (the per-axis median of the first five samples). The fit's sigma^2 must be the dense
// profile's at the fit's lambda, and its lambda the posterior mean, under a flat prior, of the dense
// profile likelihood, integrated here on its own grid (0.02 decades, over six decades about the fit,
// and from 0 to the grid's first ratio).
double denseProfileLogLikelihood(const LocalLevelSeries& s, double lambda, double* white_variance) {
  const std::size_t n = s.e.size();
  Eigen::MatrixXd C(n, n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) C(i, j) = 1.0 + lambda * (s.t_s[std::min(i, j)] - s.t_s[0]) + (i == j ? 1.0 : 0.0);
  }
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(C);
  double quadratic = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> first;
    for (std::size_t k = 0; k < 5; ++k) first.push_back(s.e[k][axis]);
    std::nth_element(first.begin(), first.begin() + 2, first.end());
    Eigen::VectorXd r(n);
    for (std::size_t k = 0; k < n; ++k) r[static_cast<Eigen::Index>(k)] = s.e[k][axis] - first[2];
    quadratic += r.dot(ldlt.solve(r));
  }
  const double total = 3.0 * static_cast<double>(n);
  *white_variance = quadratic / total;
  return -0.5 * total * std::log(*white_variance) - 1.5 * ldlt.vectorD().array().log().sum();
}

TEST(LocalLevelTest, FilterLikelihoodIsTheGaussianDensity) {
  const LocalLevelSeries s = localLevelSeries(0.01, 0.004, 150, 11);
  const LocalLevelFit fit = fitLocalLevel(s.t_s, s.e);
  ASSERT_EQ(fit.outliers, 0u);
  ASSERT_GT(fit.walk_variance_per_s, 0.0);
  const double lambda = fit.walk_variance_per_s / fit.white_variance;
  double dense_white = 0.0;
  denseProfileLogLikelihood(s, lambda, &dense_white);
  EXPECT_NEAR(dense_white, fit.white_variance, 1e-9 * fit.white_variance);
  double unused = 0.0;
  std::vector<double> ratios, log_likelihoods;
  for (int i = -150; i <= 150; ++i) {
    ratios.push_back(lambda * std::pow(10.0, 0.02 * i));
    log_likelihoods.push_back(denseProfileLogLikelihood(s, ratios.back(), &unused));
  }
  const double at_zero = denseProfileLogLikelihood(s, 0.0, &unused);
  const double peak = std::max(at_zero, *std::max_element(log_likelihoods.begin(), log_likelihoods.end()));
  double numerator = 0.0, denominator = 0.0;
  for (std::size_t i = 1; i < ratios.size(); ++i) {  // trapezoids in lambda itself
    const double d = ratios[i] - ratios[i - 1];
    const double l1 = std::exp(log_likelihoods[i] - peak), l0 = std::exp(log_likelihoods[i - 1] - peak);
    numerator += 0.5 * (ratios[i] * l1 + ratios[i - 1] * l0) * d;
    denominator += 0.5 * (l1 + l0) * d;
  }
  const double l_zero = std::exp(at_zero - peak), l_first = std::exp(log_likelihoods.front() - peak);
  numerator += 0.5 * ratios.front() * l_first * ratios.front();
  denominator += 0.5 * (l_zero + l_first) * ratios.front();
  // The likelihood is negligible at the grid's far end (the sum's last terms).
  EXPECT_LT(log_likelihoods.back(), peak - 20.0);
  EXPECT_NEAR(lambda, numerator / denominator, 1e-3 * lambda);  // two quadratures: 6 digits agree here
}

TEST(LocalLevelTest, OutliersAreLeftOut) {
  LocalLevelSeries s = localLevelSeries(0.01, 0.004, 1000, 5);
  for (std::size_t k = 0; k < s.e.size(); k += 25) s.e[k].x() += 0.5;  // 4 %, 125 sigma
  const LocalLevelFit fit = fitLocalLevel(s.t_s, s.e);
  EXPECT_GE(fit.outliers, 40u);
  EXPECT_LE(fit.outliers, 44u);  // and the clean samples' 0.1 % tail
  EXPECT_NEAR(std::sqrt(fit.walk_variance_per_s), 0.01, 0.2 * 0.01);
  EXPECT_NEAR(std::sqrt(fit.white_variance), 0.004, 0.1 * 0.004);
}

TEST(LocalLevelTest, InvalidInputIsRefused) {
  EXPECT_THROW(fitLocalLevel({0.0, 0.1}, {Eigen::Vector3d::Zero()}), InvalidArgument);
  EXPECT_THROW(fitLocalLevel({0.0}, {Eigen::Vector3d::Zero()}), InvalidArgument);
  EXPECT_THROW(fitLocalLevel({0.0, 0.0}, {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}), InvalidArgument);
  EXPECT_THROW(fitLocalLevel({0.0, 0.1}, {Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(NAN)}), InvalidArgument);
}

class NoiseLevelsRecoveryTest : public ::testing::TestWithParam<TrueLevels> {};

TEST_P(NoiseLevelsRecoveryTest, RecoversTheSimulatedLevels) {
  const TrueLevels truth = GetParam();
  const SE3 T_bc(SO3::Exp(Eigen::Vector3d(0.1, -0.2, 0.3)), Eigen::Vector3d(0.05, -0.02, 0.1));
  const NoiseLevels levels = estimatePoseNoiseLevels(simulate(truth, T_bc, 42), T_bc, SE3());
  // 1200 samples: each level within 25 % (all four came out within 7 % here). The walk turns the
  // path about the body (each increment's noise in its own frame): the translation series about
  // the body takes the smoothed rotation walk's turn out (D117).
  EXPECT_NEAR(levels.local_rotation_rad_per_sqrt_s, truth.walk_rotation, 0.25 * truth.walk_rotation);
  EXPECT_NEAR(levels.global_rotation_rad, truth.white_rotation, 0.25 * truth.white_rotation);
  EXPECT_NEAR(levels.local_translation_m_per_sqrt_s, truth.walk_translation, 0.25 * truth.walk_translation);
  EXPECT_NEAR(levels.global_translation_m, truth.white_translation, 0.25 * truth.white_translation);
  EXPECT_FALSE(levels.world_drift_centre_a.has_value());
}

INSTANTIATE_TEST_SUITE_P(Levels, NoiseLevelsRecoveryTest,
                         ::testing::Values(TrueLevels{0.01, 0.02, 0.002, 0.005},   // VIO-like drift
                                           TrueLevels{0.002, 0.005, 0.004, 0.01}));  // mostly white

// White noise on the global poses and no walk at all (docs/derivations.md (D100), (D116)): the global
// rotation noise must not be read as a walk, nor turn the positions (up to 3 m from the world's
// origin here) into one. Over seeds 1-20 the fits (posterior means, never 0) gave 0.019-0.038
// mrad/sqrt(s) and 0.048-0.15 mm/sqrt(s), 0.3-1 % of the white levels over a step (the variogram of
// sessions 9-13: up to 0.27 mrad/sqrt(s) and 0.59 mm/sqrt(s)).
TEST(NoiseLevelsTest, WhiteNoiseAloneGivesATinyWalk) {
  const TrueLevels truth{0.0, 0.0, 0.002, 0.005};
  const SE3 T_bc(SO3::Exp(Eigen::Vector3d(0.1, -0.2, 0.3)), Eigen::Vector3d(0.05, -0.02, 0.1));
  const NoiseLevels levels = estimatePoseNoiseLevels(simulate(truth, T_bc, 42), T_bc, SE3());
  EXPECT_LT(levels.local_rotation_rad_per_sqrt_s, 1e-4);
  EXPECT_LT(levels.local_translation_m_per_sqrt_s, 3e-4);
  EXPECT_NEAR(levels.global_rotation_rad, truth.white_rotation, 0.1 * truth.white_rotation);
  EXPECT_NEAR(levels.global_translation_m, truth.white_translation, 0.1 * truth.white_translation);
}

TEST(NoiseLevelsTest, OutliersDoNotInflateTheLevels) {
  const TrueLevels truth{0.01, 0.02, 0.002, 0.005};
  std::vector<NoiseSample> samples = simulate(truth, SE3(), 7);
  for (std::size_t k = 0; k < samples.size(); k += 20) {  // 5 % gross outliers: 20 deg, 1 m
    samples[k].T_ac = SE3(SO3::Exp(Eigen::Vector3d(0.35, 0.0, 0.0)) * samples[k].T_ac.rotation(),
                          samples[k].T_ac.translation() + Eigen::Vector3d(1.0, 0.0, 0.0));
  }
  const NoiseLevels levels = estimatePoseNoiseLevels(samples, SE3(), SE3());
  EXPECT_LT(levels.global_rotation_rad, 1.5 * truth.white_rotation);
  EXPECT_LT(levels.local_rotation_rad_per_sqrt_s, 1.5 * truth.walk_rotation);
}

// The same body seen by exact odometry (T_ao = I) and by a global sensor whose world turns and
// shifts as a random walk about the fixed point `centre`: x -> R_k (x - c) + c + w_k (D117).
std::vector<NoiseSample> simulateWorldDrift(const TrueLevels& truth, const Eigen::Vector3d& centre, const SE3& T_bc,
                                            std::uint32_t seed) {
  std::mt19937 rng(seed);
  const double dt = 0.1;
  std::vector<NoiseSample> samples;
  SO3 R;
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
  for (int k = 0; k < 1200; ++k) {
    const double t = k * dt;
    const Eigen::Vector3d phi(0.3 * std::sin(0.5 * t), 0.2 * std::cos(0.3 * t), 0.8 * t);
    const SE3 T_ab(SO3::Exp(phi), Eigen::Vector3d(3.0 * std::cos(0.2 * t), 2.0 * std::sin(0.3 * t), 0.5 * std::sin(t)));
    if (k > 0) {
      R = SO3::Exp(gaussian(rng, truth.walk_rotation * std::sqrt(dt))) * R;
      w += gaussian(rng, truth.walk_translation * std::sqrt(dt));
    }
    const SE3 T_ac = SE3(R, centre - R.act(centre) + w) * T_ab * T_bc;
    SE3::Tangent white;
    white << gaussian(rng, truth.white_rotation), gaussian(rng, truth.white_translation);
    const SE3 measured(SO3::Exp(white.head<3>()) * T_ac.rotation(), T_ac.translation() + white.tail<3>());
    samples.push_back({static_cast<Timestamp>(k) * 100'000'000, T_ab, measured, measured.translation()});
  }
  return samples;
}

// A drifting world alignment: the walk turns about its fixed point, which the fit places, and the
// translation walk is the world's own shift, without the turn's dphi x (r - c).
TEST(NoiseLevelsTest, WorldAlignmentDriftIsFoundAboutItsPoint) {
  const TrueLevels truth{0.002, 0.002, 0.002, 0.005};
  const SE3 T_bc(SO3::Exp(Eigen::Vector3d(0.1, -0.2, 0.3)), Eigen::Vector3d(0.05, -0.02, 0.1));
  const Eigen::Vector3d centre(1.5, 1.0, 0.0);  // 1.8 m from the path's centroid
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    const NoiseLevels levels = estimatePoseNoiseLevels(simulateWorldDrift(truth, centre, T_bc, seed), T_bc, SE3());
    ASSERT_TRUE(levels.world_drift_centre_a.has_value()) << "seed " << seed;
    const DriftCentre& found = *levels.world_drift_centre_a;
    EXPECT_LT((found.position - centre).norm(), 0.4) << "seed " << seed << ": " << found.position.transpose();
    // Its reported covariance covers the error (chi-square(3) 99.9 %).
    EXPECT_LT((found.position - centre).dot(found.covariance.ldlt().solve(found.position - centre)), 16.27)
        << "seed " << seed;
    EXPECT_NEAR(levels.local_rotation_rad_per_sqrt_s, truth.walk_rotation, 0.25 * truth.walk_rotation);
    // High by the smoothed rotation walk's error turning the lever (about 1 mrad x 3 m, slowly
    // varying): 2.6-2.7 mm/sqrt(s) here, never the 4-6 of the turn itself.
    EXPECT_GT(levels.local_translation_m_per_sqrt_s, 0.8 * truth.walk_translation);
    EXPECT_LT(levels.local_translation_m_per_sqrt_s, 1.5 * truth.walk_translation);
    EXPECT_NEAR(levels.global_translation_m, truth.white_translation, 0.15 * truth.white_translation);
  }
}

// An odometry that drifts (VIO-like: each increment's noise in its own frame) stays about the body.
TEST(NoiseLevelsTest, OdometryDriftStaysAboutTheBody) {
  const TrueLevels truth{0.01, 0.02, 0.002, 0.005};
  const SE3 T_bc(SO3::Exp(Eigen::Vector3d(0.1, -0.2, 0.3)), Eigen::Vector3d(0.05, -0.02, 0.1));
  int about_body = 0;
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    const NoiseLevels levels = estimatePoseNoiseLevels(simulate(truth, T_bc, seed), T_bc, SE3());
    if (!levels.world_drift_centre_a) ++about_body;
  }
  EXPECT_GE(about_body, 19);
}

// A position sensor (GPS): the world-frame discrepancy of the measured positions (D116). The
// odometry's translation walk and the position noise come back; the rotation levels pass through.
TEST(NoiseLevelsTest, PositionSensorLevelsAreRecovered) {
  const SE3 T_bc(SO3::Identity(), Eigen::Vector3d(0.05, -0.02, 0.3));
  const NoiseLevels given{0.001, 0.002, 0.002, 0.005, 0.0};
  for (const TrueLevels& truth : {TrueLevels{0.0, 0.02, 0.0, 0.01}, TrueLevels{0.0, 0.0, 0.0, 0.01}}) {
    const NoiseLevels levels = estimatePositionNoiseLevels(simulate(truth, T_bc, 3), SE3(), T_bc.translation(), given);
    EXPECT_EQ(levels.local_rotation_rad_per_sqrt_s, given.local_rotation_rad_per_sqrt_s);
    EXPECT_EQ(levels.global_rotation_rad, given.global_rotation_rad);
    EXPECT_NEAR(levels.global_translation_m, truth.white_translation, 0.1 * truth.white_translation);
    if (truth.walk_translation > 0.0) {
      EXPECT_NEAR(levels.local_translation_m_per_sqrt_s, truth.walk_translation, 0.2 * truth.walk_translation);
    } else {
      // 10 mm of white noise at 10 Hz for 120 s: a walk of 0.12 mm/sqrt(s), 0.4 % of the white
      // level over a step (the variogram read 0.23 mm/sqrt(s)).
      EXPECT_LT(levels.local_translation_m_per_sqrt_s, 2e-4);
    }
  }
}

TEST(NoiseLevelsTest, TooFewSamplesAreRefused) {
  std::vector<NoiseSample> samples(kMinimumNoiseSamples - 1);
  for (std::size_t k = 0; k < samples.size(); ++k) samples[k].t_ns = static_cast<Timestamp>(k);
  EXPECT_THROW(estimatePoseNoiseLevels(samples, SE3(), SE3()), InvalidArgument);
}

}  // namespace
}  // namespace obscal
