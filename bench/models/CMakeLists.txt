# models_bench: cost per call of the measurement models with Jacobians (run from a Release build).
add_executable(models_bench models_bench.cpp)
target_link_libraries(models_bench PRIVATE obscal::models)
obscal_set_warnings(models_bench)
