// The report's "observability over the recording" for obscal_calibrate: per window of the
// recording, the posterior standard deviation of each calibration block and the window's motion
// classes, from the observability analysis (calib/observability degeneracy_check.h) at the estimate.
//
// Method
//   The nominal motion is the local trajectory mapped to the world by T_ao (report_alignment.h),
//   sampled at the body time t_c + tau_bc of every global sample, with the trajectory's own twist.
//   It is cut into windows of windowLength(duration) seconds; each window is analysed like
//   obscal_degeneracy does (configuration A for poses, B for positions), at the estimate's T_bc and
//   tau_bc, with the configured global noise and tolerances. A window of more than kMaxWindowSamples
//   samples is thinned by a stride and the noise divided by sqrt(stride), which keeps its
//   information. The analysis assumes exact odometry within a window; the calibrator itself also
//   accumulates information across windows, so a block can be trusted overall although single
//   windows do not determine it.
// Result: empty (with `why_not`) when no window can be analysed.
#pragma once

#include <optional>
#include <string>

#include "input_streams.h"
#include "obscal/calib/calibration_result.h"
#include "obscal/calib/calibrator_options.h"
#include "obscal/core/se3.h"
#include "obscal/report/report_data.h"

namespace obscal::tools {

constexpr std::size_t kMaxWindowSamples = 400;

// 10 s, or a quarter of the recording when that is shorter (at least 2 s).
double windowLength(double duration_s);

std::optional<report::ObservabilitySection> observabilityOverTime(const LoadedInput& input,
                                                                   const CalibratorOptions& options,
                                                                   const CalibrationEstimate& estimate,
                                                                   const SE3& T_ao, Timestamp t0_ns,
                                                                   std::string& why_not);

}  // namespace obscal::tools
