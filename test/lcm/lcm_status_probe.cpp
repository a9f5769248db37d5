// lcm_status_probe: subscribes to the status channel and writes every calibration_status_t as one
// JSON line to --output (flushed at once), until SIGINT/SIGTERM or --max-seconds. A test helper.
#include <csignal>
#include <chrono>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>
#include <nlohmann/json.hpp>

#include "obscal_lcm/calibration_status_t.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;
extern "C" void onSignal(int) { g_stop = 1; }

nlohmann::json block(const obscal_lcm::parameter_status_t& p) {
  return {{"present", p.present != 0}, {"trusted", p.trusted != 0}, {"verdict", p.verdict}, {"stddev", p.stddev}};
}

struct Writer {
  std::ofstream out;
  void onStatus(const lcm::ReceiveBuffer*, const std::string&, const obscal_lcm::calibration_status_t* s) {
    nlohmann::json j;
    j["sequence"] = s->sequence;
    j["estimate_sequence"] = s->estimate_sequence;
    j["valid"] = s->valid != 0;
    j["status"] = s->status;
    j["all_trusted"] = s->all_trusted != 0;
    j["trust_changed"] = s->trust_changed != 0;
    j["last_global_t_ns"] = s->last_global_t_ns;
    j["translation"] = {s->translation[0], s->translation[1], s->translation[2]};
    j["orientation_xyzw"] = {s->orientation_xyzw[0], s->orientation_xyzw[1], s->orientation_xyzw[2], s->orientation_xyzw[3]};
    j["time_offset_s"] = s->time_offset_s;
    j["extrinsic_rotation"] = block(s->extrinsic_rotation);
    j["extrinsic_translation"] = block(s->extrinsic_translation);
    j["time_offset"] = block(s->time_offset);
    const auto& c = s->counts;
    j["counts"] = {{"local_received", c.local_received}, {"global_received", c.global_received},
                   {"local_undecodable", c.local_undecodable}, {"global_undecodable", c.global_undecodable},
                   {"rejected_invalid_rotation", c.rejected_invalid_rotation},
                   {"local_accepted", c.local_accepted}, {"global_accepted", c.global_accepted},
                   {"rejected_out_of_order", c.rejected_out_of_order},
                   {"rejected_bad_covariance", c.rejected_bad_covariance}};
    out << j.dump() << std::endl;
  }
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"lcm_status_probe: record calibration_status_t messages as JSON lines"};
  std::string url, channel = "OBSCAL_STATUS", output;
  double max_seconds = 30.0;
  app.add_option("--lcm-url", url);
  app.add_option("--channel", channel);
  app.add_option("--output", output)->required();
  app.add_option("--max-seconds", max_seconds);
  CLI11_PARSE(app, argc, argv);
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);

  lcm::LCM lcm(url);
  if (!lcm.good()) return 2;
  Writer writer;
  writer.out.open(output);
  lcm.subscribe(channel, &Writer::onStatus, &writer);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(max_seconds);
  while (!g_stop && std::chrono::steady_clock::now() < end) lcm.handleTimeout(50);
  return 0;
}
