// The live calibration node behind obscal_lcm_live: subscribes to the local and global channels,
// feeds every message to the Calibrator as it arrives, and publishes calibration_status_t.
//
// Contract
//   The node never blocks and owns no thread: the caller runs the LCM loop (lcm.handleTimeout) and
//   calls tick() between handles; tick() runs the work that is due and returns how long the loop
//   may wait before calling it again.
//   - Every message is counted on arrival. A message LCM cannot decode, or whose quaternion is not a
//     finite unit quaternion, is counted by reason and dropped; every other message goes to the
//     calibrator, whose rejections (out of order, non-finite, bad covariance, ...) are counted by
//     reason per stream. No message can stop the node.
//   - The calibrator is asked for an estimate at most estimate_rate_hz times per second, and only
//     when messages arrived since the last one. A status goes out every 1 / status_rate_hz seconds
//     (with the latest estimate) and immediately after an estimate whose trusted flags differ from
//     the ones last published (trust_changed = true).
//   - finish() estimates with everything received, publishes that status and returns the estimate.
//   An exception escaping the calibrator inside an LCM callback is kept (it must not unwind through
//   LCM's C dispatcher) and rethrown from the next tick() or finish().
//   Invalid options throw InvalidArgument from the constructor.
#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <exception>
#include <string>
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
  double estimate_rate_hz = 2.0;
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

  std::chrono::milliseconds tick(Clock::time_point now);
  CalibrationEstimate finish();

  const StreamCounts& localCounts() const { return local_; }
  const StreamCounts& globalCounts() const { return global_; }
  std::size_t messagesReceived() const { return local_.received + global_.received; }
  Clock::time_point lastMessageTime() const { return last_message_; }
  std::size_t statusesPublished() const { return static_cast<std::size_t>(sequence_); }
  bool positionSensor() const { return position_sensor_; }
  // The "input" section of the result document: channels and the per-stream counts.
  output::Document inputDocument(const std::string& lcm_url) const;

 private:
  void onLocal(const lcm::ReceiveBuffer* buffer, const std::string& channel);
  void onGlobal(const lcm::ReceiveBuffer* buffer, const std::string& channel);
  void received(StreamCounts& stream);
  void record(StreamCounts& stream, const MeasurementStatus& status, const MeasurementCounts& before);
  void estimateNow();
  void publish(bool trust_changed);
  void rethrowPending();

  lcm::LCM& lcm_;
  LiveOptions options_;
  bool position_sensor_;
  Calibrator calibrator_;
  std::vector<lcm::Subscription*> subscriptions_;

  StreamCounts local_, global_;
  Timestamp last_global_t_ns_ = -1;
  Clock::time_point last_message_{};
  bool dirty_ = false;  // messages arrived since the last estimate

  CalibrationEstimate estimate_;
  std::array<bool, 3> published_trust_{};  // rotation, translation, time offset
  Clock::duration estimate_period_, status_period_;
  Clock::time_point next_estimate_{}, next_status_{};
  long long sequence_ = 0;
  std::exception_ptr pending_error_;
};

}  // namespace obscal::lcm_bridge
