// A planar calibration target of known geometry: Kalibr's AprilGrid and checkerboard.
//
// Contract
//   A CalibrationTarget always holds a valid geometry: counts >= 1 (checkerboard: >= 2 corners per
//   row and column), finite positive sizes; the factory functions throw InvalidArgument naming the
//   offending field (Kalibr's key names: tagCols, tagRows, tagSize, tagSpacing, targetCols,
//   targetRows, rowSpacingMeters, colSpacingMeters) otherwise.
//
// Target frame t (Kalibr's): origin at the grid's first corner, x along the columns, y along the
// rows, z = x cross y out of the printed face (points lie in z = 0): seen from the front, x runs to
// the right and y up, as on Kalibr's PDF page, and the tags read upright (a mirrored tag decodes to
// nothing), so a camera that sees the print sits at z > 0 in t. Corner ids are Kalibr's
// point indices, so a detection list and a Kalibr report name the same corners.
//   AprilGrid (tag36h11), tagCols x tagRows tags of side tagSize (m), gaps tagSpacing * tagSize:
//     a grid of 2 tagRows x 2 tagCols corners; corner (r, c) has id r * 2 tagCols + c and sits at
//       x = floor(c / 2) (1 + tagSpacing) tagSize + (c mod 2) tagSize, y likewise with r.
//     Tag k (row floor(k / tagCols), column k mod tagCols) owns the four corners
//       aprilTagCorners(k) = {bl, br, tr, tl} = {b, b + 1, b + 2 tagCols + 1, b + 2 tagCols},
//       b = floor(k / tagCols) 4 tagCols + (k mod tagCols) 2,
//     in the tag's own counter-clockwise order seen from the front (bottom-left first, x then y).
//   Checkerboard, targetCols x targetRows inner corners: corner (r, c) has id r * targetCols + c at
//     x = c colSpacingMeters, y = r rowSpacingMeters.
//
// Memory layout: the kind, the Kalibr parameters, and the corner positions (std::vector, id order).
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace obscal {

enum class TargetKind { kAprilGrid, kCheckerboard };

// Kalibr's target_type names: "aprilgrid", "checkerboard".
const char* kalibrName(TargetKind kind);

struct AprilGridParameters {
  int tag_cols = 0;
  int tag_rows = 0;
  double tag_size_m = 0.0;
  double tag_spacing = 0.0;  // gap between tags as a fraction of tag_size_m (Kalibr's tagSpacing)
};

struct CheckerboardParameters {
  int corner_cols = 0;  // inner corners per row (Kalibr's targetCols)
  int corner_rows = 0;  // inner corners per column (targetRows)
  double row_spacing_m = 0.0;
  double col_spacing_m = 0.0;
};

class CalibrationTarget {
 public:
  static CalibrationTarget aprilGrid(const AprilGridParameters& parameters);
  static CalibrationTarget checkerboard(const CheckerboardParameters& parameters);

  TargetKind kind() const { return kind_; }
  const AprilGridParameters& aprilGridParameters() const { return april_; }
  const CheckerboardParameters& checkerboardParameters() const { return checker_; }

  int cornerCount() const { return static_cast<int>(points_t_.size()); }
  // The corner with id `id` in the target frame (z = 0). Throws OutOfRange for an unknown id.
  const Eigen::Vector3d& corner(int id) const;
  const std::vector<Eigen::Vector3d>& corners() const { return points_t_; }
  // Grid size in corners: AprilGrid 2 tagRows x 2 tagCols, checkerboard targetRows x targetCols.
  int gridRows() const { return grid_rows_; }
  int gridCols() const { return grid_cols_; }

  // AprilGrid only: the number of tags and tag k's corner ids {bl, br, tr, tl}. Throws
  // InvalidArgument for a checkerboard, OutOfRange for k outside [0, tagCount()).
  int tagCount() const;
  std::array<int, 4> aprilTagCorners(int tag_id) const;

 private:
  CalibrationTarget() = default;

  TargetKind kind_ = TargetKind::kAprilGrid;
  AprilGridParameters april_;
  CheckerboardParameters checker_;
  int grid_rows_ = 0;
  int grid_cols_ = 0;
  std::vector<Eigen::Vector3d> points_t_;
};

}  // namespace obscal
