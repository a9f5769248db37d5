#include "input_document.h"

namespace obscal::tools {
namespace {

output::Document streamDocument(const io::StreamSummary& s) {
  output::Document out;
  out["source"] = s.source;
  out["format"] = s.report.format;
  out["messages"] = s.report.data_lines;
  out["used"] = s.report.accepted;
  out["rejected"] = {{"invalid", s.report.invalid_lines}, {"duplicate_stamps", s.report.duplicate_stamps}};
  if (s.skipped_no_fix > 0) out["rejected"]["no_fix"] = s.skipped_no_fix;
  out["reordered"] = s.report.out_of_order;
  out["span_s"] = {toSeconds(s.first_ns), toSeconds(s.last_ns)};
  out["duration_s"] = toSeconds(saturatingSub(s.last_ns, s.first_ns));
  output::Document issues = output::Document::array();
  for (const io::ReadIssue& issue : s.report.issues) issues.push_back({{"line", issue.line}, {"message", issue.message}});
  if (!issues.empty()) out["first_issues"] = issues;
  if (!s.report.notes.empty()) out["notes"] = s.report.notes;
  return out;
}

}  // namespace

output::Document inputDocument(const LoadedInput& input) {
  output::Document doc;
  doc[input.imu ? "imu" : "local"] = streamDocument(input.bodySummary());
  doc["global"] = streamDocument(input.global.summary);
  if (!input.global.enu_origin.empty()) doc["global"]["enu_origin_lat_lon_alt"] = input.global.enu_origin;
  return doc;
}

}  // namespace obscal::tools
