// The target geometry against hand-computed Kalibr coordinates, and the errors naming the field.
#include "obscal/models/calibration_target.h"

#include <gtest/gtest.h>

#include "obscal/core/errors.h"

namespace obscal {
namespace {

AprilGridParameters smallGrid() { return {3, 2, 0.088, 0.3}; }  // EuRoC-like tags, 3 columns x 2 rows

TEST(CalibrationTargetTest, AprilGridCornersAreKalibrsPoints) {
  const CalibrationTarget grid = CalibrationTarget::aprilGrid(smallGrid());
  ASSERT_EQ(grid.cornerCount(), 4 * 6);
  EXPECT_EQ(grid.gridRows(), 4);
  EXPECT_EQ(grid.gridCols(), 6);
  // Corner (r, c) = (3, 5): x = 2 * 1.3 * 0.088 + 0.088, y = 1 * 1.3 * 0.088 + 0.088.
  EXPECT_TRUE(grid.corner(3 * 6 + 5).isApprox(Eigen::Vector3d(0.3168, 0.2024, 0.0), 1e-12));
  EXPECT_TRUE(grid.corner(0).isZero(0.0));
  EXPECT_THROW(grid.corner(24), OutOfRange);
}

TEST(CalibrationTargetTest, EachTagOwnsASquareOfItsSideCounterClockwise) {
  const CalibrationTarget grid = CalibrationTarget::aprilGrid(smallGrid());
  ASSERT_EQ(grid.tagCount(), 6);
  for (int k = 0; k < grid.tagCount(); ++k) {
    const std::array<int, 4> ids = grid.aprilTagCorners(k);
    const Eigen::Vector3d& bl = grid.corner(ids[0]);
    EXPECT_TRUE((grid.corner(ids[1]) - bl).isApprox(Eigen::Vector3d(0.088, 0, 0), 1e-12)) << k;
    EXPECT_TRUE((grid.corner(ids[2]) - bl).isApprox(Eigen::Vector3d(0.088, 0.088, 0), 1e-12)) << k;
    EXPECT_TRUE((grid.corner(ids[3]) - bl).isApprox(Eigen::Vector3d(0, 0.088, 0), 1e-12)) << k;
    // Tag k sits at row k / tagCols, column k % tagCols of the tag grid.
    EXPECT_NEAR(bl.x(), (k % 3) * 1.3 * 0.088, 1e-12) << k;
    EXPECT_NEAR(bl.y(), (k / 3) * 1.3 * 0.088, 1e-12) << k;
  }
  EXPECT_THROW(grid.aprilTagCorners(6), OutOfRange);
}

TEST(CalibrationTargetTest, CheckerboardRunsAlongColumnsThenRows) {
  const CalibrationTarget board = CalibrationTarget::checkerboard({7, 5, 0.04, 0.03});
  ASSERT_EQ(board.cornerCount(), 35);
  EXPECT_TRUE(board.corner(1).isApprox(Eigen::Vector3d(0.03, 0.0, 0.0), 1e-12));
  EXPECT_TRUE(board.corner(7).isApprox(Eigen::Vector3d(0.0, 0.04, 0.0), 1e-12));
  EXPECT_TRUE(board.corner(34).isApprox(Eigen::Vector3d(0.18, 0.16, 0.0), 1e-12));
  EXPECT_THROW(board.tagCount(), InvalidArgument);
}

TEST(CalibrationTargetTest, InvalidGeometryNamesTheKalibrKey) {
  auto messageOf = [](auto make) {
    try {
      make();
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_NE(messageOf([] { CalibrationTarget::aprilGrid({0, 2, 0.1, 0.3}); }).find("tagCols"), std::string::npos);
  EXPECT_NE(messageOf([] { CalibrationTarget::aprilGrid({2, 2, -0.1, 0.3}); }).find("tagSize"), std::string::npos);
  EXPECT_NE(messageOf([] { CalibrationTarget::aprilGrid({2, 2, 0.1, std::nan("")}); }).find("tagSpacing"),
            std::string::npos);
  EXPECT_NE(messageOf([] { CalibrationTarget::checkerboard({1, 5, 0.04, 0.03}); }).find("targetCols"),
            std::string::npos);
  EXPECT_NE(messageOf([] { CalibrationTarget::checkerboard({6, 5, 0.0, 0.03}); }).find("rowSpacingMeters"),
            std::string::npos);
}

}  // namespace
}  // namespace obscal
