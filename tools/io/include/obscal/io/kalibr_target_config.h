// Reader and writer of Kalibr's calibration target file (target.yaml, `kalibr_calibrate_* --target`).
//
// Layouts (YAML; an OpenCV-style "%YAML:1.0" first line is accepted), Kalibr's keys:
//   target_type: 'aprilgrid'     tagCols, tagRows (tags, integers), tagSize (edge of a tag, m),
//                                tagSpacing (gap between tags / tagSize); optional codeOffset, which
//                                must be 0 (the tag ids of the grid are 0 .. tagCols tagRows - 1)
//   target_type: 'checkerboard'  targetCols, targetRows (inner corners, integers),
//                                rowSpacingMeters, colSpacingMeters (square size, m)
//   Kalibr's third type, 'circlegrid', is refused as not supported; further keys are ignored.
//
// Contract: counts are plain integers ("6", not "6.0") with tagCols tagRows <= kMaxAprilGridTags
// (the tag36h11 family has 587 codes, so a larger grid cannot have distinct ids) and targetCols,
// targetRows in [2, kMaxCheckerboardCorners]; lengths are plain decimal scalars, finite and > 0
// (tagSpacing >= 0). Any violation, a file that is missing, unreadable, a directory, not YAML or
// not a map, or a target_type that is not one of the accepted names throws InputError naming the
// file, the line (from 1, where YAML gives one) and the key at fault. Never any other exception.
//
// writeKalibrTargetConfig writes the target in the same layout (Kalibr's key order, codeOffset 0),
// every length as the shortest decimal that reads back to the same double, atomically
// (atomic_file.h: the file is complete or absent); the reader gives back exactly the same numbers.
// Throws obscal::Error if the file cannot be written.
#pragma once

#include <string>

#include "obscal/models/calibration_target.h"

namespace obscal::io {

constexpr int kMaxAprilGridTags = 587;          // tag36h11 codes
constexpr int kMaxCheckerboardCorners = 1000;   // per row or column: far beyond any printed board

CalibrationTarget readKalibrTargetConfig(const std::string& path);
// The same from text already read; `source` names it in errors.
CalibrationTarget parseKalibrTargetConfig(const std::string& text, const std::string& source);

// The file's text for `target`, and the atomic writer of it.
std::string kalibrTargetConfigText(const CalibrationTarget& target);
void writeKalibrTargetConfig(const std::string& path, const CalibrationTarget& target);

}  // namespace obscal::io
