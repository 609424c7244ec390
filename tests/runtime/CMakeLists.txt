# Tests of the header-only runtime and of rtmor-rig-demo.
target_sources(rtmor_tests PRIVATE
  test_latency_histogram.cpp
  test_periodic_timer.cpp
  test_deadline_monitor.cpp
  test_simulated_rig.cpp
  test_pid.cpp
  test_pid_tuning.cpp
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

# Every runtime header compiles warning-free as C++17 with the rig's strictest flags, on its
# own (the rig build has none of the project's settings).
add_test(NAME runtime_headers_compile_cxx17_werror
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -Wall -Wextra -Wpedantic -Wconversion
                 -Wsign-conversion -Wshadow -Werror -fsyntax-only
                 -I${PROJECT_SOURCE_DIR}/runtime ${CMAKE_CURRENT_SOURCE_DIR}/all_runtime_headers.cpp)

# The fake UDP I/O target (tools/fake_udp_target.hpp): in process (test_udp.cpp) and as the
# process rtmor-fake-udp-target (test_udp_process.cpp runs it).
target_include_directories(rtmor_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools)
target_compile_definitions(rtmor_tests PRIVATE
  RTMOR_FAKE_UDP_TARGET_EXE="$<TARGET_FILE:rtmor-fake-udp-target>")
add_dependencies(rtmor_tests rtmor-fake-udp-target)
