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

// The detection counts of --images: every image, those with the target, the rejections by reason.
output::Document detectionDocument(const TargetImages& t) {
  const vision::DetectionSummary& d = t.detections;
  output::Document out;
  out["target"] = kalibrName(t.target.kind());
  out["camera"] = t.camera.name;
  out["resolution"] = {t.camera.width, t.camera.height};
  out["images"] = d.images();
  out["with_target"] = d.accepted();
  output::Document rejected = output::Document::object();
  for (int r = 1; r < vision::kRejectionReasonCount; ++r) {
    const auto reason = static_cast<vision::RejectionReason>(r);
    rejected[vision::rejectionText(reason)] = d.rejected(reason);
  }
  out["rejected"] = rejected;
  out["corners_per_image"] = {{"min", d.minCorners()}, {"mean", d.meanCorners()}, {"max", d.maxCorners()}};
  out["tags_of_another_grid"] = d.tagsOutsideGrid();
  out["tags_dropped"] = d.tagsDropped();
  out["cache"] = {{"file", t.cache_path}, {"images_from_cache", t.cache_hits}};
  if (!t.cache_note.empty()) out["cache"]["note"] = t.cache_note;
  return out;
}

}  // namespace

output::Document inputDocument(const LoadedInput& input) {
  output::Document doc;
  doc[input.imu ? "imu" : "local"] = streamDocument(input.bodySummary());
  if (input.target_images) {
    doc["camera"] = streamDocument(input.global.summary);
    doc["camera"]["detection"] = detectionDocument(*input.target_images);
    return doc;
  }
  doc["global"] = streamDocument(input.global.summary);
  if (!input.global.enu_origin.empty()) doc["global"]["enu_origin_lat_lon_alt"] = input.global.enu_origin;
  return doc;
}

}  // namespace obscal::tools
