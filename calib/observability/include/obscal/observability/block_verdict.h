// One verdict per calibration block: unobservable, weakly observable or observable, from the
// unobservable subspace and the covariance of the calibration, both in tolerance units (one unit =
// one tolerance of the parameter, parameters.h). Used by the observability analysis
// (observability_analysis.h) and by the calibrator's gate (calib/calibration_gate.h), so that the
// two decide by the same rule.
//
// Contract of reportBlock(block, tolerance, null_rows, covariance, criterion)
//   null_rows: the block's rows (n x k) of an orthonormal basis (k columns) of the unobservable
//     subspace of the whole calibration; covariance: the block's n x n part of the calibration's
//     covariance on the complement of that subspace (pseudo-inverse of the marginal information).
//   - Unobservable directions: the left singular vectors of null_rows whose singular value exceeds
//     criterion.null_share. A singular value is the largest share (cosine of the principal angle)
//     that a unit direction of the subspace has in the block. Each is signed so that its largest
//     component is positive.
//   - Standard deviation per axis: +inf when the axis has a component above criterion.axis_share
//     along the block's unobservable directions (row norm of their basis), else
//     sqrt(covariance(i, i)) * tolerance (physical units).
//   - Weak directions (criterion.weak): kDirections: the eigenvectors of the covariance restricted
//     to the orthogonal complement of the unobservable directions whose standard deviation exceeds
//     one tolerance, largest first; kAxes: the unit axes whose finite standard deviation exceeds the
//     tolerance, largest first (ties: lower axis first).
//   - Verdict: kUnobservable if there is an unobservable direction, else kWeaklyObservable if there
//     is a weak one, else kObservable.
//
// The two criteria (why the numbers differ; everything else is the same rule):
//   kStructuralCriterion (observability analysis): the subspace is the exact structural nullspace of
//     nominal data, so any component above rounding (1e-6 against ~1e-15) counts, for blocks and for
//     axes alike; "weak" is judged on the covariance's eigen-directions, which is what the degeneracy
//     report explains (a weak combination of axes, e.g. the lever-arm height).
//   kEstimatedCriterion (the calibrator's gate): the subspace is spanned by analytic null directions
//     evaluated on estimated, noisy motion (axes and velocities known to ~1e-3), so a direction counts
//     for a block only with a clear share (0.1), and an axis is unbounded only with a component above
//     that noise (1e-3); "weak" is judged per axis, the quantity the calibrator reports and users
//     compare with their tolerance.
//
// Errors: InvalidArgument when the sizes do not fit or the tolerance is not positive.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "obscal/observability/parameters.h"

namespace obscal {

enum class Verdict { kObservable, kWeaklyObservable, kUnobservable };
// "observable", "weakly_observable", "unobservable".
std::string verdictName(Verdict verdict);

struct WeakDirection {
  Eigen::VectorXd direction;        // unit vector in the block (a unit axis with BlockCriterion::kAxes)
  double standard_deviation = 0.0;  // physical unit, > tolerance
};

struct CalibrationBlockReport {
  CalibrationBlock block = CalibrationBlock::kTimeOffset;
  Verdict verdict = Verdict::kObservable;
  double tolerance = 0.0;                               // physical unit
  Eigen::VectorXd standard_deviation;                   // per axis; +inf on unobservable axes
  // Orthonormal unit vectors in the block, each signed so that its largest component is positive.
  std::vector<Eigen::VectorXd> unobservable_directions;
  std::vector<WeakDirection> weak_directions;           // orthogonal to the unobservable ones
};

struct BlockCriterion {
  enum class Weak { kDirections, kAxes };
  double null_share = 1e-6;  // a subspace direction with a larger share in the block makes it unobservable
  double axis_share = 1e-6;  // an axis with a larger component along those directions is unbounded
  Weak weak = Weak::kDirections;
};

inline constexpr BlockCriterion kStructuralCriterion{1e-6, 1e-6, BlockCriterion::Weak::kDirections};
inline constexpr BlockCriterion kEstimatedCriterion{0.1, 1e-3, BlockCriterion::Weak::kAxes};

CalibrationBlockReport reportBlock(CalibrationBlock block, double tolerance, const Eigen::MatrixXd& null_rows,
                                   const Eigen::MatrixXd& covariance, const BlockCriterion& criterion);

// A direction and its negative are the same direction: the one whose largest component is positive,
// so that outputs are reproducible.
Eigen::VectorXd canonicalSign(const Eigen::VectorXd& direction);

}  // namespace obscal
