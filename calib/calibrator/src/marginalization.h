// Marginalisation of parameter blocks into a linear prior (Schur complement on the linearised
// system), so that information about the calibration accumulates while the window stays bounded
// (docs/derivations.md (D38)).
//
// Given the factors that touch the blocks to remove (set M), linearised at the current values,
// H = sum J^T J and b = sum J^T r over (M, K) with K the other blocks those factors touch; then
//   H* = H_KK - H_KM H_MM^-1 H_MK,   b* = b_K - H_KM H_MM^-1 b_M,
// and the prior is the cost  r(x) = J* (x_K [-] x_K,lin) + r*  with  J*^T J* = H*,  J*^T r* = b*
// (from the eigen-decomposition of H*, keeping eigenvalues above a precision-derived floor).
#pragma once

#include <memory>
#include <set>
#include <vector>

#include "factor.h"

namespace obscal::detail {

// Builds the prior factor. `removed` are the data pointers of the blocks in M.
Factor marginalize(const std::vector<Factor>& factors, const std::set<const double*>& removed, double huber_scale);

}  // namespace obscal::detail
