#!/usr/bin/env bash
# The paper-size refined runs (make paper), 2 MPI ranks, with the run times measured here
# (2-core machine; see the README's table). Writes out/paper/<case>/ and out/paper/report.md.
#   vertical 4 deg plate, dx0 = 20 mm: 3, 4, 5 levels (2.5, 1.25, 0.625 mm)   ~ 3, 10, 66 min
#     (walldiv mirror, 2 ranks: 1.25 mm 604 s; 0.625 mm 3947 s to t = 6.56 ms, --tend)
#   2D ditching 10 deg, dx0 = 100 mm: 3, 4, 5, 6 levels (down to 1.5625 mm)     ~ 2, 6, 15, 70 min
#   2D ditching 4 deg, 4, 5 levels, probes to P16 (0.8 m)                       ~ 7, 24 min (1 rank)
#   2D ditching 4 deg, 6 levels (1.5625 mm), probes to 0.5 m                   ~ 35 min
#   2D ditching 4 deg, 8 levels (0.390625 mm)                                   several hours (not run here)
#   2D ditching 4 deg, 8 levels, boxes deep, probes every 25 mm to 0.2 m (dit4_8_deep)   2.3 h (2 ranks;
#     measured after the plate-bin fix of the refined scenes, commit 24245ff, which made the runs
#     faster: the times above were measured before it)
#   3D ditching 10 deg, dx0 = 800 mm, 5 levels (25 mm), to P16 (70 ms)         ~ 1.6 h (2 ranks)
#   2D ditching at the same levels and dx_min (its 2D reference)               ~ 2 min
#   2D ditching 10 deg with boxes 8 R deep under the plate (--below 5): 4, 5 levels;
#     6 levels with probes to 0.3 m (the root changes regime at 0.25 m); 4 deg, 4 and 5 levels
#     to P16, 6 levels to 0.5 m   measured (walldiv mirror): 8, 31 min (1 rank, shared);
#     6 levels 46 min (2 ranks; 55 min with the current code, 2026-12-14); 4 deg 10, 27 min (1 rank, shared), 6 levels 39 min (2 ranks),
#     7 levels to 0.25 m (probes 0.15-0.25 m, 6.6 ms) about 70 min (2 ranks)
#   (2026-12-14, the current code, 2 ranks alone: 10 and 4 deg deep 4 levels 7.6, 7.1 min; 4 deg deep
#   6 levels 50 min; this machine ran about 30% slower that day than on the
#   days of the times above: the 254-step 6-level 4 deg test of commit 24245ff took 71.5 s, not 55.1)
#   (2026-12-15, 2 ranks alone: 10 deg deep 5 levels 25 min, 4 deg deep 5 levels 22 min)
#   (every ditching case above separates the water from the plate at 1 bar of tension, run.py's
#   default; 1 rank, shared: 10 deg 3, 4, 5 levels 4, 6, 24 min; deep 4, 5 levels 8, 32 min;
#   4 deg deep 4 levels 7 min)
#   2D ditching 10 deg without separation (--separation -1, the earlier runs): 3, 4, 5 levels
#     and 4, 5 levels deep                                                   ~ 2, 6, 24, 12, 48 min
#   (every case uses pair rsph walldiv mirror, the default since 2026-12-14: 10 deg deep 4, 5 levels
#   8, 31 min, 4 deg deep 5 levels 27 min, 1 rank shared; the walldiv body comparison cases
#   dit10_{4,5}_deep_body, dit4_5_deep_body are the runs before it)
# CASES="v4_3 dit10_6" make paper runs a subset. The ditching runs write restart files every
# 1000 steps; RESUME=1 continues an interrupted case from its newest one (same options).
set -uo pipefail
cd "$(dirname "$0")/.."
OUTD=${OUTD:-out/paper}
PY=${PY:-python}
NP=${NP:-2}
mkdir -p "$OUTD"
run() { name=$1; shift
        case " ${CASES:-all} " in *" all "*|*" $name "*) ;; *) return ;; esac
        extra=()
        case "$1" in examples/ditching/*) extra=(--restart-every 1000)
          if [ -n "${RESUME:-}" ] && ls "$OUTD/$name"/restart.? >/dev/null 2>&1; then extra+=(--resume); fi ;;
        esac
        echo "== $name: $* ${extra[*]}"
        mpirun -np "$NP" --oversubscribe "$PY" "$@" "${extra[@]}" --report "" --out "$OUTD/$name" \
          || echo "case $name: a check failed (see above)"; }
for L in 3 4 5; do
  # 0.625 mm: to t = 6.56 ms, when the peak has passed every probe (the measured run)
  run v4_$L examples/plate4deg/run.py --levels $L --dx "$(python3 -c "print(0.02 / 2**$L)")" \
    $([ "$L" = 5 ] && echo --tend 0.00656)
done
for L in 3 4 5 6; do run dit10_$L examples/ditching/run.py --levels $L; done
for L in 4 5; do run dit4_$L examples/ditching/run.py --alpha 4 --levels $L --smax 0.8; done
run dit4_6 examples/ditching/run.py --alpha 4 --levels 6
run dit4_8 examples/ditching/run.py --alpha 4 --levels 8
run dit10_3d_5 examples/ditching/run.py --dim 3 --dx0 0.8 --levels 5 --nest 2.6 --smax 0.8 --tend 0.07
run dit10_2d_5_p16 examples/ditching/run.py --dx0 0.8 --levels 5 --nest 2.6 --smax 0.8   # 2D at the 3D dx_min
for L in 4 5; do run dit10_${L}_deep examples/ditching/run.py --levels $L --below 5; done
run dit10_6_deep examples/ditching/run.py --levels 6 --below 5 --smax 0.3
run dit4_5_deep examples/ditching/run.py --alpha 4 --levels 5 --smax 0.8 --below 5
run dit4_4_deep examples/ditching/run.py --alpha 4 --levels 4 --smax 0.8 --below 5
run dit4_6_deep examples/ditching/run.py --alpha 4 --levels 6 --below 5
run dit4_7_deep examples/ditching/run.py --alpha 4 --levels 7 --below 5 --smax 0.25 --tend 0.0066
run dit4_8_deep examples/ditching/run.py --alpha 4 --levels 8 --below 5 --smax 0.2 --ds 0.025 --tend 0.0052
# 4 deg, 7 levels deep, probes to P16 (0.8 m = 1024 dx_min): about 5 h on 2 ranks (estimated from
# the rate of its first 15 000 steps of 34 000, 2026-12-15; that run was lost at step 17 200 or
# later with its machine, and none has finished here)
run dit4_7_deep_08 examples/ditching/run.py --alpha 4 --levels 7 --below 5 --smax 0.8
# the box layout at 4 deg, 5 levels, probes to 0.3 m: finest box 100 mm deep, 200 mm, coarser boxes
# twice as far apart (13, 18, 18 min, 1 rank each, two sharing the cores)
run dit4_5_box_b5 examples/ditching/run.py --alpha 4 --levels 5 --smax 0.3 --below 5
run dit4_5_box_b13 examples/ditching/run.py --alpha 4 --levels 5 --smax 0.3 --below 13
run dit4_5_box_n6 examples/ditching/run.py --alpha 4 --levels 5 --smax 0.3 --below 5 --nest 6
# the boxes along the plate (--boxes plate: a layer under the face instead of the water under the
# plate's bounding box), 4 deg, 5 levels to 0.3 m (23 min, 1 rank, beside the axes run above, which
# took 30 min then; 2026-12-16) and 7 levels to 0.25 m (96 min on 2 ranks, most of it sharing the
# cores; half the run time per step of the axis boxes, measured beside each other)
run dit4_5_box_plate examples/ditching/run.py --alpha 4 --levels 5 --smax 0.3 --below 5 --boxes plate
run dit4_6_plate_p16 examples/ditching/run.py --alpha 4 --levels 6 --below 5 --boxes plate --smax 0.8 --tend 0.0215   # 2 h on 2 ranks
run dit4_7_plate examples/ditching/run.py --alpha 4 --levels 7 --below 5 --smax 0.25 --tend 0.0066 --boxes plate
# and at 10 deg, 4 levels to 0.5 m (48 min, 1 rank, beside a 2-rank run and the CI: not a timing)
run dit10_4_plate examples/ditching/run.py --levels 4 --below 5 --boxes plate
# ... with the plate boxes as deep under the root at 0.5 m as the axis boxes (29 min, 1 rank, shared)
run dit10_4_plate_b85 examples/ditching/run.py --levels 4 --below 8.5 --boxes plate
# the wall's Riemann state and the time step at 4 deg, 4 levels, probes to 0.5 m (11, 23 min, 1 rank,
# two sharing the cores; 2026-12-16)
run dit4_4_wallmuscl examples/ditching/run.py --alpha 4 --levels 4 --below 5 --smax 0.5 --wallstate muscl
run dit4_4_cfl02 examples/ditching/run.py --alpha 4 --levels 4 --below 5 --smax 0.5 --cfl 0.2
# a softer water as a cheaper proxy for the root speed (3.5x and 2.4x fewer steps): 4 deg, 4 levels,
# probes to 0.5 m (4, 5 min, 1 rank, two sharing the cores; 2026-12-16)
run dit4_4_c400 examples/ditching/run.py --alpha 4 --levels 4 --below 5 --smax 0.5 --c0 400
run dit4_4_c600 examples/ditching/run.py --alpha 4 --levels 4 --below 5 --smax 0.5 --c0 600
# ... which at 7 levels is not one: along the plate to 14.7 ms (the root at 0.55 m, 704 dx_min), 93 min
# on 2 ranks alone (2026-12-16)
run dit4_7_plate_c400 examples/ditching/run.py --alpha 4 --levels 7 --below 5 --smax 0.8 --tend 0.0147 --boxes plate --c0 400
# and 6 levels to 0.5 m, against dit4_6_plate_p16 (29 min on 2 ranks, half of it beside the tests)
run dit4_6_plate_c400 examples/ditching/run.py --alpha 4 --levels 6 --below 5 --boxes plate --smax 0.5 --tend 0.014 --c0 400
# 4 deg, 4 levels on a plate 8 m long: the root to 384 dx_min in the seed's 6 m deep tank (35 min on
# 2 ranks) and to 576 dx_min in a 12 m one (69 min; 2026-12-17)
run dit4_4_chord8 examples/ditching/run.py --alpha 4 --levels 4 --chord 8 --below 5 --boxes plate --smax 6.4 --ds 0.2 --tend 0.0589
run dit4_4_chord8_d12 examples/ditching/run.py --alpha 4 --levels 4 --chord 8 --below 5 --boxes plate --smax 6.4 --ds 0.2 --depth 12 --tend 0.09
# the plate length at 4 levels in the 12 m tank: a 2 m plate to 256 dx_min (32 min, 1 rank beside
# another), and a 4 m plate to 512 dx_min with sensors 4 and 16 times the seed's 3.8 mm (2.4 and 9.7
# dx_min, what 3.8 mm is at 6 and 8 levels; the point values come with them; about 70 min each,
# 1 rank, the two beside each other; 2026-12-17)
run dit4_4_chord2_d12 examples/ditching/run.py --alpha 4 --levels 4 --chord 2 --below 5 --boxes plate --smax 1.6 --ds 0.1 --depth 12 --tend 0.043
run dit4_4_chord4_d12_s0152 examples/ditching/run.py --alpha 4 --levels 4 --chord 4 --below 5 --boxes plate --smax 3.2 --ds 0.1 --depth 12 --tend 0.083 --sensor 0.0152
run dit4_4_chord4_d12_s0608 examples/ditching/run.py --alpha 4 --levels 4 --chord 4 --below 5 --boxes plate --smax 3.2 --ds 0.1 --depth 12 --tend 0.083 --sensor 0.0608
# what is not scaled with dx_min: a 2 m plate at 5 levels (48 min, 1 rank beside others), and at 4 levels
# the 24 m deep tank (stopped at 0.6 m: the same peaks as 12 m) and the trailing edge 8 m from the left
# wall instead of 2 m (24 m wide tank; about 16 min on 2 ranks)
run dit4_5_chord2_d12 examples/ditching/run.py --alpha 4 --levels 5 --chord 2 --below 5 --boxes plate --smax 1.6 --ds 0.05 --depth 12 --tend 0.0225
run dit4_4_chord2_d24 examples/ditching/run.py --alpha 4 --levels 4 --chord 2 --below 5 --boxes plate --smax 1.6 --ds 0.1 --depth 24 --tend 0.0152
run dit4_4_chord2_d12_b8 examples/ditching/run.py --alpha 4 --levels 4 --chord 2 --below 5 --boxes plate --smax 1.6 --ds 0.1 --depth 12 --width 24 --behind 8 --tend 0.043
# the left wall on the seed's 1 m plate at 4 levels, probes to P16: 2 m (the default) and 8 m behind
# (about 11 min each, 1 rank, the two beside each other)
run dit4_4_plate_b2 examples/ditching/run.py --alpha 4 --levels 4 --below 5 --boxes plate --smax 0.8
run dit4_4_plate_b8 examples/ditching/run.py --alpha 4 --levels 4 --below 5 --boxes plate --smax 0.8 --width 26 --behind 8
# the left wall at 10 deg, boxes deep: 4 and 5 levels with the trailing edge 8 m from it (26 m wide tank;
# 9 and 29 min, 1 rank each, the two beside each other; 2026-12-18), and 5 levels to 0.7 m (resumed here
# from the 0.5 m run's step-8000 restart file with --smax 0.7 --tend 0.041: 20 min more on 1 rank)
run dit10_4_deep_b8 examples/ditching/run.py --levels 4 --below 5 --width 26 --behind 8
run dit10_5_deep_b8 examples/ditching/run.py --levels 5 --below 5 --width 26 --behind 8
run dit10_5_deep_b8_07 examples/ditching/run.py --levels 5 --below 5 --width 26 --behind 8 --smax 0.7 --tend 0.041
# 4 deg, 4 levels, the 8 m plate of dit4_4_chord8_d12 with the trailing edge 12 m from the left wall
# (30 m x 12 m tank), probes to 5.6 m (896 dx_min): 6236 s (2026-12-18: 76 min on 1 rank beside other
# runs to 0.1 s, then resumed twice on 2 ranks with --smax 4.8 --tend 0.122 and --smax 5.6 --tend 0.145)
run dit4_4_chord8_d12_b12_56 examples/ditching/run.py --alpha 4 --levels 4 --chord 8 --below 5 --boxes plate --smax 5.6 --ds 0.2 --depth 12 --width 30 --behind 12 --tend 0.145
# 4 deg, 7 levels, the seed's set-up, probes every 25 mm to 0.8 m (P16, 1024 dx_min): 7020 s (2026-12-18: run
# with --smax 0.5 --tend 0.0135, 3000 steps on 1 rank (802 s), then 2 ranks, 3869 s to 0.5 m; resumed from
# step 17 000 with --smax 0.7 --tend 0.0186 and from step 24 000 with --smax 0.8 --tend 0.0209, which ends
# 8 us after the 0.8 m peak: --tend 0.0215 here so that it is passed)
run dit4_7_plate_08 examples/ditching/run.py --alpha 4 --levels 7 --below 5 --boxes plate --smax 0.8 --ds 0.025 --tend 0.0215
# what made the 8 m proxy faster past 384 dx_min (2026-12-18): the far levels at 16 dx_min to 840 dx_min
# under the plate (55 min on 2 ranks), and the proxy's tank scaled to the 1 m plate (63 min on 2 ranks)
run dit4_7_far examples/ditching/run.py --alpha 4 --levels 7 --below 5 --boxes plate --nest-at 3:10 --smax 0.5 --ds 0.025 --tend 0.0103
run dit4_7_tank examples/ditching/run.py --alpha 4 --levels 7 --below 5 --boxes plate --depth 1.5 --width 3.75 --behind 1.5 --smax 0.5 --ds 0.025 --tend 0.0135
# the same with the 6-level layout scaled by 4 (coarser far water), to 1.6 m (256 dx_min; stopped by hand at
# step 6200, 26 min on 2 ranks: this --tend ends there)
run dit4_6_dx04_chord8_d12 examples/ditching/run.py --alpha 4 --levels 6 --dx0 0.4 --chord 8 --below 5 --boxes plate --smax 6.4 --ds 0.2 --depth 12 --tend 0.0386
# the scheme at 4 deg, 5 levels, probes to 0.3 m: van Leer limiter, 27x the shifting (15, 14 min, 1 rank
# each, two sharing the cores)
run dit4_5_vanleer examples/ditching/run.py --alpha 4 --levels 5 --smax 0.3 --below 5 --limiter vanleer
run dit4_5_uref40 examples/ditching/run.py --alpha 4 --levels 5 --smax 0.3 --below 5 --uref 40
# 10 deg, 6 levels, the finest water 100 mm deep under the plate, probes to 0.25 m: 67 min (2 ranks)
run dit10_6_b13 examples/ditching/run.py --levels 6 --below 13 --smax 0.25
# 10 deg, 5 levels, deep boxes, probes to 0.7 m: both regimes of the root (past 160 dx_min = 0.5 m), 41 min
run dit10_5_deep_07 examples/ditching/run.py --levels 5 --below 5 --smax 0.7
# the dissipation limiter of pair rsph (--dissipation limited): 10 deg CI size, 10 and 4 deg 4 levels deep
# (2 ranks alone: 8.4, 7.8 min), 10 deg 5 levels deep (27 min)
run dit10_3_lim examples/ditching/run.py --levels 3 --dissipation limited
run dit10_4_deep_lim examples/ditching/run.py --levels 4 --below 5 --dissipation limited
run dit10_5_deep_lim examples/ditching/run.py --levels 5 --below 5 --dissipation limited
run dit4_4_deep_lim examples/ditching/run.py --alpha 4 --levels 4 --smax 0.8 --below 5 --dissipation limited
# the limiter at 4 deg, 5 and 6 levels deep (2 ranks alone: 25, 50 min)
run dit4_5_deep_lim examples/ditching/run.py --alpha 4 --levels 5 --smax 0.8 --below 5 --dissipation limited
run dit4_6_deep_lim examples/ditching/run.py --alpha 4 --levels 6 --below 5 --dissipation limited
# and at 10 deg, 6 levels deep, probes to 0.25 m (46 min): erratic (a probe peaks out of order)
run dit10_6_deep_lim examples/ditching/run.py --levels 6 --below 5 --smax 0.25 --dissipation limited
# the tank and refinement at one dx_min, 4 deg, probes to P16 (2 ranks alone, 2026-12-16): uniform
# and refined in a 5 m x 1 m tank at 12.5 mm (3.5, 2.7 min) and 6.25 mm (35, 10 min); 4 levels in
# 20 m x 1 m, 5 m x 6 m and 20 m x 12 m tanks (12, 11, 18 min); this machine ran about half as fast
# that day as on 2026-12-14
T4="--alpha 4 --smax 0.8"; T51="$T4 --width 5 --depth 1"
run dit4_u12_5x1 examples/ditching/run.py $T51 --levels 0 --dx0 0.0125
run dit4_3_5x1 examples/ditching/run.py $T51 --levels 3 --below 5
run dit4_u6_5x1 examples/ditching/run.py $T51 --levels 0 --dx0 0.00625
run dit4_4_5x1 examples/ditching/run.py $T51 --levels 4 --below 5
run dit4_4_20x1 examples/ditching/run.py $T4 --levels 4 --below 5 --width 20 --depth 1
run dit4_4_5x6 examples/ditching/run.py $T4 --levels 4 --below 5 --width 5 --depth 6
run dit4_4_20x12 examples/ditching/run.py $T4 --levels 4 --below 5 --width 20 --depth 12
# and at 10 deg, 12.5 mm, 6 m x 1.5 m, probes to 0.5 m: uniform, 3 levels with the default and the
# deep boxes (8.4, 2.2, 3.2 min, 2 ranks alone, 2026-12-16)
T10="--width 6 --depth 1.5"
run dit10_u12_6x15 examples/ditching/run.py $T10 --levels 0 --dx0 0.0125
run dit10_3_6x15 examples/ditching/run.py $T10 --levels 3
run dit10_3_6x15_deep examples/ditching/run.py $T10 --levels 3 --below 5
for L in 3 4 5; do run dit10_${L}_nosep examples/ditching/run.py --levels $L --separation -1; done
for L in 4 5; do run dit10_${L}_deep_nosep examples/ditching/run.py --levels $L --below 5 --separation -1; done
for L in 4 5; do run dit10_${L}_deep_body examples/ditching/run.py --levels $L --below 5 --walldiv body; done
run dit4_5_deep_body examples/ditching/run.py --alpha 4 --levels 5 --smax 0.8 --below 5 --walldiv body
"$PY" scripts/paper_report.py "$OUTD"
