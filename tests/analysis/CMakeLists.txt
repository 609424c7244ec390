target_sources(rtmor_tests PRIVATE
  test_real_schur.cpp
  test_additive_decomposition.cpp
  test_leading_singular_vectors.cpp
  test_dc_gain.cpp
  test_system_norms.cpp
)
