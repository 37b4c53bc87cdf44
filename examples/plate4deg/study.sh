#!/usr/bin/env bash
# Resolution and tank study of the 4 deg vertical entry (no refinement), 2 MPI ranks.
# The CI tank (2 m x 1 m) sends the floor reflection back after 2D/c0 = 3.3 ms, inside the
# impact (about 7 ms): the later probes see it. The paper's tank (6 m x 3 m) does not.
# Writes out/plate_study/<case>/summary.json, probes.dat and plots.
set -uo pipefail
cd "$(dirname "$0")"
OUTD=${OUTD:-../../out/plate_study}
PY=${PY:-python}
run() { name=$1; shift; mpirun -np 2 --oversubscribe "$PY" run.py --report "" --out "$OUTD/$name" "$@" \
          || echo "case $name: a check failed (see above)"; }
run asym_dx10 --dx 0.01 --sensor 0.0038
run asym_dx10_tank4x2 --dx 0.01 --width 4 --depth 2 --sensor 0.0038
run asym_dx10_tank6x3 --dx 0.01 --width 6 --depth 3 --sensor 0.0038
run sym_dx10_tank6x3 --dx 0.01 --width 6 --depth 3 --symmetric --sensor 0.0038
run asym_dx5_tank6x3 --dx 0.005 --width 6 --depth 3 --sensor 0.0038
run asym_dx10_tank6x3_c247U --dx 0.01 --width 6 --depth 3 --c0 1482 --sensor 0.0038
# the finest uniform run that fits in about an hour here (4 m x 2 m: equal to 6 m x 3 m at 10 mm)
run asym_dx2.5_tank4x2 --dx 0.0025 --width 4 --depth 2 --sensor 0.0038
