# Tests of the paper's rig layer of the runtime (runtime/rtmor/rt/paper_rig/).
target_sources(rtmor_tests PRIVATE
  test_simulated_rig.cpp
  test_pid_tuning.cpp
  test_shaker_controller.cpp
)
