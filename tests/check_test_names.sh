#!/usr/bin/env bash
# Every doctest case name must survive doctest_discover_tests: CMake keeps a list element's ';'
# unsplit inside unbalanced square brackets, so a name like "the band [0, inf)" merges itself and
# the names after it into one ctest entry whose filter matches no case, and those cases then
# "pass" without running. Fails naming each offending case.
# Usage: tests/check_test_names.sh RTMOR_TESTS_EXECUTABLE
set -euo pipefail
"$1" -ltc --no-version | awk '
  /^={3,}/ || /^\[doctest\]/ || NF == 0 { next }
  { opening = gsub(/\[/, "["); closing = gsub(/\]/, "]")
    if (opening != closing || index($0, ";") > 0) { print "test case name unsafe for ctest: " $0; bad = 1 } }
  END { exit bad }'
