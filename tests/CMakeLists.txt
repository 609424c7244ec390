include(doctest)

# One doctest executable holds the unit and integration tests; doctest_discover_tests registers
# each TEST_CASE with ctest under its own name.
add_executable(rtmor_tests)
target_sources(rtmor_tests PRIVATE
  main.cpp
  unit/test_sha256.cpp
  unit/test_number_token.cpp
  unit/test_matrix_market.cpp
  unit/test_state_space_validation.cpp
  unit/test_model_folder.cpp
  unit/test_two_mass_analysis.cpp
  cli/test_cli_info.cpp
)
target_include_directories(rtmor_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rtmor_tests PRIVATE rtmor_compiler rtmor_warnings doctest::doctest
                      nlohmann_json::nlohmann_json)
target_compile_definitions(rtmor_tests PRIVATE
  RTMOR_EXE="$<TARGET_FILE:rtmor>"
  RTMOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RTMOR_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(rtmor_tests rtmor)
doctest_discover_tests(rtmor_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
