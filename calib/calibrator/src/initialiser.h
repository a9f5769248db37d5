// The calibrator's initialisation: when the buffered data suffice, the initial time offset, world
// alignment, extrinsic (set in the sensor model), keyframe spacing and noise levels.
//
// Contract
//   tryInitialise() is called as data arrive; it waits (returns nothing, status() says why) until
//   the two streams overlap for initialisation_duration_s at the best offset in the search range,
//   and retries a time-offset search that more data may resolve (too short, weak or ambiguous) once
//   the global data have grown by a quarter. With `force` (a final estimate) it does not wait. The
//   offset never leaves the search range. A refused alignment returns nothing with the reason.
#pragma once

#include <optional>
#include <string>

#include "global_sensor_model.h"
#include "local_stream.h"
#include "obscal/calib/calibrator_options.h"

namespace obscal::detail {

struct InitialState {
  SE3 T_ao;
  double tau_bc_s = 0.0;
  bool translation_frame_free = false;
  Timestamp keyframe_spacing = 0;
  NoiseLevels noise;  // estimated from the data, or as configured
  bool noise_estimated = false;
  std::string note;   // what the initialisation did, for the status
};

class Initialiser {
 public:
  Initialiser(const CalibratorOptions& options, GlobalSensorModel& model) : options_(options), model_(model) {}

  std::optional<InitialState> tryInitialise(const LocalStream& local, const GlobalMeasurements& globals,
                                            const NoiseLevels& configured, bool force);
  const std::string& status() const { return status_; }
  // The last time-offset search (correlation curve, peak), for the report.
  const std::optional<TimeOffsetEstimate>& timeOffsetSearch() const { return time_offset_search_; }

 private:
  double bestShiftOverlap(const LocalStream& local, const GlobalMeasurements& globals) const;
  bool mayResolveWithMoreData(const TimeOffsetEstimate& t, double overlap_s, std::size_t global_count);
  bool acceptWeakEvidence(const TimeOffsetEstimate& t, double overlap_s) const;
  double initialOffset(const TimeOffsetEstimate& t, double overlap_s, std::ostream& notes) const;
  std::string estimateNoise(const LocalStream& local, const GlobalMeasurements& globals, InitialState& state) const;

  const CalibratorOptions& options_;
  GlobalSensorModel& model_;
  std::string status_ = "waiting for data";
  std::size_t next_attempt_size_ = 0;
  std::optional<TimeOffsetEstimate> time_offset_search_;
};

}  // namespace obscal::detail
