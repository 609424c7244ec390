# Sources of this stage are listed here as they are written (see docs/architecture.md).
target_sources(rtmor_compiler PRIVATE balanced_truncation.cpp)
