#!/usr/bin/env bash
# Hankel singular values of the SLICOT collection models in ../shared/benchdata (when that
# folder exists) against the HSVs published with them and against SLICOT AB13AD's (Octave).
#
# Usage: tests/bench/hsv_vs_published.sh [BUILD_DIR] [BENCHDATA_DIR]
#   defaults: build, ../shared/benchdata. Prints, per model, the largest relative difference over
#   σ >= 1e-10·σ_1 (the measure of tests/bench/bt_vs_octave.sh). Needs python3.
set -euo pipefail

build=${1:-build}
data=${2:-../shared/benchdata}
if [ ! -d "$data" ]; then
  echo "no benchmark folder at $data: nothing to compare" >&2
  exit 0
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

printf '%-24s %5s %22s %22s\n' model n vs_published vs_octave_control
for model in "$data"/*/; do
  name=$(basename "$model")
  [ -f "$model/hsv_published.txt" ] || [ -f "$model/hsv_octave_control.txt" ] || continue
  "$build/bin/rtmor" hsv "$model" --dense --json >"$work/$name.json"
  python3 - "$work/$name.json" "$model" "$name" <<'PY'
import json, os, sys
hsv = json.load(open(sys.argv[1]))["hsv"]
def read(path):
    values = []
    for line in open(path):
        line = line.split("#")[0].split("%")[0].strip()
        if line:
            values += [float(v) for v in line.split()]
    return values
def max_rel_diff(reference):
    s1 = reference[0]
    return max(abs(a - b) / b for a, b in zip(hsv, reference) if b >= 1e-10 * s1)
cells = []
for file in ("hsv_published.txt", "hsv_octave_control.txt"):
    path = os.path.join(sys.argv[2], file)
    cells.append("%.2e" % max_rel_diff(read(path)) if os.path.exists(path) else "-")
print("%-24s %5d %22s %22s" % (sys.argv[3], len(hsv), cells[0], cells[1]))
PY
done
