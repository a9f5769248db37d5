#include <gtest/gtest.h>
#include <iostream>
#include "calibration_data.h"
#include "obscal/calib/calibrator.h"
#include "obscal/output/verdict_text.h"
#include "obscal/simulation/motion_type.h"
namespace obscal {
TEST(Scan, Motions) {
  for (simulation::MotionType m : simulation::allMotionTypes()) {
    for (bool pos : {false, true}) {
      test::CalibrationCase c; c.imu_body = true; c.motion = m; c.position_sensor = pos; c.global_position_sigma_m = 0.01;
      c.duration_s = 30;
      Calibrator cal(test::optionsFor(c));
      test::feed(cal, c, test::simulateCase(c));
      CalibrationEstimate e = cal.estimate();
      std::cout << simulation::motionTypeName(m) << (pos ? " GPS" : " pose") << ": valid " << e.valid << " " << (e.valid ? "" : e.status) << "\n";
      for (const ParameterReport& p : e.parameters) {
        Eigen::VectorXd err;
        if (p.block == CalibrationBlock::kExtrinsicRotation) err = (e.T_bc.rotation() * c.T_bc.rotation().inverse()).Log();
        else if (p.block == CalibrationBlock::kExtrinsicTranslation) err = e.T_bc.translation() - c.T_bc.translation();
        else err = Eigen::VectorXd::Constant(1, e.tau_bc_s - c.tau_bc_s);
        std::cout << "   " << calibrationBlockName(p.block) << " trusted " << p.trusted << " err " << err.transpose() << " sd " << p.stddev.transpose() << " | " << output::parameterReason(p) << "\n";
      }
    }
  }
}
}
