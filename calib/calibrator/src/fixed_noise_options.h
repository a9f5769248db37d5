// The options of a calibration the engine runs on its own log (the split-half check's halves, the
// whole recording with its own noise levels): the run's options with the noise levels fixed at
// those of the estimate under test (not estimated again: each would otherwise fit its own) and
// without a split-half check of its own.
#pragma once

#include <memory>

#include "obscal/calib/calibrator_options.h"
#include "obscal/calib/noise_levels.h"

namespace obscal::detail {

inline CalibratorOptions withFixedNoise(CalibratorOptions o, const NoiseLevels& noise) {
  o.consistency_check = false;
  o.estimate_noise_from_data = false;
  o.local_rotation_noise_rad_per_sqrt_s = noise.local_rotation_rad_per_sqrt_s;
  o.local_translation_noise_m_per_sqrt_s = noise.local_translation_m_per_sqrt_s;
  o.global_rotation_noise_rad = noise.global_rotation_rad;
  o.global_translation_noise_m = noise.global_translation_m;
  // The log holds the measurements in the moved world (frame a), which is the world the run on it
  // measures.
  o.world_drift_centre_m = noise.world_drift_centre_a;
  if (o.target_camera) {
    auto camera = std::make_shared<TargetCamera>(*o.target_camera);
    camera->pixel_sigma_px = noise.pixel_sigma_px;
    o.target_camera = camera;
  }
  return o;
}

}  // namespace obscal::detail
