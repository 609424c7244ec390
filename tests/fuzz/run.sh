#!/usr/bin/env bash
# Runs every libFuzzer target of tests/fuzz for SECONDS seconds each under ASan + UBSan (leak
# detection on), starting from the committed seed corpus. Extra arguments go to libFuzzer (e.g.
# -runs=10000000). Usage: tests/fuzz/run.sh SECONDS [libFuzzer options...]
# Builds build-fuzz/ with clang++-14 (RTMOR_FUZZ=ON); new corpus entries go to
# build-fuzz/corpus/<reader>/, never into the committed seeds. Exits non-zero on any finding.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:?usage: tests/fuzz/run.sh SECONDS [libFuzzer options...]}
shift
readers=(numeric_table matlab_script controls_script adm_dataset adams_view_commands motionsolve_xml
  matrixx_fsave adamsmat)
jobs=${RTMOR_FUZZ_BUILD_JOBS:-2}

CXX=clang++-14 cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DRTMOR_FUZZ=ON -DRTMOR_BUILD_TESTS=OFF >/dev/null
cmake --build build-fuzz -j"$jobs" --target "${readers[@]/#/fuzz_}"

status=0
for reader in "${readers[@]}"; do
  work=build-fuzz/corpus/$reader
  mkdir -p "$work" build-fuzz/findings/$reader
  echo "== fuzz_$reader for ${seconds}s"
  rc=0
  ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "build-fuzz/bin/fuzz_$reader" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -artifact_prefix="build-fuzz/findings/$reader/" -print_final_stats=1 \
    "$@" "$work" "tests/fuzz/corpus/$reader" >"build-fuzz/fuzz_$reader.log" 2>&1 || rc=$?
  grep -E "^(#[0-9]+ +DONE|stat::number_of_executed_units|stat::peak_rss|SUMMARY)" \
    "build-fuzz/fuzz_$reader.log" || true
  if [ "$rc" -ne 0 ]; then
    echo "fuzz_$reader: FINDING, exit code $rc (build-fuzz/fuzz_$reader.log, build-fuzz/findings/$reader/)"
    status=1
  fi
done
exit $status
