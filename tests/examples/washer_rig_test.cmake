# Runs as `cmake -P` (tests/examples/CMakeLists.txt): configures and builds
# SOURCE_DIR/examples/washer_rig against the rtmor installed in PREFIX (the fixture
# rtmor_installed) with the check of the committed generated sources, runs 1 s of the loop and checks its summary JSON, runs it again
# with its log on a full disk; then checks that an altered generated header fails the build.
cmake_minimum_required(VERSION 3.25)

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

set(prefix ${PREFIX})
set(build ${WORK_DIR}/build)
file(REMOVE_RECURSE ${WORK_DIR})
set(configure_args -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix}
                   -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DWASHER_RIG_CHECK=ON)
if(CXX_LAUNCHER)
  list(APPEND configure_args -DCMAKE_CXX_COMPILER_LAUNCHER=${CXX_LAUNCHER})
endif()

run_step("configure" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/washer_rig -B ${build}
         ${configure_args})
run_step("build (with rtmor compile --check)" ${CMAKE_COMMAND} --build ${build})
set(summary_file ${WORK_DIR}/summary.json)
# Not a latency test: overruns are counted but do not stop the run (on a loaded CI machine the
# default policy once stopped it, and the test with it).
run_step("washer_rig" ${build}/washer_rig --duration 1 --summary ${summary_file}
         --log ${WORK_DIR}/log.csv --overrun-policy count)
message(STATUS "${step_output}")

file(READ ${summary_file} summary)
string(JSON rate GET "${summary}" model rate_hz)
string(JSON cycles GET "${summary}" cycles)
string(JSON skipped GET "${summary}" skipped_periods)
string(JSON trips LENGTH "${summary}" trips)
string(JSON produced GET "${summary}" log produced)
string(JSON written GET "${summary}" log written)
string(JSON dropped GET "${summary}" log dropped)
string(JSON rms GET "${summary}" tracking rms_m)
string(JSON peak GET "${summary}" tracking peak_m)
string(JSON end_stops GET "${summary}" end_stop_hits)
string(JSON policy GET "${summary}" overrun_policy)
string(JSON run_end GET "${summary}" run_end)

set(failures)
# expect(MESSAGE CONDITION...): records MESSAGE when the if() condition is false.
macro(expect text)
  if(NOT (${ARGN}))
    list(APPEND failures "${text}")
  endif()
endmacro()
# 1 s at 5 kHz: every period is a cycle or a skipped one (best-effort on a shared machine may
# overrun, and then skips).
math(EXPR periods "${cycles} + ${skipped}")
expect("rate_hz ${rate} != 5000" rate EQUAL 5000)
expect("cycles + skipped_periods = ${periods}, expected 5000" periods EQUAL 5000)
expect("${trips} safety trips" trips EQUAL 0)
expect("log produced ${produced} written ${written} dropped ${dropped}, cycles ${cycles}"
       produced EQUAL cycles AND written EQUAL cycles AND dropped EQUAL 0)
expect("${end_stops} end-stop hits" end_stops EQUAL 0)
expect("overrun_policy '${policy}', expected 'count'" policy STREQUAL "count")
expect("run_end '${run_end}', expected 'ran to the end (${cycles} cycles)'"
       run_end STREQUAL "ran to the end (${cycles} cycles)")
# X1 - X2 over the first second (drum 0 -> 60 rpm, PID with pole-placement gains): measured
# rms 1.6e-11 m, peak 6.2e-11 m (with the earlier fixed gains 2.9e-8 and 6.5e-8 m); the bounds
# leave a factor of several hundred for overruns on a loaded or sanitized build, whose held
# commands widen the error, and still fail for the fixed gains. Without the PID it is 3.0e-5 m.
expect("tracking rms ${rms} m not below 1e-8 m" rms LESS 1.0e-8)
expect("tracking peak ${peak} m not below 5e-8 m" peak LESS 5.0e-8)
file(STRINGS ${WORK_DIR}/log.csv rows)
list(LENGTH rows lines)
math(EXPR records "${lines} - 1")
expect("log.csv has ${records} records, summary says ${written}" records EQUAL written)
if(failures)
  list(JOIN failures "\n  " text)
  message(FATAL_ERROR "washer_rig summary:\n  ${text}\n${summary}")
endif()

# A log on a full disk (a 64 KiB file-size limit, `ulimit -f 128` in sh's 512-byte blocks, with
# SIGXFSZ ignored so that writes past it fail with EFBIG): exit 1 with the reason, the loop run
# to its end, the accounting exact, and the CSV holding exactly the rows counted written. Overruns
# are counted, not a stop (as in the run above): on a loaded CI machine the stop policy once
# tripped at cycle 4553 and the run did not reach its end, which is not what this step checks.
set(full_summary_file ${WORK_DIR}/full_disk_summary.json)
set(limited "trap '' XFSZ; ulimit -f 128; exec \"$0\" --duration 1 --overrun-policy count --summary \"$1\" --log \"$2\"")
execute_process(COMMAND sh -c "${limited}" ${build}/washer_rig ${full_summary_file}
                        ${WORK_DIR}/full_disk_log.csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(reason "is incomplete: [0-9]+ of [0-9]+ records were not written \\(write: File too large\\)")
if(NOT rc EQUAL 1 OR NOT err MATCHES "${reason}")
  message(FATAL_ERROR "washer_rig with its log on a full disk: exit ${rc}, expected 1 and the "
                      "reason:\n${out}\n${err}")
endif()
file(READ ${full_summary_file} summary)
string(JSON cycles GET "${summary}" cycles)
string(JSON skipped GET "${summary}" skipped_periods)
string(JSON produced GET "${summary}" log produced)
string(JSON written GET "${summary}" log written)
string(JSON dropped GET "${summary}" log dropped)
string(JSON failed GET "${summary}" log failed)
string(JSON error GET "${summary}" log error)
file(STRINGS ${WORK_DIR}/full_disk_log.csv rows)
list(LENGTH rows lines)
math(EXPR records "${lines} - 1")
math(EXPR periods "${cycles} + ${skipped}")
math(EXPR accounted "${written} + ${dropped} + ${failed}")
if(NOT periods EQUAL 5000 OR NOT produced EQUAL cycles OR NOT accounted EQUAL produced
   OR failed EQUAL 0 OR NOT records EQUAL written OR NOT error STREQUAL "write: File too large")
  message(FATAL_ERROR "washer_rig with its log on a full disk: ${records} CSV records\n${summary}")
endif()
message(STATUS "full disk: ${err}")

# Option values that mean nothing are usage errors (exit 2) before the loop starts, naming the
# option, the value and the range; a NaN duration once passed the ">= 0" check. The timeout
# fails the test instead of hanging it should one slip through into a run.
function(expect_refused fragment)
  execute_process(COMMAND ${build}/washer_rig ${ARGN} RESULT_VARIABLE rc ERROR_VARIABLE err
                  OUTPUT_QUIET TIMEOUT 60)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "${fragment}")
    message(FATAL_ERROR "washer_rig ${ARGN}: exit ${rc}, expected 2 and '${fragment}':\n${err}")
  endif()
endfunction()
expect_refused("--duration: 'nan' is not a finite number; expected a finite number in \\[0, 1e\\+06\\]"
               --duration nan)
expect_refused("--duration: '1e30' is out of range" --duration 1e30)
expect_refused("--rate: '-5000' is out of range" --rate -5000)
expect_refused("--max-rpm: 'inf' is not a finite number" --max-rpm inf)
expect_refused("--unbalance: '1e9' is out of range" --unbalance 1e9)
expect_refused("--overrun-policy: expected stop or count, got 'ignore'" --overrun-policy ignore)
expect_refused("--rate: the model is compiled for 5000 Hz [^\n]*; got 1234\n" --rate 1234)
execute_process(COMMAND ${build}/washer_rig --summary "" RESULT_VARIABLE rc ERROR_VARIABLE err
                OUTPUT_QUIET TIMEOUT 60)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--summary: the value is empty")
  message(FATAL_ERROR "washer_rig --summary '': exit ${rc}, expected 2:\n${err}")
endif()

# The check is real: a copy of the example whose generated header differs by one byte fails.
set(copy ${WORK_DIR}/stale)
file(COPY ${SOURCE_DIR}/examples/washer_rig/ DESTINATION ${copy}/examples/washer_rig)
file(COPY ${SOURCE_DIR}/models/washer_multibody/feet DESTINATION ${copy}/models/washer_multibody)
file(READ ${copy}/examples/washer_rig/generated/WasherRigModel.hpp header)
string(REPLACE "kStates = " "kStates =  " header "${header}")
file(WRITE ${copy}/examples/washer_rig/generated/WasherRigModel.hpp "${header}")
run_step("configure (stale copy)" ${CMAKE_COMMAND} -S ${copy}/examples/washer_rig
         -B ${WORK_DIR}/stale_build ${configure_args})
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/stale_build --target washer_model_sources
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "the build of an altered generated header passed the check:\n${out}")
endif()
if(NOT "${out}${err}" MATCHES "differs [^\n]*WasherRigModel.hpp")
  message(FATAL_ERROR "the stale check failed without naming the header:\n${out}\n${err}")
endif()
# ... and with the one command that regenerates it.
if(NOT "${out}${err}" MATCHES "to regenerate them, run: rtmor compile [^\n]*/washer_rig.yaml\n")
  message(FATAL_ERROR "the stale check failed without the command that regenerates:\n${out}")
endif()
message(STATUS "stale generated header rejected: ${out}")
