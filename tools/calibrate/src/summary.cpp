#include "summary.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "obscal/output/verdict_text.h"

namespace obscal::tools {
namespace {

void streamLine(std::ostringstream& out, const io::StreamSummary& s, bool verbose) {
  out << "  " << s.role << ": " << s.source << " (" << s.report.format << "), " << s.report.accepted << " of "
      << s.report.data_lines << " used";
  if (s.report.invalid_lines) out << ", " << s.report.invalid_lines << " invalid";
  if (s.report.duplicate_stamps) out << ", " << s.report.duplicate_stamps << " duplicate stamps";
  if (s.report.out_of_order) out << ", " << s.report.out_of_order << " reordered";
  if (s.skipped_no_fix) out << ", " << s.skipped_no_fix << " without fix";
  out << std::fixed << std::setprecision(2) << ", " << toSeconds(saturatingSub(s.last_ns, s.first_ns)) << " s\n";
  for (const std::string& note : s.report.notes) out << "    note: " << note << "\n";
  if (verbose) {
    for (const io::ReadIssue& issue : s.report.issues) out << "    line " << issue.line << ": " << issue.message << "\n";
  }
}

std::string valueWithSigma(double value, double sigma, double factor, int precision) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(precision) << value * factor << " +- ";
  if (std::isinf(sigma)) {
    s << "inf";
  } else {
    s << sigma * factor;
  }
  return s.str();
}

}  // namespace

std::string humanSummary(const CalibrationEstimate& e, const LoadedInput& input, bool verbose) {
  std::ostringstream out;
  out << "input\n";
  streamLine(out, input.bodySummary(), verbose);
  streamLine(out, input.global.summary, verbose);
  if (input.target_images) {
    const TargetImages& t = *input.target_images;
    out << "    detection: " << t.detections.text() << "\n";
    const std::size_t refused = e.counts.rejected_bad_target_view;
    if (refused > 0) {
      out << "    refused by the calibrator: " << refused << " of " << t.images.size()
          << " images with the target (their corners give no camera pose)";
      // Most images refused: the geometry the corners are matched against is not the recorded one.
      if (2 * refused > t.images.size()) out << ": does --target describe the printed target, --camchain this camera?";
      out << "\n";
    }
    out << "    detection cache: " << t.cache_path << " (" << t.cache_hits << " of " << t.detections.images()
        << " images from it)\n";
    if (!t.cache_note.empty()) out << "    note: " << t.cache_note << "\n";
  }
  if (!e.valid) {
    out << "no estimate: " << e.status << "\n";
    return out.str();
  }
  if (verbose) out << "status: " << e.status << "\n";
  const Eigen::Vector3d r = e.T_bc.translation();
  const Eigen::Vector3d rpy = e.T_bc.rotation().Log() * 180.0 / M_PI;
  out << (input.target_images ? "result (T_imu_cam = T_body_sensor, the inverse of Kalibr's T_cam_imu; "
                                 "timeshift_cam_imu = timeshift_sensor_body)\n"
                               : "result (T_body_sensor, timeshift_sensor_body)\n");
  for (const ParameterReport& p : e.parameters) {
    out << "  " << std::left << std::setw(22) << calibrationBlockName(p.block) << std::setw(18)
        << verdictName(p.verdict)
        << (p.trusted ? "trusted  " : "UNTRUSTED") << "  ";
    if (p.block == CalibrationBlock::kExtrinsicRotation) {
      out << "rotation vector [deg] ";
      for (int a = 0; a < 3; ++a) out << valueWithSigma(rpy(a) * M_PI / 180.0, p.stddev(a), 180.0 / M_PI, 3) << (a < 2 ? ", " : "");
    } else if (p.block == CalibrationBlock::kExtrinsicTranslation) {
      out << "[m] ";
      for (int a = 0; a < 3; ++a) out << valueWithSigma(r(a), p.stddev(a), 1.0, 4) << (a < 2 ? ", " : "");
    } else {
      out << "[ms] " << valueWithSigma(e.tau_bc_s, p.stddev(0), 1e3, 3);
    }
    out << "\n";
    if (!p.trusted) {
      out << "      why: " << output::parameterReason(p) << "\n      fix: " << output::parameterAdvice(p) << "\n";
    }
  }
  return out.str();
}

}  // namespace obscal::tools
