#!/usr/bin/env bash
# Instructions per step of each benchmark model, from valgrind's callgrind (noise-free, unlike
# the timings): Ir(2N steps) - Ir(N steps), divided by N, so start-up costs cancel.
# Usage: tests/bench/callgrind.sh [BUILD_DIR]   (default build)
set -euo pipefail
bench="${1:-build}/bin/rtmor_bench_step"
n=4000
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
ir() {
  valgrind --tool=callgrind --callgrind-out-file="$tmp/out" "$bench" --one "$1" --steps "$2" \
    >/dev/null 2>&1
  grep -E '^(summary|totals):' "$tmp/out" | head -1 | awk '{print $2}'
}
echo "| model | instructions per step |"
echo "|---|---|"
for r in 8 16 32 64; do
  for form in Dense Modal Eigen; do
    for s in F D; do
      name="$form$r$s"
      a=$(ir "$name" "$n")
      b=$(ir "$name" $((2 * n)))
      echo "| $name | $(( (b - a) / n )) |"
    done
  done
done
