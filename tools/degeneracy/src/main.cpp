// obscal_degeneracy: which calibration parameters a trajectory cannot determine, why, and what
// motion would fix it. Usage and JSON schema: docs/degeneracy.md.
// Exit codes: 0 every calibration parameter observable (whole input); 3 some are not; 2 bad input or
// usage (the reason is printed); 1 the --report file could not be written.
#include "obscal/io/guarded_main.h"
#include <cmath>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>

#include "obscal/core/errors.h"
#include "obscal/io/input_error.h"
#include "obscal/observability/degeneracy_check.h"
#include "pose_input.h"
#include "report_json.h"
#include "obscal/report/html_report.h"
#include "report_html.h"
#include "report_text.h"

namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
constexpr int kExitObservable = 0;
constexpr int kExitWriteFailure = 1;  // the --report file could not be written
constexpr int kExitBadInput = 2;
constexpr int kExitUnobservable = 3;
// Configuration C analyses at most this many camera frames per window (the frame stride grows).
constexpr std::size_t kMaxVinsFrames = 400;

obscal::SE3 parseExtrinsic(const std::string& text) {
  std::istringstream in(text);
  double v[7];
  for (double& x : v) {
    if (!(in >> x)) {
      throw obscal::InvalidArgument("--extrinsic needs 7 numbers 'x y z qx qy qz qw', got '" + text + "'");
    }
  }
  const Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
  return obscal::SE3(obscal::SO3::fromQuaternion(q.normalized()), Eigen::Vector3d(v[0], v[1], v[2]));
}

}  // namespace

static int runTool(int argc, char** argv) {
  CLI::App app{"obscal_degeneracy: checks which extrinsic / time-offset parameters a trajectory can determine"};
  obscal::degeneracy::PoseInput input;
  std::string configuration = "A";
  std::string extrinsic;
  double tau_bc_s = 0.0;
  double sigma_rotation_deg = 0.5, sigma_position_m = 0.01, pixel_sigma = 1.0, focal_px = 500.0;
  double tol_rotation_deg = 0.5, tol_translation_m = 0.02, tol_time_ms = 2.0;
  double window_s = 0.0;
  double data_precision = obscal::RankCriterion().data_precision;
  int landmarks = obscal::VinsSceneOptions().landmark_count;
  bool json = false;
  std::string report_path;

  app.add_option("--config", configuration, "A: odometry + global pose, B: odometry + GPS, C: IMU + camera")
      ->capture_default_str();
  auto* trajectory = app.add_option("--trajectory", input.trajectory_path, "TUM, EuRoC CSV or hand-eye CSV file");
  app.add_option("--format", input.format, "auto | tum | euroc | hand-eye")->capture_default_str();
  auto* bag = app.add_option("--bag", input.bag_path, "ROS 1 bag with a pose topic");
  app.add_option("--topic", input.topic, "pose topic of --bag");
  app.add_option("--parent-frame", input.parent_frame, "for tf2_msgs/TFMessage topics");
  app.add_option("--child-frame", input.child_frame, "for tf2_msgs/TFMessage topics");
  app.add_option("--stride", input.stride, "use every N-th pose")->capture_default_str();
  app.add_option("--extrinsic", extrinsic, "nominal T_bc as 'x y z qx qy qz qw' (default identity)");
  app.add_option("--time-offset", tau_bc_s, "nominal tau_bc [s] (t_body = t_sensor + tau)")->capture_default_str();
  app.add_option("--sigma-rotation-deg", sigma_rotation_deg, "global pose rotation noise [deg]")->capture_default_str();
  app.add_option("--sigma-position-m", sigma_position_m, "global pose / GPS position noise [m]")->capture_default_str();
  app.add_option("--pixel-sigma", pixel_sigma, "C: image noise [px]")->capture_default_str();
  app.add_option("--focal-px", focal_px, "C: focal length [px]")->capture_default_str();
  app.add_option("--landmarks", landmarks, "C: number of synthetic landmarks")->capture_default_str();
  app.add_option("--window", window_s, "window length [s]; 0: the whole input only")->capture_default_str();
  app.add_option("--tol-rotation-deg", tol_rotation_deg, "rotation tolerance [deg]")->capture_default_str();
  app.add_option("--tol-translation-m", tol_translation_m, "translation tolerance [m]")->capture_default_str();
  app.add_option("--tol-time-ms", tol_time_ms, "time-offset tolerance [ms]")->capture_default_str();
  app.add_option("--data-precision", data_precision, "relative precision of the input (structural rank level)")
      ->capture_default_str();
  app.add_flag("--json", json, "print the JSON report (docs/degeneracy.md) instead of text");
  app.add_option("--report", report_path, "also write the HTML report (FILE.html, self-contained; docs/report.md)");
  trajectory->excludes(bag);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }

  try {
    if (input.trajectory_path.empty() && input.bag_path.empty()) {
      throw obscal::InvalidArgument("give --trajectory FILE or --bag FILE --topic T");
    }
    if (!input.bag_path.empty() && input.topic.empty()) throw obscal::InvalidArgument("--bag needs --topic");
    obscal::DegeneracyOptions options;
    options.configuration = obscal::parseSensorConfiguration(configuration);
    if (!extrinsic.empty()) options.T_bc = parseExtrinsic(extrinsic);
    options.tau_bc_s = tau_bc_s;
    options.pose_noise.rotation_rad = sigma_rotation_deg * kDegToRad;
    options.pose_noise.position_m = sigma_position_m;
    options.position_sigma_m = sigma_position_m;
    options.camera.pixel_sigma = pixel_sigma;
    options.camera.focal_px = focal_px;
    options.scene.landmark_count = landmarks;
    options.tolerances.rotation_rad = tol_rotation_deg * kDegToRad;
    options.tolerances.translation_m = tol_translation_m;
    options.tolerances.time_s = tol_time_ms * 1e-3;
    options.motion.rotation_rad = options.tolerances.rotation_rad;
    options.motion.translation_m = options.tolerances.translation_m;
    options.rank.data_precision = data_precision;

    const obscal::degeneracy::LoadedPoses loaded = obscal::degeneracy::loadPoses(input);
    obscal::degeneracy::RunDescription run{loaded.source, loaded.format, loaded.samples.size(), window_s, {}};
    run.assumptions.push_back("the global sensor measures at every pose used");
    run.assumptions.push_back("odometry (relative motion) is exact; only the second sensor's noise is modelled");
    if (options.configuration == obscal::SensorConfiguration::kImuCamera) {
      run.assumptions.push_back("C: the IMU trajectory is the given poses (zero biases, inputs reproducing them)");
      run.assumptions.push_back("C: " + std::to_string(landmarks) +
                                " synthetic landmarks on a sphere 5 m beyond the trajectory, camera frames at the poses");
    }

    auto check = [&options](const std::vector<obscal::MotionSample>& w) {
      obscal::DegeneracyOptions o = options;
      if (o.configuration == obscal::SensorConfiguration::kImuCamera) {
        o.scene.frame_stride = static_cast<int>((w.size() + kMaxVinsFrames - 1) / kMaxVinsFrames);
      }
      return obscal::checkWindow(w, o);
    };
    const obscal::WindowReport overall = check(loaded.samples);
    std::vector<obscal::WindowReport> windows;
    if (window_s > 0.0) {
      for (const auto& w : obscal::splitIntoWindows(loaded.samples, window_s)) windows.push_back(check(w));
    }

    if (!report_path.empty()) {
      try {
        obscal::report::writeHtmlReport(
            report_path, obscal::degeneracy::degeneracyReport(run, options, loaded.samples, overall, windows));
      } catch (const obscal::Error& e) {
        std::cerr << "obscal_degeneracy: " << e.what() << "\n";
        return kExitWriteFailure;
      }
    }
    if (json) {
      std::cout << obscal::degeneracy::runJson(run, options, overall, windows)
                         .dump(2, ' ', false, nlohmann::json::error_handler_t::replace)
                  << "\n";
    } else {
      std::cout << "obscal_degeneracy: " << obscal::sensorConfigurationDescription(options.configuration) << ", "
                << run.source << " (" << run.format << ", " << run.poses << " poses)\n";
      for (const std::string& a : run.assumptions) std::cout << "   assumed: " << a << "\n";
      for (std::size_t i = 0; i < windows.size(); ++i) {
        obscal::degeneracy::printWindow(std::cout, "window " + std::to_string(i + 1), windows[i], options);
      }
      obscal::degeneracy::printWindow(std::cout, "whole input", overall, options);
      std::cout << (overall.analysis.allObservable() ? "every calibration parameter is observable\n"
                                                     : "some calibration parameters are NOT observable\n");
    }
    return overall.analysis.allObservable() ? kExitObservable : kExitUnobservable;
  } catch (const obscal::InvalidArgument& e) {
    std::cerr << "obscal_degeneracy: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const obscal::Error& e) {
    std::cerr << "obscal_degeneracy: error: " << e.what() << "\n";
    return kExitBadInput;
  }
}

int main(int argc, char** argv) {
  return obscal::io::guardedMain("obscal_degeneracy", [&] { return runTool(argc, argv); });
}
