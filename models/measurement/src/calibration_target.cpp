#include "obscal/models/calibration_target.h"

#include <cmath>
#include <string>

#include "obscal/core/errors.h"

namespace obscal {
namespace {

void requireCount(int value, int minimum, const char* field) {
  if (value < minimum) {
    throw InvalidArgument(std::string("calibration target: ") + field + " = " + std::to_string(value) +
                          ", must be at least " + std::to_string(minimum));
  }
}

void requireLength(double value, bool may_be_zero, const char* field) {
  if (!std::isfinite(value) || value < 0.0 || (!may_be_zero && value == 0.0)) {
    throw InvalidArgument(std::string("calibration target: ") + field + " = " + std::to_string(value) +
                          (may_be_zero ? ", must be finite and not negative" : ", must be finite and positive"));
  }
}

}  // namespace

const char* kalibrName(TargetKind kind) { return kind == TargetKind::kAprilGrid ? "aprilgrid" : "checkerboard"; }

CalibrationTarget CalibrationTarget::aprilGrid(const AprilGridParameters& p) {
  requireCount(p.tag_cols, 1, "tagCols");
  requireCount(p.tag_rows, 1, "tagRows");
  requireLength(p.tag_size_m, false, "tagSize");
  requireLength(p.tag_spacing, true, "tagSpacing");
  CalibrationTarget target;
  target.kind_ = TargetKind::kAprilGrid;
  target.april_ = p;
  target.grid_rows_ = 2 * p.tag_rows;
  target.grid_cols_ = 2 * p.tag_cols;
  const double pitch = (1.0 + p.tag_spacing) * p.tag_size_m;  // from one tag's corner to the next tag's
  auto coordinate = [&](int index) { return (index / 2) * pitch + (index % 2) * p.tag_size_m; };
  for (int r = 0; r < target.grid_rows_; ++r) {
    for (int c = 0; c < target.grid_cols_; ++c) target.points_t_.emplace_back(coordinate(c), coordinate(r), 0.0);
  }
  return target;
}

CalibrationTarget CalibrationTarget::checkerboard(const CheckerboardParameters& p) {
  requireCount(p.corner_cols, 2, "targetCols");
  requireCount(p.corner_rows, 2, "targetRows");
  requireLength(p.row_spacing_m, false, "rowSpacingMeters");
  requireLength(p.col_spacing_m, false, "colSpacingMeters");
  CalibrationTarget target;
  target.kind_ = TargetKind::kCheckerboard;
  target.checker_ = p;
  target.grid_rows_ = p.corner_rows;
  target.grid_cols_ = p.corner_cols;
  for (int r = 0; r < p.corner_rows; ++r) {
    for (int c = 0; c < p.corner_cols; ++c) target.points_t_.emplace_back(c * p.col_spacing_m, r * p.row_spacing_m, 0.0);
  }
  return target;
}

const Eigen::Vector3d& CalibrationTarget::corner(int id) const {
  if (id < 0 || id >= cornerCount()) {
    throw OutOfRange("calibration target: corner id " + std::to_string(id) + " outside [0, " +
                     std::to_string(cornerCount()) + ")");
  }
  return points_t_[static_cast<std::size_t>(id)];
}

int CalibrationTarget::tagCount() const {
  if (kind_ != TargetKind::kAprilGrid) throw InvalidArgument("calibration target: a checkerboard has no tags");
  return april_.tag_cols * april_.tag_rows;
}

std::array<int, 4> CalibrationTarget::aprilTagCorners(int tag_id) const {
  if (tag_id < 0 || tag_id >= tagCount()) {
    throw OutOfRange("calibration target: tag id " + std::to_string(tag_id) + " outside [0, " +
                     std::to_string(tagCount()) + ")");
  }
  const int b = (tag_id / april_.tag_cols) * 4 * april_.tag_cols + (tag_id % april_.tag_cols) * 2;
  return {b, b + 1, b + grid_cols_ + 1, b + grid_cols_};
}

}  // namespace obscal
