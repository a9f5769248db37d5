#include "diagnostics.h"

#include <sstream>

#include <diagnostic_msgs/KeyValue.h>

#include "obscal/observability/observability_analysis.h"
#include "obscal/output/verdict_text.h"

namespace obscal::ros_node {
namespace {

using diagnostic_msgs::DiagnosticStatus;

diagnostic_msgs::KeyValue keyValue(const std::string& key, const std::string& value) {
  diagnostic_msgs::KeyValue kv;
  kv.key = key;
  kv.value = value;
  return kv;
}

template <typename T>
std::string text(const T& value) {
  std::ostringstream out;
  out.precision(9);
  out << value;
  return out.str();
}

std::string vectorText(const Eigen::VectorXd& v) {
  std::ostringstream out;
  out.precision(9);
  for (Eigen::Index i = 0; i < v.size(); ++i) out << (i ? " " : "") << v[i];
  return out.str();
}

// The block's current value in its units, for the diagnostics reader (the file has all of it).
std::string valueText(const CalibrationEstimate& e, CalibrationBlock block) {
  switch (block) {
    case CalibrationBlock::kExtrinsicRotation: {
      const Eigen::Quaterniond q = e.T_bc.rotation().quaternion();
      return "qxyzw " + text(q.x()) + " " + text(q.y()) + " " + text(q.z()) + " " + text(q.w());
    }
    case CalibrationBlock::kExtrinsicTranslation:
      return vectorText(e.T_bc.translation());
    case CalibrationBlock::kTimeOffset:
      break;
  }
  return text(e.tau_bc_s);
}

}  // namespace

std::string staticTransformWithheldReason(const CalibrationEstimate& e) {
  if (!e.valid) return "no estimate yet: " + e.status;
  std::string untrusted;
  for (const ParameterReport& p : e.parameters) {
    if (p.block != CalibrationBlock::kTimeOffset && !p.trusted) {
      untrusted += (untrusted.empty() ? "" : "; ") + calibrationBlockName(p.block) + " untrusted (" +
                   output::parameterReason(p) + ")";
    }
  }
  return untrusted;
}

std::vector<DiagnosticStatus> diagnosticsOf(const CalibrationEstimate& e, const std::string& node_name,
                                            const std::string& hardware_id, bool transform_published) {
  std::vector<DiagnosticStatus> out;
  DiagnosticStatus summary;
  summary.name = node_name + ": calibration";
  summary.hardware_id = hardware_id;
  const std::string withheld = staticTransformWithheldReason(e);
  summary.level = e.valid && e.allTrusted() ? DiagnosticStatus::OK : DiagnosticStatus::WARN;
  summary.message = !e.valid             ? "no estimate: " + e.status
                    : e.allTrusted()     ? "all parameters trusted"
                    : withheld.empty()   ? "extrinsic trusted; time offset untrusted"
                                         : "static transform withheld: " + withheld;
  summary.values.push_back(keyValue("status", e.status));
  summary.values.push_back(keyValue("valid", e.valid ? "true" : "false"));
  summary.values.push_back(keyValue("all_trusted", e.valid && e.allTrusted() ? "true" : "false"));
  summary.values.push_back(keyValue("static_transform", transform_published ? "published" : "withheld"));
  summary.values.push_back(keyValue("static_transform_reason", withheld.empty() ? "extrinsic trusted" : withheld));
  summary.values.push_back(keyValue("local_accepted", text(e.counts.local_accepted)));
  summary.values.push_back(keyValue("global_accepted", text(e.counts.global_accepted)));
  summary.values.push_back(keyValue("keyframes", text(e.counts.keyframes)));
  summary.values.push_back(keyValue("rejected_out_of_order", text(e.counts.rejected_out_of_order)));
  summary.values.push_back(keyValue("rejected_outside_local_span", text(e.counts.rejected_outside_local_span)));
  summary.values.push_back(keyValue("rejected_in_local_gap", text(e.counts.rejected_in_local_gap)));
  out.push_back(summary);

  for (const ParameterReport& p : e.parameters) {
    const std::string reason = output::parameterReason(p);
    DiagnosticStatus s;
    s.name = node_name + ": " + calibrationBlockName(p.block);
    s.hardware_id = hardware_id;
    s.level = p.trusted ? DiagnosticStatus::OK : DiagnosticStatus::WARN;
    s.message = (p.trusted ? "trusted, " : "untrusted, ") + verdictName(p.verdict) + ": " + reason;
    s.values.push_back(keyValue("trusted", p.trusted ? "true" : "false"));
    s.values.push_back(keyValue("verdict", verdictName(p.verdict)));
    s.values.push_back(keyValue("value", valueText(e, p.block)));
    s.values.push_back(keyValue("std", vectorText(p.stddev)));
    s.values.push_back(keyValue("tolerance", text(p.tolerance)));
    s.values.push_back(keyValue("reason", reason));
    s.values.push_back(keyValue("advice", output::parameterAdvice(p)));
    out.push_back(s);
  }
  return out;
}

void addImageCounts(DiagnosticStatus& summary, const ImageCounts& counts) {
  summary.values.push_back(keyValue("images_received", text(counts.received)));
  summary.values.push_back(keyValue("images_with_target", text(counts.with_target)));
  summary.values.push_back(keyValue("images_without_target", text(counts.without_target)));
  summary.values.push_back(keyValue("images_dropped", text(counts.dropped)));
}

}  // namespace obscal::ros_node
