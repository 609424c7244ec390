cmake_minimum_required(VERSION 3.25)
project(rtmor VERSION 0.1.0 DESCRIPTION "Model-reduction compiler and real-time runtime for HIL rigs"
        LANGUAGES CXX)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

option(RTMOR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RTMOR_BUILD_TESTS "Build the test suite" ON)
option(RTMOR_BUILD_BENCHMARKS "Build the benchmarks (tests/bench; run by hand)" ON)

# Warnings for the project's own targets (not for the dependencies' headers, which are SYSTEM).
add_library(rtmor_warnings INTERFACE)
target_compile_options(rtmor_warnings INTERFACE -Wall -Wextra -Wpedantic -Wconversion
                       -Wsign-conversion -Wshadow -Wnon-virtual-dtor)
# GCC 12 reports false positives from inside libstdc++ and Eigen once they are inlined into our
# code: -Wrestrict on std::string concatenation (GCC bug 105329) and -Wmaybe-uninitialized on
# Eigen's packet loads of fixed-size temporaries. Both are switched off for GCC 12 only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(rtmor_warnings INTERFACE -Wno-restrict -Wno-maybe-uninitialized)
endif()

if(RTMOR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

option(RTMOR_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; see tests/fuzz/run.sh)" OFF)
if(RTMOR_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(SuiteSparseParts REQUIRED)

add_subdirectory(runtime)
add_subdirectory(compiler)
add_subdirectory(models/washer_multibody/generator)
# The project's own model headers are generated at build time by the compiler it builds, with
# the same function a rig build gets from find_package(rtmor); the target name (not a path)
# makes the generation depend on the compiler target.
include(rtmorAddModel)
set(RTMOR_EXECUTABLE rtmor)
add_subdirectory(examples/rig_demo)
add_subdirectory(examples/paper_validation)
add_subdirectory(tools)

if(RTMOR_BUILD_TESTS)
  find_package(doctest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()

# Installation and the CMake package a rig build finds with find_package(rtmor).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS rtmor rtmor-fake-udp-target RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set_target_properties(rtmor_runtime PROPERTIES EXPORT_NAME runtime)
install(TARGETS rtmor_runtime EXPORT rtmorTargets)
install(DIRECTORY runtime/rtmor DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT rtmorTargets NAMESPACE rtmor:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rtmor)
configure_package_config_file(cmake/rtmorConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/rtmorConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rtmor
  PATH_VARS CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rtmorConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rtmorConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/rtmorConfigVersion.cmake cmake/rtmorAddModel.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rtmor)
# What `cmake --install` copies, and nothing else: scripts/run-example builds this target, not
# the tests and benchmarks.
add_custom_target(rtmor_package)
add_dependencies(rtmor_package rtmor rtmor_runtime rtmor-fake-udp-target)

if(RTMOR_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
