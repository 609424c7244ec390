# Sources of this stage are listed here as they are written (see docs/architecture.md).
target_sources(rtmor_compiler PRIVATE gaussian_stream.cpp test_signals.cpp csv_signal.cpp
               time_response.cpp error_measures.cpp metric.cpp metric_report.cpp
               plot_library.cpp html_report.cpp sparse_frequency_response.cpp trapezoidal_response.cpp
               comparison.cpp emitted_code.cpp)

# The HTML report inlines Debian's libjs-dygraphs (scripts/install-deps), embedded at build time
# so that the report opens offline and the tool needs no data files at run time.
find_path(RTMOR_DYGRAPHS_DIR dygraph.min.js PATHS /usr/share/javascript/dygraphs
          NO_DEFAULT_PATH REQUIRED)
include(RtmorEmbedFile)
rtmor_embed_files(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/dygraphs_embedded.cpp NAMESPACE rtmor::embedded
                  FILES dygraphs_js=${RTMOR_DYGRAPHS_DIR}/dygraph.min.js
                        dygraphs_css=${RTMOR_DYGRAPHS_DIR}/dygraph.min.css)
target_sources(rtmor_compiler PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/dygraphs_embedded.cpp)
