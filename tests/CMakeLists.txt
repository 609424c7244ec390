include(doctest)

# One doctest executable holds the unit and integration tests; doctest_discover_tests registers
# each TEST_CASE with ctest under its own name. Each test folder lists its own sources.
add_executable(rtmor_tests main.cpp)
target_include_directories(rtmor_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rtmor_tests PRIVATE rtmor_compiler rtmor_warnings doctest::doctest
                      nlohmann_json::nlohmann_json)
target_compile_definitions(rtmor_tests PRIVATE
  RTMOR_EXE="$<TARGET_FILE:rtmor>"
  RTMOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(rtmor_tests rtmor)

add_subdirectory(support)
add_subdirectory(model)
add_subdirectory(analysis)
add_subdirectory(cli)
add_subdirectory(io)
add_subdirectory(models)
add_subdirectory(runtime)
add_subdirectory(verify)
add_subdirectory(discretize)
add_subdirectory(docs)
add_subdirectory(emit)
add_subdirectory(realize)
add_subdirectory(reduce)
add_subdirectory(sparse)
add_subdirectory(examples)
if(RTMOR_BUILD_BENCHMARKS)
  add_subdirectory(bench)
  add_subdirectory(bench/runtime)
endif()

doctest_discover_tests(rtmor_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# A case name with ';' or unbalanced square brackets is split or merged by the discovery into
# ctest entries whose filter matches no case, which then pass without running anything.
add_test(NAME test_case_names_are_ctest_safe
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_test_names.sh $<TARGET_FILE:rtmor_tests>)
