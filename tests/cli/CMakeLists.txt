target_sources(rtmor_tests PRIVATE test_cli_info.cpp test_cli_sparse_path.cpp test_option_checks.cpp)
# test_option_checks.cpp includes cli/option_checks.hpp.
target_link_libraries(rtmor_tests PRIVATE CLI11::CLI11)
