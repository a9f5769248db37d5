// The live node's statuses against its estimates, in process over LCM's memq:// provider (no
// network). The first case is fed one global message at a time (the locals before it, then the
// global, then a wait until the node has processed them), so every batch the worker takes holds at
// most one global message and what must be published is known exactly, however loaded the
// machine; the second is fed unpaced, so the worker falls behind the intake as it may live.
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

// Splits a node's statuses into those published as a global message arrived (each counting one
// more global message than the status before it) and those carrying a new estimate (the first
// with its estimate_sequence). With the liveness period longer than the test there is no other kind.
struct StatusKinds {
  std::vector<std::size_t> arrivals, estimates;  // indices into the statuses
};

StatusKinds classify(const std::vector<obscal_lcm::calibration_status_t>& statuses) {
  StatusKinds kinds;
  int64_t globals = 0, estimate = -1;
  for (std::size_t k = 0; k < statuses.size(); ++k) {
    const obscal_lcm::calibration_status_t& s = statuses[k];
    const bool arrival = s.counts.global_received > globals;
    const bool new_estimate = s.estimate_sequence > estimate;
    EXPECT_NE(arrival, new_estimate) << "status " << k << ": an arrival status carries no new estimate, and each "
                                        "status is one of the two";
    EXPECT_LE(s.counts.global_received, globals + 1) << "status " << k << ": one status per global message";
    EXPECT_GE(s.estimate_sequence, estimate) << "status " << k;
    if (arrival) kinds.arrivals.push_back(k);
    if (new_estimate) kinds.estimates.push_back(k);
    globals = std::max(globals, s.counts.global_received);
    estimate = std::max(estimate, s.estimate_sequence);
  }
  return kinds;
}

// Properties every status stream has, however it was fed: consecutive sequence numbers, consecutive
// estimate numbers, a status counting each global message at once (before the calibrator has it:
// its estimate never includes that message, and the calibrator's counts never run ahead of the
// received ones), and an exact final count.
void expectStatusStreamInvariants(const std::vector<obscal_lcm::calibration_status_t>& statuses,
                                  const StatusKinds& kinds, const std::vector<Timestamp>& global_stamps,
                                  std::size_t locals, std::size_t estimates_made) {
  for (std::size_t k = 0; k < statuses.size(); ++k) {
    const obscal_lcm::message_counts_t& c = statuses[k].counts;
    EXPECT_EQ(statuses[k].sequence, static_cast<int64_t>(k));
    EXPECT_LE(c.local_accepted, c.local_received) << "status " << k;
    EXPECT_LE(c.global_accepted, c.global_received) << "status " << k;
  }
  ASSERT_EQ(kinds.arrivals.size(), global_stamps.size()) << "a status counting every global message";
  for (std::size_t g = 0; g < kinds.arrivals.size(); ++g) {
    const obscal_lcm::calibration_status_t& s = statuses[kinds.arrivals[g]];
    EXPECT_EQ(s.counts.global_received, static_cast<int64_t>(g + 1));
    EXPECT_LT(s.last_global_t_ns, global_stamps[g]) << "global " << g << ": its status carries an earlier estimate";
  }
  ASSERT_EQ(kinds.estimates.size(), estimates_made) << "every estimate published, each once";
  for (std::size_t e = 0; e < kinds.estimates.size(); ++e) {
    EXPECT_EQ(statuses[kinds.estimates[e]].estimate_sequence, static_cast<int64_t>(e));
  }
  const obscal_lcm::calibration_status_t& last = statuses.back();
  EXPECT_EQ(last.last_global_t_ns, global_stamps.back());
  EXPECT_EQ(last.counts.global_received, static_cast<int64_t>(global_stamps.size()));
  EXPECT_EQ(last.counts.local_received, static_cast<int64_t>(locals));
  EXPECT_EQ(last.counts.global_accepted, static_cast<int64_t>(global_stamps.size()));
  EXPECT_EQ(last.counts.local_accepted, static_cast<int64_t>(locals));
}

struct NodeRun {
  std::vector<obscal::test::ReplayEvent> events;
  std::vector<Timestamp> global_stamps;
  std::size_t locals = 0;
  std::vector<obscal_lcm::calibration_status_t> statuses;
  std::size_t estimates_made = 0;
  obscal::CalibrationEstimate final_estimate;
};

// Runs the node on the case over memq with its LCM loop on a thread, as obscal_lcm_live does.
// paced: each global message is published once the node has processed everything before it.
void runNode(NodeRun& run, bool paced) {
  obscal::test::LcmCase c;
  c.duration_s = 30.0;
  run.events = obscal::test::buildEvents(c);
  for (const auto& e : run.events) {
    if (e.global) run.global_stamps.push_back(e.t_ns);
    run.locals += e.global ? 0 : 1;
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
  for (const auto& e : run.events) {
    lcm.publish(e.channel, e.data.data(), static_cast<unsigned>(e.data.size()));
    ++published;
    if (paced && e.global) {
      ASSERT_TRUE(waitFor([&] { return node.messagesProcessed() == published; }, 60s));
    }
  }
  ASSERT_TRUE(waitFor([&] { return node.messagesProcessed() == run.events.size(); }, 60s));
  stop = true;
  loop.join();
  // finish() lets the worker complete (and publish) an estimate still running, then publishes the
  // final one; this thread now receives what the loop did not.
  run.final_estimate = node.finish();
  for (int i = 0; i < 100 && recorder.size() < node.statusesPublished(); ++i) lcm.handleTimeout(100);
  ASSERT_EQ(recorder.size(), node.statusesPublished());
  run.statuses = recorder.statuses;
  run.estimates_made = node.estimatesMade();
}

// Once the calibrator has initialised, each accepted global message is followed by exactly one
// estimate, published at once with that message's stamp; the other statuses are those published
// as each global message arrived (the liveness period is longer than the test), and the final
// status includes the last global message.
TEST(LiveNodeTest, PublishesEveryEstimateWithTheGlobalStampItWasMadeWith) {
  NodeRun run;
  runNode(run, true);
  if (HasFatalFailure()) return;
  const std::vector<obscal_lcm::calibration_status_t>& statuses = run.statuses;
  const StatusKinds kinds = classify(statuses);
  expectStatusStreamInvariants(statuses, kinds, run.global_stamps, run.locals, run.estimates_made);
  if (HasFatalFailure()) return;

  ASSERT_GE(kinds.estimates.size(), 50u) << "the calibrator must initialise itself well before the end of the 30 s";
  // The estimates carry consecutive global stamps up to the last one.
  const std::vector<Timestamp>& global_stamps = run.global_stamps;
  const auto estimate = [&](std::size_t e) -> const obscal_lcm::calibration_status_t& { return statuses[kinds.estimates[e]]; };
  const auto first = std::find(global_stamps.begin(), global_stamps.end(), estimate(0).last_global_t_ns);
  ASSERT_NE(first, global_stamps.end());
  const std::size_t offset = static_cast<std::size_t>(first - global_stamps.begin());
  ASSERT_EQ(offset + kinds.estimates.size() - 1, global_stamps.size()) << "an estimate for every global message";
  for (std::size_t e = 0; e + 1 < kinds.estimates.size(); ++e) {
    EXPECT_EQ(estimate(e).last_global_t_ns, global_stamps[offset + e]) << "estimate " << e;
    EXPECT_TRUE(estimate(e).valid) << estimate(e).status;
  }
  // Before the first estimate the statuses say what the calibrator waits for.
  for (std::size_t k = 0; k < kinds.estimates.front(); ++k) {
    EXPECT_FALSE(statuses[k].valid) << "status " << k;
    EXPECT_EQ(statuses[k].estimate_sequence, -1) << "status " << k;
  }
  const obscal_lcm::calibration_status_t& last = statuses.back();
  EXPECT_TRUE(run.final_estimate.valid) << run.final_estimate.status;
  EXPECT_EQ(static_cast<bool>(last.all_trusted), run.final_estimate.allTrusted());
}

// Fed unpaced (the whole case in a burst), the worker falls behind the intake: the node still
// publishes a status counting each global message as it arrives, carrying an older estimate, and
// every estimate the worker makes; nothing is lost and the final estimate has everything.
TEST(LiveNodeTest, CountsEveryGlobalMessageAtOnceWhileTheWorkerIsBehind) {
  NodeRun run;
  runNode(run, false);
  if (HasFatalFailure()) return;
  const StatusKinds kinds = classify(run.statuses);
  expectStatusStreamInvariants(run.statuses, kinds, run.global_stamps, run.locals, run.estimates_made);
  if (HasFatalFailure()) return;
  ASSERT_TRUE(run.final_estimate.valid) << run.final_estimate.status;
  EXPECT_TRUE(run.final_estimate.allTrusted()) << run.final_estimate.status;
  EXPECT_EQ(static_cast<bool>(run.statuses.back().all_trusted), run.final_estimate.allTrusted());
}

}  // namespace
