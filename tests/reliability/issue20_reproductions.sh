#!/usr/bin/env bash
# The reproductions of issue 20 (docs/reliability.md), run through the built programs; prints the
# rows of that page's table. The inputs are written here, in the layouts the issue describes.
# Usage: tests/reliability/issue20_reproductions.sh build/bin .
B=$(cd "$1" && pwd); R=$(cd "$2" && pwd); W=$(mktemp -d); cd "$W"
row() { # description, before, command... (the first line of stderr, else of stdout)
  local d=$1 b=$2; shift 2
  local out; out=$(timeout 120 "$@" 2>&1); local rc=$?
  out=$(printf '%s' "$out" | grep -v '^\s*$' | grep -v 'warning' | head -1 | cut -c1-150 |
        sed 's/|/\\|/g; s#'"$W"'/##g')
  printf '| %s | %s | exit %s: `%s` |\n' "$d" "$b" "$rc" "$out"
}
echo '| tried | before | now |'; echo '|---|---|---|'
# An ADAMSMAT2 state-space file whose formats mix an integer field with reals, with touching
# fields and 3-digit exponents (the 2016 layout).
f() { printf '%22s' "$@"; echo; }  # one line of E22.14 fields, each right-aligned in 22 columns
{ echo 'ADAMSMAT2   KILOGRAM  MILLIMETER  SECOND  NEWTON  TTTTFTTTF [C:/work/plant.mnf@Fri Jul 15 17:12:03 2016 ]'
  echo '     4'; echo 'A                 B                 C                 D'
  echo 'A         SPARSE      2    2    3   ( 2I8, 1E22.14 )'
  printf '%8d%8d%s\n' 1 2 ' 1.00000000000000E+000' 2 1 '-4.00000000000000E+000' 2 2 '-4.00000000000000E-001'
  echo 'B         FULL    RORDER      2    1    2   ( E22.14 )'
  f 0.00000000000000E+000; f 1.00000000000000E+000
  echo 'C         FULL    CORDER      1    2    2   ( 2E22.14 )'
  f 1.00000000000000E+000 0.00000000000000E+000
  echo 'D         FULL    RORDER      1    1    1   ( E22.14 )'
  f 0.00000000000000E+000; } > plant.mtx
row 'ADAMSMAT2 file with `( 2I8, 1E22.14 )`, touching fields, `E+000`' '"unsupported format ... more than one descriptor"' bash -c "$B/rtmor info plant.mtx --json 2>/dev/null | python3 -c 'import json,sys; j=json.load(sys.stdin); print(\"%d states, DC gain %s (A = [0 1; -4 -0.4], B = [0; 1], C = [1 0]: 1/4)\" % (j[\"states\"], j[\"dc_gain\"]))'"
cp $R/tests/fuzz/corpus/adamsmat/adamsmat2_flexible_body_2016 PART_3.mtx
row 'an Adams/Flex `.mtx` (SELNOD, GENSTIFF, INVAR)' "\"unsupported format '( 1I8, 3E22.14 )': more than one descriptor\"" $B/rtmor info PART_3.mtx
# The .adm of the units tests, without its UNITS statement, beside tables for one state.
mkdir -p units; grep -v -e '^UNITS/' -e '^, FORCE' -e '^, MASS' -e '^, LENGTH' -e '^, TIME' \
  $R/tests/fuzz/corpus/adm_dataset/signal_functions > units/plant.adm
printf -- '-2\n' > units/plant.a; printf '2 4\n' > units/plant.b
printf '2\n3\n5\n7\n11\n13\n17\n' > units/plant.c; printf '0 0\n0 0\n0 0\n0 0\n0 0\n0 0\n0 0\n' > units/plant.d
row '`--length-unit mm`, outputs disp (DX), spring_force (FX), tilt (RTOD*INCANG)' 'spring force DC gain 0.001 N/N; tilt scaled by 1e-3' bash -c "$B/rtmor info units/plant --length-unit mm --json 2>/dev/null | python3 -c 'import json,sys; j=json.load(sys.stdin); g=j[\"dc_gain\"]; print(\"DC gain disp/strut_force %g m/N, spring_force/strut_force %g N/N, tilt/strut_force %g rad/N; output_units %s\" % (g[0][0], g[1][0], g[2][0], j[\"output_units\"][:3]))'"
# A names-only (non-linear) Controls export.
mkdir -p nl; cat > nl/washer.m <<'M'
% Adams / MATLAB Interface - Release 2019.0.0
global ADAMS_sysdir; % used by setup_rtw_for_adams.m
ADAMS_sysdir = 'C:/work';
ADAMS_exec = '';
ADAMS_host = 'localhost';
ADAMS_cwd ='C:/work';
ADAMS_prefix = 'washer';
ADAMS_static = 'no';
ADAMS_solver_type = 'C++';
ADAMS_mode = 'non-linear';
ADAMS_inputs  = 'strut_force';
ADAMS_outputs = 'strut_disp';
ADAMS_pinput = '.washer.ctrl_pinput';
ADAMS_poutput = '.washer.ctrl_poutput';
ADAMS_init = '';
ADAMS_uy_ids  = [1 2];
M
row 'a non-linear Controls export (names only)' '"no state matrices ... expected A, B, C, D from a MATRIXx, MATLAB, ADAMSMAT or table export"' $B/rtmor info nl/washer
# A NaN inside a .a table.
mkdir -p nan; printf -- '-1 0 0\n0 -2 0\n0 NaN -3\n' > nan/msd.a; printf '1\n0\n0\n' > nan/msd.b
printf '1 0 0\n' > nan/msd.c; printf '0\n' > nan/msd.d
row 'a NaN inside a `.a` table' '"msd: A(3,2) is NaN" (no file, no line)' $B/rtmor info nan/msd
