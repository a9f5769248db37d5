#include "obscal/lcm/live_node.h"
#include "obscal/lcm/safe_decode.h"

#include <algorithm>
#include <cmath>

#include "obscal/core/errors.h"
#include "obscal_lcm/imu_with_covariance_t.hpp"
#include "obscal_lcm/pose_with_covariance_t.hpp"
#include "obscal_lcm/position_with_covariance_t.hpp"

namespace obscal::lcm_bridge {
namespace {

constexpr std::size_t kIssuesKept = 5;
// Upper bound on how long the loop may sleep, so that a stop flag is seen promptly.
constexpr std::chrono::milliseconds kMaxWait{100};
// Messages LCM may hold for a subscription until the loop handles them. LCM's default of 30 drops
// whatever arrives while the loop thread is descheduled for 30 ms at 1 kHz (seen on a loaded
// machine: 154 to 981 of 43998 over udpm); LCM's own receive buffers (about 1 MB) still bound it.
constexpr int kSubscriptionQueueCapacity = 100000;

LiveNode::Clock::duration periodOf(double rate_hz, const char* option) {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz)) {
    throw InvalidArgument(std::string(option) + " must be a positive rate in Hz");
  }
  return std::chrono::duration_cast<LiveNode::Clock::duration>(std::chrono::duration<double>(1.0 / rate_hz));
}

void keepIssue(StreamCounts& stream, const std::string& issue) {
  if (stream.first_issues.size() < kIssuesKept) stream.first_issues.push_back(issue);
}

// The trusted flags a status announces: rotation, translation, time offset (false when absent or
// when the estimate is not valid, where toStatusMessage leaves every block absent).
std::array<bool, 3> trustOf(const obscal_lcm::calibration_status_t& s) {
  return {s.valid && s.extrinsic_rotation.trusted, s.valid && s.extrinsic_translation.trusted,
          s.valid && s.time_offset.trusted};
}

void setCalibratorCounts(const MeasurementCounts& c, obscal_lcm::message_counts_t& m) {
  m.local_accepted = static_cast<int64_t>(c.local_accepted);
  m.global_accepted = static_cast<int64_t>(c.global_accepted);
  m.rejected_non_finite = static_cast<int64_t>(c.rejected_non_finite);
  m.rejected_out_of_order = static_cast<int64_t>(c.rejected_out_of_order);
  m.rejected_bad_covariance = static_cast<int64_t>(c.rejected_bad_covariance);
  m.rejected_outside_local_span = static_cast<int64_t>(c.rejected_outside_local_span);
  m.rejected_in_local_gap = static_cast<int64_t>(c.rejected_in_local_gap);
  m.keyframes = static_cast<int64_t>(c.keyframes);
  m.marginalized = static_cast<int64_t>(c.marginalized);
}

output::Document streamDocument(const std::string& channel, const StreamCounts& s) {
  output::Document d;
  d["channel"] = channel;
  d["messages"] = s.received;
  d["used"] = s.accepted;
  d["rejected"] = {{"undecodable", s.undecodable},     {"invalid_rotation", s.invalid_rotation},
                   {"non_finite", s.non_finite},       {"out_of_order", s.out_of_order},
                   {"bad_covariance", s.bad_covariance}};
  if (!s.first_issues.empty()) d["first_issues"] = s.first_issues;
  return d;
}

}  // namespace

LiveNode::LiveNode(lcm::LCM& lcm, const LiveOptions& options, const CalibratorOptions& calibrator_options)
    : lcm_(lcm),
      options_(options),
      sensor_(calibrator_options.global_kind),
      body_(calibrator_options.body_kind),
      calibrator_(calibrator_options),
      status_period_(periodOf(options.status_rate_hz, "status rate")),
      estimate_period_(periodOf(options.estimate_rate_hz, "estimate rate")) {
  if (!lcm_.good()) throw InvalidArgument("LCM is not initialised (bad --lcm-url?)");
  const std::string& global_channel = sensor_ == GlobalSensorKind::kPosition ? options_.global_position_channel : options_.global_channel;
  const std::string& body_channel = body_ == BodySensorKind::kImu ? options_.imu_channel : options_.local_channel;
  if (body_channel.empty() || global_channel.empty()) throw InvalidArgument("channel names must not be empty");
  if (body_channel == global_channel) throw InvalidArgument("the body and global channels must differ");
  estimate_.sensor = sensor_;
  estimate_.status = "waiting for data: no message received yet";
  latest_ = toStatusMessage(estimate_);
  latest_.estimate_sequence = -1;
  latest_.last_global_t_ns = -1;
  next_status_ = Clock::now() + status_period_;
  worker_ = std::thread([this] { run(); });
  // Raw subscriptions: decoding here lets an undecodable message be counted, not vanish.
  subscriptions_.push_back(lcm_.subscribe(body_channel, &LiveNode::onLocal, this));
  subscriptions_.push_back(lcm_.subscribe(global_channel, &LiveNode::onGlobal, this));
  for (lcm::Subscription* s : subscriptions_) {
    if (s == nullptr) {
      stopWorker(false);
      throw InvalidArgument("LCM refused a subscription (channel name not a valid regex?)");
    }
    s->setQueueCapacity(kSubscriptionQueueCapacity);
  }
}

LiveNode::~LiveNode() {
  for (lcm::Subscription* s : subscriptions_) {
    if (s != nullptr) lcm_.unsubscribe(s);
  }
  stopWorker(false);
}

void LiveNode::stopWorker(bool drain) {
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    stopping_ = true;
    if (!drain) queue_.clear();
  }
  wake_.notify_all();
  if (worker_.joinable()) worker_.join();
}

StreamCounts LiveNode::merged(const StreamCounts& arrival, const StreamCounts& fed) {
  StreamCounts s = fed;
  s.received = arrival.received;
  s.undecodable = arrival.undecodable;
  s.invalid_rotation = arrival.invalid_rotation;
  return s;
}

// ---- Intake thread ----

LiveNode::Queued LiveNode::decode(const lcm::ReceiveBuffer* buffer, bool global) const {
  Queued item;
  item.global = global;
  const int size = static_cast<int>(buffer->data_size);
  if (global && sensor_ == GlobalSensorKind::kPosition) {
    obscal_lcm::position_with_covariance_t message;
    if (!safeDecode(message, buffer->data, size)) return item;
    item.position = toPosition(message);
    item.kind = Queued::Kind::kGlobalPosition;
    return item;
  }
  if (!global && body_ == BodySensorKind::kImu) {
    // The reading's covariance is not used: the IMU noise is the configured densities (imu_noise).
    obscal_lcm::imu_with_covariance_t message;
    if (!safeDecode(message, buffer->data, size)) return item;
    item.imu = toImu(message);
    item.kind = Queued::Kind::kImu;
    return item;
  }
  obscal_lcm::pose_with_covariance_t message;
  if (!safeDecode(message, buffer->data, size)) return item;
  try {
    item.pose = toPose(message);
  } catch (const InvalidArgument& e) {
    item.issue = e.what();
    return item;
  }
  item.kind = global ? Queued::Kind::kGlobalPose : Queued::Kind::kLocalPose;
  return item;
}

// Counts the message, publishes the status that counts it (a global one), then hands it to the
// worker: every status's calibrator counts therefore stay within its received counts.
void LiveNode::receive(const lcm::ReceiveBuffer* buffer, bool global) {
  Queued item = decode(buffer, global);
  ++arrived_;
  last_arrival_ = Clock::now().time_since_epoch().count();
  {
    std::lock_guard<std::mutex> lock(status_mutex_);
    StreamCounts& stream = global ? arrival_global_ : arrival_local_;
    ++stream.received;
    if (item.kind == Queued::Kind::kRefused) ++(item.issue.empty() ? stream.undecodable : stream.invalid_rotation);
    if (global) publishLocked();
  }
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    queue_.push_back(std::move(item));
  }
  wake_.notify_one();
}

void LiveNode::onLocal(const lcm::ReceiveBuffer* buffer, const std::string& /*channel*/) { receive(buffer, false); }
void LiveNode::onGlobal(const lcm::ReceiveBuffer* buffer, const std::string& /*channel*/) { receive(buffer, true); }

void LiveNode::publishLocked() {
  obscal_lcm::calibration_status_t s = latest_;
  s.wall_time_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                       std::chrono::system_clock::now().time_since_epoch()).count();
  s.sequence = static_cast<int64_t>(published_.load());
  const std::array<bool, 3> trust = trustOf(latest_);
  s.trust_changed = trust != published_trust_;
  obscal_lcm::message_counts_t& m = s.counts;
  m.local_received = static_cast<int64_t>(arrival_local_.received);
  m.global_received = static_cast<int64_t>(arrival_global_.received);
  m.local_undecodable = static_cast<int64_t>(arrival_local_.undecodable);
  m.global_undecodable = static_cast<int64_t>(arrival_global_.undecodable);
  m.rejected_invalid_rotation = static_cast<int64_t>(arrival_local_.invalid_rotation + arrival_global_.invalid_rotation);
  // LCM's publish is thread-safe and may be called from inside a handler.
  if (!options_.status_channel.empty()) lcm_.publish(options_.status_channel, &s);
  ++published_;
  published_trust_ = trust;
  next_status_ = Clock::now() + status_period_;
}

std::chrono::milliseconds LiveNode::tick(Clock::time_point now) {
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    if (worker_error_) std::rethrow_exception(worker_error_);
  }
  std::lock_guard<std::mutex> lock(status_mutex_);
  if (now >= next_status_) publishLocked();  // liveness
  const auto until_due = std::chrono::ceil<std::chrono::milliseconds>(next_status_ - now);
  return std::clamp(until_due, std::chrono::milliseconds(0), kMaxWait);
}

// ---- Worker thread ----

void LiveNode::run() {
  try {
    std::deque<Queued> batch;
    for (;;) {
      bool stopping = false;
      {
        std::unique_lock<std::mutex> lock(queue_mutex_);
        const auto ready = [this] { return stopping_ || !queue_.empty(); };
        // A capped estimate still owed is made when the cap allows, even if nothing new arrives.
        if (estimateDue()) {
          wake_.wait_until(lock, next_estimate_, ready);
        } else {
          wake_.wait(lock, ready);
        }
        batch.swap(queue_);
        stopping = stopping_;
        if (stopping && batch.empty()) return;
      }
      for (const Queued& item : batch) {
        feed(item);
        ++processed_;
      }
      batch.clear();
      // When stopping, finish() makes the final estimate with everything: no intermediate one.
      if (!stopping) afterBatch(Clock::now());
    }
  } catch (...) {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    worker_error_ = std::current_exception();
  }
}

// Attributes a calibrator rejection to its reason through the calibrator's counters, so the reason
// strings (which carry stamps) need not be parsed.
void LiveNode::record(StreamCounts& stream, const MeasurementStatus& status, const MeasurementCounts& before) {
  if (status.accepted) {
    ++stream.accepted;
    return;
  }
  const MeasurementCounts& after = calibrator_.counts();
  if (after.rejected_non_finite > before.rejected_non_finite) ++stream.non_finite;
  if (after.rejected_out_of_order > before.rejected_out_of_order) ++stream.out_of_order;
  if (after.rejected_bad_covariance > before.rejected_bad_covariance) ++stream.bad_covariance;
  keepIssue(stream, status.reason);
}

void LiveNode::feed(const Queued& item) {
  StreamCounts& stream = item.global ? fed_global_ : fed_local_;
  const MeasurementCounts before = calibrator_.counts();
  MeasurementStatus status;
  Timestamp t_ns = 0;
  switch (item.kind) {
    case Queued::Kind::kRefused:  // counted on arrival
      if (!item.issue.empty()) keepIssue(stream, item.issue);
      return;
    case Queued::Kind::kLocalPose:
      record(stream, calibrator_.addLocalPose(item.pose.t_ns, item.pose.T), before);
      return;
    case Queued::Kind::kImu:
      record(stream, calibrator_.addImu(item.imu.t_ns, ImuSample{item.imu.gyro, item.imu.accel}), before);
      return;
    case Queued::Kind::kGlobalPose:
      t_ns = item.pose.t_ns;
      status = calibrator_.addGlobalPose(t_ns, item.pose.T, item.pose.covariance ? &*item.pose.covariance : nullptr);
      break;
    case Queued::Kind::kGlobalPosition:
      t_ns = item.position.t_ns;
      status = calibrator_.addGlobalPosition(t_ns, item.position.r,
                                             item.position.covariance ? &*item.position.covariance : nullptr);
      break;
  }
  if (status.accepted) {
    last_global_t_ns_ = t_ns;
    new_global_ = true;
  }
  record(stream, status, before);
}

void LiveNode::afterBatch(Clock::time_point now) {
  // kIfStale: an intermediate estimate (the split-half check is reused until the data have grown
  // by a quarter). The cap counts from the start of an estimate, so a solve slower than the
  // period is followed at once by the next one when new global data came meanwhile.
  const bool estimate = estimateDue() && now >= next_estimate_;
  if (estimate) {
    next_estimate_ = now + estimate_period_;
    estimateNow(ConsistencyRefresh::kIfStale);
  }
  updateLatest(estimate);
}

void LiveNode::estimateNow(ConsistencyRefresh refresh) {
  const Clock::time_point start = Clock::now();
  estimate_global_t_ns_ = last_global_t_ns_;
  estimate_ = calibrator_.estimate(refresh);
  new_global_ = false;
  const std::int64_t ns = std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - start).count();
  estimate_ns_ += ns;
  if (ns > longest_estimate_ns_) longest_estimate_ns_ = ns;
  ++estimates_;
}

void LiveNode::updateLatest(bool estimated) {
  // Built before taking the lock: the intake thread never waits for a conversion.
  obscal_lcm::calibration_status_t message;
  std::string waiting;
  if (estimated) {
    message = toStatusMessage(estimate_);
    message.estimate_sequence = static_cast<int64_t>(estimates_.load()) - 1;
    message.last_global_t_ns = estimate_global_t_ns_;
  } else if (!calibrator_.initialised() && processed_ > 0) {
    // Calibrator::estimate() forces the initialisation; asked before the calibrator has gathered
    // its initialisation_duration_s of overlapping data it would initialise from a fraction of a
    // second and fall back to the prior. So the node waits, and says so.
    waiting = "waiting for data: the calibrator initialises after " +
              std::to_string(calibrator_.options().initialisation_duration_s) +
              " s of overlapping local and global data";
  }
  std::lock_guard<std::mutex> lock(status_mutex_);
  if (estimated) {
    latest_ = std::move(message);
  } else if (!waiting.empty()) {
    latest_.status = std::move(waiting);
    latest_.last_global_t_ns = last_global_t_ns_;
  }
  setCalibratorCounts(calibrator_.counts(), latest_.counts);
  if (estimated) publishLocked();  // every estimate at once
}

CalibrationEstimate LiveNode::finish() {
  stopWorker(true);
  if (worker_error_) std::rethrow_exception(worker_error_);
  estimateNow(ConsistencyRefresh::kFresh);  // the final verdict, as the offline tool's
  updateLatest(true);
  return estimate_;
}

output::Document LiveNode::inputDocument(const std::string& lcm_url) const {
  output::Document d;
  d["source"] = "lcm";
  d["lcm_url"] = lcm_url.empty() ? "(LCM default)" : lcm_url;
  if (body_ == BodySensorKind::kImu) {
    d["imu"] = streamDocument(options_.imu_channel, localCounts());
  } else {
    d["local"] = streamDocument(options_.local_channel, localCounts());
  }
  d["global"] = streamDocument(sensor_ == GlobalSensorKind::kPosition ? options_.global_position_channel : options_.global_channel,
                               globalCounts());
  const MeasurementCounts& c = calibrator_.counts();
  d["global"]["rejected"]["outside_local_span"] = c.rejected_outside_local_span;
  d["global"]["rejected"]["in_local_gap"] = c.rejected_in_local_gap;
  d["statuses_published"] = published_.load();
  return d;
}

}  // namespace obscal::lcm_bridge
