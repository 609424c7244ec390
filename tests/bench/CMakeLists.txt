# Benchmarks: built with the project, run by hand (tests/bench/run-sparse-bench), not by ctest.
add_executable(rtmor-bench-sparse-hsv bench_sparse_hsv.cpp)
target_link_libraries(rtmor-bench-sparse-hsv PRIVATE rtmor_compiler rtmor_warnings CLI11::CLI11)
