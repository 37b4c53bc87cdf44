"""2D hydrostatic tank with 3 nested static refinement levels (fix rsph/apr): after
t = 10 sqrt(H/g) the floor pressure is within 1% of rho0 g H, under the refined column
and away from it; no active particle moves faster than 1% of sqrt(gH) anywhere, and in
particular at the level interfaces; the active mass drift is reported. Writes a plot."""
import argparse
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT / "python"))
from riemannsph import run_input, theory  # noqa: E402
from riemannsph.checks import Check, finish  # noqa: E402
from riemannsph.plots import save_figure  # noqa: E402

RHO0, G, H, W = 1000.0, 9.81, 1.0, 2.0
# the boxes of in.apr_tank (fractions of W and H)
BOX1 = (0.25 * W, 0.75 * W, 0.2 * H, 1.8 * H)
BOX2 = (0.4 * W, 0.6 * W, 0.5 * H, 1.3 * H)


def near_edge(x, y, box, band):
    """points within `band` of the boundary of a box (inside or outside)"""
    x0, x1, y0, y1 = box
    inside_grown = (x > x0 - band) & (x < x1 + band) & (y > y0 - band) & (y < y1 + band)
    inside_shrunk = (x > x0 + band) & (x < x1 - band) & (y > y0 + band) & (y < y1 - band)
    return inside_grown & ~inside_shrunk


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--nx", type=int, default=20, help="H/dx of level 0")
    ap.add_argument("--tend", type=float, default=10.0)
    ap.add_argument("--out", default=str(ROOT / "out" / "apr_hydrostatic"))
    ap.add_argument("--report", default=str(ROOT / "out" / "examples.json"))
    a = ap.parse_args(argv)
    out = Path(a.out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    log = out / "log.lammps"
    print(f"      running refined hydrostatic tank, 3 levels, H/dx0 = {a.nx} (progress: tail -f {log})",
          flush=True)
    ncfl = 20
    boxes = {"b1": " ".join(f"{v:g}" for v in BOX1), "b2": " ".join(f"{v:g}" for v in BOX2)}
    lmp = run_input(HERE / "in.apr_tank", {"nx": a.nx, "tend": a.tend, "ncfl": ncfl, "out": out, "W": W,
                                           **boxes},
                    log=str(log))
    wall = time.perf_counter() - t0
    natoms, steps = lmp.get_natoms(), lmp.extract_global("ntimestep")
    mass_end = lmp.numpy.extract_fix("int", 0, 1, 0)
    lmp.close()
    first = [ln for ln in open(log) if ln.split()[:1] == ["0"]]
    mass_start = float(first[-1].split()[4]) if first else float("nan")

    d = np.loadtxt(out / "apr_tank.dump", skiprows=9)
    typ, x, y, vx, vy, rho, flag = d[:, 1], d[:, 2], d[:, 3], d[:, 4], d[:, 5], d[:, 6], d[:, 7].astype(int)
    c0 = ncfl * np.sqrt(G * H)
    p = theory.stiffened_pressure(rho, RHO0, c0)
    active = (flag & 1) == 0
    dx0 = H / a.nx
    ref = RHO0 * G * H
    bottom = active & (y < dx0) & (typ == 1)
    under = bottom & (x > BOX1[0]) & (x < BOX1[1])
    away = bottom & ~((x > BOX1[0]) & (x < BOX1[1]))
    pf_under = float(np.mean(p[under] + RHO0 * G * y[under]))
    pf_away = float(np.mean(p[away] + RHO0 * G * y[away]))
    speed = np.hypot(vx, vy) / np.sqrt(G * H)
    band = 4 * dx0
    at_iface = active & (near_edge(x, y, BOX1, band) | near_edge(x, y, BOX2, band)) & (y < H - band)
    vmax_all = float(speed[active].max())
    vmax_iface = float(speed[at_iface].max())
    crossed = int(np.sum(active & ((x < 0) | (x > W) | (y < 0))))
    # hydrostatic pressure along the interface band, in the water column below the surface
    deep = at_iface & (y < H - 3 * dx0)
    p_err_iface = float(np.max(np.abs(p[deep] - RHO0 * G * (H - y[deep]))) / ref)
    levels = {int(t): int(np.sum(active & (typ == t))) for t in (1, 3, 4)}
    common = dict(wall_s=wall, particles=natoms, steps=steps)
    note = f"active per level {levels[1]}/{levels[3]}/{levels[4]}"
    checks = [
        Check("apr_hydrostatic", "floor p/(rho0 g H), under refinement", pf_under / ref, 1.0, 0.01, "abs",
              **common, note=note),
        Check("apr_hydrostatic", "floor p/(rho0 g H), away", pf_away / ref, 1.0, 0.01, "abs", **common),
        Check("apr_hydrostatic", "max speed/sqrt(gH) at interfaces", vmax_iface, 0.0, 0.01, "max", **common),
        Check("apr_hydrostatic", "max speed/sqrt(gH), all active", vmax_all, 0.0, 0.01, "max", **common),
        Check("apr_hydrostatic", "max |p - rho g (H-y)|/(rho g H) iface", p_err_iface, 0.0, 0.02, "max",
              **common),
        Check("apr_hydrostatic", "active particles through a wall", crossed, 0, 0, "max", **common),
        Check("apr_hydrostatic", "active mass drift (relative)", abs(mass_end / mass_start - 1), 0.0, 1e-3,
              "max", **common, note="APR is not conservative at level changes (see doc)"),
    ]
    for c in checks:
        print(c.line(), flush=True)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.5))
    for t, lab in ((1, "level 0"), (3, "level 1"), (4, "level 2")):
        s = active & (typ == t)
        ax[0].plot(p[s] / ref, y[s] / H, ".", ms=2, label=lab)
    ax[0].plot(1 - np.linspace(0, 1), np.linspace(0, 1), "k-", lw=1, label=r"$\rho_0 g (H-y)$")
    ax[0].set_xlabel(r"$p/(\rho_0 g H)$")
    ax[0].set_ylabel("y/H")
    ax[0].legend()
    s = active
    sc = ax[1].scatter(x[s], y[s], c=speed[s], s=1, cmap="viridis")
    for b in (BOX1, BOX2):
        ax[1].plot([b[0], b[1], b[1], b[0], b[0]], [b[2], b[2], min(b[3], 1.1), min(b[3], 1.1), b[2]], "r-",
                   lw=0.8)
    fig.colorbar(sc, ax=ax[1], label=r"$|v|/\sqrt{gH}$ (active particles)")
    ax[1].set_aspect("equal")
    ax[1].set_title(f"t = {a.tend:g} sqrt(H/g), 3 levels, H/dx0 = {a.nx}")
    save_figure(fig, out / "apr_hydrostatic.png")
    return finish(checks, a.report)


if __name__ == "__main__":
    sys.exit(main())
