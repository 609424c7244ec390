target_sources(rtmor_tests PRIVATE test_generated_header.cpp test_compile_cli.cpp)
# The generated headers are compiled at test time with the compiler that builds the project.
target_compile_definitions(rtmor_tests PRIVATE RTMOR_TEST_CXX="${CMAKE_CXX_COMPILER}")
