// The one numerical-Jacobian helper every obscal test uses.
//
// centralDifferenceJacobian(f, x) differentiates f at x through the project's own perturbations:
// the input is perturbed with plus (left perturbation for groups, addition for vectors and
// scalars) and the output difference is taken with minus at f(x):
//   J.col(i) = (f(x [+] h e_i) [-] f(x)  -  f(x [+] -h e_i) [-] f(x)) / (2 h).
// EXPECT_JACOBIAN_NEAR prints both matrices and their difference on failure.
#pragma once

#include <sstream>
#include <type_traits>

#include <Eigen/Core>
#include <gtest/gtest.h>

namespace obscal::test {

// Perturbation traits: groups expose kDof, plus and minus; Eigen vectors and doubles are additive.
template <typename T, typename = void>
struct Perturbation {
  static constexpr int kDof = T::kDof;
  static T plus(const T& x, const Eigen::VectorXd& d) { return x.plus(d); }
  static Eigen::VectorXd minus(const T& y, const T& x) { return y.minus(x); }
};

template <typename T>
struct Perturbation<T, std::enable_if_t<std::is_base_of_v<Eigen::MatrixBase<T>, T>>> {
  static constexpr int kDof = T::RowsAtCompileTime;
  static T plus(const T& x, const Eigen::VectorXd& d) { return x + d; }
  static Eigen::VectorXd minus(const T& y, const T& x) { return y - x; }
};

template <>
struct Perturbation<double> {
  static constexpr int kDof = 1;
  static double plus(double x, const Eigen::VectorXd& d) { return x + d(0); }
  static Eigen::VectorXd minus(double y, double x) { return Eigen::VectorXd::Constant(1, y - x); }
};

template <typename F, typename In>
Eigen::MatrixXd centralDifferenceJacobian(F&& f, const In& x, double step = 1e-6) {
  using Out = std::decay_t<decltype(f(x))>;
  const auto y0 = f(x);
  const Eigen::Index n = Perturbation<In>::kDof;
  Eigen::MatrixXd J;
  for (Eigen::Index i = 0; i < n; ++i) {
    Eigen::VectorXd d = Eigen::VectorXd::Zero(n);
    d(i) = step;
    const Eigen::VectorXd forward = Perturbation<Out>::minus(f(Perturbation<In>::plus(x, d)), y0);
    const Eigen::VectorXd backward = Perturbation<Out>::minus(f(Perturbation<In>::plus(x, -d)), y0);
    if (J.size() == 0) J.resize(forward.size(), n);
    J.col(i) = (forward - backward) / (2.0 * step);
  }
  return J;
}

// Passes when max |analytic - numeric| <= tolerance * max(1, max |numeric|).
inline ::testing::AssertionResult jacobiansMatch(const char* analytic_expr, const char* numeric_expr, const char*,
                                                 const Eigen::MatrixXd& analytic, const Eigen::MatrixXd& numeric,
                                                 double tolerance) {
  if (analytic.rows() != numeric.rows() || analytic.cols() != numeric.cols()) {
    return ::testing::AssertionFailure() << analytic_expr << " is " << analytic.rows() << "x" << analytic.cols()
                                         << " but " << numeric_expr << " is " << numeric.rows() << "x"
                                         << numeric.cols();
  }
  const double scale = std::max(1.0, numeric.cwiseAbs().maxCoeff());
  const double error = (analytic - numeric).cwiseAbs().maxCoeff();
  if (error <= tolerance * scale) return ::testing::AssertionSuccess();
  const Eigen::IOFormat fmt(6, 0, "  ", "\n", "    [", "]");
  std::ostringstream msg;
  msg << "Jacobians differ by " << error << " (tolerance " << tolerance * scale << ")\n  analytic " << analytic_expr
      << ":\n"
      << analytic.format(fmt) << "\n  numeric " << numeric_expr << ":\n"
      << numeric.format(fmt) << "\n  analytic - numeric:\n"
      << (analytic - numeric).format(fmt);
  return ::testing::AssertionFailure() << msg.str();
}

}  // namespace obscal::test

#define EXPECT_JACOBIAN_NEAR(analytic, numeric, tolerance) \
  EXPECT_PRED_FORMAT3(::obscal::test::jacobiansMatch, analytic, numeric, tolerance)
