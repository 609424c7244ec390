# The offline tool: library rtmor_compiler (one folder per pipeline stage) and executable rtmor.
add_library(rtmor_compiler STATIC)
target_include_directories(rtmor_compiler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rtmor_compiler
  PUBLIC Eigen3::Eigen fmt::fmt
  PRIVATE rtmor_warnings yaml-cpp nlohmann_json::nlohmann_json)
target_compile_definitions(rtmor_compiler PUBLIC RTMOR_VERSION="${PROJECT_VERSION}")

# LAPACK through LAPACKE (Debian liblapacke-dev; the LAPACK/BLAS behind it is OpenBLAS when
# libopenblas-dev is installed): real Schur form, reordering and Sylvester solves of analysis/.
find_path(LAPACKE_INCLUDE_DIR lapacke.h REQUIRED)
find_library(LAPACKE_LIBRARY lapacke REQUIRED)
find_library(LAPACK_LIBRARY lapack REQUIRED)
target_include_directories(rtmor_compiler SYSTEM PRIVATE ${LAPACKE_INCLUDE_DIR})
target_link_libraries(rtmor_compiler PRIVATE ${LAPACKE_LIBRARY} ${LAPACK_LIBRARY})

# Expat (Debian libexpat1-dev) parses the MotionSolve XML model that io/motionsolve_xml reads
# names from: XML's entities, CDATA and encodings are a parser's job, not a name scanner's.
find_package(EXPAT REQUIRED)
target_link_libraries(rtmor_compiler PRIVATE EXPAT::EXPAT)

# Each stage lists its own sources.
foreach(stage support io model analysis reduce discretize realize emit verify pipeline)
  add_subdirectory(${stage})
endforeach()

add_executable(rtmor)
add_subdirectory(cli)
target_link_libraries(rtmor PRIVATE rtmor_compiler rtmor_warnings CLI11::CLI11
                      nlohmann_json::nlohmann_json yaml-cpp)
