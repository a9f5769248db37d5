# Benchmark executables (Release build), one per library; each prints its numbers.
add_subdirectory(stm)
add_subdirectory(models)
add_subdirectory(observability)
add_subdirectory(calib)
if(OBSCAL_WITH_LCM)
  add_subdirectory(lcm)
endif()
add_subdirectory(calibrate)
