// The calibrator's buffer of the IMU stream (body b = the IMU): the samples that keyframes still
// need, their preintegration between keyframe times, the angular rate at a keyframe, gaps, and the
// attitude dead-reckoned from the gyro for the initialisation.
//
// Contract
//   push() takes samples in strictly increasing time (the caller rejects the rest). A sample is the
//   reading at its instant (as IMUs report and the simulator makes them), and the input between two
//   samples is their linear interpolation. Each piece [a, b) of a sample interval that falls in
//   [t_i, t_j] is integrated by preintegrate(t_i, t_j) with the interpolated input at its midpoint
//   held over it (the exact ZOH step of models/stm): the midpoint rule, second order in the sample
//   period (an increment inside one interval is integrated as two halves). Holding the sample at
//   t_k over [t_k, t_{k+1}) instead would lag the integrated motion by half a sample period
//   (2.5 ms at 200 Hz), which the time offset would absorb (docs/derivations.md (D105)). The buffer covers
//   [front, back]: a time t is covered when front <= t <= back. trimBefore(t) keeps the sample
//   that drives t and everything after it, and at least kMinimumKept samples.
//   Memory: one StampedImuSample (56 bytes) per buffered sample.
#pragma once

#include <cstddef>
#include <deque>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "obscal/core/time.h"
#include "obscal/core/trajectory.h"
#include "obscal/stm/imu_preintegration.h"
#include "obscal/stm/imu_state.h"

namespace obscal::detail {

class ImuStream {
 public:
  static constexpr std::size_t kMinimumKept = 4;

  explicit ImuStream(double max_gap_s) : max_gap_s_(max_gap_s) {}

  void push(const StampedImuSample& sample) { samples_.push_back(sample); }
  bool empty() const { return samples_.empty(); }
  std::size_t size() const { return samples_.size(); }
  Timestamp frontTime() const { return samples_.front().t_ns; }
  Timestamp backTime() const { return samples_.back().t_ns; }
  bool covers(Timestamp t) const { return !samples_.empty() && t >= frontTime() && t <= backTime(); }

  // True when a step between consecutive samples overlapping [t0, t1] is longer than the maximum gap.
  bool gapBetween(Timestamp t0, Timestamp t1) const;
  // The increment over [t_i, t_j] (both covered, t_i <= t_j), linearised at the biases given.
  std::shared_ptr<ImuPreintegration> preintegrate(Timestamp t_i, Timestamp t_j, const Eigen::Vector3d& b_gyro,
                                                  const Eigen::Vector3d& b_accel,
                                                  const ImuNoiseDensities& noise) const;
  // The reading at t (covered), linear between the two samples around it.
  ImuSample at(Timestamp t) const;
  // The attitude C_ob dead-reckoned from the gyro (bias b_gyro removed, midpoint rule) from C = I
  // at the first sample, one pose per sample, positions zero: the rotation-only odometry whose rates and
  // relative rotations the initialisation correlates and aligns (they do not depend on the frame o).
  Trajectory attitudeTrajectory(const Eigen::Vector3d& b_gyro) const;
  std::vector<Timestamp> stamps() const;
  void trimBefore(Timestamp t);

 private:
  // Index of the sample driving t: the last one stamped at or before t.
  std::size_t indexAt(Timestamp t) const;

  std::deque<StampedImuSample> samples_;
  double max_gap_s_;
};

}  // namespace obscal::detail
