#!/usr/bin/env bash
# `rtmor reduce --order 20` as a whole process against SLICOT's balanced truncation in GNU
# Octave's control package (`btamodred(sys, 20)`, SLICOT AB09ID with unit weights), on the same
# MatrixMarket models, alternating the two in one run.
#
# Usage: tests/bench/reduce_vs_octave.sh [BUILD_DIR] [REPS] [SIZES...]
#   defaults: build, 3 repetitions, sizes 500 1000. Needs octave-cli with `pkg load control`.
# rtmor is timed as a process (reading the folder, the reduction, writing the result); Octave
# only inside `btamodred` (tic/toc, its start-up and file reading left out), so the ratio is in
# Octave's favour. Both with one BLAS thread. Prints one line per model with the medians of the
# wall times and of the CPU times (user + system; Octave's `cputime` around `btamodred`) and
# both ratios rtmor/Octave. On a shared machine the CPU-time ratio is the steadier one: wall
# time there measures the other jobs as much as the two programs.
set -euo pipefail

build=${1:-build}
reps=${2:-3}
shift 2 || true
sizes=("$@")
[ ${#sizes[@]} -eq 0 ] && sizes=(500 1000)
bench="$build/tests/bench/bench_hsv"
[ -x "$bench" ] || bench="$build/bin/bench_hsv"
rtmor="$build/bin/rtmor"
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cat >"$work/bt_octave.m" <<'OCT'
1;
function bt_octave(folder, order)
  pkg load control;
  A = read_mtx([folder '/A.mtx']); B = read_mtx([folder '/B.mtx']);
  C = read_mtx([folder '/C.mtx']); D = read_mtx([folder '/D.mtx']);
  sys = ss(A, B, C, D);
  c = cputime; tic; r = btamodred(sys, order); t = toc; c = cputime - c;
  printf('%.6f %.6f %d\n', t, c, size(r.a, 1));
end
function M = read_mtx(file)
  f = fopen(file, 'r'); line = fgetl(f);
  while line(1) == '%' line = fgetl(f); end
  dims = sscanf(line, '%d'); v = fscanf(f, '%g'); fclose(f);
  M = reshape(v, dims(1), dims(2));
end
OCT

median() { sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
now() { date +%s.%N; }

printf '%-10s %6s %10s %10s %8s %10s %10s %8s\n' model n rtmor_s octave_s ratio \
  rtmor_cpu octave_cpu cpu_ratio
for kind in structure chain; do
  for n in "${sizes[@]}"; do
    model="$work/${kind}_$n"
    "$bench" generate "$kind" "$n" "$model"
    : >"$work/r.txt"; : >"$work/o.txt"; : >"$work/rc.txt"; : >"$work/oc.txt"
    for ((i = 0; i < reps; i++)); do
      t0=$(now)
      TIMEFORMAT='%U %S'
      { time "$rtmor" reduce "$model" --order 20 --dense --quiet -o "$work/out" >/dev/null; } \
        2>"$work/cpu.txt"
      t1=$(now)
      awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }' >>"$work/r.txt"
      awk '{ print $1 + $2 }' "$work/cpu.txt" >>"$work/rc.txt"
      (cd "$work" && octave-cli --no-gui -q -W --eval \
        "source('bt_octave.m'); bt_octave('$model', 20);" 2>/dev/null) | tail -1 >"$work/oct.txt"
      cut -d' ' -f1 "$work/oct.txt" >>"$work/o.txt"
      cut -d' ' -f2 "$work/oct.txt" >>"$work/oc.txt"
    done
    tr=$(median <"$work/r.txt"); to=$(median <"$work/o.txt")
    cr=$(median <"$work/rc.txt"); co=$(median <"$work/oc.txt")
    printf '%-10s %6d %10.3f %10.3f %8.2f %10.3f %10.3f %8.2f\n' "$kind" "$n" "$tr" "$to" \
      "$(awk -v a="$tr" -v b="$to" 'BEGIN { print a / b }')" "$cr" "$co" \
      "$(awk -v a="$cr" -v b="$co" 'BEGIN { print a / b }')"
  done
done
