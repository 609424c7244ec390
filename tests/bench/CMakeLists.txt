# Benchmarks: built with the project, not run by ctest (results in docs/performance.md).
# rtmor_bench_models generates the benchmark's model headers at build time; rtmor_bench_step
# times them.
add_executable(rtmor_bench_models bench_models.cpp)
target_link_libraries(rtmor_bench_models PRIVATE rtmor_compiler rtmor_warnings)

set(bench_generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_command(OUTPUT ${bench_generated}/bench_models.hpp
  COMMAND rtmor_bench_models ${bench_generated}
  DEPENDS rtmor_bench_models
  COMMENT "generating the benchmark's model headers"
  VERBATIM)
add_custom_target(rtmor_bench_headers DEPENDS ${bench_generated}/bench_models.hpp)

add_executable(rtmor_bench_step bench_step.cpp)
add_dependencies(rtmor_bench_step rtmor_bench_headers)
target_include_directories(rtmor_bench_step PRIVATE ${bench_generated})
target_link_libraries(rtmor_bench_step PRIVATE Eigen3::Eigen rtmor_warnings)
# Benchmarks: built with the project, run by hand (tests/bench/bt_vs_octave.sh), not by ctest.
add_executable(bench_hsv bench_hsv.cpp)
target_link_libraries(bench_hsv PRIVATE rtmor_compiler rtmor_warnings fmt::fmt)
# Benchmarks: built with the project, run by hand (tests/bench/run-sparse-bench), not by ctest.
add_executable(rtmor-bench-sparse-hsv bench_sparse_hsv.cpp)
target_link_libraries(rtmor-bench-sparse-hsv PRIVATE rtmor_compiler rtmor_warnings CLI11::CLI11)
# Benchmarks: built with the project, never run by ctest (see docs/performance.md).
add_executable(bench_readers bench_readers.cpp)
target_link_libraries(bench_readers PRIVATE rtmor_compiler rtmor_warnings)
