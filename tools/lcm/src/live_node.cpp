#include "obscal/lcm/live_node.h"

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
  for (const ParameterReport& p : e.parameters) {
    if (p.name == "extrinsic_rotation") trust[0] = p.trusted;
    if (p.name == "extrinsic_translation") trust[1] = p.trusted;
    if (p.name == "time_offset") trust[2] = p.trusted;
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
      position_sensor_(calibrator_options.global_kind == GlobalSensorKind::kPosition),
      calibrator_(calibrator_options),
      estimate_period_(periodOf(options.estimate_rate_hz, "estimate rate")),
      status_period_(periodOf(options.status_rate_hz, "status rate")) {
  if (!lcm_.good()) throw InvalidArgument("LCM is not initialised (bad --lcm-url?)");
  const std::string& global_channel = position_sensor_ ? options_.global_position_channel : options_.global_channel;
  if (options_.local_channel.empty() || global_channel.empty()) throw InvalidArgument("channel names must not be empty");
  if (options_.local_channel == global_channel) throw InvalidArgument("the local and global channels must differ");
  // Raw subscriptions: decoding here lets an undecodable message be counted instead of vanishing.
  subscriptions_.push_back(lcm_.subscribe(options_.local_channel, &LiveNode::onLocal, this));
  subscriptions_.push_back(lcm_.subscribe(global_channel, &LiveNode::onGlobal, this));
  for (lcm::Subscription* s : subscriptions_) {
    if (s == nullptr) throw InvalidArgument("LCM refused a subscription (channel name not a valid regex?)");
  }
  estimate_.status = "waiting for data: no message received yet";
  next_status_ = Clock::now() + status_period_;
}

LiveNode::~LiveNode() {
  for (lcm::Subscription* s : subscriptions_) lcm_.unsubscribe(s);
}

void LiveNode::received(StreamCounts& stream) {
  ++stream.received;
  last_message_ = Clock::now();
  dirty_ = true;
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

void LiveNode::onLocal(const lcm::ReceiveBuffer* buffer, const std::string& /*channel*/) {
  if (pending_error_) return;
  received(local_);
  obscal_lcm::pose_with_covariance_t message;
  if (message.decode(buffer->data, 0, buffer->data_size) < 0) {
    ++local_.undecodable;
    return;
  }
  try {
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
  } catch (...) {
    pending_error_ = std::current_exception();
  }
}

void LiveNode::onGlobal(const lcm::ReceiveBuffer* buffer, const std::string& /*channel*/) {
  if (pending_error_) return;
  received(global_);
  try {
    const MeasurementCounts before = calibrator_.counts();
    MeasurementStatus status;
    Timestamp t_ns = 0;
    if (position_sensor_) {
      obscal_lcm::position_with_covariance_t message;
      if (message.decode(buffer->data, 0, buffer->data_size) < 0) {
        ++global_.undecodable;
        return;
      }
      const PositionInput in = toPosition(message);
      t_ns = in.t_ns;
      status = calibrator_.addGlobalPosition(in.t_ns, in.r, in.covariance ? &*in.covariance : nullptr);
    } else {
      obscal_lcm::pose_with_covariance_t message;
      if (message.decode(buffer->data, 0, buffer->data_size) < 0) {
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
    if (status.accepted) last_global_t_ns_ = t_ns;
    record(global_, status, before);
  } catch (...) {
    pending_error_ = std::current_exception();
  }
}

void LiveNode::rethrowPending() {
  if (pending_error_) std::rethrow_exception(pending_error_);
}

void LiveNode::estimateNow() {
  estimate_ = calibrator_.estimate();
  dirty_ = false;
}

void LiveNode::publish(bool trust_changed) {
  obscal_lcm::calibration_status_t s = toStatusMessage(estimate_, position_sensor_);
  s.wall_time_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                       std::chrono::system_clock::now().time_since_epoch()).count();
  s.sequence = sequence_++;
  s.last_global_t_ns = last_global_t_ns_;
  s.trust_changed = trust_changed;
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
  if (!options_.status_channel.empty()) lcm_.publish(options_.status_channel, &s);
  published_trust_ = trustOf(estimate_);
}

std::chrono::milliseconds LiveNode::tick(Clock::time_point now) {
  rethrowPending();
  if (dirty_ && now >= next_estimate_) {
    estimateNow();
    next_estimate_ = now + estimate_period_;
    if (trustOf(estimate_) != published_trust_) publish(true);
  }
  if (now >= next_status_) {
    publish(false);
    next_status_ = now + status_period_;
  }
  Clock::time_point next = next_status_;
  if (dirty_) next = std::min(next, next_estimate_);
  const auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(next - Clock::now());
  return std::clamp(wait, std::chrono::milliseconds(0), kMaxWait);
}

CalibrationEstimate LiveNode::finish() {
  rethrowPending();
  estimateNow();
  publish(false);
  return estimate_;
}

output::Document LiveNode::inputDocument(const std::string& lcm_url) const {
  output::Document d;
  d["source"] = "lcm";
  d["lcm_url"] = lcm_url.empty() ? "(LCM default)" : lcm_url;
  d["local"] = streamDocument(options_.local_channel, local_);
  d["global"] = streamDocument(position_sensor_ ? options_.global_position_channel : options_.global_channel, global_);
  const MeasurementCounts& c = calibrator_.counts();
  d["global"]["rejected"]["outside_local_span"] = c.rejected_outside_local_span;
  d["global"]["rejected"]["in_local_gap"] = c.rejected_in_local_gap;
  d["statuses_published"] = sequence_;
  return d;
}

}  // namespace obscal::lcm_bridge
