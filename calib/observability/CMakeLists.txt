# obscal::observability -- observability matrices of the sensor configurations, rank and nullspace
# with a unit-aware criterion, Schur-complement marginals onto the calibration, motion classes and
# the explanation of every null direction. See docs/observability.md.
obscal_engine_library(observability
  SOURCES
  src/parameters.cpp
  src/observability_system.cpp
  src/motion_sample.cpp
  src/pose_sensor_systems.cpp
  src/block_verdict.cpp
  src/observability_analysis.cpp
  src/motion_classes.cpp
  src/null_directions.cpp
  src/vins_system.cpp
  src/vins_null_directions.cpp
  src/imu_sensor_systems.cpp
  src/imu_null_directions.cpp
  src/degeneracy_check.cpp
  PUBLIC obscal::core obscal::models obscal::stm Eigen3::Eigen)
