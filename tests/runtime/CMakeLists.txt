# Tests of the header-only runtime and of rtmor-rig-demo.
target_sources(rtmor_tests PRIVATE
  test_latency_histogram.cpp
  test_periodic_timer.cpp
  test_deadline_monitor.cpp
  test_pid.cpp
  test_safety.cpp
  test_log.cpp
  test_log_full_disk.cpp
  test_udp.cpp
  test_udp_process.cpp
  test_hil_loop.cpp
  test_run_end.cpp
  test_allocation_free.cpp
  test_rig_config.cpp
  test_rig_demo.cpp
  test_washer_closed_form.cpp
)
target_link_libraries(rtmor_tests PRIVATE rtmor::runtime rtmor_rig_config)
target_compile_definitions(rtmor_tests PRIVATE RTMOR_RIG_DEMO_EXE="$<TARGET_FILE:rtmor-rig-demo>")
add_dependencies(rtmor_tests rtmor-rig-demo)
target_link_libraries(rtmor_tests PRIVATE rtmor_demo_washer_models)

add_subdirectory(paper_rig)

# Every runtime header compiles warning-free as C++17 with the rig's strictest flags, on its
# own (the rig build has none of the project's settings).
set(rig_cxx17_flags -std=c++17 -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow
    -Werror)
add_test(NAME runtime_headers_compile_cxx17_werror
         COMMAND ${CMAKE_CXX_COMPILER} ${rig_cxx17_flags} -fsyntax-only
                 -I${PROJECT_SOURCE_DIR}/runtime ${CMAKE_CURRENT_SOURCE_DIR}/all_runtime_headers.cpp)
# The generic layer (runtime/rtmor/rt/*.hpp) compiles without the paper's rig
# (rt/paper_rig/): generic_runtime_headers.cpp includes every generic header, the check fails
# when one is missing from it or when the headers it pulls in include a paper_rig/ header.
add_test(NAME runtime_generic_headers_without_rig
         COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} "-DFLAGS=${rig_cxx17_flags}"
                 -DRUNTIME_DIR=${PROJECT_SOURCE_DIR}/runtime
                 -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/generic_runtime_headers.cpp
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_generic_headers.cmake)

# The fake UDP I/O target (tools/fake_udp_target.hpp): in process (test_udp.cpp) and as the
# process rtmor-fake-udp-target (test_udp_process.cpp runs it).
target_include_directories(rtmor_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools)
target_compile_definitions(rtmor_tests PRIVATE
  RTMOR_FAKE_UDP_TARGET_EXE="$<TARGET_FILE:rtmor-fake-udp-target>")
add_dependencies(rtmor_tests rtmor-fake-udp-target)
