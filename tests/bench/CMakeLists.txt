# Benchmarks: built with the project, run by hand (tests/bench/bt_vs_octave.sh), not by ctest.
add_executable(bench_hsv bench_hsv.cpp)
target_link_libraries(bench_hsv PRIVATE rtmor_compiler rtmor_warnings fmt::fmt)
