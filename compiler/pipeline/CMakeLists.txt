# The compile pipeline: the spec loader and the stages run in order (see docs/architecture.md).
target_sources(rtmor_compiler PRIVATE spec.cpp compile.cpp)
