# Benchmarks: built with the project, never run by ctest (see docs/performance.md).
add_executable(bench_readers bench_readers.cpp)
target_link_libraries(bench_readers PRIVATE rtmor_compiler rtmor_warnings)
