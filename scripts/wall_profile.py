"""Fluid pressure and velocity against the distance from the downstream wall of a dam-break run
(examples/dambreak_wall, made with -var dump N): mean p/(rho g H) in height bands by spacing from
the wall's face, the first row's pressure by height, and the fluid's speed towards the wall, over
the frames with t sqrt(g/H) in [3.5, 4.5] (the plateau).

    python scripts/wall_profile.py OUT HDX LOG     # OUT holds dump.lammpstrj; LOG the run's log
"""
import sys, math, numpy as np
out, hdx = sys.argv[1], int(sys.argv[2]); H = 0.3; dx = H / hdx; L = round(1.61 / dx) * dx
rhogH = 1000 * 9.81 * H
def frames(path):
    with open(path) as f:
        while True:
            head = [f.readline() for _ in range(9)]
            if not head[0]: return
            step, n = int(head[1]), int(head[3])
            yield step, np.loadtxt([f.readline() for _ in range(n)], ndmin=2)
log = open(sys.argv[3]).read().splitlines()
st, tt = [], []
for l in log:
    f = l.split()
    if len(f) == 6 and f[0].isdigit():
        st.append(int(f[0])); tt.append(float(f[1]))
acc = {}
n = 0
for step, a in frames(out + "/dump.lammpstrj"):
    T = np.interp(step, st, tt)
    if not 3.5 <= T <= 4.5: continue
    n += 1
    x, y, p = a[:, 1], a[:, 2], a[:, 5] / rhogH
    dw = L - x   # distance from the side wall's face
    for yl, yh in [(0, 2 * dx), (2 * dx, 4 * dx), (0.010, 0.020), (0.025, 0.035), (0.07, 0.09)]:
        sel = (y >= yl) & (y < yh)
        for k in range(8):
            m = sel & (dw >= k * dx) & (dw < (k + 1) * dx)
            if m.any(): acc.setdefault((yl, yh), {}).setdefault(k, []).append(p[m].mean())
    # along the floor near the corner, by height of first rows
    for k in range(8):
        m = (dw < 1 * dx) & (y >= k * dx) & (y < (k + 1) * dx)
        if m.any(): acc.setdefault("wallrow", {}).setdefault(k, []).append(p[m].mean())
print(f"{n} frames, T 3.5-4.5, H/dx {hdx}, dx {dx*1e3:.2f} mm; mean p/rho g H")
for key, d in acc.items():
    if key == "wallrow":
        print("first row at the side wall (x within 1 dx of the face), by height in dx:", " ".join(f"{k}:{np.mean(v):.2f}" for k, v in sorted(d.items())))
    else:
        print(f"y in [{key[0]*1e3:.1f},{key[1]*1e3:.1f}] mm, by distance from the side wall in dx:", " ".join(f"{k}:{np.mean(v):.2f}" for k, v in sorted(d.items())))
print("mean vx (towards the side wall, m/s) by distance from it in dx, y in [10, 90] mm:")
accv = {}
for step, a in frames(out + "/dump.lammpstrj"):
    T = np.interp(step, st, tt)
    if not 3.5 <= T <= 4.5: continue
    x, y, vx = a[:, 1], a[:, 2], a[:, 3]
    dw = L - x
    for k in range(6):
        m = (y > 0.01) & (y < 0.09) & (dw >= k * dx) & (dw < (k + 1) * dx)
        if m.any(): accv.setdefault(k, []).append(vx[m].mean())
    m = (y > 0.01) & (y < 0.09) & (dw < dx)
    if m.any(): print(f"  T {T:.2f}: first row dw/dx min {dw[m].min()/dx:.2f} mean {dw[m].mean()/dx:.2f}")
print("  " + " ".join(f"{k}:{np.mean(v):.4f}" for k, v in sorted(accv.items())))
print("c0 =", 20 * math.sqrt(9.81 * H), "m/s; (0.28 rho g H)/(rho c0) =", 0.28 * 9.81 * H / (20 * math.sqrt(9.81 * H)))
