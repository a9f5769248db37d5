// The live node's statuses against its estimates, in process over LCM's memq:// provider (no
// network). The case is fed one global message at a time (the locals before it, then the global,
// then a wait until the node has processed them), so every batch the worker takes holds at most
// one global message and what must be published is known exactly, however loaded the machine.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include "lcm_test_data.h"
#include "obscal/lcm/live_node.h"

namespace {

using obscal::Timestamp;
using namespace std::chrono_literals;

struct StatusRecorder {
  std::mutex mutex;
  std::vector<obscal_lcm::calibration_status_t> statuses;
  void onStatus(const lcm::ReceiveBuffer*, const std::string&, const obscal_lcm::calibration_status_t* s) {
    std::lock_guard<std::mutex> lock(mutex);
    statuses.push_back(*s);
  }
  std::size_t size() {
    std::lock_guard<std::mutex> lock(mutex);
    return statuses.size();
  }
};

template <typename Condition>
bool waitFor(Condition condition, std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!condition()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(1ms);
  }
  return true;
}

// Once the calibrator has initialised, each accepted global message is followed by exactly one
// estimate, published at once with that message's stamp; nothing is published without a new
// estimate (the liveness period is longer than the test), and the final status includes the last
// global message.
TEST(LiveNodeTest, PublishesEveryEstimateWithTheGlobalStampItWasMadeWith) {
  obscal::test::LcmCase c;
  c.duration_s = 30.0;
  const std::vector<obscal::test::ReplayEvent> events = obscal::test::buildEvents(c);
  std::vector<Timestamp> global_stamps;
  for (const auto& e : events) {
    if (e.global) global_stamps.push_back(e.t_ns);
  }

  lcm::LCM lcm("memq://");
  ASSERT_TRUE(lcm.good());
  obscal::CalibratorOptions options;
  options.local_rotation_noise_rad_per_sqrt_s = std::sqrt(2.0 * c.global_rate_hz) * c.local_rotation_sigma_rad;
  options.local_translation_noise_m_per_sqrt_s = std::sqrt(2.0 * c.global_rate_hz) * c.local_position_sigma_m;
  obscal::lcm_bridge::LiveOptions live;
  live.status_rate_hz = 1e-4;    // liveness: not within the test
  live.estimate_rate_hz = 1e6;   // no cap
  obscal::lcm_bridge::LiveNode node(lcm, live, options);
  StatusRecorder recorder;
  lcm.subscribe(live.status_channel, &StatusRecorder::onStatus, &recorder);

  std::atomic<bool> stop{false};
  std::thread loop([&] {
    while (!stop) {
      node.tick(obscal::lcm_bridge::LiveNode::Clock::now());
      lcm.handleTimeout(5);
    }
  });
  std::size_t published = 0;
  for (const auto& e : events) {
    lcm.publish(e.channel, e.data.data(), static_cast<unsigned>(e.data.size()));
    ++published;
    if (e.global) {
      ASSERT_TRUE(waitFor([&] { return node.messagesProcessed() == published; }, 60s));
    }
  }
  ASSERT_TRUE(waitFor([&] { return node.messagesProcessed() == events.size(); }, 60s));
  stop = true;
  loop.join();
  // finish() lets the worker complete (and publish) an estimate still running, then publishes the
  // final one; this thread now receives what the loop did not.
  const obscal::CalibrationEstimate final_estimate = node.finish();
  for (int i = 0; i < 100 && recorder.size() < node.statusesPublished(); ++i) lcm.handleTimeout(100);
  ASSERT_EQ(recorder.size(), node.statusesPublished());

  const std::vector<obscal_lcm::calibration_status_t>& statuses = recorder.statuses;
  ASSERT_GE(statuses.size(), 50u) << "the calibrator must initialise itself well before the end of the 30 s";
  EXPECT_EQ(node.estimatesMade(), statuses.size()) << "one status per estimate, none without";
  // The live statuses carry consecutive global stamps up to the last one.
  const auto first = std::find(global_stamps.begin(), global_stamps.end(), statuses.front().last_global_t_ns);
  ASSERT_NE(first, global_stamps.end());
  const std::size_t offset = static_cast<std::size_t>(first - global_stamps.begin());
  ASSERT_EQ(offset + statuses.size() - 1, global_stamps.size()) << "a status for every global message";
  for (std::size_t k = 0; k + 1 < statuses.size(); ++k) {
    EXPECT_EQ(statuses[k].last_global_t_ns, global_stamps[offset + k]) << "status " << k;
    EXPECT_TRUE(statuses[k].valid) << statuses[k].status;
    EXPECT_EQ(statuses[k].sequence, static_cast<int64_t>(k));
  }
  const obscal_lcm::calibration_status_t& last = statuses.back();
  EXPECT_EQ(last.last_global_t_ns, global_stamps.back());
  EXPECT_EQ(last.counts.global_received, static_cast<int64_t>(global_stamps.size()));
  EXPECT_TRUE(final_estimate.valid) << final_estimate.status;
  EXPECT_EQ(static_cast<bool>(last.all_trusted), final_estimate.allTrusted());
}

}  // namespace
