#include "obscal/output/result_document.h"

#include <cmath>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "obscal/io/printable_text.h"
#include "obscal/output/verdict_text.h"

namespace obscal::output {
namespace {

Document vector(const Eigen::VectorXd& v) {
  Document out = Document::array();
  for (int i = 0; i < v.size(); ++i) out.push_back(v(i));
  return out;
}

Document matrix(const Eigen::MatrixXd& m) {
  Document out = Document::array();
  for (int i = 0; i < m.rows(); ++i) out.push_back(vector(m.row(i).transpose()));
  return out;
}

// Every string (keys too) as printable UTF-8 (obscal/io/printable_text.h): text echoed from input
// (paths, input lines) may hold invalid UTF-8 or control bytes that neither YAML nor JSON allow.
Document printable(const Document& j) {
  if (j.is_string()) return io::printableText(j.get<std::string>());
  if (j.is_array()) {
    Document out = Document::array();
    for (const auto& e : j) out.push_back(printable(e));
    return out;
  }
  if (j.is_object()) {
    Document out = Document::object();
    for (auto it = j.begin(); it != j.end(); ++it) out[io::printableText(it.key())] = printable(it.value());
    return out;
  }
  return j;
}

// Text for an XML attribute or comment: printable, with the markup characters escaped and no "--".
std::string xmlText(const std::string& text) {
  std::string out;
  for (const char c : io::printableText(text)) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      case '-':
        out += (!out.empty() && out.back() == '-') ? " -" : "-";  // "--" may not occur in a comment
        break;
      default: out += c;
    }
  }
  if (!out.empty() && out.back() == '-') out += ' ';  // nor may a comment end in "-"
  return out;
}

void emit(YAML::Emitter& out, const Document& j) {
  if (j.is_object()) {
    out << YAML::BeginMap;
    for (auto it = j.begin(); it != j.end(); ++it) {
      out << YAML::Key << it.key() << YAML::Value;
      emit(out, it.value());
    }
    out << YAML::EndMap;
  } else if (j.is_array()) {
    const bool flat = std::all_of(j.begin(), j.end(), [](const Document& e) { return e.is_primitive(); });
    out << (flat ? YAML::Flow : YAML::Block) << YAML::BeginSeq;
    for (const auto& e : j) emit(out, e);
    out << YAML::EndSeq;
  } else if (j.is_number_float()) {
    const double v = j.get<double>();
    if (std::isinf(v)) {
      out << (v > 0 ? ".inf" : "-.inf");
    } else {
      out << YAML::Precision(12) << v;
    }
  } else if (j.is_number_integer()) {
    out << j.get<long long>();
  } else if (j.is_boolean()) {
    out << j.get<bool>();
  } else if (j.is_null()) {
    out << YAML::Null;
  } else {
    out << YAML::DoubleQuoted << j.get<std::string>();
  }
}

}  // namespace

Document calibrationDocument(const CalibrationEstimate& e, const CalibratorOptions& options) {
  const bool position_sensor = e.sensor == GlobalSensorKind::kPosition;
  // Increments are used only for a pose sensor against an IMU (the calibrator refuses the rest).
  const bool odometry_sensor = !position_sensor && options.pose_residuals == PoseResiduals::kIncrements;
  Document doc;
  doc["obscal_version"] = "0.1.0";
  doc["valid"] = e.valid;
  doc["all_trusted"] = e.allTrusted();
  doc["status"] = e.status;
  if (odometry_sensor) {
    doc["sensor"] = "local_odometry";
    doc["sensor_poses"] = "increments: only the motion between consecutive odometry poses entered the estimate "
                          "(IMU configuration F), never the absolute poses";
    doc["world"] = "none in the result: T_body_sensor (the odometry's child frame in the IMU frame) and the time "
                   "offset relate the two sensors only. The odometry's world, which drifts against the IMU's and need "
                   "not be gravity-aligned, cancels from the increments; the window's own world (the odometry frame at "
                   "its first keyframe, with gravity estimated in it) is a nuisance and is not reported";
  } else {
    doc["sensor"] = position_sensor ? "global_position" : "global_pose";
  }
  if (e.valid) {
    doc["T_body_sensor"] = matrix(e.T_bc.matrix());
    doc["T_body_sensor_quaternion_xyzw"] = vector(e.T_bc.rotation().quaternion().coeffs());
    doc["T_body_sensor_translation"] = vector(e.T_bc.translation());
    doc["timeshift_sensor_body"] = e.tau_bc_s;
    doc["timeshift_convention"] = "t_body = t_sensor + timeshift_sensor_body";
    Document order = position_sensor
                               ? Document::array({"translation_x", "translation_y", "translation_z", "time_offset"})
                               : Document::array({"rotation_x", "rotation_y", "rotation_z", "translation_x",
                                                        "translation_y", "translation_z", "time_offset"});
    doc["covariance"] = {{"order", order},
                         {"note", "rotation in rad as C_bc = Exp(dphi) C_bc_estimate; translation in m; time in s"},
                         {"matrix", matrix(e.covariance)}};
    for (const ParameterReport& p : e.parameters) {
      Document directions = Document::array();
      for (const Eigen::VectorXd& d : p.unobservable_directions) directions.push_back(vector(d));
      doc["parameters"][calibrationBlockName(p.block)] = {{"trusted", p.trusted},
                                                          {"verdict", verdictName(p.verdict)},
                                                          {"stddev", vector(p.stddev)},
                                                          {"unit", calibrationBlockUnit(p.block)},
                                                          {"tolerance", p.tolerance},
                                                          {"unobservable_directions_body", directions},
                                                          {"reason", parameterReason(p)},
                                                          {"advice", parameterAdvice(p)}};
    }
  }
  doc["noise_levels"] = {{"source", e.noise_estimated ? "estimated from the data" : "configured"},
                         {"local_rotation_rad_per_sqrt_s", e.noise.local_rotation_rad_per_sqrt_s},
                         {"local_translation_m_per_sqrt_s", e.noise.local_translation_m_per_sqrt_s},
                         {"global_rotation_rad", e.noise.global_rotation_rad},
                         {"global_translation_m", e.noise.global_translation_m}};
  // The odometry's walk turns about the body unless the global world's alignment drifts about a
  // fixed point (docs/derivations.md (D117)), given in the global world moved to its first measured
  // position, in which the estimate works.
  if (e.noise.world_drift_centre_a) {
    const Eigen::Vector3d& c = e.noise.world_drift_centre_a->position;
    const Eigen::Vector3d sd = e.noise.world_drift_centre_a->covariance.diagonal().cwiseSqrt();
    doc["noise_levels"]["local_walk_about"] = "a fixed point of the global world (its alignment drifts)";
    doc["noise_levels"]["local_walk_point_from_first_global_position_m"] = {c.x(), c.y(), c.z()};
    doc["noise_levels"]["local_walk_point_stddev_m"] = {sd.x(), sd.y(), sd.z()};
  }
  if (odometry_sensor) {
    doc["noise_levels"]["note"] = "local_*: the random walk of the sensor odometry's increments (the IMU's noise is "
                                  "its densities)";
  }
  if (e.odometry_scale) {
    // The scale and the lever arm trade where the motion rotates little: it is trusted with it.
    const ParameterReport* lever_arm = e.find(CalibrationBlock::kExtrinsicTranslation);
    doc["odometry_scale"] = {{"trusted", lever_arm && lever_arm->trusted},
                             {"at_start", e.odometry_scale->at(e.odometry_scale->origin_ns)},
                             {"at_start_stddev", e.odometry_scale->error_stddev},
                             {"drift_per_min", e.odometry_scale->drift_per_min},
                             {"drift_per_min_stddev", e.odometry_scale->drift_per_min_stddev},
                             {"note", "the factor that makes the odometry's translation metric, estimated with the "
                                      "calibration (at_start + drift_per_min * minutes since the first keyframe); "
                                      "trusted when extrinsic_translation is (the two trade where the motion rotates "
                                      "little); --metric-odometry takes it as 1"}};
  }
  if (e.odometry_translation_frame) {
    constexpr double kDegPerRad = 180.0 / M_PI;
    const Eigen::Vector3d deg = *e.odometry_translation_frame * kDegPerRad;
    doc["odometry_translation_frame"] = {
        {"rotation_vector_deg", {deg.x(), deg.y(), deg.z()}},
        {"note", "the odometry's translation directions disagree with its attitude: its translation increments "
                 "were turned by this rotation (body frame), a nuisance estimated with the calibration, so the "
                 "extrinsic rotation rests on the rotations"}};
  }
  doc["consistency_check"] = e.consistency.note;
  const MeasurementCounts& c = e.counts;
  doc["calibrator_counts"] = {{"local_accepted", c.local_accepted},
                              {"skipped_between_keyframes", c.skipped_between_keyframes},
                              {"global_accepted", c.global_accepted},
                              {"keyframes", c.keyframes},
                              {"marginalized", c.marginalized},
                              {"rejected_non_finite", c.rejected_non_finite},
                              {"rejected_out_of_order", c.rejected_out_of_order},
                              {"rejected_bad_covariance", c.rejected_bad_covariance},
                              {"rejected_outside_local_span", c.rejected_outside_local_span},
                              {"rejected_in_local_gap", c.rejected_in_local_gap}};
  return doc;
}

std::string renderYaml(const Document& document) {
  YAML::Emitter out;
  emit(out, printable(document));
  return "# obscal calibration result (docs/calibrate.md)\n" + std::string(out.c_str()) + "\n";
}

std::string renderJson(const Document& document) { return printable(document).dump(2) + "\n"; }

std::string renderLaunch(const CalibrationEstimate& e, const std::string& body_frame_text,
                         const std::string& sensor_frame_text) {
  const std::string body_frame = xmlText(body_frame_text);
  const std::string sensor_frame = xmlText(sensor_frame_text);
  std::ostringstream out;
  out << "<launch>\n";
  std::string untrusted;
  for (const ParameterReport& p : e.parameters) {
    if (p.block != CalibrationBlock::kTimeOffset && !p.trusted) {
      untrusted += (untrusted.empty() ? "" : ", ") + calibrationBlockName(p.block) + " (" + parameterReason(p) + ")";
    }
  }
  if (!e.valid) untrusted = "no estimate: " + e.status;
  if (!untrusted.empty()) {
    out << "  <!-- obscal: no transform published; untrusted: " << xmlText(untrusted) << " -->\n";
  } else {
    const Eigen::Quaterniond q = e.T_bc.rotation().quaternion();
    const Eigen::Vector3d& r = e.T_bc.translation();
    out.precision(9);
    out << "  <!-- obscal: trusted extrinsic " << body_frame << " <- " << sensor_frame << " -->\n"
        << "  <node pkg=\"tf2_ros\" type=\"static_transform_publisher\" name=\"obscal_" << body_frame << "_to_"
        << sensor_frame << "\"\n        args=\"" << r.x() << " " << r.y() << " " << r.z() << " " << q.x() << " " << q.y()
        << " " << q.z() << " " << q.w() << " " << body_frame << " " << sensor_frame << "\" />\n";
  }
  out << "</launch>\n";
  return out.str();
}

}  // namespace obscal::output
