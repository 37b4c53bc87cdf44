"""Fluid pressure and velocity against the distance from the downstream wall of a dam-break run
(examples/dambreak_wall, made with -var dump N), over the frames with t sqrt(g/H) in [3.5, 4.5]
(the plateau): mean p/(rho g H) in height bands by spacing from the wall's face, the first row's
pressure by height, and the fluid's speed towards the wall by spacing from it.

    python scripts/wall_profile.py OUT HDX LOG     # OUT holds dump.lammpstrj; LOG the run's log
"""
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "python"))
from riemannsph.dump import timed_frames  # noqa: E402

H, RHO, G = 0.3, 1000.0, 9.81
BANDS = [(0.0, 2.0), (2.0, 4.0)]                            # heights in spacings
BANDS_M = [(0.010, 0.020), (0.025, 0.035), (0.07, 0.09)]    # heights in m (sensors 2-4)


def main(out, hdx, log):
    dx = H / hdx
    L = round(1.61 / dx) * dx              # the downstream wall's face (examples/dambreak_wall)
    bands = [(a * dx, b * dx) for a, b in BANDS] + BANDS_M
    p_band = {b: [[] for _ in range(8)] for b in bands}
    p_row, v_row = [[] for _ in range(8)], [[] for _ in range(6)]
    n = 0
    for T, a in timed_frames(Path(out) / "dump.lammpstrj", log):     # columns id x y vx vy p
        if not 3.5 <= T <= 4.5:
            continue
        n += 1
        y, vx, p = a[:, 2], a[:, 3], a[:, 5] / (RHO * G * H)
        k = np.floor((L - a[:, 1]) / dx).astype(int)              # spacings from the face
        for b in bands:
            for r in range(8):
                m = (y >= b[0]) & (y < b[1]) & (k == r)
                if m.any():
                    p_band[b][r].append(p[m].mean())
        for r in range(8):
            m = (k == 0) & (np.floor(y / dx) == r)
            if m.any():
                p_row[r].append(p[m].mean())
        up = (y > 0.01) & (y < 0.09)
        for r in range(6):
            if (up & (k == r)).any():
                v_row[r].append(vx[up & (k == r)].mean())
    fmt = lambda rows: " ".join(f"{r}:{np.mean(v):.3g}" for r, v in enumerate(rows) if v)
    print(f"{n} frames, T 3.5-4.5, H/dx {hdx}, dx {dx * 1e3:.2f} mm; mean p/rho g H")
    for b in bands:
        print(f"y in [{b[0] * 1e3:.1f},{b[1] * 1e3:.1f}] mm, by spacings from the wall:", fmt(p_band[b]))
    print("first row at the wall, by height in spacings:", fmt(p_row))
    print("mean vx towards the wall [m/s], y in [10, 90] mm, by spacings from the wall:", fmt(v_row))


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]), sys.argv[3])
