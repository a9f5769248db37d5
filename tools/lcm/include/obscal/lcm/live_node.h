// The live calibration node behind obscal_lcm_live: subscribes to the body channel (local odometry
// poses, or IMU readings when the calibrator's body_kind is kImu) and the global channel, counts
// every message as it arrives, feeds the Calibrator on a worker thread, and publishes
// calibration_status_t. Below, "local" is the body stream whichever it is.
//
// Contract
//   Two threads, and only the worker touches the Calibrator.
//   - The intake thread is the caller's: it runs the LCM loop (lcm.handleTimeout) and calls tick()
//     between handles. LCM's callbacks decode and count each message and queue it for the worker;
//     for a global message they then publish at once a status that counts it (counts.*_received),
//     carrying the latest estimate the worker has finished. tick() publishes a liveness status
//     when none went out for 1 / status_rate_hz seconds. Nothing on this thread waits for the
//     calibrator (a solve, a marginalisation, the initialisation, the split-half consistency
//     check: from milliseconds to seconds), so the latency from a global message to the status
//     that counts it is LCM's dispatch plus an encode, however long the worker is busy.
//   - The worker feeds the queued messages to the calibrator in arrival order, estimates, and
//     publishes every estimate at once.
//   Queue and back-pressure. No message is dropped once LCM has handed it over, and nothing pushes
//   back on the senders (UDP cannot be paced). LCM may hold up to 100000 messages per subscription
//   for the loop (its default, 30, drops whatever arrives while the loop thread is descheduled for
//   30 ms at 1 kHz); since the callbacks only decode and append to the worker's queue (a mutex held
//   for an append), the loop drains LCM at the arrival rate. The worker's queue is unbounded, and
//   bounded in practice by the worker's pace: it takes the whole queue at once, feeds all of it,
//   and then makes at most one estimate (capped at estimate_rate_hz), so estimates are coalesced
//   instead of queued and the worker never falls behind by more than its longest single step times
//   the input rate (the initialisation or a split-half check at 1.1 kHz: seconds, i.e. some 10^4
//   messages of ~0.5 kB). Only a calibrator whose add* calls alone took longer than the message
//   period could grow it without bound; a status shows that as received counts running ahead of
//   the calibrator's (accepted plus rejected), and messagesReceived() - messagesProcessed().
//   - Every message is counted on arrival (received; undecodable: LCM's decode failed; invalid
//     rotation: the quaternion is not a finite unit quaternion) and a refused one goes no further;
//     every other message goes to the calibrator, whose rejections (out of order, non-finite, bad
//     covariance, ...) the worker counts by reason per stream. No message can stop the node.
//   - A status's adapter counts are those at publication; its calibrator counts are those after
//     the worker's latest batch (so they may lag the received counts by the worker's backlog).
//   - The estimate changes only when the calibrator accepted a global message since the last one
//     (a local message alone adds no keyframe). The worker then estimates right after the batch of
//     queued messages that contained it, at most estimate_rate_hz times per second, and only once
//     the calibrator has initialised by itself (estimate() would force an early initialisation
//     from too little data). Intermediate estimates use ConsistencyRefresh::kIfStale: the
//     split-half check is rerun inside estimate() when the data have grown by a quarter, which
//     holds the worker (never the statuses) for seconds.
//   - A status carries the latest finished estimate: its estimate_sequence (0, 1, ...; -1 before
//     the first) and last_global_t_ns, the newest global stamp the calibrator had accepted when
//     that estimate was made (before the first estimate: after the worker's latest batch), never
//     newer. The first status carrying an estimate is the one the worker publishes as it finishes.
//     trust_changed marks a status whose trusted flags differ from the ones last published; the
//     sequence numbers count up in publication order, whichever thread publishes.
//   - finish() processes every queued message, stops the worker, estimates with everything
//     received (ConsistencyRefresh::kFresh, the offline tool's verdict), publishes that status and
//     returns the estimate. Call it from the intake thread once the LCM loop has stopped;
//     localCounts(), globalCounts() and inputDocument() are meant for after finish().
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
#include "obscal/lcm/message_conversion.h"
#include "obscal/output/result_document.h"
#include "obscal_lcm/calibration_status_t.hpp"

namespace obscal::lcm_bridge {

struct LiveOptions {
  std::string local_channel = "OBSCAL_LOCAL";                      // odometry poses (BodySensorKind::kOdometry)
  std::string imu_channel = "OBSCAL_IMU";                          // IMU readings (kImu)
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
  std::vector<std::string> first_issues;  // the first few reasons, verbatim, in arrival order
};

class LiveNode {
 public:
  using Clock = std::chrono::steady_clock;

  LiveNode(lcm::LCM& lcm, const LiveOptions& options, const CalibratorOptions& calibrator_options);
  ~LiveNode();
  LiveNode(const LiveNode&) = delete;
  LiveNode& operator=(const LiveNode&) = delete;

  // Intake thread. Rethrows a worker failure, publishes a liveness status when one is due, and
  // returns how long the LCM loop may wait before calling again.
  std::chrono::milliseconds tick(Clock::time_point now);
  CalibrationEstimate finish();

  StreamCounts localCounts() const { return merged(arrival_local_, fed_local_); }
  StreamCounts globalCounts() const { return merged(arrival_global_, fed_global_); }
  // Thread-safe: messages that arrived, and that were handled to the end (refused by the adapter,
  // or fed to the calibrator by the worker).
  std::size_t messagesReceived() const { return arrived_; }
  std::size_t messagesProcessed() const { return processed_; }
  Clock::time_point lastMessageTime() const { return Clock::time_point(Clock::duration(last_arrival_.load())); }
  std::size_t statusesPublished() const { return published_; }
  // Thread-safe: estimates made so far, and the wall time they took (the Ceres solves).
  std::size_t estimatesMade() const { return estimates_; }
  double estimateSeconds() const { return estimate_ns_.load() * 1e-9; }
  double longestEstimateSeconds() const { return longest_estimate_ns_.load() * 1e-9; }
  GlobalSensorKind sensor() const { return sensor_; }
  BodySensorKind body() const { return body_; }
  // The "input" section of the result document: channels and the per-stream counts.
  output::Document inputDocument(const std::string& lcm_url) const;

 private:
  // A received message on its way to the worker: decoded, or refused by the adapter (then only
  // its reason travels, so that first_issues keeps the arrival order).
  struct Queued {
    enum class Kind { kLocalPose, kImu, kGlobalPose, kGlobalPosition, kRefused };
    Kind kind = Kind::kRefused;
    bool global = false;
    PoseInput pose;          // kLocalPose, kGlobalPose
    ImuInput imu;            // kImu
    PositionInput position;  // kGlobalPosition
    std::string issue;       // kRefused: empty for an undecodable message
  };
  static StreamCounts merged(const StreamCounts& arrival, const StreamCounts& fed);

  // Intake thread.
  void receive(const lcm::ReceiveBuffer* buffer, bool global);
  void onLocal(const lcm::ReceiveBuffer* buffer, const std::string& channel);
  void onGlobal(const lcm::ReceiveBuffer* buffer, const std::string& channel);
  Queued decode(const lcm::ReceiveBuffer* buffer, bool global) const;
  // Either thread, status_mutex_ held: latest_ with the arrival counts; restarts the liveness period.
  void publishLocked();

  // Worker thread.
  void run();
  void feed(const Queued& item);
  void record(StreamCounts& stream, const MeasurementStatus& status, const MeasurementCounts& before);
  void afterBatch(Clock::time_point now);
  void estimateNow(ConsistencyRefresh refresh);
  // latest_ from the worker's state: the calibrator's counts, and the estimate if `estimated`.
  void updateLatest(bool estimated);
  bool estimateDue() const { return new_global_ && calibrator_.initialised(); }
  void stopWorker(bool drain);

  lcm::LCM& lcm_;
  LiveOptions options_;
  GlobalSensorKind sensor_;
  BodySensorKind body_;
  Calibrator calibrator_;
  std::vector<lcm::Subscription*> subscriptions_;

  // The worker's queue, shared by both threads.
  std::mutex queue_mutex_;
  std::condition_variable wake_;
  std::deque<Queued> queue_;
  bool stopping_ = false;
  std::exception_ptr worker_error_;

  // What is published, shared by both threads under status_mutex_ (never held during a
  // calibrator call): the latest estimate as a message with the calibrator's counts, the adapter's
  // counts (written by the intake thread), and the liveness and trust_changed bookkeeping.
  std::mutex status_mutex_;
  obscal_lcm::calibration_status_t latest_;
  StreamCounts arrival_local_, arrival_global_;  // received, undecodable, invalid_rotation
  std::array<bool, 3> published_trust_{};        // rotation, translation, time offset
  Clock::duration status_period_;
  Clock::time_point next_status_{};

  std::atomic<std::size_t> arrived_{0}, processed_{0}, published_{0}, estimates_{0};
  std::atomic<std::int64_t> estimate_ns_{0}, longest_estimate_ns_{0};
  std::atomic<Clock::rep> last_arrival_{0};

  // The worker's own state.
  StreamCounts fed_local_, fed_global_;  // accepted, rejections by reason, first_issues
  Timestamp last_global_t_ns_ = -1;      // newest global stamp the calibrator accepted
  Timestamp estimate_global_t_ns_ = -1;  // last_global_t_ns_ when estimate_ was formed
  bool new_global_ = false;              // a global message accepted since the last estimate
  CalibrationEstimate estimate_;
  Clock::duration estimate_period_;
  Clock::time_point next_estimate_{};
  std::thread worker_;
};

}  // namespace obscal::lcm_bridge
