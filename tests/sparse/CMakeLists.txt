target_sources(rtmor_tests PRIVATE test_low_rank_adi.cpp test_sparse_vs_dense.cpp
  test_sparse_marginal_part.cpp test_hsv_accuracy.cpp)
