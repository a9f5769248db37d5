add_subdirectory(observability)   # obscal::observability
add_subdirectory(initialization)  # obscal::initialization -- initial values without user input
add_subdirectory(calibrator)      # obscal::calib -- the sliding-window calibrator
