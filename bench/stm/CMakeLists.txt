# stm_bench: closed-form versus integrated IMU state transition matrices (not a test).
add_executable(stm_bench stm_bench.cpp)
target_link_libraries(stm_bench PRIVATE obscal::stm)
obscal_set_warnings(stm_bench)
