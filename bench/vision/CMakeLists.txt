# vision_bench: target detection time per image (752 x 480 AprilGrid 6 x 6 and checkerboard) and
# render time (run from a Release build).
add_executable(vision_bench vision_bench.cpp)
target_link_libraries(vision_bench PRIVATE obscal::vision obscal::simulation)
obscal_set_warnings(vision_bench)
