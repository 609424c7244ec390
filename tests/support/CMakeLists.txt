# Tests of compiler/support/ (the helpers beside them here are the tests' own fixtures).
target_sources(rtmor_tests PRIVATE
  test_sha256.cpp
  test_input_file.cpp
  test_output_files.cpp
  test_failure_report.cpp
)
# test_failure_report.cpp throws yaml-cpp's exceptions itself.
target_link_libraries(rtmor_tests PRIVATE yaml-cpp)
