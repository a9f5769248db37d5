// The global sensor's world, moved to the first measured position (Calibrator: every accepted
// global measurement passes through it).
//
// Why: the estimate does not depend on where the world has its origin, but the arithmetic does. Far
// from it (UTM coordinates) every keyframe's rotation moves its position by |r| per radian and the
// window's information grows with |r|^2 (a Schur ridge relative to its largest entry was once a
// false attitude prior there, core/schur_complement.h).
//
// Contract
//   The first call sets `origin` to the measurement's position (a pose's translation, or the
//   position); every call, the first included, subtracts it. Rotations are unchanged.
#pragma once

#include <optional>

#include <Eigen/Core>

#include "obscal/calib/calibrator_options.h"  // GlobalSensorKind
#include "obscal/calib/measurement_log.h"

namespace obscal::detail {

inline void moveToWorldOrigin(GlobalMeasurement& m, GlobalSensorKind kind, std::optional<Eigen::Vector3d>& origin) {
  const bool pose = kind == GlobalSensorKind::kPose;
  if (!origin) origin = pose ? m.T_ac.translation() : m.r_ca_a;
  if (pose) {
    m.T_ac = SE3(m.T_ac.rotation(), m.T_ac.translation() - *origin);
  } else {
    m.r_ca_a -= *origin;
  }
}

}  // namespace obscal::detail
