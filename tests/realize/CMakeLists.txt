target_sources(rtmor_tests PRIVATE test_realization.cpp)
