// lcm_bench: feeds the live node (obscal/lcm/live_node.h, the loop of obscal_lcm_live) a general
// motion at --local-rate / --global-rate in real time and reports
//   - drops: messages published minus messages the node received (memq never drops; over UDP the
//     kernel or LCM's receive buffer may);
//   - lag: how long after the last message the node had received everything (it keeps up when this
//     stays near zero), and the largest backlog of the node's worker;
//   - latency from publishing global message k to receiving the first status that counts it
//     (counts.global_received > k: issue 11's target, p99 <= 5 ms at 1 kHz + 100 Hz), and to the
//     first status whose estimate includes it (last_global_t_ns >= t_k, i.e. made after the
//     calibrator had accepted message k), each as median, 99th percentile and max, overall and
//     for the messages sent after the first valid estimate;
//   - how many estimates the node made and how long they took (the Ceres solves behind the latency);
//   - the load average, since the machine may be shared.
// --udpm re-runs the bench inside `unshare -n` (a private network namespace with only a loopback)
// over udpm://; it refuses to run over UDP if it sees any other interface.
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include "lcm_test_data.h"
#include "obscal/lcm/live_node.h"

namespace {

using Clock = std::chrono::steady_clock;
using obscal::Timestamp;

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::min<double>(v.size() - 1, std::floor(p * (v.size() - 1) + 0.5)))];
}

struct ReceivedStatus {
  Clock::time_point arrival;
  Timestamp last_global_t_ns;  // what its estimate includes
  int64_t global_received;     // what it counts
};

struct StatusLog {
  std::mutex mutex;
  std::vector<ReceivedStatus> received;
  Clock::time_point first_valid = Clock::time_point::max();
  void onStatus(const lcm::ReceiveBuffer*, const std::string&, const obscal_lcm::calibration_status_t* s) {
    std::lock_guard<std::mutex> lock(mutex);
    received.push_back({Clock::now(), s->last_global_t_ns, s->counts.global_received});
    if (s->valid && first_valid == Clock::time_point::max()) first_valid = Clock::now();
  }
};

// Latency of each global message k to the first status (in arrival order) for which
// includes(status, k) holds; all messages, and those sent after the first valid estimate.
struct Latencies {
  std::vector<double> all_ms, steady_ms;
  double max_at_s = NAN;  // when the slowest message was sent, s after the first global one
};

template <typename Includes>
Latencies latencies(const StatusLog& statuses, const std::vector<Clock::time_point>& global_sent, Includes includes) {
  Latencies out;
  double slowest_ms = -1.0;
  std::size_t s = 0;
  for (std::size_t k = 0; k < global_sent.size(); ++k) {
    while (s < statuses.received.size() &&
           (!includes(statuses.received[s], k) || statuses.received[s].arrival < global_sent[k])) {
      ++s;
    }
    if (s == statuses.received.size()) break;
    const double ms = std::chrono::duration<double, std::milli>(statuses.received[s].arrival - global_sent[k]).count();
    if (ms > slowest_ms) {
      slowest_ms = ms;
      out.max_at_s = std::chrono::duration<double>(global_sent[k] - global_sent.front()).count();
    }
    out.all_ms.push_back(ms);
    if (global_sent[k] > statuses.first_valid) out.steady_ms.push_back(ms);
  }
  return out;
}

void printLatencies(const char* what, const Latencies& l) {
  std::printf("  global -> %s: over %zu messages median %.2f ms, p95 %.2f ms, p99 %.2f ms, max %.1f ms (sent at "
              "%.1f s); after the first valid estimate (%zu): median %.2f ms, p95 %.2f ms, p99 %.2f ms\n",
              what, l.all_ms.size(), percentile(l.all_ms, 0.5), percentile(l.all_ms, 0.95), percentile(l.all_ms, 0.99),
              l.all_ms.empty() ? NAN : *std::max_element(l.all_ms.begin(), l.all_ms.end()), l.max_at_s, l.steady_ms.size(),
              percentile(l.steady_ms, 0.5), percentile(l.steady_ms, 0.95), percentile(l.steady_ms, 0.99));
}

std::string loadAverage() {
  double load[3] = {NAN, NAN, NAN};
  if (getloadavg(load, 3) < 0) return "unknown";
  char text[64];
  std::snprintf(text, sizeof(text), "%.1f %.1f %.1f", load[0], load[1], load[2]);
  return text;
}

bool onlyLoopback() { return std::system("[ \"$(ip -o link show | wc -l)\" = 1 ]") == 0; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"lcm_bench: sustained input rate and global-to-status latency of obscal_lcm's live node"};
  // 40 s: in this case the calibrator's time-offset search settles (and it initialises) after
  // about 20 s of data, so the second half measures the live estimates.
  double local_rate = 1000.0, global_rate = 100.0, duration = 40.0;
  double status_rate = 10.0, estimate_rate = obscal::lcm_bridge::LiveOptions().estimate_rate_hz;
  bool udpm = false, in_namespace = false, no_consistency_check = false;
  app.add_option("--local-rate", local_rate, "local messages per second")->capture_default_str();
  app.add_option("--global-rate", global_rate, "global messages per second")->capture_default_str();
  app.add_option("--duration", duration, "seconds of real-time input")->capture_default_str();
  app.add_option("--status-rate", status_rate, "node's status rate")->capture_default_str();
  app.add_option("--estimate-rate", estimate_rate, "node's estimate rate")->capture_default_str();
  app.add_flag("--no-consistency-check", no_consistency_check,
               "switch the calibrator's split-half check off, to see the latency without its replays");
  app.add_flag("--udpm", udpm, "UDP multicast inside a private network namespace instead of memq://");
  app.add_flag("--in-namespace", in_namespace)->group("");  // internal: set by the re-exec below
  CLI11_PARSE(app, argc, argv);

  if (udpm && !in_namespace) {
    std::string command = "unshare -n sh -c '[ \"$(ip -o link show | wc -l)\" = 1 ] || exit 92; "
                          "ip link set lo up && ip link set lo multicast on && ip route add 224.0.0.0/4 dev lo && exec";
    for (int i = 0; i < argc; ++i) command += std::string(" ") + argv[i];
    command += " --in-namespace'";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
  }
  if (udpm && !onlyLoopback()) {
    std::cerr << "lcm_bench: not in a private network namespace; refusing to send multicast\n";
    return 2;
  }

  obscal::test::LcmCase c;
  c.duration_s = duration;
  c.local_rate_hz = local_rate;
  c.global_rate_hz = global_rate;
  const std::vector<obscal::test::ReplayEvent> events = obscal::test::buildEvents(c);
  std::vector<Timestamp> global_stamps;
  for (const auto& e : events) if (e.global) global_stamps.push_back(e.t_ns);
  std::vector<Clock::time_point> global_sent(global_stamps.size());

  const std::string url = udpm ? "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4194304" : "memq://";
  lcm::LCM node_lcm(url);
  // memq delivers only within one LCM instance; over UDP the publisher has its own socket.
  std::unique_ptr<lcm::LCM> own_publisher = udpm ? std::make_unique<lcm::LCM>(url) : nullptr;
  lcm::LCM& publisher = udpm ? *own_publisher : node_lcm;
  if (!node_lcm.good() || !publisher.good()) {
    std::cerr << "lcm_bench: LCM did not start on " << url << "\n";
    return 2;
  }

  obscal::CalibratorOptions options;
  options.local_rotation_noise_rad_per_sqrt_s = std::sqrt(2.0 * global_rate) * c.local_rotation_sigma_rad;
  options.local_translation_noise_m_per_sqrt_s = std::sqrt(2.0 * global_rate) * c.local_position_sigma_m;
  options.consistency_check = !no_consistency_check;
  obscal::lcm_bridge::LiveOptions live;
  live.status_rate_hz = status_rate;
  live.estimate_rate_hz = estimate_rate;
  obscal::lcm_bridge::LiveNode node(node_lcm, live, options);
  StatusLog statuses;
  node_lcm.subscribe(live.status_channel, &StatusLog::onStatus, &statuses);

  // The node's LCM loop (as in obscal_lcm_live) on its own thread; it also samples the worker's
  // backlog (messages arrived but not yet processed).
  std::atomic<bool> stop{false};
  std::size_t max_backlog = 0;
  std::thread loop([&] {
    while (!stop) {
      const auto wait = node.tick(Clock::now());
      node_lcm.handleTimeout(static_cast<int>(std::max<long long>(1, std::min<long long>(10, wait.count()))));
      max_backlog = std::max(max_backlog, node.messagesReceived() - node.messagesProcessed());
    }
  });

  const auto start = Clock::now() + std::chrono::milliseconds(200);
  const Timestamp t0 = events.front().t_ns;
  std::size_t g = 0;
  for (const auto& e : events) {
    std::this_thread::sleep_until(start + std::chrono::nanoseconds(e.t_ns - t0));
    if (e.global) global_sent[g++] = Clock::now();
    publisher.publish(e.channel, e.data.data(), static_cast<unsigned>(e.data.size()));
  }
  const std::string load_during = loadAverage();
  const auto published = Clock::now();
  // Generous: a split-half consistency check inside an estimate can hold the worker for seconds.
  // Over UDP a datagram the kernel dropped never arrives: then done once everything received is
  // processed and nothing arrived for 0.5 s.
  const auto caught_up = [&] {
    if (node.messagesProcessed() >= events.size()) return true;
    return node.messagesProcessed() == node.messagesReceived() &&
           Clock::now() - node.lastMessageTime() > std::chrono::milliseconds(500);
  };
  while (!caught_up() && Clock::now() - published < std::chrono::seconds(30)) {
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  const double lag_ms = std::chrono::duration<double, std::milli>(Clock::now() - published).count();
  std::this_thread::sleep_for(std::chrono::duration<double>(2.0 / status_rate));
  stop = true;
  loop.join();
  const std::size_t estimates_during = node.estimatesMade(), statuses_during = node.statusesPublished();
  const double estimate_s_during = node.estimateSeconds(), longest_s_during = node.longestEstimateSeconds();

  Latencies counted, estimated;
  {
    std::lock_guard<std::mutex> lock(statuses.mutex);
    counted = latencies(statuses, global_sent, [](const ReceivedStatus& s, std::size_t k) {
      return s.global_received > static_cast<int64_t>(k);
    });
    estimated = latencies(statuses, global_sent, [&](const ReceivedStatus& s, std::size_t k) {
      return s.last_global_t_ns >= global_stamps[k];
    });
  }
  const obscal::CalibrationEstimate estimate = node.finish();
  std::printf("transport %s, %.0f Hz local + %.0f Hz global for %.0f s, status %.0f Hz, estimate %.0f Hz%s\n",
              udpm ? "udpm (private netns)" : "memq", local_rate, global_rate, duration, status_rate, estimate_rate,
              no_consistency_check ? ", no split-half check" : "");
  std::printf("  published %zu, received %zu, dropped %zu; all processed %.1f ms after the last was sent "
              "(30000 = gave up); largest backlog %zu messages\n",
              events.size(), node.messagesReceived(), events.size() - node.messagesReceived(), lag_ms, max_backlog);
  if (statuses.first_valid != Clock::time_point::max()) {
    std::printf("  first valid estimate received %.1f s after the first global message was sent\n",
                std::chrono::duration<double>(statuses.first_valid - global_sent.front()).count());
  }
  printLatencies("first status counting it", counted);
  printLatencies("first status whose estimate includes it", estimated);
  std::printf("  %zu estimates during the run, mean %.1f ms, longest %.1f ms; %zu statuses; load average %s\n",
              estimates_during, 1e3 * estimate_s_during / std::max<std::size_t>(1, estimates_during),
              1e3 * longest_s_during, statuses_during, load_during.c_str());
  std::printf("  final: %s, all trusted %s\n", estimate.status.c_str(), estimate.allTrusted() ? "yes" : "no");
  return 0;
}
