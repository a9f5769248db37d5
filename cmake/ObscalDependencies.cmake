# Finds every dependency obscal builds against. All come from Debian's packages (scripts/setup.sh).

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)

# Debian ships GeographicLib's CMake find-module outside CMake's default module path.
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)

# libapriltag (AprilGrid rendering and detection). Found once, here: its export file refuses a second
# find_package in another directory once one of its targets is visible.
find_package(apriltag REQUIRED)

if(OBSCAL_WITH_ROS)
  # ROS 1's CMake configs run catkin's Python helpers; they need the system interpreter, which has
  # catkin_pkg (a pyenv python3 on PATH does not).
  set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python used by catkin's CMake helpers")
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python used by catkin's CMake helpers")
  set(OBSCAL_ROS_COMPONENTS roscpp rosbag tf2 tf2_ros tf2_msgs nav_msgs geometry_msgs sensor_msgs diagnostic_msgs
                            std_msgs topic_tools)
  foreach(component ${OBSCAL_ROS_COMPONENTS})
    find_package(${component} QUIET)
    if(NOT ${component}_FOUND)
      message(FATAL_ERROR "OBSCAL_WITH_ROS is ON but the ROS 1 package '${component}' was not found. "
                          "Run scripts/setup.sh to install it, or configure with -DOBSCAL_WITH_ROS=OFF.")
    endif()
  endforeach()
endif()

if(OBSCAL_WITH_LCM)
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(LCM QUIET IMPORTED_TARGET lcm)
  endif()
  find_program(LCM_GEN_EXECUTABLE lcm-gen)
  if(NOT LCM_FOUND OR NOT LCM_GEN_EXECUTABLE)
    message(FATAL_ERROR "OBSCAL_WITH_LCM is ON but LCM (pkg-config module 'lcm' and the lcm-gen tool) was not "
                        "found. Run scripts/setup.sh to install liblcm-dev, liblcm-bin and libglib2.0-dev, or "
                        "configure with -DOBSCAL_WITH_LCM=OFF.")
  endif()
endif()

if(OBSCAL_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
