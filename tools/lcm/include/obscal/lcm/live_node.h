// The live calibration node behind obscal_lcm_live: subscribes to the local and global channels,
// feeds every message to the Calibrator as it arrives, and publishes calibration_status_t.
//
// Contract
//   The caller runs the LCM loop (lcm.handleTimeout) on one thread and calls tick() between
//   handles. LCM may queue up to 100000 messages per subscription for that loop (its default, 30,
//   drops messages whenever the loop thread is descheduled briefly). LCM's callbacks only copy
//   each message into a queue; a worker thread owned by the node
//   decodes, feeds the calibrator, estimates and publishes. So a long calibrator step (the
//   initialisation, a marginalisation) never stops the LCM thread from draining its socket, and a
//   UDP receive buffer does not overflow behind it.
//   - Every message is counted on arrival. A message LCM cannot decode, or whose quaternion is not a
//     finite unit quaternion, is counted by reason and dropped; every other message goes to the
//     calibrator, whose rejections (out of order, non-finite, bad covariance, ...) are counted by
//     reason per stream. No message can stop the node.
//   - The estimate changes only when the calibrator accepted a global message since the last one
//     (a local message alone adds no keyframe). The worker then estimates right after the batch of
//     queued messages that contained it, at most estimate_rate_hz times per second, and only once
//     the calibrator has initialised by itself (estimate() would force an early initialisation
//     from too little data). Messages that arrive during an estimate (a Ceres solve) wait in the
//     queue and are processed together before the next one, so estimates never fall behind the
//     input: at most one per batch, however slow the solve.
//   - Every estimate is published at once. A status also goes out when none was published for
//     1 / status_rate_hz seconds (liveness: the latest estimate with the current counts), and
//     trust_changed marks a status whose trusted flags differ from the ones last published.
//   - A status's last_global_t_ns is the newest global stamp the calibrator had accepted when its
//     estimate was made (before the first estimate: when the status was formed), never newer.
//   - finish() processes every queued message, stops the worker, estimates with everything
//     received, publishes that status and returns the estimate. localCounts(), globalCounts() and
//     inputDocument() are meant for after finish().
//   An exception in the worker (the calibrator failing) stops it and is rethrown from the next
//   tick() or from finish(). Invalid options throw InvalidArgument from the constructor.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "obscal/calib/calibrator.h"
#include "obscal/output/result_document.h"
#include "obscal_lcm/calibration_status_t.hpp"

namespace obscal::lcm_bridge {

struct LiveOptions {
  std::string local_channel = "OBSCAL_LOCAL";
  std::string global_channel = "OBSCAL_GLOBAL";                    // poses (GlobalSensorKind::kPose)
  std::string global_position_channel = "OBSCAL_GLOBAL_POSITION";  // positions (kPosition)
  std::string status_channel = "OBSCAL_STATUS";
  double status_rate_hz = 1.0;
  double estimate_rate_hz = 100.0;  // a cap: estimates follow accepted global messages
};

// What happened to the messages of one stream, by reason.
struct StreamCounts {
  std::size_t received = 0;
  std::size_t undecodable = 0;
  std::size_t invalid_rotation = 0;
  std::size_t accepted = 0;
  std::size_t non_finite = 0;
  std::size_t out_of_order = 0;
  std::size_t bad_covariance = 0;
  std::vector<std::string> first_issues;  // the first few reasons, verbatim
};

class LiveNode {
 public:
  using Clock = std::chrono::steady_clock;

  LiveNode(lcm::LCM& lcm, const LiveOptions& options, const CalibratorOptions& calibrator_options);
  ~LiveNode();
  LiveNode(const LiveNode&) = delete;
  LiveNode& operator=(const LiveNode&) = delete;

  // Rethrows a worker failure; returns how long the LCM loop may wait before calling again.
  std::chrono::milliseconds tick(Clock::time_point now);
  CalibrationEstimate finish();

  const StreamCounts& localCounts() const { return local_; }
  const StreamCounts& globalCounts() const { return global_; }
  // Thread-safe: messages that arrived (queued) and that the worker has processed.
  std::size_t messagesReceived() const { return arrived_; }
  std::size_t messagesProcessed() const { return processed_; }
  Clock::time_point lastMessageTime() const { return Clock::time_point(Clock::duration(last_arrival_.load())); }
  std::size_t statusesPublished() const { return published_; }
  // Thread-safe: estimates made so far, and the wall time they took (the Ceres solves).
  std::size_t estimatesMade() const { return estimates_; }
  double estimateSeconds() const { return estimate_ns_.load() * 1e-9; }
  double longestEstimateSeconds() const { return longest_estimate_ns_.load() * 1e-9; }
  GlobalSensorKind sensor() const { return sensor_; }
  // The "input" section of the result document: channels and the per-stream counts.
  output::Document inputDocument(const std::string& lcm_url) const;

 private:
  struct Raw {
    bool global = false;
    std::vector<std::uint8_t> bytes;
  };
  void enqueue(const lcm::ReceiveBuffer* buffer, bool global);
  void onLocal(const lcm::ReceiveBuffer* buffer, const std::string& channel);
  void onGlobal(const lcm::ReceiveBuffer* buffer, const std::string& channel);
  void run();  // the worker
  void process(const Raw& raw);
  void processLocal(const Raw& raw);
  void processGlobal(const Raw& raw);
  void record(StreamCounts& stream, const MeasurementStatus& status, const MeasurementCounts& before);
  void schedule(Clock::time_point now);
  Clock::time_point nextDue() const;
  void estimateNow(ConsistencyRefresh refresh);
  void publish();  // the latest estimate with the current counts; restarts the liveness period
  void stopWorker(bool drain);

  lcm::LCM& lcm_;
  LiveOptions options_;
  GlobalSensorKind sensor_;
  Calibrator calibrator_;
  std::vector<lcm::Subscription*> subscriptions_;

  // Shared between the LCM thread and the worker.
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Raw> queue_;
  bool stopping_ = false;
  std::exception_ptr worker_error_;
  std::atomic<std::size_t> arrived_{0}, processed_{0}, published_{0}, estimates_{0};
  std::atomic<std::int64_t> estimate_ns_{0}, longest_estimate_ns_{0};
  std::atomic<Clock::rep> last_arrival_{0};

  // The worker's own state.
  StreamCounts local_, global_;
  Timestamp last_global_t_ns_ = -1;      // newest global stamp the calibrator accepted
  Timestamp estimate_global_t_ns_ = -1;  // last_global_t_ns_ when estimate_ was formed
  bool new_global_ = false;              // a global message accepted since the last estimate
  CalibrationEstimate estimate_;
  std::array<bool, 3> published_trust_{};  // rotation, translation, time offset
  Clock::duration estimate_period_, status_period_;
  Clock::time_point next_estimate_{}, next_status_{};
  std::thread worker_;
};

}  // namespace obscal::lcm_bridge
