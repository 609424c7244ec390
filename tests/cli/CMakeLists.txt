target_sources(rtmor_tests PRIVATE test_cli_info.cpp test_cli_sparse_path.cpp test_cli_inputs.cpp test_cli_outputs.cpp test_empty_models.cpp
               test_option_checks.cpp
               test_option_values.cpp test_cli_failures.cpp
               test_cli_norm.cpp)
# The option tests run every program that takes options, and include cli/option_checks.hpp.
target_link_libraries(rtmor_tests PRIVATE CLI11::CLI11)
target_compile_definitions(rtmor_tests PRIVATE
  RTMOR_PAPER_VALIDATION_EXE="$<TARGET_FILE:rtmor-paper-validation>"
  RTMOR_GENERATE_EXE="$<TARGET_FILE:rtmor-generate>")
add_dependencies(rtmor_tests rtmor-paper-validation rtmor-generate)
