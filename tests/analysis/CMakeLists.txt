target_sources(rtmor_tests PRIVATE
  test_real_schur.cpp
  test_bilinear_transform.cpp
  test_additive_decomposition.cpp
  test_leading_singular_vectors.cpp
  test_dc_gain.cpp
  test_system_norms.cpp
  test_frequency_limited_gramians.cpp
  test_gramian_factors.cpp
  test_upper_triangular_product.cpp
  test_hinf_norm.cpp
  test_two_mass_analysis.cpp
)
