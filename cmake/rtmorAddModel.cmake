# rtmor_add_model(<target> SPEC <spec.yaml> DIRECTORY <dir> HEADERS <file>... [DEPENDS <file>...]
#                 [CHECK])
#
# Makes <target> an INTERFACE library whose include directory <dir> holds the model headers that
# `rtmor compile <spec.yaml>` produces (HEADERS: their names inside <dir>; DEPENDS: the model
# files the spec reads, so a changed model regenerates).
#
# Without CHECK the headers are generated at build time into <dir>. With CHECK (for a rig's CI,
# where the generated sources are committed) nothing is written: the build runs
# `rtmor compile --check`, which fails the build when the committed files in <dir> are not
# byte-for-byte what the compiler produces.
#
# The rtmor executable is RTMOR_EXECUTABLE: the installed program's path (set by
# find_package(rtmor)), or, inside rtmor's own build, the name of the `rtmor` target. Either way
# the generation depends on it, so a rebuilt or reinstalled compiler regenerates (or rechecks)
# the headers; a target name also orders the build (the compiler is built first).
function(rtmor_add_model target)
  cmake_parse_arguments(ARG "CHECK" "SPEC;DIRECTORY" "HEADERS;DEPENDS" ${ARGN})
  if(NOT ARG_SPEC OR NOT ARG_DIRECTORY OR NOT ARG_HEADERS)
    message(FATAL_ERROR "rtmor_add_model(${target}): SPEC, DIRECTORY and HEADERS are required")
  endif()
  if(NOT RTMOR_EXECUTABLE)
    message(FATAL_ERROR "rtmor_add_model(${target}): RTMOR_EXECUTABLE is not set")
  endif()
  get_filename_component(spec "${ARG_SPEC}" ABSOLUTE)
  get_filename_component(dir "${ARG_DIRECTORY}" ABSOLUTE)
  set(headers)
  foreach(header IN LISTS ARG_HEADERS)
    list(APPEND headers "${dir}/${header}")
  endforeach()

  if(ARG_CHECK)
    set(stamp "${CMAKE_CURRENT_BINARY_DIR}/${target}.rtmor-check")
    add_custom_command(OUTPUT "${stamp}"
      COMMAND "${RTMOR_EXECUTABLE}" compile --check "${spec}" -o "${dir}"
      COMMAND "${CMAKE_COMMAND}" -E touch "${stamp}"
      DEPENDS "${spec}" "${RTMOR_EXECUTABLE}" ${ARG_DEPENDS} ${headers}
      COMMENT "rtmor compile --check ${ARG_SPEC}"
      VERBATIM)
  else()
    set(stamp ${headers})
    add_custom_command(OUTPUT ${headers}
      COMMAND "${RTMOR_EXECUTABLE}" compile "${spec}" -o "${dir}"
      DEPENDS "${spec}" "${RTMOR_EXECUTABLE}" ${ARG_DEPENDS}
      COMMENT "rtmor compile ${ARG_SPEC}"
      VERBATIM)
  endif()
  add_custom_target(${target}_sources DEPENDS ${stamp})
  add_library(${target} INTERFACE)
  target_include_directories(${target} INTERFACE "${dir}")
  add_dependencies(${target} ${target}_sources)
endfunction()
