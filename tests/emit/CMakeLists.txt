target_sources(rtmor_tests PRIVATE test_generated_header.cpp test_compile_cli.cpp test_c_wrapper.cpp
                                   test_spec_units.cpp test_compile_reduced_order.cpp
                                   test_generated_names.cpp test_header_explains.cpp)
# The generated headers are compiled at test time with the compiler that builds the project.
target_compile_definitions(rtmor_tests PRIVATE RTMOR_TEST_CXX="${CMAKE_CXX_COMPILER}")
# The C interface (emit/c_wrapper.hpp) is compiled as C99 by the system C compiler.
find_program(RTMOR_TEST_CC NAMES cc gcc clang REQUIRED)
target_compile_definitions(rtmor_tests PRIVATE RTMOR_TEST_CC="${RTMOR_TEST_CC}")
