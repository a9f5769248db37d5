// The report's aligned trajectories and residuals for obscal_calibrate, computed from the loaded
// streams and the estimate through the project's measurement models (models/global_pose.h,
// models/global_position.h); no formula is re-derived here.
//
// Method
//   The odometry frame is aligned to the world with the estimate's T_bc and tau_bc by the
//   initialisation's least squares (calib/initialization/alignment.h), its translation then moved
//   by the mean position residual. For every global sample stamped t_c the body pose is the local
//   trajectory at t_c + tau_bc mapped to the world, and the model predicts the measurement (twist
//   zero, dt zero: the pose is interpolated at the shifted time itself); the residual is the model's
//   error (rotation angle |e_phi| in deg, position |e_r| in cm). A sample is marked an outlier when
//   its whitened residual, detrended by a moving median over +-2.5 s (slow odometry drift, which the
//   calibrator absorbs in its keyframe states), exceeds the 99.9 % chi-square quantile of its
//   dimension; such samples are the ones the calibrator's Huber loss all but ignores.
//   Plotted series are thinned to at most kMaxPlotPoints points (residuals keep each bucket's
//   largest value, so spikes stay visible) and kMaxOutlierMarkers outlier markers (beyond that, the
//   largest of each run of consecutive outliers); the outlier count in the text is the full count.
// Result: empty (with `why_not`) when there is no estimate or the alignment is refused.
#pragma once

#include <optional>
#include <string>

#include "input_streams.h"
#include "obscal/calib/calibration_result.h"
#include "obscal/calib/calibrator_options.h"
#include "obscal/core/se3.h"
#include "obscal/report/report_data.h"

namespace obscal::tools {

constexpr std::size_t kMaxPlotPoints = 2000;
constexpr std::size_t kMaxOutlierMarkers = 500;

struct AlignedView {
  SE3 T_ao;  // world <- odometry frame
  report::TrajectorySection trajectories;
  report::ResidualSection residuals;
};

std::optional<AlignedView> alignedView(const LoadedInput& input, const CalibratorOptions& options,
                                       const CalibrationEstimate& estimate, Timestamp t0_ns, std::string& why_not);

}  // namespace obscal::tools
