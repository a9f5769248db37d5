// obscal_degeneracy: which calibration parameters a trajectory cannot determine, why, and what
// motion would fix it. Usage and JSON schema: docs/degeneracy.md.
// Exit codes: 0 every calibration parameter observable (whole input); 3 some are not; 2 bad input or
// usage (the reason is printed); 1 the --report file could not be written.
#include "obscal/io/guarded_main.h"
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "obscal/calib/calibrator_options.h"
#include "obscal/cli/deprecated_option.h"
#include "obscal/cli/shared_options.h"
#include "obscal/cli/yaml_config.h"
#include "obscal/core/errors.h"
#include "obscal/io/input_error.h"
#include "obscal/observability/degeneracy_check.h"
#include "pose_input.h"
#include "report_json.h"
#include "obscal/report/html_report.h"
#include "report_html.h"
#include "report_text.h"

namespace {

constexpr int kExitObservable = 0;
constexpr int kExitWriteFailure = 1;  // the --report file could not be written
constexpr int kExitBadInput = 2;
constexpr int kExitUnobservable = 3;
// Configuration C analyses at most this many camera frames per window (the frame stride grows).
constexpr std::size_t kMaxVinsFrames = 400;

// `--config A|B|C` named the sensor pair before --config meant a YAML file (as in every tool): the
// old spelling, a value A, B or C that is no file, becomes --sensors with a note.
std::vector<std::string> withDeprecatedConfig(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string value;
    if (args[i] == "--config" && i + 1 < args.size()) value = args[i + 1];
    if (args[i].rfind("--config=", 0) == 0) value = args[i].substr(9);
    const bool sensor_pair = value.size() == 1 && std::string("ABCabc").find(value) != std::string::npos;
    if (!sensor_pair || std::filesystem::exists(value)) continue;
    std::cerr << "obscal_degeneracy: note: --config " << value << " is deprecated; use --sensors " << value
              << " (--config now names a YAML file of options)\n";
    if (args[i] == "--config") {
      args[i] = "--sensors";
    } else {
      args[i] = "--sensors=" + value;
    }
  }
  std::reverse(args.begin(), args.end());  // CLI11 parses a reversed vector
  return args;
}

}  // namespace

static int runTool(int argc, char** argv) {
  CLI::App app{"obscal_degeneracy: checks which extrinsic / time-offset parameters a trajectory can determine",
               "obscal_degeneracy"};
  obscal::degeneracy::PoseInput input;
  // Every default is the engine's (DegeneracyOptions); the options write into it.
  obscal::DegeneracyOptions options;
  // The odometry's random walk: the calibrator's own default levels (the engine's DegeneracyOptions
  // default is exact odometry, which --exact-odometry restores).
  const obscal::CalibratorOptions calibrator_defaults;
  options.odometry_noise = {calibrator_defaults.local_rotation_noise_rad_per_sqrt_s,
                            calibrator_defaults.local_translation_noise_m_per_sqrt_s,
                            calibrator_defaults.odometry_scale == obscal::CalibratorOptions::OdometryScale::kEstimated};
  bool exact_odometry = false;
  bool metric_odometry = false;
  std::string sensors = obscal::sensorConfigurationName(options.configuration);
  std::vector<double> initial_extrinsic;
  std::optional<double> initial_time_offset_s;
  double window_s = 0.0;
  bool json = false;
  std::string report_path;

  app.add_option("--sensors", sensors,
                 "A: odometry + global pose, B: odometry + GPS, C: IMU + camera, D: IMU + global pose, "
                 "E: IMU + GPS, F: IMU + local odometry")
      ->capture_default_str();
  auto* trajectory = app.add_option("--trajectory", input.trajectory_path, "TUM, EuRoC CSV or hand-eye CSV file");
  app.add_option("--format", input.format, "auto | tum | euroc | hand-eye")->capture_default_str();
  auto* bag = app.add_option("--bag", input.bag_path, "ROS 1 bag with a pose topic");
  app.add_option("--topic", input.topic, "pose topic of --bag");
  app.add_option("--parent-frame", input.parent_frame, "for tf2_msgs/TFMessage topics");
  app.add_option("--child-frame", input.child_frame, "for tf2_msgs/TFMessage topics");
  app.add_option("--stride", input.stride, "use every N-th pose")->capture_default_str();
  const std::string group = "Options";
  obscal::cli::addPriorOptions(app, initial_extrinsic, initial_time_offset_s, group,
                               obscal::cli::formatNumber(options.tau_bc_s));
  // B's position noise is A's position noise: one option sets both.
  obscal::cli::addGlobalNoiseOptions(app, options.pose_noise.rotation_rad, options.pose_noise.position_m, group);
  obscal::cli::addLocalNoiseOptions(app, options.odometry_noise.rotation_rad_per_sqrt_s,
                                    options.odometry_noise.translation_m_per_sqrt_s, group);
  auto* exact = app.add_flag("--exact-odometry", exact_odometry,
                             "A, B: take the odometry as exact (no random walk: as if the relative motion were known perfectly)")
                    ->group(group);
  app.add_flag("--metric-odometry", metric_odometry,
               "A, B: take the odometry's translation as metric (the calibrator's --metric-odometry: its scale and "
               "scale drift are not estimated)")
      ->group(group);
  app.add_option("--pixel-noise", options.camera.pixel_sigma, "C: image noise, px")->capture_default_str();
  app.add_option("--focal-px", options.camera.focal_px, "C: focal length, px")->capture_default_str();
  app.add_option("--landmarks", options.scene.landmark_count, "C: number of synthetic landmarks")->capture_default_str();
  app.add_option("--window-duration", window_s, "length of the analysed windows, s; 0: the whole input only")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  obscal::cli::addToleranceOptions(app, options.tolerances, group);
  app.add_option("--data-precision", options.rank.data_precision,
                 "relative precision of the input (structural rank level)")->capture_default_str();
  app.add_flag("--json", json, "print the JSON report (docs/degeneracy.md) instead of text");
  app.add_option("--report", report_path, "also write the HTML report (FILE.html, self-contained; docs/report.md)");
  trajectory->excludes(bag);
  exact->excludes("--local-rotation-noise")->excludes("--local-translation-noise");
  // The spellings docs/degeneracy.md showed before the tools shared one vocabulary (docs/naming.md).
  const char* tool = "obscal_degeneracy";
  obscal::cli::addDeprecatedOption(app, tool, "--extrinsic", "--initial-extrinsic");
  obscal::cli::addDeprecatedOption(app, tool, "--time-offset", "--initial-time-offset");
  obscal::cli::addDeprecatedOption(app, tool, "--sigma-rotation-deg", "--global-rotation-noise", "(in rad)",
                                   obscal::cli::scaleBy(obscal::cli::kRadiansPerDegree));
  obscal::cli::addDeprecatedOption(app, tool, "--sigma-position-m", "--global-translation-noise");
  obscal::cli::addDeprecatedOption(app, tool, "--pixel-sigma", "--pixel-noise");
  obscal::cli::addDeprecatedOption(app, tool, "--window", "--window-duration",
                                   "(--window is the calibrator's window in keyframes)");
  obscal::cli::addDeprecatedOption(app, tool, "--tol-rotation-deg", "--rotation-tolerance-deg");
  obscal::cli::addDeprecatedOption(app, tool, "--tol-translation-m", "--translation-tolerance-m");
  obscal::cli::addDeprecatedOption(app, tool, "--tol-time-ms", "--time-offset-tolerance-s", "(in s)",
                                   obscal::cli::scaleBy(1e-3));
  obscal::cli::addConfigFileOption(app);

  try {
    app.parse(withDeprecatedConfig(argc, argv));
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
    options.configuration = obscal::parseSensorConfiguration(sensors);
    if (!initial_extrinsic.empty()) options.T_bc = obscal::cli::extrinsicFromNumbers(initial_extrinsic);
    if (initial_time_offset_s) options.tau_bc_s = *initial_time_offset_s;
    options.position_sigma_m = options.pose_noise.position_m;
    options.increment_noise = {options.pose_noise.rotation_rad, options.pose_noise.position_m};
    options.motion.rotation_rad = options.tolerances.rotation_rad;
    options.motion.translation_m = options.tolerances.translation_m;

    const obscal::degeneracy::LoadedPoses loaded = obscal::degeneracy::loadPoses(input);
    obscal::degeneracy::RunDescription run{loaded.source, loaded.format, loaded.samples.size(), window_s, {}};
    run.assumptions.push_back("the global sensor measures at every pose used");
    if (metric_odometry) options.odometry_noise.scale_estimated = false;
    if (exact_odometry) options.odometry_noise = {};
    if (obscal::odometryIsProcessModel(options.configuration)) {
      run.assumptions.push_back(
          exact_odometry ? "odometry (relative motion) is exact; only the second sensor's noise is modelled"
                         : "odometry is a random walk of " +
                               obscal::cli::formatNumber(options.odometry_noise.rotation_rad_per_sqrt_s) +
                               " rad/sqrt(s) and " +
                               obscal::cli::formatNumber(options.odometry_noise.translation_m_per_sqrt_s) +
                               " m/sqrt(s) between the poses used" +
                               (options.odometry_noise.scale_estimated ? ", its scale and scale drift unknown" : "") +
                               " (the calibrator's model)");
    }
    if (options.configuration == obscal::SensorConfiguration::kImuCamera) {
      run.assumptions.push_back("C: the IMU trajectory is the given poses (zero biases, inputs reproducing them)");
      run.assumptions.push_back("C: " + std::to_string(options.scene.landmark_count) +
                                " synthetic landmarks on a sphere 5 m beyond the trajectory, camera frames at the poses");
    }
    if (!obscal::odometryIsProcessModel(options.configuration) &&
        options.configuration != obscal::SensorConfiguration::kImuCamera) {
      run.assumptions.push_back("D-F: the IMU trajectory is the given poses (zero biases, inputs reproducing them), "
                                "taken as exact; the time offset is absorbed in the measurement times");
      if (options.configuration == obscal::SensorConfiguration::kImuPose) {
        run.assumptions.push_back("D: the pose sensor's world is not gravity-aligned (gravity tilt estimated)");
      }
      if (options.configuration == obscal::SensorConfiguration::kImuOdometry) {
        run.assumptions.push_back("F: the odometry's increments between poses, each with the --global-*-noise levels");
      }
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
