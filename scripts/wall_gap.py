"""A wall moving at U towards still water across a gap (1D tube, periodic across): when does the
water start to feel it? Prints the first three rows (distance from the face, velocity, pressure)
every 12 steps. In contact (--gap 0) the water takes the water hammer rho0 c0 U at once.

    python scripts/wall_gap.py [--U 4.3] [--gap 1.0] [--steps 180] [--pair "separation 1e5"]

--gap: the first row's distance from the face beyond dx/2 (a lattice in contact), in spacings.
The tube is 1 m of water at 1 cm spacing, c0 = 1480 m/s; its far end is free, so the record is
clean until the wave comes back from it (2 L / c0 = 1.35 ms, 230 steps)."""
import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "python"))
from riemannsph.runner import open_lammps  # noqa: E402
from riemannsph.scenes import piston_tube_commands, piston_tube_fixes  # noqa: E402


def approach(U=4.3, gap=1.0, steps=180, pair="", every=12):
    """[(step, time, [(distance from the face / dx, v / U, p / (rho0 c0 U)) for the first 3 rows])]"""
    c0, dx = 1480.0, 0.01
    lmp = open_lammps()
    # 4 rows across, the far end free: the record is clean until the wave comes back from it
    lmp.commands_string(piston_tube_commands(dx, rows=4, gap=gap, far_wall=False, pair=pair))
    lmp.commands_string(piston_tube_fixes(U, dx, c0))
    n = lmp.extract_global("nlocal")
    hammer = 1000.0 * c0 * U
    out = []
    for _ in range(steps // every + 1):
        x = np.array(lmp.numpy.extract_atom("x")[:n, 0])
        t = np.array(lmp.numpy.extract_atom("type")[:n])
        v = np.array(lmp.numpy.extract_atom("v")[:n, 0])
        p = np.array(lmp.numpy.extract_compute("st", 1, 2)[:n, 0])
        time = lmp.extract_global("atime")
        d = np.where(t == 1, x - U * time, np.inf)
        order = np.argsort(d)
        rows = [order[4 * r:4 * r + 4] for r in range(3)]     # 4 particles across the tube per row
        out.append((lmp.extract_global("ntimestep"), time,
                    [(d[i].mean() / dx, v[i].mean() / U, p[i].mean() / hammer) for i in rows]))
        lmp.command(f"run {every}")
    lmp.close()
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--U", type=float, default=4.3, help="wall speed (m/s; 4.3: the 4 deg plate's descent)")
    ap.add_argument("--gap", type=float, default=1.0)
    ap.add_argument("--steps", type=int, default=180)
    ap.add_argument("--pair", default="", help="pair_style rsph options")
    a = ap.parse_args()
    print(f"wall at {a.U} m/s, first row {0.5 + a.gap:.2f} dx from the face; rows: distance from the face "
          f"[dx], v/U, p/(rho0 c0 U)")
    for step, time, rows in approach(a.U, a.gap, a.steps, a.pair):
        print(f"step {step:4d} t = {time * 1e3:6.3f} ms  " +
              "  ".join(f"{d:5.2f} {v:5.2f} {p:5.2f}" for d, v, p in rows))


if __name__ == "__main__":
    main()
