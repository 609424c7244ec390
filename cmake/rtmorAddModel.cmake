# rtmor_add_model(<name> SPEC <spec.yaml> [DIRECTORY <dir>] [HEADERS <file>...]
#                 [DEPENDS <file>...] [CHECK])
#
# Makes <name> a library target for the model that `rtmor compile <spec.yaml>` generates (docs/
# cmake.md has every argument and an example): `target_link_libraries(app PRIVATE <name>)` gives
# the app the include directory, orders the generation before the app's compilation and, when
# the spec has `emit.c_wrapper: true`, links the wrapper's compiled source (then <name> is a
# STATIC library; else INTERFACE).
#
# The files come from the spec: at configure time `rtmor compile <spec> --list-outputs` prints
# the files it generates (emit.name, emit.c_wrapper, in emit.dir or DIRECTORY) and the files it
# reads (the spec, the model's files), which become the generation's outputs and dependencies.
# DIRECTORY (optional) overrides emit.dir, as `-o` does. HEADERS (optional) names files inside
# the directory the caller relies on; one the spec does not generate is a configure error.
# DEPENDS adds files the generation depends on beyond those rtmor lists. A changed spec
# re-runs the configuration (the file names may have changed).
#
# Without CHECK the files are generated at build time. With CHECK (for a rig's CI, where the
# generated sources are committed) nothing is written: the build runs `rtmor compile --check`,
# which fails the build when the committed files are not byte for byte what the compiler
# produces, and prints the command that regenerates them.
#
# The rtmor executable is RTMOR_EXECUTABLE: the installed program's path (set by
# find_package(rtmor)), or, inside rtmor's own build, the name of the `rtmor` target. Either way
# the generation depends on it, so a rebuilt or reinstalled compiler regenerates (or rechecks)
# the files. A target cannot run at configure time, so inside rtmor's own build DIRECTORY and
# HEADERS are required and are the generation's outputs, and DEPENDS its inputs.
function(rtmor_add_model name)
  cmake_parse_arguments(ARG "CHECK" "SPEC;DIRECTORY" "HEADERS;DEPENDS" ${ARGN})
  set(self "rtmor_add_model(${name})")
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "${self}: unknown arguments: ${ARG_UNPARSED_ARGUMENTS}; expected SPEC, "
                        "DIRECTORY, HEADERS, DEPENDS, CHECK")
  endif()
  if(NOT ARG_SPEC)
    message(FATAL_ERROR "${self}: SPEC <spec.yaml> is required")
  endif()
  if(NOT RTMOR_EXECUTABLE)
    message(FATAL_ERROR "${self}: RTMOR_EXECUTABLE is not set (find_package(rtmor) sets it)")
  endif()
  get_filename_component(spec "${ARG_SPEC}" ABSOLUTE)
  set(output_option)
  if(ARG_DIRECTORY)
    get_filename_component(dir "${ARG_DIRECTORY}" ABSOLUTE)
    set(output_option -o "${dir}")
  endif()

  set(outputs)
  set(inputs "${spec}")
  if(TARGET ${RTMOR_EXECUTABLE})
    if(NOT ARG_DIRECTORY OR NOT ARG_HEADERS)
      message(FATAL_ERROR "${self}: inside rtmor's own build (RTMOR_EXECUTABLE is the target "
                          "${RTMOR_EXECUTABLE}, which cannot run at configure time) DIRECTORY "
                          "and HEADERS are required")
    endif()
    foreach(header IN LISTS ARG_HEADERS)
      list(APPEND outputs "${dir}/${header}")
    endforeach()
  else()
    execute_process(COMMAND "${RTMOR_EXECUTABLE}" compile "${spec}" --list-outputs
                            ${output_option}
                    RESULT_VARIABLE rc OUTPUT_VARIABLE listing ERROR_VARIABLE error)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "${self}: `rtmor compile ${ARG_SPEC} --list-outputs` failed "
                          "(exit ${rc}):\n${error}")
    endif()
    string(REPLACE "\n" ";" lines "${listing}")
    foreach(line IN LISTS lines)
      if(line MATCHES "^output (.+)$")
        list(APPEND outputs "${CMAKE_MATCH_1}")
      elseif(line MATCHES "^input (.+)$")
        list(APPEND inputs "${CMAKE_MATCH_1}")
      endif()
    endforeach()
    if(NOT outputs)
      message(FATAL_ERROR "${self}: `rtmor compile --list-outputs` listed no files:\n${listing}")
    endif()
    list(GET outputs 0 first)
    get_filename_component(dir "${first}" DIRECTORY)
    # A HEADERS entry the spec does not generate would be an output nothing writes: the
    # generation would rerun on every build and the app would not find the file.
    set(produced)
    foreach(output IN LISTS outputs)
      file(RELATIVE_PATH relative "${dir}" "${output}")
      list(APPEND produced "${relative}")
    endforeach()
    foreach(header IN LISTS ARG_HEADERS)
      cmake_path(ABSOLUTE_PATH header BASE_DIRECTORY "${dir}" NORMALIZE OUTPUT_VARIABLE wanted)
      if(NOT wanted IN_LIST outputs)
        list(JOIN produced ", " produced_text)
        message(FATAL_ERROR "${self}: HEADERS entry '${header}' is not a file that ${ARG_SPEC} "
                            "generates; it generates, in ${dir}: ${produced_text}")
      endif()
    endforeach()
    # The file names depend on the spec: a changed spec configures again.
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${spec}")
  endif()
  list(APPEND inputs ${ARG_DEPENDS})

  if(ARG_CHECK)
    set(stamp "${CMAKE_CURRENT_BINARY_DIR}/${name}.rtmor-check")
    add_custom_command(OUTPUT "${stamp}"
      COMMAND "${RTMOR_EXECUTABLE}" compile --check "${spec}" ${output_option}
      COMMAND "${CMAKE_COMMAND}" -E touch "${stamp}"
      DEPENDS "${RTMOR_EXECUTABLE}" ${inputs} ${outputs}
      COMMENT "rtmor compile --check ${ARG_SPEC}"
      VERBATIM)
  else()
    set(stamp ${outputs})
    add_custom_command(OUTPUT ${outputs}
      COMMAND "${RTMOR_EXECUTABLE}" compile "${spec}" ${output_option}
      DEPENDS "${RTMOR_EXECUTABLE}" ${inputs}
      COMMENT "rtmor compile ${ARG_SPEC}"
      VERBATIM)
  endif()
  add_custom_target(${name}_sources DEPENDS ${stamp})

  # The C wrapper's source (emit.c_wrapper) is C++17 that implements the C functions with the
  # class: compiled into <name>, which then is a static library.
  set(sources ${outputs})
  list(FILTER sources INCLUDE REGEX "\\.(c|cc|cpp|cxx)$")
  if(sources)
    get_property(languages GLOBAL PROPERTY ENABLED_LANGUAGES)
    if(NOT "CXX" IN_LIST languages)
      message(FATAL_ERROR "${self}: the C wrapper's source is C++17; enable CXX in project()")
    endif()
    add_library(${name} STATIC ${sources})
    target_include_directories(${name} PUBLIC "${dir}")
    target_compile_features(${name} PRIVATE cxx_std_17)
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE "${dir}")
  endif()
  add_dependencies(${name} ${name}_sources)
endfunction()
