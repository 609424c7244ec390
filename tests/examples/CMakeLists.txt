# examples/washer_rig as a rig team builds it: against the installed package, with
# WASHER_RIG_CHECK=ON, so the test fails when the committed generated/ sources are stale; then
# 1 s of the simulated loop with its summary checked (washer_rig_test.cmake). A second
# configure, of a copy whose generated header was altered, must fail the check.
add_test(NAME example_washer_rig_installed_package
         COMMAND ${CMAKE_COMMAND}
                 -DPREFIX=${RTMOR_TEST_PREFIX}
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/washer_rig_test
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DCXX_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/washer_rig_test.cmake)
# RUN_SERIAL: its 1 s loop at 5 kHz runs best-effort, and the heavy reduction tests beside it on
# a 2-core machine made it overrun into safety trips (seen twice in parallel runs).
set_tests_properties(example_washer_rig_installed_package PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE
                     FIXTURES_REQUIRED rtmor_installed)

# The SVG chart writer of examples/paper_validation (docs/figures).
target_sources(rtmor_tests PRIVATE test_svg_chart.cpp
               ${PROJECT_SOURCE_DIR}/examples/paper_validation/svg_chart.cpp)
target_include_directories(rtmor_tests PRIVATE ${PROJECT_SOURCE_DIR}/examples)
find_package(EXPAT REQUIRED)
target_link_libraries(rtmor_tests PRIVATE EXPAT::EXPAT)
