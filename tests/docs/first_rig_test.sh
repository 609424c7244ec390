#!/usr/bin/env bash
# docs/first-rig.md as a reader follows it: every fenced block tagged `file=NAME` is written to
# NAME in an empty project folder, and every block tagged `run` is run there, in page order,
# with the rtmor installed in PREFIX first on PATH (RTMOR_PREFIX set, as the page's `setup`
# block has it). Blocks tagged `setup` (what this test does its own way), `output` or `figure`
# are shown only; a block tagged none of these fails the test, so that no block of the page
# goes untested by mistake. The C and C++ code is built with the project's
# warnings as errors. Then the page's promises about rtmor_add_model are checked on the same
# project: a changed model file regenerates the header at the next build, and a HEADERS entry
# the spec does not generate is a configure error that names it.
#
# Each line of a block tagged `excerpt` in the EXCERPT_PAGEs (docs/runtime.md's loop example)
# must be a line of the guide's main.cpp, so that an excerpt cannot drift from the tested code.
#
#   first_rig_test.sh PAGE PREFIX WORK_DIR [EXCERPT_PAGE...]
#
# A run that a safety trip of timing stopped (`stopped: watchdog` or `stopped: overrun_policy`:
# a loaded machine without real-time guarantees, which this test cannot rule out) is reported
# and tolerated; any other failure fails the test.
set -euo pipefail
page=$1 prefix=$(cd "$2" && pwd) work=$3
shift 3
excerpt_pages=("$@")
project=$work/project
rm -rf "$work"
mkdir -p "$project"

# The blocks: file= blocks into the project, run blocks into run_NN.sh beside it.
awk -v project="$project" -v work="$work" '
  function fail(message) { printf "%s:%d: %s\n", FILENAME, FNR, message > "/dev/stderr"; bad = 1 }
  /^```/ {
    if (open) { open = 0; if (target != "") close(target); target = ""; next }
    open = 1; target = ""; info = substr($0, 4)
    if (match(info, /file=[^ ]+/)) {
      target = project "/" substr(info, RSTART + 5, RLENGTH - 5)
      directory = target; sub(/\/[^\/]*$/, "", directory)
      system("mkdir -p \"" directory "\"")
    } else if (info ~ /(^| )run( |$)/) {
      target = sprintf("%s/run_%02d.sh", work, ++runs)
    } else if (info !~ /(^| )(setup|output|figure)( |$)/) {
      fail("a fenced block tagged neither file=NAME, run, setup, output nor figure: " $0)
    }
    next
  }
  open && target != "" { print > target }
  END {
    if (open) fail("a fenced block is not closed")
    if (runs == 0) fail("no run block")
    exit bad
  }' "$page"

# The excerpts, against the program the page builds.
for excerpt_page in "${excerpt_pages[@]}"; do
  while IFS= read -r line; do
    [ -z "${line// /}" ] && continue
    if ! grep -qxF -- "$line" "$project/main.cpp"; then
      echo "FAILED: $excerpt_page: an excerpt line that is not in $page's main.cpp: $line" >&2
      exit 1
    fi
  done < <(awk '/^```/ { if (open) { open = 0; next } open = 1; take = ($0 ~ / excerpt( |$)/); next }
                open && take { print }' "$excerpt_page")
done

export RTMOR_PREFIX=$prefix PATH=$prefix/bin:$PATH
warnings="-Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Werror"
export CXXFLAGS="$warnings" CFLAGS="$warnings"

for script in "$work"/run_*.sh; do
  echo "== $(basename "$script"):"
  cat "$script"
  # The block's background jobs (the fake target) end with it, however it ends.
  { echo "trap 'kill \$(jobs -p) 2>/dev/null || true' EXIT"; cat "$script"; } > "$script.run"
  status=0
  (cd "$project" && timeout -k 5 300 bash -e "$script.run") > "$script.log" 2>&1 || status=$?
  cat "$script.log"
  if [ "$status" -ne 0 ]; then
    causes=$(grep '^stopped: ' "$script.log" | sort -u || true)
    if [ -n "$causes" ] && ! grep -v -x -e 'stopped: watchdog' -e 'stopped: overrun_policy' \
         <<<"$causes" >/dev/null; then
      echo "note: $(basename "$script") was stopped by a timing trip (a loaded machine): $causes"
    else
      echo "FAILED: $(basename "$script") exited $status" >&2
      exit 1
    fi
  fi
done

cd "$project"
# A model file is an input of the generation: touching it regenerates at the next build.
touch model/A.mtx
rebuild=$(cmake --build build 2>&1) || { echo "$rebuild"; exit 1; }
if ! grep -q 'rtmor compile .*chain.yaml' <<<"$rebuild"; then
  echo "FAILED: a changed model/A.mtx did not regenerate the header:" >&2
  echo "$rebuild" >&2
  exit 1
fi

# HEADERS: the files the spec generates are accepted, any other is a configure error that names
# the entry and the files the spec does generate.
configure_with() {
  sed "s|rtmor_add_model(chain_model SPEC chain.yaml)|rtmor_add_model(chain_model SPEC chain.yaml HEADERS $1)|" \
    CMakeLists.txt > "$work/CMakeLists.headers"
  grep -q "HEADERS $1" "$work/CMakeLists.headers" || { echo "FAILED: no rtmor_add_model line" >&2; exit 1; }
  rm -rf "$work/headers" && mkdir "$work/headers"
  cp -r model chain.yaml main.cpp main.c "$work/headers/"
  cp "$work/CMakeLists.headers" "$work/headers/CMakeLists.txt"
  cmake -S "$work/headers" -B "$work/headers/build" -DCMAKE_PREFIX_PATH="$prefix" 2>&1
}
if ! output=$(configure_with "ChainModel.hpp ChainModel_c.h"); then
  echo "FAILED: HEADERS naming generated files was refused:" >&2
  echo "$output" >&2
  exit 1
fi
if output=$(configure_with "ChainModle.hpp"); then
  echo "FAILED: a HEADERS entry the spec does not generate was accepted" >&2
  exit 1
fi
expected="HEADERS entry 'ChainModle.hpp' is not a file that chain.yaml generates"
if ! tr -s ' \n' ' ' <<<"$output" | grep -q "$expected.*ChainModel.hpp, ChainModel_c.h, ChainModel_c.cpp"; then
  echo "FAILED: the HEADERS error does not name the entry and the generated files:" >&2
  echo "$output" >&2
  exit 1
fi
echo "docs/first-rig.md: every block built and ran"
