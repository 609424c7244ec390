# Every document and heading the sources cite exists in the repository (check_citations.sh).
add_test(NAME docs_citations
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_citations.sh ${PROJECT_SOURCE_DIR})

# docs/first-rig.md built and run as a reader follows it, against the installed package
# (first_rig_test.sh). RUN_SERIAL: its loops run best-effort for 2 s each.
add_test(NAME docs_first_rig
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/first_rig_test.sh
                 ${PROJECT_SOURCE_DIR}/docs/first-rig.md ${RTMOR_TEST_PREFIX}
                 ${CMAKE_CURRENT_BINARY_DIR}/first_rig_test ${PROJECT_SOURCE_DIR}/docs/runtime.md)
set(first_rig_environment "CMAKE_GENERATOR=${CMAKE_GENERATOR}" "CXX=${CMAKE_CXX_COMPILER}")
if(CMAKE_CXX_COMPILER_LAUNCHER)
  list(APPEND first_rig_environment "CMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
       "CMAKE_C_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}")
endif()
set_tests_properties(docs_first_rig PROPERTIES ENVIRONMENT "${first_rig_environment}"
                     FIXTURES_REQUIRED rtmor_installed RUN_SERIAL TRUE TIMEOUT 600)
