#include "obscal/io/imu_files.h"

#include "obscal/io/decimal.h"
#include "obscal/io/text_table.h"
#include "sample_sequence.h"
#include "stamp_field.h"

namespace obscal::io {

std::vector<ImuReading> readImuFile(const std::string& path, const ReadOptions& options, ReadReport* report_out) {
  const TextTable table = readTextTable(path);
  if (table.lines.empty()) throw InputError(path, 0, "the file holds no data lines");
  ReadReport report;
  report.source = path;
  report.format = "euroc-imu";
  report.data_lines = table.lines.size();
  std::vector<ImuReading> readings;
  readings.reserve(table.lines.size());
  for (const TextLine& line : table.lines) {
    if (line.fields.size() < 7) {
      detail::rejectLine(path, line.number,
                         "expected 7 fields (t[ns], w_x, w_y, w_z, a_x, a_y, a_z), found " + std::to_string(line.fields.size()),
                         options, report);
      continue;
    }
    std::string why;
    const auto t = detail::parseStamp(line.fields[0], /*in_ns=*/true, why);
    if (!t) {
      detail::rejectLine(path, line.number, why, options, report);
      continue;
    }
    ImuReading reading;
    reading.t_ns = *t;
    bool ok = true;
    for (int k = 0; k < 6 && ok; ++k) {
      const auto value = parseFiniteDouble(line.fields[static_cast<std::size_t>(k) + 1]);
      ok = value.has_value();
      if (ok) (k < 3 ? reading.gyro : reading.accel)(k % 3) = *value;
    }
    if (!ok) {
      detail::rejectLine(path, line.number, "a rate or acceleration field is not a finite number", options, report);
      continue;
    }
    readings.push_back(reading);
  }
  detail::finalizeSamples(path, readings, options, report);
  if (report_out) *report_out = report;
  return readings;
}

}  // namespace obscal::io
