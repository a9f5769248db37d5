add_subdirectory(observability)   # obscal::observability
add_subdirectory(initialization)  # obscal::initialization -- initial values without user input
