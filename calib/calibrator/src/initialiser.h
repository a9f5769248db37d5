// The calibrator's initialisation: when the buffered data suffice, the initial time offset, world
// alignment, extrinsic (set in the sensor model), keyframe spacing and noise levels.
//
// Contract
//   tryInitialise() is called as data arrive; it waits (returns nothing, status() says why) until
//   the two streams overlap for initialisation_duration_s at the best offset in the search range,
//   and retries a time-offset search that more data may resolve (too short, weak or ambiguous) once
//   the global data have grown by a quarter. With `force` (a final estimate) it does not wait. The
//   offset never leaves the search range. A refused alignment returns nothing with the reason.
//   tryInitialiseImu (imu_initialisation.cpp) does the same for an IMU body: the time offset from
//   the rotation rates of the gyro (pose sensor), the extrinsic rotation by hand-eye on the
//   dead-reckoned attitude, and the gravity direction and attitude alignment the keyframes start from.
#pragma once

#include <optional>
#include <string>

#include "global_sensor_model.h"
#include "imu_stream.h"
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

// The IMU body's initial state: offset, spacing and noise as above; the extrinsic is set in the
// sensor model. The first keyframe starts at the attitude C_ao C_ob(t) dead-reckoned from the gyro
// (ImuStream::attitudeTrajectory, biases zero: the solve estimates them) where the global sensor
// gives no attitude, and gravity starts along g_ref_a_unit.
struct ImuInitialState {
  double tau_bc_s = 0.0;
  SO3 C_ao;
  Eigen::Vector3d g_ref_a_unit = -Eigen::Vector3d::UnitZ();
  Timestamp keyframe_spacing = 0;
  NoiseLevels noise;
  std::string note;
};

class Initialiser {
 public:
  Initialiser(const CalibratorOptions& options, GlobalSensorModel& model) : options_(options), model_(model) {}

  std::optional<InitialState> tryInitialise(const LocalStream& local, const GlobalMeasurements& globals,
                                            const NoiseLevels& configured, bool force);
  std::optional<ImuInitialState> tryInitialiseImu(const ImuStream& imu, const GlobalMeasurements& globals,
                                                  const NoiseLevels& configured, bool force);
  const std::string& status() const { return status_; }
  // The last time-offset search (correlation curve, peak), for the report.
  const std::optional<TimeOffsetEstimate>& timeOffsetSearch() const { return time_offset_search_; }

 private:
  // Whether an attempt may run now: the streams overlap by initialisation_duration_s at the best
  // offset, and the global data have grown by a quarter since the last refusal (or `force`).
  bool readyToTry(Timestamp body_front, Timestamp body_back, const GlobalMeasurements& globals, bool force);
  // Records a refusal and when to try again.
  void refuse(const std::string& reason, std::size_t global_count);
  // The initial offset once the data suffice (nothing while waiting; status() says why): with
  // `search`, searched on the body trajectory's signal against the global measurements, else the prior.
  std::optional<double> initialTimeOffset(const Trajectory& body, const GlobalMeasurements& globals, bool force,
                                          bool search, std::ostream& notes);
  // The configured spacing, or the longer median sample period of the streams, at least `minimum`.
  Timestamp keyframeSpacing(const std::vector<Timestamp>& body_stamps, const GlobalMeasurements& globals,
                            Timestamp minimum) const;
  double bestShiftOverlap(Timestamp body_front, Timestamp body_back, const GlobalMeasurements& globals) const;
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
