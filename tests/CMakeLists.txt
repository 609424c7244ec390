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

# The rtmor package as a rig team gets it: this build installed into a prefix of the build tree,
# once, for the tests that build a project against it (fixture rtmor_installed: docs_first_rig,
# example_washer_rig_installed_package).
set(RTMOR_TEST_PREFIX ${PROJECT_BINARY_DIR}/tests/installed_rtmor)
add_test(NAME installed_package_setup
         COMMAND sh -c "rm -rf \"$1\" && \"$2\" --install \"$3\" --prefix \"$1\" >/dev/null"
                 sh ${RTMOR_TEST_PREFIX} ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR})
set_tests_properties(installed_package_setup PROPERTIES FIXTURES_SETUP rtmor_installed)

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
