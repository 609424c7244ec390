#!/usr/bin/env bash
# Frequency-limited vs plain balanced truncation on the shipped washer (issue 21, item 1):
# for each order, `rtmor reduce --method bfsr` and `--method fl-bfsr --band-hz 0.5 50`, then
# GNU Octave samples σ_max(G(jω) − Gr(jω)) on 20000 log-spaced frequencies of 0.5-50 Hz (in modal
# form, an evaluation independent of rtmor's band-limited level set) and reports it relative to the
# sampled in-band norm of G, and the largest real part of Gr's poles. For fl-bfsr the table also
# shows rtmor's own certified in-band error (`band_error_relative` of the JSON).
#
# Usage: tests/bench/flbt_washer.sh [BUILD_DIR] [ORDERS...]   (needs octave-cli)
set -euo pipefail
build=${1:-build}
shift || true
orders=("${@:-20 30 40 48}")
read -r -a orders <<<"${orders[*]}"
rtmor="$build/bin/rtmor"
model=models/washer_multibody/feet/washer
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$rtmor" convert "$model" --to matlab -o "$work/full.m" >/dev/null 2>&1
cat >"$work/band_error.m" <<'OCT'
1;
function [G, n] = load_model(script)
  E = [];
  run(script);
  G = struct('A', A, 'B', B, 'C', C, 'D', D);
  n = rows(A);
end
% σ_max(G(jω)) in modal form, G = C V diag(1/(jω − λ)) V⁻¹ B + D: O(n) per point.
function g = gains(M, w)
  [V, L] = eig(M.A); l = diag(L);
  CV = M.C * V; VB = V \ M.B;
  g = zeros(size(w));
  for k = 1:numel(w)
    g(k) = max(svd(CV * (VB ./ (1i * w(k) - l)) + M.D));
  end
end
function band_error(full, reduced, outfile)
  w = 2 * pi * logspace(log10(0.5), log10(50), 20000);
  G = load_model(full); R = load_model(reduced);
  E = struct('A', blkdiag(G.A, R.A), 'B', [G.B; R.B], 'C', [G.C, -R.C], 'D', G.D - R.D);
  e = max(gains(E, w)); g = max(gains(G, w));
  f = fopen(outfile, 'w');
  fprintf(f, '%.6e %.6e %.6e\n', e / g, e, max(real(eig(R.A))));
  fclose(f);
end
OCT

printf '| order | bfsr in-band error (rel.) | fl-bfsr in-band error (rel.) | fl-bfsr, rtmor level set (rel.) | max Re pole bfsr | max Re pole fl-bfsr |\n'
printf '|---|---|---|---|---|---|\n'
for r in "${orders[@]}"; do
  row="| $r"
  poles=""
  for method in bfsr fl-bfsr; do
    band=()
    [ "$method" = fl-bfsr ] && band=(--band-hz 0.5 50)
    "$rtmor" reduce "$model" --method "$method" "${band[@]}" --order "$r" -o "$work/r" --json \
      >"$work/$method.json"
    "$rtmor" convert "$work/r" --to matlab -o "$work/r.m" >/dev/null 2>&1
    octave-cli --eval "source('$work/band_error.m'); band_error('$work/full.m', '$work/r.m', '$work/out')" >/dev/null 2>&1
    read -r rel abs pole <"$work/out"
    row="$row | $rel"
    poles="$poles | $pole"
  done
  level=$(python3 -c "import json,sys; print('%.6e' % json.load(open('$work/fl-bfsr.json'))['band_error_relative'])")
  printf '%s | %s%s |\n' "$row" "$level" "$poles"
done
