# Sources of this stage are listed here as they are written (see docs/architecture.md).
target_sources(rtmor_compiler PRIVATE poles.cpp modes.cpp dc_gain.cpp model_summary.cpp
  real_schur.cpp spectral_separation.cpp additive_decomposition.cpp equilibration.cpp gramian_factors.cpp
  dense_svd.cpp leading_singular_vectors.cpp upper_triangular_product.cpp approximation_error.cpp hankel_singular_values.cpp frequency_response.cpp hinf_norm.cpp peak_frequency.cpp h2_norm.cpp
  frequency_limited_gramians.cpp bilinear_transform.cpp)
