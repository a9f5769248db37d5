// obscal_calibrate: offline calibration of the extrinsic and time offset between a body stream (local
// odometry or an IMU) and a global pose or position stream, from files or a ROS 1 bag, or between an
// IMU and a camera seeing a calibration target (--images).
//
// Exit codes: 0 every parameter trusted; 3 finished, but some parameter is unobservable or
// untrusted (or no estimate could be formed from the data); 2 bad input or usage; 1 an output could
// not be written, or the calibration failed for a reason other than its input.
#include "obscal/io/guarded_main.h"
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>
#include <utility>
#include <optional>

#include <CLI/CLI.hpp>

#include "calibrate_config.h"
#include "input_document.h"
#include "input_streams.h"
#include "obscal/calib/calibrator.h"
#include "obscal/cli/imu_noise_file.h"
#include "obscal/core/errors.h"
#include "obscal/io/atomic_file.h"
#include "obscal/io/input_error.h"
#include "obscal/io/kalibr_camchain.h"
#include "obscal/output/result_document.h"
#include "progress_bar.h"
#include "obscal/report/html_report.h"
#include "report_adapter.h"
#include "summary.h"

namespace {

constexpr int kExitTrusted = 0;
constexpr int kExitWriteFailure = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitUntrusted = 3;

// Every image with the target refused by the calibrator (no camera pose from its corners): the
// geometry the corners were matched against is not the recording's, an input error.
void refuseIfNoImageHadAPose(const obscal::tools::TargetImages& images, const obscal::MeasurementCounts& counts,
                             const obscal::tools::CalibrateConfig& config) {
  if (counts.rejected_bad_target_view < images.images.size()) return;
  throw obscal::io::InputError(images.summary.source, 0,
                               "the corners of none of the " + std::to_string(images.images.size()) +
                                   " images with the target give a camera pose: does --target " + config.target +
                                   " describe the printed target, and --camchain " + config.camchain +
                                   " this camera's lens?");
}

}  // namespace

static int runTool(int argc, char** argv) {
  using namespace obscal;
  using namespace obscal::tools;
  CLI::App app{
      "obscal_calibrate: estimate the extrinsic T_body_sensor and the time offset between a body stream (a\n"
      "local odometry or an IMU) and a sensor stream (global poses or positions, or with an IMU a local\n"
      "odometry or a camera seeing a calibration target), and say which parameters the motion determines.\n"
      "Examples:\n"
      "  obscal_calibrate --local odom.tum --global mocap.tum\n"
      "  obscal_calibrate --local odom.csv --global-position gps.txt\n"
      "  obscal_calibrate --imu imu0.csv --imu-config imu.yaml --global mocap.tum\n"
      "  obscal_calibrate --bag run.bag --imu-topic /imu/data --local-topic /odom   (IMU against wheel odometry)\n"
      "  obscal_calibrate --bag run.bag --local-topic /odom --global-topic /mocap/pose\n"
      "  obscal_calibrate --images run.bag --image-topic /cam0/image_raw --imu-topic /imu0 --target april.yaml \\\n"
      "                   --camchain camchain.yaml --imu-config imu.yaml --camchain-out camchain-imucam.yaml\n"
      "  obscal_calibrate --images folder --target april.yaml --camchain camchain.yaml   (cam0/<t_ns>.png, imu0.csv)"};
  CalibrateConfig config;
  addOptions(app, config);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitTrusted : kExitBadInput;
  }

  try {
    validate(config);
    if (!config.quiet) std::cout << "# effective configuration\n" << app.config_to_str(true, false) << "\n";
    const bool progress_bars = !config.quiet && isatty(STDERR_FILENO);
    const LoadedInput input = loadInput(config, progress_bars);
    CalibratorOptions options = cli::toCalibratorOptions(config.calibration, input.sensor);
    options.consistency_check = !config.no_consistency_check;
    options.body_kind = input.body;
    if (input.sensor_is_odometry) options.pose_residuals = PoseResiduals::kIncrements;
    if (input.target_images) {
      options.pose_residuals = PoseResiduals::kTargetCorners;
      auto target_camera =
          std::make_shared<TargetCamera>(TargetCamera{input.target_images->camera.camera, input.target_images->target});
      if (config.pixel_noise_px) {
        target_camera->pixel_sigma_px = *config.pixel_noise_px;
        options.estimate_noise_from_data = false;  // a level the user gives is used as given
      }
      options.target_camera = std::move(target_camera);
    }
    if (!config.imu_config.empty()) options.imu_noise = cli::readImuNoise(config.imu_config);
    checkOverlap(input, options.time_offset_search_min_s, options.time_offset_search_max_s);

    Calibrator calibrator(options);
    {
      const MeasurementLog log = measurementLog(input);
      ProgressBar progress(log.local.size() + log.imu.size() + log.global.size(), progress_bars);
      replay(log, calibrator, [&](const ReplayProgress& p) { progress.update(p.done()); });
    }
    if (input.target_images) refuseIfNoImageHadAPose(*input.target_images, calibrator.counts(), config);
    const CalibrationEstimate estimate = calibrator.estimate(ConsistencyRefresh::kFresh);
    const std::string consistency =
        config.no_consistency_check ? "not checked: --no-consistency-check" : estimate.consistency.note;

    std::optional<report::ReportData> report_data;
    if (!config.report.empty()) {
      report_data = calibrationReport(input, options, estimate, config.no_consistency_check ? nullptr : &estimate.consistency,
                                      consistency);
    }

    output::Document document = output::calibrationDocument(estimate, options);
    document["consistency_check"] = consistency;
    document["input"] = inputDocument(input);
    if (input.target_images) {
      document["calibrator_counts"]["rejected_bad_target_view"] = estimate.counts.rejected_bad_target_view;
    }
    const std::string output_path = outputPath(config);
    const bool write_camchain = !config.camchain_out.empty() && estimate.valid;
    try {
      // The result, the launch file, the camchain and the report are written all or none.
      std::vector<std::pair<std::string, std::string>> outputs = {
          {output_path, config.json ? output::renderJson(document) : output::renderYaml(document)}};
      if (!config.launch.empty()) {
        outputs.emplace_back(config.launch, output::renderLaunch(estimate, config.body_frame, config.sensor_frame));
      }
      if (report_data) outputs.emplace_back(config.report, report::renderHtmlReport(*report_data));
      if (write_camchain) {
        outputs.emplace_back(config.camchain_out, io::kalibrCamchainImucamText({io::calibratedImucamCamera(
                                         input.target_images->camera, estimate.T_bc, estimate.tau_bc_s,
                                         input.target_images->rostopic)}));
      }
      io::writeTextFilesAtomically(outputs);
    } catch (const Error& e) {
      std::cerr << "obscal_calibrate: " << e.what() << "\n";
      return kExitWriteFailure;
    }
    if (!config.quiet) {
      std::cout << humanSummary(estimate, input, config.verbose);
      if (config.verbose) std::cout << "consistency check: " << consistency << "\n";
      std::cout << "result written to " << output_path << "\n";
      if (write_camchain) std::cout << "camchain-imucam written to " << config.camchain_out << "\n";
    }
    if (!config.camchain_out.empty() && !write_camchain) {
      std::cerr << "obscal_calibrate: --camchain-out " << config.camchain_out << " not written: no estimate ("
                << estimate.status << ")\n";
    }
    return estimate.allTrusted() ? kExitTrusted : kExitUntrusted;
  } catch (const InvalidArgument& e) {
    std::cerr << "obscal_calibrate: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const Error& e) {  // not the input's fault: reported, never a crash
    std::cerr << "obscal_calibrate: calibration failed: " << e.what() << "\n";
    return kExitWriteFailure;
  }
}

int main(int argc, char** argv) {
  return obscal::io::guardedMain("obscal_calibrate", [&] { return runTool(argc, argv); });
}
