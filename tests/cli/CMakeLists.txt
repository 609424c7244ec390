target_sources(rtmor_tests PRIVATE test_cli_info.cpp)
