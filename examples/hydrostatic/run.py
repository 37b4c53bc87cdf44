"""2D hydrostatic tank: after t = 10 sqrt(H/g) the floor pressure is within 1% of
rho0 g H, the largest particle speed below 1% of sqrt(gH), and no fluid particle
has crossed a wall. Writes a pressure-profile plot."""
import argparse
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT / "python"))
from riemannsph import run_input  # noqa: E402
from riemannsph.checks import Check, finish  # noqa: E402
from riemannsph.plots import save_figure  # noqa: E402

RHO0, G, H, W = 1000.0, 9.81, 1.0, 1.0


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--nx", type=int, default=40)
    ap.add_argument("--tend", type=float, default=10.0)
    ap.add_argument("--out", default=str(ROOT / "out" / "hydrostatic"))
    ap.add_argument("--report", default=str(ROOT / "out" / "examples.json"))
    a = ap.parse_args(argv)
    out = Path(a.out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    log = out / "log.lammps"
    print(f"      running hydrostatic tank H/dx = {a.nx} (progress: tail -f {log})", flush=True)
    lmp = run_input(HERE / "in.hydrostatic", {"nx": a.nx, "tend": a.tend, "out": out}, log=str(log))
    wall = time.perf_counter() - t0
    natoms, steps = lmp.get_natoms(), lmp.extract_global("ntimestep")
    lmp.close()
    d = np.loadtxt(out / "hydrostatic.dump", skiprows=9)
    x, y, vx, vy, p = d[:, 2], d[:, 3], d[:, 4], d[:, 5], d[:, 7]
    dx = H / a.nx
    bottom = y < dx
    # floor pressure: bottom-row pressure carried down by half a spacing
    p_floor = float(np.mean(p[bottom] + RHO0 * G * y[bottom]))
    vmax = float(np.hypot(vx, vy).max())
    crossed = int(np.sum((x < 0) | (x > W) | (y < 0)))
    ref = RHO0 * G * H
    common = dict(wall_s=wall, particles=natoms, steps=steps)
    checks = [
        Check("hydrostatic", "floor pressure / (rho0 g H)", p_floor / ref, 1.0, 0.01, "abs", **common),
        Check("hydrostatic", "max speed / sqrt(gH)", vmax / np.sqrt(G * H), 0.0, 0.01, "max", **common),
        Check("hydrostatic", "fluid particles through a wall", crossed, 0, 0, "max", **common),
    ]
    for c in checks:
        print(c.line(), flush=True)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    ax[0].plot(p / ref, y / H, ".", ms=2, label="particles")
    ax[0].plot(1 - np.linspace(0, 1), np.linspace(0, 1), "k-", lw=1, label=r"$\rho_0 g (H-y)$")
    ax[0].set_xlabel(r"$p/(\rho_0 g H)$")
    ax[0].set_ylabel("y/H")
    ax[0].legend()
    sc = ax[1].scatter(x, y, c=np.hypot(vx, vy) / np.sqrt(G * H), s=4, cmap="viridis")
    fig.colorbar(sc, ax=ax[1], label=r"$|v|/\sqrt{gH}$")
    ax[1].set_aspect("equal")
    ax[1].set_title(f"t = {a.tend:g} sqrt(H/g), H/dx = {a.nx}")
    save_figure(fig, out / "hydrostatic.png")
    return finish(checks, a.report)


if __name__ == "__main__":
    sys.exit(main())
