# Sources of this stage are listed here as they are written (see docs/architecture.md).
target_sources(rtmor_compiler PRIVATE gaussian_stream.cpp test_signals.cpp csv_signal.cpp
               time_response.cpp error_measures.cpp metric.cpp metric_report.cpp)
