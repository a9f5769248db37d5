#include "obscal/io/pose_files.h"

#include <cmath>
#include <optional>

#include "obscal/io/decimal.h"
#include "obscal/io/printable_text.h"
#include "obscal/io/text_table.h"
#include "sample_sequence.h"
#include "stamp_field.h"

namespace obscal::io {
namespace {

bool headerMentions(const TextTable& table, const std::string& needle) {
  for (const std::string& h : table.header_comments) {
    if (h.find(needle) != std::string::npos) return true;
  }
  return false;
}

// An integer stamp (no decimal point, no exponent) beyond 1e11 is nanoseconds: as seconds it would
// be more than 3000 years.
bool looksLikeNanoseconds(const std::string& field) {
  if (field.find_first_of(".eE") != std::string::npos) {
    const auto ns = parseNanoseconds(field);
    return ns && std::abs(static_cast<double>(*ns)) > 1e15;
  }
  const auto ns = parseNanoseconds(field);
  return ns && std::abs(static_cast<double>(*ns)) > 1e11;
}

PoseFileFormat detect(const std::string& path, const TextTable& table) {
  if (table.lines.empty()) throw InputError(path, 0, "the file holds no data lines");
  const TextLine& first = table.lines.front();
  if (table.separator == Separator::kWhitespace) {
    if (first.fields.size() >= 8) return PoseFileFormat::kTum;  // extra columns: ignored with a note
    throw InputError(path, first.number,
                     "cannot detect the format: " + std::to_string(first.fields.size()) +
                         " whitespace-separated fields (TUM has 8: t x y z qx qy qz qw)");
  }
  if (headerMentions(table, "[ns]") || headerMentions(table, "q_RS_w") || looksLikeNanoseconds(first.fields.front())) {
    if (first.fields.size() >= 8) return PoseFileFormat::kEurocCsv;
  } else if (first.fields.size() >= 8) {
    return PoseFileFormat::kHandEyeCsv;
  }
  throw InputError(path, first.number,
                   "cannot detect the format: " + std::to_string(first.fields.size()) +
                       " comma-separated fields (EuRoC: t[ns],px,py,pz,qw,qx,qy,qz,...; hand-eye: t,x,y,z,qx,qy,qz,qw)");
}

struct FieldLayout {
  std::size_t min_fields;
  bool stamp_in_ns;
  std::size_t qw, qx, qy, qz;  // quaternion columns
};

FieldLayout layoutOf(PoseFileFormat format) {
  switch (format) {
    case PoseFileFormat::kEurocCsv: return {8, true, 4, 5, 6, 7};
    case PoseFileFormat::kHandEyeCsv: return {8, false, 7, 4, 5, 6};
    default: return {8, false, 7, 4, 5, 6};  // TUM
  }
}

// Parses one line into a pose, or returns the reason it is invalid.
std::optional<StampedPose> parsePose(const TextLine& line, const FieldLayout& layout, std::string& why) {
  if (line.fields.size() < layout.min_fields) {
    why = "expected at least " + std::to_string(layout.min_fields) + " fields, found " + std::to_string(line.fields.size());
    return std::nullopt;
  }
  const auto t = detail::parseStamp(line.fields[0], layout.stamp_in_ns, why);
  if (!t) return std::nullopt;
  double v[8];
  const char* names[8] = {"", "x", "y", "z", "", "", "", ""};
  for (std::size_t k = 1; k < 8; ++k) {
    const auto value = parseFiniteDouble(line.fields[k]);
    if (!value) {
      why = "field " + std::to_string(k + 1) + (names[k][0] ? std::string(" (") + names[k] + ")" : std::string()) +
            " " + quotedField(line.fields[k]) + " is not a finite number";
      return std::nullopt;
    }
    v[k] = *value;
    if (k <= 3 && std::abs(v[k]) > kMaxCoordinateM) {
      why = "field " + std::to_string(k + 1) + " (" + names[k] + ") " + quotedField(line.fields[k]) +
            " m is physically implausible (|value| > " + std::to_string(static_cast<long long>(kMaxCoordinateM)) + " m)";
      return std::nullopt;
    }
  }
  const Eigen::Quaterniond q(v[layout.qw], v[layout.qx], v[layout.qy], v[layout.qz]);
  if (std::abs(q.norm() - 1.0) > kQuaternionNormTolerance) {
    why = "quaternion is not unit (norm " + std::to_string(q.norm()) + ")";
    return std::nullopt;
  }
  return StampedPose{*t, SE3(SO3::fromQuaternion(q.normalized()), Eigen::Vector3d(v[1], v[2], v[3]))};
}

}  // namespace

const char* toString(PoseFileFormat format) {
  switch (format) {
    case PoseFileFormat::kAuto: return "auto";
    case PoseFileFormat::kTum: return "tum";
    case PoseFileFormat::kEurocCsv: return "euroc";
    case PoseFileFormat::kHandEyeCsv: return "hand-eye";
  }
  return "?";
}

PoseFileFormat parsePoseFileFormat(const std::string& name) {
  for (PoseFileFormat f : {PoseFileFormat::kAuto, PoseFileFormat::kTum, PoseFileFormat::kEurocCsv, PoseFileFormat::kHandEyeCsv}) {
    if (name == toString(f)) return f;
  }
  throw InvalidArgument("unknown pose file format '" + name + "' (expected auto, tum, euroc or hand-eye)");
}

PoseFileFormat detectPoseFileFormat(const std::string& path) { return detect(path, readTextTable(path)); }

std::vector<StampedPose> readPoseFile(const std::string& path, PoseFileFormat format, const ReadOptions& options,
                                      ReadReport* report_out) {
  const TextTable table = readTextTable(path);
  if (format == PoseFileFormat::kAuto) format = detect(path, table);
  ReadReport report;
  report.source = path;
  report.format = toString(format);
  report.data_lines = table.lines.size();
  const FieldLayout layout = layoutOf(format);
  std::vector<StampedPose> poses;
  std::vector<std::size_t> lines;
  poses.reserve(table.lines.size());
  for (const TextLine& line : table.lines) {
    std::string why;
    if (auto pose = parsePose(line, layout, why)) {
      poses.push_back(*pose);
      lines.push_back(line.number);
    } else {
      detail::rejectLine(path, line.number, why, options, report);
    }
  }
  if (format != PoseFileFormat::kEurocCsv) detail::noteExtraColumns(table, 8, report);
  detail::finalizeSamples(path, poses, lines, options, report);
  if (report_out) *report_out = report;
  return poses;
}

std::vector<StampedPosition> readPositionFile(const std::string& path, PositionFileFormat format,
                                              const ReadOptions& options, ReadReport* report_out) {
  const TextTable table = readTextTable(path);
  if (table.lines.empty()) throw InputError(path, 0, "the file holds no data lines");
  if (format == PositionFileFormat::kAuto) {
    format = table.separator == Separator::kComma ? PositionFileFormat::kEurocCsv : PositionFileFormat::kWhitespace;
  }
  ReadReport report;
  report.source = path;
  report.format = format == PositionFileFormat::kEurocCsv ? "euroc-position" : "position";
  report.data_lines = table.lines.size();
  const bool stamp_in_ns = format == PositionFileFormat::kEurocCsv;
  std::vector<StampedPosition> positions;
  std::vector<std::size_t> lines;
  for (const TextLine& line : table.lines) {
    if (line.fields.size() < 4) {
      detail::rejectLine(path, line.number, "expected at least 4 fields (t x y z), found " + std::to_string(line.fields.size()),
                         options, report);
      continue;
    }
    std::string why;
    const auto t = detail::parseStamp(line.fields[0], stamp_in_ns, why);
    if (!t) {
      detail::rejectLine(path, line.number, why, options, report);
      continue;
    }
    const auto x = parseFiniteDouble(line.fields[1]);
    const auto y = parseFiniteDouble(line.fields[2]);
    const auto z = parseFiniteDouble(line.fields[3]);
    if (!x || !y || !z) {
      detail::rejectLine(path, line.number, "position is not a finite number", options, report);
      continue;
    }
    const Eigen::Vector3d r(*x, *y, *z);
    if (r.cwiseAbs().maxCoeff() > kMaxCoordinateM) {
      detail::rejectLine(path, line.number, "position is physically implausible (a coordinate beyond " +
                                                std::to_string(static_cast<long long>(kMaxCoordinateM)) + " m)",
                         options, report);
      continue;
    }
    positions.push_back({*t, r});
    lines.push_back(line.number);
  }
  detail::noteExtraColumns(table, 4, report);
  detail::finalizeSamples(path, positions, lines, options, report);
  if (report_out) *report_out = report;
  return positions;
}

}  // namespace obscal::io
