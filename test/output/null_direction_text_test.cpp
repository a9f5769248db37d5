// The meaning and advice users read for each analytic null direction (tools/output/null_direction_text.h),
// from its kind and axes: every kind is worded, and the numbers appear as the contract says.
#include "obscal/output/null_direction_text.h"

#include <string>

#include <gtest/gtest.h>

namespace obscal {
namespace {

NullDirection direction(NullDirectionKind kind, const Eigen::Vector3d& axis, const Eigen::Vector3d& other) {
  NullDirection d;
  d.kind = kind;
  d.axis = axis;
  d.other = other;
  return d;
}

TEST(NullDirectionTextTest, EveryKindHasAMeaningAndAdvice) {
  ASSERT_FALSE(allNullDirectionKinds().empty());
  for (NullDirectionKind kind : allNullDirectionKinds()) {
    const NullDirection d = direction(kind, Eigen::Vector3d::UnitY(), Eigen::Vector3d(0.5, 0.0, 0.25));
    SCOPED_TRACE(static_cast<int>(kind));
    EXPECT_FALSE(output::nullDirectionMeaning(d).empty());
    EXPECT_FALSE(output::nullDirectionAdvice(d).empty());
  }
}

TEST(NullDirectionTextTest, NamesTheAxesItCarries) {
  // A tiny negative component prints as 0.000, never -0.000.
  const NullDirection screw = direction(NullDirectionKind::kRotationAboutScrewAxis, Eigen::Vector3d(-1e-5, 0.0, 1.0),
                                        Eigen::Vector3d(0.25, -1.5, 0.0));
  EXPECT_EQ(output::nullDirectionMeaning(screw),
            "robot pose and extrinsic rotate against each other about the screw axis through (0.250, -1.500, 0.000) "
            "along (0.000, 0.000, 1.000) (body)");
  EXPECT_EQ(output::nullDirectionAdvice(screw), "vary the turn rate relative to the speed, or rotate about a second axis");

  const NullDirection twist = direction(NullDirectionKind::kTimeOffsetAlongBodyTwist, Eigen::Vector3d(0.0, 0.0, 0.3),
                                        Eigen::Vector3d(1.0, 0.0, 0.0));
  EXPECT_EQ(output::nullDirectionMeaning(twist),
            "time offset trades against moving the extrinsic along the constant body twist (rotation about "
            "(0.000, 0.000, 0.300), translation along (1.000, 0.000, 0.000))");
  EXPECT_EQ(output::nullDirectionAdvice(twist), "change speed and turn rate");
}

TEST(NullDirectionTextTest, ImuCameraKindsNameTheAxisByIndex) {
  const NullDirection lever =
      direction(NullDirectionKind::kImuPositionAlongBodyAxis, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero());
  EXPECT_EQ(output::nullDirectionMeaning(lever),
            "IMU position and extrinsic translation shift together along body axis 2: without rotation the lever arm "
            "is not seen");
  EXPECT_EQ(output::nullDirectionAdvice(lever), "rotate, about at least two axes");
  const NullDirection attitude =
      direction(NullDirectionKind::kSceneAttitude, Eigen::Vector3d::UnitY(), Eigen::Vector3d::Zero());
  EXPECT_EQ(output::nullDirectionMeaning(attitude),
            "attitude of the scene about world axis 1: at constant attitude the accelerometer bias absorbs the gravity "
            "direction");
}

TEST(NullDirectionTextTest, ImuKindsNameTheirAxes) {
  const NullDirection lever =
      direction(NullDirectionKind::kLeverArmAtConstantRate, Eigen::Vector3d::UnitX(), Eigen::Vector3d::Zero());
  EXPECT_EQ(output::nullDirectionMeaning(lever),
            "IMU position and extrinsic translation shift together along body axis 0: at a constant rotation rate the "
            "accelerometer bias absorbs the changed centripetal acceleration");
  EXPECT_EQ(output::nullDirectionAdvice(lever), "vary the rotation rate");
  const NullDirection tilt = direction(NullDirectionKind::kGravityTiltAgainstAccelBias, Eigen::Vector3d(0.0, 1.0, -1e-5),
                                       Eigen::Vector3d::Zero());
  EXPECT_EQ(output::nullDirectionMeaning(tilt),
            "gravity direction tilted about world axis (0.000, 1.000, 0.000): without rotation the accelerometer bias "
            "absorbs it");
  EXPECT_EQ(output::nullDirectionAdvice(direction(NullDirectionKind::kOdometryWorldYaw, Eigen::Vector3d::UnitZ(),
                                                  Eigen::Vector3d::Zero())),
            "none needed");
}

}  // namespace
}  // namespace obscal
