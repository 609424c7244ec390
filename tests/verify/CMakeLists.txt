target_sources(rtmor_tests PRIVATE
  test_signals_and_csv.cpp
  test_time_response.cpp
  test_metrics.cpp
  test_html_report.cpp
  test_sparse_frequency_response.cpp
  test_trapezoidal_response.cpp
  test_comparison.cpp
  test_verify_spec.cpp
  test_compare_cli.cpp
)
