# ctest runtime_generic_headers_without_rig: the runtime's generic layer knows nothing of the
# paper's rig. Fails when
#   - a header of runtime/rtmor/rt/ (the generic layer) is not included by SOURCE, so the
#     check below would not see it;
#   - SOURCE does not compile warning-free with FLAGS (the rig build's strictest, C++17);
#   - any header SOURCE pulls in, directly or through another, is one of rt/paper_rig/ (the
#     message names the header that includes it).
# Arguments: CXX (the compiler), FLAGS (a list), RUNTIME_DIR (runtime/), SOURCE.
file(GLOB generic RELATIVE ${RUNTIME_DIR} ${RUNTIME_DIR}/rtmor/rt/*.hpp)
file(GLOB rig ${RUNTIME_DIR}/rtmor/rt/paper_rig/*.hpp)
if(NOT generic OR NOT rig)
  message(FATAL_ERROR "no generic or no paper_rig headers under ${RUNTIME_DIR}/rtmor/rt")
endif()
file(READ ${SOURCE} text)
foreach(header IN LISTS generic)
  string(FIND "${text}" "#include \"${header}\"" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${SOURCE} does not include the generic header ${header}: add it")
  endif()
endforeach()

execute_process(COMMAND ${CXX} ${FLAGS} -fsyntax-only -I${RUNTIME_DIR} ${SOURCE}
                RESULT_VARIABLE status ERROR_VARIABLE errors)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the generic runtime headers do not compile on their own:\n${errors}")
endif()

# -H prints the include tree, one line per header as first read, its depth in dots; the header
# one dot shallower above a paper_rig/ line is the one that includes it.
execute_process(COMMAND ${CXX} ${FLAGS} -fsyntax-only -H -I${RUNTIME_DIR} ${SOURCE}
                RESULT_VARIABLE status ERROR_VARIABLE tree)
string(REPLACE "\n" ";" lines "${tree}")
set(offending "")
foreach(line IN LISTS lines)
  if(NOT line MATCHES "^(\\.+) (.+)$")
    continue()
  endif()
  string(LENGTH "${CMAKE_MATCH_1}" depth)
  set(file "${CMAKE_MATCH_2}")
  set(at_${depth} "${file}")
  if(file MATCHES "/paper_rig/")
    math(EXPR parent "${depth} - 1")
    if(parent EQUAL 0)
      set(includer ${SOURCE})
    else()
      set(includer ${at_${parent}})
    endif()
    if(NOT includer MATCHES "/paper_rig/")  # the rig's own includes follow from the first
      string(APPEND offending "\n  ${includer} includes ${file}")
    endif()
  endif()
endforeach()
if(offending)
  message(FATAL_ERROR "a generic runtime header includes the paper's rig layer:${offending}\n"
                      "(the headers of rtmor/rt/ may include only rtmor/rt/ headers)")
endif()
list(LENGTH generic count)
message(STATUS "${count} generic runtime headers, none includes rt/paper_rig/")
