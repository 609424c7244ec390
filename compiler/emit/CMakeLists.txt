# Sources of this stage are listed here as they are written (see docs/architecture.md).
target_sources(rtmor_compiler PRIVATE number_format.cpp cpp_header.cpp c_wrapper.cpp comment_text.cpp
                                      generated_identifiers.cpp steady_state.cpp kept_modes.cpp)
