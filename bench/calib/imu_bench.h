// The IMU-body section of calib_bench (issue 12): Monte Carlo RMSE against the Cramer-Rao bound and
// NEES of IMU + global pose on simulated general motion, and the speed on 10 minutes of 200 Hz IMU
// with 20 Hz poses.
#pragma once

namespace obscal::bench {

void runImuBench(int runs, double speed_duration_s);

}  // namespace obscal::bench
