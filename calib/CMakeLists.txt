add_subdirectory(observability)  # obscal::observability
