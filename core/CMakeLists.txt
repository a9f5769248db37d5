# obscal::core -- Lie groups, Ceres manifolds, stamped trajectories, time types, the Schur complement.
obscal_engine_library(core
  SOURCES
  src/so3.cpp
  src/se3.cpp
  src/se23.cpp
  src/ceres_manifolds.cpp
  src/trajectory.cpp
  src/pose_interpolation.cpp
  src/schur_complement.cpp
  PUBLIC Eigen3::Eigen Ceres::ceres)
