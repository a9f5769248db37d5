// Typed exceptions thrown at obscal's API boundaries.
//
// Contract: a library function never terminates the process; when its input violates its contract
// it throws one of these types, with a message naming the offending value or field. Callers (the
// tools) translate them into exit codes and user-facing messages.
#pragma once

#include <stdexcept>
#include <string>

namespace obscal {

// Base of every exception obscal throws deliberately.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An argument violates a documented precondition (NaN, wrong size, non-positive covariance...).
class InvalidArgument : public Error {
 public:
  using Error::Error;
};

// A matrix or quaternion that should be a group element is not (non-orthonormal, det <= 0,
// non-unit quaternion beyond tolerance).
class InvalidGroupElement : public InvalidArgument {
 public:
  using InvalidArgument::InvalidArgument;
};

// A time query outside the span a trajectory covers.
class OutOfRange : public Error {
 public:
  using Error::Error;
};

// A numerical computation produced no usable result (non-finite residuals, a failed solve).
class NumericalFailure : public Error {
 public:
  using Error::Error;
};

}  // namespace obscal
