// The printed face of a calibration target, as Kalibr's kalibr_create_target_pdf prints it: the
// reflectance at a point of the target plane, in the target frame t of calibration_target.h.
//
// Contract
//   reflectance(x, y) is 0 (black ink), 1 (white paper) or kOffTarget (beyond the paper), for any
//   finite (x, y) in metres. The printed face is the side the target's z axis points out of: seen
//   from there, x runs to the right and y up, as on Kalibr's PDF page (y up), and the tags read
//   upright, so that a detector returns each tag's corners in the order aprilTagCorners() lists.
//   (From the other side the tags would be mirrored and no detector would decode them.)
//   The constructor throws InvalidArgument for an AprilGrid of more tags than tag36h11 has codes
//   (587), or a negative or non-finite paper margin.
//
// AprilGrid (Kalibr's generateAprilTag, borderBits = 2): tag k, of side T = tagSize, is a black
//   square of 10 x 10 bits of side T / 10 whose outer two rings are black and whose inner 6 x 6 bits
//   are tag36h11 code k, drawn as libapriltag's apriltag_to_image draws it (its row 0 at the top,
//   i.e. at the largest y). Its bottom-left corner is corner aprilTagCorners(k)[0]. In the gaps of
//   width tagSpacing * T between tags, a black square of that side sits diagonally at every corner of
//   every tag (Kalibr's symmCorners), so that each tag corner is a checkerboard-like X junction for
//   sub-pixel refinement; the rest of the gaps is white.
// Checkerboard (Kalibr's generateCheckerboard): (targetCols + 1) x (targetRows + 1) squares of
//   colSpacingMeters x rowSpacingMeters; square (i, j), i along x, j along y, covers
//   x in [(i - 1) colSpacing, i colSpacing), y likewise, and is black iff i + j is even, so the outer
//   square beyond corner 0 is black; its inner corners are the target's corners.
// Paper: the pattern is surrounded by white paper paper_margin_m wide (default: one tagSize for an
//   AprilGrid, one square for a checkerboard, the quiet zone OpenCV's checkerboard detector wants).
//
// Memory layout: the target's parameters and, for an AprilGrid, 36 bits per tag.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "obscal/models/calibration_target.h"

namespace obscal {
namespace simulation {

class TargetTexture {
 public:
  static constexpr float kOffTarget = -1.0f;
  // tag36h11's code count: the most tags an AprilGrid can have.
  static constexpr int kTag36h11Codes = 587;

  // paper_margin_m: std::nullopt for the default above.
  explicit TargetTexture(const CalibrationTarget& target, std::optional<double> paper_margin_m = std::nullopt);

  // 0 black, 1 white, kOffTarget beyond the paper.
  float reflectance(double x, double y) const;

  // The printed area (pattern and paper) in the target frame: [min_x, max_x) x [min_y, max_y).
  double minX() const { return min_x_; }
  double maxX() const { return max_x_; }
  double minY() const { return min_y_; }
  double maxY() const { return max_y_; }

 private:
  float aprilGridReflectance(double x, double y) const;
  float checkerboardReflectance(double x, double y) const;

  CalibrationTarget target_;
  double min_x_ = 0.0, max_x_ = 0.0, min_y_ = 0.0, max_y_ = 0.0;
  // AprilGrid: tag k's 6 x 6 code bits, row-major from the top row as printed; true = white.
  std::vector<std::array<bool, 36>> tag_bits_;
};

}  // namespace simulation
}  // namespace obscal
