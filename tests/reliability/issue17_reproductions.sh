#!/usr/bin/env bash
# The reproductions of issue 17 (docs/reliability.md), run through the built programs; prints the
# table of that page. Run as root (it makes a device node), as a rig PC often is.
# Usage: tests/reliability/issue17_reproductions.sh build/bin .
B=$(cd "$1" && pwd); R=$(cd "$2" && pwd); W=$(mktemp -d); cd "$W"
M=$R/models/two_mass_chain
row() { # description, before, command...
  local d=$1 b=$2; shift 2
  local err; err=$(timeout 120 "$@" 2>&1 >/dev/null); local rc=$?
  err=$(printf '%s' "$err" | grep -v '^\s*$' | head -1 | cut -c1-150 | sed 's/|/\\|/g; s#'"$W"'/##g')
  printf '| %s | %s | exit %s: `%s` |\n' "$d" "$b" "$rc" "$err"
}
echo '| tried | before | now |'; echo '|---|---|---|'
mknod ./nulldev c 1 3; mkfifo fifo1
row '`convert --to matlab -o` a character device' 'device replaced by a file' $B/rtmor convert $M --to matlab -o ./nulldev
[ -c ./nulldev ] || echo '| (nulldev was replaced!) | | |'
row '`compare --json` a FIFO' 'FIFO replaced' $B/rtmor compare $M/compile.yaml --json fifo1
[ -p fifo1 ] || echo '| (fifo replaced!) | | |'
ln -s ./nulldev devlink
row '`compare --report` a symlink to a device' 'device replaced' $B/rtmor compare $M/compile.yaml --report devlink
mkdir -p proj/src proj/docs; echo x > proj/src/a.c
row '`discretize -o proj` (proj holds src/, docs/)' 'src/ and docs/ deleted, exit 0' $B/rtmor discretize $M --sample-time 1e-3 -o proj
[ -f proj/src/a.c ] || echo '| (proj deleted!) | | |'
row '`discretize -o .`' 'attempted, EBUSY' $B/rtmor discretize $M --sample-time 1e-3 -o .
row '`rtmor-rig-demo --summary /dev/null`-like device' 'device replaced' $B/rtmor-rig-demo --duration 0.01 --summary ./nulldev
# truncated FSAVE
F=$(ls -S $R/tests/fuzz/corpus/matrixx_fsave/* | head -1)
if [ -n "$F" ]; then s=$(stat -c %s $F); head -c $((s/2)) $F > cut.fsave; row 'MATRIXx FSAVE file cut in the middle' 'exit 0, B, C, D missing' $B/rtmor info cut.fsave; fi
# hsv_tol 2 in spec
mkdir -p spec1; cp $M/*.mtx $M/signals.yaml spec1/; printf 'model: .\ndiscretize: {sample_time: 1.0e-3}\nreduce: {hsv_tol: 2}\nemit: {name: M}\n' > spec1/compile.yaml
row '`reduce: {hsv_tol: 2}` in a compile spec' 'SIGSEGV' $B/rtmor compile spec1/compile.yaml
printf 'model: .\ndiscretize: {sample_time: 1.0e-3}\nreduce: {error_budget: 1}\nemit: {name: M}\n' > spec1/compile.yaml
row '`reduce: {error_budget: 1}` in a compile spec' 'SIGSEGV' $B/rtmor compile spec1/compile.yaml
# huge mtx header
mkdir -p huge; printf '%%%%MatrixMarket matrix array real general\n100000000 100000000\n' > huge/A.mtx; printf '%%%%MatrixMarket matrix coordinate real general\n100000000 1 0\n' > huge/B.mtx; printf '%%%%MatrixMarket matrix coordinate real general\n1 100000000 0\n' > huge/C.mtx
row 'MatrixMarket array header 1e8 × 1e8' 'std::bad_alloc, exit 3' $B/rtmor info huge
mkdir -p huge2; printf '%%%%MatrixMarket matrix coordinate real general\n100000000 100000000 0\n' > huge2/A.mtx; cp $M/B.mtx $M/C.mtx huge2/
row 'coordinate file 1e8 × 1e8, nnz 0 (50 bytes)' '4.3 GB, 24 s' $B/rtmor info huge2
mkdir -p zero; ln -s /dev/zero zero/A.mtx
row '`A.mtx` a link to /dev/zero' '5–6 GB' $B/rtmor info zero
mkdir -p ff; mkfifo ff/A.mtx
row '`A.mtx` a FIFO' 'blocks forever' $B/rtmor info ff
printf 'model: .\ndiscretize: {sample_time: 1.0e-3}\nverify: {frequency_points: 100000000, signals: [step], duration: 1.0, band_hz: [0.1, 100], tolerances: {hinf_relative: 1.0}}\n' > spec1/compile.yaml
row '`verify.frequency_points: 1e8`' '5.8 GB, bad_alloc' $B/rtmor compare spec1/compile.yaml
touch afile
printf 'model: .\ndiscretize: {sample_time: 1.0e-3}\nemit: {name: M, dir: ../afile}\n' > spec1/compile.yaml
row '`emit.dir` names a file' '"filesystem error", exit 3' $B/rtmor compile spec1/compile.yaml
mkdir -p afolder
row '`compare --json` names a folder' '"filesystem error", exit 3' $B/rtmor compare $M/compile.yaml --json afolder
printf 'model: .\ndiscretize: {sample_time: 1.0e-3}\nemit: {name: M, c_wrapper: true}\n' > spec1/compile.yaml
row '`c_wrapper: true` without a namespace' 'M_c.cpp does not build' $B/rtmor compile spec1/compile.yaml
for n in reset step Scalar Input NULL std; do printf 'model: .\ndiscretize: {sample_time: 1.0e-3}\nemit: {name: "%s"}\n' $n > spec1/compile.yaml
row "\`emit.name: $n\`" 'header does not build' $B/rtmor compile spec1/compile.yaml; done
long=$(printf 'a%.0s' $(seq 5000)); printf 'model: .\ndiscretize: {sample_time: 1.0e-3}\nemit: {name: %s}\n' $long > spec1/compile.yaml
row '5000-character `emit.name`' 'accepted' $B/rtmor compile spec1/compile.yaml
mkdir -p big; printf '%%%%MatrixMarket matrix array real general\n2 2\n0\n-1e300\n1e300\n-2\n' > big/A.mtx
printf '%%%%MatrixMarket matrix array real general\n2 1\n0\n1\n' > big/B.mtx; printf '%%%%MatrixMarket matrix array real general\n1 2\n1\n0\n' > big/C.mtx
row 'A = [0 1e300; −1e300 −2] discretized at 1 ms' 'all-zero A_d, B_d, exit 0' $B/rtmor discretize big --sample-time 1e-3 -o bigd
mkdir -p unst; printf '%%%%MatrixMarket matrix array real general\n1 1\n1000\n' > unst/A.mtx; printf '%%%%MatrixMarket matrix array real general\n1 1\n1\n' > unst/B.mtx; cp unst/B.mtx unst/C.mtx
row 'unstable model (pole +1000) discretized at 1 s' '"OUT: A(1,1) is Inf"' $B/rtmor discretize unst --sample-time 1 -o unstd
mkdir -p sing; cp big/B.mtx big/C.mtx sing/; printf '%%%%MatrixMarket matrix array real general\n2 2\n-1\n0\n0\n-2\n' > sing/A.mtx; printf '%%%%MatrixMarket matrix array real general\n2 2\n1\n0\n0\n0\n' > sing/E.mtx
row 'singular E, `discretize`' '"A(1,1) is NaN"' $B/rtmor discretize sing --sample-time 1e-3 -o singd
printf 'inputs: [u]\ninputs: [v]\noutputs: [y]\n' > dupsig.yaml; mkdir -p dup; cp big/*.mtx dup/; cp dupsig.yaml dup/signals.yaml
row '`signals.yaml` with `inputs` twice' 'accepted, last wins' $B/rtmor info dup
row '`--stability-margin nan`' 'stable poles called marginal' $B/rtmor info $M --stability-margin nan
row '`--adi-tol nan`' 'exit 3' $B/rtmor hsv $M --sparse --adi-tol nan
row '`--length-unit ""`' 'ignored' $B/rtmor info $M --length-unit ''
row '`rtmor-rig-demo --duration nan`' 'runs forever' $B/rtmor-rig-demo --duration nan
row '`rtmor-rig-demo --rate ""`' 'ignored' $B/rtmor-rig-demo --rate ''
printf 'MATRIXX\n' > wrongcase.txt
row 'wrong-case `MATRIXX` header' '"a numeric table holds one matrix…"' $B/rtmor info wrongcase.txt
ln -s loop loop
row 'a self-loop symlink as the model' '"folder holds no model"' $B/rtmor info loop
rm -rf $W
