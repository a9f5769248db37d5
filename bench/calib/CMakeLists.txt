# calib_bench: accuracy against the Cramer-Rao bound and NEES, comparison with OpenCV's hand-eye
# methods, and update latency / throughput / memory of the sliding-window calibrator (issue 5).
# A benchmark, not a test: run the Release build; it prints plain-text tables.
find_package(OpenCV 4 REQUIRED COMPONENTS core calib3d)
find_package(CLI11 CONFIG REQUIRED)

add_executable(calib_bench
  calib_bench.cpp
  accuracy_bench.cpp
  cramer_rao.cpp
  drift_bench.cpp
  hand_eye_bench.cpp
  imu_bench.cpp
  noise_runs.cpp
  opencv_hand_eye.cpp
  speed_bench.cpp)
target_include_directories(calib_bench SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# calibration_data.h, drift_cases.h, drift_bound.h, relative_motion_fit.h: the simulated cases the
# calibrator tests use, the drift cases' Cramer-Rao bound and the relative-motion fit (test/support).
target_link_libraries(calib_bench PRIVATE obscal_test_support obscal::io ${OpenCV_LIBS} CLI11::CLI11)
get_filename_component(OBSCAL_BENCH_SHARED_DATA_DIR ${PROJECT_SOURCE_DIR}/../shared/data ABSOLUTE)
target_compile_definitions(calib_bench PRIVATE OBSCAL_BENCH_SHARED_DATA_DIR="${OBSCAL_BENCH_SHARED_DATA_DIR}")
obscal_set_warnings(calib_bench)

# camera_cost_bench: ns per corner of the target reprojection factor and us per image of the target
# pose (issue 14), on test/support's synthetic target views.
add_executable(camera_cost_bench camera_cost_bench.cpp)
target_include_directories(camera_cost_bench PRIVATE ${PROJECT_SOURCE_DIR}/test/support)
target_link_libraries(camera_cost_bench PRIVATE obscal::calib obscal::initialization)
obscal_set_warnings(camera_cost_bench)

# camera_imu_bench: camera-IMU calibration against its Cramer-Rao bound over Monte Carlo runs, and the
# pipeline time of 60 s of 20 Hz images + 200 Hz IMU (issue 14; docs/camera_target.md "Bench").
add_executable(camera_imu_bench camera_imu_bench.cpp camera_imu_case.cpp camera_imu_cramer_rao.cpp)
target_link_libraries(camera_imu_bench PRIVATE obscal::calib obscal::simulation obscal::vision CLI11::CLI11)
obscal_set_warnings(camera_imu_bench)
