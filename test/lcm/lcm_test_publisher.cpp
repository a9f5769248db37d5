// lcm_test_publisher: replays the simulated LCM test case (lcm_test_data.h) on an LCM URL, paced at
// --speed times real time (0: as fast as it can, a burst), optionally with faults. A test helper,
// run by lcm_live_test inside a private network namespace.
#include <chrono>
#include <iostream>
#include <thread>

#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include "lcm_test_data.h"

int main(int argc, char** argv) {
  using namespace obscal::test;
  CLI::App app{"lcm_test_publisher: replay the simulated LCM test case"};
  std::string url;
  double speed = 1.0;
  LcmCase c;
  Faults faults;
  app.add_option("--lcm-url", url, "LCM URL");
  app.add_option("--speed", speed, "multiple of real time; 0: no pacing");
  app.add_option("--duration", c.duration_s, "seconds of motion");
  app.add_option("--garbage-local", faults.garbage_local);
  app.add_option("--garbage-global", faults.garbage_global);
  app.add_option("--out-of-order-local", faults.out_of_order_local);
  app.add_option("--invalid-rotation-local", faults.invalid_rotation_local);
  app.add_option("--bad-covariance-global", faults.bad_covariance_global);
  CLI11_PARSE(app, argc, argv);

  lcm::LCM lcm(url);
  if (!lcm.good()) {
    std::cerr << "lcm_test_publisher: LCM could not start on '" << url << "'\n";
    return 2;
  }
  const std::vector<ReplayEvent> events = buildEvents(c, faults);
  const auto start = std::chrono::steady_clock::now();
  const obscal::Timestamp t0 = events.front().t_ns;
  for (const ReplayEvent& e : events) {
    if (speed > 0) {
      std::this_thread::sleep_until(start + std::chrono::nanoseconds(static_cast<long long>((e.t_ns - t0) / speed)));
    }
    if (lcm.publish(e.channel, e.data.data(), static_cast<unsigned>(e.data.size())) != 0) {
      std::cerr << "lcm_test_publisher: publish failed\n";
      return 1;
    }
  }
  std::cout << events.size() << "\n";
  return 0;
}
