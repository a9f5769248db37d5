# observability_bench: degeneracy-check time per window versus window length, configurations A and C.
add_executable(observability_bench observability_bench.cpp)
target_link_libraries(observability_bench PRIVATE obscal::observability)
obscal_set_warnings(observability_bench)
