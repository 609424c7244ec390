# Runtime benchmarks: built with the project, run by hand (see docs/performance.md), not by ctest.
add_executable(rtmor-bench-runtime bench_runtime.cpp)
target_include_directories(rtmor-bench-runtime PRIVATE ${PROJECT_SOURCE_DIR}/examples)
target_link_libraries(rtmor-bench-runtime PRIVATE rtmor::runtime rtmor_demo_washer_models rtmor_warnings
                      CLI11::CLI11)
