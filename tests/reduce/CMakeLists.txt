target_sources(rtmor_tests PRIVATE
  test_balanced_truncation.cpp
  test_cli_reduce.cpp
  test_no_state_kept.cpp
  test_rigid_body_modes.cpp
  test_tall_matrices.cpp
  test_reduction_path.cpp
  test_descriptor_reduction.cpp
  test_frequency_limited_reduction.cpp
  test_cli_frequency_limited.cpp
  test_hankel_norm_approximation.cpp
  test_cli_hankel_norm.cpp
)
target_link_libraries(rtmor_tests PRIVATE rtmor_washer_model)
