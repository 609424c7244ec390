# Finds the parts of SuiteSparse rtmor uses (CHOLMOD, UMFPACK, KLU) and defines imported targets
# SuiteSparse::cholmod, SuiteSparse::umfpack, SuiteSparse::klu.
#
# Debian 12 ships SuiteSparse 5.12, which installs neither CMake package files nor pkg-config
# files, so the headers and libraries are located directly.
include(FindPackageHandleStandardArgs)

find_path(SuiteSparse_INCLUDE_DIR NAMES cholmod.h PATH_SUFFIXES suitesparse)
set(_rtmor_ss_parts suitesparseconfig amd colamd camd ccolamd cholmod umfpack klu btf)
foreach(part IN LISTS _rtmor_ss_parts)
  find_library(SuiteSparse_${part}_LIBRARY NAMES ${part})
  list(APPEND _rtmor_ss_required SuiteSparse_${part}_LIBRARY)
endforeach()
find_package_handle_standard_args(SuiteSparseParts
  REQUIRED_VARS SuiteSparse_INCLUDE_DIR ${_rtmor_ss_required})

if(SuiteSparseParts_FOUND)
  foreach(part IN LISTS _rtmor_ss_parts)
    if(NOT TARGET SuiteSparse::${part})
      add_library(SuiteSparse::${part} UNKNOWN IMPORTED)
      set_target_properties(SuiteSparse::${part} PROPERTIES
        IMPORTED_LOCATION "${SuiteSparse_${part}_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparse_INCLUDE_DIR}")
    endif()
  endforeach()
  set_property(TARGET SuiteSparse::cholmod APPEND PROPERTY INTERFACE_LINK_LIBRARIES
    SuiteSparse::amd SuiteSparse::colamd SuiteSparse::camd SuiteSparse::ccolamd
    SuiteSparse::suitesparseconfig)
  set_property(TARGET SuiteSparse::umfpack APPEND PROPERTY INTERFACE_LINK_LIBRARIES
    SuiteSparse::cholmod SuiteSparse::amd SuiteSparse::suitesparseconfig)
  set_property(TARGET SuiteSparse::klu APPEND PROPERTY INTERFACE_LINK_LIBRARIES
    SuiteSparse::btf SuiteSparse::amd SuiteSparse::colamd SuiteSparse::suitesparseconfig)
endif()
