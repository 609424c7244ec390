# The header-only rig runtime. It depends on the C++ standard library (and POSIX) only, so that
# a rig build needs nothing but a C++17 compiler and these headers.
add_library(rtmor_runtime INTERFACE)
add_library(rtmor::runtime ALIAS rtmor_runtime)
target_include_directories(rtmor_runtime INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
target_compile_features(rtmor_runtime INTERFACE cxx_std_17)
find_package(Threads REQUIRED)
target_link_libraries(rtmor_runtime INTERFACE Threads::Threads)
