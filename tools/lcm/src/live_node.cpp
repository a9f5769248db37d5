#include "obscal/lcm/live_node.h"
#include "obscal/lcm/safe_decode.h"

#include <algorithm>
#include <cmath>

#include "obscal/core/errors.h"
#include "obscal/lcm/message_conversion.h"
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

std::array<bool, 3> trustOf(const CalibrationEstimate& e) {
  std::array<bool, 3> trust{};
  if (!e.valid) return trust;
  const CalibrationBlock order[] = {CalibrationBlock::kExtrinsicRotation, CalibrationBlock::kExtrinsicTranslation,
                                     CalibrationBlock::kTimeOffset};
  for (std::size_t k = 0; k < trust.size(); ++k) {
    if (const ParameterReport* p = e.find(order[k])) trust[k] = p->trusted;
  }
  return trust;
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
      calibrator_(calibrator_options),
      estimate_period_(periodOf(options.estimate_rate_hz, "estimate rate")),
      status_period_(periodOf(options.status_rate_hz, "status rate")) {
  if (!lcm_.good()) throw InvalidArgument("LCM is not initialised (bad --lcm-url?)");
  const std::string& global_channel = sensor_ == GlobalSensorKind::kPosition ? options_.global_position_channel : options_.global_channel;
  if (options_.local_channel.empty() || global_channel.empty()) throw InvalidArgument("channel names must not be empty");
  if (options_.local_channel == global_channel) throw InvalidArgument("the local and global channels must differ");
  estimate_.sensor = sensor_;
  estimate_.status = "waiting for data: no message received yet";
  next_status_ = Clock::now() + status_period_;
  worker_ = std::thread([this] { run(); });
  // Raw subscriptions: decoding in the worker lets an undecodable message be counted, not vanish.
  subscriptions_.push_back(lcm_.subscribe(options_.local_channel, &LiveNode::onLocal, this));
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
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    if (!drain) queue_.clear();
  }
  wake_.notify_all();
  if (worker_.joinable()) worker_.join();
}

// LCM thread: copy and go; nothing here can fail except memory.
void LiveNode::enqueue(const lcm::ReceiveBuffer* buffer, bool global) {
  const auto* data = static_cast<const std::uint8_t*>(buffer->data);
  Raw raw{global, std::vector<std::uint8_t>(data, data + buffer->data_size)};
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back(std::move(raw));
  }
  ++arrived_;
  last_arrival_ = Clock::now().time_since_epoch().count();
  wake_.notify_one();
}

void LiveNode::onLocal(const lcm::ReceiveBuffer* buffer, const std::string& /*channel*/) { enqueue(buffer, false); }
void LiveNode::onGlobal(const lcm::ReceiveBuffer* buffer, const std::string& /*channel*/) { enqueue(buffer, true); }

void LiveNode::run() {
  try {
    std::deque<Raw> batch;
    for (;;) {
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait_until(lock, nextDue(), [this] { return stopping_ || !queue_.empty(); });
        batch.swap(queue_);
        if (stopping_ && batch.empty()) return;
      }
      for (const Raw& raw : batch) {
        process(raw);
        ++processed_;
      }
      batch.clear();
      schedule(Clock::now());
    }
  } catch (...) {
    std::lock_guard<std::mutex> lock(mutex_);
    worker_error_ = std::current_exception();
  }
}

void LiveNode::process(const Raw& raw) {
  if (raw.global) {
    ++global_.received;
    processGlobal(raw);
  } else {
    ++local_.received;
    processLocal(raw);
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

void LiveNode::processLocal(const Raw& raw) {
  obscal_lcm::pose_with_covariance_t message;
  if (!safeDecode(message, raw.bytes.data(), static_cast<int>(raw.bytes.size()))) {
    ++local_.undecodable;
    return;
  }
  PoseInput in;
  try {
    in = toPose(message);
  } catch (const InvalidArgument& e) {
    ++local_.invalid_rotation;
    keepIssue(local_, e.what());
    return;
  }
  const MeasurementCounts before = calibrator_.counts();
  record(local_, calibrator_.addLocalPose(in.t_ns, in.T), before);
}

void LiveNode::processGlobal(const Raw& raw) {
  const MeasurementCounts before = calibrator_.counts();
  MeasurementStatus status;
  Timestamp t_ns = 0;
  if (sensor_ == GlobalSensorKind::kPosition) {
    obscal_lcm::position_with_covariance_t message;
    if (!safeDecode(message, raw.bytes.data(), static_cast<int>(raw.bytes.size()))) {
      ++global_.undecodable;
      return;
    }
    const PositionInput in = toPosition(message);
    t_ns = in.t_ns;
    status = calibrator_.addGlobalPosition(in.t_ns, in.r, in.covariance ? &*in.covariance : nullptr);
  } else {
    obscal_lcm::pose_with_covariance_t message;
    if (!safeDecode(message, raw.bytes.data(), static_cast<int>(raw.bytes.size()))) {
      ++global_.undecodable;
      return;
    }
    PoseInput in;
    try {
      in = toPose(message);
    } catch (const InvalidArgument& e) {
      ++global_.invalid_rotation;
      keepIssue(global_, e.what());
      return;
    }
    t_ns = in.t_ns;
    status = calibrator_.addGlobalPose(in.t_ns, in.T, in.covariance ? &*in.covariance : nullptr);
  }
  if (status.accepted) {
    last_global_t_ns_ = t_ns;
    new_global_ = true;
  }
  record(global_, status, before);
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

void LiveNode::publish() {
  obscal_lcm::calibration_status_t s = toStatusMessage(estimate_);
  s.wall_time_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                       std::chrono::system_clock::now().time_since_epoch()).count();
  s.sequence = static_cast<int64_t>(published_.load());
  s.last_global_t_ns = estimate_global_t_ns_;
  s.trust_changed = trustOf(estimate_) != published_trust_;
  const MeasurementCounts& c = calibrator_.counts();
  obscal_lcm::message_counts_t& m = s.counts;
  m.local_received = static_cast<int64_t>(local_.received);
  m.global_received = static_cast<int64_t>(global_.received);
  m.local_undecodable = static_cast<int64_t>(local_.undecodable);
  m.global_undecodable = static_cast<int64_t>(global_.undecodable);
  m.rejected_invalid_rotation = static_cast<int64_t>(local_.invalid_rotation + global_.invalid_rotation);
  m.local_accepted = static_cast<int64_t>(c.local_accepted);
  m.global_accepted = static_cast<int64_t>(c.global_accepted);
  m.rejected_non_finite = static_cast<int64_t>(c.rejected_non_finite);
  m.rejected_out_of_order = static_cast<int64_t>(c.rejected_out_of_order);
  m.rejected_bad_covariance = static_cast<int64_t>(c.rejected_bad_covariance);
  m.rejected_outside_local_span = static_cast<int64_t>(c.rejected_outside_local_span);
  m.rejected_in_local_gap = static_cast<int64_t>(c.rejected_in_local_gap);
  m.keyframes = static_cast<int64_t>(c.keyframes);
  m.marginalized = static_cast<int64_t>(c.marginalized);
  // LCM's publish is thread-safe: the LCM thread may be inside handleTimeout meanwhile.
  if (!options_.status_channel.empty()) lcm_.publish(options_.status_channel, &s);
  ++published_;
  published_trust_ = trustOf(estimate_);
  next_status_ = Clock::now() + status_period_;
}

LiveNode::Clock::time_point LiveNode::nextDue() const {
  Clock::time_point next = next_status_;
  if (new_global_ && calibrator_.initialised()) next = std::min(next, next_estimate_);
  return next;
}

void LiveNode::schedule(Clock::time_point now) {
  // Calibrator::estimate() forces the initialisation; asked before the calibrator has gathered its
  // initialisation_duration_s of overlapping data it would initialise from a fraction of a second
  // and fall back to the prior. So the node waits until the calibrator has initialised itself.
  const bool initialised = calibrator_.initialised();
  if (!initialised && (local_.received + global_.received) > 0) {
    estimate_.status = "waiting for data: the calibrator initialises after " +
                       std::to_string(calibrator_.options().initialisation_duration_s) +
                       " s of overlapping local and global data";
    estimate_global_t_ns_ = last_global_t_ns_;
  }
  // kIfStale: an intermediate estimate (the split-half check is reused until the data have grown
  // by a quarter). The cap counts from the start of an estimate, so a solve slower than the
  // period is followed at once by the next one when new global data came meanwhile.
  if (initialised && new_global_ && now >= next_estimate_) {
    next_estimate_ = now + estimate_period_;
    estimateNow(ConsistencyRefresh::kIfStale);
    publish();
  } else if (now >= next_status_) {
    publish();
  }
}

std::chrono::milliseconds LiveNode::tick(Clock::time_point /*now*/) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (worker_error_) std::rethrow_exception(worker_error_);
  return kMaxWait;
}

CalibrationEstimate LiveNode::finish() {
  stopWorker(true);
  if (worker_error_) std::rethrow_exception(worker_error_);
  estimateNow(ConsistencyRefresh::kFresh);  // the final verdict, as the offline tool's
  publish();
  return estimate_;
}

output::Document LiveNode::inputDocument(const std::string& lcm_url) const {
  output::Document d;
  d["source"] = "lcm";
  d["lcm_url"] = lcm_url.empty() ? "(LCM default)" : lcm_url;
  d["local"] = streamDocument(options_.local_channel, local_);
  d["global"] = streamDocument(sensor_ == GlobalSensorKind::kPosition ? options_.global_position_channel : options_.global_channel, global_);
  const MeasurementCounts& c = calibrator_.counts();
  d["global"]["rejected"]["outside_local_span"] = c.rejected_outside_local_span;
  d["global"]["rejected"]["in_local_gap"] = c.rejected_in_local_gap;
  d["statuses_published"] = published_.load();
  return d;
}

}  // namespace obscal::lcm_bridge
