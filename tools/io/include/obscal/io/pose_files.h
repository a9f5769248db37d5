// Readers for trajectory files: TUM, EuRoC CSV and hand-eye CSV poses; EuRoC/TUM-like positions.
//
// Formats (one sample per line; lines starting with '#' and blank lines are skipped):
//   TUM         `t x y z qx qy qz qw`, whitespace separated, t in seconds.
//   EuRoC CSV   `t[ns], px, py, pz, qw, qx, qy, qz, ...` (further columns ignored), t in integer
//               nanoseconds (E-notation accepted and converted exactly).
//   hand-eye    `t,x,y,z,qx,qy,qz,qw`, t in seconds.
//   positions   EuRoC-style `t[ns], x, y, z` or whitespace `t x y z` (t in seconds).
// Detection (format kAuto) looks at the first data line and the header: comma separated with an
// integer-nanosecond stamp (or a header naming "[ns]" / q_..._w columns) -> EuRoC; comma separated
// with 8 or more fields and a stamp in seconds -> hand-eye; whitespace with 8 or more -> TUM.
// Columns beyond those a format uses are ignored, with a note in ReadReport::notes (TUM, hand-eye,
// positions; EuRoC files carry further columns by design).
//
// Contract
//   Timestamps are converted exactly to int64 nanoseconds (obscal/io/decimal.h). Quaternions are
//   Hamilton; a quaternion whose norm is within kQuaternionNormTolerance of 1 is normalised (files
//   often carry 4-6 digits), beyond that the line is invalid.
//   An invalid line (wrong field count, unparsable or non-finite number, a coordinate beyond
//   kMaxCoordinateM, a stamp outside +-4.3e9 s (core/time.h), non-unit quaternion) throws
//   InputError naming the file and line, unless ReadOptions::skip_invalid_lines, in which case it is
//   counted and skipped (the first few are kept in ReadReport::issues); if no valid sample remains,
//   or more than ReadOptions::max_invalid_fraction of the lines are invalid, it throws anyway.
//   Samples are returned sorted by stamp; out-of-order samples are sorted and counted. A stamp that
//   repeats with the same value is dropped (keeping the first) and counted; one that repeats with
//   a different value is an invalid line naming both lines (a conflicting duplicate). A stamp more
//   than a day away from the largest group of stamps is an invalid line too (a stray stamp). If more
//   than ReadOptions::max_disorder_fraction of the samples are out of order it throws: such a file
//   is more likely the wrong column than merely late samples.
//   A missing or unreadable file, or an empty one, throws InputError naming it.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "obscal/core/trajectory.h"
#include "obscal/io/input_error.h"

namespace obscal::io {

enum class PoseFileFormat { kAuto, kTum, kEurocCsv, kHandEyeCsv };
enum class PositionFileFormat { kAuto, kEurocCsv, kWhitespace };

constexpr double kQuaternionNormTolerance = 1e-3;
// A coordinate beyond 1e8 m (a quarter of the way to the moon) is a corrupted line, not a pose:
// such a line is invalid like a NaN (a value like -1.2e306 would overflow the solver).
constexpr double kMaxCoordinateM = 1e8;

struct ReadOptions {
  bool skip_invalid_lines = false;
  double max_invalid_fraction = 0.05;
  double max_disorder_fraction = 0.25;
};

struct ReadIssue {
  std::size_t line = 0;
  std::string message;
};

struct ReadReport {
  std::string source;
  std::string format;               // the format read ("tum", "euroc", "hand-eye", ...)
  std::size_t data_lines = 0;       // non-comment, non-blank lines
  std::size_t accepted = 0;         // samples returned
  std::size_t invalid_lines = 0;    // skipped (only with skip_invalid_lines)
  std::size_t out_of_order = 0;     // samples that arrived after a later stamp (then sorted)
  std::size_t duplicate_stamps = 0; // repeated with the same value: dropped
  std::size_t conflicting_duplicates = 0;  // repeated with another value: skipped (among invalid_lines),
                                           // not counted towards max_invalid_fraction
  std::vector<ReadIssue> issues;    // the first kMaxIssues invalid lines
  std::vector<std::string> notes;   // what was accepted but worth knowing (extra columns ignored)
  static constexpr std::size_t kMaxIssues = 10;
};

// StampedPosition is obscal::StampedPosition (core/trajectory.h).
PoseFileFormat detectPoseFileFormat(const std::string& path);
const char* toString(PoseFileFormat format);
// "auto", "tum", "euroc", "hand-eye"; throws InvalidArgument for anything else.
PoseFileFormat parsePoseFileFormat(const std::string& name);

std::vector<StampedPose> readPoseFile(const std::string& path, PoseFileFormat format = PoseFileFormat::kAuto,
                                      const ReadOptions& options = {}, ReadReport* report = nullptr);

std::vector<StampedPosition> readPositionFile(const std::string& path,
                                              PositionFileFormat format = PositionFileFormat::kAuto,
                                              const ReadOptions& options = {}, ReadReport* report = nullptr);

}  // namespace obscal::io
