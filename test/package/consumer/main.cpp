// Links the installed engine: composes two poses and runs the observability gate on an empty
// calibrator, which must say that it waits for data.
#include <iostream>

#include "obscal/calib/calibrator.h"

int main() {
  const obscal::SE3 T = obscal::SE3::Exp(obscal::SE3::Tangent::Constant(0.1));
  obscal::Calibrator calibrator{obscal::CalibratorOptions()};
  const bool ok = (T * T.inverse()).isApprox(obscal::SE3(), 1e-12) && !calibrator.estimate().valid;
  std::cout << (ok ? "consumer ok" : "consumer FAILED") << "\n";
  return ok ? 0 : 1;
}
