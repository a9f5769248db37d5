add_subdirectory(stm)          # obscal::stm    -- process models and state transition matrices
add_subdirectory(measurement)  # obscal::models -- measurement models with analytic Jacobians
