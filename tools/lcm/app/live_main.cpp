// obscal_lcm_live: live calibration of the extrinsic and time offset from LCM streams. Subscribes to
// a body channel (local odometry poses, or IMU readings with --body-kind imu) and a global pose or
// position channel, publishes calibration_status_t,
// and writes the result file (obscal_calibrate's schema), and with --report the HTML report,
// atomically on SIGINT or SIGTERM.
//
// Exit codes: 0 every parameter trusted; 3 finished, but some parameter is unobservable or
// untrusted (or no estimate could be formed); 2 bad usage or LCM could not start; 1 the result file
// could not be written or the calibrator failed.
#include "obscal/io/guarded_main.h"
#include <csignal>
#include <iostream>

#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include "live_config.h"
#include "obscal/core/errors.h"
#include "obscal/io/atomic_file.h"
#include "obscal/lcm/live_node.h"
#include "obscal/output/result_document.h"
#include "obscal/report/html_report.h"
#include "obscal/report/live_report.h"

namespace {

constexpr int kExitTrusted = 0;
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitUntrusted = 3;

// Set by the signal handler, read by the loop: the handler does nothing else.
volatile std::sig_atomic_t g_stop = 0;
extern "C" void onSignal(int) { g_stop = 1; }

void installSignalHandlers() {
  struct sigaction action {};
  action.sa_handler = onSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: the select inside handleTimeout returns at once
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

}  // namespace

static int runTool(int argc, char** argv) {
  using namespace obscal;
  using namespace obscal::tools;
  using Clock = lcm_bridge::LiveNode::Clock;
  CLI::App app{
      "obscal_lcm_live: calibrate the extrinsic T_body_sensor and the time offset live from LCM messages.\n"
      "Publishes obscal_lcm.calibration_status_t on --status-channel; on SIGINT/SIGTERM (or --idle-timeout)\n"
      "writes the result file (same schema as obscal_calibrate) and exits.\n"
      "Examples:\n"
      "  obscal_lcm_live --local-channel ODOM --global-channel MOCAP -o result.yaml\n"
      "  obscal_lcm_live --lcm-url 'file:///data/run.lcmlog?speed=0' --idle-timeout 1"};
  LiveConfig config;
  addOptions(app, config);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitTrusted : kExitBadInput;
  }

  installSignalHandlers();
  try {
    validate(config);
    const CalibratorOptions options = toCalibratorOptions(config);
    lcm::LCM lcm(config.lcm_url);
    if (!lcm.good()) throw InvalidArgument("LCM could not start with --lcm-url '" + config.lcm_url + "'");
    lcm_bridge::LiveNode node(lcm, config.live, options);
    if (!config.quiet) std::cerr << "obscal_lcm_live: listening; SIGINT or SIGTERM writes the result\n";

    const auto idle_timeout = std::chrono::duration<double>(config.idle_timeout_s);
    std::size_t last_reported = 0;
    while (!g_stop) {
      const std::chrono::milliseconds wait = node.tick(Clock::now());
      const int handled = lcm.handleTimeout(static_cast<int>(std::max<long long>(1, wait.count())));
      if (handled < 0 && !g_stop) {
        std::cerr << "obscal_lcm_live: the LCM provider stopped (end of a log file, or an error); finishing\n";
        break;
      }
      if (config.idle_timeout_s > 0 && node.messagesReceived() > 0 &&
          Clock::now() - node.lastMessageTime() > idle_timeout) {
        if (!config.quiet) std::cerr << "obscal_lcm_live: no message for " << config.idle_timeout_s << " s; finishing\n";
        break;
      }
      if (config.verbose && node.statusesPublished() != last_reported) {
        last_reported = node.statusesPublished();
        std::cerr << "status " << last_reported << ": " << node.messagesReceived() << " messages\n";
      }
    }

    const CalibrationEstimate estimate = node.finish();
    output::Document document = output::calibrationDocument(estimate, options);
    document["input"] = node.inputDocument(config.lcm_url);
    const std::string path = config.output.empty() ? (config.json ? "obscal_result.json" : "obscal_result.yaml")
                                                   : config.output;
    try {
      io::writeTextFileAtomically(path, config.json ? output::renderJson(document) : output::renderYaml(document));
      if (!config.report.empty()) {
        const std::string& global = node.sensor() == GlobalSensorKind::kPosition ? config.live.global_position_channel : config.live.global_channel;
        const std::string& body = node.body() == BodySensorKind::kImu ? config.live.imu_channel : config.live.local_channel;
        report::writeHtmlReport(config.report, report::liveReport("obscal_lcm_live",
                                                                  "obscal_lcm_live: " + body + " vs " + global,
                                                                  estimate, document["input"]));
      }
    } catch (const Error& e) {
      std::cerr << "obscal_lcm_live: " << e.what() << "\n";
      return kExitFailure;
    }
    if (!config.quiet) {
      std::cerr << "obscal_lcm_live: " << (estimate.allTrusted() ? "all parameters trusted" : "NOT all parameters trusted")
                << " (" << estimate.status << "); result written to " << path << "\n";
    }
    return estimate.allTrusted() ? kExitTrusted : kExitUntrusted;
  } catch (const InvalidArgument& e) {
    std::cerr << "obscal_lcm_live: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "obscal_lcm_live: " << e.what() << "\n";
    return kExitFailure;
  }
}

int main(int argc, char** argv) {
  return obscal::io::guardedMain("obscal_lcm_live", [&] { return runTool(argc, argv); });
}
