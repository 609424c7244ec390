#!/usr/bin/env bash
# System norms: `rtmor norm --json` vs GNU Octave's control package (norm: SLICOT AB13DD for H∞,
# AB13BD for H2; hsvd: AB13AD for the Hankel norm) on the same models, in one run: the values,
# their relative differences, the peak frequencies, and the wall time of each side (rtmor's
# includes reading the model; Octave's is the norm calls only).
#
# Usage: tests/bench/norm_vs_octave.sh [BUILD_DIR]   (needs octave-cli with `pkg load control`)
set -euo pipefail
build=${1:-build}
rtmor="$build/bin/rtmor"
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$build/bin/rtmor-generate" "$work/lattice_200" --nx 10 --ny 10 --inputs 2 --outputs 3 >/dev/null
"$build/bin/rtmor-generate" "$work/lattice_600" --nx 20 --ny 15 --inputs 2 --outputs 3 \
  --alpha 0.2 --beta 1e-4 >/dev/null
models=("models/two_mass_chain" "$work/lattice_200" "$work/lattice_600")

cat >"$work/norms.m" <<'OCT'
1;
function norms(script, outfile)
  pkg load control;
  E = [];
  run(script);
  if isempty(E) sys = ss(A, B, C, D); else sys = dss(A, B, C, D, E); end
  tic; [g, w] = norm(sys, Inf, 1e-10); h2 = norm(sys, 2); hk = max(hsvd(sys)); t = toc;
  f = fopen(outfile, 'w'); fprintf(f, '%.17g %.17g %.17g %.17g %.6f\n', g, w, h2, hk, t); fclose(f);
end
OCT

printf '| model | n | H∞ rtmor | H∞ Octave | rel. diff | peak rad/s rtmor | peak rad/s Octave | H2 rel. diff | Hankel rel. diff | rtmor [s] | Octave [s] |\n'
printf '|---|---|---|---|---|---|---|---|---|---|---|\n'
for m in "${models[@]}"; do
  name=$(basename "$m")
  start=$(date +%s.%N)
  "$rtmor" norm "$m" --json --dense >"$work/$name.json"
  end=$(date +%s.%N)
  "$rtmor" convert "$m" --to matlab -o "$work/$name.m" >/dev/null 2>&1
  octave-cli --eval "source('$work/norms.m'); norms('$work/$name.m', '$work/$name.oct')" >/dev/null
  python3 - "$work/$name.json" "$work/$name.oct" "$name" "$start" "$end" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
g, w, h2, hk, t = map(float, open(sys.argv[2]).read().split())
rel = lambda a, b: abs(a - b) / abs(b)
print("| %s | %d | %.12g | %.12g | %.1e | %.10g | %.10g | %.1e | %.1e | %.2f | %.2f |" % (
    sys.argv[3], j["states"], j["hinf"]["value"], g, rel(j["hinf"]["value"], g),
    j["hinf"]["frequency_rad_s"], w, rel(j["h2"], h2), rel(j["hankel"], hk),
    float(sys.argv[5]) - float(sys.argv[4]), t))
PY
done
