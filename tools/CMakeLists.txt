add_subdirectory(simulation)  # obscal::simulation and obscal_simulate
