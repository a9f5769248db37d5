// The rotation closest to a 3x3 matrix, shared by the hand-eye (Kabsch) and alignment fits.
#pragma once

#include <Eigen/Core>

#include "obscal/core/so3.h"

namespace obscal::detail {

// argmax_C tr(C^T M) over SO(3): with M = U S V^T, C = U diag(1, 1, det(U V^T)) V^T. Maximising
// tr(C^T sum a_k b_k^T) minimises sum |a_k - C b_k|^2 (Kabsch); for M = sum C_k it is the chordal mean.
SO3 nearestRotation(const Eigen::Matrix3d& M);

}  // namespace obscal::detail
