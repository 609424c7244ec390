#!/usr/bin/env bash
# Hankel singular values: rtmor vs GNU Octave's control package (SLICOT AB13AD via hsvd), in one
# run on the same MatrixMarket models, timing the computation only (not the file reading).
#
# Usage: tests/bench/bt_vs_octave.sh [BUILD_DIR] [SIZES...]
#   defaults: build, sizes 100 200 500 1000 2000. Needs octave-cli with `pkg load control`.
# Both sides run with one BLAS thread (OPENBLAS_NUM_THREADS=1, OMP_NUM_THREADS=1).
set -euo pipefail

build=${1:-build}
shift || true
sizes=("$@")
[ ${#sizes[@]} -eq 0 ] && sizes=(100 200 500 1000 2000)
bench="$build/tests/bench/bench_hsv"
[ -x "$bench" ] || bench="$build/bin/bench_hsv"
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

reps_for() {  # fewer repetitions at large n: Octave needs a while there
  if [ "$1" -le 200 ]; then echo 11; elif [ "$1" -le 500 ]; then echo 5; elif [ "$1" -le 1000 ]; then echo 3; else echo 1; fi
}

cat >"$work/hsv_octave.m" <<'OCT'
1;  % a script file, so that it may define several functions
function hsv_octave(folder, reps, outfile)
  pkg load control;
  A = read_mtx([folder '/A.mtx']); B = read_mtx([folder '/B.mtx']);
  C = read_mtx([folder '/C.mtx']); D = read_mtx([folder '/D.mtx']);
  sys = ss(A, B, C, D);
  t = zeros(reps, 1);
  for r = 1:reps
    tic; h = hsvd(sys); t(r) = toc;
  end
  f = fopen(outfile, 'w'); fprintf(f, '%.17g\n', h); fclose(f);
  % The same model with every entry of A moved by one ulp (random sign, fixed seed): how far
  % SLICOT's own HSVs move tells how accurately the data determine them in double precision.
  randn('seed', 1);
  Ap = A .* (1 + eps * sign(randn(size(A))));
  hp = hsvd(ss(Ap, B, C, D));
  f = fopen([outfile '.perturbed'], 'w'); fprintf(f, '%.17g\n', hp); fclose(f);
  printf('%.6f\n', median(t));
end
function M = read_mtx(file)   % MatrixMarket "array real general" (as rtmor writes it)
  f = fopen(file, 'r'); line = fgetl(f);
  while line(1) == '%' line = fgetl(f); end
  dims = sscanf(line, '%d'); v = fscanf(f, '%g'); fclose(f);
  M = reshape(v, dims(1), dims(2));
end
OCT

# max_rel_diff: rtmor vs Octave over σ >= 1e-10·σ_1 (the issue's measure); lead_rel_diff: the
# same over σ >= 1e-6·σ_1; octave_ulp: Octave vs Octave on A moved by one ulp per entry, over
# σ >= 1e-10·σ_1 (the data's own sensitivity, a floor for any two implementations).
max_rel_diff() {  # FILE_A FILE_B THRESHOLD
  paste "$1" "$2" | awk -v t="$3" '
    NR == 1 { s1 = $2 }
    { if ($2 >= t * s1) { d = ($1 - $2) / $2; if (d < 0) d = -d; if (d > m) m = d } }
    END { printf "%.2e", m }'
}
printf '%-10s %6s %12s %12s %8s %14s %14s %12s\n' model n rtmor_s octave_s ratio max_rel_diff \
  lead_rel_diff octave_ulp
for kind in structure chain; do
  for n in "${sizes[@]}"; do
    model="$work/${kind}_$n"
    "$bench" generate "$kind" "$n" "$model"
    reps=$(reps_for "$n")
    t_rtmor=$("$bench" time "$model" "$reps" "$work/rtmor.txt")
    t_octave=$(cd "$work" && octave-cli --no-gui -q -W --eval \
      "source('hsv_octave.m'); hsv_octave('$model', $reps, '$work/octave.txt')" | tail -1)
    diff=$(max_rel_diff "$work/rtmor.txt" "$work/octave.txt" 1e-10)
    lead=$(max_rel_diff "$work/rtmor.txt" "$work/octave.txt" 1e-6)
    ulp=$(max_rel_diff "$work/octave.txt.perturbed" "$work/octave.txt" 1e-10)
    ratio=$(awk -v a="$t_octave" -v b="$t_rtmor" 'BEGIN { printf "%.2f", a / b }')
    printf '%-10s %6d %12s %12s %8s %14s %14s %12s\n' "$kind" "$n" "$t_rtmor" "$t_octave" "$ratio" \
      "$diff" "$lead" "$ulp"
  done
done
