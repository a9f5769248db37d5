# camera_sim_bench: render time per frame of a camera-IMU recording and detection error against the
# rendered truth, at 752 x 480 and at 376 x 240 (run from a Release build).
add_executable(camera_sim_bench camera_sim_bench.cpp)
target_link_libraries(camera_sim_bench PRIVATE obscal::simulation obscal::vision)
obscal_set_warnings(camera_sim_bench)
